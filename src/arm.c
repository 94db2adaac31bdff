/* arm.c - the arm + upright family: one pose from wheel and rack travel.
 *
 * The chain: theta places A on its circle about D-E; the topology driver
 * places the steering axis; the tie rod closes by a rotation psi about that
 * axis (a cos psi + b sin psi = c, branch fixed at design).  The upright's
 * angular velocity comes from the linear velocity constraints, which gives
 * d(contact patch z)/dtheta exactly, so the root-find on theta is a Newton
 * iteration.  Every solved pose checks its own constraints.  No I/O. */
#include "arm.h"

#include <string.h>

#define TOL_TRAVEL 1e-10   /* mm: the root-find's target */
#define TOL_CHECK  1e-9    /* mm: the self-check on every solved pose */
#define THETA_MAX  1.5     /* rad: the lower arm stops short of +-86 deg */
#define MAX_STEP   0.1     /* rad: largest Newton step */
#define LINEAR_STEP 1e-7   /* rad: a last step this small moves the pose to first order */

int solve_cos_sin(double a, double b, double c, int sig, double *co, double *si)
{
	double rho2 = a * a + b * b, disc = rho2 - c * c, sq;

	if (!(rho2 > 1e-300) || !(disc >= 0))
		return 0;
	sq = sig * sqrt(disc);
	*co = (a * c - b * sq) / rho2;
	*si = (b * c + a * sq) / rho2;
	return 1;
}

double solve_branch(double a, double b, double c, int *sig)
{
	double co[2] = { -2, -2 }, si;
	for (int i = 0; i < 2; i++)
		if (!solve_cos_sin(a, b, c, i ? -1 : 1, &co[i], &si))
			co[i] = -2;
	*sig = co[0] >= co[1] ? 1 : -1;
	return dmax(co[0], co[1]);
}

/* Tie-rod closure: the coefficients of a cos psi + b sin psi = c. */
static void tie_coeffs(const struct rig *r, const struct chain *c, double abc[3])
{
	vec3 v = m3_apply(c->Mc, r->bB);
	vec3 vpar = v3_scale(c->k, v3_dot(v, c->k));
	vec3 p = v3_sub(v, vpar), q = v3_sub(v3_add(c->A, vpar), c->B0);

	abc[0] = 2 * v3_dot(q, p);
	abc[1] = 2 * v3_dot(q, v3_cross(c->k, p));
	abc[2] = r->l_tie2 - v3_norm2(q) - v3_norm2(p);
}

static enum solve_status close_tie_rod(const struct rig *r, struct chain *c)
{
	double abc[3], co, si;

	tie_coeffs(r, c, abc);
	if (!solve_cos_sin(abc[0], abc[1], abc[2], r->sig_tie, &co, &si))
		return SOLVE_TIE_ROD;
	c->M = m3_mul(m3_rot_cs(c->k, co, si), c->Mc);
	return SOLVE_OK;
}

/* Contact patch: the lowest point of the tyre circle. */
static int place_patch(const struct rig *r, struct chain *c, vec3 *n, double *mlen)
{
	vec3 m = v3_axpy(v3(0, 0, -1), c->spin.z, c->spin);
	*mlen = v3_norm(m);
	if (!(*mlen > 1e-9))
		return 0;
	*n = v3_scale(m, 1.0 / *mlen);
	c->T = v3_axpy(c->P, r->g.radius, *n);
	return 1;
}

/* Upright angular velocity per unit theta from three constraint rows. */
static int solve_omega(const struct rig *r, struct chain *c)
{
	vec3 row[3], x;
	double rhs[3], det;

	r->kind->rows(r, c, row, rhs);
	row[2] = v3_cross(v3_sub(c->B, c->A), v3_sub(c->B, c->B0));
	rhs[2] = -v3_dot(c->dA, v3_sub(c->B, c->B0));
	x = v3_cross(row[1], row[2]);
	det = v3_dot(row[0], x);
	if (!(det * det > 1e-24 * v3_norm2(row[0]) * v3_norm2(row[1]) * v3_norm2(row[2])))
		return 0;
	c->omega = v3_scale(v3_add(v3_add(v3_scale(x, rhs[0]),
	                                  v3_scale(v3_cross(row[2], row[0]), rhs[1])),
	                           v3_scale(v3_cross(row[0], row[1]), rhs[2])), 1.0 / det);
	return 1;
}

