/* repl.h - the interactive front end on GNU readline (the only file that
 * includes readline). */
#ifndef HP_REPL_H
#define HP_REPL_H

#include "session.h"

/* Run the read-eval-print loop until quit or end of input.  Returns the
 * exit status. */
int repl_run(struct session *s, int quiet);

#endif
