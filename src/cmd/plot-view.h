/* plot-view.h - the gnuplot script of a picture of the mechanism
 * (view-fig.h): a 2-D view as `plot` with equal scales on both axes, the
 * 3-D view as `splot` with equal scales on all three, a still as one plot
 * and an animation as a plot per frame.
 *
 * The data go inline (a datablock per frame), one index per layer, as
 * the hard-point frame's coordinates themselves (the view's two, or all
 * three), with the colour and the tag of each datum after them.  Text
 * only: running gnuplot is plot.c's. */
#ifndef HP_PLOT_VIEW_H
#define HP_PLOT_VIEW_H

#include "plot.h"
#include "strbuf.h"
#include "view-fig.h"

/* The whole script of f for terminal t.  0, or -1 with a static reason
 * if t's file name cannot be used. */
int view_script(const struct vfig *f, const struct plot_term *t, struct strbuf *b, const char **why);

/* gnuplot's `set view ROT_X, ROT_Z` that looks at the scene from the
 * unit direction eye (towards the eye, in the axes as drawn). */
void view_gnuplot_angles(vec3 eye, double *rot_x, double *rot_z);

#endif
