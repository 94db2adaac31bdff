/* vehicle.c - defaults of the vehicle data, and the track it implies. */
#include "vehicle.h"

#include <math.h>
#include <string.h>

void vehicle_init(struct vehicle *v)
{
	memset(v, 0, sizeof *v);
	v->wheelbase = 2500.0;
	v->turn_radius = 5500.0;
	v->rear_to_cg = 1250.0;
	v->cg_height = 550.0;
	v->brake_front = 0.7;
	v->brakes_inboard = 0;
	v->front_driven = 1;
	v->spring_rate = 25.0; /* typical placeholders (help spring, help arb) */
	v->arb_rate = 30.0;
	v->mass = 1400.0; /* a placeholder mid-size car (help loads) */
	v->tyre_rate = 200.0; /* placeholders too (help roll-ride) */
	v->unsprung = 40.0;
	v->rear_roll_k = 500.0;
	v->rear_rc_height = 100.0;
}

double vehicle_track(const struct vehicle *v, const struct geom *g)
{
	if (v->track > 0)
		return v->track;
	return 2.0 * fabs(g->pt[PT_P].y - v->centre_y);
}
