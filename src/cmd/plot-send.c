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
	else if ((rc = plot_exec(&ps->proc, script, &out, &why)) < 0)
		rc = rc == PLOT_EGNUPLOT && ps->term.file
		     ? session_err(s, "%s, writing '%.200s'", sb_str(&why), ps->term.file)
		     : session_err(s, "%s", sb_str(&why));
	else if (rc == 0 && ps->term.kind == PLOT_DUMB)
		show_text(s, sb_str(&out));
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

