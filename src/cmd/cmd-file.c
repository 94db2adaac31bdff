/* cmd-file.c - presets and design files: preset, load, save, source, diff,
 * compare. */
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "cmd-topo.h"
#include "compare.h"
#include "design-name.h"
#include "handlers.h"
#include "preset.h"
#include "save.h"
#include "serial.h"
#include "script.h"
#include "strbuf.h"
#include "engine.h"

/* Replace the design by what a command file builds from the defaults. */
static int rebuild(struct session *s, int (*run)(struct session *, const char *, const char *),
                   const char *arg, const char *name)
{
	const char *cmd = s->cmd, *file = s->design_file;
	int rc;

	design_init(&s->d);
	s->depth++;
	s->cmd = NULL;
	s->design_file = file ? file : name;
	rc = run(s, arg, name);
	s->design_file = file;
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
		return preset_unknown(s, argv[1]);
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
	if (session_check_path(s, path) < 0)
		return -1;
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

/* The lines of a saved form, split in place (text is modified). */
struct lines { char **l; size_t n; };

static void split_lines(char *text, struct lines *ls)
{
	size_t cap = 1;
	for (const char *p = text; *p; p++)
		cap += *p == '\n';
	ls->l = xmalloc(cap * sizeof *ls->l);
	ls->n = 0;
	for (char *p = text; *p; ) {
		char *nl = strchr(p, '\n');
		ls->l[ls->n++] = p;
		if (!nl)
			break;
		*nl = '\0';
		p = nl + 1;
	}
}

static size_t word_count(const char *l)
{
	size_t k = 0;
	for (const char *p = l; *p; p++)
		k += *p != ' ' && (p == l || p[-1] == ' ');
	return k;
}

/* How many leading words two lines share. */
static size_t common_words(const char *a, const char *b)
{
	size_t k = 0;
	for (;;) {
		size_t la = strcspn(a, " "), lb = strcspn(b, " ");
		if (la == 0 || la != lb || strncmp(a, b, la) != 0)
			return k;
		k++;
		if (!a[la] || !b[lb])
			return k;
		a += la + 1;
		b += lb + 1;
	}
}

/* Two unequal lines set the same thing when they share their command and
 * what it names: two words ("set radius", "weight toe"), one for a line
 * of two words ("type wishbone").  Of several candidates the one sharing
 * most words wins, so "weight toe grid ..." pairs with the grid line, not
 * with "weight toe 10". */
static size_t pair_score(const char *a, const char *b)
{
	size_t need = word_count(a) < 3 || word_count(b) < 3 ? 1 : 2;
	size_t k = common_words(a, b);
	return k >= need ? k : 0;
}

/* NULL out the lines equal in both (each line matches once). */
static void drop_equal(struct lines *a, struct lines *b)
{
	for (size_t i = 0; i < a->n; i++)
		for (size_t j = 0; j < b->n; j++)
			if (b->l[j] && strcmp(a->l[i], b->l[j]) == 0) {
				a->l[i] = b->l[j] = NULL;
				break;
			}
}

/* Print what changes from saved form a to saved form b: each old line
 * with the new line that sets the same thing, then the lines b adds. */
static void diff_text(struct session *s, char *ta, char *tb)
{
	struct lines a, b;
	int n = 0;

	split_lines(ta, &a);
	split_lines(tb, &b);
	drop_equal(&a, &b);
	for (size_t i = 0; i < a.n; i++) {
		size_t best = 0, bj = 0;
		if (!a.l[i])
			continue;
		for (size_t j = 0; j < b.n; j++) {
			size_t sc = b.l[j] ? pair_score(a.l[i], b.l[j]) : 0;
			if (sc > best) { best = sc; bj = j; }
		}
		session_out(s, "- %s\n", a.l[i]);
		if (best) {
			session_out(s, "+ %s\n", b.l[bj]);
			b.l[bj] = NULL;
		}
		n++;
	}
	for (size_t j = 0; j < b.n; j++)
		if (b.l[j]) {
			session_out(s, "+ %s\n", b.l[j]);
			n++;
		}
	if (n == 0)
		session_out(s, "no differences\n");
	free(a.l);
	free(b.l);
}

/* Build the design named by argv[1..]: FILE, or "preset NAME", in other
 * (a fresh session writing through s's sink) from the defaults.  *label
 * names it for a report. */
static int other_design(struct session *s, int argc, char **argv, struct session *other,
                        const char **label)
{
	const struct preset *p;
	char name[96];

	session_init_child(other, s);
	*label = argv[1];
	if (argc == 2)
		return rebuild(other, run_file, argv[1], argv[1]);
	if (strcmp(argv[1], "preset") != 0)
		return session_err(s, "expected FILE or 'preset NAME', got '%.40s %.40s'", argv[1], argv[2]);
	if (!(p = preset_find(argv[2])))
		return preset_unknown(s, argv[2]);
	snprintf(name, sizeof name, "preset %s", p->name);
	*label = p->name;
	return rebuild(other, run_text, p->text, name);
}

int cmd_diff(struct session *s, int argc, char **argv)
{
	struct session other;
	struct strbuf x, y;
	const char *label;
	int rc = 0;

	if (argc > 1)
		rc = other_design(s, argc, argv, &other, &label);
	else
		session_init_child(&other, s);
	if (rc == 0) {
		sb_init(&x);
		sb_init(&y);
		design_write(argc > 1 ? &other.d : &s->base, &x);
		design_write(&s->d, &y);
		diff_text(s, x.p, y.p); /* never NULL: a saved form starts with "type" */
		sb_free(&x);
		sb_free(&y);
	}
	session_free(&other);
	return rc;
}

int cmd_compare(struct session *s, int argc, char **argv)
{
	struct session other;
	const char *label;
	char name[120];
	int rc;

	if (strcasecmp(argv[1], "topology") == 0)
		return compare_topology(s, argc - 1, argv + 1);
	rc = other_design(s, argc, argv, &other, &label);
	design_base_name(s, 1, name, sizeof name);
	if (rc == 0)
		rc = compare_report(s, &s->d, name, &other.d, label);
	session_free(&other);
	return rc;
}
