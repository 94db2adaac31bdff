/* study-plot.c - the plots of the design studies: `plot sensitivity
 * METRIC` (a bar chart of the derivatives, ranked), `plot tolerance
 * METRIC` (a histogram of the last tolerance study's samples, with the
 * design value and the 5th and 95th percentiles marked) and `plot study
 * [METRIC]` (the metric against the coordinate of the last study, or a
 * heat map with contour lines over its grid).
 *
 * The curve of a 1-D study is a figure (plot-figure.c); the others take
 * the figure's preamble (terminal, titles, labels, grid) and add their
 * own data block and plot command.  Every text goes through plot_quote;
 * the only other text is numbers and coordinate names. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "plot-send.h"
#include "study-plot.h"
#include "cmd-study.h"
#include "plot-figure.h"
#include "engine.h"

enum { SP_SENS, SP_TOL, SP_STUDY };
static const char *const kinds[] = { "sensitivity", "tolerance", "study", NULL };

const char *study_plot_name(int k)
{
	return k >= 0 && k < SP_STUDY + 1 ? kinds[k] : NULL;
}

/* Preamble, data, plot: run it, or report the terminal's bad file name. */
static int send(struct session *s, const struct figure *f, const char *body)
{
	struct plot_state *ps = plot_session_state(s);
	struct strbuf b;
	const char *why;
	int rc;

	sb_init(&b);
	if (figure_preamble(f, &ps->term, &b, &why) < 0) {
		sb_free(&b);
		return session_err(s, "'%.80s': %s", ps->term.file, why);
	}
	sb_add(&b, body);
	sb_add(&b, "set output\nundefine $HS\n");
	rc = plot_send(s, sb_str(&b));
	sb_free(&b);
	return rc;
}

static int one_metric(struct session *s, int argc, char **argv, int *k)
{
	int n = 0;
	for (int i = 0; i < argc; i++)
		if (metric_find(argv[i]) >= 0) {
			*k = metric_find(argv[i]);
			n++;
		}
	if (n != 1)
		return session_err(s, "name one metric to plot ('help metrics' lists them)");
	return 0;
}

/* ---- sensitivity: bars, largest magnitude first ---- */

struct bar { size_t i; double v; };

static int by_size(const void *a, const void *b)
{
	double x = fabs(((const struct bar *)a)->v), y = fabs(((const struct bar *)b)->v);
	return (x < y) - (x > y);
}

static int plot_sens(struct session *s, int argc, char **argv)
{
	struct sens_data *sd = xmalloc(sizeof *sd);
	struct figure f = { 0 };
	struct bar bars[STUDY_MAX_COORDS];
	struct strbuf b;
	char unit[32];
	size_t nb = 0;
	int k, rc;

	if (one_metric(s, argc - 2, argv + 2, &k) < 0 || study_sensitivity(s, argc - 1, argv + 1, sd) < 0) {
		free(sd);
		return -1;
	}
	for (size_t i = 0; i < sd->n; i++)
		if (!isnan(sd->d[i * MT_COUNT + (size_t)k]))
			bars[nb++] = (struct bar){ i, sd->d[i * MT_COUNT + (size_t)k] };
	qsort(bars, nb, sizeof bars[0], by_size);
	snprintf(unit, sizeof unit, "%s/mm", *metric_info(k)->unit ? metric_info(k)->unit : "1");
	snprintf(f.title, sizeof f.title, "Sensitivity of %s to the hard points", metric_info(k)->name);
	snprintf(f.subtitle, sizeof f.subtitle, "central differences, step %g mm; blue +, orange -; ranked by magnitude",
	         SENS_STEP);
	snprintf(f.xlabel, sizeof f.xlabel, "hard-point coordinate");
	snprintf(f.ylabel, sizeof f.ylabel, "d %s / d coordinate [%s]", metric_info(k)->name, unit);
	sb_init(&b);
	sb_add(&b, "$HS << EOD\n");
	for (size_t r = 0; r < nb; r++) {
		char name[16];
		coord_text(sd->c[bars[r].i], name, sizeof name);
		sb_printf(&b, "%zu %s %.10g\n", r, name, bars[r].v);
	}
	sb_add(&b, "EOD\nset style fill solid 0.85 border -1\nset boxwidth 0.7\nset xtics rotate by 90 right\n"
	           "set key off\nunset yzeroaxis\nset grid noxtics\n");
	sb_printf(&b, "set xrange [-0.7:%g]\n", (double)nb - 0.3);
	sb_add(&b, "plot $HS using 1:($3 >= 0 ? $3 : 1/0):xtic(2) with boxes linecolor rgb '#0072B2' notitle, \\\n"
	           "     $HS using 1:($3 < 0 ? $3 : 1/0) with boxes linecolor rgb '#D55E00' notitle\n");
	rc = nb ? send(s, &f, sb_str(&b)) : session_err(s, "no coordinate could be evaluated");
	sb_free(&b);
	free(sd);
	return rc;
}

