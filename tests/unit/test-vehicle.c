/* test-vehicle.c - instant centres, roll centre, anti-dive and anti-lift.
 *
 * Each check compares the velocity-state results (velocity.c) with a
 * computation of its own: planar mechanisms whose instant centres and roll
 * centres are worked by hand, the velocities of solved poses by central
 * differences, and mirror symmetry of two independently solved wheels.
 * Presets are read through the program's own loader. */
#include <math.h>
#include <string.h>

#include "arm.h"
#include "cmd.h"
#include "preset-load.h"
#include "engine.h"
#include "script.h"
#include "session.h"
#include "tap.h"

/* The car of the geometry made last: a preset's, or base_geom's. */
static struct vehicle veh;

static struct geom load_geom(const char *name)
{
	struct design d;
	preset_load(name, &d);
	veh = d.veh;
	return d.g;
}

/* A left wheel, forward +x, outward +y, centre plane y = 0, wheel centre
 * (0, 800, 0), radius 300, so the contact patch is (0, 800, -300). */
static void base_geom(struct geom *g)
{
	geom_init(g);
	g->kind = GEOM_WISHBONE;
	g->frame.fwd = 1;
	g->frame.out = 1;
	g->frame.side = SIDE_LEFT;
	g->radius = 300;
	vehicle_init(&veh);
	veh.centre_y = 0;
	veh.wheelbase = 2500;
	geom_set_point(g, PT_P, v3(0, 800, 0));
	geom_set_point(g, PT_A, v3(0, 750, -150));
	geom_set_point(g, PT_C, v3(0, 700, 150));
}

/* Front-view parallelogram: both arm axes along e (unit, no y part), both
 * arms 350 mm long and lateral, the tie rod a third equal, parallel link.
 * The upright translates: w = 0 at every travel. */
static void parallelogram(struct geom *g, vec3 e)
{
	vec3 a0 = v3(0, 400, -150);
	base_geom(g);
	geom_set_point(g, PT_D, v3_axpy(a0, -150, e));
	geom_set_point(g, PT_E, v3_axpy(a0, 150, e));
	geom_set_point(g, PT_C0, v3(0, 350, 150));
	geom_set_point(g, PT_B, v3(120, 730, 0));
	geom_set_point(g, PT_B0, v3(120, 380, 0));
}

/* Planar front view, arm axes along x, lower arm horizontal at z = -150,
 * upper arm line through C and q (y, z); the tie rod points at q, so there
 * is no steering rotation at design and q is the instant centre. */
static void meeting_arms(struct geom *g, double qy, double qz)
{
	vec3 q = v3(120, qy, qz), b = v3(120, 730, 0);
	double s = (350.0 - 700.0) / (qy - 700.0);
	base_geom(g);
	geom_set_point(g, PT_D, v3(-150, 400, -150));
	geom_set_point(g, PT_E, v3(150, 400, -150));
	geom_set_point(g, PT_C0, v3(0, 350, 150 + s * (qz - 150)));
	geom_set_point(g, PT_B, b);
	geom_set_point(g, PT_B0, v3_axpy(b, 350, v3_unit(v3_sub(q, b))));
}

/* Planar side view: arm axes along y, lower arm horizontal at z = -150
 * with its pivot 400 mm behind A, upper arm line through C and the point
 * (qx, qz) behind; a lateral tie rod does not steer a side-view motion. */
static void side_arms(struct geom *g, double qx, double qz)
{
	double zu = 150 + (-400.0) * (qz - 150) / qx;
	base_geom(g);
	geom_set_point(g, PT_D, v3(-400, 300, -150));
	geom_set_point(g, PT_E, v3(-400, 500, -150));
	geom_set_point(g, PT_C0, v3(-400, 500, zu));
	geom_set_point(g, PT_B, v3(100, 730, 0));
	geom_set_point(g, PT_B0, v3(100, 380, 0));
}

static int solve_at(const struct geom *g, struct rig *r, double travel, double rack,
                    struct pose *p, struct vstate *s)
{
	const char *why = NULL;
	if (solve_setup(r, g, &veh, &why) != SOLVE_OK) {
		tap_ok(0, "setup: %s", why ? why : "?");
		return 0;
	}
	if (solve_pose(r, travel, rack, NULL, p) != SOLVE_OK || !vel_state(&p->c, s)) {
		tap_ok(0, "pose at travel %g: %s", travel, solve_reason(p->status));
		return 0;
	}
	return 1;
}

