/* kind-wishbone.c - the double-wishbone topology driver.
 *
 * The upper ball joint C runs on a circle about the upper arm axis (F-G, or
 * the thesis's axis through C0 parallel to D-E) and keeps its distance from
 * A: a circle-sphere intersection in closed form, branch fixed at design.
 * The upright then turns about A-C until the tie rod closes (solve.c). */
#include "arm.h"
#include "equiv.h"
#include "loads.h"
#include "sketch.h"

#include <stddef.h>

/* The circle-sphere closure a cos zeta + b sin zeta = c for A. */
static void dw_coeffs(const struct rig *r, vec3 A, double abc[3])
{
	const struct rig_dw *w = &r->u.dw;
	vec3 q = v3_sub(w->Cc, A);
	abc[0] = 2 * v3_dot(q, w->r1);
	abc[1] = 2 * v3_dot(q, w->r2);
	abc[2] = w->lac2 - v3_norm2(q) - w->r1sq;
}

static enum solve_status dw_closure(const struct rig *r, vec3 A, int sig,
                                    double *co, double *si)
{
	double abc[3];
	dw_coeffs(r, A, abc);
	return solve_cos_sin(abc[0], abc[1], abc[2], sig, co, si) ? SOLVE_OK : SOLVE_UPPER_ARM;
}

static enum solve_status dw_setup(struct rig *r, const char **why)
{
	struct rig_dw *w = &r->u.dw;
	const vec3 *p = r->g.pt;
	vec3 o = p[PT_C0];
	double abc[3];

	w->n = r->uDE;
	if (geom_has(&r->g, PT_F)) {
		o = p[PT_F];
		w->n = v3_unit(v3_sub(p[PT_G], p[PT_F]));
	}
	w->Cc = v3_axpy(o, v3_dot(v3_sub(p[PT_C], o), w->n), w->n);
	w->r1 = v3_sub(p[PT_C], w->Cc);
	*why = "the upper arm does not reach C at design";
	if (v3_norm(w->r1) < 1e-6)
		return SOLVE_BAD_GEOM;
	w->r2 = v3_cross(w->n, w->r1);
	w->r1sq = v3_norm2(w->r1);
	w->r1len = v3_norm(w->r1);
	w->lac2 = v3_norm2(v3_sub(p[PT_C], p[PT_A]));
	w->lac = sqrt(w->lac2);
	w->ubC = v3_unit(r->bC);
	dw_coeffs(r, p[PT_A], abc);
	if (solve_branch(abc[0], abc[1], abc[2], &w->sig) < -1)
		return SOLVE_UPPER_ARM;
	*why = NULL;
	return SOLVE_OK;
}

static enum solve_status dw_upright(const struct rig *r, struct chain *c)
{
	const struct rig_dw *w = &r->u.dw;
	double co, si;
	vec3 ac;

	if (dw_closure(r, c->A, w->sig, &co, &si) != SOLVE_OK)
		return SOLVE_UPPER_ARM;
	c->C = v3_add(w->Cc, v3_add(v3_scale(w->r1, co), v3_scale(w->r2, si)));
	ac = v3_sub(c->C, c->A);
	c->k = v3_unit(ac);
	if (v3_dot(w->ubC, c->k) < -0.999999)
		return SOLVE_UPPER_ARM;
	c->Mc = m3_rot_between(w->ubC, c->k);
	c->Q = c->C;
	c->strut = NAN; /* no strut */
	return SOLVE_OK;
}

static void dw_rows(const struct rig *r, const struct chain *c, vec3 row[2], double rhs[2])
{
	const struct rig_dw *w = &r->u.dw;
	vec3 ac = v3_sub(c->C, c->A), rad = v3_sub(c->C, w->Cc);

	row[0] = v3_cross(ac, w->n);
	rhs[0] = -v3_dot(c->dA, w->n);
	row[1] = v3_cross(ac, rad);
	rhs[1] = -v3_dot(c->dA, rad);
}

static double dw_residual(const struct rig *r, const struct chain *c)
{
	const struct rig_dw *w = &r->u.dw;
	vec3 rad = v3_sub(c->C, w->Cc);
	double e1 = fabs(v3_dist(c->C, c->A) - w->lac);
	double e2 = fabs(v3_norm(rad) - w->r1len);
	double e3 = fabs(v3_dot(rad, w->n));
	return dmax(e1, dmax(e2, e3));
}

static void dw_upper_axis(const struct rig *r, vec3 *o, vec3 *n)
{
	*o = r->u.dw.Cc;
	*n = r->u.dw.n;
}

static int dw_upper_plane(const struct rig *r, const struct chain *c, vec3 *n, vec3 *q)
{
	const struct rig_dw *w = &r->u.dw;
	*n = v3_cross(w->n, v3_sub(c->C, w->Cc));
	*q = c->C;
	return 1;
}

/* The upper arm (loads.h): its two legs C-F and C-G, or, on a single
 * axis (through C0 along the rig's n), the two forces in the plane of C
 * and the axis, along the axis and along the arm's radius to C. */
static void dw_upper_loads(const struct rig *r, const struct chain *c, struct load_upper *u)
{
	const struct rig_dw *w = &r->u.dw;

	if (geom_has(&r->g, PT_F)) {
		u->dir[0] = v3_unit(v3_sub(r->g.pt[PT_F], c->C));
		u->dir[1] = v3_unit(v3_sub(r->g.pt[PT_G], c->C));
	} else {
		u->dir[0] = w->n;
		u->dir[1] = v3_unit(v3_sub(c->C, w->Cc));
	}
	u->at[0] = u->at[1] = c->C;
	u->has_spring = 0;
	u->strut = 0;
}

/* The legs' axial forces and the pickups F and G, or the single axis's
 * force and moment about C0. */
