/* cmd-plot.c - plot, replot and term: curves of the design through gnuplot.
 *
 * `plot` reads a request (which characteristic against which input, at
 * which fixed values, against which other designs), loads the other
 * designs in sessions of their own, computes the curves with the engine
 * (sweep_run for characteristics, steer_solve for the steering curve) into
 * a figure with its titles and labels, and has plot-figure.c write it as
 * one gnuplot script and plot.c, the only place that talks to gnuplot,
 * run it.  `term` chooses where the picture goes: inline as text (dumb,
 * the default) or a PNG or SVG file; `replot` runs the last plot again on
 * the current design and terminal. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "plot-send.h"
#include "plot-build.h"
#include "study-plot.h"
#include "cmd-plot-req.h"
#include "handlers.h"
#include "engine.h"
#include "plot.h"
#include "plot-figure.h"
#include "cmd-plot-geom.h"
#include "plot-subject.h"
#include "script.h"
#include "strbuf.h"

#define REF_POINTS 101

/* The x axes: the characteristic read for x (-1: not a characteristic
 * of one wheel), the axis label with unit and sign, the name in titles,
 * and where 'relative' takes its zero. */
static const struct { int id; const char *label, *name, *zero; } x_axes[] = {
	[X_TRAVEL] = { CH_TRAVEL, "wheel travel [mm], + bump", "wheel travel", "wheel travel 0 mm" },
	[X_RACK] = { CH_RACK, "rack travel [mm], + B0 along +y", "rack travel", "rack travel 0 mm" },
	[X_STEER] = { CH_STEER, "steer angle [deg], + turning left", "steer angle", "rack travel 0 mm" },
	[X_INNER] = { -1, "inner road-wheel angle [deg]", "inner wheel angle", "" },
	[X_ROLL] = { -1, "body roll [deg], + right side down", "body roll", "roll 0 deg" },
};

/* ---- curves ---- */

static void cat(char *buf, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void cat(char *buf, size_t size, const char *fmt, ...)
{
	size_t n = strlen(buf);
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf + n, size - n, fmt, ap);
	va_end(ap);
}


/* "rack -50 mm" / "travel 20 mm" for the fixed value a. */
static void at_text(const struct request *q, int a, char *buf, size_t size)
{
	snprintf(buf, size, "%s %g mm", q->at_travel ? "travel" : "rack", q->at[a]);
}

/* The curve's legend: whichever of the quantity, the design and the
 * fixed value tell the curves apart; the design when nothing does. */
static void curve_title(const struct request *q, const struct subject *sj, int y, int a,
                        char *buf, size_t size)
{
	char at[48];

	*buf = '\0';
	if (q->y2 >= 0)
		cat(buf, size, "%s%s", charac_info(y)->name, y == q->y2 ? " (right axis)" : "");
	if (q->nwith > 0 || (q->nat == 1 && q->y2 < 0))
		cat(buf, size, "%s%s", *buf ? ", " : "", sj->name);
	if (q->nat > 1) {
		at_text(q, a, at, sizeof at);
		cat(buf, size, "%s%s", *buf ? ", " : "", at);
	}
}

/* Colour by quantity and fixed value when there are several, else by
 * design; dash by design. */
static void curve_style(struct figure_curve *c, const struct request *q, int di, int yi, int a)
{
	size_t k = q->y2 >= 0 || q->nat > 1 ? (size_t)(yi * q->nat + a) : (size_t)di;

	c->rgb = figure_colour(k);
	c->dash = di;
	c->y2 = yi == 1;
}

/* A characteristic with no value anywhere on the curve: what it needs
 * (the table's needs), else the design's kind. */
static int undefined(struct session *s, const struct subject *sj, int y)
{
	const struct charac_info *in = charac_info(y);

	if (in->needs)
		return session_err(s, "%s is not defined for %s: it needs %s", in->name, sj->name, in->needs);
	return session_err(s, "%s is not defined for %s (a %s design)", in->name, sj->name,
	                   kind_name(sj->d.g.kind));
}

