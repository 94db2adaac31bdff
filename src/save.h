/* save.h - a design as the commands that rebuild it, and atomic file writes.
 *
 * design_write is the one serialization: save, diff and the dirty check all
 * use it, so save -> load -> save is byte-identical by construction. */
#ifndef HP_SAVE_H
#define HP_SAVE_H

#include "design.h"
#include "strbuf.h"

void design_write(const struct design *d, struct strbuf *b);

/* Write text to path atomically: a temp file in the same directory,
 * fsync, rename.  Returns 0, or -1 with errno-based reason in why (static),
 * leaving any old file intact. */
int save_atomic(const char *path, const char *text, size_t len, const char **why);

#endif