/* Roll centre of a wheel and its mirror image solved on its own. */
static void pair_rc(const struct geom *g, double travel, double *h, double *lat)
{
	struct steer_rig sr;
	struct steer_spec spec = { .target = TARGET_ACKERMANN, .blend_lo = 0, .blend_hi = 0 };
	struct vline l[2];

	*h = *lat = NAN;
	if (steer_setup(&sr, g, &veh, &spec, NULL) != SOLVE_OK)
		return;
	for (int i = 0; i < 2; i++) {
		struct pose p;
		struct vstate s;
		if (solve_pose(&sr.axle.wheel[i], travel, 0, NULL, &p) != SOLVE_OK || !vel_state(&p.c, &s))
			return;
		l[i] = vel_rc_line(&s);
	}
	vel_roll_centre(l[0], l[1], veh.centre_y, 1, h, lat);
}

static void test_parallel_arms(void)
{
	struct geom g;
	struct rig r;
	struct pose p;
	struct vstate s;
	double y, z, h, lat;

	parallelogram(&g, v3(1, 0, 0));
	if (!solve_at(&g, &r, 0, 0, &p, &s))
		return;
	vpt_coords(vel_fvic(&s), s.T.y, s.T.z, &y, &z);
	tap_ok(isinf(y) && z == s.T.z && isinf(vpt_dist(vel_fvic(&s), s.T.y, s.T.z)),
	       "parallel arms: FVIC at infinity, level with the contact patch (y %g, z %g)", y, z);
	pair_rc(&g, 0, &h, &lat);
	tap_near(h, 0, 1e-9, "parallel horizontal arms: roll centre on the ground");
	tap_near(lat, 0, 1e-9, "parallel horizontal arms: roll centre on the centre plane");

	/* In bump the arms tilt by a (sin a = 30/350): the roll-centre line
	 * runs from the contact patch parallel to them, down inboard. */
	if (!solve_at(&g, &r, 30, 0, &p, &s))
		return;
	{
		double a = asin(30.0 / 350.0);
		pair_rc(&g, 30, &h, &lat);
		tap_near(h, -p.c.T.y * tan(a), 1e-7, "parallel arms at 30 mm bump: roll centre by hand");
		tap_near(lat, 0, 1e-7, "parallel arms at 30 mm bump: on the centre plane");
	}
}

static void test_meeting_arms(void)
{
	struct geom g;
	struct rig r;
	struct pose p;
	struct vstate s;
	struct vpt arm;
	double y, z, h, lat, ya, za;

	meeting_arms(&g, -1200, -150);
	if (!solve_at(&g, &r, 0, 0, &p, &s))
		return;
	vpt_coords(vel_fvic(&s), s.T.y, s.T.z, &y, &z);
	tap_near(y, -1200, 1e-8, "arms meeting at (-1200, -150): FVIC y");
	tap_near(z, -150, 1e-8, "arms meeting at (-1200, -150): FVIC z");
	tap_near(vpt_dist(vel_fvic(&s), s.T.y, s.T.z), hypot(2000, 150), 1e-8,
	         "arms meeting: front-view swing-arm length by hand");
	tap_ok(vel_arm_fvic(&r, &p.c, &arm), "arm-line construction applies to a wishbone");
	vpt_coords(arm, s.T.y, s.T.z, &ya, &za);
	tap_near(hypot(ya + 1200, za + 150), 0, 1e-8, "arms meeting: arm lines meet there too");
	/* contact patch (800, -300) to (-1200, -150): at y = 0, z = -240 */
	pair_rc(&g, 0, &h, &lat);
	tap_near(h, 60, 1e-8, "arms meeting: roll centre 60 mm above the ground, by hand");
	tap_near(lat, 0, 1e-9, "arms meeting: roll centre on the centre plane");
}

/* Central differences of solved poses: the velocity of the upright-fixed
 * point x (given at the pose at t) and the angular velocity. */
struct fd { vec3 v; vec3 w; };

static vec3 carried(const struct chain *from, const struct chain *to, vec3 x)
{
	vec3 l = v3_sub(x, from->A);
	mat3 m = from->M; /* x in the upright's design frame: M^T (x - A) */
	vec3 loc = v3(v3_dot(m.c0, l), v3_dot(m.c1, l), v3_dot(m.c2, l));
	return v3_add(to->A, m3_apply(to->M, loc));
}

static int central(const struct rig *r, double t, double q, const struct chain *c, vec3 x,
                   struct fd *out)
{
	const double h = 1e-3;
	struct pose a, b;
	mat3 d;

