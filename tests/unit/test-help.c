/* test-help.c - the help topics and the manual agree with the tables, and
 * the help examples run (links the command layer and the engine).
 *
 * For every row of the command table: help/NAME.txt exists, its first line
 * is the row's usage, `help NAME` prints it, and man/hardpoint.1 has a
 * `.B` entry with that usage in its COMMANDS section.  Every setting of
 * the settings table is in help/settings.txt (with its unit and range) and
 * in the manual's SETTINGS section; every characteristic, solve status and
 * preset is in its concept topic, and the limits of the command language
 * are those help/files.txt and hardpoint(5) state.  Every help file is a
 * command or a known concept topic, non-empty, plain ASCII and at most 79
 * columns wide (a command's usage line excepted).  Finally every example of every topic
 * (the lines indented by four spaces after a line "Examples:", up to the
 * next unindented line) runs through the command layer without an error:
 * one session per topic on the default preset, examples in order, in a
 * temporary directory; only quit's examples may quit, and the topics of
 * commands that need a terminal are skipped.  Reads the source tree from
 * $srcdir. */
#include <dirent.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "engine.h"
#include "cmd.h"
#include "param.h"
#include "preset.h"
#include "script.h"
#include "session.h"
#include "strbuf.h"
#include "tap.h"

/* The concept topics besides one per topology (the registry's names,
 * is_concept adds them). */
static const char *const concept_topics[] = {
	"conventions", "characteristics", "presets",
	"settings", "files", "statuses", "roll-centre", "roll-ride", "numbers", "arb", "spring", "packaging",
	"geometry", NULL,
};

static char srcdir[PATH_MAX];

/* ---- files and text ---- */

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "rb");
	struct strbuf b;
	char chunk[4096];
	size_t k;

	if (!f)
		return NULL;
	sb_init(&b);
	while ((k = fread(chunk, 1, sizeof chunk - 1, f)) > 0) {
		chunk[k] = '\0';
		if (strlen(chunk) != k) { /* a NUL byte: not a text file */
			fclose(f);
			sb_free(&b);
			return NULL;
		}
		sb_add(&b, chunk);
	}
	fclose(f);
	if (!b.p)
		sb_add(&b, "");
	return b.p;
}

static char *read_src(const char *dir, const char *name, const char *ext)
{
	char path[PATH_MAX + 200];
	snprintf(path, sizeof path, "%s/%s/%s%s", srcdir, dir, name, ext);
	return slurp(path);
}

/* Line i of text into buf (without the newline); 0 if there is none. */
static int line_at(const char *text, int i, char *buf, size_t size)
{
	const char *p = text;
	size_t n;

	for (; i > 0 && p; i--)
		p = (p = strchr(p, '\n')) ? p + 1 : NULL;
	if (!p || !*p)
		return 0;
	n = strcspn(p, "\n");
	if (n >= size)
		n = size - 1;
	memcpy(buf, p, n);
	buf[n] = '\0';
	return 1;
}

static int is_word_char(char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
	       c == '_' || c == '-';
}

/* word occurs in text as a whole word (not inside a longer name). */
static int has_word(const char *text, const char *word)
{
	size_t n = strlen(word);
	for (const char *p = text; (p = strstr(p, word)) != NULL; p++)
		if ((p == text || !is_word_char(p[-1])) && !is_word_char(p[n]))
			return 1;
	return 0;
}

/* roff text with "\-" turned into "-", so names can be searched. */
static void unescape_roff(char *t)
{
	char *w = t;
	for (const char *p = t; *p; p++) {
		if (p[0] == '\\' && p[1] == '-')
			p++;
		*w++ = *p;
	}
	*w = '\0';
}

