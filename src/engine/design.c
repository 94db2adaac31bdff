/* design.c - defaults of a design value. */
#include "design.h"

#include <string.h>

void design_init(struct design *d)
{
	memset(d, 0, sizeof *d);
	geom_init(&d->g);
	vehicle_init(&d->veh);
	d->travel = (struct range){ -80, 80, 10 };
	d->rack = (struct range){ -60, 60, 10 };
	d->roll = (struct range){ -3, 3, 0.5 };
	d->steer = (struct steer_spec){ .target = TARGET_ACKERMANN, .blend_lo = 6, .blend_hi = 10,
	                              .pinion_radius = 8 };
	cost_spec_init(&d->cost);
	problem_init(&d->prob);
	column_spec_init(&d->column);
	loads_spec_init(&d->loads);
	view_spec_init(&d->view);
}