static void patch_rate(const struct rig *r, struct chain *c, vec3 n, double mlen)
{
	vec3 dP = v3_add(c->dA, v3_cross(c->omega, v3_sub(c->P, c->A)));
	vec3 ds = v3_cross(c->omega, c->spin);
	vec3 dm = v3_add(v3_scale(c->spin, ds.z), v3_scale(ds, c->spin.z));
	vec3 dn = v3_scale(v3_axpy(dm, -v3_dot(n, dm), n), 1.0 / mlen);
	c->dT = v3_axpy(dP, r->g.radius, dn);
	c->dTz = c->dT.z;
}

/* The contact patch and the velocity state of placed points. */
static int chain_rates(const struct rig *r, struct chain *c)
{
	double mlen;
	vec3 n;

	if (!place_patch(r, c, &n, &mlen) || !solve_omega(r, c))
		return 0;
	patch_rate(r, c, n, mlen);
	return 1;
}

/* The design itself (theta = 0, rack = 0): the closures there hold by
 * construction, with the upright unrotated, so the chain is the design's
 * own points and M = I exactly, not the closures' rounding of them (which
 * would report camber or track residues of 1e-14 at design). */
static void design_pose(const struct rig *r, struct chain *c)
{
	const vec3 *p = r->g.pt;

	c->M = m3_identity();
	c->Mc = c->M;
	c->B = p[PT_B];
	c->C = p[PT_C];
	c->P = p[PT_P];
	c->spin = r->spin0;
	if (r->kind->top_on_upright) {
		c->Q = c->C;
		c->k = v3_unit(v3_sub(c->Q, c->A));
	}
}

/* Place the upright, close the tie rod, and move the body points. */
static enum solve_status close_chain(const struct rig *r, double rack, struct chain *c)
{
	enum solve_status s;

	if ((s = r->kind->upright(r, c)) != SOLVE_OK)
		return s;
	if (c->theta == 0 && rack == 0) {
		design_pose(r, c);
		return SOLVE_OK;
	}
	if ((s = close_tie_rod(r, c)) != SOLVE_OK)
		return s;
	c->B = v3_add(c->A, m3_apply(c->M, r->bB));
	c->C = v3_add(c->A, m3_apply(c->M, r->bC));
	c->P = v3_add(c->A, m3_apply(c->M, r->bP));
	c->spin = m3_apply(c->M, r->spin0);
	return SOLVE_OK;
}

enum solve_status arm_chain(const struct rig *r, double theta, double rack,
                            struct chain *c)
{
	double ct = cos(theta), st = sin(theta);
	enum solve_status s;

	c->theta = theta;
	c->ct = ct;
	c->st = st;
	c->A = theta == 0 ? r->g.pt[PT_A]
	                  : v3_add(r->A0, v3_add(v3_scale(r->rA1, ct), v3_scale(r->rA2, st)));
	c->dA = v3_sub(v3_scale(r->rA2, ct), v3_scale(r->rA1, st));
	c->B0 = rack == 0 ? r->g.pt[PT_B0] : v3_axpy(r->g.pt[PT_B0], rack, v3(0, 1, 0));
	if ((s = close_chain(r, rack, c)) != SOLVE_OK)
		return s;
	return chain_rates(r, c) ? SOLVE_OK : SOLVE_SINGULAR;
}

