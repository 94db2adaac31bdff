/* loads.c - the upright's equilibrium at one pose (loads.h).
 *
 * Six unit wrenches on the upright, about A: the lower arm's legs (unit
 * forces along A-D and A-E at A), the kind's upper link (two), the tie
 * rod (along B-B0 at B) and the spring (along S-S0 at S, or, on the
 * lower arm, the force across the arm's plane at A that balances the
 * spring's moment about D-E).  Their sizes x solve J x = -(applied
 * load).  The legs act at A in their own plane, so the moments about A
 * and the force across that plane hold the other four alone: a 4 x 4
 * LU once per pose, one substitution per load, and the legs from a 2 x 2
 * Gram system.  The spring's force alone, which the anti-roll bar's
 * share and the per-N responses need, is one dot product with K's
 * transposed solve.  Every load's x is checked against the whole 6 x 6
 * system.  The moment rows are divided by the mechanism's reach so that
 * forces and moments weigh alike in the pivoting and in the check.
 * No I/O. */
#include "loads.h"

#include <string.h>

#include "arb.h"
#include "dense.h"
#include "kind.h"
#include "mount.h"
#include "spring.h"
#include "velocity.h"

#define TINY_PIVOT 1e-10  /* a scaled pivot below this: the members cannot hold the upright */
#define CHECK_TOL 1e-9    /* the equilibrium's residual, relative to the load */
#define TIE_DEAD 1e-6     /* |tie rod's lever about the steering axis| / |A B| */
#define SPRING_DEAD 1e-6  /* mm of spring length per mm of travel */

enum { X_AD, X_AE, X_UP0, X_UP1, X_TIE, X_SPRING };

static const struct load_name member_info[LM_COUNT] = {
	[LM_LEG_AD] = { "A-D", "leg_ad_n", "lower arm leg A-D" },
	[LM_LEG_AE] = { "A-E", "leg_ae_n", "lower arm leg A-E" },
	[LM_LEG_CF] = { "C-F", "leg_cf_n", "upper arm leg C-F" },
	[LM_LEG_CG] = { "C-G", "leg_cg_n", "upper arm leg C-G" },
	[LM_TIE_ROD] = { "tie-rod", "tie_rod_n", "tie rod B-B0" },
	[LM_SPRING] = { "spring", "spring_n", "spring: S-S0, or the strut's coaxial spring" },
	[LM_DROP_LINK] = { "drop-link", "drop_link_n", "anti-roll bar drop link L-L0" },
};

static const struct load_name joint_info[LJ_COUNT] = {
	[LJ_A] = { "A", "joint_a_n", "lower ball joint: the upright on the lower arm" },
	[LJ_B] = { "B", "joint_b_n", "tie-rod outer: the upright on the tie rod" },
	[LJ_C] = { "C", "joint_c_n", "upper ball joint: the upright on the upper arm" },
	[LJ_D] = { "D", "joint_d_n", "lower arm pickup D: the arm on the body" },
	[LJ_E] = { "E", "joint_e_n", "lower arm pickup E: the arm on the body" },
	[LJ_F] = { "F", "joint_f_n", "upper arm pickup F: the arm on the body" },
	[LJ_G] = { "G", "joint_g_n", "upper arm pickup G: the arm on the body" },
	[LJ_UPPER] = { "upper-axis", "joint_upper_n", "single upper-arm axis: the arm on the body" },
	[LJ_B0] = { "B0", "joint_b0_n", "tie-rod inner: the tie rod on the rack" },
	[LJ_C0] = { "C0", "joint_c0_n", "strut top mount: the strut on the body" },
	[LJ_S0] = { "S0", "joint_s0_n", "spring's body end: the spring on the body" },
	[LJ_K] = { "K", "joint_k_n", "anti-roll bar bush beside this wheel: the bar on the body" },
};

static const char *const status_code[LOAD_NSTATUS] = {
	[LOAD_OK] = "ok", [LOAD_BAD_POSE] = "pose", [LOAD_NO_SPRING] = "no-spring",
	[LOAD_SINGULAR] = "singular", [LOAD_CHECK] = "check",
};

const struct load_name *loads_member_info(int id)
{
	return id >= 0 && id < LM_COUNT ? &member_info[id] : NULL;
}

