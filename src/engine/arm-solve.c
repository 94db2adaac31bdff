/* arm-solve.c - the arm + upright family: one pose from wheel and rack
 * travel, by the root-find on the lower-arm angle theta (arm.c has the
 * chain at an angle): a chord step from the last solutions along a sweep,
 * else Newton from a guess, else a scan and bisection.  Every solved pose
 * checks its own constraints.  No I/O. */
#include "arm.h"

#define TOL_TRAVEL 1e-10   /* mm: the root-find's target */
#define TOL_CHECK  1e-9    /* mm: the self-check on every solved pose */
#define TOL_EXACT  1e-12   /* mm: what the chord step leaves uncorrected */
#define THETA_MAX  1.5     /* rad: the lower arm stops short of +-86 deg */
#define MAX_STEP   0.1     /* rad: largest Newton step */
#define LINEAR_STEP 1e-7   /* rad: a last step this small moves the pose to first order */

static double link_err(vec3 a, vec3 b, double len)
{
	return fabs(v3_dist(a, b) - len);
}

/* Every solved pose checks its own joints and the requested travel. */
static enum solve_status self_check(const struct rig *r, const struct chain *c, double travel)
{
	double e = link_err(c->A, r->g.pt[PT_D], r->dAD);
	e = dmax(e, link_err(c->A, r->g.pt[PT_E], r->dAE));
	e = dmax(e, link_err(c->B, c->B0, r->l_tie));
	e = dmax(e, r->kind->residual(r, c));
	e = dmax(e, fabs(c->T.z - r->T0.z - travel));
	return e <= TOL_CHECK ? SOLVE_OK : SOLVE_CHECK;
}

static int same_sign(double a, double b) { return (a > 0) == (b > 0); }

/* Newton from a guess.  Returns OK, a closure failure, or SOLVE_LOCKUP when
 * it leaves the design's monotonic branch (the caller then scans). */
static enum solve_status newton(const struct rig *r, double travel, double rack,
                                double theta, struct chain *c)
{
	double last = 0;
	int have_last = 0;

	for (int it = 0; it < 40; it++) {
		enum solve_status s = arm_chain(r, theta, rack, c);
		double f, step;
		if (s != SOLVE_OK) {
			if (!have_last)
				return s;
			theta = 0.5 * (theta + last); /* back off towards the last good */
			continue;
		}
		f = c->T.z - r->T0.z - travel;
		if (!same_sign(c->dTz, r->k0))
			return SOLVE_LOCKUP;
		if (fabs(f) <= TOL_TRAVEL)
			return SOLVE_OK;
		step = -f / c->dTz;
		if (fabs(step) < LINEAR_STEP) { /* the velocity state of the moved pose, exactly */
			arm_move(r, c, step, v3_scale(c->omega, step));
			return arm_rates(r, c) ? SOLVE_OK : SOLVE_SINGULAR;
		}
		step = dmax(-MAX_STEP, dmin(MAX_STEP, step));
		last = theta;
		have_last = 1;
		theta += step;
		if (fabs(theta) > THETA_MAX)
			return SOLVE_LOCKUP;
	}
	return SOLVE_NO_CONVERGE;
}

/* Bisection on a bracket [lo, hi] of f, with f(lo) < 0 < f(hi) in the
 * direction of travel; finishes with Newton inside the bracket. */
static enum solve_status bisect(const struct rig *r, double travel, double rack,
                                double lo, double hi, struct chain *c)
{
	for (int it = 0; it < 200 && fabs(hi - lo) > 1e-15; it++) {
		double mid = 0.5 * (lo + hi), f;
		enum solve_status s = arm_chain(r, mid, rack, c);
		if (s != SOLVE_OK)
			return s;
		f = (c->T.z - r->T0.z - travel) * (r->k0 > 0 ? 1 : -1);
		if (fabs(f) <= TOL_TRAVEL)
			return same_sign(c->dTz, r->k0) ? SOLVE_OK : SOLVE_LOCKUP;
		if (f < 0)
			lo = mid;
		else
			hi = mid;
	}
	return SOLVE_NO_CONVERGE;
}

