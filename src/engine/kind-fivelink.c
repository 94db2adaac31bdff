/* kind-fivelink.c - the five-link topology: the upright held by five rods.
 *
 * Each link is a rod with a ball joint at each end, one on the body and
 * one on the upright: D-A and E-A2 below, F-C and G-C2 above, and B0-B,
 * the tie rod (B0 on the rack) or, on an axle without a rack, the toe
 * link.  Without A2 the lower links meet at A and form the double
 * wishbone's lower arm about D-E; without C2 the upper ones meet at C and
 * form its upper arm about F-G: the double wishbone is the paired case.
 *
 * A pose is the upright's six coordinates (A and its rotation) from the
 * five lengths and the wheel travel, by Newton's method with the exact
 * Jacobian, warm-started along sweeps (the last solutions' velocity
 * states extrapolate the pose), and from the design along a path when
 * that fails.  The velocity state is the same Jacobian's solution per mm
 * of travel, and per mm of rack; the steering axis is the instant screw
 * axis of the steering motion with the virtual lower joint's height held
 * (Adams's "instant axis" method), which for paired links is A-C.  Every
 * solved pose checks every joint.  No I/O. */
#include "equiv.h"
#include "kind.h"
#include "lin.h"
#include "loads.h"
#include "patch.h"
#include "sketch.h"

#include <stddef.h>
#include <string.h>

#define TOL_NEWTON 1e-11  /* mm: the iteration's target, on the lengths and the travel */
#define TOL_CHECK  1e-9   /* mm: the self-check on every solved pose */
#define TOL_PIVOT  1e-11  /* a pivot this small (entries are near 1) is singular */
#define MAX_IT     16     /* Newton iterations from a prediction */
#define MAX_STEP   40.0   /* mm: the largest step of the scaled unknowns */
#define LAST_STEP  1e-9   /* mm: a step this small is the last, its Jacobian the pose's */
#define PATH_STEP  10.0   /* mm: travel or rack per step of the path from design */
#define PATH_HALVE 8      /* a step of the path halved this often at most */
#define MAX_DRIFT  0.3    /* rad: a solution turned further from its prediction is not trusted */

enum { L_LOW1, L_LOW2, L_UP1, L_UP2, L_TIE };

#define N 6 /* the unknowns: A (mm) and the rotation times the scale (mm) */

/* Link i's upright joint at a placed pose: A, C, B, or carried by M. */
static vec3 link_point(const struct rig *r, const struct chain *c, int i)
{
	const struct rig_ml *m = &r->u.ml;
	switch (m->at[i]) {
	case PT_A: return c->A;
	case PT_C: return c->C;
	case PT_B: return c->B;
	default: return v3_add(c->A, m3_apply(c->M, m->up[i]));
	}
}

/* The upright's points at c->A, c->M and its contact patch; 0 when the
 * spin axis is vertical. */
static int place(const struct rig *r, struct chain *c)
{
	c->B = v3_add(c->A, m3_apply(c->M, r->bB));
	c->C = v3_add(c->A, m3_apply(c->M, r->bC));
	c->P = v3_add(c->A, m3_apply(c->M, r->bP));
	c->spin = m3_apply(c->M, r->spin0);
	return patch_place(r->g.radius, c);
}

/* At a placed pose: the six residuals (mm; the five lengths and the
 * travel) and their Jacobian in the unknowns (dA, dphi scale), each
 * length row divided by the length, into lu's matrix. */
static void residuals(const struct rig *r, double travel, const struct chain *c, double f[N],
                      struct lin_lu *lu)
{
	const struct rig_ml *m = &r->u.ml;
	double is = 1.0 / m->scale, R = r->g.radius;
	vec3 s = c->spin, n = c->n, p = v3_sub(c->P, c->A), g = v3(s.y, -s.x, 0), row;