const struct load_name *loads_joint_info(int id)
{
	return id >= 0 && id < LJ_COUNT ? &joint_info[id] : NULL;
}

const char *loads_code(enum load_status s)
{
	return s < LOAD_NSTATUS ? status_code[s] : "?";
}

static struct load_wrench wrench_at(vec3 f, vec3 at, vec3 o)
{
	struct load_wrench w = { f, v3_cross(v3_sub(at, o), f) };
	return w;
}

/* Power of a wrench per mm of travel, with the pose's velocity state. */
static double power(const struct load_frame *f, struct load_wrench w)
{
	return v3_dot(w.f, f->vA) + v3_dot(w.m, f->w);
}

/* The force across the lower arm's plane at A that balances, about D-E,
 * a force g on the arm at x (per its size). */
static struct load_wrench via_arm(const struct load_frame *f, vec3 g, vec3 x)
{
	const struct rig *r = f->r;
	double m = v3_dot(v3_cross(v3_sub(x, r->g.pt[PT_D]), g), r->uDE);
	vec3 fa = v3_scale(f->nA, m / v3_norm2(f->nA));
	return wrench_at(fa, f->c->A, f->c->A);
}

/* The spring: S and S0 if given, else the kind's own line. */
static int spring_line(struct load_frame *f)
{
	const struct rig *r = f->r;
	vec3 s, v;

	f->spring_arm = f->spring_own = 0;
	if (spring_defined(&r->g) && mount_point(r, f->c, r->g.spring_carrier, r->g.pt[PT_S], &s, &v)) {
		f->spring_at = s;
		f->spring_dir = v3_unit(v3_sub(r->g.pt[PT_S0], s));
		f->spring_arm = r->g.spring_carrier == CARRIER_ARM && !r->kind->pivot; /* a swing arm is one body */
		f->col[X_SPRING] = f->spring_arm ? via_arm(f, f->spring_dir, s)
		                                 : wrench_at(f->spring_dir, s, f->c->A);
		return 1;
	}
	if (!f->up.has_spring)
		return 0;
	f->spring_own = 1;
	f->spring_at = f->up.spring_at;
	f->spring_dir = f->up.spring_dir;
	f->col[X_SPRING] = wrench_at(f->spring_dir, f->spring_at, f->c->A);
	return 1;
}

/* The drop link, when the bar's exact lever and link are given. */
static void link_line(struct load_frame *f)
{
	const struct rig *r = f->r;
	struct arb_link a;

	f->link = arb_link_rate(r, f->c, &a);
	if (!f->link)
		return;
	f->L = a.L;
	f->L0 = a.L0;
	f->link_dir = v3_unit(v3_sub(a.L0, a.L));
	f->link_arm = r->g.arb_carrier == CARRIER_ARM && !r->kind->pivot;
	f->link_col = f->link_arm ? via_arm(f, f->link_dir, a.L) : wrench_at(f->link_dir, a.L, f->c->A);
	f->lever = a.lever;
	f->dtheta = a.dtheta;
}

/* The lower legs: the kind's, or A-D and A-E at A. */
static void lower_legs(struct load_frame *f)
{
	const struct chain *c = f->c;
	const vec3 *p = f->r->g.pt;
	struct load_upper *u = &f->lower;

	if (f->r->kind->lower_loads) {
		f->r->kind->lower_loads(f->r, c, u);
	} else {
		u->dir[0] = v3_unit(v3_sub(p[PT_D], c->A));
		u->dir[1] = v3_unit(v3_sub(p[PT_E], c->A));
		u->at[0] = u->at[1] = c->A;
	}
	f->full = v3_dist(u->at[0], c->A) > 0 || v3_dist(u->at[1], c->A) > 0;
}

static void columns(struct load_frame *f)
{
	const struct chain *c = f->c;

	lower_legs(f);
	f->col[X_AD] = wrench_at(f->lower.dir[0], f->lower.at[0], c->A);
	f->col[X_AE] = wrench_at(f->lower.dir[1], f->lower.at[1], c->A);
	f->col[X_UP0] = wrench_at(f->up.dir[0], f->up.at[0], c->A);
	f->col[X_UP1] = wrench_at(f->up.dir[1], f->up.at[1], c->A);
	f->col[X_TIE] = wrench_at(v3_unit(v3_sub(c->B0, c->B)), c->B, c->A);
}

