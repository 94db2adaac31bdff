/* script.h - run command files, streams and text with file:line errors.
 *
 * Presets, saved designs, -f and -c scripts, stdin and `source` all come
 * through here.  Nesting is limited and a file sourcing itself (directly
 * or not) is refused.  Stops at the first error unless keep_going. */
#ifndef HP_SCRIPT_H
#define HP_SCRIPT_H

#include <stdio.h>

#include "session.h"

#define SCRIPT_MAX_DEPTH 16

/* Each returns 0, or -1 after an error was reported (or on interrupt). */
int script_run_file(struct session *s, const char *path);
int script_run_stream(struct session *s, FILE *f, const char *name);
int script_run_text(struct session *s, const char *text, const char *name);

#endif