static int empty_curve(struct session *s, const struct subject *sj, const struct table *t, int y)
{
	if (table_failures(t) == t->n)
		return session_err(s, "no pose of %s could be solved over this range (%s)", sj->name,
		                   solve_reason(t->row[0].status));
	return undefined(s, sj, y);
}

/* For 'relative': the characteristics where the swept input is 0 (travel
 * 0 or rack 0) at the fixed value of the curve: the sweep's own row when
 * it has one (so the curve is exactly 0 there), else solved. */
static int reference_pose(struct session *s, const struct request *q, const struct subject *sj,
                          const struct rig *rig, int a, const struct table *t, struct charac *ref)
{
	struct pose p;
	double travel = q->x == X_TRAVEL ? 0 : q->at[a], rack = q->x == X_TRAVEL ? q->at[a] : 0;
	int swept = q->x == X_TRAVEL ? CH_TRAVEL : CH_RACK;

	for (size_t i = 0; i < t->n; i++)
		if (t->row[i].v[swept] == 0 && t->row[i].status == SOLVE_OK) {
			*ref = t->row[i];
			return 0;
		}
	if (charac_solve(rig, travel, rack, t->mask, NULL, &p, ref) != SOLVE_OK)
		return session_err(s, "'relative': %s cannot be solved at travel %g mm, rack %g mm (%s)",
		                   sj->name, travel, rack, solve_reason(p.status));
	return 0;
}

/* One curve per quantity over the sweep at the a-th fixed value. */
static int charac_curves(struct session *s, const struct request *q, const struct subject *sj,
                         int di, int a, struct figure *f)
{
	struct sweep_spec sp = { .kind = q->x == X_TRAVEL ? SWEEP_TRAVEL : SWEEP_RACK };
	struct range r = plot_sweep_range(s, q), fixed = { q->at[a], q->at[a], 1 };
	struct table t;
	struct rig rig;
	struct charac ref = { .status = SOLVE_OK };
	const char *why = NULL;
	enum solve_status st = solve_setup(&rig, &sj->d.g, &sj->d.veh, &why);
	const int ys[MAX_Y] = { q->y, q->y2 };
	int rc = 0;

	if (st != SOLVE_OK)
		return session_err(s, "%s cannot be solved: %s", sj->name, why ? why : solve_reason(st));
	sp.travel = q->x == X_TRAVEL ? r : fixed;
	sp.rack = q->x == X_TRAVEL ? fixed : r;
	table_init(&t);
	if (sweep_run(&rig, &sp, charac_mask_ids(ys, MAX_Y) | charac_mask_of(x_axes[q->x].id), &t, &why) < 0) {
		table_free(&t);
		return session_err(s, "%s", why);
	}
	if (q->relative && reference_pose(s, q, sj, &rig, a, &t, &ref) < 0)
		rc = -1;
	for (int yi = 0; rc == 0 && yi < MAX_Y && ys[yi] >= 0; yi++) {
		char title[240];
		struct figure_curve *c;
		double off = q->relative ? ref.v[ys[yi]] : 0;
		curve_title(q, sj, ys[yi], a, title, sizeof title);
		c = figure_add_curve(f, title);
		curve_style(c, q, di, yi, a);
		for (size_t i = 0; i < t.n; i++)
			figure_add_point(c, t.row[i].v[x_axes[q->x].id], t.row[i].v[ys[yi]] - off);
		if (figure_count_points(c) == 0)
			rc = empty_curve(s, sj, &t, ys[yi]);
	}
	table_free(&t);
	return rc;
}

/* ---- the body-roll curves ---- */

/* Quantity y of wheel w at a rolled pose, as `sweep roll` gives it:
 * camber to the ground, the axle's roll centre, else the wheel's own
 * characteristic (to the body).  NaN where the pose failed. */
static int roll_axle_quantity(int y) { return y == CH_RC_HEIGHT || y == CH_RC_LATERAL; }
static double roll_value(const struct roll_pose *p, int y, int w)
{
	if (p->status != SOLVE_OK)
		return NAN;
	if (y == CH_CAMBER)
		return p->camber[w];
	if (roll_axle_quantity(y))
		return y == CH_RC_HEIGHT ? p->rc_height : p->rc_lateral;
	return p->wheel[w].v[y];
}

