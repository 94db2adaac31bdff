/* loop.h - blocks, loops and loop variables of the command language.
 *
 *     for VAR in WORD... {            for VAR = FROM TO STEP {
 *         commands using $VAR             commands using ${VAR}
 *     }                               }
 *
 * A line is cut into commands at ';' and at the words '{' and '}', so a
 * loop may span lines (in a command file) or sit on one line (-c, the
 * prompt).  A program is the commands of one or more lines; it runs once
 * its braces balance.  Every loop is bounded, counting the loops of every
 * file running (a loop in a sourced file nests in those of the file that
 * sources it): at most LOOP_MAX_ITER values (a range; a list holds what
 * a command's CMD_MAX_ARGS words leave), LOOP_MAX_DEPTH nested, and the
 * session's limits.loops iterations (LOOP_MAX_TOTAL unless lowered, as
 * the fuzzing harness does) for the whole nest and for the whole run
 * (a -f file, standard input, a line of -c or of the prompt, with all it
 * sources and loads), checked before each loop starts.  Errors inside a
 * loop name the iteration (session.c).  No I/O. */
#ifndef HP_LOOP_H
#define HP_LOOP_H

#include <stddef.h>

#include "session.h"

#define LOOP_MAX_ITER 10000
#define LOOP_MAX_DEPTH 8
/* LOOP_MAX_TOTAL (session.h): the default of the session's limits.loops */
#define LOOP_MAX_ITEMS 100000   /* commands a program may hold */

enum item_kind { ITEM_CMD, ITEM_OPEN, ITEM_CLOSE };

struct item {
	enum item_kind kind;
	long line;        /* where it was read */
	int argc;
	char **argv;      /* ITEM_CMD: the words, as split (one allocation) */
	size_t match;     /* ITEM_OPEN: the index of its ITEM_CLOSE */
};

struct prog {
	struct item *it;
	size_t n, cap;
	size_t unclosed[LOOP_MAX_DEPTH + 1]; /* indices of the unclosed ITEM_OPENs */
	int depth;
	int skip;         /* after an error inside a loop of several lines: the
	                   * braces still open of the loop dropped (prog_skip_line) */
};

void prog_init(struct prog *p);
void prog_free(struct prog *p);    /* also empties it for reuse */
void prog_clear(struct prog *p);   /* empties it, keeping its room */

/* Add the commands of one line, read at line number lineno.  Returns 0, or
 * -1 with a static reason in *why: the program is then emptied, and if the
 * error was inside a loop open after the line, p->skip is the number of
 * its braces left open (the loops open before it, and the line's own
 * braces in the pieces that can be split), which the lines after it must
 * close before anything runs again. */
int prog_add_line(struct prog *p, const char *line, long lineno, const char **why);
/* A line read while p->skip > 0: not run; its '{' and '}' count p->skip
 * up and down (to 0 at the '}' of the loop dropped). */
void prog_skip_line(struct prog *p, const char *line);

/* Run a balanced program: its commands in order, each loop once per value.
 * Sets s->loc->line to each command's line.  Stops at the first error
 * unless s->keep_going.  Returns 0, or -1 after an error was reported. */
int prog_run(struct session *s, const struct prog *p);

#endif
