/* axle.h - both wheels of one axle on one rack, each at its own travel.
 *
 * The other wheel is the mirror image of the design's points in the
 * vehicle centre plane; a rack travel moves both tie-rod inner points the
 * same way along +y of the hard-point frame.  Body roll sets the two
 * travels by thesis eq. 3-27.  Steering (steer.h) and the cost are its
 * clients.  No I/O, no allocation. */
#ifndef HP_AXLE_H
#define HP_AXLE_H

#include "charac.h"
#include "vehicle.h"

enum { WHEEL_LEFT, WHEEL_RIGHT };

struct axle {
	struct rig wheel[2];   /* [WHEEL_LEFT], [WHEEL_RIGHT] */
	struct vehicle veh;    /* the car, its track resolved (vehicle_track) */
	int mod;               /* the wheel whose points the design gives */
	double patch_w;        /* W: contact-patch distance at design, mm */
};

/* Prepare both wheels of g on vehicle v.  Returns SOLVE_OK or the
 * failure; *why as for solve_setup. */
enum solve_status axle_setup(struct axle *a, const struct geom *g, const struct vehicle *v,
                             const char **why);

/* Both wheels, the left at travel_left and the right at travel_right (mm,
 * + bump), at one rack travel (mm), with the characteristic groups of
 * want (charac.h).  warm: NULL or an array of 2.  out[i] gets wheel i's
 * characteristics, the roll centre (CG_PAIR) from both.  Returns OK or
 * the first wheel's failure. */
enum solve_status axle_solve(const struct axle *a, double travel_left, double travel_right,
                             double rack, charac_mask want, struct solve_warm *warm,
                             struct charac out[2]);

/* The same, also giving each wheel's solved pose (pose: NULL or an array
 * of 2, its contact patch and chain). */
enum solve_status axle_solve_poses(const struct axle *a, double travel_left, double travel_right,
                                   double rack, charac_mask want, struct solve_warm *warm,
                                   struct charac out[2], struct pose pose[2]);

/* The wheel travels of a body roll of phi degrees (ISO 8855: + rolls the
 * body about the forward axis, left side up): each wheel moves by
 * dz = (W/2) sin phi (eq. 3-27), the left in rebound, the right in bump.
 * travel[WHEEL_LEFT], travel[WHEEL_RIGHT] in mm. */
void axle_roll(const struct axle *a, double phi, double travel[2]);

#endif