/* A wrench as the six scaled rows of the system. */
static void rows(const struct load_frame *f, struct load_wrench w, double *b)
{
	double is = 1.0 / f->ls;
	b[0] = w.f.x;
	b[1] = w.f.y;
	b[2] = w.f.z;
	b[3] = w.m.x * is;
	b[4] = w.m.y * is;
	b[5] = w.m.z * is;
}

/* Why the members cannot hold the upright. */
static const char *dead_reason(const struct load_frame *f)
{
	const struct chain *c = f->c;
	vec3 ab = v3_sub(c->B, c->A);
	double lever = v3_dot(f->col[X_TIE].m, c->k);

	if (fabs(f->ratio) < SPRING_DEAD || f->r->kind->pivot)
		return "the spring's length does not change with travel here: it cannot hold the wheel";
	if (fabs(lever) < TIE_DEAD * v3_norm(ab))
		return "the tie rod points through the steering axis: it cannot hold the steering";
	return "the members cannot hold the upright here (a dead position of the links)";
}

/* The legs act at A, the moments' origin, and in their own plane: so
 * the three moment rows and the force across that plane hold the other
 * four members alone (K, 4 x 4), and the legs then take the rest of the
 * force in their plane (a 2 x 2 Gram system). */
static int factor(struct load_frame *f)
{
	double col[LOAD_N];

	f->na = v3_unit(f->nA);
	for (int j = 0; j < LOAD_N; j++) {
		rows(f, f->col[j], col);
		for (int i = 0; i < LOAD_N; i++)
			f->jm[i * LOAD_N + j] = col[i];
	}
	if (f->full) { /* legs at two points: no reduction, J whole */
		memcpy(f->lu6, f->jm, sizeof f->lu6);
		return dense_lu(f->lu6, LOAD_N, f->piv6, TINY_PIVOT) < 0;
	}
	for (int j = 0; j < LOAD_K; j++) {
		for (int i = 0; i < 3; i++)
			f->lu[i * LOAD_K + j] = f->jm[(3 + i) * LOAD_N + 2 + j];
		f->lu[3 * LOAD_K + j] = v3_dot(f->na, f->col[2 + j].f);
	}
	return dense_lu(f->lu, LOAD_K, f->piv, TINY_PIVOT) < 0;
}

/* The right-hand side of K for an applied wrench w. */
static void reduced(const struct load_frame *f, struct load_wrench w, double *r)
{
	double is = -1.0 / f->ls;
	r[0] = w.m.x * is;
	r[1] = w.m.y * is;
	r[2] = w.m.z * is;
	r[3] = -v3_dot(f->na, w.f);
}

/* The members' sizes for an applied wrench w plus a link tension t. */
static void solve_x(const struct load_frame *f, struct load_wrench w, double t, double *x)
{
	vec3 g = v3_scale(w.f, -1), e1 = f->col[X_AD].f, e2 = f->col[X_AE].f;
	double c = v3_dot(e1, e2), det = 1 - c * c, g1, g2;

	if (f->full) {
		rows(f, w, x);
		for (int i = 0; i < LOAD_N; i++)
			x[i] = -x[i];
		dense_solve(f->lu6, LOAD_N, f->piv6, x);
		for (int i = 0; t != 0 && i < LOAD_N; i++)
			x[i] += t * f->x_link[i];
		return;
	}
	reduced(f, w, x + 2);
	dense_solve(f->lu, LOAD_K, f->piv, x + 2);
	for (int j = 2; j < LOAD_N; j++)
		g = v3_axpy(g, -x[j], f->col[j].f);
	g1 = v3_dot(g, e1);
	g2 = v3_dot(g, e2);
	x[X_AD] = (g1 - c * g2) / det;
	x[X_AE] = (g2 - c * g1) / det;
	if (t != 0)
		for (int i = 0; i < LOAD_N; i++)
			x[i] += t * f->x_link[i];
}

/* The tyre's axes (ISO 8855): x along the wheel's heading on the road,
 * y across it to the left, z up; and the spin axis of the wheel rolling
 * forward.  The heading n x sigma is level: sigma and n (the centre
 * towards the contact patch) span a vertical plane. */
