/* test-ride.c - unit tests of the front axle's ride and roll figures
 * (ride.h; links the engine).
 *
 * A hand calculation (the numbers worked in the comments, RCVD ch. 16
 * and 18), the identity that both axles' lateral load transfer adds up to
 * M_s g h / t whatever the stiffnesses, the limits (rigid tyres, no bar,
 * equal roll centres) and the roll-steer words' sign against a wheel
 * that toes out in bump (the Peugeot 405: roll understeer). */
#include <math.h>
#include <string.h>

#include "preset-load.h"
#include "engine.h"
#include "tap.h"

static const struct ride_spec base = {
	.wheel_rate = 25, .tyre_rate = 200, .arb_roll_k = 300, .track = 1500, .mass = 1200,
	.unsprung = 40, .wheelbase = 2500, .rear_to_cg = 1500, .cg_height = 500,
	.rc_front = 100, .rc_rear = 200, .rear_roll_k = 600,
};

static void test_hand(void)
{
	struct ride_result r;
	const double deg = M_PI / 180;

	ride_compute(&base, &r);
	/* 25 x 200 / 225 */
	tap_near(r.ride_rate, 200.0 / 9, 1e-12, "ride rate: 25 and 200 N/mm in series = 22.222 N/mm");
	/* 1200 kg x 1500 / 2500 / 2 - 40 = 320 kg; sqrt(22222.2 N/m / 320 kg) / 2 pi */
	tap_near(r.corner_mass, 320, 1e-12, "sprung corner mass 1200 x 0.6 / 2 - 40 = 320 kg");
	tap_near(r.ride_freq, sqrt(22222.2222222222 / 320) / (2 * M_PI), 1e-9, "ride frequency 1.3263 Hz");
	/* 25 N/mm x 1500^2 / 2 = 28125 N.m/rad = 490.87 N.m/deg */
	tap_near(r.roll_k_springs, 28125 * deg, 1e-9, "springs' roll stiffness 25 x 1.5^2 / 2 N.m/rad");
	tap_near(r.roll_k_wheels, 28125 * deg + 300, 1e-9, "springs and bar add");
	/* tyres: 200 x 1500^2 / 2 = 225000 N.m/rad, in series */
	tap_near(r.roll_k_front, 1 / (1 / (28125 * deg + 300) + 1 / (225000 * deg)), 1e-9,
	         "the tyres' roll stiffness in series: 658.30 N.m/deg");
	/* roll axis under the CG, 1000 mm behind the front axle: 100 + 100 x 1000 / 2500 = 140 mm */
	tap_near(r.roll_axis, 140, 1e-12, "roll axis 140 mm under the centre of mass");
	/* (1200 - 160) kg x g x 0.36 m / (K_F + 600) */
	tap_near(r.roll_gradient, 1040 * 9.80665 * 0.36 / (r.roll_k_front + 600), 1e-12,
	         "roll gradient M_s g h1 / (K_F + K_R) = 2.918 deg/g");
	tap_ok(fabs(r.roll_gradient - 2.9179) < 1e-3, "roll gradient 2.918 deg/g (%.4f)", r.roll_gradient);
	/* front: M_s g / t (h1 K_F / K + 0.6 x 0.1 m) = 1688.5 N; the total is M_s g h / t = 3399.64 N */
	tap_near(r.transfer_front / r.lltd_front, 1040 * 9.80665 * 0.5 / 1.5, 1e-9,
	         "both axles' transfer add up to M_s g h / t");
	tap_ok(fabs(r.lltd_front - 0.4967) < 1e-3, "front share of the lateral load transfer 0.497 (%.4f)",
	       r.lltd_front);
}

static void test_limits(void)
{
	struct ride_spec s = base;
	struct ride_result r;

	s.tyre_rate = 1e12;
	s.arb_roll_k = 0;
	ride_compute(&s, &r);
	tap_near(r.ride_rate, 25, 1e-8, "rigid tyres: the ride rate is the wheel rate");
	tap_near(r.roll_k_front, r.roll_k_springs, 1e-6, "rigid tyres, no bar: the springs alone");
	s = base;
	s.rc_rear = s.rc_front = s.cg_height;
	ride_compute(&s, &r);
	tap_near(r.roll_gradient, 0, 1e-12, "roll axis through the centre of mass: no roll");
	tap_near(r.lltd_front, 0.6, 1e-12, "then the load moves through the roll centres, by the axle loads");
	s = base;
	s.mass = 100;
	ride_compute(&s, &r);
	tap_ok(isnan(r.ride_freq) && isnan(r.roll_gradient), "no sprung mass: frequency and gradient not defined");
}

static void test_words(void)
{
	struct design d;
	struct steer_rig sr;
	double cam[2], st[2];
	const double out[2] = { [WHEEL_LEFT] = 0.05, [WHEEL_RIGHT] = -0.05 };

	tap_ok(ride_axle_roll_steer(out) == -0.05, "toe-in left, toe-out right under roll +: the axle steers right");
	tap_ok(!strcmp(ride_roll_steer_words(-0.05), "roll understeer") &&
	       !strcmp(ride_roll_steer_words(0.05), "roll oversteer") &&
	       !strcmp(ride_roll_steer_words(0), "no roll steer"), "roll steer in words");
	if (preset_load("peugeot405", &d) < 0 ||
	    steer_setup(&sr, &d.g, &d.veh, &d.steer, NULL) != SOLVE_OK || roll_coefficients(&sr, 0, cam, st) != SOLVE_OK) {
		tap_ok(0, "peugeot405: roll coefficients");
		return;
	}
	/* its wheel toes out in bump (toe-bump < 0): the outer wheel of a turn steers out of it */
	tap_ok(ride_axle_roll_steer(st) < 0 && !strcmp(ride_roll_steer_words(ride_axle_roll_steer(st)), "roll understeer"),
	       "peugeot405: roll understeer (%.4f deg/deg)", ride_axle_roll_steer(st));
}

int main(void)
{
	test_hand();
	test_limits();
	test_words();
	return tap_done();
}
