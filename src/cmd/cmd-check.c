/* cmd-check.c - the check command and the warnings after a change.
 *
 * The checks are the engine's (sanity.c: a table, no printing); this
 * prints them, one line each, naming the check and its points. */
#include <stdio.h>

#include "cmd-check.h"
#include "handlers.h"
#include "engine.h"

/* "A, C0" of a point mask. */
static void point_list(unsigned mask, char *buf, size_t size)
{
	size_t n = 0;

	buf[0] = '\0';
	for (int i = 0; i < PT_COUNT && n < size; i++)
		if (mask & (1u << i))
			n += (size_t)snprintf(buf + n, size - n, "%s%s", n ? ", " : "", geom_point_name(i));
}

int cmd_check(struct session *s, int argc, char **argv)
{
	struct sanity_warning w[SANITY_MAX];
	size_t n = sanity_run(&s->d.g, w);
	const char *why = kind_check(&s->d.g);

	(void)argc;
	(void)argv;
	if (why)
		return session_err(s, "the design is not complete: %s", why);
	if (n == 0) {
		session_out(s, "no plausibility warnings (%d checks; 'help check' lists them)\n", SAN_COUNT);
		return 0;
	}
	session_out(s, "%zu plausibility warning%s (of %d checks; 'help check'):\n", n,
	            n == 1 ? "" : "s", SAN_COUNT);
	for (size_t i = 0; i < n; i++) {
		char pts[64];
		point_list(w[i].points, pts, sizeof pts);
		session_out(s, "  %-13s [%s] %s\n", sanity_info((int)w[i].id)->name, pts, w[i].text);
	}
	return 0;
}

void check_after_change(struct session *s, const struct design *before)
{
	struct sanity_warning was[SANITY_MAX], now[SANITY_MAX];
	size_t n;
	unsigned old;

	if (s->depth > 0)
		return;
	n = sanity_run(&s->d.g, now);
	if (n == 0)
		return;
	old = sanity_mask(was, sanity_run(&before->g, was));
	for (size_t i = 0; i < n; i++)
		if (!(old & (1u << now[i].id)))
			session_warn(s, "%s (check %s)", now[i].text, sanity_info((int)now[i].id)->name);
}