static void dw_upper_result(const struct rig *r, const struct chain *c, const struct load_upper *u,
                            const double x[2], double spring, int own_spring, struct loads *out)
{
	vec3 onc = v3_add(v3_scale(u->dir[0], x[0]), v3_scale(u->dir[1], x[1]));
	vec3 arm = v3_scale(onc, -1); /* the upright on the arm */

	(void)spring;
	(void)own_spring;
	out->joint[LJ_C] = arm;
	if (geom_has(&r->g, PT_F)) {
		out->member[LM_LEG_CF] = x[0];
		out->member[LM_LEG_CG] = x[1];
		out->joint[LJ_F] = v3_scale(u->dir[0], -x[0]);
		out->joint[LJ_G] = v3_scale(u->dir[1], -x[1]);
		return;
	}
	out->joint[LJ_UPPER] = arm;
	out->upper_moment = v3_scale(v3_cross(v3_sub(c->C, r->g.pt[PT_C0]), arm), 1e-3);
}

static const char *dw_check(const struct geom *g)
{
	const char *why;
	if (geom_has(g, PT_F) != geom_has(g, PT_G))
		return "upper arm axis needs both F and G (or neither)";
	if ((why = arm_check(g)) != NULL)
		return why;
	if (geom_has(g, PT_F) && v3_dist(g->pt[PT_F], g->pt[PT_G]) < 1e-6)
		return "upper arm pivots F and G coincide";
	return NULL;
}

/* Built from another kind (equiv.h): the upper arm of equiv_upper_arm. */
static const char *dw_equiv(const struct equiv_ctx *x, struct geom *dst)
{
	vec3 c, o, f, g;
	const char *why = equiv_upper_arm(x, &c, &o, &f, &g);

	if (why)
		return why;
	geom_set_point(dst, PT_C, c);
	geom_set_point(dst, PT_C0, o);
	geom_set_point(dst, PT_F, f);
	geom_set_point(dst, PT_G, g);
	return NULL;
}

/* The lower arm, and the upper arm: the triangle F-C-G and its axis;
 * without F and G, C to C0 and the axis through C0 parallel to D-E,
 * drawn over the lower arm's pivots' span (their feet on it). */
static void dw_sketch(const struct rig *r, const struct chain *c, struct sketch *s)
{
	const vec3 *p = r->g.pt;
	vec3 f, g, n = r->u.dw.n, o = p[PT_C0];
	int pf = PT_F, pg = PT_G;

	sketch_lower_arm(s);
	if (geom_has(&r->g, PT_F)) {
		f = p[PT_F];
		g = p[PT_G];
	} else {
		f = v3_axpy(o, v3_dot(v3_sub(p[PT_D], o), n), n);
		g = v3_axpy(o, v3_dot(v3_sub(p[PT_E], o), n), n);
		pf = pg = -1;
		sketch_add(s, SK_UPPER_ARM, c->C, PT_C, o, PT_C0);
	}
	sketch_add(s, SK_UPPER_ARM, f, pf, c->C, PT_C);
	sketch_add(s, SK_UPPER_ARM, g, pg, c->C, PT_C);
	sketch_add(s, SK_UPPER_ARM, f, pf, g, pg);
}

#define BIT(p) (1u << (p))
#define DW_REQUIRED (BIT(PT_A) | BIT(PT_B) | BIT(PT_C) | BIT(PT_C0) | BIT(PT_D) | \
                     BIT(PT_E) | BIT(PT_B0) | BIT(PT_P))

static const char *const dw_aliases[] = { "double-wishbone", "dw", NULL };

const struct kind kind_wishbone = {
	.name = "wishbone",
	.aliases = dw_aliases,
	.title = "double wishbone",
	.summary = "double wishbone: lower arm D-E-A, upper arm (F-G or C0) to C, tie rod B-B0",
	.used = DW_REQUIRED | BIT(PT_F) | BIT(PT_G) | KIND_ACCESSORY_POINTS,
	.required = DW_REQUIRED,
	.chassis = BIT(PT_D) | BIT(PT_E) | BIT(PT_C0) | BIT(PT_F) | BIT(PT_G) | KIND_ACCESSORY_CHASSIS,
	.own = BIT(PT_C) | BIT(PT_C0) | BIT(PT_F) | BIT(PT_G),
	.point_summary = {
		[PT_A] = "lower ball joint",
		[PT_B] = "tie-rod outer (on the upright)",
		[PT_C] = "upper ball joint",
		[PT_C0] = "point on the upper arm pivot axis",
		[PT_D] = "lower arm chassis pivot",
		[PT_E] = "lower arm chassis pivot",
		[PT_F] = "upper arm chassis pivot (optional, with G)",
		[PT_G] = "upper arm chassis pivot (optional, with F)",
		[PT_B0] = "tie-rod inner (on the rack)",
		[PT_P] = "wheel centre",
	},
	.axis_top = PT_C,
	.steers = 1,
	.check = dw_check,
	ARM_FAMILY,
	.top_on_upright = 1,
	.upper_plane = dw_upper_plane,
	.joints = (1u << JT_A) | (1u << JT_B) | (1u << JT_B0) | (1u << JT_C),
	.upper_axis = dw_upper_axis,
	/* lower arm, upper arm, upright, tie rod, rack; two revolute, rack
	 * prismatic, B0 universal, A, B, C spherical (thesis section 3.5) */
	.bodies = 5, .revolute = 2, .prismatic = 1, .universal = 1, .spherical = 3,
	.setup = dw_setup,
	.upright = dw_upright,
	.rows = dw_rows,
	.residual = dw_residual,
	.upper_loads = dw_upper_loads,
	.upper_result = dw_upper_result,
	.equiv = dw_equiv,
	.sketch = dw_sketch,
};
