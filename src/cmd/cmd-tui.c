/* cmd-tui.c - the tui command: open the front end's full-screen view.
 *
 * The command layer knows nothing of curses: the front end offers the
 * view through struct frontend (main.c sets it to tui_run), and a session
 * without one (tests, batch, a program linking the command layer alone)
 * says why there is none. */
#include "cmd.h"
#include "handlers.h"

int cmd_tui(struct session *s, int argc, char **argv)
{
	(void)argc;
	(void)argv;
	if (!s->fe.tui)
		return session_err(s, "the full-screen view needs a terminal");
	return s->fe.tui(s);
}
