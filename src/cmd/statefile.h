/* statefile.h - files hardpoint keeps between sessions: the command
 * history and the work a hung-up session left.
 *
 * state_file gives $XDG_STATE_HOME/hardpoint/NAME (XDG_STATE_HOME
 * defaults to ~/.local/state; the directory is created, mode 0700), or
 * ~/FALLBACK when that directory cannot be made.  The recovery file is
 * $HARDPOINT_RECOVERY, else state_file("recovered.hp"). */
#ifndef HP_STATEFILE_H
#define HP_STATEFILE_H

#include <stddef.h>

#include "session.h"

/* 0, or -1 if there is nowhere to put it. */
int state_file(const char *name, const char *fallback, char *buf, size_t size);
int recover_path(char *buf, size_t size);

/* After a hang-up: the live design, if it has unsaved changes, goes to
 * the recovery file (path in buf).  1 saved, 0 nothing unsaved, -1 failed. */
int recover_save(struct session *s, char *buf, size_t size);
/* The terminal is gone (SIGHUP, SIGTERM): recover_save, then one line on
 * standard error (it may outlive the terminal) saying where the design
 * is, or that it could not be kept.  Both front ends call it. */
void recover_hung_up(struct session *s);

#endif
