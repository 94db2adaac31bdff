/* ride.c - the front axle's ride and roll figures (ride.h). */
#include "ride.h"

#include <math.h>

#include "axle.h"

#define G 9.80665               /* m/s^2 */
#define NMM_RAD_TO_NM_DEG (1e-3 * M_PI / 180) /* N.mm per rad to N.m per deg */

/* Two rates in series; a missing one (NaN) or 0 is NaN or 0. */
static double series(double a, double b)
{
	return a + b > 0 ? a * b / (a + b) : NAN;
}

void ride_compute(const struct ride_spec *s, struct ride_result *r)
{
	double t2 = s->track * s->track, ms, a, front_share, kt, kr, h1;

	r->ride_rate = series(s->wheel_rate, s->tyre_rate);
	r->corner_mass = s->wheelbase > 0 ? s->mass * s->rear_to_cg / s->wheelbase / 2 - s->unsprung : NAN;
	r->ride_freq = r->corner_mass > 0 && r->ride_rate > 0 ?
	               sqrt(r->ride_rate * 1e3 / r->corner_mass) / (2 * M_PI) : NAN;
	r->roll_k_springs = s->wheel_rate * t2 / 2 * NMM_RAD_TO_NM_DEG;
	r->roll_k_wheels = r->roll_k_springs + (s->arb_roll_k > 0 ? s->arb_roll_k : 0);
	kt = s->tyre_rate * t2 / 2 * NMM_RAD_TO_NM_DEG;
	r->roll_k_front = series(r->roll_k_wheels, kt);
	ms = s->mass - 4 * s->unsprung;
	a = s->wheelbase - s->rear_to_cg;       /* front axle to the centre of mass */
	front_share = s->wheelbase > 0 ? s->rear_to_cg / s->wheelbase : NAN;
	r->roll_axis = s->rc_front + (s->rc_rear - s->rc_front) * a / s->wheelbase;
	h1 = (s->cg_height - r->roll_axis) * 1e-3;
	kr = r->roll_k_front + s->rear_roll_k;
	r->roll_gradient = ms > 0 && kr > 0 ? ms * G * h1 / kr : NAN;
	/* per g: the sprung mass's roll moment shared by stiffness, and each
	 * axle's share of it through its roll centre (N) */
	r->transfer_front = ms > 0 && kr > 0 ? ms * G / (s->track * 1e-3) *
	                    (h1 * r->roll_k_front / kr + front_share * s->rc_front * 1e-3) : NAN;
	{
		double rear = ms * G / (s->track * 1e-3) * (h1 * s->rear_roll_k / kr + (1 - front_share) * s->rc_rear * 1e-3);
		r->lltd_front = r->transfer_front / (r->transfer_front + rear);
	}
}

double ride_axle_roll_steer(const double steer_toe[2])
{
	/* toe + toe-in: the right wheel's toe-in steers left (+), the left's right (-) */
	return 0.5 * (steer_toe[WHEEL_RIGHT] - steer_toe[WHEEL_LEFT]);
}

const char *ride_roll_steer_words(double s)
{
	if (isnan(s))
		return "roll steer not defined";
	if (fabs(s) < 1e-4)
		return "no roll steer";
	return s < 0 ? "roll understeer" : "roll oversteer";
}
