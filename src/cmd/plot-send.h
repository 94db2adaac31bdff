/* plot-send.h - what every command that draws offers the others:
 * sending a script or a figure to the session's gnuplot (plot, the study
 * plots, dynamics plot). */
#ifndef HP_PLOT_SEND_H
#define HP_PLOT_SEND_H

#include "plot.h"
#include "session.h"

/* The session's gnuplot and terminal (started on first use). */
struct plot_state *plot_session_state(struct session *s);

/* Run a whole script (plot-figure.h's figure_preamble, then the data and
 * the plot) in the session's gnuplot: the dumb picture is printed, a file
 * is reported when interactive; one error line on failure.  0 or -1. */
int plot_send(struct session *s, const char *script);

/* Draw a figure (plot-figure.h) through plot_send: for commands besides
 * plot that draw figures (dynamics plot).  0 or -1 after one error line. */
struct figure;
int plot_send_figure(struct session *s, const struct figure *f);

#endif
