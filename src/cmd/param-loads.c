/* param-loads.c - the settings of the static loads (loads.h, `help
 * loads`): the car's mass, and the sizes of the standard load cases.
 * Registered in param-registry.c; the user's cases are `case` lines of
 * their own (serial.c). */
#include "param.h"

#define V(f) offsetof(struct design, veh.f)
#define L(f) offsetof(struct design, loads.f)

static const struct param loads[] = {
	{ "mass", P_NUMBER, "kg", 50, 100000, V(mass), "the car's mass: with rear-cg and wheelbase, the front wheels' static load (load cases)", NULL },
	{ "load-bump", P_NUMBER, "", 0, 20, L(bump), "bump case: multiple of the static corner load", NULL },
	{ "load-brake", P_NUMBER, "g", 0, 3, L(brake), "braking case: deceleration", NULL },
	{ "load-drive", P_NUMBER, "g", 0, 3, L(drive), "drive case: acceleration", NULL },
	{ "load-corner", P_NUMBER, "g", 0, 3, L(corner), "cornering cases: lateral acceleration", NULL },
	{ "load-combined", P_NUMBER, "g", 0, 3, L(combined), "braking-in-a-turn cases: deceleration and lateral acceleration, each", NULL },
	{ "load-impact-x", P_NUMBER, "", 0, 20, L(impact_x), "pothole case: rearward force at the wheel centre, multiple of the static corner load", NULL },
	{ "load-impact-z", P_NUMBER, "", 0, 20, L(impact_z), "pothole case: upward force at the wheel centre, multiple of the static corner load", NULL },
};
PARAM_GROUP(loads_params, "loads", loads);
