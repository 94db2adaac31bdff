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

static void script(struct strbuf *b, int w, int h, const double *x, const double *y, size_t n,
                   const char *xlabel, const char *ylabel)
{
	sb_printf(b, "set term dumb size %d,%d\nunset key\nset xlabel ", w, h);
	plot_quote(b, xlabel);
	sb_add(b, "\nset ylabel ");
	plot_quote(b, ylabel);
	sb_add(b, "\n$d << EOD\n");
	for (size_t i = 0; i < n; i++) {
		if (isfinite(y[i]))
			sb_printf(b, "%.9g %.9g\n", x[i], y[i]);
		else
			sb_add(b, "\n"); /* a blank line breaks the curve */
	}
	sb_add(b, "EOD\nplot $d with lines\n");
}

/* gnuplot's dumb terminal ends pages with form feeds. */
static void clean(struct strbuf *out)
{
	for (size_t i = 0; i < out->n; i++)
		if (out->p[i] == '\f' || out->p[i] == '\r')
			out->p[i] = ' ';
}

int tui_gnuplot_draw(struct session *s, int w, int h, const double *x, const double *y, size_t n,
                     const char *xlabel, const char *ylabel, struct strbuf *out,
                     char *why, size_t whysize)
{
	struct strbuf b, err;
	int rc;

	if (!s->plot)
		s->plot = plot_state_new();
	sb_init(&b);
	sb_init(&err);
	script(&b, w, h, x, y, n, xlabel, ylabel);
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
