/* handlers.h - every command handler, for the command table.
 *
 * Each takes the session and argv (argv[0] is the command name as typed),
 * returns 0 or -1 after reporting one error line. */
#ifndef HP_HANDLERS_H
#define HP_HANDLERS_H

#include "session.h"

#define HANDLER(name) int cmd_##name(struct session *s, int argc, char **argv)

HANDLER(type);
HANDLER(point);
HANDLER(move);
HANDLER(set);
HANDLER(show);
HANDLER(preset);
HANDLER(load);
HANDLER(save);
HANDLER(diff);
HANDLER(compare);
HANDLER(solve);
HANDLER(sweep);
HANDLER(loads);
HANDLER(case);
HANDLER(export);
HANDLER(import);
HANDLER(report);
HANDLER(target);
HANDLER(steer);
HANDLER(dynamics);
/* --- plot handlers --- */
HANDLER(plot);
HANDLER(replot);
HANDLER(term);
/* --- cost and optimizer handlers --- */
HANDLER(weight);
HANDLER(desired);
HANDLER(free);
HANDLER(fix);
HANDLER(constrain);
HANDLER(unconstrain);
HANDLER(cost);
HANDLER(optimize);
/* --- study handlers --- */
HANDLER(metrics);
HANDLER(sensitivity);
HANDLER(tolerance);
HANDLER(study);
/* --- tui handler --- */
HANDLER(tui);
/* --- plausibility check --- */
HANDLER(check);
HANDLER(undo);
HANDLER(redo);
HANDLER(source);
HANDLER(for);
HANDLER(echo);
HANDLER(help);
HANDLER(quit);

#endif
