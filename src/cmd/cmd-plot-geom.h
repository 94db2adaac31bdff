/* cmd-plot-geom.h - `plot geometry` as a command: its words read into a
 * request (plot-geom-req.h) and the picture sent to gnuplot. */
#ifndef HP_CMD_PLOT_GEOM_H
#define HP_CMD_PLOT_GEOM_H

#include "plot-geom-req.h"
#include "session.h"

/* The words of `plot geometry ...` (argv[1] is "geometry") into *q.
 * 0, or -1 after one error line. */
int plot_geom_parse(struct session *s, int argc, char **argv, struct geom_request *q);

/* `plot geometry ...` (argv[0] "plot"): the picture sent to the
 * session's gnuplot.  0, or -1 after one error line. */
int plot_geometry(struct session *s, int argc, char **argv);

#endif
