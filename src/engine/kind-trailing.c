/* kind-trailing.c - the trailing arm: the wheel carrier is one arm
 * turning about an axis through D straight across the car (along y of
 * the hard-point frame), so the wheel moves in a plane parallel to the
 * centre plane: camber and toe stay as they are over the travel, the
 * wheelbase changes with it.  A rear axle: no rack, no steering axis
 * (swing.h).  No I/O. */
#include "sketch.h"
#include "swing.h"

#include <stddef.h>

static enum solve_status ta_setup(struct rig *r, const char **why)
{
	r->u.sw.o = r->g.pt[PT_D];
	r->u.sw.a = v3(0, 1, 0);
	(void)why;
	return SOLVE_OK;
}

static const char *ta_check(const struct geom *g)
{
	vec3 d = v3_sub(g->pt[PT_P], g->pt[PT_D]);

	if (hypot(d.x, d.z) < 1e-6)
		return "the wheel centre P lies on the arm's axis (across the car through D)";
	return NULL;
}

/* The arm from its pivot D to the wheel centre, and the pivot's axis
 * across the car, as wide as the tyre. */
static void ta_sketch(const struct rig *r, const struct chain *c, struct sketch *s)
{
	vec3 d = r->g.pt[PT_D], half = v3(0, 0.5 * s->width, 0);

	(void)c;
	sketch_link(s, SK_ARM, PT_D, PT_P);
	sketch_add(s, SK_ARM, v3_sub(d, half), -1, v3_add(d, half), -1);
}

#define BIT(p) (1u << (p))
#define TA_POINTS (BIT(PT_D) | BIT(PT_P))

static const char *const ta_aliases[] = { "trailing-arm", NULL };

const struct kind kind_trailing = {
	.name = "trailing",
	.aliases = ta_aliases,
	.title = "trailing arm",
	.summary = "trailing arm: the wheel carrier turns about the body axis through D across the car",
	.used = TA_POINTS | KIND_ACCESSORY_POINTS,
	.required = TA_POINTS,
	.chassis = BIT(PT_D) | KIND_ACCESSORY_CHASSIS,
	.own = 0,
	.point_summary = {
		[PT_D] = "arm pivot on the body: the arm turns about the line through D along y",
		[PT_P] = "wheel centre",
	},
	.axis_top = KIND_NO_AXIS,
	.steers = 0,
	.pivot = 1,
	.check = ta_check,
	SWING_FAMILY,
	.setup = ta_setup,
	.sketch = ta_sketch,
	/* the arm with the wheel carrier, one revolute joint across the car */
	.bodies = 1, .revolute = 1, .prismatic = 0, .universal = 0, .spherical = 0,
};
