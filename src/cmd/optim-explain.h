/* optim-explain.h - an optimization that found no feasible design,
 * explained (optim-explain.c). */
#ifndef HP_OPTIM_EXPLAIN_H
#define HP_OPTIM_EXPLAIN_H

#include "engine.h"
#include "optim.h"
#include "session.h"

/* For the run r from start: each constraint its least infeasible design
 * breaks (number, as `constrain` lists it, and amount), the best value of
 * each of its operands within the free coordinates' bounds (found by
 * optimizing that operand alone), the coordinates not free that move it
 * most, and what to do. */
void optim_explain(struct session *s, const struct design *start, const struct optim_result *r);

#endif
