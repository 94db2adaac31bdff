/* reader.c - the one checked reader (reader.h): the only file in src/
 * that opens a file for reading. */
#include "reader.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "strbuf.h"
#include "engine.h"

#define POLL_BYTES 0x10000 /* Ctrl-C is looked at this often within a line */

static void start(struct reader *r, struct session *s, FILE *f, const char *name, int own)
{
	r->s = s;
	r->f = f;
	r->own = own;
	r->stop = r->failed = r->crlf = 0;
	r->left = s->limits.read_bytes;
	r->loc = (struct script_loc){ name, 0, s->loc };
	r->saved = s->loc;
	s->loc = &r->loc;
}

/* Open path without waiting (a FIFO's open waits for a writer without
 * O_NONBLOCK), check that it is a regular file within the size limit,
 * then read it blocking.  -1 with the error said, 0 absent (allowed). */
static FILE *open_checked(struct session *s, const char *path, int flags, int *absent)
{
	struct stat st;
	FILE *f;
	int fd;

	*absent = 0;
	if (!(flags & READER_PROGRAM_DATA) && session_check_path(s, path) < 0)
		return NULL;
	if ((fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)) < 0) {
		if (errno == ENOENT && (flags & READER_MAY_BE_ABSENT))
			*absent = 1;
		else
			session_err(s, "cannot open '%s': %s", path, strerror(errno));
		return NULL;
	}
	if (fstat(fd, &st) < 0) {
		session_err(s, "cannot read '%s': %s", path, strerror(errno));
	} else if (!S_ISREG(st.st_mode)) {
		session_err(s, "cannot read '%s': %s", path,
		            S_ISDIR(st.st_mode) ? "it is a directory" : "not a regular file");
	} else if (st.st_size > s->limits.read_bytes && !(flags & READER_ANY_SIZE)) {
		session_err(s, "cannot read '%s': larger than %lld bytes", path, s->limits.read_bytes);
	} else if (fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK) < 0 || !(f = fdopen(fd, "r"))) {
		session_err(s, "cannot read '%s': %s", path, strerror(errno));
	} else {
		return f;
	}
	close(fd);
	return NULL;
}

int reader_open(struct reader *r, struct session *s, const char *path, int flags)
{
	int absent;
	FILE *f = open_checked(s, path, flags, &absent);

	if (!f)
		return absent ? 0 : -1;
	start(r, s, f, path, 1);
	return 1;
}

void reader_stream(struct reader *r, struct session *s, FILE *f, const char *name)
{
	start(r, s, f, name, 0);
}

int reader_memory(struct reader *r, struct session *s, const char *text, size_t len, const char *name)
{
	FILE *f = fmemopen((void *)text, len, "r");

	if (!f)
		return session_err(s, "cannot read %s: %s", name, strerror(errno));
	start(r, s, f, name, 1);
	return 0;
}

static int fail(struct reader *r, int fatal, const char *why)
{
	r->failed = 1;
	r->stop |= fatal;
	if (why)
		session_err(r->s, "%s", why);
	return -1;
}

/* Reading stopped by an error of the stream: said once, at most. */
static int read_error(struct reader *r)
{
	char why[300];

	snprintf(why, sizeof why, "cannot read '%.200s': %s", r->loc.file, strerror(errno ? errno : EIO));
	return fail(r, 1, why);
}

static int too_big(struct reader *r)
{
	char why[160];

	snprintf(why, sizeof why, "more than %lld bytes; stopped reading", r->s->limits.read_bytes);
	return fail(r, 1, why);
}

/* Drop a UTF-8 byte-order mark before the first line: spreadsheets and
 * some editors write one. */
static char *after_bom(struct reader *r, char *line)
{
	if (r->loc.line == 1 && (unsigned char)line[0] == 0xef && (unsigned char)line[1] == 0xbb &&
	    (unsigned char)line[2] == 0xbf)
		return line + 3;
	return line;
}

int reader_line(struct reader *r, char **line)
{
	size_t n = 0, size = sizeof r->buf;
	int c, nul = 0;

	if (r->stop)
		return 0;
	errno = 0;
	while ((c = getc(r->f)) != EOF && c != '\n') {
		if (--r->left < 0)
			return too_big(r);
		if ((n & (POLL_BYTES - 1)) == POLL_BYTES - 1 && session_interrupted(r->s))
			return fail(r, 1, "interrupted");
		nul |= c == 0;
		if (n < size - 1)
			r->buf[n] = (char)c;
		n++;
	}
	if (c == EOF && ferror(r->f))
		return read_error(r);
	if (c == '\n' && --r->left < 0)
		return too_big(r);
	if (c == EOF && n == 0)
		return 0;
	r->loc.line++;
	if (session_interrupted(r->s)) /* at the line that is not run */
		return fail(r, 1, "interrupted");
	r->crlf = n > 0 && n <= READER_MAX_LINE + 1 && r->buf[n - 1] == '\r';
	n -= (size_t)r->crlf;
	if (n > READER_MAX_LINE) {
		char why[64];
		snprintf(why, sizeof why, "line longer than %d bytes", READER_MAX_LINE);
		return fail(r, 0, why);
	}
	if (nul)
		return fail(r, 0, "non-text byte 0x00 in the line");
	r->buf[n] = '\0';
	*line = after_bom(r, r->buf);
	return 1;
}

int reader_more(const struct reader *r)
{
	return !r->stop;
}

long reader_lineno(const struct reader *r)
{
	return r->loc.line;
}

int reader_ends_line(struct reader *r)
{
	int c;

	r->stop = 1;
	if (fseeko(r->f, 0, SEEK_END) != 0)
		return read_error(r);
	if (ftello(r->f) == 0)
		return 1;
	if (fseeko(r->f, -1, SEEK_END) != 0 || (c = getc(r->f)) == EOF)
		return read_error(r);
	return c == '\n';
}

int reader_is_file(const struct reader *r, int fd)
{
	struct stat a, b;

	return fstat(fileno(r->f), &a) == 0 && fstat(fd, &b) == 0 && a.st_dev == b.st_dev &&
	       a.st_ino == b.st_ino;
}

int reader_close(struct reader *r)
{
	int rc = 0;

	if (r->own && fclose(r->f) != 0 && !r->failed)
		rc = read_error(r);
	r->s->loc = r->saved;
	r->f = NULL;
	return rc;
}

/* The reader is on the heap: a reader on this stack would leave, for
 * the compiler's view, s->loc pointing into it (reader_close gives s->loc
 * back, but -Wdangling-pointer cannot see that). */
int reader_slurp(struct session *s, const char *path, int flags, char **text, size_t *len)
{
	struct reader *r = xmalloc(sizeof *r);
	struct strbuf b;
	char *line;
	int rc = reader_open(r, s, path, flags);

	*text = NULL;
	*len = 0;
	if (rc <= 0) {
		free(r);
		return rc;
	}
	sb_init(&b);
	while ((rc = reader_line(r, &line)) > 0) {
		sb_add(&b, line);
		sb_add(&b, "\n");
	}
	if (reader_close(r) < 0 || rc < 0) {
		free(r);
		sb_free(&b);
		return -1;
	}
	free(r);
	*len = b.n;
	*text = b.p ? b.p : xstrdup("");
	return 1;
}