/* For 'relative': the pose at 0 deg, the sweep's own row when it has one
 * (so the curve is exactly 0 there), else solved. */
static enum solve_status roll_reference(const struct steer_rig *sr, const struct roll_pose *rows,
                                        size_t n, double rack, charac_mask want, struct roll_pose *ref)
{
	for (size_t i = 0; i < n; i++)
		if (rows[i].roll == 0 && rows[i].status == SOLVE_OK) {
			*ref = rows[i];
			return SOLVE_OK;
		}
	return roll_solve(sr, 0, rack, want, NULL, ref);
}

/* The curves of one design at rack q->at[a]: each quantity of each wheel
 * (one curve for the axle's roll centre) over the roll range, less its
 * value at 0 deg when relative.  Coloured by quantity, wheel and fixed
 * value; dashed by design. */
static int roll_curves(struct session *s, const struct request *q, const struct subject *sj,
                       int di, int a, struct figure *f)
{
	static const char *const side[] = { [WHEEL_LEFT] = "left", [WHEEL_RIGHT] = "right" };
	const int ys[MAX_Y] = { q->y, q->y2 };
	struct range r = plot_sweep_range(s, q);
	size_t n = sweep_count(&r), k = 0, failed = 0;
	struct solve_warm warm[2] = { { 0 }, { 0 } };
	struct roll_pose *rows, ref = { .status = SOLVE_OK };
	struct steer_rig sr;
	const char *why = NULL;
	charac_mask want = charac_mask_ids(ys, MAX_Y);
	int rc = 0;

	if (steer_setup(&sr, &sj->d.g, &sj->d.veh, &sj->d.steer, &why) != SOLVE_OK)
		return session_err(s, "%s cannot be solved: %s", sj->name, why ? why : "?");
	rows = xmalloc(n * sizeof *rows);
	for (size_t i = 0; i < n; i++)
		failed += roll_solve(&sr, sweep_at(&r, i), q->at[a], want, warm, &rows[i]) != SOLVE_OK;
	if (q->relative && roll_reference(&sr, rows, n, q->at[a], want, &ref) != SOLVE_OK)
		rc = session_err(s, "'relative': %s cannot be solved at roll 0 deg, rack %g mm (%s)",
		                 sj->name, q->at[a], solve_reason(ref.status));
	for (int yi = 0; rc == 0 && yi < MAX_Y && ys[yi] >= 0; yi++)
		for (int w = 0; rc == 0 && w < 2 && !(w && roll_axle_quantity(ys[yi])); w++, k++) {
			char title[240];
			struct figure_curve *c;
			double off = q->relative ? roll_value(&ref, ys[yi], w) : 0;
			curve_title(q, sj, ys[yi], a, title, sizeof title);
			if (!roll_axle_quantity(ys[yi]))
				cat(title, sizeof title, "%s%s wheel", *title ? ", " : "", side[w]);
			c = figure_add_curve(f, title);
			c->rgb = figure_colour(k * (size_t)q->nat + (size_t)a);
			c->dash = di;
			c->y2 = yi == 1;
			for (size_t i = 0; i < n; i++)
				figure_add_point(c, rows[i].roll, roll_value(&rows[i], ys[yi], w) - off);
			if (figure_count_points(c) == 0)
				rc = failed == n
				     ? session_err(s, "no pose of %s could be solved over this roll range (%s)",
				                   sj->name, solve_reason(rows[0].status))
				     : undefined(s, sj, ys[yi]);
		}
	free(rows);
	return rc;
}

/* ---- the steering curve ---- */

static int by_inner(const void *a, const void *b)
{
	const double *p = a, *q = b;
	return (p[0] > q[0]) - (p[0] < q[0]);
}

/* The default rack sweep of a steering plot: right to left full lock
 * (eq. 4-19 or 4-21 from the design's turning radius, found at travel 0),
 * drawn with STEER_POINTS points; *lock gets the full-lock inner angle.
 * The design's rack setting (and NaN) when full lock cannot be found. */