	for (int i = 0; i < ML_LINKS; i++) {
		vec3 x = link_point(r, c, i), d = v3_sub(x, i == L_TIE ? c->B0 : m->body[i]);
		vec3 u = v3_scale(d, m->ilen[i]), t = v3_scale(v3_cross(v3_sub(x, c->A), u), is);
		double *J = lin_row(lu, i);
		f[i] = 0.5 * (v3_norm2(d) - m->len2[i]) * m->ilen[i];
		J[0] = u.x, J[1] = u.y, J[2] = u.z;
		J[3] = t.x, J[4] = t.y, J[5] = t.z;
	}
	/* d(T.z): the wheel centre's rise, and R dn.z with n = m / |m|,
	 * m = -z + s.z s (patch.h), for a turn dphi: ds = dphi x s, and
	 * ds.z = dphi . g */
	row = v3_add(v3(p.y, -p.x, 0),
	             v3_scale(v3_axpy(v3_scale(g, 2 * s.z - n.z * v3_dot(n, s)), -n.z * s.z,
	                              v3_cross(s, n)), R / c->mlen));
	row = v3_scale(row, is);
	f[5] = c->T.z - r->T0.z - travel;
	{
		double *J = lin_row(lu, 5);
		J[0] = 0, J[1] = 0, J[2] = 1;
		J[3] = row.x, J[4] = row.y, J[5] = row.z;
	}
}

/* The residuals and the factored Jacobian at the placed pose c.  0 when
 * singular. */
static int linearize(const struct rig *r, double travel, const struct chain *c, double f[N],
                     struct lin_lu *lu)
{
	residuals(r, travel, c, f, lu);
	return lin_factor(lu, N, TOL_PIVOT);
}

/* The rotation by the vector w (rad), to second order: the Cayley form,
 * orthogonal exactly whatever w, applied to each column of M. */
static mat3 turn(vec3 w, mat3 M)
{
	vec3 q = v3_scale(w, 0.5);
	double a = 2.0 / (1.0 + v3_norm2(q));
#define TURN(v) v3_add((v), v3_scale(v3_add(v3_cross(q, (v)), v3_cross(q, v3_cross(q, (v)))), a))
	mat3 out = { TURN(M.c0), TURN(M.c1), TURN(M.c2) };
#undef TURN
	return out;
}

/* The upright's frame of its points A, C, P: along P - A, then C - A
 * made normal to it. */
static mat3 frame(vec3 a, vec3 c, vec3 p)
{
	vec3 e1 = v3_unit(v3_sub(p, a)), w = v3_sub(c, a);
	vec3 e2 = v3_unit(v3_axpy(w, -v3_dot(w, e1), e1));
	mat3 f = { e1, e2, v3_cross(e1, e2) };
	return f;
}

/* f times the transpose of g: the rotation taking frame g onto frame f. */
static mat3 rotation(mat3 f, mat3 g)
{
	mat3 t = { v3(g.c0.x, g.c1.x, g.c2.x), v3(g.c0.y, g.c1.y, g.c2.y), v3(g.c0.z, g.c1.z, g.c2.z) };
	return m3_mul(f, t);
}

static double max_abs(const double *f, int n)
{
	double e = 0;
	for (int i = 0; i < n; i++)
		e = dmax(e, fabs(f[i]));
	return e;
}

/* Move the pose by the Newton step of residuals f (the step in f). */
static void step(const struct rig *r, struct chain *c, const struct lin_lu *lu, double *f)
{
	double big;

	for (int i = 0; i < N; i++)
		f[i] = -f[i];
	lin_solve(lu, f);
	big = max_abs(f, N);
	if (big > MAX_STEP)
		for (int i = 0; i < N; i++)
			f[i] *= MAX_STEP / big;
	c->A = v3_add(c->A, v3(f[0], f[1], f[2]));
	c->M = turn(v3_scale(v3(f[3], f[4], f[5]), 1.0 / r->u.ml.scale), c->M);
}

/* Newton from the chain's A and M onto travel (B0 already in c).  On
 * success lu holds the Jacobian factored at the solution, or at a pose
 * LAST_STEP from it (the last step was that small: its error in the
 * velocity state is under 1e-11 of it, in the pose's points round-off). */
static enum solve_status converge(const struct rig *r, double travel, struct chain *c,
                                  struct lin_lu *lu)
{
	double f[N];

	for (int it = 0; it < MAX_IT; it++) {
		if (!place(r, c) || !linearize(r, travel, c, f, lu))
			return SOLVE_SINGULAR;
		if (max_abs(f, N) <= TOL_NEWTON)
			return SOLVE_OK;
		step(r, c, lu, f);
		if (max_abs(f, N) <= LAST_STEP)
			return place(r, c) ? SOLVE_OK : SOLVE_SINGULAR;
	}
	return SOLVE_NO_CONVERGE;
}

/* The upright's velocity state from the factored Jacobian: A's velocity
 * and the angular velocity per mm of travel (vA, w), and per mm of rack
 * at fixed travel (vr, wr). */
struct vel { vec3 vA, w, vr, wr; };

