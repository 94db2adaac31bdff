/* cmd-study.c - sensitivity, tolerance and study: the design studies of
 * study.c as tables, their CSV for export, and what their plots read. */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "cmd-study.h"
#include "cost-cmd.h"
#include "handlers.h"
#include "engine.h"

#define TOL_DEFAULT 0.5   /* mm, when no tolerance is given */

static const char axis_name[3] = { 'x', 'y', 'z' };

struct study_state *study_state(struct session *s)
{
	if (!s->study) {
		s->study = xcalloc(1, sizeof *s->study);
		s->study_free = study_state_free;
		sb_init(&s->study->csv);
	}
	return s->study;
}

void study_state_free(struct study_state *st)
{
	if (!st)
		return;
	sb_free(&st->csv);
	tol_free(&st->tol);
	param_free(&st->par);
	free(st);
}

/* A new result: the old one goes, export csv will write this one. */
static struct study_state *fresh(struct session *s, int kind)
{
	struct study_state *st = study_state(s);
	sb_free(&st->csv);
	sb_init(&st->csv);
	tol_free(&st->tol);
	param_free(&st->par);
	st->kind = kind;
	s->last = LAST_STUDY;
	return st;
}

void coord_text(struct coord c, char *buf, size_t size)
{
	snprintf(buf, size, "%s.%c", geom_point_name(c.pt), axis_name[c.axis]);
}

static void coord_column(struct coord c, const char *prefix, struct strbuf *b)
{
	sb_printf(b, "%s%s_%c_mm", prefix, geom_point_name(c.pt), axis_name[c.axis]);
}

/* POINT or POINT.c into c[*n] (all three for a point).  A word that is
 * neither a point nor a metric (where either may stand) says so. */
static int add_coords(struct session *s, const char *text, struct coord *c, size_t *n)
{
	int pt, axis;
	if (!strchr(text, '.') && geom_point_find(text) < 0) {
		char dym[80];
		if (!*did_you_mean_metric(text, dym, sizeof dym))
			did_you_mean_of(text, geom_point_name, PT_COUNT, dym, sizeof dym);
		return session_err(s, "'%.40s' is neither a point nor a metric: expected POINT[.x|.y|.z] "
		                   "(%s) or a metric (help metrics)%s", text, geom_point_list(), dym);
	}
	if (coord_parse(s, text, &pt, &axis) < 0)
		return -1;
	for (int a = axis < 0 ? 0 : axis; a <= (axis < 0 ? 2 : axis); a++) {
		size_t k;
		for (k = 0; k < *n && !(c[k].pt == pt && c[k].axis == a); k++)
			;
		if (k == *n && *n < STUDY_MAX_COORDS)
			c[(*n)++] = (struct coord){ pt, a };
	}
	return 0;
}

static void on_progress(void *ctx, size_t done, size_t n)
{
	struct session *s = ctx;
	char line[120];
	if (!s->sink.progress)
		return;
	snprintf(line, sizeof line, "%s: %zu of %zu (Ctrl-C stops and reports what is done)",
	         s->cmd ? s->cmd : "study", done, n);
	s->sink.progress(s->sink.ctx, line);
}

static int on_stop(void *ctx)
{
	return ((struct session *)ctx)->interrupted;
}

static void end_progress(struct session *s)
{
	if (s->sink.progress)
		s->sink.progress(s->sink.ctx, NULL);
}

static void metric_columns(metric_set want, const char *suffix, struct strbuf *b)
{
	for (int k = 0; k < MT_COUNT; k++)
		if (want & METRIC_BIT(k))
			sb_printf(b, ",%s%s", metric_info(k)->column, suffix);
}

static void csv_num(struct strbuf *b, double v)
{
	sb_add(b, ",");
	if (isfinite(v))
		sb_num(b, v);
}

/* ---- sensitivity ---- */

