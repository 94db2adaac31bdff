/* tap.h - a tiny TAP producer for the unit tests (automake's tap-driver). */
#ifndef HP_TAP_H
#define HP_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int tap_n, tap_failed;

static void tap_ok(int cond, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void tap_ok(int cond, const char *fmt, ...)
{
	va_list ap;
	printf("%sok %d - ", cond ? "" : "not ", ++tap_n);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	putchar('\n');
	if (!cond)
		tap_failed++;
}

/* |a - b| <= tol, printing both on failure. */
static __attribute__((unused)) void tap_near(double a, double b, double tol, const char *what)
{
	int ok = fabs(a - b) <= tol;
	tap_ok(ok, "%s: %.12g vs %.12g (tol %g)", what, a, b, tol);
}

static int tap_done(void)
{
	printf("1..%d\n", tap_n);
	return tap_failed ? 1 : 0;
}

#endif
