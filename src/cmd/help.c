/* help.c - the help command: list topics, show one, search them. */
#include "help.h"

#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "cmd.h"
#include "handlers.h"
#include "strbuf.h"
#include "reader.h"

#include "paths.h" /* HP_PKGDATADIR, HP_SRCDIR, HP_BUILDDIR (Makefile.am) */

static int running_from_build_tree(void)
{
	char exe[PATH_MAX], *slash, *build;
	ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
	int same;

	if (n <= 0)
		return 0;
	exe[n] = '\0';
	if (!(slash = strrchr(exe, '/')))
		return 0;
	*slash = '\0';
	if (!(build = realpath(HP_BUILDDIR, NULL)))
		return 0;
	same = strcmp(exe, build) == 0;
	free(build);
	return same;
}

const char *help_dir(void)
{
	static char dir[PATH_MAX];
	const char *env = getenv("HARDPOINT_DATADIR");

	if (env && *env)
		snprintf(dir, sizeof dir, "%s/help", env);
	else if (running_from_build_tree())
		snprintf(dir, sizeof dir, "%s/help", HP_SRCDIR);
	else
		snprintf(dir, sizeof dir, "%s/help", HP_PKGDATADIR);
	return dir;
}

static int valid_topic(const char *name)
{
	if (!*name || strlen(name) > 64)
		return 0;
	for (const char *p = name; *p; p++)
		if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '-'))
			return 0;
	return 1;
}

/* The text of topic name in *text (to free()): 1; 0 when there is no
 * such topic; -1 after an error (a topic file that is not a regular
 * file, too long a line ...). */
static int topic_text(struct session *s, const char *name, char **text)
{
	char path[PATH_MAX];
	size_t len;

	*text = NULL;
	if (!valid_topic(name) || snprintf(path, sizeof path, "%s/%s.txt", help_dir(), name) >= (int)sizeof path)
		return 0;
	return reader_slurp(s, path, READER_MAY_BE_ABSENT | READER_PROGRAM_DATA, text, &len);
}

static int is_command_topic(const char *name)
{
	size_t n;
	const struct cmd *t = cmd_table(&n);
	for (size_t i = 0; i < n; i++)
		if (strcmp(t[i].name, name) == 0)
			return 1;
	return 0;
}

static int topic_names(char names[][72], int max)
{
	DIR *d = opendir(help_dir());
	struct dirent *e;
	int k = 0;

	if (!d)
		return 0;
	while ((e = readdir(d)) != NULL && k < max) {
		size_t len = strlen(e->d_name);
		if (len > 4 && len < 70 && strcmp(e->d_name + len - 4, ".txt") == 0) {
			memcpy(names[k], e->d_name, len - 4);
			names[k++][len - 4] = '\0';
		}
	}
	closedir(d);
	qsort(names, (size_t)k, sizeof names[0], (int (*)(const void *, const void *))strcmp);
	return k;
}

static int list_topics(struct session *s)
{
	size_t n;
	const struct cmd *t = cmd_table(&n);
	char names[128][72];
	int k = topic_names(names, 128), any = 0;

	session_out(s, "Commands (help COMMAND for one; abbreviate to any unique prefix):\n");
	for (size_t i = 0; i < n; i++)
		session_out(s, "  %-9s %s\n", t[i].name, t[i].summary);
	for (int i = 0; i < k; i++)
		if (!is_command_topic(names[i])) {
			session_out(s, any++ ? " %s" : "Other topics:\n  %s", names[i]);
		}
	if (any)
		session_out(s, "\n");
	if (k == 0)
		session_out(s, "(help topics not found in %s; set HARDPOINT_DATADIR)\n", help_dir());
	session_out(s, "help -k WORD searches every topic.\n");
	return 0;
}

/* text with each run of white space (line breaks too) as one space, in
 * out; at[i] is where out[i] came from in text. */
static void squeeze(const char *text, char *out, size_t *at)
{
	size_t n = 0;
	for (const char *p = text; *p; p++) {
		int sp = *p == ' ' || *p == '\t' || *p == '\n' || *p == '\r';
		if (sp && (n == 0 || out[n - 1] == ' '))
			continue;
		if (at)
			at[n] = (size_t)(p - text);
		out[n++] = sp ? ' ' : *p;
	}
	while (n > 0 && out[n - 1] == ' ')
		n--;
	out[n] = '\0';
}

/* The line of text where phrase starts (case and white space ignored, so
 * a phrase may wrap across lines), or NULL; *len its length. */
static const char *find_phrase(const char *text, const char *phrase, size_t *len)
{
	size_t n = strlen(text), *at = malloc((n + 1) * sizeof *at);
	char *flat = malloc(n + 1), *want = malloc(strlen(phrase) + 1), *hit;
	const char *line = NULL;

	if (at && flat && want) {
		squeeze(text, flat, at);
		squeeze(phrase, want, NULL);
		if (*want && (hit = strcasestr(flat, want)) != NULL) {
			line = text + at[hit - flat];
			while (line > text && line[-1] != '\n')
				line--;
			*len = strcspn(line, "\n");
		}
	}
	free(at);
	free(flat);
	free(want);
	return line;
}

static int search_topics(struct session *s, const char *word)
{
	char names[128][72];
	int k = topic_names(names, 128), hits = 0;

	if (k == 0)
		return session_err(s, "no help topics found in %s (set HARDPOINT_DATADIR to the directory "
		                   "that holds help/)", help_dir());
	for (int i = 0; i < k; i++) {
		char *text;
		const char *line;
		size_t len;
		if (topic_text(s, names[i], &text) < 0)
			return -1;
		if (text && (line = find_phrase(text, word, &len)) != NULL) {
			session_out(s, "%-14s %.*s\n", names[i], (int)len, line);
			hits++;
		}
		free(text);
	}
	if (!hits)
		session_out(s, "no topic mentions '%s'\n", word);
	return 0;
}

static int show_topic(struct session *s, const char *word)
{
	int amb;
	const struct cmd *c = cmd_find(word, &amb);
	const char *name = c ? c->name : word;
	char *text;
	int rc = topic_text(s, name, &text);

	if (rc < 0)
		return -1;
	if (rc == 0 && !c) {
		static char names[128][72];
		struct lookup l;
		char dym[80];
		int k = topic_names(names, 128);
		lookup_init(&l, word);
		for (int i = 0; i < k; i++)
			lookup_name(&l, names[i], i);
		return session_err(s, "no help topic '%.40s' (type 'help' for the list)%s", word,
		                   did_you_mean(&l, dym, sizeof dym));
	}
	if (rc == 0)
		session_out(s, "%s\n    %s\n", c->usage, c->summary);
	else
		session_out(s, "%s", text);
	free(text);
	return 0;
}

static const struct optdef help_opts[] = { { "-k", 1 }, { NULL, 0 } };

int cmd_help(struct session *s, int argc, char **argv)
{
	const char *cmd = s->cmd;
	struct optargs a;
	int rc;

	if (opts_parse(s, help_opts, argc - 1, argv + 1, &a) < 0)
		return -1;
	s->cmd = NULL;
	if (a.given[0] && a.npos == 0)
		rc = search_topics(s, a.val[0][0]);
	else if (a.given[0])
		rc = session_err(s, "help: usage: help -k WORD");
	else if (a.npos == 0)
		rc = list_topics(s);
	else
		rc = show_topic(s, a.pos[0]);
	s->cmd = cmd;
	return rc;
}