	if (solve_pose(r, t + h, q, NULL, &a) != SOLVE_OK || solve_pose(r, t - h, q, NULL, &b) != SOLVE_OK)
		return 0;
	out->v = v3_scale(v3_sub(carried(c, &a.c, x), carried(c, &b.c, x)), 0.5 / h);
	/* dM/dt M^T = [w]x */
	d.c0 = v3_scale(v3_sub(a.c.M.c0, b.c.M.c0), 0.5 / h);
	d.c1 = v3_scale(v3_sub(a.c.M.c1, b.c.M.c1), 0.5 / h);
	d.c2 = v3_scale(v3_sub(a.c.M.c2, b.c.M.c2), 0.5 / h);
	{
		mat3 m = c->M, k;
		/* k = d M^T: column j of k is sum_i d.ci * M[j][i] */
		k.c0 = v3_add(v3_add(v3_scale(d.c0, m.c0.x), v3_scale(d.c1, m.c1.x)), v3_scale(d.c2, m.c2.x));
		k.c1 = v3_add(v3_add(v3_scale(d.c0, m.c0.y), v3_scale(d.c1, m.c1.y)), v3_scale(d.c2, m.c2.y));
		k.c2 = v3_add(v3_add(v3_scale(d.c0, m.c0.z), v3_scale(d.c1, m.c1.z)), v3_scale(d.c2, m.c2.z));
		out->w = v3(0.5 * (k.c1.z - k.c2.y), 0.5 * (k.c2.x - k.c0.z), 0.5 * (k.c0.y - k.c1.x));
	}
	return 1;
}

static void ic_point(struct vpt p, const struct vstate *s, int side, vec3 *x)
{
	double u, v;
	if (side) {
		vpt_coords(p, s->T.x, s->T.z, &u, &v);
		*x = v3(u, s->T.y, v);
	} else {
		vpt_coords(p, s->T.y, s->T.z, &u, &v);
		*x = v3(s->T.x, u, v);
	}
}

static void test_central_differences(void)
{
	for (size_t k = 0; preset_name(k); k++) {
		struct geom g = load_geom(preset_name(k));
		struct rig r;
		double ev = 0, ew = 0, efv = 0, esv = 0;
		int n = 0, want;
		solve_setup(&r, &g, &veh, NULL);
		want = r.steers ? 15 : 5; /* an axle without a rack: rack 0 alone */
		for (double q = -30; q <= 30; q += 30)
			for (double t = -60; t <= 60; t += 30) {
				struct pose p;
				struct vstate s;
				struct fd d;
				vec3 xf, xs;
				if (!r.steers && q != 0)
					continue;
				if (solve_pose(&r, t, q, NULL, &p) != SOLVE_OK || !vel_state(&p.c, &s) ||
				    !central(&r, t, q, &p.c, s.T, &d))
					continue;
				n++;
				ev = fmax(ev, v3_dist(d.v, s.vT));
				ew = fmax(ew, v3_norm(v3_sub(d.w, s.w)) / v3_norm(s.w));
				/* the upright-fixed points at the instant centres do not
				 * move in their views (relative to the patch's speed) */
				ic_point(vel_fvic(&s), &s, 0, &xf);
				ic_point(vel_svic(&s), &s, 1, &xs);
				if (central(&r, t, q, &p.c, xf, &d))
					efv = fmax(efv, hypot(d.v.y, d.v.z) / v3_norm(s.vT));
				if (central(&r, t, q, &p.c, xs, &d))
					esv = fmax(esv, hypot(d.v.x, d.v.z) / v3_norm(s.vT));
			}
		tap_ok(n == want, "%s: %d poses solved", preset_name(k), want);
		tap_ok(ev < 1e-7, "%s: contact-patch point velocity matches central differences (%.1e)", preset_name(k), ev);
		tap_ok(ew < 1e-6, "%s: angular velocity matches central differences (rel %.1e)", preset_name(k), ew);
		tap_ok(efv < 1e-5, "%s: the point at the FVIC has no front-view velocity (rel %.1e)", preset_name(k), efv);
		tap_ok(esv < 1e-5, "%s: the point at the SVIC has no side-view velocity (rel %.1e)", preset_name(k), esv);
	}
}