static void velocities(const struct rig *r, const struct chain *c, const struct lin_lu *lu,
                       struct vel *v)
{
	const struct rig_ml *m = &r->u.ml;
	double z[2][LIN_MAX] = { { 0, 0, 0, 0, 0, 1 }, { 0, 0, 0, 0, 0, 0 } }, is = 1.0 / m->scale;

	z[1][L_TIE] = (c->B.y - c->B0.y) * m->ilen[L_TIE]; /* B0 moves along +y */
	lin_solve_k(lu, z, 2);
	v->vA = v3(z[0][0], z[0][1], z[0][2]);
	v->w = v3(z[0][3] * is, z[0][4] * is, z[0][5] * is);
	v->vr = v3(z[1][0], z[1][1], z[1][2]);
	v->wr = v3(z[1][3] * is, z[1][4] * is, z[1][5] * is);
}

/* The point midway between the nearest points of the lines p1-q1 and
 * p2-q2: where two links meet, or nearly (their midpoint q1, q2 when
 * they are parallel). */
static vec3 meet(vec3 p1, vec3 q1, vec3 p2, vec3 q2)
{
	vec3 u = v3_sub(q1, p1), v = v3_sub(q2, p2), w = v3_sub(p1, p2);
	double a = v3_dot(u, u), b = v3_dot(u, v), cc = v3_dot(v, v), d = v3_dot(u, w),
	       e = v3_dot(v, w), den = a * cc - b * b;

	if (!(den > 1e-12 * a * cc))
		return v3_scale(v3_add(q1, q2), 0.5);
	return v3_scale(v3_add(v3_axpy(p1, (b * e - cc * d) / den, u),
	                       v3_axpy(p2, (a * e - b * d) / den, v)), 0.5);
}

/* The virtual joints of the lower and the upper links at pose c: A and C
 * when paired, else where the pair's lines come nearest. */
static vec3 joint_low(const struct rig *r, const struct chain *c)
{
	const struct rig_ml *m = &r->u.ml;
	if (m->paired_lower)
		return c->A;
	return meet(m->body[L_LOW1], c->A, m->body[L_LOW2],
	            v3_add(c->A, m3_apply(c->M, m->up[L_LOW2])));
}

static vec3 joint_up(const struct rig *r, const struct chain *c)
{
	const struct rig_ml *m = &r->u.ml;
	if (m->paired_upper)
		return c->C;
	return meet(m->body[L_UP1], c->C, m->body[L_UP2],
	            v3_add(c->A, m3_apply(c->M, m->up[L_UP2])));
}

/* The steering axis: the instant screw axis of the motion the rack
 * gives with the virtual lower joint X held at its height (the travel
 * motion added to the rack's to cancel X's rise).  Its direction is that
 * motion's angular velocity, upward; c->ax and c->Q are its points
 * nearest X and the upper joint.  NaN when the rack does not turn the
 * upright. */
static void steering_axis(const struct rig *r, struct chain *c, const struct vel *v)
{
	vec3 X = joint_low(r, c), xa = v3_sub(X, c->A), w, vA, p, k;
	double lt = v->vA.z + v3_cross(v->w, xa).z, lr = v->vr.z + v3_cross(v->wr, xa).z;
	double q = fabs(lt) > 1e-12 ? lr / lt : 0, w2;

	w = v3_axpy(v->wr, -q, v->w);
	vA = v3_axpy(v->vr, -q, v->vA);
	w2 = v3_norm2(w);
	if (!(w2 > 1e-24)) {
		c->k = c->ax = c->Q = v3(NAN, NAN, NAN);
		return;
	}
	p = v3_add(c->A, v3_scale(v3_cross(w, vA), 1.0 / w2)); /* the axis point nearest A */
	k = v3_scale(w, 1.0 / sqrt(w2));
	if (k.z < 0)
		k = v3_scale(k, -1);
	c->k = k;
	c->ax = v3_axpy(p, v3_dot(v3_sub(X, p), k), k);
	c->Q = v3_axpy(p, v3_dot(v3_sub(joint_up(r, c), p), k), k);
}

/* The lower arm's angle about D-E, where the lower links pair at A. */
static void arm_angle(const struct rig *r, struct chain *c)
{
	vec3 q;
	double r2;

	if (!r->arm) {
		c->theta = c->ct = c->st = c->dtheta = NAN;
		return;
	}
	q = v3_sub(c->A, r->A0);
	r2 = v3_norm2(r->rA1);
	c->ct = v3_dot(q, r->rA1) / r2;
	c->st = v3_dot(q, r->rA2) / r2;
	c->theta = geom_atan2(c->st, c->ct);
	/* A moves at dtheta (uDE x q) per mm: dtheta from its velocity */
	c->dtheta = v3_dot(c->dA, v3_cross(r->uDE, q)) / r2;
}