static void axes(struct load_frame *f)
{
	const struct rig *r = f->r;
	vec3 s = v3_unit(f->c->spin), n = f->c->n;

	f->sigma = v3_dot(v3_cross(n, s), r->fwd) > 0 ? s : v3_scale(s, -1);
	f->fwd = v3_unit(v3_cross(n, f->sigma));
	f->left = v3_unit(v3_cross(v3(0, 0, 1), f->fwd));
}

void loads_wrench(const struct load_frame *f, const struct load_wheel *lw, struct load_wrench *w,
                  double *torque, int *shaft)
{
	const struct chain *c = f->c;
	const struct vehicle *v = &f->r->veh;
	vec3 F = v3_add(v3_add(v3_scale(f->fwd, lw->fx), v3_scale(f->left, lw->fy)), v3(0, 0, lw->fz));
	vec3 at = lw->at == LOAD_AT_CENTRE ? c->P : c->T, M = v3(0, 0, 1000.0 * lw->mz);
	double m = v3_dot(f->sigma, v3_add(v3_cross(v3_sub(at, c->P), F), M));

	/* m > 0 retards the wheel: the brakes hold it, on the upright or,
	 * inboard, through the shaft; m < 0 drives it: the shaft of a driven
	 * axle, else the brakes (a wheel held at rest) */
	*shaft = m > 0 ? v->brakes_inboard : m < 0 ? (v->front_driven ? 1 : v->brakes_inboard) : 0;
	*torque = m / 1000.0;
	*w = wrench_at(F, at, c->A);
	w->m = v3_add(w->m, M);
	if (*shaft)
		w->m = v3_axpy(w->m, -m, f->sigma);
}

/* The spring's force for an applied wrench w: x = K^-1 r, so its
 * spring component is lam . r (one dot product, lam solved once). */
static double spring_of(const struct load_frame *f, struct load_wrench w)
{
	double r[LOAD_N], x = 0;

	if (f->r->kind->pivot) /* the arm's one freedom: the powers balance */
		return -power(f, w) / power(f, f->col[X_SPRING]);
	if (f->full) {
		rows(f, w, r);
		for (int i = 0; i < LOAD_N; i++)
			x -= f->lam6[i] * r[i];
		return x;
	}
	reduced(f, w, r);
	for (int i = 0; i < LOAD_K; i++)
		x += f->lam[i] * r[i];
	return x;
}

/* The spring's force per N of a unit load along tyre axis e (0 x, 1 y,
 * 2 z) at the contact patch. */
static double per_newton(const struct load_frame *f, int e, double sign)
{
	struct load_wheel u = { e == 0 ? sign : 0, e == 1 ? sign : 0, e == 2 ? sign : 0, 0,
	                        LOAD_AT_CONTACT };
	struct load_wrench w;
	double torque;
	int shaft;

	loads_wrench(f, &u, &w, &torque, &shaft);
	return spring_of(f, w);
}

/* The per-N responses: the spring per N of vertical load, and the body's
 * vertical force through the links (the spring held) per N of lateral
 * force. */
static void responses(struct load_frame *f)
{
	double z;

	for (int i = 0; i < LOAD_K; i++)
		f->lam[i] = i == X_SPRING - 2;
	for (int i = 0; i < LOAD_N; i++)
		f->lam6[i] = i == X_SPRING;
	if (f->r->kind->pivot) {
		f->spring_per_n = z = per_newton(f, 2, 1);
		f->jack = -per_newton(f, 1, 1) / z;
		return;
	}
	if (f->full)
		dense_solve_t(f->lu6, LOAD_N, f->piv6, f->lam6);
	else
		dense_solve_t(f->lu, LOAD_K, f->piv, f->lam);
	f->spring_per_n = z = per_newton(f, 2, 1);
	f->jack = -per_newton(f, 1, 1) / z;
	if (f->link) /* the sizes for +1 N of link tension: J x + col = 0 */
		solve_x(f, f->link_col, 0, f->x_link);
}

static struct load_leg leg_of(const struct rig *r, vec3 x)
{
	const vec3 *p = r->g.pt;
	struct load_leg l;

