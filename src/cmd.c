/* cmd.c - command lookup, tokenizing, arity checks and dispatch.
 *
 * The table itself is in cmd-table.c; the handlers are in the cmd-*.c
 * families.  A command that fails leaves the design exactly as it was. */
#include "cmd.h"
#include "sweep.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static size_t prefix_matches(const char *name, const struct cmd **hit)
{
	size_t n, k = 0, len = strlen(name);
	const struct cmd *t = cmd_table(&n);

	for (size_t i = 0; i < n; i++)
		if (strncasecmp(t[i].name, name, len) == 0) {
			*hit = &t[i];
			k++;
		}
	return k;
}

const struct cmd *cmd_find(const char *name, int *ambiguous)
{
	size_t n;
	const struct cmd *t = cmd_table(&n), *hit = NULL;

	*ambiguous = 0;
	if (!*name)
		return NULL;
	for (size_t i = 0; i < n; i++)
		if (strcasecmp(t[i].name, name) == 0)
			return &t[i];
	for (size_t i = 0; i < n; i++)
		if (t[i].alias && strcasecmp(t[i].alias, name) == 0)
			return &t[i];
	switch (prefix_matches(name, &hit)) {
	case 0: return NULL;
	case 1: return hit;
	default: *ambiguous = 1; return NULL;
	}
}

static size_t edit_distance(const char *a, const char *b)
{
	size_t la = strlen(a), lb = strlen(b), row[64];

	if (lb >= 63 || la >= 63)
		return 99;
	for (size_t j = 0; j <= lb; j++)
		row[j] = j;
	for (size_t i = 1; i <= la; i++) {
		size_t diag = row[0];
		row[0] = i;
		for (size_t j = 1; j <= lb; j++) {
			size_t up = row[j], cost = (a[i - 1] | 32) != (b[j - 1] | 32);
			size_t best = diag + cost;
			if (up + 1 < best) best = up + 1;
			if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
			row[j] = best;
			diag = up;
		}
	}
	return row[lb];
}

static int unknown_command(struct session *s, const char *name)
{
	size_t n, best = 99;
	const struct cmd *t = cmd_table(&n), *near = NULL;

	for (size_t i = 0; i < n; i++) {
		size_t d = edit_distance(name, t[i].name);
		if (d < best) { best = d; near = &t[i]; }
	}
	if (near && best <= 2 && best < strlen(name))
		return session_err(s, "unknown command '%s'; did you mean '%s'? (type 'help' for the list)",
		                   name, near->name);
	return session_err(s, "unknown command '%s' (type 'help' for the list)", name);
}

static int ambiguous_command(struct session *s, const char *name)
{
	size_t n, len = strlen(name);
	const struct cmd *t = cmd_table(&n);
	char list[512] = "";

	for (size_t i = 0; i < n; i++)
		if (strncasecmp(t[i].name, name, len) == 0 && strlen(list) + strlen(t[i].name) + 3 < sizeof list) {
			if (*list)
				strcat(list, ", ");
			strcat(list, t[i].name);
		}
	return session_err(s, "ambiguous command: %s, could be: %s", name, list);
}

static int run_found(struct session *s, const struct cmd *c, int argc, char **argv)
{
	struct design before;
	int rc;

	if (argc - 1 < c->min_args || (c->max_args >= 0 && argc - 1 > c->max_args))
		return session_err(s, "wrong number of arguments; usage: %s", c->usage);
	if ((c->flags & CMD_TTY) && !s->interactive)
		return session_err(s, "needs an interactive terminal");
	if (!(c->flags & CMD_CHANGES))
		return c->run(s, argc, argv);
	before = s->d;
	rc = c->run(s, argc, argv);
	if (rc != 0) {
		s->d = before;  /* a failed command leaves the design unchanged */
		session_touch(s);
	} else {
		session_commit(s, &before);
	}
	return rc;
}

int cmd_run_argv(struct session *s, int argc, char **argv)
{
	int amb, rc;
	const struct cmd *c;

	if (argc == 0)
		return 0;
	c = cmd_find(argv[0], &amb);
	if (!c)
		return amb ? ambiguous_command(s, argv[0]) : unknown_command(s, argv[0]);
	s->cmd = c->name;
	rc = run_found(s, c, argc, argv);
	s->cmd = NULL;
	return rc;
}

static const char *check_bytes(const char *line)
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

int cmd_run_line(struct session *s, const char *line)
{
	char buf[CMD_MAX_LINE + 2], *argv[CMD_MAX_ARGS];
	const char *why, *rest;
	size_t len = strlen(line);
	int argc;

	if (len > CMD_MAX_LINE)
		return session_err(s, "line longer than %d bytes", CMD_MAX_LINE);
	if ((why = check_bytes(line)) != NULL)
		return session_err(s, "%s", why);
	memcpy(buf, line, len + 1);
	for (char *p = buf; p; p = (char *)rest) {
		if ((argc = cmd_split(p, argv, CMD_MAX_ARGS, &rest, &why)) < 0)
			return session_err(s, "%s", why);
		if (cmd_run_argv(s, argc, argv) != 0)
			return -1;
		if (s->quit)
			break;
	}
	return 0;
}

int choice_find(const struct choice *c, const char *word)
{
	int hit = -1, k = 0;
	size_t len = strlen(word);

	for (const struct choice *p = c; p->name; p++)
		if (strcasecmp(p->name, word) == 0)
			return p->value;
	if (!len)
		return -1;
	for (const struct choice *p = c; p->name; p++)
		if (strncasecmp(p->name, word, len) == 0 && (k == 0 || p->value != hit)) {
			hit = p->value;
			k++;
		}
	return k == 1 ? hit : -1;
}

const char *choice_list(const struct choice *c)
{
	static char buf[512];
	buf[0] = '\0';
	for (const struct choice *p = c; p->name; p++) {
		if (strlen(buf) + strlen(p->name) + 2 >= sizeof buf)
			break;
		if (p != c)
			strcat(buf, "|");
		strcat(buf, p->name);
	}
	return buf;
}

int arg_number(struct session *s, const char *what, const char *text, double *out)
{
	char *end;
	double x;

	errno = 0;
	x = strtod(text, &end);
	if (end == text || *end != '\0')
		return session_err(s, "%s: expected a number, got '%.40s'", what, text);
	if (!isfinite(x) || errno == ERANGE || fabs(x) > 1e6)
		return session_err(s, "%s: '%.40s' is out of range (a finite number within +-1e6)", what, text);
	*out = x == 0 ? 0.0 : x; /* no negative zero */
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
	int v = choice_find(c, text);
	if (v < 0)
		return session_err(s, "%s: unknown '%.40s'; expected %s", what, text, choice_list(c));
	*out = v;
	return 0;
}

int arg_range(struct session *s, char **argv, size_t max, struct range *r)
{
	struct range v;

	if (arg_number(s, "FROM", argv[0], &v.from) || arg_number(s, "TO", argv[1], &v.to) ||
	    arg_number(s, "STEP", argv[2], &v.step))
		return -1;
	if (sweep_count(&v) == 0 || sweep_count(&v) > max)
		return session_err(s, "range %s %s %s: STEP must be > 0 and give at most %zu points",
		                   argv[0], argv[1], argv[2], max);
	*r = v;
	return 0;
}
