/* cmd.c - command lookup, tokenizing, arity checks and dispatch.
 *
 * The table itself is in cmd-table.c; the handlers are in the cmd-*.c
 * families.  A command that fails leaves the design exactly as it was. */
#include "cmd.h"
#include "cmd-check.h"
#include "number.h"
#include "preset.h"
#include "engine.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static int find(const char *name, struct lookup *l)
{
	size_t n;
	const struct cmd *t = cmd_table(&n);

	lookup_init(l, name);
	for (size_t i = 0; i < n; i++) {
		lookup_name(l, t[i].name, (int)i);
		lookup_alias(l, t[i].alias, (int)i);
	}
	return lookup_result(l);
}

const struct cmd *cmd_find(const char *name, int *ambiguous)
{
	size_t n;
	const struct cmd *t = cmd_table(&n);
	struct lookup l;
	int id = find(name, &l);

	*ambiguous = id == LOOKUP_AMBIGUOUS;
	return id >= 0 ? &t[id] : NULL;
}

static int unknown_command(struct session *s, const char *name)
{
	struct lookup l;
	char dym[80];

	find(name, &l);
	return session_err(s, "unknown command '%s'%s (type 'help' for the list)", name,
	                   did_you_mean(&l, dym, sizeof dym));
}

/* A design file is data (DESIGN.md): what it may not do, in one line that
 * points to help files rather than to the command's own help. */
static int refuse_in_design(struct session *s, const struct cmd *c)
{
	s->cmd = NULL;
	return session_err(s, "'%s' is not allowed in a design file: building a design writes "
	                   "no file, reads no other file and starts no program (see 'help files'; "
	                   "'source FILE' runs a file you trust)", c->name);
}

/* After a change: every coordinate stays a number a file can hold, and
 * the optimizer's free bounds hold the points (problem_fit). */
static int fit_change(struct session *s)
{
	static const char axis_name[3] = { 'x', 'y', 'z' };
	struct problem_widened w[3 * PT_COUNT];
	int pt, axis, n;

	if (geom_out_of_range(&s->d.g, ARG_NUMBER_MAX, &pt, &axis))
		return session_err(s, "%s.%c would be %.17g, outside +-1e6 (the range of numbers)",
		                   geom_point_name(pt), axis_name[axis], v3_get(s->d.g.pt[pt], axis));
	n = problem_fit(&s->d.prob, &s->d.g, w);
	for (int i = 0; i < n; i++)
		session_out(s, "note: the free bounds of %s.%c widen to [%g, %g] to hold %g\n",
		            geom_point_name(w[i].pt), axis_name[w[i].axis], w[i].lo, w[i].hi, w[i].v);
	return 0;
}

static int run_found(struct session *s, const struct cmd *c, int argc, char **argv)
{
	struct design before;
	int rc;

	if (s->design_file && !(c->flags & CMD_DATA))
		return refuse_in_design(s, c);
	if (argc - 1 < c->min_args || (c->max_args >= 0 && argc - 1 > c->max_args))
		return session_err(s, "wrong number of arguments; usage: %s", c->usage);
	if ((c->flags & CMD_TTY) && !s->interactive)
		return session_err(s, "needs an interactive terminal");
	if (!(c->flags & CMD_CHANGES))
		return c->run(s, argc, argv);
	before = s->d;
	rc = c->run(s, argc, argv);
	if (rc == 0)
		rc = fit_change(s);
	if (rc != 0) {
		s->d = before;  /* a failed command leaves the design unchanged */
		session_touch(s);
	} else {
		session_commit(s, &before);
		check_after_change(s, &before);
	}
	return rc;
}

int cmd_run_argv(struct session *s, int argc, char **argv)
{
	size_t n;
	const struct cmd *c = cmd_table(&n);
	struct lookup l;
	int rc, id;

	if (argc == 0)
		return 0;
	if ((id = find(argv[0], &l)) == LOOKUP_AMBIGUOUS)
		return session_err(s, "ambiguous command: %s, could be: %s", argv[0], l.could);
	if (id < 0)
		return unknown_command(s, argv[0]);
	c += id;
	s->cmd = c->name;
	rc = run_found(s, c, argc, argv);
	s->cmd = NULL;
	return rc;
}

const char *cmd_check_bytes(const char *line)
{
	static char why[64];
	for (const unsigned char *p = (const unsigned char *)line; *p; p++)
		if ((*p < 0x20 && *p != '\t' && *p != '\r' && *p != '\n') || *p == 0x7f) {
			snprintf(why, sizeof why, "non-text byte 0x%02x in the line", *p);
			return why;
		}
	return NULL;
}

static int quoted(char **pp, char **out, const char **why)
{
	char q = **pp, *p = *pp + 1, *w = *out;
	for (; *p && *p != q; p++) {
		if (q == '"' && *p == '\\' && (p[1] == '"' || p[1] == '\\'))
			p++;
		*w++ = *p;
	}
	if (*p != q) {
		*why = "unterminated quote";
		return -1;
	}
	*pp = p + 1;
	*out = w;
	return 0;
}