/* ---- tolerance: a histogram ---- */

static void marks(struct strbuf *b, const char *label, double x, const char *rgb, int n)
{
	if (!isfinite(x))
		return;
	sb_printf(b, "set arrow %d from %.10g, graph 0 to %.10g, graph 1 nohead linecolor rgb '%s' "
	          "linewidth 1.5 dashtype 2 front\nset label %d ", n, x, x, rgb, n);
	plot_quote(b, label);
	sb_printf(b, " at %.10g, graph 1 offset 0.3,-0.8 textcolor rgb '%s' front\n", x, rgb);
}

static void histogram(const struct tol_result *r, int k, const struct tol_stat *st, struct strbuf *b)
{
	size_t nbin = (size_t)ceil(sqrt((double)st->n)), *count;
	double lo = st->min, w;

	nbin = nbin < 5 ? 5 : nbin > 60 ? 60 : nbin;
	w = st->max > st->min ? (st->max - st->min) / (double)nbin : 1;
	if (!(st->max > st->min)) {
		nbin = 1;
		lo = st->min - 0.5;
	}
	count = xcalloc(nbin, sizeof *count);
	for (size_t i = 0; i < r->n; i++)
		if (r->status[i] == TOL_OK) {
			size_t j = (size_t)((r->m[i * MT_COUNT + (size_t)k] - lo) / w);
			count[j < nbin ? j : nbin - 1]++;
		}
	sb_add(b, "$HS << EOD\n");
	for (size_t j = 0; j < nbin; j++)
		sb_printf(b, "%.10g %zu\n", lo + ((double)j + 0.5) * w, count[j]);
	sb_printf(b, "EOD\nset style fill solid 0.6 border -1\nset boxwidth %.10g absolute\nset yrange [0:*]\n"
	          "set key off\n", w);
	free(count);
}

static int plot_tol(struct session *s, int argc, char **argv)
{
	struct study_state *st = study_state(s);
	struct figure f = { 0 };
	struct tol_stat t;
	struct strbuf b;
	char label[64];
	double base[MT_COUNT];
	int k, rc;

	if (one_metric(s, argc - 2, argv + 2, &k) < 0)
		return -1;
	if (st->kind != STUDY_TOL)
		return session_err(s, "no tolerance study to plot: run 'tolerance N ...' first");
	if (!(st->tspec.want & METRIC_BIT(k)))
		return session_err(s, "the last tolerance study did not compute %s", metric_info(k)->name);
	tol_stats(&st->tol, k, &t);
	if (t.n == 0)
		return session_err(s, "no sample of the last tolerance study was assembled");
	metric_eval(&s->d, METRIC_BIT(k), base, NULL);
	metric_label(k, label, sizeof label);
	snprintf(f.title, sizeof f.title, "%s over %zu tolerance samples", metric_info(k)->name, t.n);
	snprintf(f.subtitle, sizeof f.subtitle, "%s, seed %llu; mean %.5g, sd %.4g; %zu not assembled",
	         st->tspec.dist == TOL_UNIFORM ? "uniform in +-TOL" : "normal, 3 sigma = TOL",
	         (unsigned long long)st->tspec.seed, t.mean, t.sd, st->tol.failed);
	snprintf(f.xlabel, sizeof f.xlabel, "%s", label);
	snprintf(f.ylabel, sizeof f.ylabel, "samples per bin");
	sb_init(&b);
	histogram(&st->tol, k, &t, &b);
	marks(&b, "design", base[k], "#000000", 1);
	marks(&b, "p5", t.p5, "#D55E00", 2);
	marks(&b, "p95", t.p95, "#D55E00", 3);
	sb_add(&b, "plot $HS using 1:2 with boxes linecolor rgb '#0072B2' notitle\n");
	rc = send(s, &f, sb_str(&b));
	sb_free(&b);
	return rc;
}

/* ---- study: a curve, or a heat map with contours ---- */

static int study_metric(struct session *s, const struct study_state *st, int argc, char **argv, int *k)
{
	if (argc > 2)
		return one_metric(s, argc - 2, argv + 2, k);
	for (*k = 0; *k < MT_COUNT && !(st->pspec.want & METRIC_BIT(*k)); ++*k)
		;
	return 0;
}

