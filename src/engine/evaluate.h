/* evaluate.h - a design value's cost, statics, operands and constraints.
 *
 * Each call prepares the design's steering rig once (steer_setup) and
 * evaluates over it: the cost with cost.h, the metrics with metric.h.  A
 * caller that holds a prepared rig (the optimizer, at each point) passes
 * it to the _rig forms instead, so one setup serves the cost, the statics
 * and every constraint.  No I/O. */
#ifndef HP_EVALUATE_H
#define HP_EVALUATE_H

#include "cost.h"
#include "problem.h"

struct design;

/* The cost of design d; out->ok is 0 (with out->why) when the design
 * itself cannot be solved. */
void cost_eval(const struct design *d, struct cost_result *out);

/* Every design static at once (NaN where it cannot be computed). */
void cost_statics(const struct design *d, double out[ST_COUNT]);

/* Value of an operand for design d; the statics are evaluated at design
 * (NaN if the design cannot be solved). */
double operand_value(const struct design *d, const struct operand *o);
/* Violation of a constraint, <= 0 when it holds.  NaN when an operand
 * cannot be computed (a metric of points the design lacks, a sweep that
 * cannot be solved): the constraint is undefined, and counts as broken. */
double constraint_violation(const struct design *d, const struct constraint *c);

/* The largest violation of the design's own constraints (d->prob), over
 * one rig; <= 0 when all hold (or there are none); INFINITY when one is
 * undefined. */
double problem_violation(const struct design *d);

/* The same over the rig sr prepared from d, with its statics already
 * computed (cost_statics_rig, or a cost_result's); NaN when undefined. */
double constraint_violation_rig(const struct design *d, const struct steer_rig *sr,
                                const struct constraint *c, const double statics[ST_COUNT]);

#endif