static int parse_sens(struct session *s, int argc, char **argv, struct coord *c, size_t *nc,
                      metric_set *want, int *key)
{
	int nmetric = 0, free_only = 0;
	char *names[CMD_MAX_ARGS];

	*nc = 0;
	for (int i = 1; i < argc; i++) {
		if (strcasecmp(argv[i], "free") == 0)
			free_only = 1;
		else if (metric_find(argv[i]) >= 0 || strcasecmp(argv[i], "all") == 0)
			names[nmetric++] = argv[i];
		else if (add_coords(s, argv[i], c, nc) < 0)
			return -1;
	}
	if (free_only && *nc)
		return session_err(s, "give either 'free' or a list of coordinates, not both");
	if (free_only && (*nc = study_free_coords(&s->d, c)) == 0)
		return session_err(s, "no free coordinates ('free POINT' frees one)");
	if (!*nc)
		*nc = study_all_coords(&s->d, c);
	*key = nmetric && metric_find(names[0]) >= 0 ? metric_find(names[0]) : MT_TOE_RANGE;
	return arg_metrics(s, nmetric, names, want);
}

struct ranked { size_t i; double key; };

static int by_key(const void *a, const void *b)
{
	const struct ranked *x = a, *y = b;
	if (x->key != y->key)
		return x->key < y->key ? 1 : -1;
	return (x->i > y->i) - (x->i < y->i);
}

/* The order of the rows: by |d first metric|, largest first, NaN last. */
static void rank(const double *d, size_t n, int k, size_t *order)
{
	struct ranked r[STUDY_MAX_COORDS];
	for (size_t i = 0; i < n; i++)
		r[i] = (struct ranked){ i, isnan(d[i * MT_COUNT + (size_t)k]) ? -1 : fabs(d[i * MT_COUNT + (size_t)k]) };
	qsort(r, n, sizeof r[0], by_key);
	for (size_t i = 0; i < n; i++)
		order[i] = r[i].i;
}

static void sens_csv(const struct sens_data *sd, const size_t *order, struct strbuf *b)
{
	sb_add(b, "coord,value_mm");
	metric_columns(sd->want, "_per_mm", b);
	sb_add(b, "\n");
	for (size_t r = 0; r < sd->n; r++) {
		size_t i = order[r];
		char name[16];
		coord_text(sd->c[i], name, sizeof name);
		sb_printf(b, "%s", name);
		csv_num(b, sd->value[i]);
		for (int k = 0; k < MT_COUNT; k++)
			if (sd->want & METRIC_BIT(k))
				csv_num(b, sd->d[i * MT_COUNT + (size_t)k]);
		sb_add(b, "\n");
	}
}

static void sens_table(struct session *s, const struct sens_data *sd, const size_t *order)
{
	char label[64];
	session_out(s, "%-6s", "coord");
	for (int k = 0; k < MT_COUNT; k++)
		if (sd->want & METRIC_BIT(k))
			session_out(s, " %14s", metric_info(k)->name);
	session_out(s, "\n%-6s", "");
	for (int k = 0; k < MT_COUNT; k++)
		if (sd->want & METRIC_BIT(k)) {
			snprintf(label, sizeof label, "%s/mm", *metric_info(k)->unit ? metric_info(k)->unit : "1");
			session_out(s, " %14s", label);
		}
	session_out(s, "\n");
	for (size_t r = 0; r < sd->n; r++) {
		size_t i = order[r];
		coord_text(sd->c[i], label, sizeof label);
		session_out(s, "%-6s", label);
		for (int k = 0; k < MT_COUNT; k++)
			if (sd->want & METRIC_BIT(k)) {
				double v = sd->d[i * MT_COUNT + (size_t)k];
				if (isnan(v))
					session_out(s, " %14s", "-");
				else
					session_out(s, " %14.6g", v);
			}
		session_out(s, "\n");
	}
}