#define STEER_POINTS (2 * DEFAULT_INTERVALS + 1)
static struct range lock_range(const struct session *s, const struct request *q,
                               const struct steer_rig *sr, double *lock)
{
	double din, dout, left, right;
	struct range r;

	*lock = NAN;
	if (q->have_range || steer_lock_angles(sr, &din, &dout) != 0 ||
	    steer_full_lock(sr, 1, &left) != NULL || steer_full_lock(sr, -1, &right) != NULL ||
	    left == right)
		return plot_sweep_range(s, q);
	*lock = din;
	r.from = fmin(left, right);
	r.to = fmax(left, right);
	r.step = (r.to - r.from) / (STEER_POINTS - 1);
	return r;
}

/* Outer angle (or steering error) against inner angle over the rack
 * sweep.  The two wheels are mirror images, so a left turn at rack q is
 * the right turn at -q: both turns lie on one curve, sorted by inner angle.
 * The live design's full lock is marked. */
static int steer_curve(struct session *s, const struct request *q, const struct subject *sj,
                       int di, int a, struct figure *f)
{
	struct steer_rig sr;
	struct range r;
	size_t n, k = 0;
	double *pts, lock;
	struct solve_warm w[2] = { { 0 }, { 0 } };
	const char *why = NULL;
	enum solve_status st = steer_setup(&sr, &sj->d.g, &sj->d.veh, &s->d.steer, &why); /* one target */
	char title[240];
	struct figure_curve *c;

	if (st != SOLVE_OK)
		return session_err(s, "%s cannot be solved: %s", sj->name, why ? why : solve_reason(st));
	r = lock_range(s, q, &sr, &lock);
	if (di == 0 && a == 0 && isfinite(lock)) {
		f->have_mark = 1;
		f->mark_x = lock;
		snprintf(f->mark_label, sizeof f->mark_label, "full lock %.1f deg", lock);
	}
	n = sweep_count(&r);
	pts = xmalloc(2 * n * sizeof *pts);
	for (size_t i = 0; i < n; i++) {
		struct steer_pose p;
		if (steer_solve(&sr, q->at[a], sweep_at(&r, i), CM(CG_WHEEL), w, &p) != SOLVE_OK)
			continue;
		pts[2 * k] = p.d_in;
		pts[2 * k + 1] = q->y == Y_ERROR ? p.error : p.d_out;
		if (!isnan(pts[2 * k + 1])) /* an undefined error (straight, toe) is left out */
			k++;
	}
	qsort(pts, k, 2 * sizeof *pts, by_inner);
	curve_title(q, sj, q->y, a, title, sizeof title);
	c = figure_add_curve(f, title);
	curve_style(c, q, di, 0, a);
	for (size_t i = 0; i < k; i++)
		figure_add_point(c, pts[2 * i], pts[2 * i + 1]);
	free(pts);
	if (k == 0)
		return session_err(s, "no pose of %s could be solved over this rack range", sj->name);
	return 0;
}

static void ref_curve(struct figure *f, const char *title, const struct steer_spec *sp,
                      double w, double l, double top, const char *rgb, int dash)
{
	struct figure_curve *c = figure_add_curve(f, title);

	c->rgb = rgb;
	c->dash = dash;
	c->width = 1.5;
	for (int i = 0; i < REF_POINTS; i++) {
		double d = top * i / (REF_POINTS - 1);
		figure_add_point(c, d, steer_target_outer(sp, w, l, d));
	}
}

/* The target of the live design (black), and the Ackermann, anti-Ackermann
 * and parallel references (grey; thesis Figures 34, 46, 53) but the one
 * that is the target. */
