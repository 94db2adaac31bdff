/* cmd-plot.h - what the plot command offers the plots of other command
 * families: sending a script or a figure to the session's gnuplot, and the study
 * plots (study-plot.c) that `plot sensitivity|tolerance|study` reach. */
#ifndef HP_CMD_PLOT_H
#define HP_CMD_PLOT_H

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

/* The names of the study plots ("sensitivity", "tolerance", "study"):
 * name k, NULL past the end; and study plot k of `plot NAME ...`. */
const char *study_plot_name(int k);
int study_plot(struct session *s, int kind, int argc, char **argv);

#endif