/* The body of section ".SH NAME" (up to the next .SH), as a new string. */
static char *man_section(const char *man, const char *name)
{
	char head[80];
	const char *p, *end;
	size_t n;

	snprintf(head, sizeof head, "\n.SH %s\n", name);
	if (!(p = strstr(man, head)))
		return NULL;
	p += strlen(head);
	end = strstr(p, "\n.SH ");
	n = end ? (size_t)(end - p) + 1 : strlen(p);
	char *s = malloc(n + 1);
	memcpy(s, p, n);
	s[n] = '\0';
	return s;
}

/* The text of text from the end of mark up to the first stop after it,
 * with every run of white space made one space, as a new string; NULL if
 * mark is not there. */
static char *prose(const char *text, const char *mark, const char *stop)
{
	const char *p = text ? strstr(text, mark) : NULL, *end;
	char *s, *w;

	if (!p)
		return NULL;
	p += strlen(mark);
	end = strstr(p, stop);
	if (!end)
		end = p + strlen(p);
	s = w = malloc((size_t)(end - p) + 1);
	for (; p < end; p++)
		if (!strchr(" \t\n", *p))
			*w++ = *p;
		else if (w > s && w[-1] != ' ')
			*w++ = ' ';
	*w = '\0';
	return s;
}

/* ---- the command layer, with a sink that keeps what it is told ---- */

struct capture { struct strbuf out, err; int nerr; };

static void cap_out(void *ctx, const char *text) { sb_add(&((struct capture *)ctx)->out, text); }
/* A plausibility warning ("...warning: ...", `help check`) is not an error:
 * an example may show one. */
static void cap_err(void *ctx, const char *text)
{
	struct capture *c = ctx;
	c->nerr += strstr(text, "warning: ") == NULL;
	sb_add(&c->err, text);
}

static void capture_reset(struct capture *c)
{
	sb_free(&c->out);
	sb_free(&c->err);
	c->nerr = 0;
}

/* A session on the default preset, output going to c. */
static int session_start(struct session *s, struct capture *c)
{
	const struct preset *p = preset_find(PRESET_DEFAULT);
	int rc;

	session_init(s);
	sb_init(&c->out);
	sb_init(&c->err);
	c->nerr = 0;
	s->sink = (struct sink){ .out = cap_out, .err = cap_err, .ctx = c };
	s->depth++; /* as main.c: the start-up design is not an undo step */
	rc = !p ? -1 : script_run_text(s, p->text, "preset " PRESET_DEFAULT);
	s->depth--;
	s->base = s->d;
	return rc;
}

static void session_stop(struct session *s, struct capture *c)
{
	session_free(s);
	capture_reset(c);
}

/* ---- checks ---- */

static int is_command(const char *name)
{
	size_t n;
	const struct cmd *t = cmd_table(&n);
	for (size_t i = 0; i < n; i++)
		if (strcmp(t[i].name, name) == 0)
			return 1;
	return 0;
}

static int needs_terminal(const char *name)
{
	int amb;
	const struct cmd *c = is_command(name) ? cmd_find(name, &amb) : NULL;
	return c && (c->flags & CMD_TTY);
}

static int is_concept(const char *name)
{
	for (int i = 0; concept_topics[i]; i++)
		if (strcmp(concept_topics[i], name) == 0)
			return 1;
	for (int k = 0; k < GEOM_NKINDS; k++)
		if (strcmp(kind_name((enum geom_kind)k), name) == 0)
			return 1;
	return 0;
}

/* Where prose names the topologies, it names the registry's: a help topic
 * per kind, its name in the usage of `type` (in registry order) and in
 * the man page, and its title in the README's "What it is", the man
 * page's NAME line and the first paragraph of its DESCRIPTION.  (The
 * TUI's t key cycles the registry and names none; --help prints the
 * titles from the registry.) */