	l.e1 = v3_unit(v3_sub(x, p[PT_D]));
	l.e2 = v3_unit(v3_sub(x, p[PT_E]));
	l.n = v3_cross(l.e1, l.e2);
	l.nn = v3_norm2(l.n);
	l.c12 = v3_dot(l.e1, l.e2);
	l.t = v3_dot(v3_sub(x, p[PT_D]), r->uDE) / v3_dist(p[PT_E], p[PT_D]);
	return l;
}

void loads_anti(const struct load_frame *f, double *dive, double *lift)
{
	const struct vehicle *v = &f->r->veh;
	double z = f->spring_per_n, k = 100.0 * v->wheelbase / v->cg_height;

	*dive = *lift = NAN;
	if (f->status != LOAD_OK)
		return;
	*dive = -k * v->brake_front * per_newton(f, 0, -1) / z;
	if (v->front_driven)
		*lift = k * per_newton(f, 0, 1) / z;
}

static enum load_status frame_fail(struct load_frame *f, enum load_status s, const char *why)
{
	f->why = why;
	return f->status = s;
}

/* A swing arm (kind.h, pivot): the spring alone holds its one freedom;
 * the bearings take the rest (pivot_wheel). */
static enum load_status pivot_frame(struct load_frame *f)
{
	memset(&f->up, 0, sizeof f->up);
	f->full = 0;
	if (!spring_line(f))
		return frame_fail(f, LOAD_NO_SPRING,
		                  "nothing holds the wheel's travel: give the spring's points S and S0 (help spring)");
	link_line(f);
	f->ratio = -power(f, f->col[X_SPRING]);
	f->k_spring = f->r->veh.spring_rate * f->ratio * f->ratio;
	if (!(fabs(f->ratio) > SPRING_DEAD))
		return frame_fail(f, LOAD_SINGULAR, dead_reason(f));
	responses(f);
	if (f->link)
		f->x_link[X_SPRING] = spring_of(f, f->link_col);
	return f->status = LOAD_OK;
}

enum load_status loads_frame(const struct rig *r, const struct pose *p, struct load_frame *f)
{
	struct vstate s;

	f->r = r;
	f->c = &p->c;
	f->why = NULL;
	if (p->status != SOLVE_OK)
		return frame_fail(f, LOAD_BAD_POSE, "the pose is not solved");
	if (!vel_state(&p->c, &s))
		return frame_fail(f, LOAD_SINGULAR, "the contact patch does not rise with the lower arm here");
	f->w = s.w;
	f->vA = v3_add(s.vT, v3_cross(s.w, v3_sub(p->c.A, s.T)));
	f->ls = r->reach;
	f->nA = v3_cross(r->uDE, v3_sub(p->c.A, r->g.pt[PT_D]));
	axes(f);
	if (r->kind->pivot)
		return pivot_frame(f);
	r->kind->upper_loads(r, &p->c, &f->up);
	columns(f);
	if (!spring_line(f))
		return frame_fail(f, LOAD_NO_SPRING, spring_defined(&r->g) && !r->arm
		                  ? "the spring rides on the lower arm, which split lower links are not: "
		                    "set spring-carrier upright"
		                  : "nothing holds the wheel's travel: give the spring's points S and S0 (help spring)");
	link_line(f);
	f->leg_a = leg_of(r, p->c.A);
	if (f->spring_arm)
		f->leg_s = leg_of(r, f->spring_at);
	if (f->link && f->link_arm)
		f->leg_l = leg_of(r, f->L);
	f->ratio = -power(f, f->col[X_SPRING]);
	f->k_spring = r->veh.spring_rate * f->ratio * f->ratio;
	if (!factor(f))
		return frame_fail(f, LOAD_SINGULAR, dead_reason(f));
	responses(f);
	return f->status = LOAD_OK;
}

/* Where a force g on the lower arm at a point goes: its part in the
 * plane of the point, D and E along the legs to D and E; the rest, across
 * that plane, to D and E as on a beam between them (its moment about D-E
 * is what the arm's other loads balance). */
