/* roll.c - body roll by eq. 3-27 on the two wheels of a steer_rig: the
 * travels from axle_roll, both wheels and the roll centre by axle_solve. */
#include "roll.h"

#include <string.h>

#define RAD (M_PI / 180.0)

/* The front-view distance between two contact patches. */
static double patch_width(vec3 a, vec3 b)
{
	return hypot(a.y - b.y, a.z - b.z);
}

/* The mirrored patches differ in y alone, so this is the axle's W. */
double roll_width(const struct steer_rig *s)
{
	return s->axle.patch_w;
}

double roll_side_sign(int wheel)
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

enum solve_status roll_solve(const struct steer_rig *s, double roll, double rack, charac_mask want,
                             struct solve_warm *warm, struct roll_pose *out)
{
	struct pose p[2];

	memset(out, 0, sizeof *out);
	out->roll = roll;
	out->rack = rack;
	out->status = SOLVE_OK;
	out->track = out->rc_height = out->rc_lateral = NAN;
	out->arb.twist = out->arb.twist_eq = out->arb.ratio = out->arb.ratio_eq = NAN;
	out->arb.roll_k = out->arb.roll_k_eq = NAN;
	axle_roll(&s->axle, roll, out->travel);
	out->status = axle_solve_poses(&s->axle, out->travel[WHEEL_LEFT], out->travel[WHEEL_RIGHT], rack,
	                               want | CM(CG_WHEEL), warm, out->wheel, p);
	if (out->status != SOLVE_OK) {
		out->camber[0] = out->camber[1] = NAN;
		return out->status;
	}
	for (int i = 0; i < 2; i++)
		out->camber[i] = out->wheel[i].v[CH_CAMBER] + roll_side_sign(i) * roll;
	out->track = patch_width(p[0].c.T, p[1].c.T) - roll_width(s);
	out->rc_height = out->wheel[WHEEL_LEFT].v[CH_RC_HEIGHT];
	out->rc_lateral = out->wheel[WHEEL_LEFT].v[CH_RC_LATERAL];
	if (out->wheel[WHEEL_LEFT].mask & CM(CG_ACCESSORY))
		roll_bar(s, out);
	return SOLVE_OK;
}

/* d(camber to the ground)/d roll = (W/2) RAD dcamber/dtravel (+-) +- 1;
 * d toe/d roll = (W/2) RAD dtoe/dtravel (+-), at roll 0 and the rack. */
enum solve_status roll_coefficients(const struct steer_rig *s, double rack, double camber[2], double steer[2])
{
	double half = 0.5 * roll_width(s) * RAD;

	for (int i = 0; i < 2; i++) {
		const struct rig *r = &s->axle.wheel[i];
		struct pose p;
		if (solve_pose(r, 0, rack, NULL, &p) != SOLVE_OK) {
			camber[0] = camber[1] = steer[0] = steer[1] = NAN;
			return p.status;
		}
		camber[i] = roll_side_sign(i) * (half * vel_camber_rate(&p.c) + 1.0);
		steer[i] = roll_side_sign(i) * half * vel_toe_rate(&p.c, r->fwd, r->out);
	}
	return SOLVE_OK;
}
