/* axle.c - two mirrored wheels on one rack, at their own travels. */
#include "axle.h"

#include <string.h>

enum solve_status axle_setup(struct axle *a, const struct geom *g, const struct vehicle *v,
                             const char **why)
{
	struct geom m;
	enum solve_status st;

	memset(a, 0, sizeof *a);
	a->mod = g->frame.side == SIDE_LEFT ? WHEEL_LEFT : WHEEL_RIGHT;
	geom_mirror(g, v->centre_y, &m);
	if ((st = solve_setup(&a->wheel[a->mod], g, v, why)) != SOLVE_OK ||
	    (st = solve_setup(&a->wheel[1 - a->mod], &m, v, why)) != SOLVE_OK)
		return st;
	a->veh = *v;
	a->veh.track = vehicle_track(v, g);
	a->patch_w = v3_dist(a->wheel[0].T0, a->wheel[1].T0);
	return SOLVE_OK;
}

enum solve_status axle_solve(const struct axle *a, double travel_left, double travel_right,
                             double rack, charac_mask want, struct solve_warm *warm,
                             struct charac out[2])
{
	return axle_solve_poses(a, travel_left, travel_right, rack, want, warm, out, NULL);
}

enum solve_status axle_solve_poses(const struct axle *a, double travel_left, double travel_right,
                                   double rack, charac_mask want, struct solve_warm *warm,
                                   struct charac out[2], struct pose pose[2])
{
	const double travel[2] = { [WHEEL_LEFT] = travel_left, [WHEEL_RIGHT] = travel_right };
	enum solve_status st = SOLVE_OK;

	for (int i = 0; i < 2; i++) {
		struct pose mine, *p = pose ? &pose[i] : &mine;
		solve_pose(&a->wheel[i], travel[i], rack, warm ? &warm[i] : NULL, p);
		charac_compute(&a->wheel[i], p, want, &out[i]);
		if (p->status != SOLVE_OK && st == SOLVE_OK)
			st = p->status;
	}
	for (int i = 0; i < 2 && st == SOLVE_OK; i++) /* roll centre from both wheels */
		charac_pair(&a->wheel[i], &out[i], &out[1 - i], NULL);
	return st;
}

void axle_roll(const struct axle *a, double phi, double travel[2])
{
	double dz = 0.5 * a->patch_w * sin(phi * M_PI / 180.0);
	travel[WHEEL_LEFT] = -dz;
	travel[WHEEL_RIGHT] = dz;
}