/* Two wheels solved apart, at equal travel: roll centre on the centre plane. */
static void test_symmetric(void)
{
	for (size_t k = 0; preset_name(k); k++) {
		struct geom g = load_geom(preset_name(k));
		double e = 0;
		for (double t = -80; t <= 80; t += 20) {
			double h, lat;
			pair_rc(&g, t, &h, &lat);
			e = isnan(lat) ? INFINITY : fmax(e, fabs(lat));
		}
		tap_ok(e < 1e-6, "%s: symmetric poses put the roll centre on the centre plane (%.1e mm)",
		       preset_name(k), e);
	}
}

/* Translating upright on axes inclined by b (front end low): the contact
 * patch moves forward by tan b per mm of rise, the SVIC is at infinity,
 * so outboard and inboard brakes give the same angle. */
static void test_anti_dive_inclined(void)
{
	const double b = 7 * M_PI / 180, share = 0.65, L = 2600, h = 550;
	struct geom g;
	struct rig r;
	struct pose p;
	struct vstate s;

	parallelogram(&g, v3(cos(b), 0, -sin(b)));
	if (!solve_at(&g, &r, 0, 0, &p, &s))
		return;
	tap_ok(isinf(vpt_dist(vel_svic(&s), s.T.x, s.T.z)), "inclined parallel axes: SVIC at infinity");
	tap_near(vel_anti_tan(&s, 1, 0), tan(b), 1e-12, "inclined axes: tan theta at the patch is tan b");
	tap_near(vel_anti_tan(&s, 1, 1), tan(b), 1e-12, "inclined axes: the same through the wheel centre");
	tap_near(vel_anti_pct(vel_anti_tan(&s, 1, 0), share, L, h), 100 * share * L / h * tan(b), 1e-9,
	         "inclined axes: anti-dive % by hand");
	/* the same design described with forward -x: the sign follows */
	tap_near(vel_anti_tan(&s, -1, 0), -tan(b), 1e-12, "forward -x: the same motion is pro-dive");
}

/* Side-view arms meeting 2000 mm behind at ground + 150: from the contact
 * patch the line rises 150 in 2000 rearward, from the wheel centre it
 * falls 150 in 2000. */
static void test_anti_dive_side_view(void)
{
	struct geom g;
	struct rig r;
	struct pose p;
	struct vstate s;
	double x, z;

	side_arms(&g, -2000, -150);
	if (!solve_at(&g, &r, 0, 0, &p, &s))
		return;
	vpt_coords(vel_svic(&s), s.T.x, s.T.z, &x, &z);
	tap_near(x, -2000, 1e-8, "side-view arms: SVIC x by hand");
	tap_near(z, -150, 1e-8, "side-view arms: SVIC z by hand");
	tap_near(vpt_dist(vel_svic(&s), s.T.x, s.T.z), hypot(2000, 150), 1e-8,
	         "side-view arms: side-view swing-arm length by hand");
	tap_ok(isinf(vpt_dist(vel_fvic(&s), s.T.y, s.T.z)), "side-view arms: FVIC at infinity");
	tap_near(vel_anti_tan(&s, 1, 0), 150.0 / 2000, 1e-12, "side-view arms: outboard tan theta by hand");
	tap_near(vel_anti_tan(&s, 1, 1), -150.0 / 2000, 1e-12, "side-view arms: inboard tan theta by hand");
	tap_near(vel_anti_pct(150.0 / 2000, 0.7, 2500, 500), 100 * 0.7 * 5 * 0.075, 1e-12,
	         "anti-dive %: 100 share L/h tan");
}

/* Poses a warm sweep reaches by its first-order last step carry the
 * velocity state of the pose itself, as a fresh chain there has it (the
 * arm family's chain at the pose's angle; for the other kinds, the pose
 * solved cold, which Newton puts within 1e-11 mm of it). */
static void test_warm_rates(void)
{
	for (size_t k = 0; preset_name(k); k++) {
		struct geom g = load_geom(preset_name(k));
		struct rig r;
		struct solve_warm w = { 0 };
		double e = 0, q, tol;
		solve_setup(&r, &g, &veh, NULL);
		q = r.steers ? 10 : 0;
		tol = r.kind->upright ? 1e-12 : 1e-9;
		for (double t = -80; t <= 80; t += 0.5) {
			struct pose p, cold;
			struct chain c;
			if (solve_pose(&r, t, q, &w, &p) != SOLVE_OK ||
			    (r.kind->upright ? arm_chain(&r, p.c.theta, q, &c)
			                     : solve_pose(&r, t, q, NULL, &cold)) != SOLVE_OK) {
				e = INFINITY;
				break;
			}
			if (!r.kind->upright)
				c = cold.c;
			e = fmax(e, v3_norm(v3_sub(p.c.omega, c.omega)) / v3_norm(c.omega));
			e = fmax(e, v3_norm(v3_sub(p.c.dT, c.dT)) / v3_norm(c.dT));
		}
		tap_ok(e < tol, "%s: warm-started poses have the exact velocity state (rel %.1e)",
		       preset_name(k), e);
	}
}

