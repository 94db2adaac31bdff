/* dyn-plot.c - dynamics plot: time histories and Bode plots of the last
 * dynamics run, optionally beside the same request with the other assist
 * model (compare).  Fills a figure; plot-send.h draws it. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "dyn-plot.h"
#include "dyn-run.h"
#include "dyn-state.h"
#include "plot-send.h"
#include "plot-figure.h"
#include "engine.h"

enum { Y_ANGLES, Y_RACK, Y_TORQUE, Y_FORCE, Y_WHEELS, Y_MAGNITUDE, Y_PHASE };

static const struct choice ys[] = {
	{ "angles", Y_ANGLES }, { "rack", Y_RACK }, { "torque", Y_TORQUE }, { "force", Y_FORCE },
	{ "wheels", Y_WHEELS }, { "magnitude", Y_MAGNITUDE }, { "phase", Y_PHASE }, { NULL, 0 },
};

/* What a curve shows: a field of a time row or of a frequency row. */
struct series {
	const char *title;
	int y2;
	double (*get)(const void *row);
};

static double g_sw(const void *p) { return ((const struct dyn_row *)p)->o.sw; }
static double g_pinion(const void *p) { return ((const struct dyn_row *)p)->o.pinion; }
static double g_valve(const void *p) { return ((const struct dyn_row *)p)->o.valve; }
static double g_rack(const void *p) { return ((const struct dyn_row *)p)->o.rack; }
static double g_torque(const void *p) { return ((const struct dyn_row *)p)->o.torque; }
static double g_assist(const void *p) { return ((const struct dyn_row *)p)->o.assist; }
static double g_tyre(const void *p) { return ((const struct dyn_row *)p)->o.tyre; }
static double g_in(const void *p) { return ((const struct dyn_row *)p)->d_in; }
static double g_out(const void *p) { return ((const struct dyn_row *)p)->d_out; }
static double g_rmag(const void *p) { return ((const struct dyn_freq *)p)->rack_mag; }
static double g_tmag(const void *p) { return ((const struct dyn_freq *)p)->torque_mag; }
static double g_rph(const void *p) { return ((const struct dyn_freq *)p)->rack_phase; }
static double g_tph(const void *p) { return ((const struct dyn_freq *)p)->torque_phase; }

static const struct view {
	const char *what, *ylabel, *y2label;
	struct series s[3];
} views[] = {
	[Y_ANGLES] = { "steering-wheel, valve and pinion angles", "angle (deg)", "",
	               { { "steering wheel", 0, g_sw }, { "valve", 0, g_valve }, { "pinion", 0, g_pinion } } },
	[Y_RACK] = { "rack travel r_p theta_p", "rack travel (mm, + turning left)", "",
	             { { "rack", 0, g_rack } } },
	[Y_TORQUE] = { "driver's steering-wheel torque", "torque (N m)", "",
	               { { "driver torque", 0, g_torque } } },
	[Y_FORCE] = { "forces on the rack", "force (N)", "",
	              { { "hydraulic assist F_H", 0, g_assist }, { "tyres 2 (K s + C s')", 0, g_tyre } } },
	[Y_WHEELS] = { "road-wheel angles at the rack travel", "road-wheel angle (deg)", "",
	               { { "inner", 0, g_in }, { "outer", 0, g_out } } },
	[Y_MAGNITUDE] = { "Bode magnitude, per deg of steering-wheel angle", "rack travel (mm/deg)",
	                  "driver torque (N m/deg)",
	                  { { "rack travel", 0, g_rmag }, { "driver torque", 1, g_tmag } } },
	[Y_PHASE] = { "Bode phase, against the steering-wheel angle", "phase (deg)", "",
	              { { "rack travel", 0, g_rph }, { "driver torque", 0, g_tph } } },
};

static const char *model_name(int hydraulic)
{
	return hydraulic ? "hydraulic" : "no assist";
}

static void add_series(struct figure *f, const struct dyn_run *r, const struct series *se, size_t k,
                       int dash, int tag)
{
	struct figure_curve *c;
	char title[240];

	if (!r->hydraulic && se->get == g_valve)
		return;
	snprintf(title, sizeof title, tag ? "%s (%s)" : "%s", se->title, model_name(r->hydraulic));
	c = figure_add_curve(f, title);
	c->rgb = figure_colour(k);
	c->dash = dash;
	c->y2 = se->y2;
	for (size_t i = 0; i < (r->bode ? r->nf : r->n); i++) {
		const void *row = r->bode ? (const void *)&r->freq[i] : (const void *)&r->rows[i];
		figure_add_point(c, r->bode ? r->freq[i].hz : r->rows[i].o.t, se->get(row));
	}
}

static void fill(struct figure *f, const struct view *v, const struct dyn_run *a, const struct dyn_run *b)
{
	memset(f, 0, sizeof *f);
	snprintf(f->title, sizeof f->title, "%s: %s", v->what, a->label);
	snprintf(f->subtitle, sizeof f->subtitle, b ? "%s (solid) and %s (dashed), thesis 4.2.1"
	         : "%s, thesis 4.2.1", model_name(a->hydraulic), b ? model_name(b->hydraulic) : "");
	snprintf(f->xlabel, sizeof f->xlabel, "%s", a->bode ? "frequency (Hz)" : "time (s)");
	snprintf(f->ylabel, sizeof f->ylabel, "%s", v->ylabel);
	snprintf(f->y2label, sizeof f->y2label, "%s", v->y2label);
	f->logx = a->bode;
	f->logy = v == &views[Y_MAGNITUDE];
	for (size_t k = 0; k < 3 && v->s[k].title; k++) {
		add_series(f, a, &v->s[k], k, 0, b != NULL);
		if (b)
			add_series(f, b, &v->s[k], k, 1, 1);
	}
}

int dyn_plot(struct session *s, int argc, char **argv)
{
	struct dyn_state *d = s->dyn;
	struct figure f;
	int y, compare = argc == 3, rc;

	if (argc < 2 || argc > 3 || (compare && strcmp(argv[2], "compare") != 0))
		return session_err(s, "usage: dynamics plot %s [compare]", choice_list(ys));
	if (arg_choice(s, "dynamics plot", ys, argv[1], &y) < 0)
		return -1;
	if (!d || !d->last.have || (!d->last.n && !d->last.nf))
		return session_err(s, "nothing to plot: run dynamics step|ramp|sine|csv|bode first");
	if ((y >= Y_MAGNITUDE) != d->last.bode)
		return session_err(s, "'%s' needs %s run first", argv[1],
		                   y >= Y_MAGNITUDE ? "a 'dynamics bode'" : "a time history (step, ramp, sine or csv)");
	if (compare && dyn_rerun(s, &d->other, &d->last, !d->last.hydraulic) < 0)
		return -1;
	fill(&f, &views[y], &d->last, compare ? &d->other : NULL);
	rc = plot_send_figure(s, &f);
	figure_free(&f);
	return rc;
}
