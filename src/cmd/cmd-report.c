/* cmd-report.c - report FILE: one document with everything a design
 * review needs, as PDF (gnuplot's cairo terminal, one page per section
 * part) or HTML with SVG figures, by the file's extension.
 *
 * The document is made from the section table below: each row has a
 * title, the commands whose output is its text (run on the live design,
 * their output captured), and the plot commands whose figures follow.  A
 * row that names a command in .needs appears only where that command
 * exists, so a later feature (loads, clearances) adds its section as one
 * row.  Nothing here computes: the commands and plot_build do. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "cmd.h"
#include "handlers.h"
#include "plot.h"
#include "plot-build.h"
#include "plot-send.h"
#include "save.h"
#include "strbuf.h"

#define MAX_ITEMS 8

struct section {
	const char *title;
	const char *needs;              /* a command the section needs, or NULL */
	const char *text[MAX_ITEMS];    /* commands whose output is the text */
	const char *plots[MAX_ITEMS];   /* plot commands: one figure each */
};

/* The sections, in the document's order.  Bump steer's rack positions are
 * the rack setting's ends and halves (%R and %H). */
static const struct section sections[] = {
	{ "Design", NULL, { "type", "show points", "show params" }, { NULL } },
	{ "Statics at design", NULL, { "show statics" }, { NULL } },
	{ "Curves over wheel travel", NULL, { "metrics" },
	  { "plot camber", "plot toe", "plot track", "plot caster,kpi", "plot scrub,trail",
	    "plot rc_height" } },
	{ "Bump steer at several rack positions", NULL, { NULL },
	  { "plot toe at rack -%R,-%H,0,%H,%R relative" } },
	{ "Steering to full lock", NULL, { "steer lock" }, { "plot steering", "plot error" } },
	{ "Roll camber and roll steer", NULL, { "metrics roll-camber roll-steer" },
	  { "plot camber vs roll", "plot toe vs roll" } },
	{ "Plausibility warnings", NULL, { "check" }, { NULL } },
	{ "Loads", "loads", { "loads" }, { NULL } },
	{ "Clearances", "clearance", { "clearance" }, { NULL } },
};
#define NSECTIONS (sizeof sections / sizeof sections[0])

/* --- running the commands ---------------------------------------------------------- */

struct capture { struct strbuf *b; };

static void cap_text(void *ctx, const char *text)
{
	sb_add(((struct capture *)ctx)->b, text);
}

/* Run line on s with its output (and errors) into b. */
static void run_captured(struct session *s, const char *line, struct strbuf *b)
{
	struct sink saved = s->sink;
	struct capture c = { b };
	int inter = s->interactive;

	s->sink.out = s->sink.err = s->sink.data = cap_text;
	s->sink.progress = NULL;
	s->sink.confirm = NULL;
	s->sink.ctx = &c;
	s->interactive = 0;
	cmd_run_line(s, line);
	s->sink = saved;
	s->interactive = inter;
}

static int section_present(const struct section *sec)
{
	int amb;
	return !sec->needs || cmd_find(sec->needs, &amb) != NULL;
}

/* The plot line with %R and %H filled from the rack setting. */
static void plot_words(const struct session *s, const char *tmpl, char *out, size_t n)
{
	double r = s->d.rack.to > -s->d.rack.from ? s->d.rack.to : -s->d.rack.from;
	struct strbuf b;

	sb_init(&b);
	for (const char *p = tmpl; *p; p++) {
		if (p[0] == '%' && (p[1] == 'R' || p[1] == 'H')) {
			sb_num(&b, p[1] == 'R' ? r : r / 2);
			p++;
		} else {
			char c[2] = { *p, 0 };
			sb_add(&b, c);
		}
	}
	snprintf(out, n, "%s", sb_str(&b));
	sb_free(&b);
}

/* The figure of one plot line; 0, or -1 after an error. */
static int figure_of(struct session *s, const char *tmpl, struct figure *f)
{
	char line[CMD_MAX_LINE], *argv[CMD_MAX_ARGS];
	const char *rest, *why;
	int argc;

	plot_words(s, tmpl, line, sizeof line);
	if ((argc = cmd_split(line, argv, CMD_MAX_ARGS, &rest, &why)) < 0)
		return session_err(s, "report: %s", why);
	return plot_build(s, argc, argv, f);
}

/* --- HTML --------------------------------------------------------------------------- */

static void html_escaped(struct strbuf *b, const char *t)
{
	for (; *t; t++) {
		char c[2] = { *t, 0 };
		sb_add(b, *t == '<' ? "&lt;" : *t == '>' ? "&gt;" : *t == '&' ? "&amp;" : c);
	}
}

/* Append svg with its ids made the page's own: gnuplot names them alike
 * in every picture (gnuplot_canvas, gpPt1 ...), and ids must be unique
 * in a page.  Each id and reference gets the prefix fN_. */
