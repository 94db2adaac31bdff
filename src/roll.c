/* roll.c - body roll by eq. 3-27 on the two wheels of a steer_rig. */
#include "roll.h"

#include <string.h>

#define RAD (M_PI / 180.0)

/* The front-view distance between two contact patches. */
static double patch_width(vec3 a, vec3 b)
{
	return hypot(a.y - b.y, a.z - b.z);
}

double roll_width(const struct steer_rig *s)
{
	return patch_width(s->axle.wheel[WHEEL_LEFT].T0, s->axle.wheel[WHEEL_RIGHT].T0);
}

/* Roll + puts the right side down: the right wheel in bump. */
static double side_sign(int wheel)
{
	return wheel == WHEEL_RIGHT ? 1.0 : -1.0;
}

/* The anti-roll bar from both wheels' characteristics (arb.h). */
static void roll_bar(const struct steer_rig *s, struct roll_pose *out)
{
	struct arb_wheel bar[2];

	for (int i = 0; i < 2; i++)
		charac_arb(&out->wheel[i], &bar[i]);
	arb_roll_terms(&s->axle.wheel[s->axle.mod], &bar[WHEEL_LEFT], &bar[WHEEL_RIGHT], out->roll,
	               0.5 * roll_width(s), &out->arb);
}

enum solve_status roll_solve(const struct steer_rig *s, double roll, double rack,
                             struct solve_warm *warm, struct roll_pose *out)
{
	double dz = 0.5 * roll_width(s) * sin(roll * RAD);
	vec3 T[2];

	memset(out, 0, sizeof *out);
	out->roll = roll;
	out->rack = rack;
	out->status = SOLVE_OK;
	out->track = out->rc_height = out->rc_lateral = NAN;
	out->arb.twist = out->arb.twist_eq = out->arb.ratio = out->arb.ratio_eq = NAN;
	out->arb.roll_k = out->arb.roll_k_eq = NAN;
	for (int i = 0; i < 2; i++) {
		struct pose p;
		out->travel[i] = side_sign(i) * dz;
		solve_pose(&s->axle.wheel[i], out->travel[i], rack, warm ? &warm[i] : NULL, &p);
		charac_compute(&s->axle.wheel[i], &p, &out->wheel[i]);
		out->camber[i] = out->wheel[i].v[CH_CAMBER] + side_sign(i) * roll;
		T[i] = p.c.T;
		if (p.status != SOLVE_OK && out->status == SOLVE_OK)
			out->status = p.status;
	}
	if (out->status != SOLVE_OK) {
		out->camber[0] = out->camber[1] = NAN;
		return out->status;
	}
	for (int i = 0; i < 2; i++)
		charac_pair(&s->axle.wheel[i], &out->wheel[i], &out->wheel[1 - i], NULL);
	out->track = patch_width(T[0], T[1]) - roll_width(s);
	out->rc_height = out->wheel[WHEEL_LEFT].v[CH_RC_HEIGHT];
	out->rc_lateral = out->wheel[WHEEL_LEFT].v[CH_RC_LATERAL];
	roll_bar(s, out);
	return SOLVE_OK;
}

/* d(camber to the ground)/d roll = (W/2) RAD dcamber/dtravel (+-) +- 1;
 * d toe/d roll = (W/2) RAD dtoe/dtravel (+-), at roll 0. */
enum solve_status roll_coefficients(const struct steer_rig *s, double camber[2], double steer[2])
{
	double half = 0.5 * roll_width(s) * RAD;

	for (int i = 0; i < 2; i++) {
		const struct rig *r = &s->axle.wheel[i];
		struct pose p;
		if (solve_pose(r, 0, 0, NULL, &p) != SOLVE_OK) {
			camber[0] = camber[1] = steer[0] = steer[1] = NAN;
			return p.status;
		}
		camber[i] = side_sign(i) * (half * vel_camber_rate(&p.c) + 1.0);
		steer[i] = side_sign(i) * half * vel_toe_rate(&p.c, r->fwd, r->out);
	}
	return SOLVE_OK;
}
