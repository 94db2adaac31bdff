/* cmd-plot-req.c - reading the words of a `plot` line into a request
 * (cmd-plot-req.h): the quantities, the range, the fixed values, the
 * designs overlaid, the title and the options, each checked with one
 * error line. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "study-plot.h"
#include "cmd-plot-req.h"
#include "engine.h"

static const struct choice x_words[] = {
	{ "travel", X_TRAVEL }, { "rack", X_RACK }, { "steer", X_STEER }, { "inner", X_INNER },
	{ "roll", X_ROLL },
	{ NULL, 0 },
};
static const struct choice keywords[] = {
	{ "vs", K_VS }, { "at", K_AT }, { "with", K_WITH }, { "title", K_TITLE },
	{ "points", K_POINTS }, { "relative", K_RELATIVE }, { NULL, 0 },
};
static const struct choice at_words[] = { { "rack", 0 }, { "travel", 1 }, { NULL, 0 } };

static int is_number(const char *t)
{
	char *end;
	strtod(t, &end);
	return end != t && *end == '\0';
}

int plot_steering_y(int y) { return y == Y_STEERING || y == Y_ERROR; }

/* What a Y word of plot names: a plottable characteristic, and for the
 * first word also steering, error or a study plot (Y_STUDY + k).  One
 * lookup over all of them, so a prefix two of them share is ambiguous. */
int plot_quantity(struct session *s, const char *w, int first)
{
	struct lookup l;
	char key[64];
	int id;

	lookup_init(&l, charac_key(w, key, sizeof key));
	charac_offer(&l, CF_PLOT);
	if (first) {
		lookup_name(&l, "steering", Y_STEERING);
		lookup_alias(&l, "outer", Y_STEERING);
		lookup_name(&l, "error", Y_ERROR);
		lookup_name(&l, "geometry", Y_GEOMETRY);
		for (int k = 0; study_plot_name(k); k++)
			lookup_name(&l, study_plot_name(k), Y_STUDY + k);
	}
	if ((id = lookup_result(&l)) == LOOKUP_AMBIGUOUS)
		return lookup_error(s, "quantity", id, &l, w, NULL);
	if (id < 0) {
		char dym[80];
		return session_err(s, "cannot plot '%.40s': expected a characteristic (camber, toe, "
		                   "... 'help characteristics')%s%s", w, first ? ", steering or error" : "",
		                   did_you_mean(&l, dym, sizeof dym));
	}
	return id;
}

/* Y, or two characteristics: "Y1,Y2" or "Y1 and Y2" (the second on the
 * right-hand axis).  *i is the word after them. */
static int parse_y(struct session *s, int argc, char **argv, int *i, struct request *q)
{
	char first[64], *comma;
	const char *w = argv[(*i)++], *second = NULL;

	snprintf(first, sizeof first, "%s", w);
	if ((comma = strchr(first, ',')) != NULL) {
		*comma = '\0';
		second = w + (comma - first) + 1;
	} else if (*i + 1 < argc && strcasecmp(argv[*i], "and") == 0) {
		second = argv[*i + 1];
		*i += 2;
	}
	q->y2 = -1;
	if ((q->y = plot_quantity(s, first, 1)) < 0)
		return -1;
	if (q->y >= Y_STUDY)
		return session_err(s, "'%s' is a plot of its own: plot %s ...", first, study_plot_name(q->y - Y_STUDY));
	if (q->y == Y_GEOMETRY)
		return session_err(s, "'%s' is a plot of its own: plot geometry [front|side|top|3d] ...", first);
	q->x = plot_steering_y(q->y) ? X_INNER : X_TRAVEL;
	if (!second)
		return 0;
	if (plot_steering_y(q->y))
		return session_err(s, "'%s' cannot share a figure; two quantities are two characteristics,"
		                   " such as camber,toe", first);
	if (strchr(second, ','))
		return session_err(s, "at most %d quantities in one figure, got '%.60s'", MAX_Y, w);
	if ((q->y2 = plot_quantity(s, second, 0)) < 0)
		return -1;
	return 0;
}

