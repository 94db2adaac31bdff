/* test-reader.c - the one checked reader (src/cmd/reader.h): regular
 * files only, and never a wait at the open; the size limit, for files and
 * for streams; whole lines up to READER_MAX_LINE bytes and a located
 * error past it, with the next line read whole; NUL bytes; CR LF and a
 * byte-order mark; Ctrl-C; the harness's confinement; s->loc while a file
 * is read. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "reader.h"
#include "session.h"
#include "strbuf.h"
#include "tap.h"

static struct strbuf errs;
static int nerr;
static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }
static void keep(void *ctx, const char *text)
{
	(void)ctx;
	sb_printf(&errs, "%.*s", (int)strcspn(text, "\n"), text);
	nerr++;
}

static void fresh(struct session *s)
{
	session_init(s);
	s->sink = (struct sink){ .out = quiet, .err = keep };
	sb_free(&errs);
	sb_init(&errs);
	nerr = 0;
}

static void write_file(const char *path, const char *text, size_t n)
{
	FILE *f = fopen(path, "wb");
	if (!f || fwrite(text, 1, n, f) != n || fclose(f) != 0) {
		printf("Bail out! cannot write %s\n", path);
		exit(1);
	}
}

static int said(const char *text)
{
	return nerr == 1 && strstr(sb_str(&errs), text) != NULL;
}

/* Every line of path joined by '|', into out; the reader's last result. */
static int lines_of(struct session *s, const char *path, char *out, size_t size)
{
	struct reader r;
	char *line;
	int got;

	out[0] = '\0';
	if (reader_open(&r, s, path, 0) < 0)
		return -2;
	while ((got = reader_line(&r, &line)) != 0) {
		if (got < 0 && !reader_more(&r))
			break;
		if (got > 0 && strlen(out) + strlen(line) + 2 < size) {
			strcat(out, line);
			strcat(out, "|");
		}
		if (got < 0)
			strcat(out, "ERR|");
	}
	reader_close(&r);
	return got;
}

static void test_lines(void)
{
	struct session s;
	char out[256];
	fresh(&s);
	static const char text[] = "\xef\xbb\xbf" "one\r\ntwo\n\n\xef\xbb\xbf" "three";

	write_file("r-lines.txt", text, sizeof text - 1);
	lines_of(&s, "r-lines.txt", out, sizeof out);
	tap_ok(strcmp(out, "one|two||\xef\xbb\xbfthree|") == 0 && nerr == 0,
	       "lines: the byte-order mark of line 1 dropped (not later ones), CR LF read as LF, "
	       "a last line without newline (got '%s')", out);
	session_free(&s);
}

static void test_long_lines(void)
{
	struct session s;
	char *text = malloc(3 * READER_MAX_LINE + 100);
	size_t n = 0;

	fresh(&s);
	/* a line of exactly the limit (ends "A"), one with CR LF past it by the CR
	 * only (ends "B"), one a byte over (ends "C"), then "tail" */
	memset(text, 'x', READER_MAX_LINE - 1);
	n = READER_MAX_LINE - 1;
	text[n++] = 'A';
	text[n++] = '\n';
	memset(text + n, 'y', READER_MAX_LINE - 1);
	n += READER_MAX_LINE - 1;
	memcpy(text + n, "B\r\n", 3);
	n += 3;
	memset(text + n, 'z', READER_MAX_LINE);
	n += READER_MAX_LINE;
	memcpy(text + n, "C\ntail\n", 7);
	n += 7;
	write_file("r-long.txt", text, n);
	struct reader r;
	char *line;
	int a = 0, b = 0, c, t;
	if (reader_open(&r, &s, "r-long.txt", 0) == 1) {
		a = reader_line(&r, &line) == 1 && strlen(line) == READER_MAX_LINE && line[READER_MAX_LINE - 1] == 'A';
		b = reader_line(&r, &line) == 1 && strlen(line) == READER_MAX_LINE && line[READER_MAX_LINE - 1] == 'B';
		c = reader_line(&r, &line);
		tap_ok(a && b, "a line of %d bytes is read whole, with LF or CR LF", READER_MAX_LINE);
		tap_ok(c == -1 && reader_more(&r) && said("r-long.txt:3: line longer than 4096 bytes"),
		       "a line of %d bytes is an error at FILE:LINE: %s", READER_MAX_LINE + 1, sb_str(&errs));
		t = reader_line(&r, &line);
		tap_ok(t == 1 && strcmp(line, "tail") == 0 && reader_lineno(&r) == 4,
		       "the long line is skipped whole: the next line is the one after it (%s)",
		       t == 1 ? line : "none");
		tap_ok(reader_line(&r, &line) == 0, "then the end of the file");
		reader_close(&r);
	} else {
		tap_ok(0, "r-long.txt opens");
	}
	free(text);
	session_free(&s);
}

