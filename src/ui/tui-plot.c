/* tui-plot.c - the built-in text plot of the curve panel.
 *
 * Draws one curve into a grid of characters with a class per cell (axis,
 * label, curve, ...) so the screen can give each class its attribute.
 * Needs no terminal and no gnuplot: it is the plot the view always has.
 * Ticks fall on round numbers (1, 2 or 5 times a power of ten); samples
 * that could not be solved leave a gap in the curve and an 'x' on the
 * x axis. */
#include "tui-model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine.h"

static void put(struct tui_plot *p, int r, int c, char ch, int cls)
{
	if (r < 0 || r >= p->h || c < 0 || c >= p->w)
		return;
	p->ch[r * p->w + c] = ch;
	p->cls[r * p->w + c] = (unsigned char)cls;
}

static void text(struct tui_plot *p, int r, int c, const char *s, int cls)
{
	for (; *s; s++, c++)
		put(p, r, c, *s, cls);
}

static void clear(struct tui_plot *p, int w, int h)
{
	size_t n = (size_t)(w > 0 ? w : 0) * (size_t)(h > 0 ? h : 0);
	p->w = w > 0 ? w : 0;
	p->h = h > 0 ? h : 0;
	p->ch = xrealloc(p->ch, n + 1);
	p->cls = xrealloc(p->cls, n + 1);
	memset(p->ch, ' ', n);
	memset(p->cls, CELL_BLANK, n);
}

void tui_plot_free(struct tui_plot *p)
{
	free(p->ch);
	free(p->cls);
	memset(p, 0, sizeof *p);
}

/* A round step giving about n intervals over span. */
static double nice_step(double span, int n)
{
	double raw = span / (n > 0 ? n : 1), mag = pow(10, floor(log10(raw))), f = raw / mag;
	return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}

static int decimals(double step)
{
	int d = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
	return d > 6 ? 6 : d;
}

static void label(char *buf, size_t size, double v, int dec)
{
	snprintf(buf, size, "%.*f", dec, fabs(v) < 0.5 * pow(10, -dec) ? 0.0 : v);
}

struct axes {
	double ylo, yhi, ystep, x0, x1;
	int lm, ph, pw;  /* left margin (the y axis column), plot rows and columns */
	int dec;
};

static int finite_range(const double *y, size_t n, double *lo, double *hi)
{
	int any = 0;
	for (size_t i = 0; i < n; i++)
		if (isfinite(y[i])) {
			if (!any || y[i] < *lo) *lo = y[i];
			if (!any || y[i] > *hi) *hi = y[i];
			any = 1;
		}
	return any;
}

static void y_scale(struct axes *a, double lo, double hi)
{
	if (hi - lo < 1e-9 * fmax(1.0, fabs(hi))) { /* flat: give it some room */
		double pad = fabs(hi) > 1e-9 ? 0.05 * fabs(hi) : 1.0;
		lo -= pad;
		hi += pad;
	}
	a->ystep = nice_step(hi - lo, a->ph / 3 > 2 ? a->ph / 3 : 2);
	a->ylo = floor(lo / a->ystep + 1e-9) * a->ystep;
	a->yhi = ceil(hi / a->ystep - 1e-9) * a->ystep;
	if (a->yhi <= a->ylo)
		a->yhi = a->ylo + a->ystep;
	a->dec = decimals(a->ystep);
}

static int row_of(const struct axes *a, double y)
{
	return (int)lround((a->yhi - y) / (a->yhi - a->ylo) * (a->ph - 1));
}

static int col_of(const struct axes *a, double x)
{
	double t = a->x1 != a->x0 ? (x - a->x0) / (a->x1 - a->x0) : 0.5;
	return a->lm + 1 + (int)lround(t * (a->pw - 1));
}

