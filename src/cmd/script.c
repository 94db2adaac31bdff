/* script.c - line-by-line execution of command files.
 *
 * Only regular files are run (a directory, FIFO or device is refused
 * before anything is read), at most limits.read_bytes of any file or
 * stream, and Ctrl-C stops the reading between lines and within long
 * ones. */
#include "script.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cmd.h"
#include "loop.h"
#include "engine.h"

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
	if (prog_add_line(p, line, at, &why) < 0)
		return session_err(s, "%s", why);
	if (p->depth > 0)
		return 0; /* inside a loop: read on to its '}' */
	rc = prog_run(s, p);
	prog_clear(p); /* the next line reuses its room */
	loc->line = at;
	return rc;
}

enum got { GOT_EOF, GOT_LINE, GOT_LONG, GOT_NUL, GOT_BIG, GOT_INTR };

/* Read one line into buf; *left counts down the bytes the stream may still
 * give.  A line longer than the buffer is skipped to its end. */
static enum got read_line(struct session *s, FILE *f, char *buf, size_t size, long long *left)
{
	size_t n = 0;
	int c, nul = 0;

	while ((c = getc(f)) != EOF && c != '\n') {
		if (--*left < 0)
			return GOT_BIG;
		if ((n & 0xffff) == 0xffff && session_interrupted(s))
			return GOT_INTR;
		if (c == 0)
			nul = 1;
		if (n < size - 1)
			buf[n] = (char)c;
		n++;
	}
	if (c == '\n' && --*left < 0)
		return GOT_BIG;
	if (c == EOF && n == 0)
		return GOT_EOF;
	buf[n < size - 1 ? n : size - 1] = '\0';
	if (n > size - 2)
		return GOT_LONG;
	return nul ? GOT_NUL : GOT_LINE;
}

/* The error for a line that is not run, or 0 to run it. */
static int bad_line(struct session *s, enum got got)
{
	switch (got) {
	case GOT_LONG: return session_err(s, "line longer than %d bytes", CMD_MAX_LINE);
	case GOT_NUL: return session_err(s, "non-text byte 0x00 in the line");
	case GOT_BIG: return session_err(s, "more than %lld bytes of commands; stopped reading",
	                                 s->limits.read_bytes);
	case GOT_INTR: return session_err(s, "interrupted");
	default: return 0;
	}
}

int script_run_stream(struct session *s, FILE *f, const char *name)
{
	struct script_loc loc = { name, 0, s->loc };
	struct script_loc *saved = s->loc;
	char buf[CMD_MAX_LINE + 2];
	long long left = s->limits.read_bytes;
	struct prog p;
	enum got got;
	int rc = 0;

	prog_init(&p);
	while (!s->quit && (got = read_line(s, f, buf, sizeof buf, &left)) != GOT_EOF) {
		int r;
		loc.line++;
		s->loc = &loc;
		r = got == GOT_LINE ? run_one(s, &p, &loc, buf) : bad_line(s, got);
		if (r != 0) {
			rc = -1;
			if (!session_keep_going(s) || got == GOT_BIG || got == GOT_INTR)
				break;
		}
	}
	if (p.depth > 0 && (rc == 0 || session_keep_going(s)) && !s->quit) {
		loc.line = p.it[p.open[0] - 1].line;
		rc = session_err(s, "this 'for' has no closing '}' before the end of %s", name);
	}
	prog_free(&p);
	s->loc = saved;
	return rc;
}

static int already_open(const char *real)
{
	for (int i = 0; i < nopen; i++)
		if (strcmp(open_files[i], real) == 0)
			return 1;
	return 0;
}

/* A regular file of at most limits.read_bytes, opened for reading; NULL
 * after an error.  O_NONBLOCK keeps the open of a FIFO from waiting for a
 * writer; it is cleared once the file is known to be regular. */
static FILE *open_regular(struct session *s, const char *path)
{
	struct stat st;
	int fd;
	FILE *f;

	if (session_check_path(s, path) < 0)
		return NULL;
	if ((fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)) < 0) {
		session_err(s, "cannot open '%s': %s", path, strerror(errno));
		return NULL;
	}
	if (fstat(fd, &st) < 0) {
		session_err(s, "cannot read '%s': %s", path, strerror(errno));
		close(fd);
		return NULL;
	}
	if (!S_ISREG(st.st_mode) || st.st_size > s->limits.read_bytes) {
		close(fd);
		if (S_ISREG(st.st_mode))
			session_err(s, "cannot read '%s': larger than %lld bytes", path, s->limits.read_bytes);
		else
			session_err(s, "cannot read '%s': %s", path,
			            S_ISDIR(st.st_mode) ? "it is a directory" : "not a regular file");
		return NULL;
	}
	if (fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK) < 0 || !(f = fdopen(fd, "r"))) {
		session_err(s, "cannot read '%s': %s", path, strerror(errno));
		close(fd);
		return NULL;
	}
	return f;
}

int script_run_file(struct session *s, const char *path)
{
	char *real;
	FILE *f;
	int rc;

	if (nopen >= SCRIPT_MAX_DEPTH)
		return session_err(s, "command files nested more than %d deep", SCRIPT_MAX_DEPTH);
	if (!(f = open_regular(s, path)))
		return -1;
	real = realpath(path, NULL);
	if (!real)
		real = xstrdup(path);
	if (already_open(real)) {
		fclose(f);
		free(real);
		return session_err(s, "'%s' sources itself (a source loop)", path);
	}
	open_files[nopen++] = real;
	rc = script_run_stream(s, f, path);
	if (rc == 0 && ferror(f))
		rc = session_err(s, "cannot read '%s': %s", path, strerror(errno));
	free(open_files[--nopen]);
	fclose(f);
	return rc;
}

int script_run_text(struct session *s, const char *text, const char *name)
{
	FILE *f = fmemopen((void *)text, strlen(text), "r");
	int rc;

	if (!f)
		return session_err(s, "cannot read %s", name);
	rc = script_run_stream(s, f, name);
	fclose(f);
	return rc;
}
