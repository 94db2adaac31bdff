/* help.h - help topics: files under the help directory, one per command
 * plus concept topics.  The first line of a command's topic is its
 * synopsis (a test checks it against the command table). */
#ifndef HP_HELP_H
#define HP_HELP_H

#include "session.h"

/* The directory help topics are read from (static; never NULL):
 * $HARDPOINT_DATADIR/help, else the source tree when running from the
 * build tree, else $(pkgdatadir)/help. */
const char *help_dir(void);

#endif
