/* plot-geom-construct.h - the constructions of plot geometry's front
 * and side views: instant centres, roll centre, anti-dive and anti-lift. */
#ifndef HP_PLOT_GEOM_CONSTRUCT_H
#define HP_PLOT_GEOM_CONSTRUCT_H

#include "plot-geom-util.h"

/* The constructions of the front or side view (none in the others) at
 * pose k, in frame fr (-1 every frame). */
void vb_constructions(struct vbuild *b, int fr, size_t k);

#endif
