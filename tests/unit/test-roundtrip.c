/* test-roundtrip.c - every state the commands can reach saves into a file
 * that loads back to the same state.
 *
 * A property test: seeded random sequences of design-changing commands
 * (point, move, free, fix, set, type, preset, weight, desired, target,
 * constrain, undo, redo, point NAME none), many of them refused, then
 * save -> load -> save.  The file written by `save` must load without an
 * error, and saving the loaded design must give the same bytes.  Numbers
 * are drawn near the edges too: moves past the free bounds, points near
 * +-1e6, tiny numbers.  Also: a session's lowered limits, as the fuzzing
 * harness sets them, bound its loops (limits.loops) and tolerance studies
 * (limits.rows). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"
#include "engine.h"
#include "loop.h"
#include "param.h"
#include "preset.h"
#include "serial.h"
#include "script.h"
#include "session.h"
#include "strbuf.h"
#include "tap.h"

static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }
static char load_error[300];
static void keep_error(void *ctx, const char *text)
{
	(void)ctx;
	if (!*load_error)
		snprintf(load_error, sizeof load_error, "%s", text);
}

static unsigned long rng = 1;
static unsigned long next(void)
{
	rng = rng * 6364136223846793005UL + 1442695040888963407UL;
	return rng >> 33;
}
static long pick(long n) { return (long)(next() % (unsigned long)n); }

static double number(void)
{
	static const double edge[] = { 0, 1e6, -1e6, 999999.5, 1e-310, 150, -150, 0.1, 1e-6 };
	switch (pick(4)) {
	case 0: return edge[pick(sizeof edge / sizeof edge[0])];
	case 1: return (double)(pick(2001) - 1000);
	case 2: return (double)(pick(200001) - 100000) / 100.0;
	default: return (double)(pick(2000001) - 1000000);
	}
}

static const char *point(void) { return geom_point_name((int)pick(PT_COUNT)); }

static void random_command(char *buf, size_t size)
{
	size_t n = param_count();
	static const char axes[] = "xyz";

	switch (pick(16)) {
	case 0: snprintf(buf, size, "point %s %.17g %.17g %.17g", point(), number(), number(), number()); break;
	case 1: case 2: snprintf(buf, size, "move %s %.17g %.17g %.17g", point(), number(), number(), number()); break;
	case 3: snprintf(buf, size, "free %s %.17g", point(), number()); break;
	case 4: snprintf(buf, size, "free %s.%c %.17g %.17g", point(), axes[pick(3)], number(), number()); break;
	case 5: snprintf(buf, size, "fix %s.%c", point(), axes[pick(3)]); break;
	case 6: snprintf(buf, size, "set %s %.17g", param_get((size_t)pick((long)n))->name, number()); break;
	case 7: snprintf(buf, size, "type %s", pick(2) ? "wishbone" : "macpherson"); break;
	case 8: {
		size_t k;
		const struct preset *t = preset_table(&k);
		snprintf(buf, size, "preset %s", t[pick((long)k)].name);
		break;
	}
	case 9: snprintf(buf, size, "weight toe %.17g", number()); break;
	case 10: snprintf(buf, size, "desired camber gain %.17g", number() / 1000); break;
	case 11: snprintf(buf, size, "target %s", pick(2) ? "ackermann" : "parallel"); break;
	case 12: snprintf(buf, size, "constrain %s.%c < %.17g", point(), axes[pick(3)], number()); break;
	case 13: snprintf(buf, size, "%s", pick(2) ? "undo" : "redo"); break;
	case 14: snprintf(buf, size, "point %s none", point()); break;
	default: snprintf(buf, size, "set %s %.17g %.17g %.17g", param_get((size_t)pick((long)n))->name, number(), number(), number()); break;
	}
}

static void saved(const struct design *d, struct strbuf *b)
{
	sb_init(b);
	sb_add(b, "# hardpoint design\n");
	design_write(d, b);
}

/* One random session; 0 if its end state round-trips. */
static int one_sequence(int len, char *why, size_t size)
{
	struct session s, t;
	struct strbuf a, b;
	char cmd[512];
	int ok;

	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	s.keep_going = 1;
	s.depth++;
	script_run_text(&s, preset_find(PRESET_DEFAULT)->text, "preset");
	s.depth--;
	for (int i = 0; i < len; i++) {
		random_command(cmd, sizeof cmd);
		cmd_run_line(&s, cmd);
	}
	cmd_run_line(&s, "save roundtrip.hp");
	saved(&s.d, &a);
	session_init(&t);
	t.sink.out = quiet;
	t.sink.err = keep_error;
	*load_error = 0;
	ok = cmd_run_line(&t, "load roundtrip.hp") == 0;
	saved(&t.d, &b);
	if (!ok)
		snprintf(why, size, "the saved file does not load: %.*s", (int)strcspn(load_error, "\n"), load_error);
	else if (strcmp(sb_str(&a), sb_str(&b)) != 0)
		snprintf(why, size, "save -> load -> save differs (last command: %s)", cmd);
	ok = ok && strcmp(sb_str(&a), sb_str(&b)) == 0;
	sb_free(&a);
	sb_free(&b);
	session_free(&s);
	session_free(&t);
	return ok ? 0 : -1;
}

