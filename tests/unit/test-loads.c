/* test-loads.c - unit tests of the static loads (loads.h; links libcmd
 * for the command language that builds the designs).
 *
 * Every check is against a computation of its own, never the code's
 * earlier output:
 *   - each body's equilibrium (upright, lower and upper arm, tie rod,
 *     strut rod, spring) and the whole suspension's, rebuilt here from
 *     the reported joint and member forces, to 1e-9 of the load, for
 *     every preset, every standard case and a user case, at steered and
 *     travelled poses, on both carriers, with the anti-roll bar, with
 *     inboard brakes and without a driven axle;
 *   - virtual work: the load's power against the spring's, the drop
 *     link's and the rack's, with the pose's exact velocity state, and
 *     with central differences of solved poses in wheel travel and in
 *     rack travel (the rack held);
 *   - one linear system of every body at once (two-force members with
 *     both end forces unknown, the strut rod as a body), solved by least
 *     squares, against the body-by-body solve;
 *   - a planar double wishbone with parallel arms worked by hand;
 *   - the jacking lines and the force-based roll centre against the
 *     kinematic roll centre; the force-based anti-dive and anti-lift
 *     against the kinematic ones;
 *   - the anti-roll bar's torque balance and roll split against the
 *     velocity state's rates;
 *   - the side load's cancelling spring offset: the design moved by it
 *     has no side load;
 *   - dead positions and bad cases: a status and a reason, no NaN. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <stdlib.h>

#include "engine.h"
#include "preset-load.h"
#include "script.h"
#include "session.h"
#include "tap.h"

static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }

static int design_of(const char *text, struct design *d)
{
	struct session s;
	int rc;

	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	rc = script_run_text(&s, text, "test");
	*d = s.d;
	session_free(&s);
	if (rc != 0)
		tap_ok(0, "the design builds: %.70s", text);
	return rc;
}

/* --- the applied load, worked here ------------------------------------ */

struct applied {
	vec3 F, X, M;   /* force at X; couple on the upright (N.mm), the shaft's included */
	vec3 body;      /* the couple the shaft puts on the body */
};

/* The tyre's axes: the heading, level and across the spin axis, and
 * left of it. */
static void tyre_axes(const struct rig *r, const struct chain *c, vec3 *x, vec3 *y)
{
	vec3 h = v3_unit(v3_cross(v3(0, 0, 1), c->spin));
	if (v3_dot(h, geom_fwd(&r->g)) < 0)
		h = v3_scale(h, -1);
	*x = h;
	*y = v3_cross(v3(0, 0, 1), h);
}

/* The force in the tyre's axes at the contact patch or the wheel centre;
 * its moment about the spin axis held by the brakes on the upright, or
 * by the shaft (drive on a driven axle; inboard brakes). */
static struct applied applied_of(const struct rig *r, const struct chain *c, const struct load_wheel *lw)
{
	struct applied a;
	vec3 s = v3_unit(c->spin), roll, hx, hy;
	double m;
	int shaft;

	tyre_axes(r, c, &hx, &hy);
	a.F = v3_add(v3_add(v3_scale(hx, lw->fx), v3_scale(hy, lw->fy)), v3(0, 0, lw->fz));
	a.X = lw->at == LOAD_AT_CENTRE ? c->P : c->T;
	a.M = v3(0, 0, 1000 * lw->mz);
	roll = v3_cross(s, v3_sub(c->P, c->T)); /* P's velocity for spin about +s */
	if (v3_dot(roll, geom_fwd(&r->g)) < 0)
		s = v3_scale(s, -1); /* s: the spin of forward rolling */
	m = v3_dot(s, v3_add(v3_cross(v3_sub(a.X, c->P), a.F), a.M));
	shaft = m > 0 ? r->veh.brakes_inboard : m < 0 ? (r->veh.front_driven || r->veh.brakes_inboard) : 0;
	a.body = v3(0, 0, 0);
	if (shaft) {
		a.M = v3_axpy(a.M, -m, s);
		a.body = v3_scale(s, m);
	}
	return a;
}

/* --- sums of forces and moments --------------------------------------- */

struct sum { vec3 f, m; };

static void add(struct sum *s, vec3 f, vec3 at)
{
	s->f = v3_add(s->f, f);
	s->m = v3_add(s->m, v3_cross(at, f));
}

static void couple(struct sum *s, vec3 m)
{
	s->m = v3_add(s->m, m);
}

/* The residual relative to a force scale and a length. */
static double rel(struct sum s, double f, double len)
{
	return dmax(v3_norm(s.f) / f, v3_norm(s.m) / (f * len));
}


/* --- every body's equilibrium ----------------------------------------- */

struct where {
	vec3 S, L, L0;     /* the spring's S and the drop link's ends at the pose */
	int spring_pts, own_spring, link;
	double strut;
};

static struct where where_of(const struct rig *r, const struct chain *c)
{
	struct where w = { 0 };
	struct arb_link al;
	vec3 v;

	w.spring_pts = spring_defined(&r->g) &&
	               mount_point(r, c, r->g.spring_carrier, r->g.pt[PT_S], &w.S, &v);
	w.own_spring = !w.spring_pts && r->g.kind == GEOM_MACPHERSON; /* the coaxial spring */
	w.link = arb_link_rate(r, c, &al);
	if (w.link) {
		w.L = al.L;
		w.L0 = al.L0;
	}
	return w;
}

/* A five-link's upright point, carried by the pose's rotation: the rod
 * end pt (alt where the design does not give pt). */
static vec3 rod_end(const struct rig *r, const struct chain *c, int pt, int alt)
{
	int q = geom_has(&r->g, pt) ? pt : alt;
	return v3_add(c->A, m3_apply(c->M, v3_sub(r->g.pt[q], r->g.pt[PT_A])));
}

/* The five-link's lower rods end at two points (A2 given). */
static int split_lower(const struct rig *r)
{
	return r->g.kind == GEOM_FIVELINK && geom_has(&r->g, PT_A2);
}

/* The five-link's rods on the upright besides D-A (in LJ_A) and the tie
 * rod: E-A2, F-C and G-C2, each its tension along itself towards its
 * body end at its upright end (a rod carries no other force). */
static void ml_upright(const struct rig *r, const struct chain *c, const struct loads *L, struct sum *up)
{
	const vec3 *p = r->g.pt;
	vec3 a2 = rod_end(r, c, PT_A2, PT_A), c2 = rod_end(r, c, PT_C2, PT_C);

	if (split_lower(r))
		add(up, v3_scale(v3_unit(v3_sub(p[PT_E], a2)), L->member[LM_LEG_AE]), a2);
	add(up, v3_scale(v3_unit(v3_sub(p[PT_F], c->C)), L->member[LM_LEG_CF]), c->C);
	add(up, v3_scale(v3_unit(v3_sub(p[PT_G], c2)), L->member[LM_LEG_CG]), c2);
}

/* A swing arm: the arm (the upright) under the load, its spring and drop
 * link and its bearings; the spring on the body; the body takes it all. */
