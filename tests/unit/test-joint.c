/* test-joint.c - ball-joint angles and the limits of a pose (joint.h)
 * against a computation of their own.
 *
 * At each pose the bodies' turns are rebuilt from the solved points alone:
 * the upright's from the frame of A, B and C, the lower arm's from D, E
 * and A, the upper arm's from C about its axis, the anti-roll bar's lever
 * by bisection for the drop link's length; the carried points follow.
 * Each joint's angle is then the arc cosine of a dot product: between the
 * stud's axis in its body and in the housing's, or, for a two-force link,
 * the change of the angle between the stud and the link.  Both presets,
 * with a bar and a spring/damper on either carrier, with default and with
 * set studs.  The mirrored wheel has the same angles at the mirrored
 * pose.  Then each limit is set just below and just above its value at a
 * pose: past it the pose has the limit's status and names it, short of it
 * the pose is solved. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "engine.h"
#include "script.h"
#include "session.h"
#include "tap.h"

#define DEG (180.0 / M_PI)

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
	tap_ok(rc == 0, "the design builds: %.70s", text);
	return rc;
}

/* ---- the independent computation ---- */

/* The rotation taking the orthonormal frame of (u, v) at design to the
 * one at the pose: columns e1, e2, e3 of each. */
struct frame { vec3 e1, e2, e3; };

static struct frame frame_of(vec3 u, vec3 v)
{
	struct frame f;
	f.e1 = v3_unit(u);
	f.e2 = v3_unit(v3_sub(v, v3_scale(f.e1, v3_dot(v, f.e1))));
	f.e3 = v3_cross(f.e1, f.e2);
	return f;
}

static vec3 rotate(struct frame from, struct frame to, vec3 x)
{
	double a = v3_dot(x, from.e1), b = v3_dot(x, from.e2), c = v3_dot(x, from.e3);
	return v3_add(v3_add(v3_scale(to.e1, a), v3_scale(to.e2, b)), v3_scale(to.e3, c));
}

static double acos_deg(vec3 u, vec3 v)
{
	double c = v3_dot(u, v) / (v3_norm(u) * v3_norm(v));
	return acos(fmax(-1, fmin(1, c))) * DEG;
}

/* The foot of x on the line through o along unit n. */
static vec3 foot(vec3 x, vec3 o, vec3 n)
{
	return v3_add(o, v3_scale(n, v3_dot(v3_sub(x, o), n)));
}

struct bodies {
	struct frame up0, up1, arm0, arm1, ua0, ua1;
	vec3 L, L0, S;     /* carried points at the pose */
	vec3 lev0, lev1;   /* the lever, square to the bar's axis, at design and here */
	int bar;
};

/* The lever end at the pose: on its circle about the bar's axis (through
 * K along y) at the drop link's length from L, the root nearest design
 * found by bisection on the lever's turn. */
static vec3 lever_end(const struct geom *g, vec3 L)
{
	vec3 K = g->pt[PT_K], r0 = v3_sub(g->pt[PT_L0], K);
	double link = v3_dist(g->pt[PT_L], g->pt[PT_L0]), lo = -0.6, hi = 0.6;
	double rad = hypot(r0.x, r0.z), phi0 = atan2(r0.z, r0.x);

	/* |N(x) - L| - link changes sign once over +-0.6 rad for these bars */
	for (int i = 0; i < 200; i++) {
		double m = 0.5 * (lo + hi), fm, flo;
		vec3 nm = v3(K.x + rad * cos(phi0 + m), g->pt[PT_L0].y, K.z + rad * sin(phi0 + m));
		vec3 nl = v3(K.x + rad * cos(phi0 + lo), g->pt[PT_L0].y, K.z + rad * sin(phi0 + lo));
		fm = v3_dist(nm, L) - link;
		flo = v3_dist(nl, L) - link;
		if ((fm < 0) == (flo < 0))
			lo = m;
		else
			hi = m;
	}
	return v3(K.x + rad * cos(phi0 + lo), g->pt[PT_L0].y, K.z + rad * sin(phi0 + lo));
}