static int roll_rig(const char *name, struct steer_rig *sr)
{
	struct geom g = load_geom(name);
	struct steer_spec spec = { .target = TARGET_ACKERMANN };
	return steer_setup(sr, &g, &veh, &spec, NULL) == SOLVE_OK;
}

/* |a - b|, 0 for two infinities: parallel roll-centre lines (the
 * trailing arm's, horizontal through both patches when the body rolls)
 * meet at infinity, on a side that horizontal lines do not define. */
static double gap(double a, double b)
{
	return isinf(a) && isinf(b) ? 0 : fabs(a - b);
}

/* Rolling the other way swaps the wheels and mirrors the roll centre. */
static void test_roll_mirror(void)
{
	for (size_t k = 0; preset_name(k); k++) {
		struct steer_rig sr;
		double e = 0;
		if (!roll_rig(preset_name(k), &sr))
			continue;
		for (double phi = 0.5; phi <= 4; phi += 0.5) {
			struct roll_pose a, b;
			if (roll_solve(&sr, phi, 0, CM_ALL, NULL, &a) != SOLVE_OK ||
			    roll_solve(&sr, -phi, 0, CM_ALL, NULL, &b) != SOLVE_OK) {
				e = INFINITY;
				break;
			}
			for (int i = 0; i < 2; i++) {
				e = fmax(e, fabs(a.camber[i] - b.camber[1 - i]));
				e = fmax(e, fabs(a.wheel[i].v[CH_TOE] - b.wheel[1 - i].v[CH_TOE]));
				e = fmax(e, fabs(a.travel[i] + a.travel[1 - i]));
			}
			e = fmax(e, fabs(a.track - b.track));
			e = fmax(e, gap(a.rc_height, b.rc_height));
			e = fmax(e, gap(a.rc_lateral, -b.rc_lateral));
		}
		tap_ok(e < 1e-7, "%s: a mirrored roll gives mirrored results (%.1e)", preset_name(k), e);
	}
}

/* The roll coefficients against central differences of rolled poses; at
 * zero roll the roll centre is the symmetric one on the centre plane. */
static void test_roll_coefficients(void)
{
	for (size_t k = 0; preset_name(k); k++) {
		struct steer_rig sr;
		struct roll_pose p, m, z;
		struct pose q;
		struct charac c;
		double cam[2], st[2], h = 1e-3, e = 0;
		if (!roll_rig(preset_name(k), &sr) || roll_coefficients(&sr, 0, cam, st) != SOLVE_OK ||
		    roll_solve(&sr, h, 0, CM_ALL, NULL, &p) != SOLVE_OK || roll_solve(&sr, -h, 0, CM_ALL, NULL, &m) != SOLVE_OK ||
		    roll_solve(&sr, 0, 0, CM_ALL, NULL, &z) != SOLVE_OK) {
			tap_ok(0, "%s: roll poses solve", preset_name(k));
			continue;
		}
		for (int i = 0; i < 2; i++) {
			e = fmax(e, fabs((p.camber[i] - m.camber[i]) / (2 * h) - cam[i]));
			e = fmax(e, fabs((p.wheel[i].v[CH_TOE] - m.wheel[i].v[CH_TOE]) / (2 * h) - st[i]));
		}
		tap_ok(e < 1e-6, "%s: roll camber and roll steer match central differences (%.1e)",
		       preset_name(k), e);
		solve_pose(&sr.axle.wheel[WHEEL_LEFT], 0, 0, NULL, &q);
		charac_compute(&sr.axle.wheel[WHEEL_LEFT], &q, CM_ALL, &c);
		tap_ok(fabs(z.rc_height - c.v[CH_RC_HEIGHT]) < 1e-9 && fabs(z.rc_lateral) < 1e-9,
		       "%s: at zero roll the roll centre is the symmetric one (%.6f mm)", preset_name(k),
		       z.rc_height);
	}
}

int main(void)
{
	test_parallel_arms();
	test_meeting_arms();
	test_central_differences();
	test_warm_rates();
	test_symmetric();
	test_anti_dive_inclined();
	test_anti_dive_side_view();
	test_roll_mirror();
	test_roll_coefficients();
	return tap_done();
}
