/* cost-cmd.h - shared pieces of the cost and optimizer commands: coordinate
 * names and the save-file form of weights, desired curves, free
 * coordinates and constraints. */
#ifndef HP_COST_CMD_H
#define HP_COST_CMD_H

#include "design.h"
#include "session.h"
#include "strbuf.h"

/* "A.x" -> point, axis (0..2); "A" -> axis -1.  -1 after reporting. */
int coord_parse(struct session *s, const char *text, int *pt, int *axis);

void cost_write_desired(int k, const struct desired *w, struct strbuf *b);
void cost_write_constraint(const struct constraint *c, struct strbuf *b);
/* Everything of the cost and the problem, as commands (for save). */
void cost_write_design(const struct design *d, struct strbuf *b);

int cmd_weight_list(struct session *s);

#endif