static double pivot_bodies(const struct rig *r, const struct chain *c, const struct load_wheel *lw,
                           const struct loads *L, double *worst_body)
{
	const vec3 *p = r->g.pt;
	struct applied a = applied_of(r, c, lw);
	struct where w = where_of(r, c);
	double fs = dmax(v3_norm(a.F), 1e-3), len = r->reach, ts = L->member[LM_SPRING];
	double tl = w.link ? L->member[LM_DROP_LINK] : 0;
	vec3 on_s = v3_scale(v3_unit(v3_sub(p[PT_S0], w.S)), ts);
	vec3 on_l = w.link ? v3_scale(v3_unit(v3_sub(w.L0, w.L)), tl) : v3(0, 0, 0);
	struct sum arm = { 0 }, glob = { 0 }, part = { 0 };
	int two = geom_has(&r->g, PT_E) && kind_requires(r->g.kind, PT_E);

	add(&arm, a.F, a.X);
	couple(&arm, a.M);
	add(&arm, on_s, w.S);
	if (w.link)
		add(&arm, on_l, w.L);
	add(&arm, v3_scale(L->joint[LJ_D], -1), p[PT_D]);
	if (two)
		add(&arm, v3_scale(L->joint[LJ_E], -1), p[PT_E]);
	else
		couple(&arm, v3_scale(L->pivot_moment, -1000));
	*worst_body = rel(arm, fs, len);
	part.f = v3_sub(L->joint[LJ_S0], v3_scale(v3_unit(v3_sub(w.S, p[PT_S0])), ts));
	*worst_body = dmax(*worst_body, rel(part, fs, len));
	add(&glob, v3_scale(a.F, -1), a.X);
	couple(&glob, v3_scale(a.M, -1));
	add(&glob, L->joint[LJ_D], p[PT_D]);
	if (two)
		add(&glob, L->joint[LJ_E], p[PT_E]);
	else
		couple(&glob, v3_scale(L->pivot_moment, 1000));
	add(&glob, L->joint[LJ_S0], p[PT_S0]);
	if (w.link)
		add(&glob, v3_scale(on_l, -1), w.L0);
	return dmax(*worst_body, rel(glob, fs, len));
}

/* The worst residual of every body under lw, from the reported forces. */
static double bodies(const struct rig *r, const struct chain *c, const struct load_wheel *lw,
                     const struct loads *L, double *worst_body)
{
	const vec3 *p = r->g.pt;
	struct applied a = applied_of(r, c, lw);
	struct where w = where_of(r, c);
	double fs = dmax(v3_norm(a.F), 1e-3), len = r->reach, worst = 0;
	double ts = L->member[LM_SPRING], tl = w.link ? L->member[LM_DROP_LINK] : 0;
	vec3 ax = v3_unit(v3_sub(p[PT_C0], c->C));
	vec3 on_s = w.spring_pts ? v3_scale(v3_unit(v3_sub(p[PT_S0], w.S)), ts) : v3(0, 0, 0);
	vec3 on_l = w.link ? v3_scale(v3_unit(v3_sub(w.L0, w.L)), tl) : v3(0, 0, 0);
	int s_arm = w.spring_pts && r->g.spring_carrier == CARRIER_ARM;
	int l_arm = w.link && r->g.arb_carrier == CARRIER_ARM;
	struct sum up = { 0 }, arm = { 0 }, tie = { 0 }, glob = { 0 }, part = { 0 };

	if (kind_get(r->g.kind)->pivot)
		return pivot_bodies(r, c, lw, L, worst_body);
	/* the upright */
	add(&up, a.F, a.X);
	couple(&up, a.M);
	add(&up, v3_scale(L->joint[LJ_A], -1), c->A);
	add(&up, v3_scale(L->joint[LJ_B], -1), c->B);
	if (r->g.kind == GEOM_FIVELINK) /* the rods pull along themselves at their upright ends */
		ml_upright(r, c, L, &up);
	else if (r->g.kind == GEOM_WISHBONE)
		add(&up, v3_scale(L->joint[LJ_C], -1), c->C);
	else
		add(&up, L->side, p[PT_C0]);
	if (w.own_spring)
		add(&up, v3_scale(ax, ts), c->C);
	if (w.spring_pts && !s_arm)
		add(&up, on_s, w.S);
	if (w.link && !l_arm)
		add(&up, on_l, w.L);
	worst = dmax(worst, rel(up, fs, len));

	/* the lower arm, or the five-link's rod D-A alone */
	add(&arm, L->joint[LJ_A], c->A);
	add(&arm, v3_scale(L->joint[LJ_D], -1), p[PT_D]);
	if (!split_lower(r))
		add(&arm, v3_scale(L->joint[LJ_E], -1), p[PT_E]);
	if (s_arm)
		add(&arm, on_s, w.S);
	if (l_arm)
		add(&arm, on_l, w.L);
	worst = dmax(worst, rel(arm, fs, len));
	if (!s_arm && !l_arm) { /* the legs are two-force members */
		part.f = v3_sub(L->joint[LJ_D], v3_scale(v3_unit(v3_sub(c->A, p[PT_D])), L->member[LM_LEG_AD]));
		part.m = v3(0, 0, 0);
		worst = dmax(worst, rel(part, fs, len));
		part.f = v3_sub(L->joint[LJ_E], v3_scale(v3_unit(v3_sub(rod_end(r, c, PT_A2, PT_A), p[PT_E])),
		                                         L->member[LM_LEG_AE]));
		worst = dmax(worst, rel(part, fs, len));
	}

	/* the upper arm */
	if (r->g.kind == GEOM_FIVELINK) { /* two rods: each joint along its rod */
		vec3 c2 = rod_end(r, c, PT_C2, PT_C);
		part.f = v3_sub(L->joint[LJ_F], v3_scale(v3_unit(v3_sub(c->C, p[PT_F])), L->member[LM_LEG_CF]));
		worst = dmax(worst, rel(part, fs, len));
		part.f = v3_sub(L->joint[LJ_G], v3_scale(v3_unit(v3_sub(c2, p[PT_G])), L->member[LM_LEG_CG]));
		worst = dmax(worst, rel(part, fs, len));
	} else if (r->g.kind == GEOM_WISHBONE) {
		struct sum ua = { 0 };
		add(&ua, L->joint[LJ_C], c->C);
		if (geom_has(&r->g, PT_F)) {
			add(&ua, v3_scale(L->joint[LJ_F], -1), p[PT_F]);
			add(&ua, v3_scale(L->joint[LJ_G], -1), p[PT_G]);
			part.f = v3_sub(L->joint[LJ_F], v3_scale(v3_unit(v3_sub(c->C, p[PT_F])), L->member[LM_LEG_CF]));
			worst = dmax(worst, rel(part, fs, len));
		} else {
			vec3 n = v3_unit(v3_sub(p[PT_E], p[PT_D]));
			add(&ua, v3_scale(L->joint[LJ_UPPER], -1), p[PT_C0]);
			couple(&ua, v3_scale(L->upper_moment, -1000));
			worst = dmax(worst, fabs(v3_dot(L->upper_moment, n)) * 1000 / (fs * len));
		}
		worst = dmax(worst, rel(ua, fs, len));
	} else { /* the strut rod: the body on it at C0 balances the upright's */
		vec3 body_on_rod = v3_scale(L->joint[LJ_C0], -1);
		if (w.own_spring)
			body_on_rod = v3_axpy(body_on_rod, -ts, ax);
		part.f = v3_sub(body_on_rod, L->side);
		worst = dmax(worst, rel(part, fs, len));
		worst = dmax(worst, fabs(v3_dot(L->side, ax)) / fs);
		worst = dmax(worst, fabs(L->bending - v3_norm(L->side) * v3_dist(p[PT_C0], c->C) / 1000) /
		                        (fs * len / 1000));
	}

	/* the tie rod: two forces along it */
	add(&tie, L->joint[LJ_B], c->B);
	add(&tie, v3_scale(L->joint[LJ_B0], -1), c->B0);
	worst = dmax(worst, rel(tie, fs, len));
	worst = dmax(worst, fabs(v3_dot(L->joint[LJ_B0], v3_unit(v3_sub(c->B, c->B0))) -
	                         L->member[LM_TIE_ROD]) / fs);
	worst = dmax(worst, fabs(L->rack - L->joint[LJ_B0].y) / fs);
	if (w.spring_pts) { /* the spring on the body */
		part.f = v3_sub(L->joint[LJ_S0], v3_scale(v3_unit(v3_sub(w.S, p[PT_S0])), ts));
		worst = dmax(worst, rel(part, fs, len));
	}
	*worst_body = worst;

	/* the whole suspension: the body takes the load */
	add(&glob, v3_scale(a.F, -1), a.X);
	couple(&glob, v3_scale(a.M, -1)); /* the shaft's couple goes to the body past the pickups */
	add(&glob, L->joint[LJ_D], p[PT_D]);
	add(&glob, L->joint[LJ_E], p[PT_E]);
	add(&glob, L->joint[LJ_B0], c->B0);
	if ((r->g.kind == GEOM_WISHBONE && geom_has(&r->g, PT_F)) || r->g.kind == GEOM_FIVELINK) {
		add(&glob, L->joint[LJ_F], p[PT_F]);
		add(&glob, L->joint[LJ_G], p[PT_G]);
	} else if (r->g.kind == GEOM_WISHBONE) {
		add(&glob, L->joint[LJ_UPPER], p[PT_C0]);
		couple(&glob, v3_scale(L->upper_moment, 1000));
	} else {
		add(&glob, L->joint[LJ_C0], p[PT_C0]);
	}
	if (w.spring_pts)
		add(&glob, L->joint[LJ_S0], p[PT_S0]);
	if (w.link)
		add(&glob, v3_scale(on_l, -1), w.L0);
	return dmax(worst, rel(glob, fs, len));
}

