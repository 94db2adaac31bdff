/* plot-figure.c - curves of a figure, and the gnuplot script that draws it.
 *
 * The script starts from `reset`, sets the terminal and output, the looks
 * (titles, labels, grid, zero lines, legend), defines the datablock $HP
 * with one index per curve, plots it and closes the output, so every plot
 * stands alone and leaves nothing behind in gnuplot or on disk.  Text goes
 * only through plot_quote / plot_quote_path: single-quoted gnuplot
 * strings, in which no backquote, macro or backslash is interpreted. */
#include "plot-figure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine.h"

/* Okabe-Ito: distinct for colour-blind readers and in grey print. */
static const char *const palette[] = {
	"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442",
};
#define NPALETTE (sizeof palette / sizeof palette[0])

/* solid, dashed, dotted, dash-dot, long dash, short dash (in line widths) */
static const char *const dashes[] = { "1", "(8,4)", "(2,3)", "(8,3,2,3)", "(16,5)", "(4,4)" };
#define NDASHES (sizeof dashes / sizeof dashes[0])

const char *figure_colour(size_t i)
{
	return palette[i % NPALETTE];
}

struct figure_curve *figure_add_curve(struct figure *f, const char *title)
{
	struct figure_curve *c;

	if (f->nc == f->cap) {
		f->cap = f->cap ? 2 * f->cap : 8;
		f->c = xrealloc(f->c, f->cap * sizeof *f->c);
	}
	c = &f->c[f->nc++];
	memset(c, 0, sizeof *c);
	snprintf(c->title, sizeof c->title, "%s", title);
	c->rgb = palette[0];
	c->width = 2;
	return c;
}

void figure_add_point(struct figure_curve *c, double x, double y)
{
	int ok = isfinite(x) && isfinite(y);

	if (c->n == c->cap) {
		c->cap = c->cap ? 2 * c->cap : 128;
		c->x = xrealloc(c->x, c->cap * sizeof *c->x);
		c->y = xrealloc(c->y, c->cap * sizeof *c->y);
	}
	c->x[c->n] = ok ? x : NAN;
	c->y[c->n++] = ok ? y : NAN;
}

size_t figure_count_points(const struct figure_curve *c)
{
	size_t k = 0;
	for (size_t i = 0; i < c->n; i++)
		k += isnan(c->x[i]) ? 0 : 1;
	return k;
}

double figure_max_x(const struct figure *f)
{
	double m = 0;
	for (size_t i = 0; i < f->nc; i++)
		for (size_t j = 0; j < f->c[i].n; j++)
			if (f->c[i].x[j] > m)
				m = f->c[i].x[j];
	return m;
}

void figure_free(struct figure *f)
{
	for (size_t i = 0; i < f->nc; i++) {
		free(f->c[i].x);
		free(f->c[i].y);
	}
	free(f->c);
	memset(f, 0, sizeof *f);
}

/* ---- the script ---- */

/* The picture's size: characters for dumb (the window's when t has no
 * size), pixels for the others. */
static void picture_size(const struct plot_term *t, int *w, int *h)
{
	*w = t->w;
	*h = t->h;
	if (t->kind == PLOT_DUMB) {
		if (!*w || !*h)
			plot_window_size(w, h);
		*w = *w < 20 ? 20 : *w;
		*h = *h < 10 ? 10 : *h;
		return;
	}
	*w = *w ? *w : 900;
	*h = *h ? *h : 600;
}

/* Characters of title text that fit across the picture: the dumb
 * terminal's width less a margin, or about 10 pixels a character of the
 * 13-point title font (measured on pngcairo: 9.5). */
static int title_columns(const struct plot_term *t)
{
	int w, h;

	picture_size(t, &w, &h);
	return t->kind == PLOT_DUMB ? w - 4 : (w - 60) / 10;
}

/* The GIF's frame delay: hundredths of a second, at least one. */
static int gif_delay(double frame_ms)
{
	long cs = lround(frame_ms / 10);
	return cs < 1 ? 1 : cs > 100000 ? 100000 : (int)cs;
}

