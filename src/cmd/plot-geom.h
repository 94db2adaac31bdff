/* plot-geom.h - the picture `plot geometry` draws, as data: which view,
 * at which pose or over which sweep, which wheels, which designs, and
 * what besides the mechanism (labels, constructions); and the figure
 * (view-fig.h) built from it with the engine's poses.
 *
 * The full-screen view's geometry panel builds its picture here too, so
 * the terminal and gnuplot draw the same layers. */
#ifndef HP_PLOT_GEOM_H
#define HP_PLOT_GEOM_H

#include "plot-geom-req.h"
#include "session.h"
#include "view-fig.h"

/* The defaults: front view at design, one wheel, labels on. */
void geom_request_init(struct geom_request *q);

/* The figure of request q on the session's design.  0, or -1 after one
 * error line (a design that cannot be solved, a pose that cannot be
 * reached, a file after 'with' that fails to build). */
int plot_geom_build(struct session *s, const struct geom_request *q, struct vfig *f);

#endif
