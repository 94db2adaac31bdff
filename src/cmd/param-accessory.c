/* param-accessory.c - the settings of the accessories: the anti-roll bar
 * (arb.h, `help arb`: the body carrying the drop link's attachment L, and
 * l_effective of eq. 3-28) and the spring/damper (spring.h, `help spring`).
 * Registered in param-registry.c. */
#include "param.h"

#define G(f) offsetof(struct design, g.f)
#define V(f) offsetof(struct design, veh.f)

_Static_assert(sizeof(enum geom_carrier) == sizeof(int), "enum geom_carrier is int-sized");

/* The upright of a MacPherson is one body with the strut's lower tube. */
static const struct choice carriers[] = {
	{ "arm", CARRIER_ARM }, { "upright", CARRIER_UPRIGHT }, { "strut", CARRIER_UPRIGHT },
	{ NULL, 0 } };

static const struct param arb[] = {
	{ "arb-carrier", P_CHOICE, "", 0, 0, G(arb_carrier), "the body carrying the bar's drop-link attachment L: arm or upright (strut)", carriers },
	{ "arb-lever", P_TRACK, "mm", 1, 5000, G(arb_lever), "l_effective of eq. 3-28; auto = the distance of L0 from the bar's axis through K", NULL },
	{ "arb-rate", P_NUMBER, "N.m/deg", 0, 100000, V(arb_rate), "the bar's torsional rate, per degree of twist (roll stiffness = rate x ratio^2)", NULL },
};
PARAM_GROUP(arb_params, "arb", arb);

static const struct param spring[] = {
	{ "spring-carrier", P_CHOICE, "", 0, 0, G(spring_carrier), "the body carrying the spring/damper's end S: arm or upright (strut)", carriers },
	{ "spring-rate", P_NUMBER, "N/mm", 0, 10000, V(spring_rate), "the spring's rate (wheel rate = rate x spring_ratio^2)", NULL },
};
PARAM_GROUP(spring_params, "spring", spring);