static void arm_pass(const struct load_leg *l, vec3 g, vec3 *d, vec3 *e)
{
	double g1 = v3_dot(g, l->e1), g2 = v3_dot(g, l->e2), l1 = 0, l2 = 0;
	vec3 across = g;

	if (l->nn > 1e-12) {
		l1 = (g1 - l->c12 * g2) / l->nn; /* the 2 x 2 Gram system, det = 1 - c12^2 = |n|^2 */
		l2 = (g2 - l->c12 * g1) / l->nn;
		across = v3_scale(l->n, v3_dot(g, l->n) / l->nn);
	}
	*d = v3_add(*d, v3_axpy(v3_scale(l->e1, l1), 1 - l->t, across));
	*e = v3_add(*e, v3_axpy(v3_scale(l->e2, l2), l->t, across));
}

static void blank(struct loads *out)
{
	vec3 nan3 = v3(NAN, NAN, NAN);
	for (int i = 0; i < LM_COUNT; i++)
		out->member[i] = NAN;
	for (int i = 0; i < LJ_COUNT; i++)
		out->joint[i] = nan3;
	out->upper_moment = out->side = out->pivot_moment = nan3;
	out->rack = out->wheel_load = out->wheel_torque = out->jacking = NAN;
	out->side_load = out->bending = NAN;
	out->shaft = 0;
}

/* The lower arm, the spring and the drop link from the solved sizes. */
static void lower_result(const struct load_frame *f, const double *x, double t, struct loads *out)
{
	vec3 onA = v3_add(v3_scale(f->col[X_AD].f, x[X_AD]), v3_scale(f->col[X_AE].f, x[X_AE]));
	vec3 d = v3(0, 0, 0), e = v3(0, 0, 0), gs = v3_scale(f->spring_dir, -x[X_SPRING]);

	if (f->full) { /* two rods: each joint carries its rod's force */
		out->joint[LJ_A] = out->joint[LJ_D] = v3_scale(f->col[X_AD].f, -x[X_AD]);
		out->joint[LJ_E] = v3_scale(f->col[X_AE].f, -x[X_AE]);
		out->member[LM_LEG_AD] = x[X_AD];
		out->member[LM_LEG_AE] = x[X_AE];
		out->member[LM_SPRING] = x[X_SPRING];
		if (!f->spring_own)
			out->joint[LJ_S0] = gs;
		if (f->link)
			out->member[LM_DROP_LINK] = t;
		return;
	}
	if (f->spring_arm)
		onA = v3_axpy(onA, x[X_SPRING], f->col[X_SPRING].f);
	if (f->link && f->link_arm)
		onA = v3_axpy(onA, t, f->link_col.f);
	out->joint[LJ_A] = v3_scale(onA, -1);
	arm_pass(&f->leg_a, out->joint[LJ_A], &d, &e);
	if (f->spring_arm) /* tension pulls S towards S0: on the arm, -gs */
		arm_pass(&f->leg_s, v3_scale(gs, -1), &d, &e);
	if (f->link && f->link_arm)
		arm_pass(&f->leg_l, v3_scale(f->link_dir, t), &d, &e);
	out->joint[LJ_D] = d;
	out->joint[LJ_E] = e;
	out->member[LM_LEG_AD] = x[X_AD];
	out->member[LM_LEG_AE] = x[X_AE];
	out->member[LM_SPRING] = x[X_SPRING];
	if (!f->spring_own)
		out->joint[LJ_S0] = gs;
	if (f->link)
		out->member[LM_DROP_LINK] = t;
}

static void tie_result(const struct load_frame *f, const double *x, struct loads *out)
{
	vec3 on = v3_scale(f->col[X_TIE].f, -x[X_TIE]); /* tension pulls B0 towards B */

	out->member[LM_TIE_ROD] = x[X_TIE];
	out->joint[LJ_B] = on;
	out->joint[LJ_B0] = on;
	out->rack = on.y;
}

/* The largest residual of J x + b, relative to the load's size. */
static int balanced(const struct load_frame *f, struct load_wrench w, double t, const double *x)
{
	double b[LOAD_N], scale = 0, worst = 0;
	struct load_wrench all = w;

	if (f->link) {
		all.f = v3_axpy(all.f, t, f->link_col.f);
		all.m = v3_axpy(all.m, t, f->link_col.m);
	}
	rows(f, all, b);
	for (int i = 0; i < LOAD_N; i++) {
		double r = b[i];
		scale = dmax(scale, fabs(b[i]));
		for (int j = 0; j < LOAD_N; j++)
			r += f->jm[i * LOAD_N + j] * x[j];
		worst = dmax(worst, fabs(r));
	}
	return worst <= CHECK_TOL * scale;
}