int figure_terminal(const struct plot_term *t, double frame_ms, struct strbuf *b, const char **why)
{
	int w, h;

	picture_size(t, &w, &h);
	switch (t->kind) {
	case PLOT_DUMB:
		sb_printf(b, "set terminal dumb size %d,%d noenhanced\nset output\n", w, h);
		return 0;
	case PLOT_SIXEL: /* the picture comes back on gnuplot's standard output */
		sb_printf(b, "set terminal sixelgd size %d,%d truecolor noenhanced font 'Sans,11'\n"
		          "set output\n", w, h);
		return 0;
	case PLOT_PNG: /* cairo's antialiased PNG where gnuplot has it, else libgd's */
		sb_printf(b, "if (strstrt(GPVAL_TERMINALS, ' pngcairo ') > 0) {\n"
		          "  set terminal pngcairo size %d,%d noenhanced font 'Sans,11' linewidth 1.2\n"
		          "} else {\n  set terminal png size %d,%d noenhanced font 'Sans,11'\n}\n",
		          w, h, w, h);
		break;
	case PLOT_PDF: /* cairo's, 100 pixels to the inch (plot-send.c checks gnuplot has it) */
		sb_printf(b, "set terminal pdfcairo size %gin,%gin noenhanced font 'Sans,9' linewidth 1.2\n",
		          w / 100.0, h / 100.0);
		break;
	case PLOT_GIF: /* libgd's; an animation takes a frame per plot until 'set output' */
		sb_add(b, "set terminal gif");
		if (t->animate)
			sb_printf(b, " animate loop 0 delay %d", gif_delay(frame_ms));
		sb_printf(b, " size %d,%d noenhanced font 'Sans,11'\n", w, h);
		break;
	default:
		sb_printf(b, "set terminal svg size %d,%d noenhanced font 'Sans,11' linewidth 1.2 "
		          "background '#ffffff'\n", w, h);
	}
	if (!t->file) { /* standard output: the text comes back through the pipe */
		sb_add(b, "set output\n");
		return 0;
	}
	sb_add(b, "set output ");
	if (plot_quote_path(b, t->file, why) < 0)
		return -1;
	sb_add(b, "\n");
	return 0;
}

static int terminal_lines(const struct plot_term *t, struct strbuf *b, const char **why)
{
	return figure_terminal(t, 0, b, why);
}

int figure_quote_wrapped(struct strbuf *b, const char *text, int width)
{
	const char *p = text;
	int lines = 0;

	width = width < 10 ? 10 : width;
	while (*p == ' ')
		p++;
	do {
		size_t len = strlen(p), cut = len;
		char line[512];
		if ((int)len > width) { /* the last space that leaves at most width */
			cut = 0;
			for (size_t i = 1; i <= (size_t)width; i++)
				if (p[i] == ' ')
					cut = i;
			if (!cut) /* a long word: up to the next space */
				cut = strcspn(p, " ");
		}
		snprintf(line, sizeof line, "%.*s", (int)(cut < sizeof line ? cut : sizeof line - 1), p);
		sb_add(b, lines++ ? " . \"\\n\" . " : ""); /* our constant: the only double quotes */
		plot_quote(b, line);
		p += cut;
		while (*p == ' ')
			p++;
	} while (*p);
	return lines;
}

