/* param-equiv.c - the settings of the equivalent-topology construction:
 * the free choices equiv.h leaves (0, typed and shown as auto, is the
 * default each describes). */
#include "param.h"

#define E(f) offsetof(struct design, equiv.f)

static const struct param equivalent[] = {
	{ "equiv-upper", P_TRACK, "mm", 1, 3000, E(upper), "built wishbone: upper ball joint C, on the steering axis, this high above the wheel centre; auto = the strut's C height", NULL },
	{ "equiv-arm", P_TRACK, "mm", 10, 3000, E(arm), "built wishbone: upper arm length, C to its pivot axis; auto = 70 % of the lower arm's", NULL },
	{ "equiv-sweep", P_NUMBER, "deg", -80, 80, E(sweep), "built wishbone: upper pivot axis turned from D-E's direction in the plane the construction fixes", NULL },
	{ "equiv-mount", P_TRACK, "mm", 1, 5000, E(mount), "built strut: top mount C0, on the steering axis, this high above the wheel centre; auto = two wheel radii", NULL },
};
PARAM_GROUP(equiv_params, "equivalent", equivalent);