/* Move a solved chain by a tiny lower-arm rotation d along its own
 * velocities.  The error is of order d^2 times the link lengths: below
 * 1e-12 mm for |d| < LINEAR_STEP, far under the self-check's tolerance,
 * and it saves the closures of the last chain evaluation of most poses in
 * a sweep.  The velocity state is then solved again at the moved points,
 * so the instant centres (velocity.c) are those of the pose itself.  The
 * cosine and sine of the new angle are the old ones turned by d (cos d and
 * sin d to within 1e-28 at that size), not two more libm calls. */
static void chain_advance(const struct rig *r, struct chain *c, double d)
{
	vec3 w = v3_scale(c->omega, d), a0 = c->A;
	double cd = 1 - 0.5 * d * d, sd = d - d * d * d / 6;
	double ct = c->ct * cd - c->st * sd, st = c->st * cd + c->ct * sd;

	c->theta += d;
	c->ct = ct;
	c->st = st;
	c->A = v3_add(r->A0, v3_add(v3_scale(r->rA1, ct), v3_scale(r->rA2, st)));
	c->dA = v3_sub(v3_scale(r->rA2, ct), v3_scale(r->rA1, st));
#define MOVE(X) (X) = v3_add(v3_add((X), v3_sub(c->A, a0)), v3_cross(w, v3_sub((X), a0)))
	MOVE(c->B);
	MOVE(c->C);
	MOVE(c->P);
	c->spin = v3_add(c->spin, v3_cross(w, c->spin));
	c->M.c0 = v3_add(c->M.c0, v3_cross(w, c->M.c0));
	c->M.c1 = v3_add(c->M.c1, v3_cross(w, c->M.c1));
	c->M.c2 = v3_add(c->M.c2, v3_cross(w, c->M.c2));
	if (r->kind->top_on_upright)
		MOVE(c->Q);
#undef MOVE
	c->strut += d * c->dstrut;
	c->k = v3_unit(v3_sub(c->Q, c->A));
	chain_rates(r, c); /* the velocity state of the moved pose, exactly */
}

/* Spin axis at design: outward, turned by static toe (in) and camber. */
static vec3 design_spin(const struct geom *g)
{
	double t = g->toe0 * M_PI / 180, cam = g->camber0 * M_PI / 180;
	vec3 h = v3_add(v3_scale(geom_out(g), cos(t)), v3_scale(geom_fwd(g), sin(t)));
	return v3_axpy(v3_scale(h, cos(cam)), -sin(cam), v3(0, 0, 1));
}

static enum solve_status setup_arm(struct rig *r, const char **why)
{
	const vec3 *p = r->g.pt;

	r->uDE = v3_unit(v3_sub(p[PT_E], p[PT_D]));
	r->A0 = v3_axpy(p[PT_D], v3_dot(v3_sub(p[PT_A], p[PT_D]), r->uDE), r->uDE);
	r->rA1 = v3_sub(p[PT_A], r->A0);
	if (v3_norm(r->rA1) < 1e-6) {
		*why = "A lies on the lower arm axis D-E";
		return SOLVE_BAD_GEOM;
	}
	r->rA2 = v3_cross(r->uDE, r->rA1);
	r->bB = v3_sub(p[PT_B], p[PT_A]);
	r->bC = v3_sub(p[PT_C], p[PT_A]);
	r->bP = v3_sub(p[PT_P], p[PT_A]);
	r->l_tie2 = v3_norm2(v3_sub(p[PT_B], p[PT_B0]));
	r->l_tie = sqrt(r->l_tie2);
	r->dAD = v3_dist(p[PT_A], p[PT_D]);
	r->dAE = v3_dist(p[PT_A], p[PT_E]);
	return SOLVE_OK;
}

/* Pick the tie-rod branch that closes the design itself (psi = 0). */
static enum solve_status pick_branch(struct rig *r, const char **why)
{
	struct chain c;
	double abc[3];