static void test_nul(void)
{
	struct session s;
	char out[256];

	fresh(&s);
	write_file("r-nul.txt", "a\nb\0c\nd\n", 8);
	lines_of(&s, "r-nul.txt", out, sizeof out);
	tap_ok(strcmp(out, "a|ERR|d|") == 0 && said("r-nul.txt:2: non-text byte 0x00 in the line"),
	       "a NUL byte: an error at its line, which is skipped (got '%s')", out);
	session_free(&s);
}

/* A FIFO with no writer: a plain open() would wait for ever. */
static void on_alarm(int sig)
{
	(void)sig;
	static const char msg[] = "Bail out! the open of a FIFO waited\n";
	if (write(1, msg, sizeof msg - 1) < 0)
		_exit(2);
	_exit(1);
}

static void refused(const char *path, const char *why)
{
	struct session s;
	struct reader r;
	char want[200];
	int rc;

	fresh(&s);
	signal(SIGALRM, on_alarm);
	alarm(5);
	rc = reader_open(&r, &s, path, 0);
	alarm(0);
	snprintf(want, sizeof want, "cannot read '%s': %s", path, why);
	tap_ok(rc == -1 && said(want), "%s is refused at the open: %s", path, nerr ? sb_str(&errs) : "nothing said");
	session_free(&s);
}

static void test_not_regular(void)
{
	char *slurped;
	size_t len;
	struct session s;

	unlink("r-fifo");
	if (mkfifo("r-fifo", 0600) != 0) {
		printf("Bail out! mkfifo\n");
		exit(1);
	}
	refused("r-fifo", "not a regular file");
	refused("/dev/zero", "not a regular file");
	refused("/dev/null", "not a regular file");
	refused(".", "it is a directory");
	fresh(&s);
	tap_ok(reader_slurp(&s, "r-fifo", READER_MAY_BE_ABSENT, &slurped, &len) == -1 && !slurped &&
	       said("not a regular file"), "reader_slurp refuses a FIFO too");
	session_free(&s);
	unlink("r-fifo");
}

static void test_missing(void)
{
	struct session s;
	struct reader r;
	char *text;
	size_t len;

	fresh(&s);
	tap_ok(reader_open(&r, &s, "r-no-such", 0) == -1 && said("cannot open 'r-no-such': No such file"),
	       "a missing file: 'cannot open' and why");
	fresh(&s);
	tap_ok(reader_open(&r, &s, "r-no-such", READER_MAY_BE_ABSENT) == 0 && nerr == 0 &&
	       reader_slurp(&s, "r-no-such", READER_MAY_BE_ABSENT, &text, &len) == 0 && !text && nerr == 0,
	       "a missing file with READER_MAY_BE_ABSENT: 0 and nothing said");
	session_free(&s);
}

