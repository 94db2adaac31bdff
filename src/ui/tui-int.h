/* tui-int.h - the parts of the full-screen view, for its own files.
 *
 * tui.c runs the view (loop, sink, prompts, pager); tui-keys.c is the key
 * table and its handlers; tui-model.c computes what is shown; tui-screen.c
 * draws it and reads keys, and is the only file that includes curses.
 * Key handlers return what changed (TUI_* flags); tui_frame is the one
 * place that recomputes and redraws (htop's style). */
#ifndef HP_TUI_INT_H
#define HP_TUI_INT_H

#include <signal.h>
#include <stdio.h>

#include "cmd.h"
#include "session.h"
#include "strbuf.h"
#include "tui-model.h"

/* Keys, independent of curses: characters are themselves, the rest here. */
enum {
	TK_NONE = -1,   /* no key (an interrupted wait) */
	TK_UP = 0x101, TK_DOWN, TK_LEFT, TK_RIGHT, TK_HOME, TK_END, TK_PGUP, TK_PGDN,
	TK_ENTER, TK_BACKSPACE, TK_DELETE, TK_ESC, TK_RESIZE,
	TK_EOF,         /* the terminal is gone (hangup) */
};
#define TK_CTRL(c) ((c) & 0x1f)

/* What a key changed: the frame recomputes and redraws accordingly. */
enum {
	TUI_DRAW = 1 << 0,    /* redraw the screen */
	TUI_DESIGN = 1 << 1,  /* the design may have changed: recompute */
	TUI_CURVE = 1 << 2,   /* the curve panel's choice changed: resample */
	TUI_LAYOUT = 1 << 3,  /* the terminal size changed (or the panels): relayout */
	TUI_LEAVE = 1 << 4,   /* leave the view */
};

enum tui_mode { MODE_MAIN, MODE_PAGER };

struct tui_prompt {
	int active;
	int yesno;                /* a one-key question: y or anything else */
	char label[200];
	char text[CMD_MAX_LINE + 1];
	size_t len, cur;
};

#define TUI_HISTORY 32
#define TUI_LOG_MAX 65536

struct tui {
	struct session *s;
	int standalone;           /* started with --tui: q leaves the program */
	struct tui_model m;
	struct tui_layout lay;
	struct tui_plot plot;
	int gnuplot;              /* draw the curve with gnuplot's dumb terminal */
	struct strbuf gplot;      /* ... its picture */

	int row, col;             /* selected point (enum geom_pt) and axis */
	int sens;                 /* the info panel shows the selection's sensitivities */
	int step;                 /* index into tui_steps */
	int curve, axis;          /* the curve panel's characteristic and x axis */
	int geo;                  /* the geometry panel is shown (in the info panel's place) */
	int geo_view;             /* its view: VIEW_FRONT, VIEW_SIDE or VIEW_TOP */
	struct tui_geo geo_pic;   /* ... and its picture */
	int utf8;                 /* the terminal takes UTF-8: braille cells */

	char msg[512];            /* the message line */
	int msg_err;
	struct strbuf out;        /* what the command being run printed */
	int nerr;
	struct strbuf log;        /* everything commands printed, for 'm' */
	int live;                 /* a command is running: show its progress */
	double live_ms;           /* when progress was last drawn */

	enum tui_mode mode;
	char pager_title[200];
	struct strbuf pager;
	int pager_top;

	struct tui_prompt prompt;
	char *hist[TUI_HISTORY];
	int nhist;

	double frame_ms;          /* recompute + draw of the last frame */
	int colour;               /* colours in use (not NO_COLOR, has_colors) */
};

/* The nudge steps, mm. */
extern const double tui_steps[];
#define TUI_NSTEPS 3
#define TUI_FREE_STEPS 5 /* f frees a coordinate by +- this many steps (help/tui.txt) */

/* ---- tui.c ---- */
void tui_init(struct tui *t, struct session *s, int standalone);
void tui_free(struct tui *t);
/* Recompute what flags say (and whatever the design's generation says),
 * then draw the whole screen; times it into t->frame_ms. */
void tui_frame(struct tui *t, unsigned flags);
/* Run a command line through the command layer, its output captured:
 * one line goes to the message line, more to the pager, the first error
 * to the message line.  Returns what changed. */
unsigned tui_command(struct tui *t, const char *line);
/* Read a line on the message line; 1 if entered, 0 if cancelled. */
int tui_ask(struct tui *t, const char *label, const char *init, char *buf, size_t size,
            int history);
int tui_confirm(struct tui *t, const char *question);
void tui_message(struct tui *t, int err, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
void tui_pager(struct tui *t, const char *title, const char *text);
/* Rows text takes when its lines wrap at w columns; the pager scrolls by
 * these.  tui_text_row gives where row r starts and its length. */
int tui_text_rows(const char *text, int w);
const char *tui_text_row(const char *text, int w, int r, int *len);
double tui_now_ms(void);
/* The sink that captures command output while the view is open. */
struct sink tui_sink(struct tui *t);

/* ---- tui-keys.c ---- */
struct tui_key {
	int key;                  /* a character or TK_*; 0 for a heading */
	const char *name;         /* as the help shows it */
	const char *help;         /* NULL: not listed */
	unsigned (*run)(struct tui *t);
};
const struct tui_key *tui_keys(size_t *n);
unsigned tui_key_dispatch(struct tui *t, int key);
/* The key help, generated from the key table. */
void tui_key_help(struct strbuf *b);
/* Whether the command layer has a command of exactly this name. */
int tui_have_command(const char *name);

/* Set by the view's signal handlers (tui.c), polled by screen_key;
 * defined with it in tui-screen.c. */
extern volatile sig_atomic_t tui_sig_int, tui_sig_winch;

/* ---- tui-screen.c (the only curses user) ---- */
/* Start curses on out/in (term NULL: $TERM).  0, or -1 with a reason. */
int screen_open(struct tui *t, FILE *out, FILE *in, const char *term, char *why, size_t size);
void screen_close(void);
void screen_size(int *w, int *h);
void screen_set_size(int w, int h);   /* for a virtual screen (bench) */
void screen_relayout(void);           /* repaint everything next flush */
/* Wait for a key; TK_NONE when interrupted (SIGINT), TK_RESIZE after a
 * SIGWINCH (the curses size already updated), TK_EOF at hangup. */
int screen_key(void);
void screen_draw(struct tui *t);      /* the whole screen, into curses */
void screen_draw_message(struct tui *t); /* the message line only */
void screen_flush(void);              /* send it to the terminal */

#endif