int study_sensitivity(struct session *s, int argc, char **argv, struct sens_data *sd)
{
	if (parse_sens(s, argc, argv, sd->c, &sd->n, &sd->want, &sd->key) < 0)
		return -1;
	sd->bad = sens_eval(&s->d, sd->c, sd->n, sd->want, SENS_STEP, sd->d, sd->base);
	for (size_t i = 0; i < sd->n; i++)
		sd->value[i] = v3_get(s->d.g.pt[sd->c[i].pt], sd->c[i].axis);
	return 0;
}

int cmd_sensitivity(struct session *s, int argc, char **argv)
{
	struct sens_data sd;
	struct study_state *st;
	size_t order[STUDY_MAX_COORDS];
	int k;

	if (study_sensitivity(s, argc, argv, &sd) < 0)
		return -1;
	k = sd.key;
	rank(sd.d, sd.n, k, order);
	sens_table(s, &sd, order);
	session_out(s, "d metric / d coordinate per mm, central differences (step %g mm), ranked by |%s|",
	            SENS_STEP, metric_info(k)->name);
	if (sd.bad)
		session_out(s, "; -: %zu coordinates whose moved design cannot be evaluated", sd.bad);
	session_out(s, "\n");
	st = fresh(s, STUDY_SENS);
	sens_csv(&sd, order, &st->csv);
	return 0;
}

/* ---- tolerance ---- */

static int parse_tol_value(struct session *s, const char *text, double *v)
{
	const char *t = text;
	if (!strncmp(t, "+-", 2) || !strncmp(t, "\xc2\xb1", 2))
		t += 2;
	if (arg_number(s, "tolerance", t, v) < 0)
		return -1;
	if (!(*v >= 0 && *v <= 1000))
		return session_err(s, "a tolerance must be 0 to 1000 mm, got %s", text);
	return 0;
}

static int is_tol(const char *t)
{
	return !strncmp(t, "+-", 2) || !strncmp(t, "\xc2\xb1", 2);
}

static int parse_seed(struct session *s, const char *text, uint64_t *seed)
{
	char *end;
	unsigned long long v;

	if (*text < '0' || *text > '9' || (v = strtoull(text, &end, 10), *end != '\0') ||
	    v > UINT64_C(9007199254740991))
		return session_err(s, "seed: expected a whole number 0 to 2^53-1, got '%.40s'", text);
	*seed = (uint64_t)v;
	return 0;
}

struct tol_args {
	double all;
	int have_all, free_only, nmetric, have_dist, have_seed;
	size_t named;
	char *metric[CMD_MAX_ARGS];
};

enum { TW_NORMAL, TW_UNIFORM, TW_SEED, TW_FREE };
static const struct choice tol_words[] = {
	{ "normal", TW_NORMAL }, { "uniform", TW_UNIFORM }, { "seed", TW_SEED }, { "free", TW_FREE },
	{ NULL, 0 },
};

/* The words that set one thing may not set it two ways: `normal
 * uniform`, two seeds, two +-MM for all, a coordinate given twice. */
static int tol_dist(struct session *s, enum tol_dist d, struct tol_spec *sp, struct tol_args *a)
{
	if (a->have_dist && sp->dist != d)
		return session_err(s, "normal and uniform: give one distribution");
	a->have_dist = 1;
	sp->dist = d;
	return 0;
}

static int tol_seed(struct session *s, const char *text, struct tol_spec *sp, struct tol_args *a)
{
	uint64_t seed = sp->seed;

	if (parse_seed(s, text, &sp->seed) < 0)
		return -1;
	if (a->have_seed && seed != sp->seed)
		return session_err(s, "two seeds, %" PRIu64 " and %" PRIu64 ": give one", seed, sp->seed);
	a->have_seed = 1;
	return 0;
}