/* Every joint of a solved pose, checked: each link's length (its error
 * from the squares, exact to a part in 1e12 of itself at the tolerance),
 * the travel and the upright's rotation (its columns orthonormal, at its
 * reach). */
static enum solve_status self_check(const struct rig *r, const struct chain *c, double travel)
{
	const struct rig_ml *m = &r->u.ml;
	mat3 M = c->M;
	double e = fabs(c->T.z - r->T0.z - travel), o;

	for (int i = 0; i < ML_LINKS; i++) { /* |d| - L = (|d|^2 - L^2) / (|d| + L), |d| + L = 2 L + that */
		vec3 d = v3_sub(link_point(r, c, i), i == L_TIE ? c->B0 : m->body[i]);
		e = dmax(e, fabs(v3_norm2(d) - m->len2[i]) * 0.5 * m->ilen[i]);
	}
	o = dmax(dmax(fabs(v3_norm2(M.c0) - 1), fabs(v3_norm2(M.c1) - 1)), fabs(v3_norm2(M.c2) - 1));
	o = dmax(o, dmax(fabs(v3_dot(M.c0, M.c1)), dmax(fabs(v3_dot(M.c0, M.c2)), fabs(v3_dot(M.c1, M.c2)))));
	e = dmax(e, o * r->reach);
	return e <= TOL_CHECK ? SOLVE_OK : SOLVE_CHECK;
}

/* The chain's derived fields at a converged pose: the velocity state per
 * mm of travel, the contact patch's rate, the steering axis. */
static void finish(const struct rig *r, struct chain *c, const struct lin_lu *lu, struct vel *v)
{
	velocities(r, c, lu, v);
	c->Mc = c->M;
	c->dA = v->vA;
	c->omega = v->w;
	patch_rate(r->g.radius, c);
	c->strut = c->dstrut = NAN;
	arm_angle(r, c);
	steering_axis(r, c, v);
}

/* The design pose: the design's own points, exactly. */
static enum solve_status design_pose(const struct rig *r, struct chain *c, struct lin_lu *lu)
{
	double f[N];

	c->A = r->a0;
	c->M = m3_identity();
	c->B0 = r->g.pt[PT_B0];
	c->B = r->g.pt[PT_B];
	c->C = r->g.pt[PT_C];
	c->P = r->g.pt[PT_P];
	c->spin = r->spin0;
	if (!patch_place(r->g.radius, c) || !linearize(r, 0, c, f, lu))
		return SOLVE_SINGULAR;
	return SOLVE_OK;
}

/* Hermite interpolation through n nodes t[j] with values and slopes:
 * the weights h[j] of the values and k[j] of the slopes at t, from the
 * Lagrange basis L_j: H_j = (1 - 2 (t - t_j) L_j'(t_j)) L_j(t)^2,
 * K_j = (t - t_j) L_j(t)^2.  Degree 2n - 1, exact to O(step^2n). */
static void hermite_weights(const double *tj, int n, double t, double *h, double *k)
{
	for (int j = 0; j < n; j++) {
		double l = 1, dl = 0;
		for (int i = 0; i < n; i++)
			if (i != j) {
				l *= (t - tj[i]) / (tj[j] - tj[i]);
				dl += 1.0 / (tj[j] - tj[i]);
			}
		h[j] = (1 - 2 * (t - tj[j]) * dl) * l * l;
		k[j] = (t - tj[j]) * l * l;
	}
}

/* The upright placed on the predicted points x (A, C, P): A there, the
 * rotation that of their frame. */
static void put(const struct rig *r, const vec3 x[3], struct chain *c)
{
	c->A = x[0];
	c->M = rotation(frame(x[0], x[1], x[2]), r->u.ml.frame0);
}

/* The last solutions at this rack, when the travel is near them (within
 * four of their steps): the Hermite through their points and slopes. */
static int along(const struct ml_warm *w, double travel, double rack, vec3 x[3])
{
	double h[ML_WARM], k[ML_WARM], span;

	if (w->valid < 2 || rack != w->rack)
		return 0;
	span = fabs(w->travel[0] - w->travel[w->valid - 1]);
	if (!(span > 1e-9) || fabs(travel - w->travel[0]) > 4 * span / (w->valid - 1))
		return 0;
	hermite_weights(w->travel, w->valid, travel, h, k);
	for (int i = 0; i < 3; i++) {
		x[i] = v3(0, 0, 0);
		for (int j = 0; j < w->valid; j++)
			x[i] = v3_axpy(v3_axpy(x[i], h[j], w->x[j][i]), k[j], w->v[j][i]);
	}
	return 1;
}

