/* script.c - line-by-line execution of command files.
 *
 * The lines come from the checked reader (reader.h): regular files only,
 * at most limits.read_bytes of any file or stream, whole lines, Ctrl-C
 * between lines and within long ones. */
#include "script.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "loop.h"
#include "reader.h"
#include "engine.h"

_Static_assert(READER_MAX_LINE == CMD_MAX_LINE, "a command file's line is a command line");

/* Files being run, innermost last: catches source loops. */
static char *open_files[SCRIPT_MAX_DEPTH];
static int nopen;

/* Add a line to the program; run it once its loops are closed. */
static int run_one(struct session *s, struct prog *p, struct script_loc *loc, const char *line)
{
	const char *why;
	long at = loc->line;
	int rc;

	if (session_interrupted(s))
		return session_err(s, "interrupted");
	s->loc = loc;
	if (p->skip > 0) { /* the rest of a loop dropped after an error */
		prog_skip_line(p, line);
		return 0;
	}
	if (prog_add_line(p, line, at, &why) < 0)
		return p->skip > 0 ? session_err(s, "%s; the loop around it is not run", why)
		                   : session_err(s, "%s", why);
	if (p->depth > 0)
		return 0; /* inside a loop: read on to its '}' */
	rc = prog_run(s, p);
	prog_clear(p); /* the next line reuses its room */
	loc->line = at;
	return rc;
}

/* Run the lines of r; 0, or -1 after the first error (after the last
 * with keep_going). */
static int run_reader(struct session *s, struct reader *r)
{
	struct prog p;
	char *line;
	int got, rc = 0;

	if (s->runs++ == 0)
		s->loop_done = 0; /* -f FILE, standard input, a preset: a run begins */
	prog_init(&p);
	while (!s->quit && (got = reader_line(r, &line)) != 0) {
		s->loc = &r->loc;
		if (got < 0 && p.depth > 0) { /* a line refused inside a loop: the loop goes */
			p.skip = p.depth;
			prog_clear(&p);
		}
		if ((got < 0 ? -1 : run_one(s, &p, &r->loc, line)) != 0) {
			rc = -1;
			if (!session_keep_going(s) || !reader_more(r))
				break;
		}
	}
	s->loc = &r->loc;
	if (p.depth > 0 && (rc == 0 || session_keep_going(s)) && !s->quit) {
		r->loc.line = p.it[p.unclosed[0] - 1].line;
		rc = session_err(s, "this 'for' has no closing '}' before the end of %s", r->loc.file);
	}
	prog_free(&p);
	s->runs--;
	return rc;
}

int script_run_stream(struct session *s, FILE *f, const char *name)
{
	struct reader r;
	int rc;

	reader_stream(&r, s, f, name);
	rc = run_reader(s, &r);
	return reader_close(&r) < 0 ? -1 : rc;
}

static int already_open(const char *real)
{
	for (int i = 0; i < nopen; i++)
		if (strcmp(open_files[i], real) == 0)
			return 1;
	return 0;
}

int script_run_file(struct session *s, const char *path)
{
	struct reader r;
	char *real;
	int rc;

	if (nopen >= SCRIPT_MAX_DEPTH)
		return session_err(s, "command files nested more than %d deep", SCRIPT_MAX_DEPTH);
	if (reader_open(&r, s, path, 0) < 0)
		return -1;
	real = realpath(path, NULL);
	if (!real)
		real = xstrdup(path);
	if (already_open(real)) {
		reader_close(&r);
		free(real);
		return session_err(s, "'%s' sources itself (a source loop)", path);
	}
	open_files[nopen++] = real;
	rc = run_reader(s, &r);
	free(open_files[--nopen]);
	return reader_close(&r) < 0 ? -1 : rc;
}

int script_run_text(struct session *s, const char *text, const char *name)
{
	struct reader r;
	int rc;

	if (reader_memory(&r, s, text, strlen(text), name) < 0)
		return -1;
	rc = run_reader(s, &r);
	return reader_close(&r) < 0 ? -1 : rc;
}
