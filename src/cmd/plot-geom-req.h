/* plot-geom-req.h - what `plot geometry` is asked to draw: the view, the
 * pose or the sweep of poses, the wheels, the designs and what besides
 * the mechanism.  Types only (plot-geom.h builds the picture). */
#ifndef HP_PLOT_GEOM_REQ_H
#define HP_PLOT_GEOM_REQ_H

#include "cmd.h"
#include "cmd-plot-req.h"
#include "engine.h"

enum geom_over { OVER_NONE, OVER_TRAVEL, OVER_RACK, OVER_ROLL };

#define GEOM_MAX_POSES 101   /* poses of one sweep: what gnuplot reads in a few seconds */

struct geom_request {
	enum view_kind view;
	double travel, rack;      /* the pose: at TRAVEL [RACK] */
	enum geom_over over;      /* a sweep of poses, with range */
	struct range range;
	int both;                 /* both wheels of the axle */
	int labels;               /* the points' names */
	int constructions;        /* instant centres, roll centre, anti-dive */
	int animate;              /* a sweep's poses as frames (else ghosts) */
	int untitled;             /* no titles, no legend: the designs need no names (the TUI) */
	struct with with[MAX_WITH];
	int nwith;
	const char *title;
};

#endif
