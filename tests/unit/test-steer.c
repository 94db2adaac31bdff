/* test-steer.c - unit tests of the two-wheel steering (links the engine).
 *
 * The targets against the closed-form Ackermann identities (thesis eqs.
 * 4-16..4-21), left/right symmetry of a mirrored axle, a vehicle made
 * exactly Ackermann at one rack travel, and the inverse rack solve. */
#include <math.h>

#include "preset-load.h"
#include "engine.h"
#include "tap.h"

#define RAD (M_PI / 180.0)
#define DEG (180.0 / M_PI)

/* The car of the preset load read last (the default one before). */
static struct vehicle veh;

static void load(const char *name, struct geom *g)
{
	struct design d;
	preset_load(name, &d);
	*g = d.g;
	veh = d.veh;
}

static double cotd(double d) { return 1.0 / tan(d * RAD); }

static void test_identities(void)
{
	const double w = 1714.5, l = 2500;
	struct steer_spec ack = { .target = TARGET_ACKERMANN, .blend_lo = 6, .blend_hi = 10 };
	struct steer_spec anti = { .target = TARGET_ANTI, .blend_lo = 6, .blend_hi = 10 };
	struct steer_spec par = { .target = TARGET_PARALLEL, .blend_lo = 6, .blend_hi = 10 };
	struct steer_spec per = { .target = TARGET_PERFECT, .blend_lo = 6, .blend_hi = 10 };
	double e_ack = 0, e_anti = 0, e_par = 0, e_per = 0, jump = 0;

	for (double di = 0.5; di <= 45; di += 0.5) {
		double o_ack = steer_target_outer(&ack, w, l, di), o_anti = steer_target_outer(&anti, w, l, di);
		double o_per = steer_target_outer(&per, w, l, di);
		e_ack = fmax(e_ack, fabs(cotd(o_ack) - cotd(di) - w / l));
		e_anti = fmax(e_anti, fabs(cotd(di) - cotd(o_anti) - w / l));
		e_par = fmax(e_par, fabs(steer_target_outer(&par, w, l, di) - di));
		if (di <= 6)
			e_per = fmax(e_per, fabs(o_per - o_anti));
		else if (di >= 10)
			e_per = fmax(e_per, fabs(o_per - o_ack));
		else if (o_per < fmin(o_ack, o_anti) - 1e-12 || o_per > fmax(o_ack, o_anti) + 1e-12)
			e_per = 1;
	}
	tap_ok(e_ack < 1e-12, "Ackermann target: cot do - cot di = w/l (eq. 4-18), %.1e", e_ack);
	tap_ok(e_anti < 1e-12, "anti-Ackermann target: cot di - cot do = w/l (eq. 4-20), %.1e", e_anti);
	tap_ok(e_par == 0, "parallel target: do = di");
	tap_ok(e_per < 1e-12, "perfect target: anti below 6 deg, Ackermann above 10, between in between");
	for (double b = 6; b <= 10; b += 4) { /* continuity at the blend bounds */
		jump = fmax(jump, fabs(steer_target_outer(&per, w, l, b + 1e-9) - steer_target_outer(&per, w, l, b - 1e-9)));
	}
	tap_ok(jump < 1e-6, "perfect target is continuous at its bounds (%.1e)", jump);
	/* eq. 4-16, 4-17: one turning centre on the rear axle line */
	for (double r1 = 3000; r1 <= 20000; r1 += 8500) {
		double di = atan2(l, r1 - w / 2) * DEG, dout = atan2(l, r1 + w / 2) * DEG;
		tap_near(steer_target_outer(&ack, w, l, di), dout, 1e-9, "Ackermann outer from a common turning centre");
		tap_near(steer_ack_angle(w, l, di, dout), 100, 1e-6, "Ackermann pair: 100 % by angle");
		tap_near(steer_ack_cot(w, l, di, dout), 100, 1e-6, "Ackermann pair: 100 % by cotangent");
	}
	tap_near(steer_ack_angle(w, l, 20, 20), 0, 1e-12, "parallel pair: 0 % by angle");
	tap_near(steer_ack_cot(w, l, 20, 20), 0, 1e-12, "parallel pair: 0 % by cotangent");
	tap_near(steer_ack_cot(w, l, 20, steer_target_outer(&anti, w, l, 20)), -100, 1e-9,
	         "anti-Ackermann pair: -100 % by cotangent");
}