static int tol_all(struct session *s, const char *text, struct tol_args *a)
{
	double v;

	if (parse_tol_value(s, text, &v) < 0)
		return -1;
	if (a->have_all && v != a->all)
		return session_err(s, "two tolerances for every coordinate, +-%g and +-%g: give one", a->all, v);
	a->have_all = 1;
	a->all = v;
	return 0;
}

/* POINT[.c] +-MM; a coordinate named before is refused. */
static int tol_named(struct session *s, int argc, char **argv, int *i, struct tol_spec *sp, struct tol_args *a)
{
	const char *w = argv[*i];
	size_t n0 = sp->nc;
	int axis, pt;
	double v;

	if (coord_parse(s, w, &pt, &axis) < 0 || add_coords(s, w, sp->c, &sp->nc) < 0)
		return -1;
	if (sp->nc - n0 < (axis < 0 ? 3u : 1u))
		return session_err(s, "%s is given a tolerance twice: name each coordinate once", w);
	if (*i + 1 >= argc || !is_tol(argv[*i + 1]))
		return session_err(s, "expected +-MM after %s", w);
	if (parse_tol_value(s, argv[++*i], &v) < 0)
		return -1;
	for (size_t j = n0; j < sp->nc; j++)
		sp->tol[j] = v;
	a->named = sp->nc;
	return 0;
}

/* One word after N; *i may advance past a value. */
static int tol_word(struct session *s, int argc, char **argv, int *i, struct tol_spec *sp,
                    struct tol_args *a)
{
	const char *w = argv[*i];
	int k = -1;

	choice_exact(tol_words, w, &k); /* whole words: they share the line with points */
	if (k == TW_NORMAL || k == TW_UNIFORM)
		return tol_dist(s, k == TW_UNIFORM ? TOL_UNIFORM : TOL_NORMAL, sp, a);
	if (k == TW_SEED)
		return *i + 1 < argc ? tol_seed(s, argv[++*i], sp, a) : session_err(s, "seed needs a number");
	if (k == TW_FREE)
		a->free_only = 1;
	else if (is_tol(w))
		return tol_all(s, w, a);
	else if (metric_find(w) >= 0 || !strcasecmp(w, "all"))
		a->metric[a->nmetric++] = argv[*i];
	else
		return tol_named(s, argc, argv, i, sp, a);
	return 0;
}

static int parse_tol(struct session *s, int argc, char **argv, struct tol_spec *sp)
{
	struct tol_args a = { .all = TOL_DEFAULT };
	long n;

	memset(sp, 0, sizeof *sp);
	sp->seed = 1;
	if (arg_count(s, "N", argv[1], 1, TOL_MAX_SAMPLES, &n) < 0)
		return -1;
	if ((size_t)n > s->limits.rows) /* the fuzzing harness's sessions */
		return session_err(s, "%ld samples is more than this session's limit of %zu", n, s->limits.rows);
	sp->n = (size_t)n;
	for (int i = 2; i < argc; i++)
		if (tol_word(s, argc, argv, &i, sp, &a) < 0)
			return -1;
	if (a.named && (a.free_only || a.have_all))
		return session_err(s, "give per-point tolerances, or +-MM [free], not both");
	if (!a.named) {
		sp->nc = a.free_only ? study_free_coords(&s->d, sp->c) : study_all_coords(&s->d, sp->c);
		if (!sp->nc)
			return session_err(s, "no %s coordinates to perturb", a.free_only ? "free" : "defined");
		for (size_t k = 0; k < sp->nc; k++)
			sp->tol[k] = a.all;
	}
	return arg_metrics(s, a.nmetric, a.metric, &sp->want);
}