static vec3 carried(const struct bodies *b, const struct geom *g, enum geom_carrier on, vec3 x0,
                    vec3 A)
{
	if (on == CARRIER_ARM)
		return v3_add(g->pt[PT_D], rotate(b->arm0, b->arm1, v3_sub(x0, g->pt[PT_D])));
	return v3_add(A, rotate(b->up0, b->up1, v3_sub(x0, g->pt[PT_A])));
}

static void rebuild(const struct geom *g, const struct chain *c, struct bodies *b)
{
	const vec3 *p = g->pt;
	vec3 n = v3_unit(v3_sub(p[PT_E], p[PT_D])), un = n, uo = p[PT_C0];

	b->up0 = frame_of(v3_sub(p[PT_B], p[PT_A]), v3_sub(p[PT_C], p[PT_A]));
	b->up1 = frame_of(v3_sub(c->B, c->A), v3_sub(c->C, c->A));
	b->arm0 = frame_of(n, v3_sub(p[PT_A], foot(p[PT_A], p[PT_D], n)));
	b->arm1 = frame_of(n, v3_sub(c->A, foot(c->A, p[PT_D], n)));
	if (geom_has(g, PT_F)) {
		un = v3_unit(v3_sub(p[PT_G], p[PT_F]));
		uo = p[PT_F];
	}
	b->ua0 = frame_of(un, v3_sub(p[PT_C], foot(p[PT_C], uo, un)));
	b->ua1 = frame_of(un, v3_sub(c->C, foot(c->C, uo, un)));
	b->bar = geom_has(g, PT_L) && geom_has(g, PT_L0) && geom_has(g, PT_K);
	if (b->bar) {
		b->L = carried(b, g, g->arb_carrier, p[PT_L], c->A);
		b->L0 = lever_end(g, b->L);
		b->lev0 = v3_sub(p[PT_L0], p[PT_K]);
		b->lev1 = v3_sub(b->L0, p[PT_K]);
		b->lev0.y = b->lev1.y = 0;
	}
	if (geom_has(g, PT_S))
		b->S = carried(b, g, g->spring_carrier, p[PT_S], c->A);
}

/* The stud of joint j at design: its setting, or its default. */
static vec3 stud0(const struct geom *g, int j, vec3 link)
{
	vec3 s = g->lim.stud[j];
	if (s.x != 0 || s.y != 0 || s.z != 0)
		return s;
	return joint_info(j)->on_axis ? v3_sub(g->pt[kind_get(g->kind)->axis_top], g->pt[PT_A]) : link;
}

/* A free two-force link: the change of its angle with the stud. */
static double free_link(vec3 s0, vec3 s, vec3 d0, vec3 d)
{
	return fabs(acos_deg(s, d) - acos_deg(s0, d0));
}

/* The lever's turn about y applied to x: by the angle from lev0 to lev1. */
static vec3 lever_turn(const struct bodies *b, vec3 x)
{
	double a = atan2(b->lev1.z, b->lev1.x) - atan2(b->lev0.z, b->lev0.x), co = cos(a), si = sin(a);
	/* a turn by a about -y takes x to z: (x, z) -> (x cos - z sin, x sin + z cos) */
	return v3(x.x * co - x.z * si, x.y, x.x * si + x.z * co);
}