static void test_lock(void)
{
	struct geom g;
	struct steer_rig s;
	struct steer_spec ack = { .target = TARGET_ACKERMANN, .blend_lo = 6, .blend_hi = 10 };
	double di, dout, r1 = sqrt(5500.0 * 5500 - 1500.0 * 1500);

	load("peugeot405", &g);
	veh.turn_radius = 5500;
	veh.rear_to_cg = 1500;
	steer_setup(&s, &g, &veh, &ack, NULL);
	steer_lock_angles(&s, &di, &dout);
	tap_near(di, atan(2500 / (r1 - 1714.5 / 2)) * DEG, 1e-12, "lock inner angle, eq. 4-19");
	tap_near(dout, atan(2500 / (r1 + 1714.5 / 2)) * DEG, 1e-12, "lock outer angle, eq. 4-19");
	s.spec.target = TARGET_ANTI;
	steer_lock_angles(&s, &di, &dout);
	tap_near(di, atan(2500 / (r1 + 1714.5 / 2)) * DEG, 1e-12, "lock inner angle, eq. 4-21");
	veh.turn_radius = 1000;
	steer_setup(&s, &g, &veh, &ack, NULL);
	tap_ok(steer_lock_angles(&s, &di, &dout) != 0, "a turning radius below the CG offset is refused");
}

static void test_symmetry(void)
{
	struct steer_spec ack = { .target = TARGET_ACKERMANN, .blend_lo = 6, .blend_hi = 10 };
	for (size_t k = 0; preset_name(k); k++) {
		struct geom g;
		struct steer_rig s;
		double e = 0;
		load(preset_name(k), &g);
		steer_setup(&s, &g, &veh, &ack, NULL);
		for (double q = -50; q <= 50; q += 5) {
			struct steer_pose a, b;
			steer_solve(&s, 0, q, CM_ALL, NULL, &a);
			steer_solve(&s, 0, -q, CM_ALL, NULL, &b);
			e = fmax(e, fabs(a.wheel[WHEEL_LEFT].v[CH_STEER] + b.wheel[WHEEL_RIGHT].v[CH_STEER]));
			e = fmax(e, fabs(a.d_in - b.d_in) + fabs(a.d_out - b.d_out));
			e = fmax(e, fabs(a.wheel[WHEEL_LEFT].v[CH_TRACK] - b.wheel[WHEEL_RIGHT].v[CH_TRACK]));
		}
		tap_ok(e < 1e-9, "%s: left and right turns are mirror images (%.1e)", preset_name(k), e);
	}
}

static void test_exact_ackermann(void)
{
	struct geom g;
	struct steer_rig s;
	struct steer_spec ack = { .target = TARGET_ACKERMANN, .blend_lo = 6, .blend_hi = 10 };
	struct steer_pose p;

	load("peugeot405", &g);
	steer_setup(&s, &g, &veh, &ack, NULL);
	steer_solve(&s, 0, 35, CM_ALL, NULL, &p);
	/* choose the wheelbase that makes this pair exactly Ackermann */
	veh.wheelbase = vehicle_track(&veh, &g) / (cotd(p.d_out) - cotd(p.d_in));
	steer_setup(&s, &g, &veh, &ack, NULL);
	steer_solve(&s, 0, 35, CM_ALL, NULL, &p);
	tap_near(p.ack_angle, 100, 1e-6, "made-Ackermann vehicle reports 100 % (angle) at that rack");
	tap_near(p.ack_cot, 100, 1e-6, "made-Ackermann vehicle reports 100 % (cot) at that rack");
	tap_near(p.error, 0, 1e-9, "and zero steering error there");
}

/* The same by moving a hard point: the tie-rod outer B inward (along -y)
 * until the outer angle at rack 35 mm is the Ackermann one for the real
 * track and wheelbase. */
static double error_at(struct geom g, double dy)
{
	struct steer_rig s;
	struct steer_spec ack = { .target = TARGET_ACKERMANN, .blend_lo = 6, .blend_hi = 10 };
	struct steer_pose p;
	g.pt[PT_B].y += dy;
	steer_setup(&s, &g, &veh, &ack, NULL);
	steer_solve(&s, 0, 35, CM_ALL, NULL, &p);
	return p.error;
}

