/* arm.h - the arm + upright family of solvers (DESIGN.md section 6).
 *
 * The lower arm D-E carries the ball joint A on a circle (angle theta);
 * the kind's upright hook places the steering axis through A; the tie rod
 * closes by a rotation about that axis; the travel is met by a root-find
 * on theta.  MacPherson and double wishbone are both of this family: their
 * registry entries name ARM_FAMILY and bring only setup, upright, rows and
 * residual.  No I/O. */
#ifndef HP_ARM_H
#define HP_ARM_H

#include "kind.h"

enum solve_status arm_prepare(struct rig *r, const char **why);
enum solve_status arm_solve(const struct rig *r, double travel, double rack,
                            struct solve_warm *warm, struct pose *out);
#define ARM_FAMILY .prepare = arm_prepare, .solve = arm_solve

/* The family's checks of a design (pivots and links not coincident). */
const char *arm_check(const struct geom *g);

/* Evaluate the chain at a given lower-arm angle (used by tests and by the
 * characteristic derivatives).  Returns SOLVE_OK or the failing closure. */
enum solve_status arm_chain(const struct rig *r, double theta, double rack,
                            struct chain *c);

/* The chain in two parts (arm_chain is both): the closures at theta with
 * the contact patch placed, and then the velocity state of the placed
 * points (0 if singular).  For arm-solve.c. */
enum solve_status arm_close(const struct rig *r, double theta, double rack, struct chain *c);
int arm_rates(const struct rig *r, struct chain *c);

/* Move a placed chain by a small lower-arm rotation d, turning the
 * upright by the rotation vector w (omega d, or an estimate of it) about
 * A as it goes; the contact patch follows, the velocity state does not
 * (arm.c).  For the root-find's last steps. */
void arm_move(const struct rig *r, struct chain *c, double d, vec3 w);

/* Solve a cos x + b sin x = c on branch sig (+1/-1): x = atan2(b,a) +
 * sig*acos(c/rho), returned as its cosine and sine.  0 if no solution. */
int solve_cos_sin(double a, double b, double c, int sig, double *co, double *si);

/* Both branches of a cos x + b sin x = c: the sign (+1/-1) of the one
 * nearer x = 0 in *sig, and its cosine (-2 if neither exists).  Used at
 * design, where x = 0 must be a solution. */
double solve_branch(double a, double b, double c, int *sig);

#endif