static double independent(const struct geom *g, const struct chain *c, const struct bodies *b, int j)
{
	const vec3 *p = g->pt;
	vec3 n = v3_unit(v3_sub(p[PT_E], p[PT_D])), s;

	switch (j) {
	case JT_A:
		s = stud0(g, j, v3_sub(foot(p[PT_A], p[PT_D], n), p[PT_A]));
		return acos_deg(rotate(b->up0, b->up1, s), rotate(b->arm0, b->arm1, s));
	case JT_B:
		s = stud0(g, j, v3_sub(p[PT_B0], p[PT_B]));
		return free_link(s, rotate(b->up0, b->up1, s), v3_sub(p[PT_B0], p[PT_B]), v3_sub(c->B0, c->B));
	case JT_B0:
		s = stud0(g, j, v3_sub(p[PT_B], p[PT_B0]));
		return free_link(s, s, v3_sub(p[PT_B], p[PT_B0]), v3_sub(c->B, c->B0));
	case JT_C:
		s = stud0(g, j, v3_scale(b->ua0.e2, -1));
		return acos_deg(rotate(b->up0, b->up1, s), rotate(b->ua0, b->ua1, s));
	case JT_C0:
		s = stud0(g, j, v3_sub(p[PT_C], p[PT_C0]));
		return free_link(s, s, v3_sub(p[PT_C], p[PT_C0]), v3_sub(c->C, p[PT_C0]));
	case JT_L:
		s = stud0(g, j, v3_sub(p[PT_L0], p[PT_L]));
		return free_link(s, g->arb_carrier == CARRIER_ARM ? rotate(b->arm0, b->arm1, s)
		                                                  : rotate(b->up0, b->up1, s),
		                 v3_sub(p[PT_L0], p[PT_L]), v3_sub(b->L0, b->L));
	case JT_L0:
		s = stud0(g, j, v3_sub(p[PT_L], p[PT_L0]));
		return free_link(s, lever_turn(b, s), v3_sub(p[PT_L], p[PT_L0]), v3_sub(b->L, b->L0));
	case JT_S:
		s = stud0(g, j, v3_sub(p[PT_S0], p[PT_S]));
		return free_link(s, g->spring_carrier == CARRIER_ARM ? rotate(b->arm0, b->arm1, s)
		                                                     : rotate(b->up0, b->up1, s),
		                 v3_sub(p[PT_S0], p[PT_S]), v3_sub(p[PT_S0], b->S));
	case JT_S0:
		s = stud0(g, j, v3_sub(p[PT_S], p[PT_S0]));
		return free_link(s, s, v3_sub(p[PT_S], p[PT_S0]), v3_sub(b->S, p[PT_S0]));
	}
	return NAN;
}

/* ---- the subjects ---- */

struct subject { const char *name, *text; };
static const struct subject subjects[] = {
	{ "405, bar on the arm, spring on the strut",
	  "preset peugeot405; set arb-carrier arm; set spring-carrier upright; point L 560 620 190; "
	  "point L0 560 590 390; point K 390 560 370; point S 530 640 210; point S0 540 560 700" },
	{ "405, set studs", "preset peugeot405; set arb-carrier upright; set spring-carrier arm; "
	  "point L 560 620 190; point L0 560 590 390; point K 390 560 370; point S 530 640 210; "
	  "point S0 540 560 700; set stud-a 0.1 -0.2 1; set stud-b 0 0 1; set stud-b0 0 1 0.3; "
	  "set stud-c0 0.2 0.1 1; set stud-l 1 0 0; set stud-l0 0 1 0; set stud-s 0 0.3 1; "
	  "set stud-s0 1 1 1" },
	{ "SUV, bar on the upright, spring on the arm",
	  "preset suv; set arb-carrier upright; set spring-carrier arm; point L -20 -150 -185; "
	  "point L0 -20 -180 15; point K -190 -220 35; point S 0 -100 -170; point S0 0 -200 300" },
	{ "SUV with F and G, set studs", "preset suv; point F -200 -356.77 150; point G 180 -356.77 170; "
	  "set stud-c 0.3 -0.1 1; set stud-a 0 0.2 1; set stud-b 0 -1 0.1" },
};

static const double poses[][2] = { { -70, -40 }, { -70, 35 }, { 0, 0 }, { 0, 30 }, { 55, -40 }, { 55, 35 } };
#define NPOSES (sizeof poses / sizeof poses[0])

