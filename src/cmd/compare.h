/* compare.h - two designs side by side: statics at design, the ranges of
 * the characteristics over wheel and rack travel, and Ackermann at lock.
 *
 * Takes two designs, so that `compare FILE`, `compare preset NAME` and a
 * comparison of two topologies of one design share it.  Both designs are
 * swept over the first one's travel and rack ranges. */
#ifndef HP_COMPARE_H
#define HP_COMPARE_H

#include "engine.h"
#include "session.h"

/* Print the table (columns la, lb and lb - la).  Returns 0, or -1 after
 * reporting why a design cannot be solved at all. */
int compare_report(struct session *s, const struct design *a, const char *la,
                   const struct design *b, const char *lb);

#endif
