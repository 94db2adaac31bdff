/* recover.h - the work of sessions that hung up.
 *
 * When the terminal goes (SIGHUP, SIGTERM) with unsaved changes, the
 * design goes to a recovery file of its own, NAME-DATE-TIME-PID.hp, in the
 * recovery directory: $HARDPOINT_RECOVERY, else the state directory
 * (statefile.h), else the home directory (names starting with a dot).  A
 * new file never replaces another (each session's work is kept), is
 * written under a temporary name and linked in when complete, and never
 * through a symlink (O_NOFOLLOW, O_EXCL, relative to the directory opened
 * O_NOFOLLOW); a directory another user owns or may write in is refused.
 * Each interactive start counts the files waiting and says so. */
#ifndef HP_RECOVER_H
#define HP_RECOVER_H

#include <stddef.h>

#include "session.h"
#include "strbuf.h"

/* The live design, if it has unsaved changes, to a new recovery file
 * (its path in buf).  1 saved, 0 nothing unsaved, -1 failed (*why). */
int recover_save(struct session *s, char *buf, size_t size, const char **why);
/* The terminal is gone by signal sig: recover_save, then one line on
 * standard error (it may outlive the terminal) saying where the design
 * is, or why it could not be kept; s->hung_up = sig, so that the program
 * ends by that signal.  Both front ends call it. */
void recover_hung_up(struct session *s, int sig);
/* How many recovery files wait (of this user, in the recovery
 * directory); the notice that says so, one line without "hardpoint: " or
 * newline, in b (when the directory is refused, the notice says why and
 * the count is 0). */
int recover_notice(struct strbuf *b);

#endif