/* Where a start of the iteration comes from: the last solutions of a
 * sweep at this rack (along), the nearer of the last solution and its
 * row's first at another rack (first order in travel and rack), or the
 * design's velocity state. */
static void predict(const struct rig *r, double travel, double rack, const struct solve_warm *sw,
                    struct chain *c)
{
	const struct rig_ml *m = &r->u.ml;
	const struct ml_warm *w = sw ? &sw->ml : NULL;
	vec3 x[3];

	if (w && along(w, travel, rack, x)) {
		put(r, x, c);
		return;
	}
	if (w && w->valid) {
		double d = fabs(travel - w->travel[0]) + fabs(rack - w->rack);
		int row = w->row && fabs(travel - w->row_travel) + fabs(rack - w->row_rack) < d;
		const vec3 *x0 = row ? w->row_x : w->x[0], *v0 = row ? w->row_v : w->v[0];
		const vec3 *vr = row ? w->row_vr : w->vr;
		double dt = travel - (row ? w->row_travel : w->travel[0]);
		double dr = rack - (row ? w->row_rack : w->rack);
		for (int i = 0; i < 3; i++)
			x[i] = v3_axpy(v3_axpy(x0[i], dt, v0[i]), dr, vr[i]);
		put(r, x, c);
		return;
	}
	c->A = v3_axpy(v3_axpy(r->a0, travel, m->tA), rack, m->tA_r);
	c->M = turn(v3_axpy(v3_scale(m->wt, travel), rack, m->wr), m3_identity());
}

/* The robust way: from the design along a path, the rack first (at
 * travel 0) and then the travel, each step started by the velocity state
 * of the last; a step that does not converge is halved. */
static enum solve_status path(const struct rig *r, double travel, double rack, struct chain *c,
                              struct lin_lu *lu)
{
	const vec3 b0 = r->g.pt[PT_B0];
	double at[2] = { 0, 0 }, want[2] = { rack, travel };
	struct vel v;
	enum solve_status s = design_pose(r, c, lu);

	for (int leg = 0; leg < 2 && s == SOLVE_OK; leg++) {
		velocities(r, c, lu, &v);
		while (s == SOLVE_OK && at[leg] != want[leg]) {
			double step = dmin(PATH_STEP, fabs(want[leg] - at[leg])) * (want[leg] > at[leg] ? 1 : -1);
			struct chain keep = *c;
			int tries = 0;
			do {
				double to = at[leg] + step, d = step;
				if (fabs(want[leg] - to) < 1e-12)
					to = want[leg];
				*c = keep;
				c->B0 = v3_axpy(b0, leg == 0 ? to : rack, v3(0, 1, 0));
				c->A = v3_axpy(c->A, d, leg == 0 ? v.vr : v.vA);
				c->M = turn(v3_scale(leg == 0 ? v.wr : v.w, d), c->M);
				s = converge(r, leg == 0 ? 0 : to, c, lu);
				if (s == SOLVE_OK)
					at[leg] = to;
				step *= 0.5;
			} while (s != SOLVE_OK && ++tries <= PATH_HALVE);
			if (s != SOLVE_OK)
				return leg == 0 ? SOLVE_TIE_ROD : SOLVE_LOCKUP;
			velocities(r, c, lu, &v);
		}
	}
	return s;
}

/* The points the warm start predicts, and their velocities per mm of
 * travel and of rack, at a solved pose. */
static void warm_points(const struct chain *c, const struct vel *v, vec3 x[3], vec3 vt[3], vec3 vr[3])
{
	x[0] = c->A;
	x[1] = c->C;
	x[2] = c->P;
	for (int i = 0; i < 3; i++) {
		vec3 d = v3_sub(x[i], c->A);
		vt[i] = v3_add(v->vA, v3_cross(v->w, d));
		vr[i] = v3_add(v->vr, v3_cross(v->wr, d));
	}
}

