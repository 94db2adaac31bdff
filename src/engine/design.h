/* design.h - everything a saved design file holds.
 *
 * The geometry plus the analysis settings that belong to a design (sweep
 * ranges, the steering target, cost weights, free points, bounds and
 * constraints).  A plain value: undo, redo and diff copy and compare it. */
#ifndef HP_DESIGN_H
#define HP_DESIGN_H

#include "column.h"
#include "cost.h"
#include "problem.h"
#include "geom.h"
#include "loads.h"
#include "steer.h"
#include "sweep.h"
#include "topo.h"
#include "vehicle.h"
#include "view.h"

struct design {
	struct geom g;          /* the wheel's geometry */
	struct vehicle veh;     /* the car around it */
	struct range travel;   /* default wheel-travel sweep, mm */
	struct range rack;     /* default rack-travel sweep, mm */
	struct range roll;     /* default body-roll sweep, deg (+ right side down) */
	struct steer_spec steer; /* the steering target */
	struct cost_spec cost;   /* weights, intervals, desired curves */
	struct problem prob;     /* free coordinates, bounds, constraints */
	struct column_spec column; /* steering-column dynamics (thesis 4.2.1) */
	struct topo_store topo;    /* the other topologies' own points (topo.h) */
	struct equiv_spec equiv;   /* the free choices of building one (equiv.h) */
	struct load_spec loads;    /* the load cases' settings and the user's cases (loads.h) */
	struct view_spec view;     /* the views of plot geometry (view.h) */
};

void design_init(struct design *d);

#endif
