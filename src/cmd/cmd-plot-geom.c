/* cmd-plot-geom.c - `plot geometry`: the words of the request
 * (plot-geom.h), checked with one error line each, and the picture sent
 * to gnuplot.
 *
 *   plot geometry [front|side|top|3d] [at TRAVEL [RACK]]
 *                 [over travel|rack|roll FROM TO STEP] [both] [labels on|off]
 *                 [constructions] [with ...]... [title TEXT]
 *
 * On an animated terminal (term gif FILE animate) a sweep's poses are
 * the frames; on any other, one picture with the other poses light. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "cmd-plot-geom.h"
#include "plot-geom.h"
#include "plot-send.h"
#include "plot-view.h"

static const struct choice views[] = {
	{ "front", VIEW_FRONT }, { "side", VIEW_SIDE }, { "top", VIEW_TOP }, { "3d", VIEW_3D },
	{ "iso", VIEW_3D }, { NULL, 0 },
};
_Static_assert(VIEW_COUNT == 4, "a word per view");

enum gword { G_AT, G_OVER, G_BOTH, G_LABELS, G_CONSTRUCT, G_WITH, G_TITLE, G_VIEW };
static const struct choice words[] = {
	{ "at", G_AT }, { "over", G_OVER }, { "both", G_BOTH }, { "labels", G_LABELS },
	{ "constructions", G_CONSTRUCT }, { "with", G_WITH }, { "title", G_TITLE },
	{ "front", G_VIEW }, { "side", G_VIEW }, { "top", G_VIEW }, { "3d", G_VIEW }, { "iso", G_VIEW },
	{ NULL, 0 },
};
static const struct choice overs[] = {
	{ "travel", OVER_TRAVEL }, { "rack", OVER_RACK }, { "roll", OVER_ROLL }, { NULL, 0 },
};
static const struct choice onoff[] = { { "on", 1 }, { "off", 0 }, { NULL, 0 } };

static int is_number(const char *t)
{
	char *end;
	strtod(t, &end);
	return end != t && *end == '\0';
}

/* at TRAVEL [RACK]: mm, within what a pose takes. */
static int parse_at(struct session *s, int argc, char **argv, int *i, struct geom_request *q)
{
	if (*i >= argc || !is_number(argv[*i]))
		return session_err(s, "expected 'at TRAVEL [RACK]' (mm), such as 'at 40 -10'");
	if (arg_number(s, "TRAVEL", argv[(*i)++], &q->travel) < 0)
		return -1;
	if (*i < argc && is_number(argv[*i]) && arg_number(s, "RACK", argv[(*i)++], &q->rack) < 0)
		return -1;
	if (fabs(q->travel) > 1000 || fabs(q->rack) > 1000)
		return session_err(s, "at %g %g: travel and rack are within -1000 to 1000 mm", q->travel, q->rack);
	return 0;
}

static int parse_over(struct session *s, int argc, char **argv, int *i, struct geom_request *q)
{
	struct range *r = &q->range;
	int k;

	if (q->over)
		return session_err(s, "only one 'over' in a plot");
	if (*i >= argc)
		return session_err(s, "expected 'over travel|rack|roll FROM TO STEP'");
	if (arg_choice(s, "over", overs, argv[(*i)++], &k) < 0)
		return -1;
	if (*i + 3 > argc || !is_number(argv[*i]) || !is_number(argv[*i + 1]) || !is_number(argv[*i + 2]))
		return session_err(s, "expected FROM TO STEP after 'over %s'", choice_name(overs, k));
	if (arg_number(s, "FROM", argv[*i], &r->from) || arg_number(s, "TO", argv[*i + 1], &r->to) ||
	    arg_number(s, "STEP", argv[*i + 2], &r->step))
		return -1;
	*i += 3;
	q->over = (enum geom_over)k;
	if (sweep_count(r) < 2 || sweep_count(r) > GEOM_MAX_POSES)
		return session_err(s, "over %s %g %g %g: STEP must be > 0 and give 2 to %d poses",
		                   choice_name(overs, k), r->from, r->to, r->step, GEOM_MAX_POSES);
	if (k == OVER_ROLL && (fabs(r->from) > 45 || fabs(r->to) > 45))
		return session_err(s, "the roll range must be within -45 to 45 deg");
	if (k != OVER_ROLL && (fabs(r->from) > 1000 || fabs(r->to) > 1000))
		return session_err(s, "the %s range must be within -1000 to 1000 mm", choice_name(overs, k));
	return 0;
}

static int parse_word(struct session *s, int argc, char **argv, int *i, struct geom_request *q)
{
	struct lookup l;
	int k, rc, v;
	const char *w = argv[(*i)++];

	if ((rc = choice_lookup(words, w, &k, &l)) == LOOKUP_AMBIGUOUS)
		return lookup_error(s, "word", rc, &l, w, NULL);
	if (rc < 0)
		return session_err(s, "unknown word '%.40s'; expected front, side, top, 3d, at, over, both,"
		                   " labels, constructions, with or title", w);
	switch (k) {
	case G_VIEW:
		choice_lookup(views, w, &v, NULL);
		q->view = (enum view_kind)v;
		return 0;
	case G_AT: return parse_at(s, argc, argv, i, q);
	case G_OVER: return parse_over(s, argc, argv, i, q);
	case G_BOTH: q->both = 1; return 0;
	case G_CONSTRUCT: q->constructions = 1; return 0;
	case G_WITH: return plot_parse_with(s, argc, argv, i, q->with, &q->nwith);
	case G_LABELS:
		if (*i >= argc)
			return session_err(s, "expected 'labels on' or 'labels off'");
		if (arg_choice(s, "labels", onoff, argv[(*i)++], &v) < 0)
			return -1;
		q->labels = v;
		return 0;
	default:
		if (*i >= argc)
			return session_err(s, "expected the title after 'title'");
		q->title = argv[(*i)++];
		return 0;
	}
}

int plot_geom_parse(struct session *s, int argc, char **argv, struct geom_request *q)
{
	int i = 2;

	geom_request_init(q);
	while (i < argc)
		if (parse_word(s, argc, argv, &i, q) < 0)
			return -1;
	if (q->constructions && (q->view == VIEW_TOP || q->view == VIEW_3D))
		return session_err(s, "constructions are drawn in the front view (instant centres, roll"
		                   " centre) and the side view (anti-dive)");
	return 0;
}

int plot_geometry(struct session *s, int argc, char **argv)
{
	struct plot_state *ps = plot_session_state(s);
	struct geom_request q;
	struct vfig f;
	struct strbuf script;
	const char *bad;
	int rc;

	if (plot_geom_parse(s, argc, argv, &q) < 0)
		return -1;
	if ((q.rack != 0 || q.over == OVER_RACK) && session_need_rack(s, "a geometry plot at a rack travel") < 0)
		return -1;
	q.animate = ps->term.kind == PLOT_GIF && ps->term.animate;
	size_t poses = (q.over ? (size_t)sweep_count(&q.range) : 1) * (size_t)(q.nwith + 1);
	if (poses > s->limits.rows)
		return session_err(s, "a geometry plot of %zu poses is more than this session draws", poses);
	rc = plot_geom_build(s, &q, &f);
	sb_init(&script);
	if (rc == 0 && view_script(&f, &ps->term, &script, &bad) < 0)
		rc = session_err(s, "'%.80s': %s", ps->term.file, bad);
	else if (rc == 0)
		rc = plot_send(s, sb_str(&script));
	sb_free(&script);
	vfig_free(&f);
	return rc;
}