/* --- virtual work ------------------------------------------------------ */

/* The upright-fixed point at x of pose c, at the pose d. */
static vec3 carried(const struct chain *c, const struct chain *d, vec3 x)
{
	vec3 b = v3_sub(x, c->A); /* M^T b: the body vector at design */
	vec3 b0 = v3(v3_dot(c->M.c0, b), v3_dot(c->M.c1, b), v3_dot(c->M.c2, b));
	return v3_add(d->A, m3_apply(d->M, b0));
}

/* The angular velocity taking rotation Mm to Mp over dt. */
static vec3 omega_of(mat3 mm, mat3 mp, double dt)
{
	/* R = Mp Mm^T; its skew part is sin(angle) along the axis */
	mat3 mt = { v3(mm.c0.x, mm.c1.x, mm.c2.x), v3(mm.c0.y, mm.c1.y, mm.c2.y),
	            v3(mm.c0.z, mm.c1.z, mm.c2.z) };
	mat3 R = m3_mul(mp, mt);
	return v3_scale(v3(R.c1.z - R.c2.y, R.c2.x - R.c0.z, R.c0.y - R.c1.x), 0.25 / dt);
}

/* The length of the spring at a pose. */
static double spring_len(const struct rig *r, const struct chain *c)
{
	struct where w = where_of(r, c);
	if (w.spring_pts)
		return v3_dist(w.S, r->g.pt[PT_S0]);
	return c->strut;
}

/* The power balance (relative to |F| per mm) along the path from pose
 * m to pose p (dt apart), rack moving by drack: load + spring + link -
 * rack force x drack = 0. */
static double power_fd(const struct rig *r, const struct chain *c, const struct chain *m,
                       const struct chain *p, double dt, double drack, const struct load_wheel *lw,
                       const struct loads *L)
{
	struct applied a = applied_of(r, c, lw);
	struct where w = where_of(r, c), wm = where_of(r, m), wp = where_of(r, p);
	vec3 v = v3_scale(v3_sub(carried(c, p, a.X), carried(c, m, a.X)), 1 / (2 * dt));
	vec3 om = omega_of(m->M, p->M, dt);
	double P = v3_dot(a.F, v) + v3_dot(a.M, om);

	P -= L->member[LM_SPRING] * (spring_len(r, p) - spring_len(r, m)) / (2 * dt);
	if (w.link) {
		vec3 vl = v3_scale(v3_sub(wp.L, wm.L), 1 / (2 * dt));
		P += L->member[LM_DROP_LINK] * v3_dot(v3_unit(v3_sub(w.L0, w.L)), vl);
	}
	if (drack != 0) /* the pinion holds the rack moving at drack mm per mm */
		P -= L->rack * drack;
	return fabs(P) / dmax(v3_norm(a.F), 1e-3);
}

/* The same with the pose's own velocity state (wheel travel, rack held). */
static double power_exact(const struct rig *r, const struct chain *c, const struct load_wheel *lw,
                          const struct loads *L)
{
	struct applied a = applied_of(r, c, lw);
	struct where w = where_of(r, c);
	struct vstate s = { 0 }; /* vel_state fills it; zero if it cannot */
	double P, ratio, len, rate;
	vec3 x, vl;

	vel_state(c, &s);
	P = v3_dot(a.F, vel_point(&s, a.X)) + v3_dot(a.M, s.w);
	if (w.spring_pts)
		spring_at(r, c, &len, &ratio, &rate);
	else
		ratio = c->dstrut / c->dTz;
	P -= L->member[LM_SPRING] * ratio;
	if (w.link) {
		mount_point(r, c, r->g.arb_carrier, r->g.pt[PT_L], &x, &vl);
		P += L->member[LM_DROP_LINK] * v3_dot(v3_unit(v3_sub(w.L0, w.L)), vl);
	}
	return fabs(P) / dmax(v3_norm(a.F), 1e-3);
}

/* The worst of both central-difference balances at (travel, rack). */
static double power_both(const struct rig *r, double travel, double rack, const struct chain *c,
                         const struct load_wheel *lw, const struct loads *L)
{
	const double h = 1e-3;
	struct pose m, p;
	double worst;

	solve_pose(r, travel - h, rack, NULL, &m);
	solve_pose(r, travel + h, rack, NULL, &p);
	worst = power_fd(r, c, &m.c, &p.c, h, 0, lw, L);
	if (!r->steers)
		return worst; /* no rack to move */
	solve_pose(r, travel, rack - h, NULL, &m);
	solve_pose(r, travel, rack + h, NULL, &p);
	return dmax(worst, power_fd(r, c, &m.c, &p.c, h, 1, lw, L));
}

/* --- the designs ------------------------------------------------------ */

static const char *const extras[] = {
	"",
	"point S 520 590 450\npoint S0 530 575 650\nset spring-carrier upright\n",
	"point S 600 560 240\npoint S0 600 540 620\nset spring-carrier arm\n",
	"point L 560 600 420\npoint L0 560 590 220\npoint K 760 590 240\nset arb-carrier upright\n"
	"set brakes inboard\n",
	"point L 620 520 245\npoint L0 620 510 420\npoint K 820 510 400\nset arb-carrier arm\n"
	"set front-driven off\n",
};

static const char *const wishbone_extras[] = {
	"point S 20 -150 -175\npoint S0 20 -190 250\nset spring-carrier arm\n",
	"point S 20 -60 0\npoint S0 20 -150 300\nset spring-carrier upright\n"
	"point L 40 -120 -180\npoint L0 40 -130 -30\npoint K -160 -130 -50\nset arb-carrier arm\n",
	"point S 20 -150 -175\npoint S0 20 -190 250\nset spring-carrier arm\npoint F -200 -356.77 160\n"
	"point G 180 -356.77 160\nset brakes inboard\n",
};

/* The swing arms (semitrailing, trailing: the arm between about x -420
 * and 0, y 640 to 720): the spring and the bar on the arm. */
static const char *const swing_extras[] = {
	"point S -120 660 310\npoint S0 -120 650 620\n",
	"point S -120 660 310\npoint S0 -100 640 600\nset spring-carrier upright\n"
	"point L -200 650 300\npoint L0 -200 640 180\npoint K -350 640 180\nset brakes inboard\n",
};

static void user_cases(struct load_wheel u[3])
{
	struct load_wheel a = { 1500, -2500, 6000, 120, LOAD_AT_CONTACT };
	struct load_wheel b = { -3000, 4000, 2000, -80, LOAD_AT_CENTRE };
	struct load_wheel c = { 2500, 1000, 3000, 0, LOAD_AT_CONTACT };
	u[0] = a;
	u[1] = b;
	u[2] = c;
}

struct tally {
	double body, global, exact, fd;
	int n, bad;
};

static void one_wheel(const struct rig *r, const struct pose *p, double travel, double rack,
                      const struct load_wheel *lw, const struct loads *L, struct tally *t)
{
	double body, all;

	if (L->status != LOAD_OK) {
		t->bad++;
		return;
	}
	all = bodies(r, &p->c, lw, L, &body);
	t->body = dmax(t->body, body);
	t->global = dmax(t->global, all);
	t->exact = dmax(t->exact, power_exact(r, &p->c, lw, L));
	t->fd = dmax(t->fd, power_both(r, travel, rack, &p->c, lw, L));
	t->n++;
}

