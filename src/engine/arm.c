/* arm.c - the arm + upright family: the chain at a lower-arm angle.
 *
 * The chain: theta places A on its circle about D-E; the topology driver
 * places the steering axis; the tie rod closes by a rotation psi about that
 * axis (a cos psi + b sin psi = c, branch fixed at design).  The upright's
 * angular velocity comes from the linear velocity constraints, which gives
 * d(contact patch z)/dtheta exactly, so the root-find on theta
 * (arm-solve.c) is a Newton iteration.  No I/O. */
#include "arm.h"

#include <string.h>

#include "patch.h"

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

int arm_rates(const struct rig *r, struct chain *c)
{
	if (!solve_omega(r, c))
		return 0;
	patch_rate(r->g.radius, c);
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

/* The strut's rate at A and dA (the kind's; NaN without a strut). */
static double strut_rate(const struct rig *r, const struct chain *c)
{
	return r->kind->strut_rate ? r->kind->strut_rate(r, c) : NAN;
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

enum solve_status arm_close(const struct rig *r, double theta, double rack, struct chain *c)
{
	double ct = cos(theta), st = sin(theta);
	enum solve_status s;

	c->theta = theta;
	c->ct = ct;
	c->st = st;
	c->dtheta = 1;
	c->A = theta == 0 ? r->g.pt[PT_A]
	                  : v3_add(r->A0, v3_add(v3_scale(r->rA1, ct), v3_scale(r->rA2, st)));
	c->ax = c->A;
	c->dA = v3_sub(v3_scale(r->rA2, ct), v3_scale(r->rA1, st));
	c->B0 = rack == 0 ? r->g.pt[PT_B0] : v3_axpy(r->g.pt[PT_B0], rack, v3(0, 1, 0));
	if ((s = close_chain(r, rack, c)) != SOLVE_OK)
		return s;
	c->dstrut = strut_rate(r, c);
	return patch_place(r->g.radius, c) ? SOLVE_OK : SOLVE_SINGULAR;
}

enum solve_status arm_chain(const struct rig *r, double theta, double rack,
                            struct chain *c)
{
	enum solve_status s = arm_close(r, theta, rack, c);

	if (s != SOLVE_OK)
		return s;
	return arm_rates(r, c) ? SOLVE_OK : SOLVE_SINGULAR;
}

/* Move a placed chain by a small lower-arm rotation d along its path: A
 * to its place on its circle, and the upright's points and rotation
 * carried with A and turned about it by the small rotation vector w (the
 * upright's own turn for d, omega d; the caller's estimate of it, or a
 * correction).  The error is of order |w|^2 times the link lengths: below
 * 1e-12 mm for |w| < 1e-7.  The cosine and sine of the new angle are the
 * old ones turned by d (cos d and sin d to within 1e-28 at that size),
 * not two more libm calls.  The contact patch is placed again; the
 * velocity state is left as it was (arm_rates). */
void arm_move(const struct rig *r, struct chain *c, double d, vec3 w)
{
	vec3 a0 = c->A;
	double cd = 1 - 0.5 * d * d, sd = d - d * d * d / 6;
	double ct = c->ct * cd - c->st * sd, st = c->st * cd + c->ct * sd;

	c->theta += d;
	c->ct = ct;
	c->st = st;
	c->A = v3_add(r->A0, v3_add(v3_scale(r->rA1, ct), v3_scale(r->rA2, st)));
	c->ax = c->A;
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
	c->dstrut = strut_rate(r, c);
	c->k = v3_unit(v3_sub(c->Q, c->A));
	patch_place(r->g.radius, c);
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
	r->a0 = p[PT_A];
	r->arm = 1;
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
	r->spin0 = patch_design_spin(&r->g);
	if (r->kind->setup(r, why) != SOLVE_OK)
		return SOLVE_BAD_GEOM;
	if ((s = pick_branch(r, why)) != SOLVE_OK)
		return s;
	if ((s = arm_chain(r, 0.0, 0.0, &c)) != SOLVE_OK)
		return s; /* solve_setup says which closure failed */
	r->T0 = c.T;
	r->k0 = c.dTz;
	r->reach = dmax(dmax(v3_norm(r->bB), v3_norm(r->bC)), v3_norm(r->bP) + r->g.radius);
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