/* The robust path: march theta from design towards the travel until f
 * changes sign (then bisect), the mechanism fails to close, or the contact
 * patch turns back (lock-up). */
static enum solve_status scan(const struct rig *r, double travel, double rack,
                              struct chain *c)
{
	const double h = 0.01;
	enum solve_status s = arm_chain(r, 0.0, rack, c);
	double f0, dir, th = 0;

	if (s != SOLVE_OK)
		return s;
	f0 = c->T.z - r->T0.z - travel;
	if (fabs(f0) <= TOL_TRAVEL)
		return SOLVE_OK;
	dir = (f0 > 0) == (r->k0 > 0) ? -1.0 : 1.0;
	while (fabs(th) < THETA_MAX) {
		double f;
		th += dir * h;
		if ((s = arm_chain(r, th, rack, c)) != SOLVE_OK)
			return s;
		if (!same_sign(c->dTz, r->k0))
			return SOLVE_LOCKUP;
		f = c->T.z - r->T0.z - travel;
		if ((f > 0) != (f0 > 0))
			return dir > 0 ? bisect(r, travel, rack, th - h, th, c)
			               : bisect(r, travel, rack, th, th + h, c);
	}
	return SOLVE_LOCKUP;
}

/* The cubic Hermite through the last two solutions and their slopes, at
 * travel: the angle, and its slope in *slope.  0 (and nothing set) if
 * the warm start does not have it: fewer than two solutions at this rack,
 * or travel more than four of the last steps away. */
static int hermite(const struct solve_warm *w, double travel, double rack, double *theta,
                   double *slope)
{
	double h = w->travel - w->travel2, u, u2, u3;

	if (w->valid < 2 || rack != w->rack || !(fabs(h) > 1e-9) ||
	    fabs(travel - w->travel) > 4 * fabs(h))
		return 0;
	u = (travel - w->travel2) / h; /* 1 at the last point */
	u2 = u * u;
	u3 = u2 * u;
	*theta = (2 * u3 - 3 * u2 + 1) * w->theta2 + (u3 - 2 * u2 + u) * h * w->slope2 +
	         (-2 * u3 + 3 * u2) * w->theta + (u3 - u2) * h * w->slope;
	*slope = (6 * u2 - 6 * u) * (w->theta2 - w->theta) / h + (3 * u2 - 4 * u + 1) * w->slope2 +
	         (3 * u2 - 2 * u) * w->slope;
	return 1;
}

/* The starting angle: the Hermite's, when the rack is the same (then
 * Newton usually starts within the tolerance); else along the last slope. */
static double guess_theta(const struct rig *r, double travel, double rack,
                          const struct solve_warm *w)
{
	double theta, slope;

	if (travel == 0 && rack == 0)
		return 0; /* the design: a root by construction (T0 is its patch) */
	if (!w || !w->valid)
		return travel / r->k0;
	if (hermite(w, travel, rack, &theta, &slope))
		return theta;
	return w->theta + (travel - w->travel) * w->slope;
}

/* The upright's angular velocity at travel, from the last three
 * solutions at this rack (the quadratic through them); 0 without them. */
static int omega_guess(const struct solve_warm *w, double travel, vec3 *om)
{
	double t1 = w->travel, t2 = w->travel2, t3 = w->travel3;
	double d12 = t1 - t2, d13 = t1 - t3, d23 = t2 - t3;

	if (w->valid < 3 || !(fabs(d12) > 1e-9 && fabs(d13) > 1e-9 && fabs(d23) > 1e-9))
		return 0;
	*om = v3_add(v3_add(v3_scale(w->omega, (travel - t2) * (travel - t3) / (d12 * d13)),
	                    v3_scale(w->omega2, -(travel - t1) * (travel - t3) / (d12 * d23))),
	             v3_scale(w->omega3, (travel - t1) * (travel - t2) / (d13 * d23)));
	return 1;
}