static void check_kinds(void)
{
	int amb;
	const struct cmd *c = cmd_find("type", &amb);
	char want[256] = "type [";
	char *man = read_src("man", "hardpoint", ".1");
	char *readme = read_src(".", "README", ".md");
	char *what = prose(readme, "\n## What it is\n\n", "\n\n");
	char *mname = prose(man, "\n.SH NAME\n", "\n.SH");
	char *mdesc = prose(man, "\n.SH DESCRIPTION\n", "\n.PP");

	for (int k = 0; k < GEOM_NKINDS; k++) {
		const char *name = kind_name((enum geom_kind)k);
		const char *title = kind_get((enum geom_kind)k)->title;
		char *text = read_src("help", name, ".txt");
		tap_ok(text != NULL, "topology %s has its help topic help/%s.txt", name, name);
		tap_ok(man && strstr(man, name), "the man page names topology %s", name);
		tap_ok(title && what && strstr(what, title),
		       "README.md's 'What it is' names topology %s as '%s'", name, title);
		tap_ok(title && mname && strstr(mname, title), "the man page's NAME names '%s'", title);
		tap_ok(title && mdesc && strstr(mdesc, title),
		       "the man page's DESCRIPTION names '%s' in its first paragraph", title);
		free(text);
		snprintf(want + strlen(want), sizeof want - strlen(want), "%s%s", k ? "|" : "", name);
	}
	tap_ok(c && strncmp(c->usage, want, strlen(want)) == 0 && c->usage[strlen(want)] == ' ',
	       "type's usage lists the registry's topologies: %s", c ? c->usage : "no type command");
	free(man);
	free(readme);
	free(what);
	free(mname);
	free(mdesc);
}

/* help NAME through the command layer prints the topic, usage first. */
static void check_help_prints(const struct cmd *c)
{
	struct session s;
	struct capture cap;
	char cmdline[128], first[512] = "";

	snprintf(cmdline, sizeof cmdline, "help %s", c->name);
	if (session_start(&s, &cap) == 0 && cmd_run_line(&s, cmdline) == 0)
		line_at(sb_str(&cap.out), 0, first, sizeof first);
	tap_ok(strcmp(first, c->usage) == 0, "'help %s' prints the topic (got '%s')", c->name, first);
	session_stop(&s, &cap);
}

static void check_command_topics(void)
{
	size_t n;
	const struct cmd *t = cmd_table(&n);

	for (size_t i = 0; i < n; i++) {
		char *text = read_src("help", t[i].name, ".txt"), first[512] = "";
		tap_ok(text != NULL, "help/%s.txt exists", t[i].name);
		if (text)
			line_at(text, 0, first, sizeof first);
		tap_ok(strcmp(first, t[i].usage) == 0, "help/%s.txt starts with the usage '%s' (got '%s')",
		       t[i].name, t[i].usage, first);
		if (text && t[i].alias)
			tap_ok(has_word(text, t[i].alias), "help/%s.txt mentions the alias '%s'",
			       t[i].name, t[i].alias);
		if (text)
			check_help_prints(&t[i]);
		free(text);
	}
}

/* ASCII, and no line but a command's usage wider than 79 columns. */
static void check_text_shape(const char *name, const char *text)
{
	int line = 1, col = 0, worst = 0, worst_line = 0, ascii = 1;

	for (const char *p = text; *p; p++) {
		if (*p == '\n') {
			line++;
			col = 0;
			continue;
		}
		if ((unsigned char)*p >= 0x80 || (*p < 0x20 && *p != '\t'))
			ascii = 0;
		col += *p == '\t' ? 8 - col % 8 : 1;
		if (col > worst && !(line == 1 && is_command(name))) {
			worst = col;
			worst_line = line;
		}
	}
	tap_ok(ascii, "help/%s.txt is plain ASCII text", name);
	tap_ok(worst <= 79, "help/%s.txt fits in 79 columns (widest: line %d, %d)", name,
	       worst_line, worst);
}

