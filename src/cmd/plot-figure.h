/* plot-figure.h - a figure: curves, titles and axis labels, and the one
 * gnuplot script that draws it.
 *
 * cmd-plot.c fills a figure from the engine; figure_script writes it for a
 * terminal with the data inline (a datablock) and every piece of text
 * quoted by plot_quote.  Building text only: running gnuplot is plot.c's. */
#ifndef HP_PLOT_FIGURE_H
#define HP_PLOT_FIGURE_H

#include <stddef.h>

#include "plot.h"
#include "strbuf.h"

struct figure_curve {
	char title[240];          /* the legend entry */
	const char *rgb;          /* line colour, "#rrggbb" (a constant) */
	int dash;                 /* dash pattern: 0 solid, 1.. others */
	double width;             /* line width */
	int y2;                   /* drawn against the right-hand y axis */
	size_t n, cap;
	double *x, *y;            /* a NaN pair breaks the line */
};

struct figure {
	char title[320], subtitle[320], xlabel[120], ylabel[120];
	char y2label[120];        /* the right-hand axis, when a curve uses it */
	struct figure_curve *c;
	size_t nc, cap;
	int points;               /* mark the points */
	int from_zero;            /* 1: x starts at 0; 2: x and y do */
	int logx, logy;           /* logarithmic x axis; y (and y2) axes */
	int have_mark;            /* a vertical line at x = mark_x, labelled */
	double mark_x;
	char mark_label[64];
};

/* A new curve at the end of f: solid, first colour, width 2. */
struct figure_curve *figure_add_curve(struct figure *f, const char *title);
/* A point; a non-finite x or y adds a break instead. */
void figure_add_point(struct figure_curve *c, double x, double y);
size_t figure_count_points(const struct figure_curve *c);
/* The largest x of all curves, or 0. */
double figure_max_x(const struct figure *f);
void figure_free(struct figure *f);

/* The i-th colour of the palette (cycles). */
const char *figure_colour(size_t i);

/* Break text at spaces into lines of at most width characters (a longer
 * word stands alone); each line goes through plot_quote, and lines are
 * joined with gnuplot's "\n".  width < 10 counts as 10.  Returns the
 * number of lines. */
int figure_quote_wrapped(struct strbuf *b, const char *text, int width);

/* The lines that set terminal t and its output: a GIF animation's time
 * per frame is frame_ms.  0, or -1 with a static reason if t's file name
 * cannot be used. */
int figure_terminal(const struct plot_term *t, double frame_ms, struct strbuf *b, const char **why);

/* The whole script for terminal t (dumb: sized to the window when t has
 * no size).  Returns 0, or -1 with a static reason if t's file name
 * cannot be used.  Curves without points are left out.  Titles wrap to
 * the width of the picture. */
int figure_script(const struct figure *f, const struct plot_term *t, struct strbuf *b,
                  const char **why);
/* Only its beginning: reset, the terminal and the looks (titles, labels,
 * grid, key), for plots that are not curves (bars, histograms, maps):
 * their caller adds the data and the plot command, then "set output". */
/* The figure as one page of a document whose terminal and output are
 * already set (a multi-page PDF): everything but those, and the output
 * left open for the next page. */
void figure_page(const struct figure *f, const struct plot_term *t, struct strbuf *b);
int figure_preamble(const struct figure *f, const struct plot_term *t, struct strbuf *b,
                    const char **why);

#endif
