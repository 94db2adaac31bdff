/* plot.h - the gnuplot process behind plot, replot and term.
 *
 * plot.c is the only file that talks to gnuplot: it starts one gnuplot per
 * session through pipes (fork/exec, no shell), sends it a script, reads its
 * text and error output back until a sentinel line, and turns a missing,
 * dead or silent gnuplot into a one-line reason.  It also owns the
 * quoting of text for gnuplot, so nothing a user types reaches gnuplot
 * unescaped.  What to plot is decided in cmd-plot.c. */
#ifndef HP_PLOT_H
#define HP_PLOT_H

#include <sys/types.h>

#include "strbuf.h"

/* One running gnuplot, or none (pid 0).  Pipe ends are -1 when closed. */
struct plot_proc {
	pid_t pid;
	int in, out, err;       /* its stdin (we write), stdout and stderr (we read) */
	unsigned long seq;      /* plots sent, for the sentinel */
	const volatile int *stop; /* if set and it becomes non-zero (Ctrl-C), give up */
};

/* Inline: dumb (text) and sixel (a picture on terminals that show
 * sixel graphics); the others write a file. */
enum plot_term_kind { PLOT_DUMB, PLOT_PNG, PLOT_SVG, PLOT_PDF, PLOT_GIF, PLOT_SIXEL };

struct plot_term {
	enum plot_term_kind kind;
	char *file;             /* png, svg, pdf and gif: the file written, owned */
	int w, h;               /* size (characters or pixels); 0 = default */
	int animate;            /* gif: an animation, a frame per plot command */
};

/* Whether the terminal writes a file (else its picture comes back inline). */
int plot_term_file(enum plot_term_kind k);

/* What the plot commands keep in a session (struct session's plot). */
struct plot_state {
	struct plot_proc proc;
	struct plot_term term;
	char **last;            /* the last plot command's words, for replot */
	int nlast;
};

struct plot_state *plot_state_new(void);
/* Stops gnuplot (if running) and frees everything; NULL is fine. */
void plot_state_free(struct plot_state *p);

/* Run script in gnuplot (started, or restarted after it died, as needed)
 * and wait for it to finish, at most plot_timeout() seconds.  Its standard
 * output is appended to out (the dumb terminal's picture).  Returns 0; or
 * PLOT_EPROC with one line (no newline) in why: gnuplot not found, exited,
 * or timed out or was stopped (then it is killed); or PLOT_EGNUPLOT with gnuplot's own
 * error message, "gnuplot: ...". */
enum { PLOT_EPROC = -1, PLOT_EGNUPLOT = -2 };
int plot_exec(struct plot_proc *g, const char *script, struct strbuf *out, struct strbuf *why);

/* Seconds plot_exec waits: env HARDPOINT_GNUPLOT_TIMEOUT if it is a number
 * in (0, 3600], else PLOT_TIMEOUT. */
#define PLOT_TIMEOUT 10.0
/* The most gnuplot may write on stdout or stderr for one plot (a text plot
 * is a few kB): more is a flood, and gnuplot is stopped. */
#define PLOT_MAX_OUTPUT (4 << 20)
double plot_timeout(void);

/* Append text as a gnuplot single-quoted string: no backquote, macro or
 * backslash processing happens inside one; a quote is doubled, and control
 * characters (newlines ...) become spaces. */
void plot_quote(struct strbuf *b, const char *text);

/* Append an output file name as a single-quoted string that gnuplot takes
 * literally: a relative name gets "./" in front, so neither '|' (a pipe to
 * a command) nor '~' (home) at its start means anything.  Returns 0, or -1
 * with a static reason if the name is empty or holds a control character. */
int plot_quote_path(struct strbuf *b, const char *path, const char **why);
int plot_path_check(const char *path, const char **why);

/* The text window's size for the dumb terminal: env COLUMNS and LINES
 * (readline keeps them current), else the size of standard output's
 * terminal, else 80x25; minus one column and line, so a plot fits under
 * the prompt. */
void plot_window_size(int *cols, int *lines);

#endif