static void keep_warm(struct solve_warm *sw, const struct pose *p, const struct vel *v)
{
	struct ml_warm *w = &sw->ml;
	int same = w->valid && w->rack == p->rack;

	if (same && w->travel[0] != p->travel) {
		w->valid = w->valid < ML_WARM ? w->valid + 1 : ML_WARM;
		memmove(&w->travel[1], &w->travel[0], (ML_WARM - 1) * sizeof w->travel[0]);
		memmove(&w->x[1], &w->x[0], (ML_WARM - 1) * sizeof w->x[0]);
		memmove(&w->v[1], &w->v[0], (ML_WARM - 1) * sizeof w->v[0]);
	} else if (!same) {
		w->valid = 1;
	}
	w->travel[0] = p->travel;
	w->rack = p->rack;
	warm_points(&p->c, v, w->x[0], w->v[0], w->vr);
	if (!same) { /* the first solution at this rack: a row's start */
		w->row = 1;
		w->row_travel = p->travel;
		w->row_rack = p->rack;
		memcpy(w->row_x, w->x[0], sizeof w->row_x);
		memcpy(w->row_v, w->v[0], sizeof w->row_v);
		memcpy(w->row_vr, w->vr, sizeof w->row_vr);
	}
}

/* The upright turned by more than MAX_DRIFT from m0 to m. */
static int drifted(mat3 m0, mat3 m)
{
	return v3_dot(m0.c0, m.c0) + v3_dot(m0.c1, m.c1) + v3_dot(m0.c2, m.c2) < 1 + 2 * cos(MAX_DRIFT);
}

static enum solve_status ml_solve(const struct rig *r, double travel, double rack,
                                  struct solve_warm *warm, struct pose *out)
{
	struct chain *c = &out->c;
	struct lin_lu lu;
	struct vel v;
	enum solve_status s;

	c->B0 = rack == 0 ? r->g.pt[PT_B0] : v3_axpy(r->g.pt[PT_B0], rack, v3(0, 1, 0));
	if (travel == 0 && rack == 0) {
		s = design_pose(r, c, &lu);
	} else {
		mat3 m0;
		predict(r, travel, rack, warm, c);
		m0 = c->M;
		s = converge(r, travel, c, &lu);
		if (s == SOLVE_OK && drifted(m0, c->M))
			s = SOLVE_NO_CONVERGE;
		if (s != SOLVE_OK)
			s = path(r, travel, rack, c, &lu);
	}
	if (s != SOLVE_OK)
		return s;
	finish(r, c, &lu, &v);
	if ((s = self_check(r, c, travel)) == SOLVE_OK && warm)
		keep_warm(warm, out, &v);
	return s;
}

/* The lower arm the paired lower links form, as the arm family's. */
static void lower_arm(struct rig *r)
{
	const vec3 *p = r->g.pt;

	r->uDE = v3_unit(v3_sub(p[PT_E], p[PT_D]));
	r->A0 = v3_axpy(p[PT_D], v3_dot(v3_sub(p[PT_A], p[PT_D]), r->uDE), r->uDE);
	r->rA1 = v3_sub(p[PT_A], r->A0);
	r->rA2 = v3_cross(r->uDE, r->rA1);
	r->arm = 1;
}

/* Link i's ends at design: its body point and its upright point. */
static void link_ends(const struct geom *g, int i, int *body, int *up)
{
	static const int b[ML_LINKS] = { PT_D, PT_E, PT_F, PT_G, PT_B0 };
	static const int u[ML_LINKS] = { PT_A, PT_A2, PT_C, PT_C2, PT_B };
	static const int paired[ML_LINKS] = { PT_A, PT_A, PT_C, PT_C, PT_B };

	*body = b[i];
	*up = geom_has(g, u[i]) ? u[i] : paired[i];
}

static enum solve_status ml_prepare(struct rig *r, const char **why)
{
	struct rig_ml *m = &r->u.ml;
	const vec3 *p = r->g.pt;
	struct chain c;
	struct lin_lu lu;
	struct vel v;