static int parse_range(struct session *s, int argc, char **argv, int *i, struct request *q)
{
	struct range *r = &q->range;

	if (q->have_range)
		return session_err(s, "only one range FROM TO STEP, got another at '%.40s'", argv[*i]);
	if (*i + 3 > argc || !is_number(argv[*i + 1]) || !is_number(argv[*i + 2]))
		return session_err(s, "a range is three numbers FROM TO STEP, at '%.40s'", argv[*i]);
	if (arg_number(s, "FROM", argv[*i], &r->from) || arg_number(s, "TO", argv[*i + 1], &r->to) ||
	    arg_number(s, "STEP", argv[*i + 2], &r->step))
		return -1;
	if (sweep_count(r) < 2 || sweep_count(r) > MAX_POINTS)
		return session_err(s, "range %s %s %s: STEP must be > 0 and give 2 to %d points",
		                   argv[*i], argv[*i + 1], argv[*i + 2], MAX_POINTS);
	q->have_range = 1;
	*i += 3;
	return 0;
}

/* V,V,... after "at rack|travel": one word, or several while a word ends
 * with a comma ("-50, 0, 50"), so a range after it stays a range. */
static int parse_at(struct session *s, int argc, char **argv, int *i, struct request *q)
{
	int kind, more = 1;

	if (*i >= argc)
		return session_err(s, "expected 'at rack|travel V[,V...]'");
	if (arg_choice(s, "at", at_words, argv[(*i)++], &kind) < 0)
		return -1;
	q->at_travel = kind;
	q->nat = 0;
	while (more && *i < argc) {
		size_t len = strlen(argv[*i]);
		char *buf = xstrdup(argv[(*i)++]), *save = NULL;
		int rc = 0;
		more = len && buf[len - 1] == ',';
		for (char *t = strtok_r(buf, ",", &save); t && rc == 0; t = strtok_r(NULL, ",", &save))
			rc = q->nat == MAX_AT ? session_err(s, "at most %d values after 'at'", MAX_AT)
			     : arg_number(s, kind ? "travel" : "rack", t, &q->at[q->nat++]);
		free(buf);
		if (rc < 0)
			return -1;
	}
	if (q->nat == 0)
		return session_err(s, "expected values after 'at %s', such as -50,0,50", argv[*i - 1]);
	return 0;
}

/* The word after with: loaded, topology, preset, file or a file name.  As any word
 * not a keyword is a file name, the keywords are whole words only
 * (choice_exact): a file called "pre" is a file. */
enum { WITH_FILE_WORD = WITH_TOPOLOGY + 1 };
static const struct choice with_words[] = {
	{ "loaded", WITH_LOADED }, { "topology", WITH_TOPOLOGY }, { "preset", WITH_PRESET },
	{ "file", WITH_FILE_WORD }, { NULL, 0 },
};

int plot_parse_with(struct session *s, int argc, char **argv, int *i, struct with *with, int *nwith)
{
	struct with *w = &with[*nwith];
	const char *word = *i < argc ? argv[*i] : NULL;
	int k;

	if (!word)
		return session_err(s, "expected 'with loaded', 'with topology', 'with preset NAME' or 'with FILE'");
	if (*nwith == MAX_WITH)
		return session_err(s, "at most %d designs after 'with'", MAX_WITH);
	(*i)++;
	if (choice_exact(with_words, word, &k) < 0)
		k = WITH_FILE;
	w->kind = k == WITH_FILE_WORD ? WITH_FILE : (enum with_kind)k;
	w->arg = word;
	if (k == WITH_PRESET || k == WITH_FILE_WORD) {
		if (*i >= argc)
			return session_err(s, "expected a name after 'with %s'", word);
		w->arg = argv[(*i)++];
	}
	(*nwith)++;
	return 0;
}