/* Every case at a few poses; the other wheel checked on its mirror. */
static void sweep_cases(const struct design *d, const char *what)
{
	static const double travels[] = { -60, 0, 55 }, racks[] = { -30, 0, 20 };
	struct tally t = { 0 };
	struct load_wheel u[3];
	struct rig r;

	user_cases(u);
	if (solve_setup(&r, &d->g, &d->veh, NULL) != SOLVE_OK) {
		tap_ok(0, "%s: the rig", what);
		return;
	}
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			struct load_pose lp;
			int n = loads_case_count(&d->loads) + 3;
			if (!r.steers && racks[j] != 0)
				continue; /* an axle without a rack */
			if (loads_pose(&r, travels[i], racks[j], NULL, &lp) != LOAD_OK) {
				t.bad++;
				continue;
			}
			for (int k = 0; k < n; k++) {
				struct load_pair pair;
				struct load_axle ax;
				struct load_wheel om;
				const struct pose *q = lp.mir == &lp.fm ? &lp.p : &lp.q;
				if (k < loads_case_count(&d->loads))
					loads_case_pair(&d->loads, &d->veh, &d->g, k, &pair);
				else
					pair.mod = pair.other = u[k - loads_case_count(&d->loads)];
				loads_axle(&lp.fm, lp.mir, &pair, d->steer.pinion_radius, &ax);
				one_wheel(&r, &lp.p, travels[i], racks[j], &pair.mod, &ax.wheel[0], &t);
				om = pair.other;
				om.fy = -om.fy;
				om.mz = -om.mz;
				one_wheel(&r, q, travels[i], -racks[j], &om, &ax.wheel[1], &t);
			}
		}
	tap_ok(t.bad == 0 && t.n > 0, "%s: %d wheel loads solved, %d failed", what, t.n, t.bad);
	tap_ok(t.body <= 1e-9, "%s: every body in equilibrium, worst %.2g of the load", what, t.body);
	tap_ok(t.global <= 1e-9, "%s: the body takes the whole load, worst %.2g", what, t.global);
	tap_ok(t.exact <= 1e-9, "%s: virtual work, exact velocity state, worst %.2g N/mm per N", what, t.exact);
	tap_ok(t.fd <= 1e-6, "%s: virtual work, central differences in travel and rack, worst %.2g", what, t.fd);
	printf("# %s: residuals body %.2g global %.2g exact %.2g fd %.2g\n", what, t.body, t.global, t.exact, t.fd);
}

static void every_design(void)
{
	char text[1024];
	struct design d;

	for (size_t i = 0; preset_name(i); i++) {
		int dw;
		if (preset_load(preset_name(i), &d) != 0)
			continue;
		/* the extras fit the preset's geometry: the SUV's, a swing arm's, the 405's */
		dw = d.g.kind == GEOM_WISHBONE || d.g.kind == GEOM_FIVELINK ? 1 : kind_get(d.g.kind)->pivot ? 2 : 0;
		size_t n = dw == 1 ? sizeof wishbone_extras / sizeof *wishbone_extras
		         : dw == 2 ? sizeof swing_extras / sizeof *swing_extras : sizeof extras / sizeof *extras;
		for (size_t k = 0; k < n; k++) {
			snprintf(text, sizeof text, "preset %s\n%s", preset_name(i),
			         dw == 1 ? wishbone_extras[k] : dw == 2 ? swing_extras[k] : extras[k]);
			if (design_of(text, &d) != 0)
				continue;
			snprintf(text, sizeof text, "%s, setup %zu", preset_name(i), k);
			sweep_cases(&d, text);
		}
	}
}

/* A five-link with its lower and upper rods apart (A2, C2 of their
 * own): the whole six-member system, its rods each a two-force member. */
static void split_fivelink(void)
{
	struct design d;
	if (design_of("preset suv-fivelink\npoint A2 -40.2 -2 -181\npoint C2 -51 -71.77 206\n"
	              "point S 20 -60 0\npoint S0 20 -150 300\nset spring-carrier upright\n"
	              "point L 40 -60 -100\npoint L0 40 -70 -230\npoint K -160 -70 -250\n"
	              "set arb-carrier upright\n", &d) == 0)
		sweep_cases(&d, "split five-link");
}

/* --- one linear system of every body at once ------------------------- */

#define BIG_ROWS 48
#define BIG_COLS 40

struct big {
	double a[BIG_ROWS][BIG_COLS], b[BIG_ROWS];
	int m, n;
};

/* Rows r..r+2 of column j: the cross-product matrix of v (u x .). */
static void put_cross(struct big *s, int r, int j, vec3 u, double sign)
{
	s->a[r][j + 1] += -sign * u.z; s->a[r][j + 2] += sign * u.y;
	s->a[r + 1][j] += sign * u.z; s->a[r + 1][j + 2] += -sign * u.x;
	s->a[r + 2][j] += -sign * u.y; s->a[r + 2][j + 1] += sign * u.x;
}

static void put_eye(struct big *s, int r, int j, double sign)
{
	for (int i = 0; i < 3; i++)
		s->a[r + i][j + i] += sign;
}

static void put_vec(struct big *s, int r, int j, vec3 v, double sign)
{
	s->a[r][j] += sign * v.x;
	s->a[r + 1][j] += sign * v.y;
	s->a[r + 2][j] += sign * v.z;
}

/* min |a x - b| by Householder QR; 0 if a column has nothing left. */
static int lsq(struct big *s, double *x)
{
	for (int k = 0; k < s->n; k++) {
		double nrm = 0, alpha, vtv = 0;
		for (int i = k; i < s->m; i++)
			nrm += s->a[i][k] * s->a[i][k];
		nrm = sqrt(nrm);
		if (!(nrm > 1e-12))
			return 0;
		alpha = s->a[k][k] > 0 ? -nrm : nrm;
		s->a[k][k] -= alpha; /* v = x - alpha e1, in column k */
		for (int i = k; i < s->m; i++)
			vtv += s->a[i][k] * s->a[i][k];
		for (int j = k + 1; j <= s->n; j++) { /* column n is b */
			double dot = 0;
			for (int i = k; i < s->m; i++)
				dot += s->a[i][k] * (j < s->n ? s->a[i][j] : s->b[i]);
			for (int i = k; i < s->m; i++) {
				double *t = j < s->n ? &s->a[i][j] : &s->b[i];
				*t -= 2 * dot / vtv * s->a[i][k];
			}
		}
		s->a[k][k] = alpha;
	}
	for (int k = s->n - 1; k >= 0; k--) {
		double t = s->b[k];
		for (int j = k + 1; j < s->n; j++)
			t -= s->a[k][j] * x[j];
		x[k] = t / s->a[k][k];
	}
	return 1;
}

/* The members as two-force links p (upright) - q (body): unknowns a (the
 * link on the upright) and b (the body on the link), 6 each; the strut's
 * rod a body (the body's force on it at C0, the tube's force and couple
 * across the axis); the coaxial spring one unknown.  Rows: each link's
 * force and moment, the rod's, then the upright's.  The tensions into
 * t[] in the order of the links, then the rod's side force. */
