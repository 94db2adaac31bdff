/* number.c - the number grammar (number.h). */
#include "number.h"

#include <math.h>
#include <stdlib.h>
#include <strings.h>

static int digit(char c) { return c >= '0' && c <= '9'; }

/* The decimal form, whole text. */
static int decimal(const char *p)
{
	int digits = 0;

	if (*p == '+' || *p == '-')
		p++;
	for (; digit(*p); p++)
		digits++;
	if (*p == '.')
		for (p++; digit(*p); p++)
			digits++;
	if (!digits)
		return 0;
	if (*p == 'e' || *p == 'E') {
		p++;
		if (*p == '+' || *p == '-')
			p++;
		if (!digit(*p))
			return 0;
		while (digit(*p))
			p++;
	}
	return *p == '\0';
}

enum number_status number_parse(const char *text, double *out)
{
	const char *p = text + (*text == '+' || *text == '-');
	char *end;
	double x = strtod(text, &end);

	if (!decimal(text)) {
		if (end == text || *end != '\0')
			return NUMBER_SYNTAX;
		return strncasecmp(p, "0x", 2) == 0 ? NUMBER_HEX : NUMBER_INFINITE;
	}
	if (!isfinite(x))
		return NUMBER_INFINITE;
	*out = x == 0 ? 0.0 : x;  /* tiny underflows (ERANGE) are fine */
	return NUMBER_OK;
}