	memset(&c, 0, sizeof c);
	c.A = r->g.pt[PT_A];
	c.B0 = r->g.pt[PT_B0];
	if (r->kind->upright(r, &c) != SOLVE_OK) {
		*why = "the design itself does not assemble";
		return SOLVE_BAD_GEOM;
	}
	tie_coeffs(r, &c, abc);
	if (solve_branch(abc[0], abc[1], abc[2], &r->sig_tie) < 1 - 1e-9) {
		*why = "the tie rod does not close at design";
		return SOLVE_BAD_GEOM;
	}
	return SOLVE_OK;
}

/* The family's part of solve_setup: the chain at design, its branches
 * and the patch rate that orients the root-find. */
enum solve_status arm_prepare(struct rig *r, const char **why)
{
	struct chain c;
	enum solve_status s;

	if ((s = setup_arm(r, why)) != SOLVE_OK)
		return s;
	r->spin0 = design_spin(&r->g);
	if (r->kind->setup(r, why) != SOLVE_OK)
		return SOLVE_BAD_GEOM;
	if ((s = pick_branch(r, why)) != SOLVE_OK)
		return s;
	if ((s = arm_chain(r, 0.0, 0.0, &c)) != SOLVE_OK)
		return s; /* solve_setup says which closure failed */
	r->T0 = c.T;
	r->k0 = c.dTz;
	if (!(fabs(r->k0) > 1e-6)) {
		*why = "the contact patch does not rise with the lower arm";
		return SOLVE_BAD_GEOM;
	}
	return SOLVE_OK;
}

static int near(vec3 a, vec3 b) { return v3_dist(a, b) < 1e-6; }

const char *arm_check(const struct geom *g)
{
	const vec3 *p = g->pt;
	if (near(p[PT_D], p[PT_E]))
		return "lower arm pivots D and E coincide";
	if (near(p[PT_B], p[PT_B0]))
		return "tie-rod ends B and B0 coincide";
	if (near(p[PT_A], p[PT_C]))
		return "points A and C coincide";
	return NULL;
}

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
		if (fabs(step) < LINEAR_STEP) {
			chain_advance(r, c, step);
			return SOLVE_OK;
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

/* The starting angle: the cubic Hermite through the last two solutions
 * and their slopes, extrapolated, when the rack is the same (then Newton
 * usually starts within the tolerance); else along the last slope. */
static double guess_theta(const struct rig *r, double travel, double rack,
                          const struct solve_warm *w)
{
	double h, u;

	if (travel == 0 && rack == 0)
		return 0; /* the design: a root by construction (T0 is its patch) */
	if (!w || !w->valid)
		return travel / r->k0;
	h = w->travel - w->travel2;
	if (w->valid < 2 || rack != w->rack || !(fabs(h) > 1e-9) ||
	    fabs(travel - w->travel) > 4 * fabs(h))
		return w->theta + (travel - w->travel) * w->slope;
	u = (travel - w->travel2) / h; /* 1 at the last point */
	{
		double u2 = u * u, u3 = u2 * u;
		double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u;
		double h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
		return h00 * w->theta2 + h10 * h * w->slope2 + h01 * w->theta + h11 * h * w->slope;
	}
}

static void keep_warm(struct solve_warm *w, const struct pose *p)
{
	if (w->valid && w->rack == p->rack && w->travel != p->travel) {
		w->theta2 = w->theta;
		w->travel2 = w->travel;
		w->slope2 = w->slope;
		w->valid = 2;
	} else {
		w->valid = 1;
	}
	w->theta = p->c.theta;
	w->travel = p->travel;
	w->rack = p->rack;
	w->slope = 1.0 / p->c.dTz;
}

enum solve_status arm_solve(const struct rig *r, double travel, double rack,
                            struct solve_warm *warm, struct pose *out)
{
	enum solve_status s;

	s = newton(r, travel, rack, guess_theta(r, travel, rack, warm), &out->c);
	if (s != SOLVE_OK)
		s = scan(r, travel, rack, &out->c);
	if (s == SOLVE_OK)
		s = self_check(r, &out->c, travel);
	if (s == SOLVE_OK && warm)
		keep_warm(warm, out);
	return s;
}