static int big_solve(const struct rig *r, const struct chain *c, const struct load_wheel *lw,
                     int nl, const vec3 *p, const vec3 *q, int strut, double *t, vec3 *side)
{
	struct big *s = calloc(1, sizeof *s);
	struct applied a = applied_of(r, c, lw);
	vec3 ax = v3_unit(v3_sub(r->g.pt[PT_C0], c->C)), e1, e2, x0 = c->A;
	int up = 6 * nl + (strut ? 6 : 0), j = 6 * nl, ok;
	double x[BIG_COLS];

	s->m = up + 6;
	s->n = 6 * nl + (strut ? 8 : 0);
	for (int i = 0; i < nl; i++) {
		put_eye(s, 6 * i, 6 * i, -1);               /* -a_i + b_i = 0 */
		put_eye(s, 6 * i, 6 * i + 3, 1);
		put_cross(s, 6 * i + 3, 6 * i + 3, v3_sub(q[i], p[i]), 1); /* (q - p) x b_i = 0 */
		put_eye(s, up, 6 * i, 1);                   /* the upright: sum a_i ... */
		put_cross(s, up + 3, 6 * i, v3_sub(p[i], x0), 1);
	}
	if (strut) {
		e1 = v3_unit(v3_cross(ax, fabs(ax.x) < 0.6 ? v3(1, 0, 0) : v3(0, 1, 0)));
		e2 = v3_cross(ax, e1);
		put_eye(s, 6 * nl, j, 1);                                    /* rod: g + h = 0 */
		put_vec(s, 6 * nl, j + 3, e1, 1);
		put_vec(s, 6 * nl, j + 4, e2, 1);
		put_cross(s, 6 * nl + 3, j, v3_sub(r->g.pt[PT_C0], c->C), 1); /* (C0 - C) x g + k = 0 */
		put_vec(s, 6 * nl + 3, j + 5, e1, 1);
		put_vec(s, 6 * nl + 3, j + 6, e2, 1);
		put_vec(s, up, j + 3, e1, -1);                               /* the upright gets -h at C */
		put_vec(s, up, j + 4, e2, -1);
		put_vec(s, up + 3, j + 3, v3_cross(v3_sub(c->C, x0), e1), -1);
		put_vec(s, up + 3, j + 4, v3_cross(v3_sub(c->C, x0), e2), -1);
		put_vec(s, up + 3, j + 5, e1, -1);                           /* and -k */
		put_vec(s, up + 3, j + 6, e2, -1);
		put_vec(s, up, j + 7, ax, 1);                                /* the spring: t ax at C */
		put_vec(s, up + 3, j + 7, v3_cross(v3_sub(c->C, x0), ax), 1);
	}
	s->b[up] = -a.F.x; s->b[up + 1] = -a.F.y; s->b[up + 2] = -a.F.z;
	{
		vec3 m = v3_add(v3_cross(v3_sub(a.X, x0), a.F), a.M);
		s->b[up + 3] = -m.x; s->b[up + 4] = -m.y; s->b[up + 5] = -m.z;
	}
	ok = lsq(s, x);
	for (int i = 0; ok && i < nl; i++)
		t[i] = v3_dot(v3(x[6 * i], x[6 * i + 1], x[6 * i + 2]), v3_unit(v3_sub(q[i], p[i])));
	if (ok && strut) {
		t[nl] = x[j + 7];
		*side = v3_scale(v3_add(v3_scale(e1, x[j + 3]), v3_scale(e2, x[j + 4])), -1);
	}
	free(s);
	return ok;
}

static void all_at_once(const char *text, const char *what, int strut)
{
	struct design d;
	struct rig r;
	struct load_pose lp;
	struct load_wheel lw = { -2500, 1800, 5200, 90, LOAD_AT_CONTACT };
	struct loads L;
	double t[8], worst = 0;
	vec3 side = v3(0, 0, 0);

	if (design_of(text, &d) != 0 || solve_setup(&r, &d.g, &d.veh, NULL) != SOLVE_OK ||
	    loads_pose(&r, 35, 15, NULL, &lp) != LOAD_OK || loads_wheel(&lp.fm, &lw, 0, &L) != LOAD_OK) {
		tap_ok(0, "%s: the pose and its loads", what);
		return;
	}
	{
		const struct chain *c = &lp.p.c;
		const vec3 *g = d.g.pt;
		vec3 S, v;
		vec3 p[6] = { c->A, c->A, c->B }, q[6] = { g[PT_D], g[PT_E], c->B0 };
		int n = 3, id[6] = { LM_LEG_AD, LM_LEG_AE, LM_TIE_ROD };
		if (!strut) {
			mount_point(&r, c, CARRIER_UPRIGHT, g[PT_S], &S, &v);
			p[3] = p[4] = c->C;
			q[3] = g[PT_F];
			q[4] = g[PT_G];
			p[5] = S;
			q[5] = g[PT_S0];
			id[3] = LM_LEG_CF;
			id[4] = LM_LEG_CG;
			id[5] = LM_SPRING;
			n = 6;
		}
		if (!big_solve(&r, c, &lw, n, p, q, strut, t, &side)) {
			tap_ok(0, "%s: the system of every body has full rank", what);
			return;
		}
		for (int i = 0; i < n; i++)
			worst = dmax(worst, fabs(t[i] - L.member[id[i]]));
		if (strut) {
			worst = dmax(worst, fabs(t[n] - L.member[LM_SPRING]));
			worst = dmax(worst, v3_dist(side, L.side));
		}
	}
	tap_ok(worst <= 1e-9 * 5200, "%s: every body at once (least squares) agrees, worst %.2g N", what, worst);
}

static void second_method(void)
{
	all_at_once("preset peugeot405", "405 coaxial spring", 1);
	all_at_once("preset suv\npoint F -200 -356.77 160\npoint G 180 -356.77 160\n"
	            "point S 20 -60 0\npoint S0 20 -150 300\nset spring-carrier upright\n",
	            "SUV legs, spring on the upright", 0);
}

/* --- a planar double wishbone worked by hand -------------------------- */

static const char planar[] =
	"type wishbone\nset forward +x\nset outward +y\nset side left\nset centre 0\nset radius 300\n"
	"point A 0 700 100\npoint C 0 650 400\npoint D -150 200 100\npoint E 150 200 100\n"
	"point F -150 300 400\npoint G 150 300 400\npoint C0 0 300 400\npoint B 150 700 250\n"
	"point B0 150 300 250\npoint P 0 800 300\npoint S 0 680 200\npoint S0 0 680 600\n"
	"set spring-carrier upright\n";

static int planar_loads(const char *more, const struct load_wheel *lw, struct loads *L,
                        struct load_pose *lp, struct rig *r)
{
	char text[2048];
	struct design d;

	snprintf(text, sizeof text, "%s%s", planar, more);
	if (design_of(text, &d) != 0 || solve_setup(r, &d.g, &d.veh, NULL) != SOLVE_OK)
		return -1;
	loads_pose(r, 0, 0, NULL, lp);
	return loads_wheel(&lp->fm, lw, 0, L);
}

/* Vertical Fz and lateral Fy at the contact patch (0, 800, 0): the spring
 * (vertical) takes Fz; the moment about A of the load and the spring is
 * the upper arm's, at the height of C over A (300 mm):
 *     300 Fu = 100 Fz + 20 Fz + 100 Fy  (force on the upright along +y),
 * split over the legs C-F, C-G (each at 350 / 380.79 of the y direction);
 * the lower arm takes -(Fy + Fu) over A-D, A-E (500 / 522.02 each).  The
 * tie rod takes the moment of Fx about the steering axis A-C: 45000 t_y =
 * 25000 Fx (its lever 150 mm at B), so t = 5/9 of -Fx. */
static void by_hand(void)
{
	struct load_wheel lw = { 0, 2000, 5000, 0, LOAD_AT_CONTACT };
	struct load_pose lp;
	struct loads L;
	struct rig r;
	double fu = (120 * 5000 + 100 * 2000) / 300.0, cf = -fu * sqrt(150 * 150 + 350 * 350) / 700;
	double ad = (2000 + fu) * sqrt(150 * 150 + 500 * 500) / 1000;

	if (planar_loads("", &lw, &L, &lp, &r) != LOAD_OK) {
		tap_ok(0, "planar wishbone: loads");
		return;
	}
	tap_near(L.member[LM_SPRING], -5000, 1e-9, "planar: the spring takes Fz (compression)");
	tap_near(L.member[LM_LEG_CF], cf, 1e-8, "planar: upper leg C-F by the moment about A");
	tap_near(L.member[LM_LEG_CG], cf, 1e-8, "planar: upper leg C-G by the moment about A");
	tap_near(L.member[LM_LEG_AD], ad, 1e-8, "planar: lower leg A-D by the force balance");
	tap_near(L.member[LM_LEG_AE], ad, 1e-8, "planar: lower leg A-E by the force balance");
	tap_near(L.member[LM_TIE_ROD], 0, 1e-8, "planar: no moment about the steering axis, no tie-rod force");
	tap_near(L.jacking, 0, 1e-8, "planar: parallel horizontal arms, no jacking");
	lw.fx = -3000; /* braking, brakes outboard */
	lw.fy = 0;
	planar_loads("", &lw, &L, &lp, &r);
	tap_near(L.member[LM_TIE_ROD], 3000 * 5.0 / 9.0, 1e-8, "planar: the tie rod holds Fx's moment about A-C");
	tap_near(L.rack, 3000 * 5.0 / 9.0, 1e-8, "planar: the rack force is the tie rod's, along +y");
	tap_near(L.wheel_torque, 3000 * 0.3, 1e-9, "planar: the brake holds Fx R");
	tap_ok(!L.shaft, "planar: outboard brakes hold it on the upright");
}

