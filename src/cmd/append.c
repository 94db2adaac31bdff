/* append.c - export csv FILE append: add rows to a CSV file (append.h).
 *
 * The file is opened for appending and locked (flock) for the whole
 * check-and-write, so that processes appending to one file at once take
 * turns and lose no row.  Only the header line (through the checked
 * reader) and the last byte are read, and only the new rows are written:
 * a loop of N appends costs N times one, not N^2, and the file may grow
 * past the reader's size limit.  No fsync: an append never puts the rows
 * already there at risk (a save's rename does, and syncs), and a sync per
 * row of a loop made it wait on the disk a thousand times. */
#include "append.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "reader.h"
#include "strbuf.h"

#define LOCK_WAIT_MS 10000 /* another holder of the lock: give up after */

static int write_all(int fd, const char *text, size_t len)
{
	while (len > 0) {
		ssize_t k = write(fd, text, len);
		if (k < 0 && errno == EINTR)
			continue;
		if (k <= 0)
			return -1;
		text += k;
		len -= (size_t)k;
	}
	return 0;
}

/* A file that is there must be a regular file, and not read-only (st
 * NULL: not there). */
static int refuse_kind(struct session *s, const char *path, const struct stat *st)
{
	if (!st)
		return 0;
	if (!S_ISREG(st->st_mode))
		return session_err(s, "cannot append to '%s': %s", path,
		                   S_ISDIR(st->st_mode) ? "it is a directory" : "not a regular file");
	if (!(st->st_mode & (S_IWUSR | S_IWGRP | S_IWOTH))) /* root may write it: refused all the same */
		return session_err(s, "cannot append to '%s': it is read-only to you", path);
	return 0;
}

/* Take the lock, polling so that Ctrl-C and a lock held for ever end the
 * wait.  0, or -1 after an error. */
static int lock(struct session *s, int fd, const char *path)
{
	struct timespec pause = { 0, 2000000 };

	for (int waited = 0; flock(fd, LOCK_EX | LOCK_NB) != 0; waited += 2) {
		if (errno != EWOULDBLOCK && errno != EINTR)
			return session_err(s, "cannot lock '%s': %s", path, strerror(errno));
		if (session_interrupted(s))
			return session_err(s, "interrupted");
		if (waited >= LOCK_WAIT_MS)
			return session_err(s, "'%s' stayed locked by another process for %d s; not appended",
			                   path, LOCK_WAIT_MS / 1000);
		nanosleep(&pause, NULL);
	}
	return 0;
}

/* The header of the file, open and locked on fd, against header (hl
 * bytes): 0 the same, else -1 after the error (other columns, or the
 * reader's).  *crlf: the file's header ends in CR LF; *nl: the file ends
 * in a newline. */
static int same_header(struct session *s, const char *path, int fd, const char *header, size_t hl,
                       int *crlf, int *nl)
{
	struct reader r;
	char *line = NULL;
	int got, same;

	if (reader_open(&r, s, path, READER_ANY_SIZE) < 0)
		return -1;
	got = reader_line(&r, &line);
	same = got > 0 && strlen(line) == hl && strncmp(line, header, hl) == 0;
	*crlf = r.crlf;
	if (got >= 0 && !reader_is_file(&r, fd)) {
		session_err(s, "'%s' was replaced while appending; not appended", path);
		got = -1;
	}
	if (got >= 0 && same)
		*nl = reader_ends_line(&r);
	if (reader_close(&r) < 0 || got < 0 || (same && *nl < 0))
		return -1;
	if (!same)
		return session_err(s, "'%s' has other columns (its first line is not this table's header); "
		                   "not appended", path);
	return 0;
}

/* The rows (text after its header line), with CR LF line ends if crlf,
 * after a newline if the file does not end in one. */
static void rows_to_write(struct strbuf *b, const char *rows, int crlf, int nl)
{
	if (!nl)
		sb_add(b, crlf ? "\r\n" : "\n");
	if (!crlf) {
		sb_add(b, rows);
		return;
	}
	for (const char *p = rows; *p; ) {
		size_t l = strcspn(p, "\n");
		sb_printf(b, "%.*s\r\n", (int)l, p);
		p += l + (p[l] == '\n');
	}
}

/* Under the lock: what goes at the end of the file, into b.  0, or -1
 * after an error. */
static int what_to_add(struct session *s, const char *path, int fd, const char *text, struct strbuf *b)
{
	struct stat st;
	size_t hl = strcspn(text, "\n");
	int crlf = 0, nl = 1;

	if (fstat(fd, &st) != 0)
		return session_err(s, "cannot append to '%s': %s", path, strerror(errno));
	if (st.st_size == 0) {
		sb_add(b, text); /* new or empty: the header and the rows */
		return 0;
	}
	if (same_header(s, path, fd, text, hl, &crlf, &nl) < 0)
		return -1;
	rows_to_write(b, text + hl + (text[hl] == '\n'), crlf, nl);
	return 0;
}

int csv_append(struct session *s, const char *path, const char *text)
{
	struct strbuf b;
	struct stat st;
	int fd, rc = -1;

	if (session_check_path(s, path) < 0 || refuse_kind(s, path, stat(path, &st) == 0 ? &st : NULL) < 0)
		return -1;
	/* O_NONBLOCK: a FIFO put there meanwhile does not make the open wait */
	fd = open(path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC | O_NOCTTY | O_NONBLOCK, 0666);
	if (fd < 0)
		return session_err(s, "cannot append to '%s': %s", path, strerror(errno));
	if (fstat(fd, &st) != 0 || refuse_kind(s, path, &st) < 0) {
		close(fd);
		return -1;
	}
	sb_init(&b);
	if (lock(s, fd, path) == 0 && what_to_add(s, path, fd, text, &b) == 0) {
		if (fstat(fd, &st) == 0 && write_all(fd, sb_str(&b), b.n) == 0)
			rc = 0;
		else {
			rc = session_err(s, "cannot append to '%s': %s", path, strerror(errno ? errno : EIO));
			if (ftruncate(fd, st.st_size) != 0) /* no half row left behind */
				session_warn(s, "'%s' may end in a partial row", path);
		}
	}
	sb_free(&b);
	if (close(fd) != 0 && rc == 0)
		rc = session_err(s, "cannot append to '%s': %s", path, strerror(errno));
	return rc;
}
