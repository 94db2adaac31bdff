/* param-pack.c - the settings of packaging: each ball joint's working-
 * angle limit and stud axis (joint.h; two rows per joint of GEOM_JOINTS, geom.h),
 * the strut's and spring/damper's stops, and the wheel's size (pack.h).
 * Registered in param-registry.c. */
#include "param.h"

#define G(f) offsetof(struct design, g.f)

/* The default stud of a joint (GEOM_JOINTS' axis column, geom.h). */
#define STUD_AUTO_0 "along the link it carries"
#define STUD_AUTO_1 "along the steering axis"

#define JOINT_ROWS(id, lc, nm, p, ax, sum) \
	{ "limit-" #lc, P_LIMIT, "deg", 0.1, 180, G(lim.joint_max[id]), \
	  "joint " nm ": its largest working angle; none = unlimited", NULL }, \
	{ "stud-" #lc, P_AXIS, "", 0, 0, G(lim.stud[id]), \
	  "joint " nm ": its stud's axis at design, DX DY DZ; auto = " STUD_AUTO_##ax, NULL },
static const struct param joints[] = { GEOM_JOINTS(JOINT_ROWS) };
PARAM_GROUP(joint_params, "joints", joints);

static const struct param stops[] = {
	{ "strut-min", P_LIMIT, "mm", 1, 10000, G(lim.strut_min), "the strut's shortest length C to C0 (its bump stop); none = unlimited", NULL },
	{ "strut-max", P_LIMIT, "mm", 1, 10000, G(lim.strut_max), "the strut's longest length C to C0 (its rebound stop); none = unlimited", NULL },
	{ "spring-min", P_LIMIT, "mm", 1, 10000, G(lim.spring_min), "the spring/damper's shortest length S to S0; none = unlimited", NULL },
	{ "spring-max", P_LIMIT, "mm", 1, 10000, G(lim.spring_max), "the spring/damper's longest length S to S0; none = unlimited", NULL },
};
PARAM_GROUP(stop_params, "stops", stops);
