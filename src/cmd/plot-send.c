/* plot-send.c - the session's gnuplot (plot-send.h): a whole script
 * run through plot.c's pipe, the dumb picture printed, a file reported. */
#include <stdio.h>
#include <string.h>

#include "plot-figure.h"
#include "plot-send.h"
#include "strbuf.h"

static struct plot_state *state(struct session *s)
{
	if (!s->plot)
		s->plot = plot_state_new();
	return s->plot;
}

/* The dumb picture without its form feed and trailing blank lines. */
static void show_text(struct session *s, const char *text)
{
	size_t n;

	text += strspn(text, "\f");
	n = strlen(text);
	while (n && strchr(" \t\r\n", text[n - 1]))
		n--;
	if (n)
		session_out(s, "%.*s\n", (int)n, text);
}

int plot_send_figure(struct session *s, const struct figure *f)
{
	struct plot_state *ps = state(s);
	struct strbuf script;
	const char *bad;
	int rc = 0;

	sb_init(&script);
	if (figure_script(f, &ps->term, &script, &bad) < 0)
		rc = session_err(s, "'%.80s': %s", ps->term.file, bad);
	else
		rc = plot_send(s, sb_str(&script));
	sb_free(&script);
	return rc;
}

/* The terminals that need a gnuplot built with them: cairo's PDF and
 * libgd's sixel.  gnuplot is asked (GPVAL_TERMINALS) before the plot, so
 * that a missing one is a clear line rather than gnuplot's "unknown or
 * ambiguous terminal type". */
static const struct { enum plot_term_kind kind; const char *gnuplot, *why; } needs[] = {
	{ PLOT_PDF, "pdfcairo", "this gnuplot has no PDF terminal (pdfcairo, cairo's): install gnuplot-nox"
	  " 5.0 or later, or plot to svg and convert" },
	{ PLOT_SIXEL, "sixelgd", "this gnuplot has no sixel terminal (sixelgd): install gnuplot-nox 5.2"
	  " or later, or use term png" },
};

static int terminal_missing(struct session *s, struct plot_state *ps)
{
	struct strbuf out, why;
	int rc = 0;

	for (size_t i = 0; i < sizeof needs / sizeof needs[0]; i++) {
		char word[40];
		if (needs[i].kind != ps->term.kind)
			continue;
		sb_init(&out);
		sb_init(&why);
		snprintf(word, sizeof word, " %s ", needs[i].gnuplot);
		if (plot_exec(&ps->proc, "set print '-'\nprint ' ' . GPVAL_TERMINALS . ' '\nset print",
		              &out, &why) < 0)
			rc = session_err(s, "%s", sb_str(&why));
		else if (!strstr(sb_str(&out), word))
			rc = session_err(s, "%s", needs[i].why);
		sb_free(&out);
		sb_free(&why);
	}
	return rc;
}

int plot_send(struct session *s, const char *script)
{
	struct plot_state *ps = plot_session_state(s);
	struct strbuf out, why;
	int rc;

	sb_init(&out);
	sb_init(&why);
	ps->proc.stop = &s->interrupted;
	if (s->limits.no_spawn)
		rc = session_err(s, "plots are off in this session (no gnuplot is started)");
	else if ((rc = terminal_missing(s, ps)) < 0)
		;
	else if ((rc = plot_exec(&ps->proc, script, &out, &why)) < 0)
		rc = rc == PLOT_EGNUPLOT && ps->term.file
		     ? session_err(s, "%s, writing '%.200s'", sb_str(&why), ps->term.file)
		     : session_err(s, "%s", sb_str(&why));
	else if (rc == 0 && ps->term.kind == PLOT_DUMB)
		show_text(s, sb_str(&out));
	else if (rc == 0 && ps->term.kind == PLOT_SIXEL)
		session_out(s, "%s\n", sb_str(&out)); /* the picture's escape sequence, as it is */
	else if (rc == 0)
		session_out(s, "plot: wrote %s\n", ps->term.file);
	sb_free(&out);
	sb_free(&why);
	return rc;
}

struct plot_state *plot_session_state(struct session *s)
{
	return state(s);
}