/* The chord step along a sweep: the chain is closed at the Hermite's
 * angle, which misses the travel by 1e-11 to 1e-6 mm; the Hermite's own
 * slope steps it onto the travel, and the upright's points move along
 * the angular velocity the last three solutions predict.  Only then is
 * the velocity state solved, once, at the moved pose.  What the
 * predictions missed (the angular velocity, by 1e-7 of itself; the slope,
 * by 1e-6) leaves the points off by under 1e-12 mm and the travel by
 * under 1e-12 mm, at round-off for most poses; when more (a few poses a
 * sweep), a last move by the velocity state's own angular velocity
 * corrects both, and the velocity state is solved again there.
 * SOLVE_NO_CONVERGE: not taken, or not within the tolerance; the caller
 * then runs Newton. */
static enum solve_status chord(const struct rig *r, double travel, double rack,
                               const struct solve_warm *w, struct chain *c)
{
	double theta, slope, f, d, f2, d2;
	vec3 om, miss;

	if (!hermite(w, travel, rack, &theta, &slope) || !omega_guess(w, travel, &om) ||
	    arm_close(r, theta, rack, c) != SOLVE_OK)
		return SOLVE_NO_CONVERGE;
	f = c->T.z - r->T0.z - travel;
	d = -f * slope;
	if (fabs(f) > TOL_TRAVEL) {
		if (!(fabs(d) < LINEAR_STEP))
			return SOLVE_NO_CONVERGE;
		arm_move(r, c, d, v3_scale(om, d));
	} else {
		d = 0;
	}
	if (!arm_rates(r, c) || !same_sign(c->dTz, r->k0))
		return SOLVE_NO_CONVERGE;
	f2 = c->T.z - r->T0.z - travel;
	d2 = -f2 / c->dTz;
	miss = v3_scale(v3_sub(c->omega, om), d);
	if (v3_norm(miss) * r->reach > TOL_EXACT || fabs(f2) > TOL_EXACT) { /* rare */
		if (!(fabs(d2) < LINEAR_STEP))
			return SOLVE_NO_CONVERGE;
		arm_move(r, c, d2, v3_axpy(miss, d2, c->omega));
		if (!arm_rates(r, c))
			return SOLVE_NO_CONVERGE;
		f2 = c->T.z - r->T0.z - travel;
	}
	return fabs(f2) <= TOL_TRAVEL ? SOLVE_OK : SOLVE_NO_CONVERGE;
}

static void keep_warm(struct solve_warm *w, const struct pose *p)
{
	if (w->valid && w->rack == p->rack && w->travel != p->travel) {
		w->travel3 = w->travel2;
		w->omega3 = w->omega2;
		w->theta2 = w->theta;
		w->travel2 = w->travel;
		w->slope2 = w->slope;
		w->omega2 = w->omega;
		w->valid = w->valid < 3 ? w->valid + 1 : 3;
	} else {
		w->valid = 1;
	}
	w->theta = p->c.theta;
	w->travel = p->travel;
	w->rack = p->rack;
	w->slope = 1.0 / p->c.dTz;
	w->omega = p->c.omega;
}

enum solve_status arm_solve(const struct rig *r, double travel, double rack,
                            struct solve_warm *warm, struct pose *out)
{
	enum solve_status s = SOLVE_NO_CONVERGE;

	if (warm && !(travel == 0 && rack == 0))
		s = chord(r, travel, rack, warm, &out->c);
	if (s == SOLVE_NO_CONVERGE) /* not taken, or not within the tolerance */
		s = newton(r, travel, rack, guess_theta(r, travel, rack, warm), &out->c);
	if (s != SOLVE_OK)
		s = scan(r, travel, rack, &out->c);
	if (s == SOLVE_OK)
		s = self_check(r, &out->c, travel);
	if (s == SOLVE_OK && warm)
		keep_warm(warm, out);
	return s;
}
