/* kind-semitrailing.c - the semi-trailing arm: the wheel carrier is one
 * arm turning about an axis D-E of the body that is inclined both in plan
 * (swept from the transverse) and in elevation.  The wheel camber and toe
 * change because the axis is not across the car: a rotation theta about
 * the axis turns the spin axis with it (swing.h).  A rear axle: no rack,
 * no steering axis.  No I/O. */
#include "sketch.h"
#include "swing.h"

#include <stddef.h>

static enum solve_status st_setup(struct rig *r, const char **why)
{
	const vec3 *p = r->g.pt;

	r->u.sw.o = p[PT_D];
	r->u.sw.a = v3_unit(v3_sub(p[PT_E], p[PT_D]));
	(void)why; /* the checks have excluded a degenerate axis */
	return SOLVE_OK;
}

static const char *st_check(const struct geom *g)
{
	const vec3 *p = g->pt;
	vec3 a;

	if (v3_dist(p[PT_D], p[PT_E]) < 1e-6)
		return "arm pivots D and E coincide";
	a = v3_unit(v3_sub(p[PT_E], p[PT_D]));
	if (v3_norm(v3_cross(v3_sub(p[PT_P], p[PT_D]), a)) < 1e-6)
		return "the wheel centre P lies on the arm's axis D-E";
	return NULL;
}

/* The arm: its axis D-E and the triangle to the wheel centre. */
static void st_sketch(const struct rig *r, const struct chain *c, struct sketch *s)
{
	(void)r;
	(void)c;
	sketch_link(s, SK_ARM, PT_D, PT_E);
	sketch_link(s, SK_ARM, PT_D, PT_P);
	sketch_link(s, SK_ARM, PT_E, PT_P);
}

#define BIT(p) (1u << (p))
#define ST_POINTS (BIT(PT_D) | BIT(PT_E) | BIT(PT_P))

static const char *const st_aliases[] = { "semi-trailing", "semi-trailing-arm", NULL };

const struct kind kind_semitrailing = {
	.name = "semitrailing",
	.aliases = st_aliases,
	.title = "semi-trailing arm",
	.summary = "semi-trailing arm: the wheel carrier turns about the inclined body axis D-E",
	.used = ST_POINTS | KIND_ACCESSORY_POINTS,
	.required = ST_POINTS,
	.chassis = BIT(PT_D) | BIT(PT_E) | KIND_ACCESSORY_CHASSIS,
	.own = 0,
	.point_summary = {
		[PT_D] = "arm pivot on the body (inboard end of the axis D-E)",
		[PT_E] = "arm pivot on the body (outboard end of the axis D-E)",
		[PT_P] = "wheel centre",
	},
	.axis_top = KIND_NO_AXIS,
	.steers = 0,
	.pivot = 1,
	.check = st_check,
	SWING_FAMILY,
	.setup = st_setup,
	.sketch = st_sketch,
	/* the arm with the wheel carrier, one revolute joint about D-E */
	.bodies = 1, .revolute = 1, .prismatic = 0, .universal = 0, .spherical = 0,
};