static void y_axis(struct tui_plot *p, const struct axes *a)
{
	char buf[32];
	for (int r = 0; r < a->ph; r++)
		put(p, r, a->lm, '|', CELL_AXIS);
	for (double v = a->ylo; v <= a->yhi + 0.5 * a->ystep; v += a->ystep) {
		int r = row_of(a, v);
		label(buf, sizeof buf, v, a->dec);
		put(p, r, a->lm, '+', CELL_AXIS);
		text(p, r, a->lm - (int)strlen(buf), buf, CELL_LABEL);
	}
	if (a->ylo < 0 && a->yhi > 0)
		for (int c = a->lm + 1; c < p->w; c++)
			put(p, row_of(a, 0), c, '-', CELL_ZERO);
}

static void x_axis(struct tui_plot *p, const struct axes *a)
{
	double lo = fmin(a->x0, a->x1), hi = fmax(a->x0, a->x1);
	double step = nice_step(hi - lo > 0 ? hi - lo : 1, a->pw / 10 > 1 ? a->pw / 10 : 1);
	int r = a->ph, last_end = -1;
	char buf[32];

	for (int c = a->lm; c < p->w; c++)
		put(p, r, c, '-', CELL_AXIS);
	put(p, r, a->lm, '+', CELL_AXIS);
	for (double v = ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) {
		int c = col_of(a, v), start;
		label(buf, sizeof buf, v, decimals(step));
		start = c - (int)strlen(buf) / 2;
		put(p, r, c, '+', CELL_AXIS);
		if (start <= last_end + 1 || start + (int)strlen(buf) > p->w)
			continue;
		text(p, r + 1, start, buf, CELL_LABEL);
		last_end = start + (int)strlen(buf) - 1;
	}
}

/* A line from sample i to sample j, both solved. */
static void segment(struct tui_plot *p, const struct axes *a, double xi, double yi, double xj, double yj)
{
	int c0 = col_of(a, xi), r0 = row_of(a, yi), c1 = col_of(a, xj), r1 = row_of(a, yj);
	int n = abs(c1 - c0) > abs(r1 - r0) ? abs(c1 - c0) : abs(r1 - r0);

	for (int k = 0; k <= n; k++) {
		double t = n ? (double)k / n : 0;
		put(p, (int)lround(r0 + t * (r1 - r0)), (int)lround(c0 + t * (c1 - c0)), '*', CELL_CURVE);
	}
}

static void curve(struct tui_plot *p, const struct axes *a, const double *x, const double *y, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(y[i])) {
			put(p, a->ph, col_of(a, x[i]), 'x', CELL_FAIL);
			continue;
		}
		if (i > 0 && isfinite(y[i - 1]))
			segment(p, a, x[i - 1], y[i - 1], x[i], y[i]);
		else
			put(p, row_of(a, y[i]), col_of(a, x[i]), '*', CELL_CURVE);
	}
}

static int margin(const struct axes *a)
{
	char lo[32], hi[32];
	size_t n;
	label(lo, sizeof lo, a->ylo, a->dec);
	label(hi, sizeof hi, a->yhi, a->dec);
	n = strlen(lo) > strlen(hi) ? strlen(lo) : strlen(hi);
	return (int)n + 1;
}

void tui_plot_draw(struct tui_plot *p, int w, int h, const double *x, const double *y, size_t n)
{
	struct axes a = { 0 };
	double lo = 0, hi = 0;

	clear(p, w, h);
	if (w < 20 || h < 4) {
		text(p, 0, 0, "(too small to plot)", CELL_LABEL);
		return;
	}
	if (n == 0 || !finite_range(y, n, &lo, &hi)) {
		text(p, h / 2, w / 2 - 11, "(no value to plot)", CELL_LABEL);
		return;
	}
	a.ph = h - 2;
	y_scale(&a, lo, hi);
	a.lm = margin(&a);
	a.pw = w - a.lm - 2;
	a.x0 = fmin(x[0], x[n - 1]);
	a.x1 = fmax(x[0], x[n - 1]);
	y_axis(p, &a);
	x_axis(p, &a);
	curve(p, &a, x, y, n);
}