/* --- jacking, force roll centre, anti-dive against the kinematics ----- */

/* The height above the line through a and b of (u, v), worked here. */
static double height_above(double ay, double az, double by, double bz, double u, double v)
{
	double gy = by - ay, gz = bz - az, g = sqrt(gy * gy + gz * gz);
	double ny = -gz / g, nz = gy / g;
	if (nz < 0) {
		ny = -ny;
		nz = -nz;
	}
	return (u - ay) * ny + (v - az) * nz;
}

/* One wheel's jacking line from its velocity state: through the contact
 * patch, along the tyre's lateral force (its front-view part) and the
 * vertical force through the links per N of it, -v(T) . y (virtual work,
 * the spring held).  Mirrored back for the other wheel. */
static struct vline jack_line(const struct rig *r, const struct chain *c, int other, double *jack)
{
	struct vstate s = { 0 }; /* vel_state fills it; zero if it cannot */
	vec3 hx, hy;
	struct vline l;

	vel_state(c, &s);
	tyre_axes(r, c, &hx, &hy);
	*jack = -v3_dot(s.vT, hy);
	l.u0 = c->T.y;
	l.v0 = c->T.z;
	l.du = hy.y;
	l.dv = *jack;
	if (other) { /* a force along the real wheel's y is along -y of its mirror image */
		l.u0 = 2 * r->veh.centre_y - l.u0;
		l.dv = -l.dv;
		*jack = -*jack;
	}
	return l;
}

/* The force-based anti-dive (braking along the heading at the contact
 * patch, or at the wheel centre with inboard brakes) and anti-lift (the
 * drive at the wheel centre) from the velocity state. */
static void anti_of(const struct rig *r, const struct chain *c, double *dive, double *lift)
{
	const struct vehicle *v = &r->veh;
	struct vstate s = { 0 }; /* vel_state fills it; zero if it cannot */
	vec3 hx, hy;

	vel_state(c, &s);
	tyre_axes(r, c, &hx, &hy);
	*dive = 100 * v->brake_front * v->wheelbase / v->cg_height * v3_dot(v->brakes_inboard ? s.vP : s.vT, hx);
	*lift = 100 * v->wheelbase / v->cg_height * v3_dot(s.vP, hx);
}

static void centres_at(const struct design *d, const struct rig *r, double travel, double rack,
                       double *worst_rc, double *worst_frc, double *worst_anti)
{
	struct load_wheel lw = { 0, 3000, 4000, 0, LOAD_AT_CONTACT };
	struct load_pair pair = { lw, lw };
	struct load_pose lp;
	struct load_axle ax;
	struct pose q;
	struct vline a, b;
	double c = d->veh.centre_y, ja, jb, fa, fb, h, rc, lat, dive, lift, fdive, flift;
	double left = r->g.frame.side == SIDE_LEFT ? r->g.frame.out : -r->g.frame.out;

	pair.other.fy = 1000; /* an unequal split */
	if (loads_pose(r, travel, rack, NULL, &lp) != LOAD_OK ||
	    loads_axle(&lp.fm, lp.mir, &pair, d->steer.pinion_radius, &ax) != LOAD_OK) {
		*worst_rc = INFINITY;
		return;
	}
	solve_pose(r, travel, -rack, NULL, &q);
	a = jack_line(r, &lp.p.c, 0, &ja);
	b = jack_line(r, &q.c, 1, &jb);
	vel_roll_centre(a, b, c, left, &rc, &lat);
	*worst_rc = dmax(*worst_rc, dmax(fabs(ax.lines_height - rc), fabs(ax.lines_lateral - lat)));
	fa = a.du * pair.mod.fy;
	fb = b.du * pair.other.fy;
	ja *= pair.mod.fy;
	jb *= pair.other.fy;
	h = (a.v0 * fa + b.v0 * fb - (a.u0 - c) * ja - (b.u0 - c) * jb) / (fa + fb);
	*worst_frc = dmax(*worst_frc, fabs(ax.frc_height - height_above(a.u0, a.v0, b.u0, b.v0, c, h)));
	*worst_frc = dmax(*worst_frc, fabs(ax.jacking - (ja + jb)));
	anti_of(r, &lp.p.c, &dive, &lift);
	loads_anti(&lp.fm, &fdive, &flift);
	*worst_anti = dmax(*worst_anti, fabs(fdive - dive));
	if (d->veh.front_driven)
		*worst_anti = dmax(*worst_anti, fabs(flift - lift));
}

/* At design, the wheel unsteered and without toe: the kinematic roll
 * centre, anti-dive and anti-lift of the vehicle level. */
static double kinematic_at_design(const struct design *d, const struct rig *r)
{
	struct load_wheel lw = { 0, 3000, 4000, 0, LOAD_AT_CONTACT };
	struct load_pair pair = { lw, lw };
	struct load_pose lp;
	struct load_axle ax;
	struct pose p;
	struct charac ch;
	double w, dive, lift;

	loads_pose(r, 0, 0, NULL, &lp);
	loads_axle(&lp.fm, lp.mir, &pair, d->steer.pinion_radius, &ax);
	charac_solve(r, 0, 0, CM_ALL, NULL, &p, &ch);
	w = dmax(fabs(ax.lines_height - ch.v[CH_RC_HEIGHT]), fabs(ax.frc_height - ch.v[CH_RC_HEIGHT]));
	loads_anti(&lp.fm, &dive, &lift);
	w = dmax(w, fabs(dive - ch.v[CH_ANTI_DIVE]));
	if (d->veh.front_driven)
		w = dmax(w, fabs(lift - ch.v[CH_ANTI_LIFT]));
	return w;
}

static void centres(const char *text, const char *what)
{
	static const double poses[][2] = { { 0, 0 }, { 40, 0 }, { -50, 0 }, { 30, 20 }, { -20, -35 } };
	struct design d;
	struct rig r;
	double rc = 0, frc = 0, anti = 0, kin;

	if (design_of(text, &d) != 0 || solve_setup(&r, &d.g, &d.veh, NULL) != SOLVE_OK)
		return;
	for (size_t i = 0; i < sizeof poses / sizeof *poses; i++)
		centres_at(&d, &r, poses[i][0], poses[i][1], &rc, &frc, &anti);
	kin = kinematic_at_design(&d, &r);
	tap_ok(rc <= 1e-6, "%s: the jacking lines from the velocity state, worst %.2g mm", what, rc);
	tap_ok(frc <= 1e-6, "%s: the force roll centre and the jacking forces from them, worst %.2g", what, frc);
	tap_ok(anti <= 1e-9, "%s: force-based anti-dive and anti-lift by virtual work, worst %.2g %%", what, anti);
	tap_ok(kin <= 1e-9, "%s: at design, the kinematic roll centre, anti-dive and anti-lift, worst %.2g", what, kin);
}

static void equal_split(void)
{
	struct design d;
	struct rig r;
	struct load_wheel lw = { 0, -4000, 5000, 0, LOAD_AT_CONTACT };
	struct load_pair pair = { lw, lw };
	struct load_pose lp;
	struct load_axle ax;
	struct pose p;
	struct charac ch;

	for (int k = 0; k < 2; k++) {
		design_of(k ? "preset suv\npoint S 20 -150 -175\npoint S0 20 -190 250\n" : "preset peugeot405", &d);
		solve_setup(&r, &d.g, &d.veh, NULL);
		loads_pose(&r, 0, 0, NULL, &lp);
		loads_axle(&lp.fm, lp.mir, &pair, 8, &ax);
		charac_solve(&r, 0, 0, CM_ALL, NULL, &p, &ch);
		tap_near(ax.frc_height, ch.v[CH_RC_HEIGHT], 1e-6,
		         k ? "SUV: force roll centre = kinematic, equal lateral forces at design"
		           : "405: force roll centre = kinematic, equal lateral forces at design");
	}
}