static void steer_refs(const struct design *d, struct figure *f)
{
	static const struct { enum steer_target t; const char *title; int dash; } refs[] = {
		{ TARGET_ACKERMANN, "Ackermann", 1 }, { TARGET_ANTI, "anti-Ackermann", 3 },
		{ TARGET_PARALLEL, "parallel", 2 },
	};
	double w = vehicle_track(&d->veh, &d->g), l = d->veh.wheelbase, top = figure_max_x(f);
	const struct steer_spec *sp = &d->steer;
	char title[120];

	snprintf(title, sizeof title, "target: perfect, blend %g-%g deg", sp->blend_lo, sp->blend_hi);
	for (size_t i = 0; i < sizeof refs / sizeof refs[0]; i++)
		if (refs[i].t == sp->target)
			snprintf(title, sizeof title, "target: %s", refs[i].title);
	ref_curve(f, title, sp, w, l, top, "#000000", 0);
	for (size_t i = 0; i < sizeof refs / sizeof refs[0]; i++) {
		struct steer_spec other = *sp;
		if (refs[i].t == sp->target)
			continue;
		other.target = refs[i].t;
		ref_curve(f, refs[i].title, &other, w, l, top, "#666666", refs[i].dash);
	}
}

/* ---- labels ---- */

/* "...: peugeot405 vs sports": every design plotted, the live one first. */
static void title_names(const struct request *q, const struct subject *sj, struct figure *f)
{
	cat(f->title, sizeof f->title, ": %s", sj[0].name);
	for (int i = 1; i <= q->nwith; i++)
		cat(f->title, sizeof f->title, " vs %s", sj[i].name);
}

/* "camber [deg]", "strut_ratio [-]" (dimensionless), "toe change [deg]". */
static void y_label(const struct request *q, int y, char *buf, size_t size)
{
	const struct charac_info *in = charac_info(y);

	snprintf(buf, size, "%s%s [%s]", charac_label(y), q->relative ? " change" : "",
	         *in->unit ? in->unit : "-");
}

static void labels(const struct request *q, const struct subject *sj, struct figure *f)
{
	const struct charac_info *in = q->y < CH_COUNT ? charac_info(q->y) : NULL;
	const struct design *d = &sj[0].d;
	char at[48];

	snprintf(f->xlabel, sizeof f->xlabel, "%s", x_axes[q->x].label);
	if (q->y == Y_STEERING) {
		snprintf(f->ylabel, sizeof f->ylabel, "outer road-wheel angle [deg], + toward the turn");
		snprintf(f->title, sizeof f->title, "steering: outer vs inner wheel angle");
	} else if (q->y == Y_ERROR) {
		snprintf(f->ylabel, sizeof f->ylabel, "steering error [deg], outer - target, + outer steers more");
		snprintf(f->title, sizeof f->title, "steering error vs inner wheel angle");
	} else {
		y_label(q, q->y, f->ylabel, sizeof f->ylabel);
		snprintf(f->title, sizeof f->title, "%s%s", in->name, q->relative ? " change" : "");
		if (q->y2 >= 0) {
			y_label(q, q->y2, f->y2label, sizeof f->y2label);
			cat(f->title, sizeof f->title, " and %s%s", charac_info(q->y2)->name,
			    q->relative ? " change" : "");
		}
		cat(f->title, sizeof f->title, " vs %s", x_axes[q->x].name);
	}
	if (q->nat == 1) {
		at_text(q, 0, at, sizeof at);
		cat(f->title, sizeof f->title, " at %s", at);
	}
	title_names(q, sj, f);
	if (in && q->relative)
		snprintf(f->subtitle, sizeof f->subtitle, "each curve less its value at %s%s; %s",
		         x_axes[q->x].zero, q->x == X_ROLL ? "; camber to the ground, the rest to the body" : "",
		         in->summary);
	else if (in && q->x == X_ROLL)
		snprintf(f->subtitle, sizeof f->subtitle, "body roll about the contact patches, both wheels"
		         " (eq. 3-27): camber to the ground, the rest to the body; %s", in->summary);
	else if (in && q->y2 < 0)
		snprintf(f->subtitle, sizeof f->subtitle, "%s", in->summary);
	else if (in)
		snprintf(f->subtitle, sizeof f->subtitle, "%s: %s; %s: %s", in->name, in->summary,
		         charac_info(q->y2)->name, charac_info(q->y2)->summary);
	else
		snprintf(f->subtitle, sizeof f->subtitle, "target %s; track %.1f mm, wheelbase %.1f mm",
		         steer_target_name(d->steer.target), vehicle_track(&d->veh, &d->g), d->veh.wheelbase);
	if (q->title)
		snprintf(f->title, sizeof f->title, "%s", q->title);
}