static void check_topic_files(void)
{
	char dir[PATH_MAX + 8];
	struct dirent *e;
	DIR *d;
	int count = 0;

	snprintf(dir, sizeof dir, "%s/help", srcdir);
	d = opendir(dir);
	tap_ok(d != NULL, "the help directory %s can be read", dir);
	while (d && (e = readdir(d)) != NULL) {
		size_t len = strlen(e->d_name);
		char name[256], *text;
		if (len <= 4 || len >= sizeof name || strcmp(e->d_name + len - 4, ".txt") != 0)
			continue;
		memcpy(name, e->d_name, len - 4);
		name[len - 4] = '\0';
		count++;
		tap_ok(is_command(name) || is_concept(name),
		       "help/%s.txt is a command or a known concept topic", name);
		text = read_src("help", name, ".txt");
		tap_ok(text && strspn(text, " \t\n") < strlen(text), "help/%s.txt is not empty", name);
		if (text)
			check_text_shape(name, text);
		free(text);
	}
	if (d)
		closedir(d);
	for (int i = 0; concept_topics[i]; i++) {
		char *text = read_src("help", concept_topics[i], ".txt");
		tap_ok(text != NULL, "concept topic help/%s.txt exists", concept_topics[i]);
		free(text);
	}
	tap_ok(count > 0, "found %d help topics", count);
}

/* The line of text that starts with "  NAME " (a table row), or NULL. */
static const char *table_row(const char *text, const char *name, char *buf, size_t size)
{
	for (int i = 0; line_at(text, i, buf, size); i++)
		if (strncmp(buf, "  ", 2) == 0 && strncmp(buf + 2, name, strlen(name)) == 0 &&
		    (buf[2 + strlen(name)] == ' ' || buf[2 + strlen(name)] == '\0'))
			return buf;
	return NULL;
}

/* The paragraph of the ".B NAME" entry of a man section (to the next .TP),
 * as a new string, or NULL. */
static char *man_entry(const char *section, const char *name)
{
	char head[128];
	const char *p, *end;
	size_t n;

	snprintf(head, sizeof head, ".B %s\n", name);
	for (p = section; (p = strstr(p, head)) != NULL; p++)
		if (p == section || p[-1] == '\n')
			break;
	if (!p)
		return NULL;
	end = strstr(p, "\n.TP");
	n = end ? (size_t)(end - p) : strlen(p);
	char *e = malloc(n + 1);
	memcpy(e, p, n);
	e[n] = '\0';
	return e;
}

static void check_settings(const char *man_settings)
{
	size_t n = param_count();
	char *text = read_src("help", "settings", ".txt");

	for (size_t i = 0; i < n; i++) {
		const struct param *p = param_get(i);
		char row[1024], range[80];
		const char *r = text ? table_row(text, p->name, row, sizeof row) : NULL;
		tap_ok(r != NULL, "help/settings.txt has a row for setting '%s'", p->name);
		if (r && *p->unit)
			tap_ok(has_word(r, p->unit), "help/settings.txt: '%s' is in %s", p->name,
			       p->unit);
		if (r && p->hi > p->lo) {
			snprintf(range, sizeof range, "%g to %g", p->lo, p->hi);
			tap_ok(strstr(r, range) != NULL, "help/settings.txt: '%s' ranges %s", p->name,
			       range);
		}
		char *entry = man_settings ? man_entry(man_settings, p->name) : NULL;
		tap_ok(entry != NULL, "man/hardpoint.1 SETTINGS has a '.B %s' entry", p->name);
		if (entry && p->hi > p->lo) {
			snprintf(range, sizeof range, "%g to %g", p->lo, p->hi);
			tap_ok(strstr(entry, range) != NULL, "man/hardpoint.1 SETTINGS: '%s' ranges %s",
			       p->name, range);
		}
		free(entry);
		for (const struct choice *c = p->words; r && c && c->name; c++)
			if (choice_name(p->words, c->value) == c->name)
				tap_ok(has_word(r, c->name), "help/settings.txt: '%s' can be %s", p->name,
				       c->name);
		for (size_t j = 0; j < i; j++)
			if (strcasecmp(param_get(j)->name, p->name) == 0)
				tap_ok(0, "setting '%s' is registered twice", p->name);
	}
	free(text);
}

