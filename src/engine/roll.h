/* roll.h - body roll on both front wheels of one rack (thesis eq. 3-27).
 *
 * The body rolls by phi about the ground contacts, without heave: each
 * wheel travels dz = (W/2) sin phi relative to the body, W the distance
 * between the two contact patches at design (front view).  Roll is + with
 * the right side down (ISO 8855, about the forward axis with y to the
 * left): then the right wheel is in bump and the left in rebound.  Camber
 * to the ground is camber to the body + phi on the right wheel, - phi on
 * the left (the body's vertical leans to the right).  Toe is to the body.
 * Uses the two mirrored rigs of a steer_rig.  No I/O. */
#ifndef HP_ROLL_H
#define HP_ROLL_H

#include "arb.h"
#include "steer.h"

struct roll_pose {
	double roll, rack;          /* deg, mm */
	double travel[2];           /* [WHEEL_LEFT], [WHEEL_RIGHT], mm */
	enum solve_status status;   /* the first wheel's failure, or OK */
	struct charac wheel[2];     /* to the body, with the roll centre */
	double camber[2];           /* camber to the ground, deg, + top outward */
	double track;               /* change of the patches' front-view distance, mm */
	double rc_height, rc_lateral; /* roll centre: above the ground line, + left */
	struct arb_roll arb;        /* the anti-roll bar's twist and ratio (NaN: not defined) */
};

/* W: the front-view distance between the two contact patches at design. */
double roll_width(const struct steer_rig *s);

/* Both wheels at roll deg and rack mm, with the characteristic groups of
 * want and CG_WHEEL (camber); rc_height and rc_lateral need CG_PAIR, arb
 * CG_ACCESSORY, else they are NaN.  warm may be NULL or an array of 2. */
enum solve_status roll_solve(const struct steer_rig *s, double roll, double rack, charac_mask want,
                             struct solve_warm *warm, struct roll_pose *out);

/* +1 for the wheel a positive roll puts in bump (the right), -1 for the
 * other: roll + puts the right side down. */
double roll_side_sign(int wheel);

/* Roll-camber (camber to the ground) and roll-steer (toe) coefficients of
 * each wheel at zero roll and rack mm, deg/deg, exact (velocity.h).
 * Returns the status of the pose at zero travel and that rack. */
enum solve_status roll_coefficients(const struct steer_rig *s, double rack, double camber[2], double steer[2]);

#endif