static void angles(const struct subject *sj)
{
	struct design d;
	struct rig r;
	const char *why;

	if (design_of(sj->text, &d) < 0 || solve_setup(&r, &d.g, &d.veh, &why) != SOLVE_OK) {
		tap_ok(0, "%s: set up", sj->name);
		return;
	}
	for (size_t k = 0; k < NPOSES; k++) {
		struct pose p;
		struct bodies b;
		double worst = 0;
		int n = 0;
		if (solve_pose(&r, poses[k][0], poses[k][1], NULL, &p) != SOLVE_OK) {
			tap_ok(0, "%s: pose %g %g solves", sj->name, poses[k][0], poses[k][1]);
			continue;
		}
		rebuild(&d.g, &p.c, &b);
		for (int j = 0; j < JT_COUNT; j++) {
			double got = joint_angle(&r, &p.c, j), want;
			if (!joint_defined(&d.g, j)) {
				tap_ok(isnan(got), "%s: joint %s not defined: NaN", sj->name, joint_info(j)->name);
				continue;
			}
			want = independent(&d.g, &p.c, &b, j);
			n++;
			if (!(fabs(got - want) <= 2e-6)) {
				tap_ok(0, "%s at %g, %g: joint %s %.9f deg, by the dot product %.9f", sj->name,
				       poses[k][0], poses[k][1], joint_info(j)->name, got, want);
				worst = INFINITY;
			}
			worst = fmax(worst, fabs(got - want));
			if (poses[k][0] == 0 && poses[k][1] == 0)
				tap_ok(fabs(got) <= 1e-12, "%s: joint %s is 0 at design (%g)", sj->name,
				       joint_info(j)->name, got);
		}
		tap_ok(worst <= 2e-6, "%s at travel %g, rack %g: %d joint angles by the dot product (worst %.2g deg)",
		       sj->name, poses[k][0], poses[k][1], n, worst);
	}
}

/* The mirrored wheel at (t, -q) is this one's mirror image at (t, q). */
static void mirror(void)
{
	struct design d;
	struct geom m;
	struct rig r, rm;
	const char *why;

	if (design_of(subjects[1].text, &d) < 0)
		return;
	geom_mirror(&d.g, d.veh.centre_y, &m);
	if (solve_setup(&r, &d.g, &d.veh, &why) != SOLVE_OK || solve_setup(&rm, &m, &d.veh, &why) != SOLVE_OK) {
		tap_ok(0, "mirror: set up");
		return;
	}
	for (size_t k = 0; k < NPOSES; k++) {
		struct pose p, q;
		double worst = 0;
		solve_pose(&r, poses[k][0], poses[k][1], NULL, &p);
		solve_pose(&rm, poses[k][0], -poses[k][1], NULL, &q);
		for (int j = 0; j < JT_COUNT; j++)
			if (joint_defined(&d.g, j))
				worst = fmax(worst, fabs(joint_angle(&r, &p.c, j) - joint_angle(&rm, &q.c, j)));
		tap_ok(p.status == SOLVE_OK && q.status == SOLVE_OK && worst < 1e-9,
		       "mirror at %g, %g: the other wheel's joints agree (worst %.2g deg)", poses[k][0],
		       poses[k][1], worst);
	}
}

/* ---- limits ---- */

/* Pose (t, q) of d with one limit set to value v: its status and hit. */
static enum solve_status with_limit(const struct design *d0, double *field_in_copy_offset, double v,
                                    double t, double q, struct limit_hit *hit)
{
	struct design d = *d0;
	struct rig r;
	struct pose p;
	const char *why;

	*(double *)((char *)&d + ((char *)field_in_copy_offset - (char *)d0)) = v;
	if (solve_setup(&r, &d.g, &d.veh, &why) != SOLVE_OK)
		return SOLVE_BAD_GEOM;
	solve_pose(&r, t, q, NULL, &p);
	*hit = p.hit;
	return p.status;
}

static void one_limit(const struct subject *sj, struct design *d, double *field, double value, int id,
                      enum solve_status past, double eps, const char *what)
{
	struct limit_hit h;
	int lower = id == LIM_STRUT_MIN || id == LIM_SPRING_MIN;
	double t = 55, q = 35;
	enum solve_status s1 = with_limit(d, field, lower ? value + eps : value - eps, t, q, &h);
	char text[200];