/* Every characteristic (name and CSV column), status and preset is in its
 * concept topic, so the topics keep up with the tables. */
static void check_concepts(const char *man_presets)
{
	char *ch = read_src("help", "characteristics", ".txt");
	char *st = read_src("help", "statuses", ".txt");
	char *pr = read_src("help", "presets", ".txt");
	char *mt = read_src("help", "metrics", ".txt");
	size_t n;
	const struct preset *p = preset_table(&n);

	for (int i = 0; i < CH_COUNT; i++) {
		const struct charac_info *in = charac_info(i);
		tap_ok(ch && has_word(ch, in->name) && has_word(ch, in->column),
		       "help/characteristics.txt describes %s (%s)", in->name, in->column);
	}
	for (int i = 0; i < MT_COUNT; i++) {
		const struct metric_info *in = metric_info(i);
		tap_ok(mt && has_word(mt, in->name) && has_word(mt, in->column),
		       "help/metrics.txt describes %s (%s)", in->name, in->column);
	}
	for (int i = 0; i < SOLVE_NSTATUS; i++)
		tap_ok(st && has_word(st, solve_code((enum solve_status)i)),
		       "help/statuses.txt describes status '%s'", solve_code((enum solve_status)i));
	for (size_t i = 0; i < n; i++) {
		tap_ok(pr && has_word(pr, p[i].name), "help/presets.txt describes preset %s", p[i].name);
		tap_ok(man_presets && has_word(man_presets, p[i].name),
		       "man/hardpoint.1 PRESETS mentions %s", p[i].name);
	}
	free(ch);
	free(st);
	free(pr);
	free(mt);
}

/* help/compare.txt lists the characteristics of each part of `compare`,
 * as the table's CF_CMP_* flags make it (compare.c): one line each, the
 * names in table order. */
static void check_compare_rows(void)
{
	static const struct { unsigned flag; const char *part; } parts[] = {
		{ CF_CMP_DESIGN, "at design" },
		{ CF_CMP_TRAVEL, "over wheel travel" },
		{ CF_CMP_RACK, "over rack travel" },
	};
	char *text = read_src("help", "compare", ".txt");

	for (size_t i = 0; i < sizeof parts / sizeof parts[0]; i++) {
		int ids[CH_COUNT], n = charac_list(parts[i].flag, ids);
		char names[400] = "", want[512];
		for (int j = 0; j < n; j++)
			snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s",
			         j ? " " : "", charac_info(ids[j])->name);
		snprintf(want, sizeof want, "\n        %s\n", names);
		tap_ok(n > 0 && text && strstr(text, want), "help/compare.txt lists compare's rows %s: %s",
		       parts[i].part, names);
	}
	free(text);
}

/* The limits of the command language, as cmd.h and script.h set them, are
 * the ones help/files.txt and hardpoint(5) state. */
static void check_limits(const char *man5)
{
	char *files = read_src("help", "files", ".txt");
	char want[3][64];

	snprintf(want[0], sizeof want[0], "%d bytes", CMD_MAX_LINE);
	snprintf(want[1], sizeof want[1], "%d words", CMD_MAX_ARGS);
	snprintf(want[2], sizeof want[2], "%d deep", SCRIPT_MAX_DEPTH);
	for (int i = 0; i < 3; i++) {
		tap_ok(files && strstr(files, want[i]), "help/files.txt says '%s'", want[i]);
		tap_ok(man5 && strstr(man5, want[i]), "man/hardpoint.5 says '%s'", want[i]);
	}
	free(files);
}