int cmd_split(char *buf, char **argv, int max, const char **rest, const char **why)
{
	char *p = buf;
	int argc = 0;

	*rest = NULL;
	for (;;) {
		char *w;
		while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
			p++;
		if (!*p || *p == '#')
			return argc;
		if (*p == ';') {
			*rest = p + 1;
			return argc;
		}
		if (argc == max) {
			*why = "too many words on the line";
			return -1;
		}
		w = argv[argc++] = p;
		while (*p && !strchr(" \t\r\n;#", *p)) {
			if (*p == '"' || *p == '\'') {
				if (quoted(&p, &w, why) < 0)
					return -1;
			} else {
				*w++ = *p++;
			}
		}
		if (*p == ';' || *p == '#') {
			char c = *p;
			*w = '\0';
			if (c == '#')
				return argc;
			*rest = p + 1;
			return argc;
		}
		if (*p)
			p++;
		*w = '\0';
	}
}

const char *choice_list(const struct choice *c)
{
	static char buf[512];
	choice_join(c, "|", NULL, buf, sizeof buf);
	return buf;
}

const char *did_you_mean(const struct lookup *l, char *buf, size_t size)
{
	const char *near = lookup_suggest(l);

	if (near)
		snprintf(buf, size, "; did you mean '%.40s'?", near);
	else if (size)
		buf[0] = '\0';
	return buf;
}

const char *did_you_mean_of(const char *word, const char *(*name)(int), int n, char *buf, size_t size)
{
	struct lookup l;

	lookup_init(&l, word);
	for (int i = 0; i < n; i++)
		lookup_name(&l, name(i), i);
	return did_you_mean(&l, buf, size);
}

const char *did_you_mean_metric(const char *word, char *buf, size_t size)
{
	struct lookup l;
	const char *a;
	int id;

	lookup_init(&l, word);
	for (int i = 0; i < MT_COUNT; i++)
		lookup_name(&l, metric_info(i)->name, i);
	for (int i = 0; (a = metric_alias(i, &id)) != NULL; i++)
		lookup_alias(&l, a, id);
	return did_you_mean(&l, buf, size);
}

static const char *preset_at(int i)
{
	size_t n;
	return preset_table(&n)[i].name;
}

int preset_unknown(struct session *s, const char *name)
{
	size_t n;
	char dym[80];

	preset_table(&n);
	return session_err(s, "unknown preset '%.40s' (type 'preset' for the list)%s", name,
	                   did_you_mean_of(name, preset_at, (int)n, dym, sizeof dym));
}

static const char *kind_at(int i)
{
	return kind_name((enum geom_kind)i);
}

int kind_unknown(struct session *s, const char *name)
{
	char dym[80];
	return session_err(s, "unknown type '%.40s'; expected %s%s", name, kind_list(),
	                   did_you_mean_of(name, kind_at, GEOM_NKINDS, dym, sizeof dym));
}

int lookup_error(struct session *s, const char *what, int rc, const struct lookup *l,
                 const char *text, const char *expected)
{
	char dym[80];

	if (rc == LOOKUP_AMBIGUOUS)
		return session_err(s, "ambiguous %s: %.40s, could be: %s", what, text, l->could);
	return session_err(s, "%s: unknown '%.40s'; expected %s%s", what, text, expected,
	                   did_you_mean(l, dym, sizeof dym));
}

int arg_number(struct session *s, const char *what, const char *text, double *out)
{
	double x = 0;

	switch (number_parse(text, &x)) {
	case NUMBER_SYNTAX:
		return session_err(s, "%s: expected a number, got '%.40s'", what, text);
	case NUMBER_HEX:
		return session_err(s, "%s: '%.40s' is hexadecimal; only decimal numbers are read",
		                   what, text);
	case NUMBER_INFINITE:
		return session_err(s, "%s: '%.40s' is out of range (a finite number within +-1e6)", what, text);
	case NUMBER_OK:
		break;
	}
	if (fabs(x) > ARG_NUMBER_MAX)
		return session_err(s, "%s: '%.40s' is out of range (a finite number within +-1e6)", what, text);
	*out = x;
	return 0;
}

int arg_count(struct session *s, const char *what, const char *text, long lo, long hi, long *out)
{
	char *end;
	long v;

	errno = 0;
	v = strtol(text, &end, 10);
	if (end == text || *end != '\0' || errno == ERANGE)
		return session_err(s, "%s: expected a whole number, got '%.40s'", what, text);
	if (v < lo || v > hi)
		return session_err(s, "%s: %ld is out of range (%ld to %ld)", what, v, lo, hi);
	*out = v;
	return 0;
}

int arg_choice(struct session *s, const char *what, const struct choice *c,
               const char *text, int *out)
{
	struct lookup l;
	int rc = choice_lookup(c, text, out, &l);
	return rc == 0 ? 0 : lookup_error(s, what, rc, &l, text, choice_list(c));
}

int arg_range(struct session *s, char **argv, size_t max, struct range *r)
{
	struct range v;

	if (max > s->limits.rows)
		max = s->limits.rows;
	if (arg_number(s, "FROM", argv[0], &v.from) || arg_number(s, "TO", argv[1], &v.to) ||
	    arg_number(s, "STEP", argv[2], &v.step))
		return -1;
	if (sweep_count(&v) == 0 || sweep_count(&v) > max)
		return session_err(s, "range %s %s %s: STEP must be > 0 and give at most %zu points",
		                   argv[0], argv[1], argv[2], max);
	*r = v;
	return 0;
}