	memset(&c, 0, sizeof c);
	r->a0 = p[PT_A];
	r->bB = v3_sub(p[PT_B], p[PT_A]);
	r->bC = v3_sub(p[PT_C], p[PT_A]);
	r->bP = v3_sub(p[PT_P], p[PT_A]);
	r->spin0 = patch_design_spin(&r->g);
	r->reach = v3_norm(r->bP) + r->g.radius;
	for (int i = 0; i < ML_LINKS; i++) {
		int b, u;
		link_ends(&r->g, i, &b, &u);
		m->body[i] = p[b];
		m->up[i] = v3_sub(p[u], p[PT_A]);
		m->at[i] = u == PT_A || u == PT_C || u == PT_B ? u : PT_COUNT;
		m->len2[i] = v3_norm2(v3_sub(p[u], p[b]));
		m->len[i] = sqrt(m->len2[i]);
		m->ilen[i] = 1.0 / m->len[i];
		r->reach = dmax(r->reach, v3_norm(m->up[i]));
	}
	m->paired_lower = !geom_has(&r->g, PT_A2);
	m->paired_upper = !geom_has(&r->g, PT_C2);
	m->scale = r->reach;
	r->l_tie = m->len[L_TIE];
	r->l_tie2 = m->len2[L_TIE];
	r->dAD = m->len[L_LOW1];
	r->dAE = m->len[L_LOW2];
	if (m->paired_lower)
		lower_arm(r);
	m->frame0 = frame(p[PT_A], p[PT_C], p[PT_P]);
	if (design_pose(r, &c, &lu) != SOLVE_OK) {
		*why = "the five links do not hold the upright at design (singular)";
		return SOLVE_BAD_GEOM;
	}
	r->T0 = c.T;
	velocities(r, &c, &lu, &v);
	m->tA = v.vA, m->wt = v.w, m->tA_r = v.vr, m->wr = v.wr;
	r->k0 = NAN; /* the chain's parameter is the travel itself: no arm angle */
	return SOLVE_OK;
}

static const char *ml_check(const struct geom *g)
{
	static const char *const msg[ML_LINKS] = {
		"link D-A has no length", "link E-A2 has no length", "link F-C has no length",
		"link G-C2 has no length", "tie rod B0-B has no length",
	};
	for (int i = 0; i < ML_LINKS; i++) {
		int b, u;
		link_ends(g, i, &b, &u);
		if (v3_dist(g->pt[b], g->pt[u]) < 1e-6)
			return msg[i];
	}
	if (v3_dist(g->pt[PT_A], g->pt[PT_C]) < 1e-6)
		return "points A and C coincide";
	return NULL;
}

/* With both pairs paired, the upper arm F-G-C holds C in the plane
 * through C normal to its velocity: C's circle about F-G (velocity.c's
 * arm construction, with the lower arm D-E-A). */
static int ml_upper_plane(const struct rig *r, const struct chain *c, vec3 *n, vec3 *q)
{
	const struct rig_ml *m = &r->u.ml;
	vec3 f = m->body[L_UP1], g = m->body[L_UP2];

	if (!m->paired_lower || !m->paired_upper)
		return 0;
	*n = v3_cross(v3_sub(g, f), v3_sub(c->C, f));
	*q = c->C;
	return 1;
}

/* The upright joint of link i at pose c. */
static vec3 joint_at(const struct rig *r, const struct chain *c, int i)
{
	const struct rig_ml *m = &r->u.ml;
	return m->at[i] == PT_COUNT ? v3_add(c->A, m3_apply(c->M, m->up[i])) : link_point(r, c, i);
}

/* The loads (loads.h): each rod's unit pull on the upright, along the rod
 * towards its body end, where it acts. */
static void rods_loads(const struct rig *r, const struct chain *c, int a, int b,
                       struct load_upper *u)
{
	const struct rig_ml *m = &r->u.ml;
	u->at[0] = joint_at(r, c, a);
	u->at[1] = joint_at(r, c, b);
	u->dir[0] = v3_unit(v3_sub(m->body[a], u->at[0]));
	u->dir[1] = v3_unit(v3_sub(m->body[b], u->at[1]));
	u->has_spring = 0;
	u->strut = 0;
}

static void ml_lower_loads(const struct rig *r, const struct chain *c, struct load_upper *u)
{
	rods_loads(r, c, L_LOW1, L_LOW2, u);
}

static void ml_upper_loads(const struct rig *r, const struct chain *c, struct load_upper *u)
{
	rods_loads(r, c, L_UP1, L_UP2, u);
}

/* The upper rods' forces and joints: F-C and G-C2 as the upper arm's legs
 * C-F and C-G; C the upright on both when they pair there, else on F-C. */
static void ml_upper_result(const struct rig *r, const struct chain *c, const struct load_upper *u,
                            const double x[2], double spring, int own_spring, struct loads *out)
{
	vec3 f0 = v3_scale(u->dir[0], -x[0]), f1 = v3_scale(u->dir[1], -x[1]);

	(void)c;
	(void)spring;
	(void)own_spring;
	out->member[LM_LEG_CF] = x[0];
	out->member[LM_LEG_CG] = x[1];
	out->joint[LJ_C] = r->u.ml.paired_upper ? v3_add(f0, f1) : f0;
	out->joint[LJ_F] = f0;
	out->joint[LJ_G] = f1;
}

