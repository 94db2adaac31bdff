/* cmd-check.h - plausibility warnings in the command layer (sanity.h).
 *
 * `check` lists every warning of the design; after a command changes the
 * design, the dispatcher calls check_after_change, which prints the
 * warnings the change brought (those the design before it did not
 * have), as "warning: ..." lines on the error sink. */
#ifndef HP_CMD_CHECK_H
#define HP_CMD_CHECK_H

#include "session.h"

/* Nothing inside preset/load/plot's own sessions (depth > 0): there the
 * design is half built; their command as a whole is checked. */
void check_after_change(struct session *s, const struct design *before);

#endif