static void test_ackermann_by_points(void)
{
	struct geom g;
	struct steer_rig s;
	struct steer_spec ack = { .target = TARGET_ACKERMANN, .blend_lo = 6, .blend_hi = 10 };
	struct steer_pose p;
	double lo = -60, hi = 0, mid = 0; /* error < 0 at lo, > 0 at hi */

	load("peugeot405", &g);
	for (int it = 0; it < 100; it++) { /* bisection on B.y */
		mid = 0.5 * (lo + hi);
		if (error_at(g, mid) < 0)
			lo = mid;
		else
			hi = mid;
	}
	g.pt[PT_B].y += mid;
	steer_setup(&s, &g, &veh, &ack, NULL);
	steer_solve(&s, 0, 35, CM_ALL, NULL, &p);
	tap_ok(fabs(p.ack_angle - 100) < 1e-6 && fabs(p.ack_cot - 100) < 1e-6,
	       "B moved %.3f mm along y: Ackermann %.6f %% (angle), %.6f %% (cot) at rack 35",
	       mid, p.ack_angle, p.ack_cot);
	steer_solve(&s, 0, 10, CM_ALL, NULL, &p);
	tap_ok(fabs(p.ack_angle - 100) > 1e-3, "and not exactly 100 %% elsewhere (%.3f %% at rack 10)", p.ack_angle);
}

static void test_inverse(void)
{
	struct steer_spec ack = { .target = TARGET_ACKERMANN, .blend_lo = 6, .blend_hi = 10 };
	for (size_t k = 0; preset_name(k); k += 3) {
		struct geom g;
		struct steer_rig s;
		double e = 0;
		int fails = 0;
		load(preset_name(k), &g);
		steer_setup(&s, &g, &veh, &ack, NULL);
		for (double d = 2; d <= 30; d += 4)
			for (int dir = -1; dir <= 1; dir += 2) {
				double rack;
				struct steer_pose p;
				if (steer_rack_for_inner(&s, 0, dir, d, &rack) != SOLVE_OK) {
					fails++;
					continue;
				}
				steer_solve(&s, 0, rack, CM_ALL, NULL, &p);
				e = fmax(e, fabs(p.d_in - d) + (p.inner != (dir > 0 ? WHEEL_LEFT : WHEEL_RIGHT)));
			}
		tap_ok(!fails && e < 1e-9, "%s: rack for an inner angle inverts the forward solve (%.1e)",
		       preset_name(k), e);
	}
}

/* The axle at its own travel per wheel: each wheel as a lone solve of its
 * own points (the mirror built here, not by the axle), and roll by eq.
 * 3-27 worked by hand from the contact patches. */
static void test_axle(void)
{
	struct geom g, m;
	struct axle a;
	struct rig lone;
	struct pose p;
	struct charac c[2], one;
	double t[2], w, e = 0;

	load("suv", &g);
	axle_setup(&a, &g, &veh, NULL);
	m = g;
	for (int i = 0; i < PT_COUNT; i++)
		m.pt[i].y = 2 * veh.centre_y - g.pt[i].y;
	m.frame.out = -g.frame.out;
	m.frame.side = g.frame.side == SIDE_LEFT ? SIDE_RIGHT : SIDE_LEFT;
	for (double tl = -60; tl <= 60; tl += 30)
		for (double tr = -60; tr <= 60; tr += 40) {
			axle_solve(&a, tl, tr, 7.5, CM_ALL, NULL, c);
			for (int k = 0; k < 2; k++) {
				int mine = (k == WHEEL_LEFT) == (g.frame.side == SIDE_LEFT);
				solve_setup(&lone, mine ? &g : &m, &veh, NULL);
				solve_pose(&lone, k == WHEEL_LEFT ? tl : tr, 7.5, NULL, &p);
				charac_compute(&lone, &p, CM_ALL, &one);
				for (int j = CH_CAMBER; j <= CH_TRAIL; j++)
					e = fmax(e, fabs(c[k].v[j] - one.v[j]));
			}
		}
	tap_ok(e < 1e-9, "axle: each wheel at its own travel is the lone wheel's solve (%.1e)", e);
	w = fabs(2 * (a.wheel[0].T0.y - veh.centre_y));
	axle_roll(&a, 3, t);
	tap_near(t[WHEEL_RIGHT], 0.5 * w * sin(3 * M_PI / 180), 1e-9,
	         "axle: roll 3 deg puts the right wheel in bump by (W/2) sin phi (eq. 3-27)");
	tap_near(t[WHEEL_LEFT], -t[WHEEL_RIGHT], 1e-12, "axle: and the left in rebound by as much");
}

int main(void)
{
	vehicle_init(&veh);
	test_axle();
	test_identities();
	test_lock();
	test_symmetry();
	test_exact_ackermann();
	test_ackermann_by_points();
	test_inverse();
	return tap_done();
}