static void against_kinematics(void)
{
	centres("preset peugeot405", "405");
	centres("preset peugeot405\nset brakes inboard\nset front-driven off", "405 inboard brakes");
	centres("preset suv\npoint S 20 -150 -175\npoint S0 20 -190 250\n", "SUV");
	centres("preset suv\npoint S 20 -150 -175\npoint S0 20 -190 250\nset brakes inboard\n"
	        "point F -200 -356.77 160\npoint G 180 -356.77 160\n", "SUV legs, inboard brakes");
	equal_split();
}

/* --- the anti-roll bar ------------------------------------------------ */

/* The bar's equilibrium as a body (the links' forces on its levers, the
 * bushes at K and K' taking the rest), and the roll split from the
 * velocity state: z = (W_m - W_o) / (k_m + k_o + k_bar S^2), W the
 * load's power per mm, k the springs' wheel rates, S the levers' turns
 * per mm. */
static void bar(const char *text, const char *what)
{
	struct design d;
	struct rig r;
	struct load_pose lp;
	struct load_pair pair;
	struct load_axle ax;
	double worst_t = 0, worst_z = 0;

	if (design_of(text, &d) != 0 || solve_setup(&r, &d.g, &d.veh, NULL) != SOLVE_OK)
		return;
	for (int id = 0; id < loads_case_count(&d.loads); id++) {
		struct arb_link lm, lo;
		struct arb_wheel wm, wo;
		struct vstate sm = { 0 }, so = { 0 }; /* zero where vel_state cannot fill them */
		struct load_wheel om;
		vec3 K = d.g.pt[PT_K], Kb = v3(K.x, 2 * d.veh.centre_y - K.y, K.z), fm, fo, p0, p1, Rb;
		double Wm, Wo, len, ratio, rate, km, ko, kbar, S, z, gm, expect;
		struct sum bar = { 0 };
		const struct pose *q;

		loads_case_pair(&d.loads, &d.veh, &d.g, id, &pair);
		if (loads_pose(&r, 20, 0, NULL, &lp) != LOAD_OK ||
		    loads_axle(&lp.fm, lp.mir, &pair, 8, &ax) != LOAD_OK) {
			tap_ok(0, "%s: loads of case %d", what, id);
			return;
		}
		q = lp.mir == &lp.fm ? &lp.p : &lp.q;
		arb_link_rate(&r, &lp.p.c, &lm);
		arb_link_rate(&r, &q->c, &lo);
		fm = v3_scale(v3_unit(v3_sub(lm.L, lm.L0)), ax.wheel[0].member[LM_DROP_LINK]);
		fo = v3_scale(v3_unit(v3_sub(lo.L, lo.L0)), ax.wheel[1].member[LM_DROP_LINK]);
		fo.y = -fo.y;
		p0 = lm.L0;
		p1 = lo.L0;
		p1.y = 2 * d.veh.centre_y - p1.y;
		add(&bar, fm, p0);
		add(&bar, fo, p1);
		add(&bar, v3_scale(ax.K, -1), K);
		Rb = v3_scale(v3_add(v3_add(fm, fo), v3_scale(ax.K, -1)), -1); /* the other bush */
		add(&bar, Rb, Kb);
		worst_t = dmax(worst_t, rel(bar, dmax(v3_norm(fm), 1), 500));
		/* the split */
		vel_state(&lp.p.c, &sm);
		vel_state(&q->c, &so);
		om = pair.other;
		om.fy = -om.fy;
		om.mz = -om.mz;
		{
			struct applied am = applied_of(&r, &lp.p.c, &pair.mod), ao = applied_of(&r, &q->c, &om);
			Wm = v3_dot(am.F, vel_point(&sm, am.X)) + v3_dot(am.M, sm.w);
			Wo = v3_dot(ao.F, vel_point(&so, ao.X)) + v3_dot(ao.M, so.w);
		}
		if (spring_at(&r, &lp.p.c, &len, &ratio, &rate))
			km = rate;
		else
			km = d.veh.spring_rate * pow(lp.p.c.dstrut / lp.p.c.dTz, 2);
		if (spring_at(&r, &q->c, &len, &ratio, &rate))
			ko = rate;
		else
			ko = d.veh.spring_rate * pow(q->c.dstrut / q->c.dTz, 2);
		arb_wheel(&r, &lp.p.c, &wm);
		arb_wheel(&r, &q->c, &wo);
		kbar = d.veh.arb_rate * 1000 * 180 / M_PI;
		S = (wm.dtwist + wo.dtwist) * M_PI / 180;
		z = (Wm - Wo) / (km + ko + kbar * S * S);
		gm = v3_dot(v3_unit(v3_sub(lm.L0, lm.L)), lm.dL); /* the link's power per N on the wheel */
		expect = -kbar * S * z * wm.dtwist * M_PI / 180 / gm;
		worst_z = dmax(worst_z, fabs(ax.wheel[0].member[LM_DROP_LINK] - expect) / dmax(fabs(Wm), 1));
	}
	tap_ok(worst_t <= 1e-9, "%s: the bar in equilibrium on its bushes, worst %.2g", what, worst_t);
	tap_ok(worst_z <= 1e-9, "%s: the drop link's share of the roll from the velocity state, worst %.2g", what, worst_z);
}

static void bars(void)
{
	bar("preset peugeot405\npoint L 560 600 420\npoint L0 560 590 220\npoint K 760 590 240\n"
	    "set arb-carrier upright\n", "405 bar on the strut");
	bar("preset suv\npoint S 20 -60 0\npoint S0 20 -150 300\nset spring-carrier upright\n"
	    "point L 40 -120 -180\npoint L0 40 -130 -30\npoint K -160 -130 -50\nset arb-carrier arm\n",
	    "SUV bar on the lower arm");
}

/* --- the side load's cancelling offset -------------------------------- */

static double side_at_design(const char *text)
{
	struct design d;
	struct rig r;
	struct load_pose lp;
	struct load_pair pair;
	struct load_axle ax;

	if (design_of(text, &d) != 0 || solve_setup(&r, &d.g, &d.veh, NULL) != SOLVE_OK)
		return NAN;
	loads_pose(&r, 0, 0, NULL, &lp);
	loads_case_pair(&d.loads, &d.veh, &d.g, 0, &pair);
	loads_axle(&lp.fm, lp.mir, &pair, 8, &ax);
	return ax.wheel[0].side_load;
}

static void cancel_one(const char *base, const char *what, int coaxial)
{
	struct design d;
	struct rig r;
	struct load_pose lp;
	struct load_pair pair;
	vec3 e, s, s0;
	char text[2048];
	const char *why;
	double before;

	design_of(base, &d);
	solve_setup(&r, &d.g, &d.veh, NULL);
	loads_pose(&r, 0, 0, NULL, &lp);
	loads_case_pair(&d.loads, &d.veh, &d.g, 0, &pair);
	why = loads_cancel(&lp.fm, &pair.mod, 0, &e);
	tap_ok(why == NULL, "%s: a cancelling offset exists (%s)", what, why ? why : "yes");
	s = coaxial ? d.g.pt[PT_C] : d.g.pt[PT_S];
	s0 = coaxial ? d.g.pt[PT_C0] : d.g.pt[PT_S0];
	snprintf(text, sizeof text, "%s\npoint S %.17g %.17g %.17g\npoint S0 %.17g %.17g %.17g\n"
	         "set spring-carrier upright\n", base, s.x + e.x, s.y + e.y, s.z + e.z,
	         s0.x + e.x, s0.y + e.y, s0.z + e.z);
	before = side_at_design(base);
	tap_ok(side_at_design(text) <= 1e-9 * before, "%s: moved by (%.1f %.1f %.1f) mm the side load goes from %.1f N to %.2g N",
	       what, e.x, e.y, e.z, before, side_at_design(text));
}