static int build_figure(struct session *s, const struct request *q, struct figure *f)
{
	struct range r = plot_sweep_range(s, q);
	size_t per = plot_steering_y(q->y) && !q->have_range ? STEER_POINTS : sweep_count(&r);
	size_t total = per * (size_t)q->nat * (size_t)(q->nwith + 1) * (q->y2 >= 0 ? 2u : 1u) *
	               (q->x == X_ROLL ? 2u : 1u);
	struct subject *sj;
	int rc;

	memset(f, 0, sizeof *f);
	if (sweep_count(&r) < 2 || total > MAX_TOTAL || total > s->limits.rows)
		return session_err(s, "a plot needs 2 to %d points per curve and at most %d in all;"
		                   " range %g %g %g gives %zu in all", MAX_POINTS, MAX_TOTAL, r.from,
		                   r.to, r.step, total);
	sj = xcalloc((size_t)q->nwith + 1, sizeof *sj);
	rc = plot_load_subjects(s, q->with, q->nwith, sj);
	f->points = q->points;
	f->from_zero = q->y == Y_STEERING ? 2 : q->y == Y_ERROR;
	for (int di = 0; rc == 0 && di <= q->nwith; di++)
		for (int a = 0; rc == 0 && a < q->nat; a++)
			rc = plot_steering_y(q->y) ? steer_curve(s, q, &sj[di], di, a, f)
			     : q->x == X_ROLL ? roll_curves(s, q, &sj[di], di, a, f)
			                      : charac_curves(s, q, &sj[di], di, a, f);
	if (rc == 0 && q->y == Y_STEERING)
		steer_refs(&s->d, f);
	if (rc == 0)
		labels(q, sj, f);
	free(sj);
	return rc;
}

int plot_build(struct session *s, int argc, char **argv, struct figure *f)
{
	struct request q;
	int y;

	memset(f, 0, sizeof *f);
	if (argc < 2 || (!strchr(argv[1], ',') && (y = plot_quantity(s, argv[1], 1)) < 0))
		return -1;
	if (!strchr(argv[1], ',') && y >= Y_STUDY)
		return session_err(s, "a report figure is a characteristic or the steering curve");
	if (plot_parse_request(s, argc, argv, &q) < 0)
		return -1;
	return build_figure(s, &q, f);
}

/* ---- the commands ---- */

/* Keep a copy of the words for replot (argv may be the old copy). */
static void remember(struct plot_state *ps, int argc, char **argv)
{
	char **words = xcalloc((size_t)argc, sizeof *words);

	for (int i = 0; i < argc; i++)
		words[i] = xstrdup(argv[i]);
	for (int i = 0; i < ps->nlast; i++)
		free(ps->last[i]);
	free(ps->last);
	ps->last = words;
	ps->nlast = argc;
}

/* A plot against rack travel or steering, or at a rack travel not 0,
 * needs a rack. */
static int plot_needs_rack(struct session *s, const struct request *q)
{
	int rack = q->x == X_RACK || q->x == X_STEER || q->x == X_INNER;
	for (int a = 0; a < q->nat && !q->at_travel; a++)
		rack |= q->at[a] != 0;
	return rack ? session_need_rack(s, "this plot") : 0;
}

int cmd_plot(struct session *s, int argc, char **argv)
{
	struct request q;
	struct figure f;
	int rc, y = 0;

	if (!strchr(argv[1], ',') && (y = plot_quantity(s, argv[1], 1)) < 0) /* else parse_y splits it */
		return -1;
	if (y >= Y_STUDY || y == Y_GEOMETRY) { /* sensitivity, tolerance, study; the mechanism */
		rc = y == Y_GEOMETRY ? plot_geometry(s, argc, argv) : study_plot(s, y - Y_STUDY, argc, argv);
		remember(plot_session_state(s), argc, argv);
		return rc;
	}
	if (plot_parse_request(s, argc, argv, &q) < 0 || plot_needs_rack(s, &q) < 0)
		return -1;
	rc = build_figure(s, &q, &f);
	if (rc == 0)
		rc = plot_send_figure(s, &f);
	figure_free(&f);
	remember(plot_session_state(s), argc, argv);
	return rc;
}

