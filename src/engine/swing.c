/* swing.c - the swing-arm family: one arm about a fixed axis (swing.h). */
#include "swing.h"

#include <string.h>

#include "patch.h"

#define TOL_TRAVEL 1e-10   /* mm: the root-find's target */
#define TOL_CHECK  1e-9    /* mm: the self-check on every solved pose */
#define THETA_MAX  1.5     /* rad: the arm stops short of +-86 deg */
#define MAX_STEP   0.1     /* rad: largest Newton step */
#define SCAN_STEP  0.01    /* rad: the scan's step */

static const vec3 no_axis = { NAN, NAN, NAN };

enum solve_status swing_chain(const struct rig *r, double theta, struct chain *c)
{
	const struct rig_sw *w = &r->u.sw;
	double ct = cos(theta), st = sin(theta);

	c->theta = theta;
	c->ct = ct;
	c->st = st;
	c->dtheta = 1;
	c->M = theta == 0 ? m3_identity() : m3_rot_cs(w->a, ct, st);
	c->Mc = c->M;
	c->A = w->o;
	c->dA = v3(0, 0, 0);
	c->omega = w->a;
	c->P = theta == 0 ? r->g.pt[PT_P] : v3_add(w->o, m3_apply(c->M, r->bP));
	c->spin = theta == 0 ? r->spin0 : m3_apply(c->M, r->spin0);
	c->B = c->C = c->B0 = c->P; /* no tie rod, no upper joint: the wheel centre stands in */
	c->k = c->ax = c->Q = no_axis;
	c->strut = c->dstrut = NAN;
	if (!patch_place(r->g.radius, c))
		return SOLVE_SINGULAR;
	patch_rate(r->g.radius, c);
	return SOLVE_OK;
}

/* The arm turns about the axis: each point keeps its distance from it
 * and its place along it; the spin axis keeps its angle to it. */
static enum solve_status self_check(const struct rig *r, const struct chain *c, double travel)
{
	const struct rig_sw *w = &r->u.sw;
	vec3 p = v3_sub(c->P, w->o);
	double e = fabs(c->T.z - r->T0.z - travel);

	e = dmax(e, fabs(v3_dot(p, w->a) - v3_dot(r->bP, w->a)));
	e = dmax(e, fabs(v3_norm(v3_cross(p, w->a)) - v3_norm(v3_cross(r->bP, w->a))));
	e = dmax(e, fabs(v3_dot(c->spin, w->a) - v3_dot(r->spin0, w->a)) * r->reach);
	return e <= TOL_CHECK ? SOLVE_OK : SOLVE_CHECK;
}

static int same_sign(double a, double b) { return (a > 0) == (b > 0); }

static enum solve_status newton(const struct rig *r, double travel, double theta, struct chain *c)
{
	for (int it = 0; it < 40; it++) {
		double f, step;
		if (fabs(theta) > THETA_MAX || swing_chain(r, theta, c) != SOLVE_OK ||
		    !same_sign(c->dTz, r->k0))
			return SOLVE_LOCKUP;
		f = c->T.z - r->T0.z - travel;
		if (fabs(f) <= TOL_TRAVEL)
			return SOLVE_OK;
		step = dmax(-MAX_STEP, dmin(MAX_STEP, -f / c->dTz));
		theta += step;
	}
	return SOLVE_NO_CONVERGE;
}

/* March from the design towards the travel until f changes sign, then
 * bisect; the patch turning back is a lock-up. */
static enum solve_status scan(const struct rig *r, double travel, struct chain *c)
{
	double dir = (travel > 0) == (r->k0 > 0) ? 1.0 : -1.0, lo = 0, th = 0;

	while (fabs(th) < THETA_MAX) {
		double f;
		th += dir * SCAN_STEP;
		if (swing_chain(r, th, c) != SOLVE_OK || !same_sign(c->dTz, r->k0))
			return SOLVE_LOCKUP;
		f = c->T.z - r->T0.z - travel;
		if ((f > 0) == (travel > 0) || f == 0) {
			double a = lo, b = th;
			for (int it = 0; it < 200 && fabs(b - a) > 1e-15; it++) {
				double mid = 0.5 * (a + b), fm;
				swing_chain(r, mid, c);
				fm = c->T.z - r->T0.z - travel;
				if (fabs(fm) <= TOL_TRAVEL)
					return SOLVE_OK;
				if ((fm > 0) == (travel > 0))
					b = mid;
				else
					a = mid;
			}
			return SOLVE_NO_CONVERGE;
		}
		lo = th;
	}
	return SOLVE_LOCKUP;
}

/* The start: along the last solution's slope, else the design's. */
static double guess(const struct rig *r, double travel, const struct solve_warm *w)
{
	if (!w || !w->valid)
		return travel / r->k0;
	return w->theta + (travel - w->travel) * w->slope;
}

enum solve_status swing_solve(const struct rig *r, double travel, double rack,
                              struct solve_warm *warm, struct pose *out)
{
	enum solve_status s;

	(void)rack; /* solve_pose refuses rack travel: the axle has no rack */
	s = travel == 0 ? swing_chain(r, 0, &out->c) : newton(r, travel, guess(r, travel, warm), &out->c);
	if (s != SOLVE_OK)
		s = scan(r, travel, &out->c);
	if (s == SOLVE_OK)
		s = self_check(r, &out->c, travel);
	if (s == SOLVE_OK && warm) {
		warm->valid = 1;
		warm->theta = out->c.theta;
		warm->travel = travel;
		warm->rack = 0;
		warm->slope = 1.0 / out->c.dTz;
	}
	return s;
}

enum solve_status swing_prepare(struct rig *r, const char **why)
{
	struct chain c;

	memset(&c, 0, sizeof c);
	if (r->kind->setup(r, why) != SOLVE_OK)
		return SOLVE_BAD_GEOM;
	r->a0 = r->u.sw.o;
	r->uDE = r->u.sw.a;
	r->arm = 1; /* the arm is the upright: mount.h's arm and upright are one body */
	r->bP = v3_sub(r->g.pt[PT_P], r->u.sw.o);
	r->spin0 = patch_design_spin(&r->g);
	r->reach = v3_norm(r->bP) + r->g.radius;
	if (swing_chain(r, 0, &c) != SOLVE_OK) {
		*why = "the wheel's spin axis is vertical at design";
		return SOLVE_BAD_GEOM;
	}
	r->T0 = c.T;
	r->k0 = c.dTz;
	if (!(fabs(r->k0) > 1e-6)) {
		*why = "the contact patch does not rise as the arm turns (the wheel is on the arm's axis)";
		return SOLVE_BAD_GEOM;
	}
	return SOLVE_OK;
}