/* Turned about its body end to the direction loads_cancel_tilt gives. */
static void tilt_one(const char *base, const char *what, int coaxial)
{
	struct design d;
	struct rig r;
	struct load_pose lp;
	struct load_pair pair;
	vec3 e, top;
	char text[2048];
	const char *why;
	double before, after;

	design_of(base, &d);
	solve_setup(&r, &d.g, &d.veh, NULL);
	loads_pose(&r, 0, 0, NULL, &lp);
	loads_case_pair(&d.loads, &d.veh, &d.g, 0, &pair);
	why = loads_cancel_tilt(&lp.fm, &pair.mod, 0, &e);
	tap_ok(why == NULL, "%s: a cancelling tilt exists (%s)", what, why ? why : "yes");
	top = coaxial ? d.g.pt[PT_C0] : d.g.pt[PT_S0];
	snprintf(text, sizeof text, "%s\npoint S %.17g %.17g %.17g\npoint S0 %.17g %.17g %.17g\n"
	         "set spring-carrier upright\n", base, top.x - 250 * e.x, top.y - 250 * e.y, top.z - 250 * e.z,
	         top.x, top.y, top.z);
	before = side_at_design(base);
	after = side_at_design(text);
	tap_ok(after <= 1e-9 * before, "%s: turned to (%.3f %.3f %.3f) about its top the side load goes from %.1f N to %.2g N",
	       what, e.x, e.y, e.z, before, after);
}

static void cancel(void)
{
	tilt_one("preset peugeot405", "405 coaxial spring", 1);
	tilt_one("preset peugeot405\npoint S 520 590 450\npoint S0 530 575 650\nset spring-carrier upright",
	         "405 spring S-S0", 0);
	cancel_one("preset peugeot405", "405 coaxial spring", 1);
	cancel_one("preset peugeot405\npoint S 520 590 450\npoint S0 530 575 650\nset spring-carrier upright",
	           "405 spring S-S0", 0);
}

/* --- what cannot be solved, and bad cases ----------------------------- */

static void dead(void)
{
	struct load_wheel lw = { 0, 0, 5000, 0, LOAD_AT_CONTACT };
	struct load_pose lp;
	struct loads L;
	struct rig r;
	struct design d;
	enum load_status s;

	s = planar_loads("point S0 400 680 200\n", &lw, &L, &lp, &r); /* a spring across its motion */
	tap_ok(s == LOAD_SINGULAR && L.why && strstr(L.why, "spring"), "a spring across its point's motion: %s: %s",
	       loads_code(s), L.why ? L.why : "");
	tap_ok(isnan(L.member[LM_TIE_ROD]) && isnan(L.side_load), "and no member force is given");
	design_of("preset suv", &d);
	solve_setup(&r, &d.g, &d.veh, NULL);
	s = loads_pose(&r, 0, 0, NULL, &lp);
	tap_ok(s == LOAD_NO_SPRING && strstr(lp.fm.why, "S and S0"), "a wishbone without a spring: %s", lp.fm.why);
	design_of("preset peugeot405", &d);
	solve_setup(&r, &d.g, &d.veh, NULL);
	s = loads_pose(&r, 400, 0, NULL, &lp);
	tap_ok(s == LOAD_BAD_POSE && loads_wheel(&lp.fm, &lw, 0, &L) == LOAD_BAD_POSE,
	       "a pose that does not solve: %s", lp.fm.why);
}

static void bad_cases(void)
{
	static const struct { const char *name; double f[4]; const char *says; } t[] = {
		{ "kerb", { NAN, 0, 0, 0 }, "finite" },
		{ "kerb", { 0, INFINITY, 0, 0 }, "finite" },
		{ "kerb", { 0, 0, 2e6, 0 }, "1e6" },
		{ "kerb", { 0, 0, 1, 2e5 }, "1e5" },
		{ "9lives", { 0, 0, 1, 0 }, "letter" },
		{ "a b", { 0, 0, 1, 0 }, "letter" },
		{ "", { 0, 0, 1, 0 }, "letter" },
		{ "a-name-far-too-long-for-it", { 0, 0, 1, 0 }, "letter" },
		{ "Braking", { 0, 0, 1, 0 }, "standard" },
	};
	struct load_spec s;

	for (size_t i = 0; i < sizeof t / sizeof *t; i++) {
		struct load_wheel w = { t[i].f[0], t[i].f[1], t[i].f[2], t[i].f[3], LOAD_AT_CONTACT };
		const char *why = loads_case_check(t[i].name, &w);
		tap_ok(why && strstr(why, t[i].says), "case '%s' refused: %s", t[i].name, why ? why : "accepted");
	}
	loads_spec_init(&s);
	for (int i = 0; i < LOAD_USER_MAX; i++) {
		char name[8];
		struct load_wheel w = { 0, 0, i, 0, LOAD_AT_CONTACT };
		snprintf(name, sizeof name, "u%d", i);
		loads_case_set(&s, name, &w);
	}
	{
		struct load_wheel w = { 0, 0, 1, 0, LOAD_AT_CONTACT };
		tap_ok(loads_case_set(&s, "onemore", &w) == -1 && loads_case_set(&s, "U3", &w) == 0 &&
		       s.n == LOAD_USER_MAX, "a full table refuses a new case and replaces one by name");
		tap_ok(loads_case_delete(&s, "u0") == 0 && s.n == LOAD_USER_MAX - 1 &&
		       strcmp(loads_case_name(&s, LOAD_STANDARD), "u1") == 0 && loads_case_delete(&s, "u0") == -1,
		       "delete by name keeps the order");
	}
}

/* The standard cases of the 405 by hand: 1400 kg, the CG 1500 mm ahead
 * of the rear axle of 2500, 550 mm high, brakes 70 % front, track
 * 1714.5 mm. */
static void standard_by_hand(void)
{
	struct design d;
	struct load_pair p;
	double g = 9.80665, w0 = 0.5 * 1400 * g * 1500 / 2500, mf = 1400 * 1500 / 2500.0;
	double dwx = 0.5 * 1400 * g * 550 / 2500, dwy = mf * g * 550 / 1714.5;

	design_of("preset peugeot405", &d);
	loads_case_pair(&d.loads, &d.veh, &d.g, loads_case_find(&d.loads, "static"), &p);
	tap_near(p.mod.fz, w0, 1e-9, "static: half the front axle's weight");
	loads_case_pair(&d.loads, &d.veh, &d.g, loads_case_find(&d.loads, "braking"), &p);
	tap_near(p.mod.fx, -0.5 * 0.7 * 1400 * g, 1e-9, "braking: half the front axle's share of 1 g");
	tap_near(p.mod.fz, w0 + dwx, 1e-9, "braking: plus the load moved forward");
	loads_case_pair(&d.loads, &d.veh, &d.g, loads_case_find(&d.loads, "corner-outer"), &p);
	tap_near(p.mod.fz, w0 + dwy, 1e-9, "corner-outer: plus the lateral transfer");
	tap_near(p.mod.fy, w0 + dwy, 1e-9, "corner-outer: 1 g of its load, inward (+y ISO for a right wheel)");
	tap_near(p.other.fy, w0 - dwy, 1e-9, "corner-outer: the inner wheel's, the same way");
	loads_case_pair(&d.loads, &d.veh, &d.g, loads_case_find(&d.loads, "pothole"), &p);
	tap_ok(p.mod.at == LOAD_AT_CENTRE && p.mod.fx == -2 * w0 && p.mod.fz == 3 * w0 && p.other.fz == w0,
	       "pothole: 2 and 3 static loads at the wheel centre, the other wheel at rest");
}

int main(void)
{
	every_design();
	split_fivelink();
	second_method();
	by_hand();
	against_kinematics();
	bars();
	cancel();
	dead();
	bad_cases();
	standard_by_hand();
	return tap_done();
}