/* The COMMANDS section has ".B USAGE" for every command. */
static void check_man_commands(const char *cmds)
{
	size_t n;
	const struct cmd *t = cmd_table(&n);

	for (size_t i = 0; i < n; i++) {
		char line[1024];
		int named = 0, exact = 0;
		size_t len = strlen(t[i].name);
		for (int k = 0; cmds && line_at(cmds, k, line, sizeof line); k++) {
			if (strncmp(line, ".B ", 3) != 0 || strncmp(line + 3, t[i].name, len) != 0 ||
			    (line[3 + len] != ' ' && line[3 + len] != '\0'))
				continue;
			named = 1;
			exact |= strcmp(line + 3, t[i].usage) == 0;
		}
		tap_ok(named, "man/hardpoint.1 COMMANDS has a '.B %s' entry", t[i].name);
		tap_ok(exact, "man/hardpoint.1 COMMANDS shows the usage '%s'", t[i].usage);
		if (t[i].alias)
			tap_ok(cmds && has_word(cmds, t[i].alias),
			       "man/hardpoint.1 COMMANDS mentions %s's alias '%s'", t[i].name, t[i].alias);
	}
}

static void check_manual(void)
{
	char *man = read_src("man", "hardpoint", ".1");
	char *cmds = NULL, *settings = NULL, *presets = NULL, *man5;

	tap_ok(man != NULL, "man/hardpoint.1 exists");
	if (man) {
		unescape_roff(man);
		cmds = man_section(man, "COMMANDS");
		settings = man_section(man, "SETTINGS");
		presets = man_section(man, "PRESETS");
	}
	tap_ok(cmds && settings && presets, "man/hardpoint.1 has COMMANDS, SETTINGS and PRESETS");
	check_man_commands(cmds);
	check_settings(settings);
	check_concepts(presets);
	man5 = read_src("man", "hardpoint", ".5");
	if (man5)
		unescape_roff(man5);
	check_limits(man5);
	free(man5);
	free(cmds);
	free(settings);
	free(presets);
	free(man);
}

/* ---- the examples ---- */

static int run_example(struct session *s, struct capture *cap, const char *topic,
                       const char *line)
{
	int rc, want_quit = strcmp(topic, "quit") == 0;

	cap->nerr = 0;
	sb_free(&cap->err);
	rc = cmd_run_line(s, line);
	tap_ok(rc == 0 && cap->nerr == 0, "help/%s.txt example runs: %s", topic, line);
	if (cap->nerr)
		printf("# error: %s", sb_str(&cap->err));
	tap_ok(s->quit == want_quit, "help/%s.txt example %s: %s", topic,
	       want_quit ? "quits" : "does not quit", line);
	s->quit = 0;
	return rc;
}

/* Run the examples of one topic in one session, in order; returns how many. */
static int run_examples(const char *topic, const char *text)
{
	struct session s;
	struct capture cap;
	char line[CMD_MAX_LINE + 8];
	int in = 0, count = 0;

	if (session_start(&s, &cap) != 0) {
		tap_ok(0, "help/%s.txt: the default preset loads (%s)", topic, sb_str(&cap.err));
		session_stop(&s, &cap);
		return 0;
	}
	for (int i = 0; line_at(text, i, line, sizeof line); i++) {
		if (strcmp(line, "Examples:") == 0)
			in = 1;
		else if (in && strncmp(line, "    ", 4) == 0) {
			run_example(&s, &cap, topic, line + 4);
			count++;
		} else if (in && *line && line[0] != ' ')
			in = 0; /* the next section */
	}
	session_stop(&s, &cap);
	return count;
}

/* The examples write plain files only: remove them and the directory. */
static int remove_flat_dir(const char *dir)
{
	DIR *d = opendir(dir);
	struct dirent *e;
	char path[PATH_MAX + 300];

	while (d && (e = readdir(d)) != NULL) {
		if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
			continue;
		snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
		unlink(path);
	}
	if (d)
		closedir(d);
	return rmdir(dir);
}