static size_t echoed;
static void count_lines(void *ctx, const char *text)
{
	(void)ctx;
	for (; *text; text++)
		echoed += *text == '\n';
}

/* limits.loops bounds the iterations of a run's loops in all (and of a
 * nest: the product), checked before each loop starts. */
static void test_loop_limit(void)
{
	struct session s;
	int rc;

	session_init(&s);
	s.sink.out = count_lines;
	s.sink.err = quiet;
	tap_ok(s.limits.loops == LOOP_MAX_TOTAL, "the default loop limit is LOOP_MAX_TOTAL (%d)", LOOP_MAX_TOTAL);
	/* every loop's iterations count: 3 of the outer loop, 12 of the inner */
	s.limits.loops = 15;
	echoed = 0;
	rc = cmd_run_line(&s, "for a = 1 3 1 { for b in x y z w { echo $a$b } }");
	tap_ok(rc == 0 && echoed == 12, "limits.loops 15: 3 + 3 x 4 iterations run (%zu lines)", echoed);
	s.limits.loops = 14;
	echoed = 0;
	rc = cmd_run_line(&s, "for a = 1 3 1 { for b in x y z w { echo $a$b } }");
	tap_ok(rc != 0 && echoed == 8, "limits.loops 14: the third inner loop is refused before it runs (%zu lines)",
	       echoed);
	s.limits.loops = 12;
	echoed = 0;
	rc = cmd_run_line(&s, "for a = 1 13 1 { echo $a }");
	tap_ok(rc != 0 && echoed == 0, "limits.loops 12: a loop of 13 is refused before it runs");
	echoed = 0;
	rc = cmd_run_line(&s, "for a = 1 2 1 { for b = 1 7 1 { echo $a$b } }");
	tap_ok(rc != 0 && echoed == 0, "limits.loops 12: 2 x 7 nested iterations are refused before the inner loop runs");
	session_free(&s);
	/* limits.rows bounds a tolerance study's samples (the campaign's timeout) */
	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	s.depth++;
	script_run_text(&s, preset_find(PRESET_DEFAULT)->text, "preset");
	s.depth--;
	s.limits.rows = 16;
	tap_ok(cmd_run_line(&s, "tolerance 17") != 0, "limits.rows 16: tolerance 17 is refused");
	tap_ok(cmd_run_line(&s, "tolerance 16") == 0, "limits.rows 16: tolerance 16 runs");
	session_free(&s);
}

int main(void)
{
	char dir[] = "/tmp/test-roundtrip.XXXXXX", why[600] = "";
	int bad = 0, first = -1;

	if (!mkdtemp(dir) || chdir(dir) != 0)
		return 1;
	for (int seed = 1; seed <= 400; seed++) {
		rng = (unsigned long)seed;
		if (one_sequence(5 + seed % 40, why, sizeof why) != 0 && bad++ == 0)
			first = seed;
	}
	tap_ok(bad == 0, "400 random command sequences: every saved state loads back to the same bytes%s%s",
	       bad ? "; first failure: seed " : "", bad ? why : "");
	if (bad)
		printf("# %d failed, first seed %d\n", bad, first);
	/* the two states of the issue */
	{
		struct session s;
		session_init(&s);
		s.sink.out = s.sink.err = quiet;
		cmd_run_line(&s, "preset family-step1; move A 0 0 150; save a.hp");
		tap_ok(cmd_run_line(&s, "load a.hp") == 0, "preset family-step1; move A 0 0 150: the saved file loads");
		cmd_run_line(&s, "point A 999999 687.25 191.5; free A.x; save b.hp");
		tap_ok(cmd_run_line(&s, "load b.hp") == 0, "point A 999999 ...; free A.x: the saved file loads (bounds within +-1e6)");
		session_free(&s);
	}
	test_loop_limit();
	unlink("roundtrip.hp");
	unlink("a.hp");
	unlink("b.hp");
	if (chdir("/") == 0)
		rmdir(dir);
	return tap_done();
}
