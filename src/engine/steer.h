/* steer.h - both front wheels on one rigid rack: road-wheel angles, the
 * steering targets (thesis section 4.3) and steering error (eq. 5-5).
 *
 * The other wheel is the mirror image of the hard points in the vehicle
 * centre plane; a rack travel moves both tie-rod inner points the same way
 * along +y of the hard-point frame.  Angles in degrees.  No I/O. */
#ifndef HP_STEER_H
#define HP_STEER_H

#include "axle.h"
#include "charac.h"
#include "solve.h"

enum steer_target { TARGET_ACKERMANN, TARGET_ANTI, TARGET_PARALLEL, TARGET_PERFECT, TARGET_COUNT };

struct steer_spec {
	enum steer_target target;
	double blend_lo, blend_hi; /* perfect: anti below lo, Ackermann above hi (deg) */
	double pinion_radius;      /* rack travel per pinion radian (mm): the steering ratio */
};

/* A steering rig is an axle (axle.h) with the vehicle data and target. */
struct steer_rig {
	struct axle axle;      /* both wheels */
	double w, l;           /* track and wheelbase, mm */
	double turn_radius, rear_to_cg;
	int left_dir;          /* sign of rack travel that turns left */
	struct steer_spec spec;
};

struct steer_pose {
	double travel, rack;
	enum solve_status status;   /* the first wheel's failure, or OK */
	struct charac wheel[2];     /* characteristics of each wheel */
	int inner;                  /* WHEEL_LEFT, WHEEL_RIGHT, or -1 straight */
	double d_in, d_out;         /* inner and outer road-wheel angles, >= 0 */
	double target_out;          /* the target's outer angle for d_in */
	double error;               /* steering error d_out - target_out */
	double ack_angle, ack_cot;  /* Ackermann percentages (see steer.c) */
	double sw;                  /* steering-wheel angle, deg, + turning left */
	/* The overall steering ratio as SAE J670 defines it, the rate
	 * d sw / d (mean road-wheel angle): NaN until steer_ratio fills it
	 * (two more poses); and the secant sw / mean road-wheel angle, NaN
	 * straight ahead. */
	double ratio, ratio_secant;
};

/* Prepare both wheels of g on vehicle v.  Returns SOLVE_OK or the
 * failure; *why as for solve_setup. */
enum solve_status steer_setup(struct steer_rig *s, const struct geom *g, const struct vehicle *v,
                              const struct steer_spec *spec, const char **why);

/* Both wheels at one (travel, rack), with the characteristic groups of
 * want and CG_WHEEL, which the angles need.  warm may be NULL or an
 * array of 2. */
enum solve_status steer_solve(const struct steer_rig *s, double travel, double rack, charac_mask want,
                              struct solve_warm *warm, struct steer_pose *out);

/* The target's outer angle for inner angle d_in (deg), for track w and
 * wheelbase l.  Ackermann: cot do - cot di = w/l (eq. 4-18); anti:
 * cot di - cot do = w/l (eq. 4-20); parallel: do = di; perfect: anti below
 * blend_lo, Ackermann above blend_hi, a C1 (smoothstep) blend between. */
double steer_target_outer(const struct steer_spec *spec, double w, double l, double d_in);

/* Ackermann percentages of a pair of angles: by angle difference,
 * 100 (di - do) / (di - do_ackermann(di)), and by cotangents,
 * 100 (cot do - cot di) l / w.  NaN when not defined: near straight
 * ahead, where Ackermann's own difference di - do_ackermann(di) (about
 * di^2 w / l) is under ACK_MIN_DIFF deg, so that a toe of a tenth of a
 * degree (wheel travel's bump steer) would be 100 % (di under 2.9 deg on
 * the Peugeot 405; a percentage of -59425 at 0.24 deg said nothing). */
#define ACK_MIN_DIFF 0.1
double steer_ack_angle(double w, double l, double d_in, double d_out);
double steer_ack_cot(double w, double l, double d_in, double d_out);

/* Full-lock road-wheel angles from the minimum turning radius R at the
 * CG and the rear-axle-to-CG distance (eq. 4-19; eq. 4-21 for the anti
 * target).  Returns 0, or -1 if R is too small for the vehicle. */
int steer_lock_angles(const struct steer_rig *s, double *d_in, double *d_out);

/* The rack travel at which the inner wheel of a left (dir > 0) or right
 * (dir < 0) turn reaches d_in degrees, at the given wheel travel.
 * Returns SOLVE_OK, or the status that stopped the search. */
enum solve_status steer_rack_for_inner(const struct steer_rig *s, double travel, int dir,
                                       double d_in, double *rack);

/* Full lock of a left (dir > 0) or right (dir < 0) turn at travel 0: the
 * rack travel at which the inner wheel reaches the full-lock angle of
 * steer_lock_angles.  Returns NULL, or a static reason there is none. */
const char *steer_full_lock(const struct steer_rig *s, int dir, double *rack);

/* The steering-wheel angle (deg, + turning left) at a rack travel (mm):
 * rack / pinion radius, the pinion turning with the wheel (thesis eq. 4-3,
 * s_R = r_p theta_p). */
double steer_wheel_angle(const struct steer_rig *s, double rack);

/* The secant steering ratio: steering-wheel angle over the mean of the two
 * road-wheel steer angles (both + turning left).  NaN when the mean is 0. */
double steer_overall_ratio(double sw, double left_steer, double right_steer);

/* The overall steering ratio (SAE J670): d sw / d (mean road-wheel angle)
 * at p's travel and rack, by central differences of STEER_RATIO_H mm of
 * rack (the steering wheel turns with the rack, so it is the pinion's
 * gain over the mean wheel's steer rate), into p->ratio; NaN where either
 * side cannot be solved, the mean does not change or there is no pinion
 * radius.  Returns p->ratio. */
#define STEER_RATIO_H 0.01
double steer_ratio(const struct steer_rig *s, struct steer_pose *p);

/* Steering-wheel turns between two rack travels (mm). */
double steer_turns(const struct steer_rig *s, double rack_a, double rack_b);

const char *steer_target_name(enum steer_target t);
int steer_target_find(const char *name); /* -1 if unknown */

#endif
