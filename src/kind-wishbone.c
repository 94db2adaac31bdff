/* kind-wishbone.c - the double-wishbone topology driver.
 *
 * The upper ball joint C runs on a circle about the upper arm axis (F-G, or
 * the thesis's axis through C0 parallel to D-E) and keeps its distance from
 * A: a circle-sphere intersection in closed form, branch fixed at design.
 * The upright then turns about A-C until the tie rod closes (solve.c). */
#include "solve.h"

static enum solve_status dw_closure(const struct rig *r, vec3 A, int sig,
                                    double *co, double *si)
{
	const struct rig_dw *w = &r->u.dw;
	vec3 q = v3_sub(w->Cc, A);
	double a = 2 * v3_dot(q, w->r1), b = 2 * v3_dot(q, w->r2);
	double c = w->lac2 - v3_norm2(q) - v3_norm2(w->r1);
	return solve_cos_sin(a, b, c, sig, co, si) ? SOLVE_OK : SOLVE_UPPER_ARM;
}

static enum solve_status dw_setup(struct rig *r)
{
	struct rig_dw *w = &r->u.dw;
	const vec3 *p = r->g.pt;
	vec3 o = p[PT_C0];
	double c1 = -2, s1, c2 = -2, s2;

	w->n = r->uDE;
	if (geom_has(&r->g, PT_F)) {
		o = p[PT_F];
		w->n = v3_unit(v3_sub(p[PT_G], p[PT_F]));
	}
	w->Cc = v3_axpy(o, v3_dot(v3_sub(p[PT_C], o), w->n), w->n);
	w->r1 = v3_sub(p[PT_C], w->Cc);
	if (v3_norm(w->r1) < 1e-6)
		return SOLVE_BAD_GEOM;
	w->r2 = v3_cross(w->n, w->r1);
	w->lac2 = v3_norm2(v3_sub(p[PT_C], p[PT_A]));
	w->sig = 1;
	if (dw_closure(r, p[PT_A], 1, &c1, &s1) != SOLVE_OK)
		c1 = -2;
	w->sig = -1;
	if (dw_closure(r, p[PT_A], -1, &c2, &s2) != SOLVE_OK)
		c2 = -2;
	if (c1 < -1 && c2 < -1)
		return SOLVE_UPPER_ARM;
	w->sig = c1 >= c2 ? 1 : -1;
	return SOLVE_OK;
}

static enum solve_status dw_upright(const struct rig *r, struct chain *c)
{
	const struct rig_dw *w = &r->u.dw;
	double co, si;
	vec3 ac, b;

	if (dw_closure(r, c->A, w->sig, &co, &si) != SOLVE_OK)
		return SOLVE_UPPER_ARM;
	c->C = v3_add(w->Cc, v3_add(v3_scale(w->r1, co), v3_scale(w->r2, si)));
	c->upper_co = co;
	c->upper_si = si;
	ac = v3_sub(c->C, c->A);
	c->k = v3_unit(ac);
	b = v3_unit(r->bC);
	if (v3_dot(b, c->k) < -0.999999)
		return SOLVE_UPPER_ARM;
	c->Mc = m3_rot_between(b, c->k);
	c->Q = c->C;
	c->strut = c->dstrut = 0;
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
	double e1 = fabs(v3_dist(c->C, c->A) - sqrt(w->lac2));
	double e2 = fabs(v3_norm(rad) - v3_norm(w->r1));
	double e3 = fabs(v3_dot(rad, w->n));
	return dmax(e1, dmax(e2, e3));
}

const struct kind_ops kind_wishbone = {
	.name = "wishbone",
	.summary = "double wishbone: lower arm D-E-A, upper arm (F-G or C0) to C, tie rod B-B0",
	/* lower arm, upper arm, upright, tie rod, rack; two revolute, rack
	 * prismatic, B0 universal, A, B, C spherical (thesis section 3.5) */
	.bodies = 5, .revolute = 2, .prismatic = 1, .universal = 1, .spherical = 3,
	.setup = dw_setup,
	.upright = dw_upright,
	.rows = dw_rows,
	.residual = dw_residual,
};