static int plot_curve(struct session *s, const struct study_state *st, int k, const struct figure *f0)
{
	struct figure f = *f0;
	struct figure_curve *c;
	struct plot_state *ps = plot_session_state(s);
	struct strbuf b;
	const char *why;
	int rc;

	c = figure_add_curve(&f, metric_info(k)->name);
	for (size_t i = 0; i < st->par.rows; i++)
		figure_add_point(c, st->par.x[i * 2], st->par.m[i * MT_COUNT + (size_t)k]);
	f.points = 1;
	sb_init(&b);
	rc = figure_script(&f, &ps->term, &b, &why) < 0 ? session_err(s, "'%.80s': %s", ps->term.file, why)
	                                                : plot_send(s, sb_str(&b));
	sb_free(&b);
	figure_free(&f);
	return rc;
}

static int plot_map(struct session *s, const struct study_state *st, int k, struct figure *f)
{
	struct strbuf b;
	int rc;

	sb_init(&b);
	sb_add(&b, "$HS << EOD\n");
	for (size_t i = 0; i < st->par.rows; i++) {
		double v = st->par.m[i * MT_COUNT + (size_t)k];
		if (i && i % st->par.n[0] == 0)
			sb_add(&b, "\n");
		if (isfinite(v))
			sb_printf(&b, "%.10g %.10g %.10g\n", st->par.x[i * 2], st->par.x[i * 2 + 1], v);
		else
			sb_printf(&b, "%.10g %.10g NaN\n", st->par.x[i * 2], st->par.x[i * 2 + 1]);
	}
	sb_add(&b, "EOD\nset view map\nset pm3d map interpolate 0,0\nset palette cubehelix\n"
	           "set contour base\nset cntrparam levels auto 10\nset cntrlabel onecolor\nset key off\n"
	           "set colorbox\nunset grid\n");
	if (plot_session_state(s)->term.kind != PLOT_DUMB) { /* a map's title needs room of its own */
		sb_add(&b, "set tmargin at screen 0.80\nset bmargin at screen 0.12\n"
		           "set lmargin at screen 0.10\nset rmargin at screen 0.80\n"
		           "unset title\nset label 10 ");
		plot_quote(&b, f->title);
		sb_add(&b, " at screen 0.45, 0.95 center font ',13'\nset label 11 ");
		figure_quote_wrapped(&b, f->subtitle, 90);
		sb_add(&b, " at screen 0.45, 0.90 center\n");
	} else { /* splot cannot place the dumb y label at screen/graph: a plain one */
		sb_add(&b, "unset label 1\nset ylabel ");
		plot_quote(&b, f->ylabel);
		sb_add(&b, "\n");
	}
	sb_add(&b, "set cblabel ");
	plot_quote(&b, f->title + strlen("Study: "));
	sb_add(&b, "\nsplot $HS using 1:2:3 with pm3d notitle, \\\n"
	           "      $HS using 1:2:3 with lines nosurface linecolor rgb '#000000' notitle\n");
	rc = send(s, f, sb_str(&b));
	sb_free(&b);
	return rc;
}

static int plot_param(struct session *s, int argc, char **argv)
{
	struct study_state *st = study_state(s);
	struct figure f = { 0 };
	char label[64], cx[16], cy[16];
	int k;

	if (st->kind != STUDY_PARAM)
		return session_err(s, "no study to plot: run 'study POINT.c FROM TO STEP ...' first");
	if (study_metric(s, st, argc, argv, &k) < 0)
		return -1;
	if (!(st->pspec.want & METRIC_BIT(k)))
		return session_err(s, "the last study did not compute %s", metric_info(k)->name);
	metric_label(k, label, sizeof label);
	coord_text(st->pspec.c[0], cx, sizeof cx);
	snprintf(f.title, sizeof f.title, "Study: %s", label);
	snprintf(f.subtitle, sizeof f.subtitle, "%s, the other hard points at the design; %zu of %zu designs "
	         "not evaluated", metric_info(k)->summary, st->par.failed, st->par.rows);
	snprintf(f.xlabel, sizeof f.xlabel, "%s [mm]", cx);
	if (st->pspec.ndim == 1) {
		snprintf(f.ylabel, sizeof f.ylabel, "%s", label);
		return plot_curve(s, st, k, &f);
	}
	coord_text(st->pspec.c[1], cy, sizeof cy);
	snprintf(f.ylabel, sizeof f.ylabel, "%s [mm]", cy);
	return plot_map(s, st, k, &f);
}

int study_plot(struct session *s, int kind, int argc, char **argv)
{
	switch (kind) {
	case SP_SENS: return plot_sens(s, argc, argv);
	case SP_TOL: return plot_tol(s, argc, argv);
	default: return plot_param(s, argc, argv);
	}
}
