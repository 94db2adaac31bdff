/* swing.h - the swing-arm family of solvers: the wheel carrier is one
 * arm that turns about an axis fixed in the body (the trailing arm and
 * the semi-trailing arm).
 *
 * A pose is the arm's angle theta about the axis, from the wheel travel
 * by Newton's method on the contact patch's height, whose derivative
 * comes exactly from the arm's angular velocity (the axis itself, per
 * unit theta); warm-started along sweeps, a scan and bisection where
 * that fails.  The kind's setup hook places the axis (rig_sw: a point
 * and a unit direction).  Such an axle cannot steer: the chain's
 * steering axis is NaN.  No I/O. */
#ifndef HP_SWING_H
#define HP_SWING_H

#include "kind.h"

enum solve_status swing_prepare(struct rig *r, const char **why);
enum solve_status swing_solve(const struct rig *r, double travel, double rack,
                              struct solve_warm *warm, struct pose *out);
#define SWING_FAMILY .prepare = swing_prepare, .solve = swing_solve

/* The chain at arm angle theta (rad), with its rates per unit theta. */
enum solve_status swing_chain(const struct rig *r, double theta, struct chain *c);

#endif
