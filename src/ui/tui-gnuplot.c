/* tui-gnuplot.c - the curve panel from gnuplot's dumb terminal (optional).
 *
 * The full-screen view always has its built-in text plot (tui-plot.c);
 * this draws the same samples with gnuplot when the user asks for it.  It
 * goes through the session's one gnuplot in plot.c (the only file that
 * talks to gnuplot), so the timeout and the missing/dying gnuplot
 * handling are the same as for `plot`.  The script holds only numbers and
 * labels made here, and the labels are quoted by plot_quote anyway. */
#include "tui-model.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot.h"

/* A y tic step of 1, 2 or 5 times a power of ten that puts a tic on at
 * most every other row of the h - 1 rows of the frame, so no two tic
 * numbers land on one row and overwrite each other; 0 if y has no span. */
static double tic_step(const double *y, size_t n, int h)
{
	double lo = INFINITY, hi = -INFINITY, want, p;
	int tics = (h - 1) / 2;

	for (size_t i = 0; i < n; i++)
		if (isfinite(y[i])) {
			lo = fmin(lo, y[i]);
			hi = fmax(hi, y[i]);
		}
	if (!(hi > lo) || tics < 2)
		return 0;
	want = (hi - lo) / (tics - 1);
	p = pow(10, floor(log10(want)));
	return want <= p ? p : want <= 2 * p ? 2 * p : want <= 5 * p ? 5 * p : 10 * p;
}

/* Tight margins and no axis labels (the panel's header names both), so
 * an 80x24 screen's 7 rows hold 5 rows of curve, the frame and the x tic
 * numbers. */
static void script(struct strbuf *b, int w, int h, const double *x, const double *y, size_t n)
{
	double step = tic_step(y, n, h);

	sb_printf(b, "reset\nset term dumb size %d,%d\nunset key\nset tmargin 0\nset bmargin 1\n"
	          "set rmargin 2\nset border 3\nset tics nomirror\nset xzeroaxis\n"
	          "set format y '%%g'\n", w, h);
	if (step > 0)
		sb_printf(b, "set ytics %.6g\n", step);
	sb_add(b, "$d << EOD\n");
	for (size_t i = 0; i < n; i++) {
		if (isfinite(y[i]))
			sb_printf(b, "%.9g %.9g\n", x[i], y[i]);
		else
			sb_add(b, "\n"); /* a blank line breaks the curve */
	}
	sb_add(b, "EOD\nplot $d with lines\nundefine $d\n");
}

/* gnuplot's dumb terminal starts pages with a form feed: dropped (a
 * space in its place would push the first row one column right). */
static void clean(struct strbuf *out)
{
	size_t k = 0;

	for (size_t i = 0; i < out->n; i++)
		if (out->p[i] != '\f' && out->p[i] != '\r')
			out->p[k++] = out->p[i];
	out->n = k;
	out->p[k] = '\0';
}

int tui_gnuplot_draw(struct session *s, int w, int h, const double *x, const double *y, size_t n,
                     struct strbuf *out, char *why, size_t whysize)
{
	struct strbuf b, err;
	int rc;

	if (h < TUI_GNUPLOT_MIN_H || w < TUI_GNUPLOT_MIN_W) {
		snprintf(why, whysize, "the gnuplot panel needs %dx%d characters, it has %dx%d: enlarge the"
		         " window", TUI_GNUPLOT_MIN_W, TUI_GNUPLOT_MIN_H, w, h);
		return -1;
	}
	if (!s->plot)
		s->plot = plot_state_new();
	sb_init(&b);
	sb_init(&err);
	script(&b, w, h, x, y, n);
	rc = plot_exec(&s->plot->proc, sb_str(&b), out, &err);
	if (rc == 0 && out->n == 0)
		sb_add(&err, "gnuplot drew nothing");
	if (rc != 0 || out->n == 0)
		snprintf(why, whysize, "%s", sb_str(&err));
	else
		clean(out);
	sb_free(&b);
	sb_free(&err);
	return rc != 0 || out->n == 0 ? -1 : 0;
}
