/* param-ride.c - the settings of the front axle's roll and ride figures
 * (ride.h, `help roll-ride`): the tyre's vertical rate, a corner's
 * unsprung mass, and the rear axle's roll stiffness and roll-centre
 * height until hardpoint models a rear axle.  The mass, the centre of
 * mass, the spring and the bar are the loads', vehicle's and
 * accessories' settings.  Registered in param-registry.c. */
#include "param.h"

#define V(f) offsetof(struct design, veh.f)

static const struct param ride[] = {
	{ "tyre-rate", P_NUMBER, "N/mm", 1, 100000, V(tyre_rate), "the tyre's vertical rate (ride rate = wheel rate and tyre in series)", NULL },
	{ "unsprung-mass", P_NUMBER, "kg", 0, 1000, V(unsprung), "the unsprung mass of one corner (wheel, upright, brake, part of the links)", NULL },
	{ "rear-roll-k", P_NUMBER, "N.m/deg", 0, 1000000, V(rear_roll_k), "the rear axle's roll stiffness, its tyres included (roll gradient, load transfer)", NULL },
	{ "rear-rc-height", P_NUMBER, "mm", -1000, 2000, V(rear_rc_height), "the rear axle's roll-centre height above the ground (the roll axis)", NULL },
};
PARAM_GROUP(ride_params, "ride", ride);
