/* session.h - the state a command acts on, and its output sink.
 *
 * Holds the live design, its undo/redo history, the design as last loaded
 * or saved, the last sweep table, and where output and errors go.  The
 * front ends (batch, REPL, TUI) install the sink; command handlers only
 * ever write through session_out/session_err.  No terminal code here. */
#ifndef HP_SESSION_H
#define HP_SESSION_H

#include <stdarg.h>
#include <stddef.h>

#include "engine.h"

struct session;
struct plot_state;
struct study_state;
struct dyn_state;

/* What the front end offers beyond text: the full-screen view.  NULL when
 * the program has none (tests, batch). */
struct frontend {
	int (*tui)(struct session *s);
};

struct sink {
	void (*out)(void *ctx, const char *text);
	void (*err)(void *ctx, const char *text);
	/* Ask a yes/no question (interactive front ends only); 1 = yes. */
	int (*confirm)(void *ctx, const char *question);
	/* A transient status line (optimizer progress); NULL text ends it.
	 * NULL when the front end shows none (batch). */
	void (*progress)(void *ctx, const char *line);
	/* Machine output (`export csv -`); NULL: the same as out.  Batch
	 * --csv sends it alone to standard output and out to standard error. */
	void (*data)(void *ctx, const char *text);
	void *ctx;
};

/* Where a command came from: for file:line: in error messages. */
struct script_loc {
	const char *file;         /* NULL at the prompt */
	long line;
	struct script_loc *up;    /* the file that sourced this one */
};

/* A running loop (loop.h), innermost first: its variable and where it is. */
struct loop_frame {
	const char *name;
	char value[128];
	size_t i, n;              /* iteration i (from 1) of n */
	struct loop_frame *up;
};

#define SESSION_HISTORY 256
#define SESSION_MAX_READ (256LL << 20) /* bytes of one command file: 256 MiB */
#define LOOP_MAX_TOTAL 1000000 /* iterations of the running loops in all (loop.h) */

/* The most work one command may ask for, and what it may touch.  The
 * defaults (session_init) are the documented limits; the fuzzing harness
 * (tests/fuzz/) lowers them so that every input runs in microseconds. */
struct session_limits {
	size_t rows;          /* points in one sweep, steer table or plot; tolerance samples */
	long evals;           /* optimizer evaluations (maxeval, starts) */
	long loops;           /* iterations of the running loops in all (LOOP_MAX_TOTAL) */
	long long read_bytes; /* bytes of one command file or stream */
	int no_spawn;         /* 1: never start gnuplot (plot fails) */
	int local_files;      /* 1: file names may not contain '/' */
};

struct session {
	struct design d;          /* the live design */
	struct design base;       /* as last loaded or saved: diff, dirty */
	struct design *hist;      /* undo states hist[0..nundo), then redo */
	struct design *hist_block; /* what hist points into (session.c) */
	size_t hist_cap;          /* states hist_block holds */
	size_t nundo, nredo;

	struct rig rig;           /* d.g prepared; valid while rig_gen == gen */
	enum solve_status rig_status;
	const char *rig_why;
	unsigned long gen, rig_gen;

	struct table table;       /* the last sweep */
	int have_table;
	struct steer_pose *steer_rows; /* the last steering table */
	size_t nsteer, steer_cap;
	struct roll_pose *roll_rows; /* the last body-roll sweep (roll.h) */
	size_t nroll;
	enum { LAST_NONE, LAST_SWEEP, LAST_STEER, LAST_ROLL, LAST_STUDY, LAST_DYN } last; /* what export writes */

	struct sink sink;
	struct frontend fe;
	struct script_loc *loc;
	const char *cmd;          /* the command being run, for "help CMD" */
	char *file;               /* the design's file name, if any */
	int interactive;          /* a person at a terminal: prompts allowed */
	int keep_going;           /* batch: go on after an error */
	int quit;                 /* set by quit; the front end leaves */
	volatile int interrupted; /* set by SIGINT; long commands poll it */
	int hung_up;              /* the signal that took the terminal (SIGHUP,
	                           * SIGTERM; recover.h), 0 if none */
	int depth;                /* source nesting */
	const char *design_file;  /* the file building the design (load, compare
	                           * FILE ...): only CMD_DATA commands run; NULL
	                           * for -f, source and the prompt */
	struct dyn_state *dyn;    /* dynamics: the last run (dyn-state.h) */
	struct loop_frame *loop;  /* the running loops, innermost first */
	double loop_total;        /* iterations the running loops make in all */
	double loop_done;         /* iterations run since the run began (loop.h) */
	int loops_stopped;        /* a loop was refused: every running loop stops,
	                           * in the files that source this one too */
	int runs;                 /* files, streams and lines running, nested: at 0
	                           * a run begins (script.c, loop.c) */
	char *data_header;        /* the CSV header `export csv - append` wrote */
	struct plot_state *plot;  /* plot, replot, term: gnuplot and its terminal (plot.h) */
	struct study_state *study; /* the last sensitivity, tolerance or study (cmd-study.h) */
	void (*study_free)(struct study_state *); /* set with study, so the session
	                                              needs no study code */
	/* The last optimize that found no feasible design: its start [0] and
	 * the least infeasible design it evaluated [1] (show optimize,
	 * optimize apply); NULL when there is none. */
	struct design *opt_kept;
	struct session_limits limits;
	struct session *parent;   /* diff FILE, plot with FILE: the session they serve */
};

void session_init(struct session *s);
void session_free(struct session *s);
/* A session that serves another (diff FILE, plot with FILE): its output,
 * location, limits, and its Ctrl-C. */
void session_init_child(struct session *child, struct session *parent);
/* Whether to go on after a failed command: -k, but never while a file
 * builds a design (it stops at its first error) or after Ctrl-C. */
int session_keep_going(const struct session *s);
/* Ctrl-C was pressed: in s or in the session it serves. */
int session_interrupted(const struct session *s);
/* 0 if the limits allow a file name, else -1 after an error. */
int session_check_path(struct session *s, const char *path);

/* Formatted output and one-line errors.  session_err prefixes file:line:
 * when running a command file, and returns -1 so handlers can
 * `return session_err(...)`. */
void session_out(struct session *s, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
int session_err(struct session *s, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* A one-line warning: "file:line: warning: ..." through the error sink;
 * not a failure (no return value, nothing stops). */
void session_warn(struct session *s, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
void session_vout(struct session *s, const char *fmt, va_list ap);
/* Machine output: through sink.data, else as session_out. */
void session_data(struct session *s, const char *text);

/* The prepared rig for the live design, rebuilt when the design changed.
 * Returns NULL after reporting the reason as an error. */
const struct rig *session_rig(struct session *s);
/* 0 if the design's axle has a rack, else -1 after one error line that
 * says `what` needs one (an axle that does not steer: a swing arm). */
int session_need_rack(struct session *s, const char *what);

/* Call after any change to s->d (the dispatcher does it for commands that
 * change the design). */
void session_touch(struct session *s);

/* Record the design before a change for undo; session_commit keeps it if
 * the design really changed.  session_undo/redo return 0, or -1 if there is
 * nothing to undo/redo. */
void session_commit(struct session *s, const struct design *before);
int session_undo(struct session *s);
int session_redo(struct session *s);

/* Unsaved changes: the live design differs from the last loaded/saved. */
int session_dirty(const struct session *s);
/* Mark the live design as loaded/saved (the new base for diff and dirty). */
void session_set_base(struct session *s, const char *file);

int design_equal(const struct design *a, const struct design *b);

#endif
