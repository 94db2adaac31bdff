/* joint.h - the ball joints' working angles, and the limits of a pose.
 *
 * A ball joint's stud is fixed in one body and its housing in the other;
 * the stud can tilt in the housing up to a working angle.  The stud's
 * axis is a direction fixed in its body, by default the direction of the
 * link it carries at design (setting stud-NAME).  The joint's angle at a
 * pose is the stud's tilt from where it sat in its housing at design:
 *   - the housing on a body whose turn is known (the lower and upper
 *     arms about their axes, the strut with the upright): the angle
 *     between the stud's axis turned with its body and the same axis
 *     turned with the housing's body;
 *   - the housing on a two-force link (tie rod, drop link, damper), which
 *     is free to spin about its own axis: the change of the angle between
 *     the stud's axis and the link, |angle(s, d) - angle(s0, d0)|, the
 *     least tilt over the link's spin.
 * With the default stud both are the angle between the stud's axis and
 * the link: 0 at design.  The strut's and the spring/damper's lengths are
 * limited by their stops.  A solved pose past a limit gets SOLVE_JOINT or
 * SOLVE_STROKE (solve.h) with the limit it is past (struct limit_hit).
 * No I/O. */
#ifndef HP_JOINT_H
#define HP_JOINT_H

#include <stddef.h>

#include "rig.h"

/* Every limit a pose can be past: a joint's angle (the joint's id), then
 * the stops. */
enum limit_id {
	LIM_STRUT_MIN = JT_COUNT, LIM_STRUT_MAX, LIM_SPRING_MIN, LIM_SPRING_MAX, LIM_COUNT
};

struct joint_info {
	const char *name;     /* "B0", the point it sits at */
	const char *setting;  /* "b0": limit-b0, stud-b0 */
	int pt;               /* enum geom_pt */
	int on_axis;          /* its stud is along the steering axis by default */
	const char *summary;
};

const struct joint_info *joint_info(int j);   /* NULL if out of range */
int joint_find(const char *name);             /* by name, ignoring case; -1 */

/* 1 if design g has joint j: its kind has it (kind.h, joints), or it is
 * an accessory's and the accessory is defined. */
int joint_defined(const struct geom *g, int j);

/* Prepare r->jt from r->g after the kind's prepare: the joints, the stud
 * axes and whether a limit is set.  NULL, or a static reason (a stud axis
 * that is not a direction). */
const char *joint_prepare(struct rig *r);

/* The angle (deg) of joint j at chain c; NaN if the design lacks it. */
double joint_angle(const struct rig *r, const struct chain *c, int j);

/* The stops' lengths at chain c (mm; NaN where not defined): the strut
 * C to C0 (MacPherson), the spring/damper S to S0. */
double joint_strut(const struct chain *c);
double joint_spring(const struct rig *r, const struct chain *c);

/* The limits of r at chain c: SOLVE_OK, or SOLVE_JOINT / SOLVE_STROKE
 * for the first limit past, in *hit. */
enum solve_status limit_check(const struct rig *r, const struct chain *c, struct limit_hit *hit);

/* The setting that holds limit id ("limit-b0", "strut-min"), and one
 * line on a hit: "joint B0 at 27.31 deg, past limit-b0 25 deg". */
const char *limit_setting(int id, char *buf, size_t size);
void limit_text(const struct limit_hit *h, char *buf, size_t size);

#endif