static void tol_csv(const struct tol_spec *sp, const struct tol_result *r, struct strbuf *b)
{
	sb_add(b, "sample,seed,status,breaks");
	for (size_t j = 0; j < sp->nc; j++)
		coord_column(sp->c[j], ",d", b);
	metric_columns(sp->want, "", b);
	sb_add(b, "\n");
	for (size_t i = 0; i < r->n; i++) {
		sb_printf(b, "%zu,%" PRIu64 ",%s,%d", i, sp->seed, r->status[i] == TOL_OK ? "ok" : "failed",
		          r->breaks[i]);
		for (size_t j = 0; j < sp->nc; j++)
			csv_num(b, r->dx[i * sp->nc + j]);
		for (int k = 0; k < MT_COUNT; k++)
			if (sp->want & METRIC_BIT(k))
				csv_num(b, r->m[i * MT_COUNT + (size_t)k]);
		sb_add(b, "\n");
	}
}

/* A statistic, or '-' where there is none (no sample assembled, or the
 * design itself cannot be), as every report prints it. */
static void stat_cell(struct strbuf *b, double v)
{
	if (isfinite(v))
		sb_printf(b, " %11.5g", v);
	else
		sb_printf(b, " %11s", "-");
}

static void tol_report(struct session *s, const struct tol_spec *sp, const struct tol_result *r)
{
	double base[MT_COUNT];
	size_t ok = r->n - r->failed;

	metric_eval(&s->d, sp->want, base, NULL);
	if (r->stopped)
		session_out(s, "interrupted: %zu of %zu samples drawn, reporting those\n", r->n, sp->n);
	session_out(s, "%zu samples, %s, seed %" PRIu64 ", %zu coordinates\n", r->n,
	            sp->dist == TOL_UNIFORM ? "uniform in +-TOL" : "normal, 3 sigma = TOL", sp->seed, sp->nc);
	session_out(s, "%zu assembled, %zu cannot be assembled (left out); %zu of %zu (%.2f %%) break the "
	            "constraints\n", ok, r->failed, r->breaking, ok,
	            ok ? 100.0 * (double)r->breaking / (double)ok : 0.0);
	session_out(s, "%-14s %-6s %11s %11s %11s %11s %11s %11s %11s\n", "metric", "unit", "design",
	            "mean", "sd", "min", "p5", "p95", "max");
	for (int k = 0; k < MT_COUNT; k++) {
		struct tol_stat t;
		struct strbuf b;
		if (!(sp->want & METRIC_BIT(k)))
			continue;
		tol_stats(r, k, &t);
		sb_init(&b);
		sb_printf(&b, "%-14s %-6s", metric_info(k)->name, metric_info(k)->unit);
		for (const double *v = (const double[]){ base[k], t.mean, t.sd, t.min, t.p5, t.p95, t.max },
		     *e = v + 7; v < e; v++)
			stat_cell(&b, *v);
		session_out(s, "%s\n", sb_str(&b));
		sb_free(&b);
	}
}

int cmd_tolerance(struct session *s, int argc, char **argv)
{
	struct tol_spec sp;
	struct study_cb cb = { on_stop, on_progress, s };
	struct study_state *st;
	const char *why;

	if (parse_tol(s, argc, argv, &sp) < 0)
		return -1;
	st = fresh(s, STUDY_TOL);
	if (tol_run(&s->d, &sp, &cb, &st->tol, &why) < 0) {
		st->kind = STUDY_NONE;
		return session_err(s, "%s", why);
	}
	end_progress(s);
	st->tspec = sp;
	tol_report(s, &sp, &st->tol);
	tol_csv(&sp, &st->tol, &st->csv);
	return 0;
}

/* ---- study ---- */

static int parse_axis(struct session *s, char **argv, struct coord *c, struct range *r)
{
	int pt, axis;
	if (coord_parse(s, argv[0], &pt, &axis) < 0)
		return -1;
	if (axis < 0)
		return session_err(s, "a study moves one coordinate: %s.x, .y or .z", argv[0]);
	*c = (struct coord){ pt, axis };
	return arg_range(s, argv + 1, PARAM_MAX_ROWS, r);
}