static int parse_keyword(struct session *s, int argc, char **argv, int *i, struct request *q)
{
	int k, x, rc;
	struct lookup l;

	if ((rc = choice_lookup(keywords, argv[(*i)++], &k, &l)) == LOOKUP_AMBIGUOUS)
		return lookup_error(s, "word", rc, &l, argv[*i - 1], NULL);
	if (rc < 0)
		return session_err(s, "unknown word '%.40s'; expected FROM TO STEP, vs, at, with, title,"
		                   " points or relative", argv[*i - 1]);
	switch (k) {
	case K_VS:
		if (*i >= argc)
			return session_err(s, "expected 'vs travel|rack|steer|roll'");
		if (arg_choice(s, "vs", x_words, argv[(*i)++], &x) < 0)
			return -1;
		q->x = (enum xaxis)x;
		return 0;
	case K_AT: return parse_at(s, argc, argv, i, q);
	case K_WITH: return plot_parse_with(s, argc, argv, i, q->with, &q->nwith);
	case K_TITLE:
		if (*i >= argc)
			return session_err(s, "expected the title after 'title'");
		q->title = argv[(*i)++];
		return 0;
	case K_RELATIVE:
		q->relative = 1;
		return 0;
	default:
		q->points = 1;
		return 0;
	}
}

static int check_request(struct session *s, struct request *q)
{
	if (plot_steering_y(q->y) != (q->x == X_INNER))
		return session_err(s, plot_steering_y(q->y) ? "steering and error are plotted against the inner"
		                   " wheel angle only" : "'vs inner' is for steering and error only");
	if (q->x == X_STEER && (q->y == CH_STEER || q->y2 == CH_STEER))
		return session_err(s, "steer against itself is a straight line; choose another characteristic");
	if (q->relative && plot_steering_y(q->y))
		return session_err(s, "'relative' is for characteristics; steering and error are angles"
		                   " from straight ahead already");
	if (q->y2 == q->y)
		return session_err(s, "the two quantities are the same (%s)", charac_info(q->y)->name);
	if (q->nat && q->at_travel != plot_at_travel(q->x))
		return session_err(s, q->x == X_TRAVEL ? "a plot against wheel travel is at fixed rack values:"
		                   " use 'at rack V,...'" : q->x == X_ROLL ? "a plot against body roll is at"
		                   " fixed rack values: use 'at rack V,...'" : "this plot sweeps the rack:"
		                   " use 'at travel V,...'");
	if (q->x == X_ROLL && q->have_range && (fabs(q->range.from) > 45 || fabs(q->range.to) > 45))
		return session_err(s, "the roll range must be within -45 to 45 deg");
	if (q->nat == 0) {
		q->nat = 1;
		q->at[0] = 0;
		q->at_travel = plot_at_travel(q->x);
	}
	return 0;
}

int plot_at_travel(enum xaxis x) { return x != X_TRAVEL && x != X_ROLL; }

int plot_parse_request(struct session *s, int argc, char **argv, struct request *q)
{
	int i = 1;

	memset(q, 0, sizeof *q);
	if (parse_y(s, argc, argv, &i, q) < 0)
		return -1;
	while (i < argc) {
		int rc = is_number(argv[i]) ? parse_range(s, argc, argv, &i, q)
		                            : parse_keyword(s, argc, argv, &i, q);
		if (rc < 0)
			return -1;
	}
	return check_request(s, q);
}

struct range plot_sweep_range(const struct session *s, const struct request *q)
{
	struct range r = q->x == X_TRAVEL ? s->d.travel : q->x == X_ROLL ? s->d.roll : s->d.rack;
	double span = fabs(r.to - r.from);

	if (q->have_range)
		return q->range;
	if (span > 0 && r.step > span / DEFAULT_INTERVALS)
		r.step = span / DEFAULT_INTERVALS;
	return r;
}

