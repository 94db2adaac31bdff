/* tui.c - the full-screen view's run loop: entering and leaving, the
 * signals, and the loop over keys.
 *
 * While the view is open the session's sink (tui-io.c) captures
 * everything commands print (nothing may scribble on the screen); the
 * previous sink comes back on exit.  Keys go to the key table
 * (tui-keys.c), whose handlers return what changed; tui_frame (tui-io.c)
 * is the one place that recomputes and redraws.  A fatal signal gives the
 * terminal back before the program dies.  No curses here (tui-screen.c). */
#include "tui.h"

#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include "recover.h"
#include "tui-int.h"
#include "engine.h"

void tui_init(struct tui *t, struct session *s, int standalone)
{
	memset(t, 0, sizeof *t);
	t->s = s;
	t->standalone = standalone;
	t->col = 2;     /* z: the coordinate most often nudged */
	t->step = 1;    /* 1 mm */
	tui_model_init(&t->m);
	sb_init(&t->gplot);
	sb_init(&t->out);
	sb_init(&t->log);
	sb_init(&t->pager);
}

void tui_free(struct tui *t)
{
	tui_model_free(&t->m);
	tui_plot_free(&t->plot);
	tui_geo_free(&t->geo_pic);
	sb_free(&t->gplot);
	sb_free(&t->out);
	sb_free(&t->log);
	sb_free(&t->pager);
	for (int i = 0; i < t->nhist; i++)
		free(t->hist[i]);
	t->nhist = 0;
}

/* ---- entering and leaving ---- */

static struct session *volatile sig_session;
static volatile sig_atomic_t sig_hup, sig_quit; /* sig_hup: the signal */
static struct termios tty_saved;   /* the terminal as the view found it */
static volatile sig_atomic_t tty_known;

/* No SA_RESTART: the wait for a key must end so the flag is seen.
 * SIGHUP and SIGTERM end the view (the loop saves unsaved work to the
 * recovery file); Ctrl-\ (SIGQUIT) is the q key, with its question. */
static void on_signal(int sig)
{
	if (sig == SIGWINCH) {
		tui_sig_winch = 1;
		return;
	}
	tui_sig_int = 1;  /* ends the wait for a key */
	if (sig == SIGQUIT) {
		sig_quit = 1;
		return;
	}
	if (sig == SIGHUP || sig == SIGTERM)
		sig_hup = sig;
	if (sig_session)
		sig_session->interrupted = 1;
}

/* A crash: give the terminal back (tcsetattr and write are safe here),
 * then die of the signal as before. */
static void on_fatal(int sig)
{
	static const char leave_screen[] = "\033[?1049l\033[?25h\r\n";

	if (tty_known) {
		tcsetattr(STDIN_FILENO, TCSANOW, &tty_saved);
		(void)!write(STDOUT_FILENO, leave_screen, sizeof leave_screen - 1);
	}
	signal(sig, SIG_DFL);
	raise(sig);
}

static const int caught[] = { SIGINT, SIGWINCH, SIGQUIT, SIGHUP, SIGTERM };
static const int fatal[] = { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT };
#define NCAUGHT (sizeof caught / sizeof caught[0])
#define NFATAL (sizeof fatal / sizeof fatal[0])

static void loop(struct tui *t)
{
	unsigned flags = TUI_LAYOUT | TUI_DESIGN | TUI_DRAW;

	while (!(flags & TUI_LEAVE) && !t->s->quit) {
		int key;
		if (flags)
			tui_frame(t, flags);
		key = screen_key();
		if (key == TK_EOF || sig_hup)
			break;
		if (sig_quit) {
			sig_quit = 0;
			tui_sig_int = 0;
			key = 'q';
		}
		if (tui_sig_int) {
			tui_sig_int = 0;
			t->s->interrupted = 0;
			tui_message(t, 0, "interrupted");
			flags = TUI_DRAW;
			continue;
		}
		flags = tui_key_dispatch(t, key);
	}
}

/* What the view replaces in the session while it is open. */
struct outside {
	struct sink sink;
	int interactive, depth;
	const char *cmd;
	struct script_loc *loc;
	struct sigaction old[NCAUGHT], old_fatal[NFATAL];
};

static void enter(struct tui *t, struct outside *o)
{
	struct session *s = t->s;
	struct sigaction sa;

	*o = (struct outside){ .sink = s->sink, .interactive = s->interactive, .depth = s->depth,
	                       .cmd = s->cmd, .loc = s->loc };
	s->sink = tui_sink(t);
	s->interactive = 1;
	s->depth = 0;
	s->cmd = NULL;
	s->loc = NULL;
	/* Ours, not the REPL's (nor curses' own, which would end the program
	 * on Ctrl-C): set before curses starts, so it leaves them alone. */
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	sig_session = s;
	tui_sig_int = tui_sig_winch = sig_hup = sig_quit = 0;
	tty_known = tcgetattr(STDIN_FILENO, &tty_saved) == 0;
	for (size_t i = 0; i < NCAUGHT; i++)
		sigaction(caught[i], &sa, &o->old[i]);
	sa.sa_handler = on_fatal;
	sa.sa_flags = (int)(SA_RESETHAND | SA_NODEFER);
	for (size_t i = 0; i < NFATAL; i++)
		sigaction(fatal[i], &sa, &o->old_fatal[i]);
}

static void leave(struct tui *t, const struct outside *o)
{
	struct session *s = t->s;

	for (size_t i = 0; i < NCAUGHT; i++)
		sigaction(caught[i], &o->old[i], NULL);
	for (size_t i = 0; i < NFATAL; i++)
		sigaction(fatal[i], &o->old_fatal[i], NULL);
	tty_known = 0;
	sig_session = NULL;
	s->sink = o->sink;
	s->interactive = o->interactive;
	s->depth = o->depth;
	s->cmd = o->cmd;
	s->loc = o->loc;
	s->interrupted = 0;
}

/* The terminal is gone: keep unsaved work in the recovery file, say so
 * (stderr may survive the terminal), and end the program. */
static void hung_up(struct session *s)
{
	recover_hung_up(s, sig_hup);
	s->quit = 1;
	sig_hup = 0;
}

static int run(struct session *s, int standalone, const char *notice)
{
	static int open_now;
	struct tui t;
	struct outside o;
	char why[160];

	if (open_now)
		return session_err(s, "the full-screen view is already open");
	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
		return session_err(s, "the full-screen view needs a terminal");
	fflush(stdout);
	fflush(stderr);
	tui_init(&t, s, standalone);
	enter(&t, &o);
	if (screen_open(&t, stdout, stdin, NULL, why, sizeof why) != 0) {
		leave(&t, &o);
		tui_free(&t);
		return session_err(s, "cannot open the full-screen view: %s", why);
	}
	open_now = 1;
	if (notice)
		tui_message(&t, 0, "%s", notice);
	loop(&t);
	screen_close();
	leave(&t, &o);
	if (sig_hup)
		hung_up(s);
	raise(SIGWINCH); /* the REPL's line editor learns the size it has now */
	open_now = 0;
	tui_free(&t);
	return 0;
}

int tui_run(struct session *s) { return run(s, 0, NULL); }
int tui_main(struct session *s, const char *notice) { return run(s, 1, notice); }
