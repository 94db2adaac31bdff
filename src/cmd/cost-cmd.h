/* cost-cmd.h - shared pieces of the cost and optimizer commands: coordinate
 * names, the weight listing (their save-file form is serial.h's) and the
 * cost's make-up (cost-report.c). */
#ifndef HP_COST_CMD_H
#define HP_COST_CMD_H

#include "engine.h"
#include "session.h"

/* "A.x" -> point, axis (0..2); "A" -> axis -1.  -1 after reporting. */
int coord_parse(struct session *s, const char *text, int *pt, int *axis);

int cmd_weight_list(struct session *s);

/* The share of each term of cost r (spec c) on one line, and (warn) a
 * warning when one term is over 90 % of the cost. */
void cost_print_shares(struct session *s, const struct cost_result *r, const struct cost_spec *c, int warn);

/* Every metric (metric.h) and the tie-rod length of design before and
 * after, with the change; metric mark (or -1) is flagged the objective. */
void metrics_print_change(struct session *s, const struct design *before, const struct design *after,
                          int mark);

/* show optimize: the least infeasible design of the last optimize that
 * found no feasible one, beside its start (cmd-optim.c). */
int optimize_show(struct session *s);

#endif
