/* strbuf.c - growable strings; aborts on out-of-memory via xalloc. */
#include "strbuf.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine.h"

void sb_init(struct strbuf *b) { b->p = NULL; b->n = b->cap = 0; }

void sb_free(struct strbuf *b)
{
	free(b->p);
	sb_init(b);
}

static void reserve(struct strbuf *b, size_t extra)
{
	if (b->n + extra + 1 > b->cap) {
		size_t cap = b->cap ? b->cap : 64;
		while (cap < b->n + extra + 1)
			cap *= 2;
		b->p = xrealloc(b->p, cap);
		b->cap = cap;
	}
}

void sb_add(struct strbuf *b, const char *s)
{
	size_t k = strlen(s);
	reserve(b, k);
	memcpy(b->p + b->n, s, k + 1);
	b->n += k;
}

/* Print into the room there is; only when it does not fit, make room and
 * print again. */
void sb_vprintf(struct strbuf *b, const char *fmt, va_list ap)
{
	va_list aq;
	int k;

	reserve(b, 63);
	va_copy(aq, ap);
	k = vsnprintf(b->p + b->n, b->cap - b->n, fmt, aq);
	va_end(aq);
	if (k < 0) {
		b->p[b->n] = '\0';
		return;
	}
	if ((size_t)k >= b->cap - b->n) {
		reserve(b, (size_t)k);
		vsnprintf(b->p + b->n, (size_t)k + 1, fmt, ap);
	}
	b->n += (size_t)k;
}

void sb_printf(struct strbuf *b, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	sb_vprintf(b, fmt, ap);
	va_end(ap);
}

/* The common case without printf: x = M / 10^K exactly-rounded for a whole
 * M of at most 15 digits and K <= 6, in %g's fixed range.  Then M with K
 * decimals is the string %.15g prints, and it reads back as x (division is
 * correctly rounded, as strtod is).  0 if x is not such a number. */
static int short_decimal(double x, char *out)
{
	static const double p10[] = { 1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6 };
	double a = x < 0 ? -x : x;
	char digits[24];
	int k, n = 0, w = 0;
	unsigned long long m = 0;

	if (!(a >= 1e-4 && a < 1e9))
		return 0;
	for (k = 0; k <= 6; k++) {
		double scaled = a * p10[k], r = (double)(unsigned long long)(scaled + 0.5);
		if (r < 1e15 && r / p10[k] == a) {
			m = (unsigned long long)r;
			break;
		}
	}
	if (k > 6)
		return 0;
	do
		digits[n++] = (char)('0' + m % 10);
	while ((m /= 10) != 0 || n <= k);
	if (x < 0)
		out[w++] = '-';
	while (n > 0) {
		if (n == k)
			out[w++] = '.';
		out[w++] = digits[--n];
	}
	out[w] = '\0';
	return 1;
}

void sb_num(struct strbuf *b, double x)
{
	char tmp[40];
	if (x == 0) {
		sb_add(b, "0");
		return;
	}
	if (short_decimal(x, tmp)) {
		sb_add(b, tmp);
		return;
	}
	for (int prec = 15; prec <= 17; prec++) {
		snprintf(tmp, sizeof tmp, "%.*g", prec, x);
		if (strtod(tmp, NULL) == x)
			break;
	}
	if (strcmp(tmp, "-0") == 0)
		strcpy(tmp, "0");
	sb_add(b, tmp);
}

const char *sb_str(const struct strbuf *b) { return b->p ? b->p : ""; }