static void check_examples(void)
{
	char dir[PATH_MAX + 8], tmpl[PATH_MAX], *tmp, here[PATH_MAX];
	const char *base = getenv("TMPDIR");
	struct dirent *e;
	DIR *d;

	snprintf(dir, sizeof dir, "%s/help", srcdir);
	snprintf(tmpl, sizeof tmpl, "%s/test-help.XXXXXX", base && *base ? base : "/tmp");
	tmp = mkdtemp(tmpl);
	tap_ok(tmp && getcwd(here, sizeof here) && chdir(tmp) == 0,
	       "examples run in a temporary directory");
	if (!tmp)
		return;
	d = opendir(dir);
	while (d && (e = readdir(d)) != NULL) {
		size_t len = strlen(e->d_name);
		char name[256], *text;
		int k;
		if (len <= 4 || len >= sizeof name || strcmp(e->d_name + len - 4, ".txt") != 0)
			continue;
		memcpy(name, e->d_name, len - 4);
		name[len - 4] = '\0';
		if (!(text = read_src("help", name, ".txt")))
			continue;
		if (needs_terminal(name)) { /* cannot run here: no terminal */
			printf("ok %d - # SKIP help/%s.txt examples need a terminal\n", ++tap_n, name);
			free(text);
			continue;
		}
		k = run_examples(name, text);
		if (is_command(name))
			tap_ok(k >= 1, "help/%s.txt has examples (%d)", name, k);
		free(text);
	}
	if (d)
		closedir(d);
	if (chdir(here) != 0 || remove_flat_dir(tmp) != 0)
		printf("# could not remove %s\n", tmp);
}

/* The commands refused in a design file, as hardpoint(5) lists them after
 * its '.\\" refused:' comment and help files in its sentence, are the
 * table's commands without CMD_DATA. */
static void check_design_data(void)
{
	char *man = read_src("man", "hardpoint", ".5"), *files = read_src("help", "files", ".txt");
	const char *m = man ? strstr(man, "refused: the commands without CMD_DATA") : NULL;
	const char *h = files ? strstr(files, "starts no program: ") : NULL;
	size_t n, listed = 0;
	const struct cmd *t = cmd_table(&n);

	tap_ok(m && h, "hardpoint(5) and help files list the commands refused in a design file");
	for (size_t i = 0; m && h && i < n; i++) {
		char roff[64];
		const char *hend = strstr(h, " are refused");
		size_t hlen = hend ? (size_t)(hend - h) : 0;
		char *hs = strndup(h, hlen);
		int refused = !(t[i].flags & CMD_DATA);
		snprintf(roff, sizeof roff, "\n.BR %s ", t[i].name);
		const char *at = strstr(m, roff), *end = strstr(m, "\n.B hardpoint");
		int in_man = at && end && at < end;
		tap_ok(in_man == refused && has_word(hs, t[i].name) == refused,
		       "'%s' is %s in a design file, and hardpoint(5) and help files say so", t[i].name,
		       refused ? "refused" : "allowed");
		listed += (size_t)refused;
		free(hs);
	}
	tap_ok(listed > 0, "some commands are refused in a design file (%zu)", listed);
	free(man);
	free(files);
}

int main(void)
{
	const char *env = getenv("srcdir");

	(void)tap_near; /* tap.h's numeric check: nothing numeric here */
	if (!realpath(env && *env ? env : ".", srcdir)) {
		printf("Bail out! srcdir %s not found\n", env ? env : ".");
		return 1;
	}
	/* help examples read the topics from this tree, wherever we run. */
	if (!getenv("HARDPOINT_DATADIR"))
		setenv("HARDPOINT_DATADIR", srcdir, 1);
	check_command_topics();
	check_topic_files();
	check_manual();
	check_kinds();
	check_compare_rows();
	check_design_data();
	check_examples();
	return tap_done();
}