static void label_lines(const struct figure *f, const struct plot_term *t, struct strbuf *b)
{
	int dumb = t->kind == PLOT_DUMB, cols = title_columns(t), n;

	sb_add(b, "set title ");
	n = figure_quote_wrapped(b, f->title, cols);
	if (!dumb && *f->subtitle) {
		sb_add(b, " . \"\\n\" . ");
		figure_quote_wrapped(b, f->subtitle, cols);
	}
	sb_add(b, "\nset xlabel ");
	plot_quote(b, f->xlabel);
	/* dumb cannot turn text: its y labels go above the axes, under the title */
	if (dumb)
		sb_printf(b, "\nset tmargin %d\nset title offset 0,1\nset label 1 ", n + 3);
	else
		sb_add(b, "\nset ylabel ");
	plot_quote(b, f->ylabel);
	sb_add(b, dumb ? " at screen 0, graph 1 left offset 1,1\n" : "\n");
	if (!*f->y2label)
		return;
	sb_add(b, dumb ? "set label 2 " : "set y2label ");
	plot_quote(b, f->y2label);
	sb_add(b, dumb ? " at screen 1, graph 1 right offset -1,1\n" : "\n");
	sb_add(b, "set ytics nomirror\nset y2tics\n");
}

/* A vertical line at mark_x over the whole graph, labelled near its top
 * (dumb: the label alone; its line would be a stray column of bars). */
static void mark_lines(const struct figure *f, int dumb, struct strbuf *b)
{
	if (!f->have_mark || !isfinite(f->mark_x))
		return;
	if (!dumb)
		sb_printf(b, "set arrow 1 from %.10g, graph 0 to %.10g, graph 1 nohead"
		          " linecolor rgb '#888888' dashtype (4,4)\n", f->mark_x, f->mark_x);
	sb_add(b, "set label 3 ");
	plot_quote(b, f->mark_label);
	sb_printf(b, " at %.10g, graph 0.92 right offset -0.5,0 front\n", f->mark_x);
}

/* Log axes: a decade's minor tics, no zero axis (a log axis has none). */
static void log_lines(const struct figure *f, struct strbuf *b)
{
	if (f->logx)
		sb_add(b, "unset yzeroaxis\nset logscale x 10\nset mxtics 10\n");
	if (f->logy)
		sb_add(b, *f->y2label ? "unset xzeroaxis\nset logscale y 10\nset logscale y2 10\n"
		                      : "unset xzeroaxis\nset logscale y 10\n");
}

static void look_lines(const struct figure *f, const struct plot_term *t, struct strbuf *b)
{
	int dumb = t->kind == PLOT_DUMB;

	label_lines(f, t, b);
	mark_lines(f, dumb, b);
	sb_add(b, "set xzeroaxis linetype -1 linewidth 0.8\nset yzeroaxis linetype -1 linewidth 0.8\n");
	if (f->from_zero)
		sb_add(b, f->from_zero > 1 ? "set xrange [0:*]\nset yrange [0:*]\n" : "set xrange [0:*]\n");
	if (dumb) {
		sb_add(b, "set key outside below center horizontal samplen 3\n");
		log_lines(f, b);
		return;
	}
	sb_add(b, *f->y2label ? "set border 11\n" : "set border 3\n");
	sb_add(b, "set grid xtics ytics mxtics mytics linetype 1 linecolor rgb '#d8d8d8' linewidth 0.6,"
	          " linetype 1 linecolor rgb '#eeeeee' linewidth 0.5\n"
	          "set mxtics 2\nset mytics 2\nset tics out nomirror\n"
	          "set key outside below center horizontal maxrows 4 reverse Left samplen 4"
	          " spacing 1.1 width 2\nset title font ',13'\n");
	log_lines(f, b);
}

/* One index per curve with points (two blank lines between), one blank
 * line for a break in a curve. */
static void data_block(const struct figure *f, struct strbuf *b)
{
	int first = 1;

	sb_add(b, "$HP << EOD\n");
	for (size_t i = 0; i < f->nc; i++) {
		const struct figure_curve *c = &f->c[i];
		if (!figure_count_points(c))
			continue;
		sb_add(b, first ? "" : "\n\n");
		first = 0;
		for (size_t j = 0; j < c->n; j++)
			if (!isnan(c->x[j]))
				sb_printf(b, "%.10g %.10g\n", c->x[j], c->y[j]);
			else if (j && !isnan(c->x[j - 1]))
				sb_add(b, "\n");
	}
	sb_add(b, "EOD\n");
}

