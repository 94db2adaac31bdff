/* strbuf.c - growable strings; aborts on out-of-memory via xalloc. */
#include "strbuf.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "xalloc.h"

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

void sb_vprintf(struct strbuf *b, const char *fmt, va_list ap)
{
	va_list aq;
	int k;

	va_copy(aq, ap);
	k = vsnprintf(NULL, 0, fmt, aq);
	va_end(aq);
	if (k < 0)
		return;
	reserve(b, (size_t)k);
	vsnprintf(b->p + b->n, (size_t)k + 1, fmt, ap);
	b->n += (size_t)k;
}

void sb_printf(struct strbuf *b, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	sb_vprintf(b, fmt, ap);
	va_end(ap);
}

void sb_num(struct strbuf *b, double x)
{
	char tmp[40];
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