static void svg_own_ids(struct strbuf *b, const char *svg, int n)
{
	static const char *const starts[] = {
		"'gnuplot_", "\"gnuplot_", "'gp", "\"gp", "#gnuplot_", "#gp", "'textbox", "\"textbox",
		"#textbox", "'greybox", "\"greybox", "#greybox",
	};
	char c[2] = { 0, 0 };

	for (const char *p = svg; *p; ) {
		size_t k = 0;
		for (; k < sizeof starts / sizeof starts[0]; k++)
			if (strncmp(p, starts[k], strlen(starts[k])) == 0)
				break;
		if (k < sizeof starts / sizeof starts[0]) {
			c[0] = *p++;
			sb_add(b, c);
			sb_printf(b, "f%d_", n);
			continue;
		}
		c[0] = *p++;
		sb_add(b, c);
	}
}

/* The figure as SVG from gnuplot's standard output, inline. */
static int html_figure(struct session *s, const struct figure *f, struct strbuf *b, int n)
{
	struct plot_term t = { .kind = PLOT_SVG, .w = 900, .h = 560 };
	struct strbuf script, out, why;
	const char *bad, *svg;
	int rc = 0;

	sb_init(&script);
	sb_init(&out);
	sb_init(&why);
	if (figure_script(f, &t, &script, &bad) < 0)
		rc = session_err(s, "report: %s", bad);
	else if (s->limits.no_spawn)
		rc = session_err(s, "plots are off in this session (no gnuplot is started)");
	else if (plot_exec(&plot_session_state(s)->proc, sb_str(&script), &out, &why) < 0)
		rc = session_err(s, "report: %s", sb_str(&why));
	else if (!(svg = strstr(sb_str(&out), "<svg")))
		rc = session_err(s, "report: gnuplot wrote no SVG for '%s'", f->title);
	else {
		sb_add(b, "<figure>\n");
		svg_own_ids(b, svg, n);
		sb_add(b, "</figure>\n");
	}
	sb_free(&script);
	sb_free(&out);
	sb_free(&why);
	return rc;
}

static int html_section(struct session *s, const struct section *sec, struct strbuf *b, int *figs)
{
	sb_add(b, "<h2>");
	html_escaped(b, sec->title);
	sb_add(b, "</h2>\n");
	for (int i = 0; i < MAX_ITEMS && sec->text[i]; i++) {
		struct strbuf t;
		sb_init(&t);
		run_captured(s, sec->text[i], &t);
		sb_add(b, "<pre>");
		html_escaped(b, sb_str(&t));
		sb_add(b, "</pre>\n");
		sb_free(&t);
	}
	for (int i = 0; i < MAX_ITEMS && sec->plots[i]; i++) {
		struct figure f;
		int rc = figure_of(s, sec->plots[i], &f);
		if (rc == 0)
			rc = html_figure(s, &f, b, *figs + 1);
		figure_free(&f);
		if (rc < 0)
			return -1;
		++*figs;
	}
	return 0;
}

static int report_html(struct session *s, const char *path, int *figs)
{
	struct strbuf b;
	const char *why;
	int rc = 0;

	sb_init(&b);
	sb_add(&b, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
	           "<title>hardpoint design report</title>\n<style>body { font-family: sans-serif; "
	           "max-width: 60em; margin: auto } pre { font-size: 0.8em; overflow-x: auto } "
	           "figure { margin: 1em 0 }</style>\n</head>\n<body>\n<h1>hardpoint design report</h1>\n");
	for (size_t i = 0; rc == 0 && i < NSECTIONS; i++)
		if (section_present(&sections[i]))
			rc = html_section(s, &sections[i], &b, figs);
	sb_add(&b, "</body>\n</html>\n");
	if (rc == 0 && save_atomic(path, sb_str(&b), b.n, &why) != 0)
		rc = session_err(s, "cannot write '%s': %s", path, why);
	sb_free(&b);
	return rc;
}

/* --- PDF ---------------------------------------------------------------------------- */

#define PAGE_LINES 44 /* text lines on an A4 landscape page at 8 points */

/* Send a script to the session's gnuplot; 0 or -1 after the error. */
static int send(struct session *s, const char *script)
{
	struct strbuf out, why;
	int rc = 0;

	if (s->limits.no_spawn)
		return session_err(s, "plots are off in this session (no gnuplot is started)");
	sb_init(&out);
	sb_init(&why);
	if (plot_exec(&plot_session_state(s)->proc, script, &out, &why) < 0)
		rc = session_err(s, "report: %s", sb_str(&why));
	sb_free(&out);
	sb_free(&why);
	return rc;
}