static void plot_line(const struct figure *f, int dumb, struct strbuf *b, int close)
{
	size_t k = 0;

	sb_add(b, "plot ");
	for (size_t i = 0; i < f->nc; i++) {
		const struct figure_curve *c = &f->c[i];
		if (!figure_count_points(c))
			continue;
		sb_printf(b, "%s$HP index %zu using 1:2 axes x1y%d with %s ", k ? ", \\\n     " : "", k,
		          c->y2 ? 2 : 1, f->points ? "linespoints" : "lines");
		k++;
		if (dumb) /* one character per linetype tells the curves apart */
			sb_printf(b, "linetype %zu", k);
		else
			sb_printf(b, "linecolor rgb '%s' linewidth %.1f dashtype %s pointtype 7 pointsize 0.5",
			          c->rgb, c->width, dashes[(size_t)c->dash % NDASHES]);
		sb_add(b, " title ");
		plot_quote(b, c->title);
	}
	sb_add(b, close ? "\nset output\nundefine $HP\n" : "\nundefine $HP\n");
}

/* Both y axes' ranges with 0 at the same height, when curves use both:
 * each axis's data range with 0 in it, the lower ends stretched so that
 * 0 sits at the same fraction of both (5 % margins). */
static void align_zero(const struct figure *f, struct strbuf *b)
{
	double lo[2] = { 0, 0 }, hi[2] = { 0, 0 }, z;
	int have[2] = { 0, 0 };

	for (size_t i = 0; i < f->nc; i++)
		for (size_t j = 0; j < f->c[i].n; j++) {
			double y = f->c[i].y[j];
			int a = f->c[i].y2 != 0;
			if (!isfinite(y) || !isfinite(f->c[i].x[j]))
				continue;
			have[a] = 1;
			lo[a] = y < lo[a] ? y : lo[a];
			hi[a] = y > hi[a] ? y : hi[a];
		}
	if (!have[0] || !have[1] || f->logy)
		return;
	for (int a = 0; a < 2; a++) {
		double m = 0.05 * (hi[a] - lo[a] > 0 ? hi[a] - lo[a] : 1);
		lo[a] = lo[a] < 0 ? lo[a] - m : lo[a];
		hi[a] = hi[a] > 0 ? hi[a] + m : (lo[a] < 0 ? 0.05 * -lo[a] : 1);
	}
	z = -lo[0] / (hi[0] - lo[0]); /* where 0 sits, as a fraction: the larger wins */
	if (-lo[1] / (hi[1] - lo[1]) > z)
		z = -lo[1] / (hi[1] - lo[1]);
	for (int a = 0; a < 2 && z > 0 && z < 1; a++) /* z 0 or 1: both axes end at 0 already */
		if (-lo[a] / (hi[a] - lo[a]) < z) /* stretch down: -lo = z (hi - lo) */
			lo[a] = -z * hi[a] / (1 - z);
	sb_printf(b, "set yrange [%.10g:%.10g]\nset y2range [%.10g:%.10g]\n", lo[0], hi[0], lo[1], hi[1]);
}

int figure_preamble(const struct figure *f, const struct plot_term *t, struct strbuf *b,
                    const char **why)
{
	sb_add(b, "reset\nset encoding utf8\n");
	if (terminal_lines(t, b, why) < 0)
		return -1;
	look_lines(f, t, b);
	return 0;
}

int figure_script(const struct figure *f, const struct plot_term *t, struct strbuf *b,
                  const char **why)
{
	if (figure_preamble(f, t, b, why) < 0)
		return -1;
	if (*f->y2label)
		align_zero(f, b);
	data_block(f, b);
	plot_line(f, t->kind == PLOT_DUMB, b, 1);
	return 0;
}

void figure_page(const struct figure *f, const struct plot_term *t, struct strbuf *b)
{
	sb_add(b, "reset\nset encoding utf8\n");
	look_lines(f, t, b);
	if (*f->y2label)
		align_zero(f, b);
	data_block(f, b);
	plot_line(f, t->kind == PLOT_DUMB, b, 0);
}
