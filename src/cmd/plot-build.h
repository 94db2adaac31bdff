/* plot-build.h - a plot's figure without drawing it (cmd-plot.c), for
 * documents that draw many (report). */
#ifndef HP_PLOT_BUILD_H
#define HP_PLOT_BUILD_H

#include "plot-figure.h"
#include "session.h"

/* The figure the words of a plot command (argv[0] "plot") make, into *f
 * (figure_free it); 0, or -1 after an error. */
int plot_build(struct session *s, int argc, char **argv, struct figure *f);

#endif
