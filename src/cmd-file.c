/* cmd-file.c - presets and design files: preset, load, save, source, diff. */
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "handlers.h"
#include "preset.h"
#include "save.h"
#include "script.h"
#include "strbuf.h"

/* Replace the design by what a command file builds from the defaults. */
static int rebuild(struct session *s, int (*run)(struct session *, const char *, const char *),
                   const char *arg, const char *name)
{
	const char *cmd = s->cmd;
	int rc;

	design_init(&s->d);
	s->depth++;
	s->cmd = NULL;
	rc = run(s, arg, name);
	s->cmd = cmd;
	s->depth--;
	return rc;
}

static int run_text(struct session *s, const char *text, const char *name)
{
	return script_run_text(s, text, name);
}

static int run_file(struct session *s, const char *path, const char *name)
{
	(void)name;
	return script_run_file(s, path);
}

static void list_presets(struct session *s)
{
	size_t n;
	const struct preset *p = preset_table(&n);
	for (size_t i = 0; i < n; i++)
		session_out(s, "  %-18s %s\n", p[i].name, p[i].summary);
}

int cmd_preset(struct session *s, int argc, char **argv)
{
	const struct preset *p;
	char name[96];

	if (argc == 1) {
		list_presets(s);
		return 0;
	}
	if (!(p = preset_find(argv[1])))
		return session_err(s, "unknown preset '%.40s' (type 'preset' for the list)", argv[1]);
	snprintf(name, sizeof name, "preset %s", p->name);
	if (rebuild(s, run_text, p->text, name) != 0)
		return -1;
	session_set_base(s, NULL);
	free(s->file);
	s->file = NULL;
	return 0;
}

int cmd_load(struct session *s, int argc, char **argv)
{
	(void)argc;
	if (rebuild(s, run_file, argv[1], argv[1]) != 0)
		return -1;
	session_set_base(s, argv[1]);
	return 0;
}

int cmd_save(struct session *s, int argc, char **argv)
{
	const char *path = argc > 1 ? argv[1] : s->file, *why;
	struct strbuf b;
	int rc;

	if (!path)
		return session_err(s, "no file name: this design was not loaded from a file; usage: save FILE");
	sb_init(&b);
	sb_add(&b, "# hardpoint design\n");
	design_write(&s->d, &b);
	rc = save_atomic(path, sb_str(&b), b.n, &why);
	sb_free(&b);
	if (rc != 0)
		return session_err(s, "cannot write '%s': %s (the old file, if any, is unchanged)", path, why);
	session_set_base(s, path);
	if (s->interactive)
		session_out(s, "saved %s\n", path);
	return 0;
}

int cmd_source(struct session *s, int argc, char **argv)
{
	const char *cmd = s->cmd;
	int rc;

	(void)argc;
	s->cmd = NULL;
	rc = script_run_file(s, argv[1]);
	s->cmd = cmd;
	return rc;
}

/* The key of a saved line: its first two words ("set radius", "point A"). */
static size_t key_len(const char *line, size_t len)
{
	const char *sp = memchr(line, ' ', len);
	const char *sp2 = sp ? memchr(sp + 1, ' ', len - (size_t)(sp + 1 - line)) : NULL;
	return sp2 ? (size_t)(sp2 - line) : len;
}

/* The line of text equal to line[0..len), else the first with the same
 * key (several lines may share one: "weight toe 10", "weight toe grid"),
 * or NULL. */
static const char *find_key(const char *text, const char *line, size_t len, size_t *flen)
{
	size_t k = key_len(line, len);
	const char *hit = NULL;
	while (*text) {
		size_t l = strcspn(text, "\n");
		if (l == len && strncmp(text, line, len) == 0) {
			*flen = l;
			return text;
		}
		if (!hit && key_len(text, l) == k && strncmp(text, line, k) == 0) {
			hit = text;
			*flen = l;
		}
		text += l + (text[l] == '\n');
	}
	return hit;
}

/* Print what changes from saved form a to saved form b, keyed by setting. */
static int diff_lines(struct session *s, const char *a, const char *b, int show_changed)
{
	int ndiff = 0;
	for (const char *p = a; *p; ) {
		size_t l = strcspn(p, "\n"), ol;
		const char *o = find_key(b, p, l, &ol);
		if (!o || ol != l || strncmp(o, p, l) != 0) {
			ndiff++;
			session_out(s, "- %.*s\n", (int)l, p);
			if (o && show_changed)
				session_out(s, "+ %.*s\n", (int)ol, o);
		}
		p += l + (p[l] == '\n');
	}
	return ndiff;
}

static void diff_text(struct session *s, const char *a, const char *b)
{
	int n = diff_lines(s, a, b, 1);
	for (const char *p = b; *p; ) {
		size_t l = strcspn(p, "\n"), ol;
		if (!find_key(a, p, l, &ol)) {
			n++;
			session_out(s, "+ %.*s\n", (int)l, p);
		}
		p += l + (p[l] == '\n');
	}
	if (n == 0)
		session_out(s, "no differences\n");
}

int cmd_diff(struct session *s, int argc, char **argv)
{
	struct session other;
	struct strbuf x, y;
	int rc = 0;

	session_init(&other);
	other.sink = s->sink;
	other.loc = s->loc;
	if (argc > 1 && rebuild(&other, run_file, argv[1], argv[1]) != 0)
		rc = -1;
	if (rc == 0) {
		sb_init(&x);
		sb_init(&y);
		design_write(argc > 1 ? &other.d : &s->base, &x);
		design_write(&s->d, &y);
		diff_text(s, sb_str(&x), sb_str(&y));
		sb_free(&x);
		sb_free(&y);
	}
	session_free(&other);
	return rc;
}
