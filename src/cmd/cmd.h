/* cmd.h - the command table, lookup, tokenizing and dispatch.
 *
 * Every command is described once, as data (DESIGN.md section 2): the same
 * row drives dispatch (exact name, alias, unique prefix), the arity check
 * and its usage line, help listings, completion, and the tests that check
 * every command has a help topic and a man-page entry.  Sub-choices are
 * small tables looked up the same way. */
#ifndef HP_CMD_H
#define HP_CMD_H

#include <stddef.h>

#include "engine.h"
#include "session.h"

#define CMD_MAX_LINE 4096
#define CMD_MAX_ARGS 80

enum {
	CMD_CHANGES = 1 << 0,  /* may change the design: snapshot, undo */
	CMD_TTY = 1 << 1,      /* needs a terminal */
	CMD_DATA = 1 << 2,     /* allowed while a file builds a design (load,
	                        * compare FILE, diff FILE, plot ... with FILE):
	                        * writes no file, reads no file but a design
	                        * file, starts no program */
};

enum cmd_complete {
	CMPL_NONE, CMPL_COMMAND, CMPL_POINT, CMPL_PARAM, CMPL_PRESET, CMPL_FILE,
	CMPL_TOPIC, CMPL_WORDS, CMPL_METRIC, CMPL_KIND,
};

struct cmd {
	const char *name;
	const char *alias;     /* may be NULL */
	const char *usage;     /* synopsis, starting with the name */
	const char *summary;   /* one line */
	int min_args, max_args; /* not counting the name; max -1 = no limit */
	unsigned flags;
	int (*run)(struct session *s, int argc, char **argv); /* 0, or -1 after an error */
	enum cmd_complete complete;  /* what the first argument is */
	const char *const *words;    /* CMPL_WORDS: the first argument's choices */
	unsigned charac;             /* CMPL_WORDS: and the characteristics with these
	                              * CF_ flags (charac.h) */
};

/* The table, in the order help lists it. */
const struct cmd *cmd_table(size_t *n);

/* Look up by exact name, alias, then unique prefix.  NULL if none; then
 * *ambiguous is set to 1 when several matched. */
const struct cmd *cmd_find(const char *name, int *ambiguous);

/* Run one line: ';' separates commands, '#' starts a comment, quotes
 * group words, 'for ... { ... }' loops (loop.h; its braces on the line).
 * Returns 0, or -1 after reporting the first error (with keep_going, the
 * rest of the line still runs).  Defined in loop.c, which builds the line's
 * program with cmd_split and runs each command through cmd_run_argv. */
int cmd_run_line(struct session *s, const char *line);
int cmd_run_argv(struct session *s, int argc, char **argv);

/* "a|b|c" of a choice list (lookup.h), for messages (static buffer). */
const char *choice_list(const struct choice *c);
/* Report a failed lookup of text (LOOKUP_NONE or LOOKUP_AMBIGUOUS in rc):
 * "WHAT: unknown 'x'; expected a|b|c" or "ambiguous WHAT: x, could be:
 * a, b". Returns -1. */
int lookup_error(struct session *s, const char *what, int rc, const struct lookup *l,
                 const char *text, const char *expected);
/* "; did you mean 'NAME'?" for a failed lookup l with a near name
 * (lookup_suggest), else ""; into buf.  _of offers names name(0..n) of a
 * table that is not looked up through struct lookup itself. */
const char *did_you_mean(const struct lookup *l, char *buf, size_t size);
const char *did_you_mean_of(const char *word, const char *(*name)(int), int n, char *buf, size_t size);
/* The same among the metrics and their aliases; and the errors of an
 * unknown preset and an unknown topology, with their suggestion. */
const char *did_you_mean_metric(const char *word, char *buf, size_t size);
int preset_unknown(struct session *s, const char *name);
int kind_unknown(struct session *s, const char *name);

/* Argument parsing that reports its own errors.  what names the argument
 * in the message.  Numbers must be finite and within +-1e6. */
#define ARG_NUMBER_MAX 1e6
int arg_number(struct session *s, const char *what, const char *text, double *out);
int arg_count(struct session *s, const char *what, const char *text, long lo, long hi, long *out);
int arg_choice(struct session *s, const char *what, const struct choice *c,
               const char *text, int *out);
/* FROM TO STEP from argv[0..2] (STEP > 0, at most max points). */
struct range;
int arg_range(struct session *s, char **argv, size_t max, struct range *r);

/* Keyword options, tmux-style (cmd-args.c): a table of { keyword, number
 * of value words }, ending with a NULL name.  opts_parse splits argv[0..argc)
 * into positional words (numbers are never keywords) and options found by
 * exact name or unique prefix, wherever they are; an option given twice or
 * short of its values is an error.  -1 after reporting. */
struct optdef { const char *name; int nvals; };
#define OPTS_MAX 16
struct optargs {
	int npos;
	char *pos[CMD_MAX_ARGS];
	char **val[OPTS_MAX];     /* option k's value words, NULL if not given */
	int given[OPTS_MAX];
};
int opts_parse(struct session *s, const struct optdef *spec, int argc, char **argv, struct optargs *o);
/* The American spelling of a British word (-ise, -isation, tyre, centre,
 * colour) into buf: 1, or 0 when w has none of them.  Option words take
 * both (optimize minimise). */
int spelling_us(const char *w, char *buf, size_t size);
/* The whole word is a number (strtod). */
int arg_is_number(const char *text);

/* "WHAT; usage: U" where U is the running command's usage from the
 * command table, or, with sub, the alternative of it that starts with sub
 * ("steer inner DEG [left|right]").  Returns -1. */
int cmd_usage_error(struct session *s, const char *what, const char *sub);

/* Tokenize a line into words (at most max).  Returns the count, or -1 with
 * a static reason in *why.  Words point into buf, which must hold the line.
 * *rest gets the text after a top-level ';', or NULL. */
int cmd_split(char *buf, char **argv, int max, const char **rest, const char **why);
/* NULL, or a static reason naming the first control byte of a line. */
const char *cmd_check_bytes(const char *line);


#endif