static void solve_wheel(const struct load_frame *f, const struct load_wheel *lw, double t,
                        struct loads *out, double *x)
{
	struct load_wrench w;

	loads_wrench(f, lw, &w, &out->wheel_torque, &out->shaft);
	solve_x(f, w, t, x);
	if (!balanced(f, w, t, x)) {
		out->status = LOAD_CHECK;
		out->why = "the equilibrium does not close to 1e-9 of the load (near a dead position)";
	}
}

/* A swing arm under lw, its drop link at tension t: the spring's force
 * from the powers, then the bearings.  With pivots D and E (the axis
 * D-E) the bearing at E takes the moment about D across the axis and D
 * the rest of the force, the axial force too; with D alone (the axis
 * through D) D takes the force and the moment. */
static enum load_status pivot_wheel(const struct load_frame *f, const struct load_wheel *lw,
                                    double t, struct loads *out)
{
	const struct rig *r = f->r;
	const vec3 *p = r->g.pt;
	struct load_wrench w;
	vec3 FE = v3(0, 0, 0), FD, M;
	double xs, scale;

	loads_wrench(f, lw, &w, &out->wheel_torque, &out->shaft);
	if (t != 0) {
		w.f = v3_axpy(w.f, t, f->link_col.f);
		w.m = v3_axpy(w.m, t, f->link_col.m);
	}
	xs = spring_of(f, w); /* the link's share is in w */
	w.f = v3_axpy(w.f, xs, f->col[X_SPRING].f);
	w.m = v3_axpy(w.m, xs, f->col[X_SPRING].m); /* about A, a point of the axis */
	M = v3_scale(w.m, -1);
	if (kind_requires(r->g.kind, PT_E)) {
		vec3 de = v3_sub(p[PT_E], f->c->A);
		FE = v3_scale(v3_cross(M, de), 1.0 / v3_norm2(de));
		M = v3_sub(M, v3_cross(de, FE));
		out->joint[LJ_E] = v3_scale(FE, -1);
	}
	FD = v3_sub(v3_scale(w.f, -1), FE);
	out->joint[LJ_D] = v3_scale(FD, -1);
	if (!kind_requires(r->g.kind, PT_E))
		out->pivot_moment = v3_scale(M, -1e-3);
	scale = dmax(v3_norm(w.f), v3_norm(w.m) / f->ls);
	if (kind_requires(r->g.kind, PT_E) && !(v3_norm(M) <= CHECK_TOL * f->ls * dmax(scale, 1e-3))) {
		blank(out);
		out->status = LOAD_CHECK;
		out->why = "the equilibrium does not close to 1e-9 of the load (near a dead position)";
		return out->status;
	}
	out->member[LM_SPRING] = xs;
	if (!f->spring_own)
		out->joint[LJ_S0] = v3_scale(f->spring_dir, -xs);
	if (f->link)
		out->member[LM_DROP_LINK] = t;
	out->wheel_load = xs / f->spring_per_n;
	out->jacking = f->jack * lw->fy;
	return LOAD_OK;
}

enum load_status loads_wheel(const struct load_frame *f, const struct load_wheel *lw,
                             double link_force, struct loads *out)
{
	double x[LOAD_N];

	blank(out);
	out->status = f->status;
	out->why = f->why;
	if (f->status != LOAD_OK)
		return out->status;
	if (f->r->kind->pivot)
		return pivot_wheel(f, lw, f->link ? link_force : 0, out);
	solve_wheel(f, lw, f->link ? link_force : 0, out, x);
	if (out->status != LOAD_OK) {
		double keep = out->wheel_torque;
		int shaft = out->shaft;
		blank(out);
		out->wheel_torque = keep;
		out->shaft = shaft;
		return out->status;
	}
	lower_result(f, x, f->link ? link_force : 0, out);
	tie_result(f, x, out);
	f->r->kind->upper_result(f->r, f->c, &f->up, &x[X_UP0], x[X_SPRING], f->spring_own, out);
	out->wheel_load = x[X_SPRING] / f->spring_per_n;
	out->jacking = f->jack * lw->fy;
	return LOAD_OK;
}

