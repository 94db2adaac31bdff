/* reader.h - the one checked reader: every file hardpoint reads.
 *
 * Command files, design files, CSV files, time series, help topics and the
 * history all come through here, and nothing else in src/ opens a file
 * for reading (tests/one-reader.sh fails if anything does).  It reads:
 *
 *   - regular files only: a directory, FIFO, socket or device (/dev/zero,
 *     /dev/stdin on a terminal) is refused at the open, which never waits
 *     (O_NONBLOCK) and never follows the file's contents;
 *   - at most s->limits.read_bytes bytes of a file or stream (256 MiB;
 *     SESSION_MAX_READ), counted while reading, so a file that grows is
 *     stopped too;
 *   - whole lines of at most READER_MAX_LINE bytes, not counting the
 *     newline: a longer line is an error, never split into two;
 *   - text: a NUL byte is an error; CR LF line ends read as LF, and a
 *     UTF-8 byte-order mark at the start of the file is dropped;
 *   - and stops at Ctrl-C (session_interrupted), between lines and every
 *     64 KiB within one.
 *
 * Every error is one line through session_err.  While a reader is open,
 * s->loc is its file and the line last read, so session_err puts
 * "FILE:LINE:" before a caller's own errors about that line.  File names
 * the user gives are checked against the session's limits
 * (session_check_path: the fuzzing harness keeps them in its directory).
 *
 *     struct reader r;
 *     char *line;
 *     int rc;
 *
 *     if (reader_open(&r, s, path, 0) < 0)
 *             return -1;
 *     while ((rc = reader_line(&r, &line)) > 0)
 *             if (parse(s, line) < 0)    // session_err says FILE:LINE:
 *                     break;
 *     return reader_close(&r) < 0 || rc != 0 ? -1 : 0;
 */
#ifndef HP_READER_H
#define HP_READER_H

#include <stddef.h>
#include <stdio.h>

#include "session.h"

#define READER_MAX_LINE 4096 /* bytes of one line, not counting its newline */

enum reader_flags {
	READER_MAY_BE_ABSENT = 1, /* a missing file is no error: reader_open gives 0 */
	READER_PROGRAM_DATA = 2,  /* a file of the program's (help topics, the
	                           * history), not named by the user: no
	                           * session_check_path */
	READER_ANY_SIZE = 4,      /* no size check at the open: for a reader of
	                           * the first lines of a file that may be
	                           * large (export ... append reads the header) */
};

struct reader {
	struct session *s;
	FILE *f;
	int own;                  /* f was opened here: reader_close closes it */
	int stop;                 /* a fatal error was reported: no more lines */
	int failed;               /* an error was reported */
	int crlf;                 /* the line reader_line gave last ended in CR LF */
	long long left;           /* bytes it may still give */
	struct script_loc loc;    /* the file and the line last read */
	struct script_loc *saved; /* s->loc before reader_open */
	char buf[READER_MAX_LINE + 2];
};

/* Open path for reading.  1 when open, 0 when it does not exist and
 * READER_MAY_BE_ABSENT is given (nothing said), -1 after an error
 * (r needs no reader_close then). */
int reader_open(struct reader *r, struct session *s, const char *path, int flags);
/* Read an open stream (standard input, text in memory), named name in
 * messages; reader_close leaves it open. */
void reader_stream(struct reader *r, struct session *s, FILE *f, const char *name);
/* Read len bytes of text in memory (a preset) as a file named name; 0, or
 * -1 after an error. */
int reader_memory(struct reader *r, struct session *s, const char *text, size_t len, const char *name);

/* The next line in *line (NUL-terminated, without its line end; valid
 * until the next call): 1.  0 at the end of the file.  -1 after an error:
 * a line too long or with a NUL byte (it is skipped: reader_more says
 * whether reading can go on), the size limit, Ctrl-C or a read error
 * (reading is over). */
int reader_line(struct reader *r, char **line);
/* After reader_line gave -1: 1 if the next lines can still be read. */
int reader_more(const struct reader *r);
/* The number of the line reader_line gave last (from 1). */
long reader_lineno(const struct reader *r);

/* For a file: 1 if it is empty or its last byte is a newline, 0 if not,
 * -1 after an error (the reading position is lost: read no more lines). */
int reader_ends_line(struct reader *r);
/* 1 if the file r reads is the file open on descriptor fd. */
int reader_is_file(const struct reader *r, int fd);

/* Close it and give s->loc back.  -1 if a read error was not yet
 * reported (it is, now), else 0. */
int reader_close(struct reader *r);

/* The whole of a file, checked line by line as above, in *text (each
 * line ends in '\n'; to free()) and *len its length: 1.  0 for a missing
 * file with READER_MAY_BE_ABSENT (nothing said), -1 after an error; *text
 * is NULL then. */
int reader_slurp(struct session *s, const char *path, int flags, char **text, size_t *len);

#endif
