/* test-confine.c - the fuzzing harness's confinement (limits.local_files)
 * covers every command that reads or writes a file: each refuses a name
 * with a '/' (an absolute path, a subdirectory, ..) with one line, before
 * it touches the file, whatever the name points at.  Every command whose
 * first argument is a file (CMPL_FILE in the table) must be among those
 * tried, so a new one is tried the day it is added. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "session.h"
#include "strbuf.h"
#include "tap.h"

static struct strbuf errs;
static int nerr;
static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }
static void keep(void *ctx, const char *text)
{
	(void)ctx;
	sb_add(&errs, text);
	nerr++;
}

/* %s is the path; "sweep ...;" first where a table is needed. */
static const char *const lines[] = {
	"load %s", "source %s", "diff %s", "compare %s", "plot camber with %s", "import %s",
	"import points %s", "import %s format adams", "dynamics csv %s", "save %s",
	"sweep travel -10 10 10; export csv %s", "sweep travel -10 10 10; export csv %s append",
	"export points %s", "report %s.html",
};
static const char *const paths[] = { "/etc/passwd", "/dev/zero", "sub/x.hp", "../x.hp", "/tmp/hp-confine-x" };

static int tried(const char *name)
{
	for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++) {
		const char *l = strstr(lines[i], "; ") ? strstr(lines[i], "; ") + 2 : lines[i];
		if (strncmp(l, name, strlen(name)) == 0 && l[strlen(name)] == ' ')
			return 1;
	}
	return 0;
}

int main(void)
{
	size_t n;
	const struct cmd *t = cmd_table(&n);

	for (size_t i = 0; i < n; i++)
		if (t[i].complete == CMPL_FILE)
			tap_ok(tried(t[i].name), "'%s' takes a file: it is tried here", t[i].name);
	for (size_t i = 0; i < sizeof lines / sizeof lines[0]; i++)
		for (size_t j = 0; j < sizeof paths / sizeof paths[0]; j++) {
			struct session s;
			char line[200];
			int rc;
			session_init(&s);
			s.sink = (struct sink){ .out = quiet, .err = keep };
			s.limits.local_files = 1;
			s.limits.no_spawn = 1;
			cmd_run_line(&s, "preset peugeot405");
			sb_free(&errs);
			sb_init(&errs);
			nerr = 0;
			snprintf(line, sizeof line, lines[i], paths[j]);
			rc = cmd_run_line(&s, line);
			tap_ok(rc != 0 && nerr == 1 && strstr(sb_str(&errs), "only plain names in the current directory"),
			       "confined: '%s' is refused in one line%s%s", line, nerr == 1 ? "" : ": ",
			       nerr == 1 ? "" : sb_str(&errs));
			session_free(&s);
		}
	sb_free(&errs);
	return tap_done();
}