	limit_text(&h, text, sizeof text);
	tap_ok(s1 == past && h.id == id && fabs(h.value - value) < 1e-9,
	       "%s: just past %s (%.9f) the pose has status %s: %s", sj->name, what, value,
	       solve_code(s1), text);
	tap_ok(id >= JT_COUNT || strstr(text, joint_info(id)->name) != NULL, "%s: the reason names joint %s",
	       sj->name, id < JT_COUNT ? joint_info(id)->name : "-");
	s1 = with_limit(d, field, lower ? value - eps : value + eps, t, q, &h);
	tap_ok(s1 == SOLVE_OK, "%s: just short of %s the pose is solved (%s)", sj->name, what, solve_code(s1));
}

static void limits(const struct subject *sj)
{
	struct design d;
	struct rig r;
	struct pose p;
	const char *why;

	if (design_of(sj->text, &d) < 0 || solve_setup(&r, &d.g, &d.veh, &why) != SOLVE_OK ||
	    solve_pose(&r, 55, 35, NULL, &p) != SOLVE_OK) {
		tap_ok(0, "%s: limits set up", sj->name);
		return;
	}
	for (int j = 0; j < JT_COUNT; j++) {
		char what[40];
		if (!joint_defined(&d.g, j))
			continue;
		snprintf(what, sizeof what, "limit-%s", joint_info(j)->setting);
		one_limit(sj, &d, &d.g.lim.joint_max[j], joint_angle(&r, &p.c, j), j, SOLVE_JOINT, 1e-6, what);
	}
	if (!isnan(joint_strut(&p.c))) {
		one_limit(sj, &d, &d.g.lim.strut_min, joint_strut(&p.c), LIM_STRUT_MIN, SOLVE_STROKE, 1e-6, "strut-min");
		one_limit(sj, &d, &d.g.lim.strut_max, joint_strut(&p.c), LIM_STRUT_MAX, SOLVE_STROKE, 1e-6, "strut-max");
	}
	if (!isnan(joint_spring(&r, &p.c))) {
		one_limit(sj, &d, &d.g.lim.spring_min, joint_spring(&r, &p.c), LIM_SPRING_MIN, SOLVE_STROKE, 1e-6, "spring-min");
		one_limit(sj, &d, &d.g.lim.spring_max, joint_spring(&r, &p.c), LIM_SPRING_MAX, SOLVE_STROKE, 1e-6, "spring-max");
		tap_near(joint_spring(&r, &p.c), v3_dist(mount_place(&r, &p.c, d.g.spring_carrier, d.g.pt[PT_S]),
		         d.g.pt[PT_S0]), 1e-12, "the spring's length is S to S0");
	}
}

/* A sweep carries the status on, and its rows name the limit. */
static void sweep(void)
{
	struct design d;
	struct rig r;
	struct table t;
	struct sweep_spec sp = { SWEEP_TRAVEL, { -300, 400, 50 }, { 0, 0, 1 } };
	const char *why;
	int stroke = 0;

	if (design_of("preset peugeot405; set strut-min 130", &d) < 0 ||
	    solve_setup(&r, &d.g, &d.veh, &why) != SOLVE_OK)
		return;
	table_init(&t);
	sweep_run(&r, &sp, CM_ALL, &t, &why);
	for (size_t i = 0; i < t.n; i++)
		if (t.row[i].status == SOLVE_STROKE) {
			char buf[160];
			stroke++;
			tap_ok(t.row[i].v[CH_TRAVEL] == 350 && t.row[i].hit.id == LIM_STRUT_MIN &&
			       strstr(charac_reason(&t.row[i], buf, sizeof buf), "strut-min 130") != NULL,
			       "405 sweep: travel 350 is past strut-min 130: %s", buf);
		}
	tap_ok(stroke == 1, "405 sweep -300..400: one pose past the bump stop (%d)", stroke);
	table_free(&t);
}

int main(void)
{
	for (size_t i = 0; i < sizeof subjects / sizeof subjects[0]; i++)
		angles(&subjects[i]);
	mirror();
	for (size_t i = 0; i < sizeof subjects / sizeof subjects[0]; i++)
		limits(&subjects[i]);
	sweep();
	return tap_done();
}
