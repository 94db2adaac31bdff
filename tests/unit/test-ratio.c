/* test-ratio.c - unit tests of the steering ratio (links the engine).
 *
 * The steering-wheel angle at full lock against rack travel / pinion
 * radius worked here, with the sign of the turn taken from the road wheels
 * (a left turn must turn the steering wheel positive); the turns lock to
 * lock against the two lock racks; the overall ratio against the mean of
 * the two road-wheel angles; and the ratio near straight ahead against
 * the pinion radius over a central difference of the mean road-wheel
 * angle. */
#include <math.h>

#include "preset-load.h"
#include "engine.h"
#include "tap.h"

#define DEG (180.0 / M_PI)

/* (1 / r_p) over d(mean road-wheel angle)/d(rack) at rack q by the
 * five-point stencil of step 0.1 mm: an independent form of the rate. */
static double rate_5pt(const struct steer_rig *sr, double q, double r)
{
	const double h = 0.1, k[4] = { 1, -8, 8, -1 }, at[4] = { -2, -1, 1, 2 };
	double slope = 0;
	for (int j = 0; j < 4; j++) {
		struct steer_pose p;
		steer_solve(sr, 0, q + at[j] * h, CM_ALL, NULL, &p);
		slope += k[j] * 0.5 * (p.wheel[WHEEL_LEFT].v[CH_STEER] + p.wheel[WHEEL_RIGHT].v[CH_STEER]);
	}
	slope /= 12 * h;
	return sr->left_dir * DEG / r / slope;
}

static void test_lock(const char *name, double r)
{
	struct design d;
	struct steer_rig sr;
	struct steer_spec spec = { .target = TARGET_ACKERMANN, .blend_lo = 6, .blend_hi = 10, .pinion_radius = r };
	const char *why;
	double d_in, d_out, rack[2];
	struct steer_pose p[2];

	if (preset_load(name, &d) < 0 || steer_setup(&sr, &d.g, &d.veh, &spec, &why) != SOLVE_OK ||
	    steer_lock_angles(&sr, &d_in, &d_out) != 0) {
		tap_ok(0, "%s: set up", name);
		return;
	}
	for (int i = 0; i < 2; i++) {
		int dir = i == 0 ? 1 : -1;
		double hand;
		if (steer_rack_for_inner(&sr, 0, dir, d_in, &rack[i]) != SOLVE_OK ||
		    steer_solve(&sr, 0, rack[i], CM_ALL, NULL, &p[i]) != SOLVE_OK) {
			tap_ok(0, "%s: lock %s reached", name, i ? "right" : "left");
			return;
		}
		/* the turn's direction from the road wheels, not from left_dir */
		hand = (p[i].wheel[WHEEL_LEFT].v[CH_STEER] > 0 ? 1 : -1) * fabs(rack[i]) / r * DEG;
		tap_near(p[i].sw, hand, 1e-9 * fabs(hand), i ? "steering wheel at right lock = -|rack| / r_p"
		                                             : "steering wheel at left lock = +|rack| / r_p");
		tap_ok(dir * p[i].sw > 0, "%s, r_p %g: %s turn turns the wheel %+.2f deg", name, r,
		       i ? "right" : "left", p[i].sw);
		tap_near(p[i].ratio_secant, p[i].sw / (0.5 * (p[i].wheel[WHEEL_LEFT].v[CH_STEER] +
		                                               p[i].wheel[WHEEL_RIGHT].v[CH_STEER])),
		         1e-12 * fabs(p[i].ratio_secant), "secant ratio = wheel / mean road-wheel angle");
		tap_ok(isnan(p[i].ratio), "the rate is not computed by steer_solve");
		hand = rate_5pt(&sr, rack[i], r);
		tap_near(steer_ratio(&sr, &p[i]), hand, 1e-6 * fabs(hand),
		         "overall ratio (SAE J670) = (1 / r_p) / d mean angle / d rack, five-point");
	}
	tap_near(steer_turns(&sr, rack[0], rack[1]), (p[0].sw - p[1].sw) / 360, 1e-12,
	         "turns lock to lock = wheel angle between the locks / 360");
}

/* Near straight ahead the ratio tends to (1 / r_p) / d(mean angle)/d(rack). */
static void test_centre(const char *name, double r)
{
	struct design d;
	struct steer_rig sr;
	struct steer_spec spec = { .target = TARGET_ACKERMANN, .blend_lo = 6, .blend_hi = 10, .pinion_radius = r };
	const char *why;
	struct steer_pose a, b, c;
	const double h = 1e-3;
	double slope;

	if (preset_load(name, &d) < 0 || steer_setup(&sr, &d.g, &d.veh, &spec, &why) != SOLVE_OK) {
		tap_ok(0, "%s: set up", name);
		return;
	}
	steer_solve(&sr, 0, h, CM_ALL, NULL, &a);
	steer_solve(&sr, 0, -h, CM_ALL, NULL, &b);
	steer_solve(&sr, 0, 0, CM_ALL, NULL, &c);
	slope = (a.wheel[0].v[CH_STEER] + a.wheel[1].v[CH_STEER] - b.wheel[0].v[CH_STEER] -
	         b.wheel[1].v[CH_STEER]) / (4 * h); /* deg of mean angle per mm */
	tap_near(fabs(a.ratio_secant), DEG / r / fabs(slope), 1e-5 * fabs(a.ratio_secant),
	         "secant ratio near the centre = (1 / r_p) / central difference of the mean angle");
	tap_ok(isnan(c.ratio_secant) && c.sw == 0, "straight ahead: wheel 0, secant ratio not defined");
	tap_near(fabs(steer_ratio(&sr, &c)), DEG / r / fabs(slope), 1e-6 * DEG / r / fabs(slope),
	         "straight ahead the rate is defined: (1 / r_p) / d mean angle / d rack");
}

/* The preset's axle has a rack (the steering is its). */
static int steers(const char *name)
{
	struct design d;
	return preset_load(name, &d) == 0 && kind_get(d.g.kind)->steers;
}

int main(void)
{
	for (size_t i = 0; preset_name(i); i++) {
		if (!steers(preset_name(i)))
			continue;
		test_lock(preset_name(i), 8);
		test_lock(preset_name(i), 6.5);
		test_centre(preset_name(i), 8);
	}
	return tap_done();
}