static int parse_param(struct session *s, int argc, char **argv, struct param_spec *sp)
{
	int i = 5;

	memset(sp, 0, sizeof *sp);
	sp->ndim = 1;
	if (argc < 5)
		return session_err(s, "usage: study POINT.c FROM TO STEP [POINT.c FROM TO STEP] [METRIC...]");
	if (parse_axis(s, argv + 1, &sp->c[0], &sp->r[0]) < 0)
		return -1;
	if (argc >= 9 && metric_find(argv[5]) < 0 && strcasecmp(argv[5], "all") != 0) {
		if (parse_axis(s, argv + 5, &sp->c[1], &sp->r[1]) < 0)
			return -1;
		if (sp->c[1].pt == sp->c[0].pt && sp->c[1].axis == sp->c[0].axis)
			return session_err(s, "the two coordinates of a grid must differ");
		sp->ndim = 2;
		i = 9;
	}
	if (sweep_count(&sp->r[0]) * (sp->ndim == 2 ? sweep_count(&sp->r[1]) : 1) > PARAM_MAX_ROWS)
		return session_err(s, "at most %d designs in a study", PARAM_MAX_ROWS);
	return arg_metrics(s, argc - i, argv + i, &sp->want);
}

static void param_csv(const struct param_spec *sp, const struct param_result *r, struct strbuf *b)
{
	int first = 1;
	for (int c = 0; c < sp->ndim; c++) {
		coord_column(sp->c[c], first ? "" : ",", b);
		first = 0;
	}
	metric_columns(sp->want, "", b);
	sb_add(b, "\n");
	for (size_t i = 0; i < r->rows; i++) {
		sb_num(b, r->x[i * 2]);
		if (sp->ndim == 2)
			csv_num(b, r->x[i * 2 + 1]);
		for (int k = 0; k < MT_COUNT; k++)
			if (sp->want & METRIC_BIT(k))
				csv_num(b, r->m[i * MT_COUNT + (size_t)k]);
		sb_add(b, "\n");
	}
}

static void param_table(struct session *s, const struct param_spec *sp, const struct param_result *r)
{
	char name[16];
	for (int c = 0; c < sp->ndim; c++) {
		coord_text(sp->c[c], name, sizeof name);
		session_out(s, "%10s", name);
	}
	for (int k = 0; k < MT_COUNT; k++)
		if (sp->want & METRIC_BIT(k))
			session_out(s, " %14s", metric_info(k)->name);
	session_out(s, "\n");
	for (size_t i = 0; i < r->rows; i++) {
		for (int c = 0; c < sp->ndim; c++)
			session_out(s, "%10.4f", r->x[i * 2 + (size_t)c]);
		for (int k = 0; k < MT_COUNT; k++)
			if (sp->want & METRIC_BIT(k)) {
				double v = r->m[i * MT_COUNT + (size_t)k];
				if (isnan(v))
					session_out(s, " %14s", "-");
				else
					session_out(s, " %14.6g", v);
			}
		session_out(s, "\n");
	}
}

int cmd_study(struct session *s, int argc, char **argv)
{
	struct param_spec sp;
	struct study_cb cb = { on_stop, on_progress, s };
	struct study_state *st;
	const char *why;

	if (parse_param(s, argc, argv, &sp) < 0)
		return -1;
	st = fresh(s, STUDY_PARAM);
	if (param_run(&s->d, &sp, &cb, &st->par, &why) < 0) {
		st->kind = STUDY_NONE;
		return session_err(s, "%s", why);
	}
	end_progress(s);
	st->pspec = sp;
	param_table(s, &sp, &st->par);
	if (st->par.stopped)
		session_out(s, "interrupted: %zu of %zu designs\n", st->par.rows, st->par.n[0] * st->par.n[1]);
	if (st->par.failed)
		session_out(s, "-: %zu designs cannot be assembled or evaluated\n", st->par.failed);
	param_csv(&sp, &st->par, &st->csv);
	return 0;
}