double loads_spring_only(const struct load_frame *f, const struct load_wheel *lw)
{
	struct load_wrench w;
	double torque;
	int shaft;

	if (f->status != LOAD_OK)
		return NAN;
	loads_wrench(f, lw, &w, &torque, &shaft);
	return spring_of(f, w);
}

/* The side load's cancelling shift: the strut rod's two columns replaced
 * by two couples across the spring's line; their sum is the spring's
 * force times the shift's moment arm, e x d. */
const char *loads_cancel(const struct load_frame *f, const struct load_wheel *lw, double link_force,
                         vec3 *offset)
{
	struct load_frame g;
	struct load_wrench w;
	vec3 d = f->spring_dir, g1, g2, m;
	double x[LOAD_N], torque;
	int shaft;

	*offset = v3(NAN, NAN, NAN);
	if (f->status != LOAD_OK || !f->up.strut)
		return "only a strut has a side load";
	if (f->spring_arm)
		return "the spring is on the lower arm: moving it does not act on the strut";
	g = *f;
	g1 = v3_unit(v3_cross(d, fabs(d.x) < 0.6 ? v3(1, 0, 0) : v3(0, 1, 0)));
	g2 = v3_cross(d, g1);
	g.col[X_UP0] = (struct load_wrench){ v3(0, 0, 0), v3_scale(g1, f->ls) };
	g.col[X_UP1] = (struct load_wrench){ v3(0, 0, 0), v3_scale(g2, f->ls) };
	if (!factor(&g))
		return "the couples across the spring cannot replace the rod here";
	loads_wrench(&g, lw, &w, &torque, &shaft);
	if (f->link) {
		w.f = v3_axpy(w.f, link_force, f->link_col.f);
		w.m = v3_axpy(w.m, link_force, f->link_col.m);
	}
	solve_x(&g, w, 0, x);
	if (!(fabs(x[X_SPRING]) > 1e-9))
		return "the spring carries no force in this case";
	m = v3_add(v3_scale(g1, x[X_UP0] * f->ls), v3_scale(g2, x[X_UP1] * f->ls));
	*offset = v3_scale(v3_cross(d, m), 1.0 / x[X_SPRING]);
	return NULL;
}

/* The spring's line turned about its body end (S0, or the strut's C0)
 * until the side load vanishes: the spring's force is then one force
 * through that point, three unknowns in the rod's two and the spring's
 * one.  The line's unit direction from the upright towards the body end
 * into *dir. */
const char *loads_cancel_tilt(const struct load_frame *f, const struct load_wheel *lw,
                              double link_force, vec3 *dir)
{
	struct load_frame g;
	struct load_wrench w;
	vec3 top, fs;
	double x[LOAD_N], torque;
	int shaft;

	*dir = v3(NAN, NAN, NAN);
	if (f->status != LOAD_OK || !f->up.strut)
		return "only a strut has a side load";
	if (f->spring_arm)
		return "the spring is on the lower arm: turning it does not act on the strut";
	top = f->spring_own ? f->up.at[0] : f->r->g.pt[PT_S0];
	g = *f;
	g.col[X_UP0] = wrench_at(v3(1, 0, 0), top, f->c->A);
	g.col[X_UP1] = wrench_at(v3(0, 1, 0), top, f->c->A);
	g.col[X_SPRING] = wrench_at(v3(0, 0, 1), top, f->c->A);
	if (!factor(&g))
		return "a spring through its body end cannot replace the rod here";
	loads_wrench(&g, lw, &w, &torque, &shaft);
	if (f->link) {
		w.f = v3_axpy(w.f, link_force, f->link_col.f);
		w.m = v3_axpy(w.m, link_force, f->link_col.m);
	}
	solve_x(&g, w, 0, x);
	fs = v3(x[X_UP0], x[X_UP1], x[X_SPRING]);
	if (!(v3_norm(fs) > 1e-9))
		return "the spring carries no force in this case";
	*dir = v3_unit(fs);
	if (v3_dot(*dir, f->spring_dir) < 0)
		*dir = v3_scale(*dir, -1);
	return NULL;
}
