/* test-design-data.c - a design file is data: while a file builds a design
 * (load, compare FILE, diff FILE, plot ... with FILE), every command of
 * the table that is not marked CMD_DATA is refused with one line that
 * names the file and line, the build stops there even with -k, and the
 * design is left as it was; every CMD_DATA command is let through.
 *
 * The commands come from the table itself, so a new command is tested the
 * day it is added.  tests/design-data.sh tries the real attacks (files
 * written, programs started) through the program. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"
#include "preset.h"
#include "script.h"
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

static void reset(struct session *s)
{
	sb_free(&errs);
	sb_init(&errs);
	nerr = 0;
	s->sink = (struct sink){ .out = quiet, .err = keep };
}

static void write_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	if (!f || fputs(text, f) < 0 || fclose(f) != 0) {
		printf("Bail out! cannot write %s\n", path);
		exit(1);
	}
}

/* The entries that build a design from a file: %s is the file. */
static const char *const entries[] = {
	"load %s", "compare %s", "diff %s", "plot camber with %s", "plot geometry front with %s",
};

/* One refused command through one entry. */
static void check_refused(struct session *s, const char *name, const char *entry, int keep_going)
{
	char file[64], text[256], line[300], want[200];
	struct design before;

	snprintf(file, sizeof file, "evil-%d.hp", (int)getpid());
	/* the command, then a line that would change the design if it ran */
	snprintf(text, sizeof text, "point A 1 2 3\n%s\npoint B 4 5 6\n", name);
	write_file(file, text);
	snprintf(line, sizeof line, entry, file);
	reset(s);
	s->keep_going = keep_going;
	s->limits.no_spawn = 1; /* plot with FILE must fail on the file, not on gnuplot */
	before = s->d;
	int rc = cmd_run_line(s, line);
	snprintf(want, sizeof want, "%s:2: '%s' is not allowed in a design file", file, name);
	tap_ok(rc != 0 && nerr == 1 && strstr(sb_str(&errs), want) && design_equal(&s->d, &before),
	       "%s%s: '%s' in the file is refused in one line at %s:2, design unchanged%s%s",
	       keep_going ? "-k " : "", entry, name, file, nerr != 1 || !strstr(sb_str(&errs), want) ? ": " : "",
	       nerr != 1 || !strstr(sb_str(&errs), want) ? sb_str(&errs) : "");
	unlink(file);
}

/* A CMD_DATA command is let through: the file's error, if any, is not a refusal. */
static void check_allowed(struct session *s, const char *name)
{
	char file[64], text[256], line[300];

	snprintf(file, sizeof file, "data-%d.hp", (int)getpid());
	snprintf(text, sizeof text, "preset peugeot405\n%s\n", name);
	write_file(file, text);
	snprintf(line, sizeof line, "load %s", file);
	reset(s);
	s->keep_going = 0;
	(void)cmd_run_line(s, line);
	tap_ok(!strstr(sb_str(&errs), "not allowed in a design file"),
	       "load: '%s' in a design file is allowed (it is CMD_DATA)", name);
	unlink(file);
}

int main(void)
{
	struct session s;
	size_t n;
	const struct cmd *t = cmd_table(&n);
	const struct preset *p = preset_find("peugeot405");
	char dir[] = "/tmp/design-data.XXXXXX";

	if (!mkdtemp(dir) || chdir(dir) != 0) {
		printf("Bail out! no scratch directory\n");
		return 1;
	}
	sb_init(&errs);
	session_init(&s);
	reset(&s);
	if (!p || script_run_text(&s, p->text, "preset peugeot405") != 0) {
		printf("Bail out! preset peugeot405 does not load\n");
		return 1;
	}
	for (size_t i = 0; i < n; i++) {
		if (t[i].flags & CMD_DATA) {
			check_allowed(&s, t[i].name);
			continue;
		}
		for (size_t e = 0; e < sizeof entries / sizeof entries[0]; e++)
			for (int k = 0; k < 2; k++)
				check_refused(&s, t[i].name, entries[e], k);
	}
	/* source and -f keep full power: a refused command runs from source. */
	write_file("trusted.hp", "preset peugeot405\nsave out.hp\n");
	reset(&s);
	s.keep_going = 0;
	tap_ok(cmd_run_line(&s, "source trusted.hp") == 0 && access("out.hp", F_OK) == 0,
	       "source runs save: a file run as a program keeps every command");
	unlink("trusted.hp");
	unlink("out.hp");
	/* a design file loading another design file: the inner one is data too */
	write_file("inner.hp", "preset peugeot405\nsave stolen.hp\n");
	write_file("outer.hp", "load inner.hp\n");
	reset(&s);
	tap_ok(cmd_run_line(&s, "source outer.hp") != 0 && access("stolen.hp", F_OK) != 0 &&
	       strstr(sb_str(&errs), "inner.hp:2: 'save' is not allowed"),
	       "a design file that a sourced file loads is data: its save is refused at inner.hp:2");
	unlink("inner.hp");
	unlink("outer.hp");
	session_free(&s);
	sb_free(&errs);
	rmdir(dir);
	return tap_done();
}