/* Text as pages of labels in a monospaced font, the title on the first. */
static int pdf_text(struct session *s, const char *title, const char *text)
{
	const char *p = text;
	int page = 0;

	do {
		struct strbuf b;
		int n = 0, rc;
		sb_init(&b);
		sb_add(&b, "reset\nunset border\nunset tics\nunset key\nset xrange [0:1]\nset yrange [0:1]\n"
		           "set label 1 ");
		plot_quote(&b, title);
		sb_printf(&b, "%s at screen 0.04, 0.96 left font 'Sans,14'\n", page ? " . ' (continued)'" : "");
		while (*p && n < PAGE_LINES) {
			size_t len = strcspn(p, "\n");
			char line[256];
			snprintf(line, sizeof line, "%.*s", (int)(len < 255 ? len : 255), p);
			sb_printf(&b, "set label %d ", n + 2);
			plot_quote(&b, *line ? line : " ");
			sb_printf(&b, " at screen 0.04, %.4f left font 'Mono,8' noenhanced\n", 0.92 - 0.02 * n);
			p += len + (p[len] == '\n');
			n++;
		}
		sb_add(&b, "plot -1 notitle\n");
		rc = send(s, sb_str(&b));
		sb_free(&b);
		if (rc < 0)
			return -1;
		page++;
	} while (*p);
	return 0;
}

static int pdf_section(struct session *s, const struct section *sec, int *figs)
{
	struct plot_term t = { .kind = PLOT_PNG, .w = 1100, .h = 780 }; /* the look of a cairo picture */
	struct strbuf text;
	int rc = 0;

	sb_init(&text);
	for (int i = 0; i < MAX_ITEMS && sec->text[i]; i++) {
		sb_printf(&text, "%s> %s\n", i ? "\n" : "", sec->text[i]);
		run_captured(s, sec->text[i], &text);
	}
	if (text.n)
		rc = pdf_text(s, sec->title, sb_str(&text));
	sb_free(&text);
	for (int i = 0; rc == 0 && i < MAX_ITEMS && sec->plots[i]; i++) {
		struct figure f;
		struct strbuf b;
		if ((rc = figure_of(s, sec->plots[i], &f)) == 0) {
			sb_init(&b);
			figure_page(&f, &t, &b);
			rc = send(s, sb_str(&b));
			sb_free(&b);
			++*figs;
		}
		figure_free(&f);
	}
	return rc;
}

static int report_pdf(struct session *s, const char *path, int *figs)
{
	struct strbuf b, tmp;
	const char *why;
	int rc;

	sb_init(&tmp);
	sb_printf(&tmp, "%s.part", path);
	sb_init(&b);
	sb_add(&b, "set terminal pdfcairo size 29.7cm,21cm noenhanced font 'Sans,9' linewidth 1.2\nset output ");
	rc = plot_quote_path(&b, sb_str(&tmp), &why) < 0 ? session_err(s, "'%s': %s", path, why) : 0;
	sb_add(&b, "\n");
	if (rc == 0 && send(s, sb_str(&b)) < 0)
		rc = session_err(s, "report: this gnuplot cannot write PDF (cairo); write FILE.html instead");
	for (size_t i = 0; rc == 0 && i < NSECTIONS; i++)
		if (section_present(&sections[i]))
			rc = pdf_section(s, &sections[i], figs);
	if (send(s, "set output\nset terminal dumb\n") < 0 && rc == 0)
		rc = -1;
	if (rc == 0 && rename(sb_str(&tmp), path) != 0)
		rc = session_err(s, "cannot write '%s': %s", path, strerror(errno));
	if (rc != 0)
		unlink(sb_str(&tmp));
	sb_free(&b);
	sb_free(&tmp);
	return rc;
}

static size_t report_sections(void)
{
	size_t n = 0;
	for (size_t i = 0; i < NSECTIONS; i++)
		n += section_present(&sections[i]) ? 1u : 0u;
	return n;
}

/* --- the command ------------------------------------------------------------------- */

static int has_ext(const char *path, const char *ext)
{
	size_t n = strlen(path), e = strlen(ext);
	return n > e && strcasecmp(path + n - e, ext) == 0;
}

int cmd_report(struct session *s, int argc, char **argv)
{
	const char *path = argv[1];
	int figs = 0, rc, html = has_ext(path, ".html") || has_ext(path, ".htm");

	(void)argc;
	if (!html && !has_ext(path, ".pdf"))
		return session_err(s, "'%.200s': the file's extension says the format: .pdf or .html", path);
	if (session_check_path(s, path) < 0)
		return -1;
	rc = html ? report_html(s, path, &figs) : report_pdf(s, path, &figs);
	if (rc == 0)
		session_out(s, "report: wrote %s (%zu sections, %d figures)\n", path, report_sections(), figs);
	return rc;
}