static void test_limits(void)
{
	struct session s;
	struct reader r;
	char big[300], *line;
	FILE *f;
	int got = 1, lines = 0;

	memset(big, 'a', sizeof big);
	for (size_t i = 9; i < sizeof big; i += 10)
		big[i] = '\n';
	write_file("r-big.txt", big, sizeof big);
	fresh(&s);
	s.limits.read_bytes = 100;
	tap_ok(reader_open(&r, &s, "r-big.txt", 0) == -1 && said("cannot read 'r-big.txt': larger than 100 bytes"),
	       "a file larger than the limit is refused at the open");
	fresh(&s);
	s.limits.read_bytes = 100;
	f = fmemopen(big, sizeof big, "r");
	reader_stream(&r, &s, f, "<stream>");
	while ((got = reader_line(&r, &line)) > 0)
		lines++;
	tap_ok(got == -1 && !reader_more(&r) && lines == 10 &&
	       said("<stream>:10: more than 100 bytes; stopped reading"),
	       "a stream stops at the limit, after its 10 lines of 10 bytes (%d lines): %s", lines, sb_str(&errs));
	reader_close(&r);
	fclose(f);
	session_free(&s);
}

static void test_interrupt(void)
{
	struct session s;
	struct reader r;
	char *line;

	write_file("r-int.txt", "a\nb\n", 4);
	fresh(&s);
	if (reader_open(&r, &s, "r-int.txt", 0) == 1) {
		int first = reader_line(&r, &line);
		s.interrupted = 1;
		tap_ok(first == 1 && reader_line(&r, &line) == -1 && !reader_more(&r) && said("interrupted") &&
		       reader_line(&r, &line) == 0, "Ctrl-C stops the reading between lines");
		reader_close(&r);
	}
	session_free(&s);
}

static void test_confined(void)
{
	struct session s;
	struct reader r;
	char *text;
	size_t len;

	fresh(&s);
	s.limits.local_files = 1;
	tap_ok(reader_open(&r, &s, "/etc/passwd", 0) == -1 && said("only plain names"),
	       "confined (the fuzzing harness): a path with '/' is refused");
	fresh(&s);
	s.limits.local_files = 1;
	tap_ok(reader_slurp(&s, "../r-int.txt", 0, &text, &len) == -1 && said("only plain names"),
	       "confined: reader_slurp too");
	fresh(&s);
	s.limits.local_files = 1;
	tap_ok(reader_slurp(&s, "./r-int.txt", READER_PROGRAM_DATA, &text, &len) == 1 &&
	       strcmp(text, "a\nb\n") == 0 && nerr == 0, "READER_PROGRAM_DATA (help topics): not confined");
	free(text);
	session_free(&s);
}

static void test_location(void)
{
	struct session s;
	struct script_loc outer = { "outer.hp", 7, NULL };
	struct reader r;
	char *line, *text;
	size_t len;

	write_file("r-loc.txt", "a\r\nb\r\n", 6);
	fresh(&s);
	s.loc = &outer;
	if (reader_open(&r, &s, "r-loc.txt", 0) == 1) {
		reader_line(&r, &line);
		reader_line(&r, &line);
		session_err(&s, "bad");
		tap_ok(said("r-loc.txt:2: bad [sourced from outer.hp:7]"),
		       "while the file is read, errors are at its line: %s", sb_str(&errs));
		reader_close(&r);
	}
	tap_ok(s.loc == &outer, "reader_close gives s->loc back");
	tap_ok(reader_slurp(&s, "r-loc.txt", 0, &text, &len) == 1 && strcmp(text, "a\nb\n") == 0 && len == 4 &&
	       s.loc == &outer, "reader_slurp: the lines with LF ends");
	free(text);
	session_free(&s);
}

int main(void)
{
	char dir[] = "/tmp/test-reader.XXXXXX";

	if (!mkdtemp(dir) || chdir(dir) != 0) {
		printf("Bail out! no scratch directory\n");
		return 1;
	}
	test_lines();
	test_long_lines();
	test_nul();
	test_not_regular();
	test_missing();
	test_limits();
	test_interrupt();
	test_confined();
	test_location();
	unlink("r-lines.txt");
	unlink("r-long.txt");
	unlink("r-nul.txt");
	unlink("r-big.txt");
	unlink("r-int.txt");
	unlink("r-loc.txt");
	if (chdir("/") != 0 || rmdir(dir) != 0)
		printf("# could not remove %s\n", dir);
	sb_free(&errs);
	return tap_done();
}
