/* tui.h - the full-screen view (ncurses), as the rest of the program sees
 * it: two entry points and nothing of curses.
 *
 * The view shows the hard points, the statics, the key characteristics
 * over the sweep, the cost and a curve, and edits the design through the
 * command layer (so undo works).  Its parts are in tui-*.c (tui-int.h);
 * only tui-screen.c includes curses. */
#ifndef HP_TUI_H
#define HP_TUI_H

#include "session.h"

/* The view from the REPL (struct frontend's tui): q returns to the REPL
 * with the session as the view left it.  Returns 0, or -1 after reporting
 * why it cannot open (no terminal, unknown terminal type, already open). */
int tui_run(struct session *s);

/* The view as the whole program (hardpoint --tui): q leaves the program
 * and asks first when the design is unsaved; notice, if not NULL, is its
 * first message (the recovery files waiting).  Returns as tui_run. */
int tui_main(struct session *s, const char *notice);

#endif