int cmd_replot(struct session *s, int argc, char **argv)
{
	struct plot_state *ps = plot_session_state(s);
	char *words[CMD_MAX_ARGS];

	(void)argc;
	(void)argv;
	if (ps->nlast == 0)
		return session_err(s, "nothing to replot: run plot first");
	for (int i = 0; i < ps->nlast && i < CMD_MAX_ARGS; i++)
		words[i] = ps->last[i];
	return cmd_plot(s, ps->nlast < CMD_MAX_ARGS ? ps->nlast : CMD_MAX_ARGS, words);
}

static const struct choice term_kinds[] = {
	{ "dumb", PLOT_DUMB }, { "png", PLOT_PNG }, { "svg", PLOT_SVG }, { "pdf", PLOT_PDF },
	{ "gif", PLOT_GIF }, { "sixel", PLOT_SIXEL }, { NULL, 0 },
};

static void show_term(struct session *s, const struct plot_term *t)
{
	const char *name = choice_name(term_kinds, (int)t->kind);
	int w, h;

	if (t->kind == PLOT_DUMB && !t->w) {
		plot_window_size(&w, &h);
		session_out(s, "term dumb (text, inline; sized to the window: %d %d)\n", w, h);
	} else if (t->kind == PLOT_DUMB) {
		session_out(s, "term dumb %d %d\n", t->w, t->h);
	} else if (t->kind == PLOT_SIXEL) {
		session_out(s, "term sixel %d %d\n", t->w ? t->w : 900, t->h ? t->h : 600);
	} else {
		session_out(s, "term %s %s %d %d%s\n", name, t->file, t->w ? t->w : 900, t->h ? t->h : 600,
		            t->animate ? " animate" : "");
	}
}

/* W H: characters for dumb, pixels for the others. */
static int term_size(struct session *s, int kind, char **wh, int *w, int *h)
{
	long lo = kind == PLOT_DUMB ? 20 : 100, hi = kind == PLOT_DUMB ? 1000 : 10000, x, y;

	if (arg_count(s, "W", wh[0], lo, hi, &x) || arg_count(s, "H", wh[1], kind == PLOT_DUMB ? 10 : lo, hi, &y))
		return -1;
	*w = (int)x;
	*h = (int)y;
	return 0;
}

static const char *term_usage(int kind)
{
	return kind == PLOT_GIF ? "term gif FILE [W H] [animate]"
	       : plot_term_file((enum plot_term_kind)kind) ? "term png|svg|pdf FILE [W H]"
	       : "term dumb|sixel [W H]";
}

int cmd_term(struct session *s, int argc, char **argv)
{
	struct plot_term *t = &plot_session_state(s)->term;
	int kind, w = 0, h = 0, nfile, animate = 0;
	const char *why;

	if (argc == 1) {
		show_term(s, t);
		return 0;
	}
	if (arg_choice(s, "terminal", term_kinds, argv[1], &kind) < 0)
		return -1;
	nfile = plot_term_file((enum plot_term_kind)kind);
	if (kind == PLOT_GIF && argc > 3 && strcmp(argv[argc - 1], "animate") == 0) {
		animate = 1;
		argc--;
	}
	if (argc != 2 + nfile && argc != 4 + nfile)
		return session_err(s, "usage: %s", term_usage(kind));
	if (nfile && plot_path_check(argv[2], &why) < 0)
		return session_err(s, "'%.80s': %s", argv[2], why);
	if (argc == 4 + nfile && term_size(s, kind, argv + 2 + nfile, &w, &h) < 0)
		return -1;
	free(t->file);
	t->file = nfile ? xstrdup(argv[2]) : NULL;
	t->kind = (enum plot_term_kind)kind;
	t->w = w;
	t->h = h;
	t->animate = animate;
	return 0;
}
