/* cmd-args.c - keyword options and usage messages for every command.
 *
 * tmux-style: a command describes its keyword options as a table (the
 * keyword and how many value words follow it), and opts_parse splits
 * its words into positional words and options; keywords are found with
 * the one lookup (lookup.h): exact name, alias, unique prefix.  Usage
 * messages quote the command table's usage, the one text of it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"

int arg_is_number(const char *t)
{
	char *end;
	strtod(t, &end);
	return end != t && *end == '\0';
}

int spelling_us(const char *w, char *buf, size_t size)
{
	static const char *const pairs[][2] = { { "ise", "ize" }, { "isation", "ization" }, { "tyre", "tire" },
	                                        { "centre", "center" }, { "colour", "color" } };
	for (size_t i = 0; i < sizeof pairs / sizeof pairs[0]; i++) {
		const char *at = strstr(w, pairs[i][0]);
		if (at && strlen(w) - strlen(pairs[i][0]) + strlen(pairs[i][1]) < size) {
			snprintf(buf, size, "%.*s%s%s", (int)(at - w), w, pairs[i][1], at + strlen(pairs[i][0]));
			return 1;
		}
	}
	return 0;
}

/* Which option word w is: its index, LOOKUP_NONE (a positional word) or
 * LOOKUP_AMBIGUOUS. */
static int which(const struct optdef *spec, const char *w, struct lookup *l)
{
	char us[64];
	int k;

	lookup_init(l, w);
	if (arg_is_number(w))
		return LOOKUP_NONE;
	for (int i = 0; spec[i].name; i++)
		lookup_name(l, spec[i].name, i);
	if ((k = lookup_result(l)) == LOOKUP_NONE && spelling_us(w, us, sizeof us))
		for (int i = 0; spec[i].name; i++)
			if (strcasecmp(us, spec[i].name) == 0)
				return i;
	return k;
}

int opts_parse(struct session *s, const struct optdef *spec, int argc, char **argv, struct optargs *o)
{
	memset(o, 0, sizeof *o);
	for (int i = 0; i < argc; i++) {
		struct lookup l;
		int k = which(spec, argv[i], &l);
		if (k == LOOKUP_AMBIGUOUS)
			return lookup_error(s, "option", k, &l, argv[i], NULL);
		if (k < 0) {
			o->pos[o->npos++] = argv[i];
			continue;
		}
		if (o->val[k])
			return session_err(s, "'%s' given twice", spec[k].name);
		if (i + spec[k].nvals >= argc)
			return session_err(s, "'%s' needs %d value%s", spec[k].name, spec[k].nvals,
			                   spec[k].nvals == 1 ? "" : "s");
		o->val[k] = argv + i + 1;
		o->given[k] = 1;
		i += spec[k].nvals;
	}
	return 0;
}

/* The alternative of the usage that starts with sub ("steer inner DEG
 * [left|right]" of "steer [table] ... | inner DEG [left|right]"), or the
 * whole usage. */
static void usage_of(const struct cmd *c, const char *sub, char *buf, size_t size)
{
	const char *u = c->usage, *p;
	size_t nl = strlen(c->name), ns = sub ? strlen(sub) : 0;

	snprintf(buf, size, "%s", u);
	for (p = u; sub && (p = strstr(p, "| ")) != NULL; p += 2)
		if (strncmp(p + 2, sub, ns) == 0 && (p[2 + ns] == ' ' || p[2 + ns] == '\0')) {
			const char *end = strstr(p + 2, " | ");
			int len = end ? (int)(end - (p + 2)) : (int)strlen(p + 2);
			snprintf(buf, size, "%.*s %.*s", (int)nl, c->name, len, p + 2);
			return;
		}
}

int cmd_usage_error(struct session *s, const char *what, const char *sub)
{
	int amb;
	const struct cmd *c = s->cmd ? cmd_find(s->cmd, &amb) : NULL;
	char usage[512];

	if (!c)
		return session_err(s, "%s", what);
	usage_of(c, sub, usage, sizeof usage);
	return session_err(s, "%s; usage: %s", what, usage);
}
