/* solve.h - the kinematic solver: one pose from (wheel travel, rack travel).
 *
 * A rig is the design prepared for solving (body vectors, pivot axes,
 * branch signs).  A pose is the solved mechanism.  Each kind solves its
 * poses through its registry entry (kind.h); the kinds so far share the
 * arm + upright family (arm.h): a closed-form chain with one scalar
 * root-find on the lower-arm angle (DESIGN.md section 6), with exact
 * derivatives from the velocity constraints, warm-started along sweeps.
 * No I/O, no allocation. */
#ifndef HP_SOLVE_H
#define HP_SOLVE_H

#include "rig.h"

/* Prepare g for solving: the registry's checks, then the kind's prepare.
 * v is the car around it, which the vehicle-level characteristics (roll
 * centre, anti-dive) need.
 * Returns SOLVE_OK, or a status whose reason is solve_reason(); *why (if
 * not NULL) gets a more specific static line. */
enum solve_status solve_setup(struct rig *r, const struct geom *g, const struct vehicle *v,
                              const char **why);

/* Solve one pose by the kind's solve.  travel: mm of contact-patch rise
 * relative to the body; rack: mm of B0 along +y of the hard-point frame.
 * warm may be NULL.  On failure out->status says why and no field of
 * out->c is meaningful, but for SOLVE_STROKE and SOLVE_JOINT: the pose
 * is solved and past the limit out->hit names (joint.h); the warm start
 * carries on from it. */
enum solve_status solve_pose(const struct rig *r, double travel, double rack,
                             struct solve_warm *warm, struct pose *out);

/* One-line reason and short CSV code of a status. */
const char *solve_reason(enum solve_status s);
const char *solve_code(enum solve_status s);

#endif