/* Built from another kind (equiv.h): the double wishbone's construction
 * (its upper arm's pivot axis through F and G, C on the steering axis),
 * the links paired at A and C. */
static const char *ml_equiv(const struct equiv_ctx *x, struct geom *dst)
{
	vec3 c, c0, f, g;
	const char *why = equiv_upper_arm(x, &c, &c0, &f, &g);

	if (why)
		return why;
	geom_set_point(dst, PT_C, c);
	geom_set_point(dst, PT_F, f);
	geom_set_point(dst, PT_G, g);
	return NULL;
}

#define BIT(p) (1u << (p))
#define ML_REQUIRED (BIT(PT_A) | BIT(PT_B) | BIT(PT_C) | BIT(PT_D) | BIT(PT_E) | BIT(PT_F) | \
                     BIT(PT_G) | BIT(PT_B0) | BIT(PT_P))

static const struct kind_link ml_links[] = {
	{ "D-A", PT_D, PT_A, PT_A }, { "E-A2", PT_E, PT_A2, PT_A }, { "F-C", PT_F, PT_C, PT_C },
	{ "G-C2", PT_G, PT_C2, PT_C }, { "B0-B", PT_B0, PT_B, PT_B }, { NULL, PT_A, PT_A, PT_A },
};

static const char *const ml_aliases[] = { "five-link", "multilink", "multi-link", NULL };

/* The five rods, each from its body joint to the upright: D-A and E-A2
 * (E-A when paired), F-C and G-C2 (G-C); the tie rod is every kind's. */
static void ml_sketch(const struct rig *r, const struct chain *c, struct sketch *s)
{
	(void)c;
	sketch_link(s, SK_LOWER_ARM, PT_D, PT_A);
	sketch_link(s, SK_LOWER_ARM, PT_E, geom_has(&r->g, PT_A2) ? PT_A2 : PT_A);
	sketch_link(s, SK_UPPER_ARM, PT_F, PT_C);
	sketch_link(s, SK_UPPER_ARM, PT_G, geom_has(&r->g, PT_C2) ? PT_C2 : PT_C);
}

const struct kind kind_fivelink = {
	.name = "fivelink",
	.aliases = ml_aliases,
	.title = "five-link",
	.summary = "five-link: rods D-A, E-A2, F-C, G-C2 and tie rod B0-B, each with two ball joints",
	.used = ML_REQUIRED | BIT(PT_A2) | BIT(PT_C2) | KIND_ACCESSORY_POINTS,
	.required = ML_REQUIRED,
	.chassis = BIT(PT_D) | BIT(PT_E) | BIT(PT_F) | BIT(PT_G) | KIND_ACCESSORY_CHASSIS,
	.own = BIT(PT_C) | BIT(PT_F) | BIT(PT_G) | BIT(PT_A2) | BIT(PT_C2),
	.point_summary = {
		[PT_A] = "lower front link's upright joint (D-A)",
		[PT_B] = "tie-rod (or toe-link) outer joint, on the upright",
		[PT_C] = "upper front link's upright joint (F-C)",
		[PT_D] = "lower link D-A's body joint",
		[PT_E] = "lower link E-A2's body joint",
		[PT_F] = "upper link F-C's body joint",
		[PT_G] = "upper link G-C2's body joint",
		[PT_B0] = "tie-rod inner (on the rack), or the toe link's body joint",
		[PT_P] = "wheel centre",
		[PT_A2] = "lower link E-A2's upright joint (optional: A, the lower arm D-E-A)",
		[PT_C2] = "upper link G-C2's upright joint (optional: C, the upper arm F-G-C)",
	},
	.axis_top = PT_C,
	.steers = 1,
	.links = ml_links,
	.joints = (1u << JT_B) | (1u << JT_B0), /* the tie rod's; the rods' (A, C) not yet */
	.check = ml_check,
	.prepare = ml_prepare,
	.solve = ml_solve,
	.upper_plane = ml_upper_plane,
	.upper_loads = ml_upper_loads,
	.upper_result = ml_upper_result,
	.lower_loads = ml_lower_loads,
	/* upright, five rods, rack; B0 prismatic, each rod universal at the
	 * body (no spin of its own) and spherical at the upright */
	.bodies = 7, .revolute = 0, .prismatic = 1, .universal = 5, .spherical = 5,
	.equiv = ml_equiv,
	.sketch = ml_sketch,
};
