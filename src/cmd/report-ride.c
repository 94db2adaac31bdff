/* report-ride.c - the front axle's roll and ride figures in `show
 * statics` (ride.h, help roll-ride), and roll steer in words. */
#include "report.h"

#include <math.h>

#include "engine.h"

/* The bar's roll stiffness at design: the exact drop link's, else eq.
 * 3-29's; 0 without a bar. */
static double bar_roll_k(const struct rig *r, const struct charac *c)
{
	struct arb_wheel w;
	struct arb_roll a;

	if (!geom_has(&r->g, PT_L))
		return 0;
	charac_arb(c, &w);
	arb_at_design(r, &w, &a);
	return !isnan(a.roll_k) ? a.roll_k : !isnan(a.roll_k_eq) ? a.roll_k_eq : 0;
}

const char *report_roll_steer_words(const struct steer_rig *sr, double rack, double *axle)
{
	double cam[2], st[2];

	*axle = roll_coefficients(sr, rack, cam, st) == SOLVE_OK ? ride_axle_roll_steer(st) : NAN;
	return ride_roll_steer_words(*axle);
}

void report_ride(struct session *s, const struct rig *r, const struct charac *c)
{
	const struct vehicle *v = &r->veh;
	struct ride_spec sp = {
		.wheel_rate = c->v[CH_WHEEL_RATE], .tyre_rate = v->tyre_rate, .arb_roll_k = bar_roll_k(r, c),
		.track = vehicle_track(v, &r->g), .mass = v->mass, .unsprung = v->unsprung,
		.wheelbase = v->wheelbase, .rear_to_cg = v->rear_to_cg, .cg_height = v->cg_height,
		.rc_front = c->v[CH_RC_HEIGHT], .rc_rear = v->rear_rc_height, .rear_roll_k = v->rear_roll_k,
	};
	struct ride_result x;
	struct steer_rig sr;
	const char *words, *spring = "the spring S-S0";
	double axle;

	if (isnan(sp.wheel_rate) && !isnan(c->v[CH_STRUT_RATIO])) { /* as the loads take it */
		sp.wheel_rate = v->spring_rate * c->v[CH_STRUT_RATIO] * c->v[CH_STRUT_RATIO];
		spring = "the strut's coaxial spring: spring-rate x strut_ratio^2";
	}

	session_out(s, "front axle roll and ride (help roll-ride; the rear axle: rear-roll-k, rear-rc-height):\n");
	if (steer_setup(&sr, &r->g, v, &s->d.steer, NULL) == SOLVE_OK) {
		words = report_roll_steer_words(&sr, 0, &axle);
		session_out(s, "  roll steer              %+.4f deg/deg of the axle's mean steer: %s\n", axle, words);
	}
	if (isnan(sp.wheel_rate)) {
		session_out(s, "  ride and roll stiffness need a spring: the points S and S0 (help spring)\n");
		return;
	}
	ride_compute(&sp, &x);
	session_out(s, "  wheel rate              %.3f N/mm (%s)\n", sp.wheel_rate, spring);
	session_out(s, "  ride rate               %.3f N/mm (the wheel rate and tyre-rate %g N/mm in series)\n",
	            x.ride_rate, sp.tyre_rate);
	session_out(s, "  ride frequency          %.3f Hz (sprung corner mass %.1f kg: mass x rear-cg / wheelbase / 2"
	            " - unsprung-mass)\n", x.ride_freq, x.corner_mass);
	session_out(s, "  front roll stiffness    %.1f N.m/deg (springs %.1f + bar %.1f at the wheels, tyres in series)\n",
	            x.roll_k_front, x.roll_k_springs, sp.arb_roll_k);
	session_out(s, "  roll gradient           %.3f deg/g (the roll axis %.1f mm above the ground under the centre of mass; rear %g N.m/deg)\n",
	            x.roll_gradient, x.roll_axis, sp.rear_roll_k);
	session_out(s, "  lateral load transfer   %.1f %% on the front axle (%.0f N per g)\n", 100 * x.lltd_front,
	            x.transfer_front);
}
