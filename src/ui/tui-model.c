/* tui-model.c - the numbers the full-screen view shows.
 *
 * Statics at design, the ranges of the characteristics over the design's
 * wheel-travel sweep, the Ackermann percentage at a fixed inner angle,
 * the cost (the engine's, as `cost` prints it), the plausibility
 * warnings (`check`) and the samples of the curve panel.  Reads the session, never writes the design
 * and never reports to the session's sink: a design that cannot be solved
 * or a pose that cannot be reached becomes a reason in the model. */
#include "engine.h"
#include "tui-model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cmd.h"

/* The curves the plot panel cycles through: the CF_TUI characteristics,
 * in table order. */
int tui_curve_count(void)
{
	int ids[CH_COUNT];
	return charac_list(CF_TUI, ids);
}

int tui_curve_id(int i)
{
	int ids[CH_COUNT], n = charac_list(CF_TUI, ids);
	return ids[((i % n) + n) % n];
}

const char *tui_axis_name(int axis)
{
	return axis == AXIS_RACK ? "rack" : "travel";
}

/* The optimizer's problem marks free coordinates in the design. */
int tui_point_free(const struct session *s, int pt, int axis)
{
	if (pt < 0 || pt >= PT_COUNT || axis < 0 || axis > 2)
		return 0;
	return s->d.prob.free[pt][axis] != 0;
}

static double now_ms(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return 1e3 * (double)t.tv_sec + 1e-6 * (double)t.tv_nsec;
}

void tui_model_init(struct tui_model *m)
{
	memset(m, 0, sizeof *m);
	table_init(&m->sweep);
}

void tui_model_free(struct tui_model *m)
{
	table_free(&m->sweep);
	free(m->cx);
	free(m->cy);
	m->cx = m->cy = NULL;
	m->curve_cap = m->ncurve = 0;
}

/* ---- a sink that keeps what it is told ---- */

static void cap_out(void *ctx, const char *text) { sb_add(&((struct tui_capture *)ctx)->out, text); }
static void cap_err(void *ctx, const char *text) { sb_add(&((struct tui_capture *)ctx)->err, text); }

void tui_capture_begin(struct session *s, struct tui_capture *c)
{
	sb_init(&c->out);
	sb_init(&c->err);
	c->sink = s->sink;
	c->cmd = s->cmd;
	c->loc = s->loc;
	s->sink = (struct sink){ .out = cap_out, .err = cap_err, .ctx = c };
	s->loc = NULL;
}

void tui_capture_end(struct session *s, struct tui_capture *c)
{
	s->sink = c->sink;
	s->cmd = c->cmd;
	s->loc = c->loc;
	sb_free(&c->out);
	sb_free(&c->err);
}

/* The rig, or NULL with the reason in m->why; reports nothing. */
static const struct rig *rig_quietly(struct tui_model *m, struct session *s)
{
	struct tui_capture c;
	const struct rig *r;

	tui_capture_begin(s, &c);
	r = session_rig(s);
	tui_capture_end(s, &c);
	if (!r)
		snprintf(m->why, sizeof m->why, "the design cannot be solved: %s",
		         s->rig_why ? s->rig_why : solve_reason(s->rig_status));
	return r;
}

/* ---- the analysis ---- */

const int tui_statics_ids[TUI_NSTATICS] = {
	CH_CASTER, CH_KPI, CH_SCRUB, CH_TRAIL, CH_RC_HEIGHT, CH_ANTI_DIVE, CH_ANTI_LIFT, CH_RC_LATERAL,
};
const int tui_range_ids[TUI_NRANGES] = { CH_CAMBER, CH_TOE, CH_TRACK, CH_CASTER, CH_KPI, CH_RC_HEIGHT };

static void ranges(struct tui_model *m)
{
	for (int j = 0; j < CH_COUNT; j++)
		m->lo[j] = m->hi[j] = NAN;
	m->nfail = 0;
	for (size_t i = 0; i < m->sweep.n; i++) {
		const struct charac *c = &m->sweep.row[i];
		if (c->status != SOLVE_OK) {
			if (m->nfail++ == 0) {
				m->fail_status = c->status;
				m->fail_travel = c->v[CH_TRAVEL];
			}
			continue;
		}
		for (int j = 0; j < CH_COUNT; j++) {
			double v = c->v[j];
			if (isnan(v))
				continue;
			if (isnan(m->lo[j]) || v < m->lo[j])
				m->lo[j] = v;
			if (isnan(m->hi[j]) || v > m->hi[j])
				m->hi[j] = v;
		}
	}
}

static void travel_sweep(struct tui_model *m, const struct rig *r, const struct session *s)
{
	struct sweep_spec sp = { SWEEP_TRAVEL, s->d.travel, { 0, 0, 1 } };
	const char *why;

	if (sweep_run(r, &sp, charac_mask_ids(tui_range_ids, TUI_NRANGES), &m->sweep, &why) != 0)
		m->sweep.n = 0;
	ranges(m);
}

static void ackermann(struct tui_model *m, const struct session *s)
{
	struct steer_rig sr;
	struct steer_pose p;
	const char *why = NULL;
	enum solve_status st = steer_setup(&sr, &s->d.g, &s->d.veh, &s->d.steer, &why);

	m->ack_rack = m->ack_pct = m->ack_out = m->ack_err = NAN;
	m->ack_why = NULL;
	if (st == SOLVE_OK)
		st = steer_rack_for_inner(&sr, 0, 1, TUI_ACK_INNER, &m->ack_rack);
	else
		m->ack_why = why;
	if (st == SOLVE_OK)
		st = steer_solve(&sr, 0, m->ack_rack, CM(CG_WHEEL), NULL, &p);
	m->ack_status = st;
	if (st != SOLVE_OK) {
		if (!m->ack_why)
			m->ack_why = solve_reason(st);
		return;
	}
	m->ack_pct = p.ack_angle;
	m->ack_out = p.d_out;
	m->ack_err = p.error;
}

/* The cost, as the `cost` command computes it (the engine's cost_eval);
 * the screen words it to fit its panel. */
static void cost(struct tui_model *m, struct session *s)
{
	cost_eval(&s->d, &m->cost);
}

void tui_model_analyse(struct tui_model *m, struct session *s)
{
	double t0 = now_ms();
	const struct rig *r = rig_quietly(m, s);
	struct pose p;

	m->rig_ok = r != NULL;
	if (r) {
		solve_pose(r, 0, 0, NULL, &p);
		charac_compute(r, &p, charac_mask_ids(tui_statics_ids, TUI_NSTATICS), &m->at_design);
		travel_sweep(m, r, s);
	} else {
		m->sweep.n = 0;
		ranges(m);
	}
	ackermann(m, s);
	cost(m, s);
	m->nwarn = sanity_run(&s->d.g, m->warn);
	m->gen = s->gen;
	m->compute_ms = now_ms() - t0;
}

static void curve_reserve(struct tui_model *m, size_t n)
{
	if (n > m->curve_cap) {
		m->cx = xrealloc(m->cx, n * sizeof *m->cx);
		m->cy = xrealloc(m->cy, n * sizeof *m->cy);
		m->curve_cap = n;
	}
	m->ncurve = n;
}

void tui_model_curve(struct tui_model *m, struct session *s, int curve, int axis, size_t n)
{
	const struct range *rg = axis == AXIS_RACK ? &s->d.rack : &s->d.travel;
	const struct rig *r = rig_quietly(m, s);
	struct solve_warm w = { 0 };
	int id = tui_curve_id(curve);

	curve_reserve(m, n < 2 ? 2 : n);
	m->curve = curve;
	m->axis = axis;
	m->curve_fail = 0;
	for (size_t i = 0; i < m->ncurve; i++) {
		double x = rg->from + (rg->to - rg->from) * (double)i / (double)(m->ncurve - 1);
		struct pose p;
		struct charac c;
		m->cx[i] = x;
		m->cy[i] = NAN;
		if (!r)
			continue;
		charac_solve(r, axis == AXIS_TRAVEL ? x : 0, axis == AXIS_RACK ? x : 0, charac_mask_of(id), &w,
		             &p, &c);
		m->cy[i] = c.v[id];
		if (p.status != SOLVE_OK && m->curve_fail++ == 0)
			m->curve_status = p.status;
	}
	if (!r) {
		m->curve_fail = m->ncurve;
		m->curve_status = s->rig_status;
	}
}

/* ---- layout ---- */

static struct tui_rect rect(int y, int x, int h, int w)
{
	return (struct tui_rect){ y, x, h, w };
}

void tui_layout(int w, int h, int geom, struct tui_layout *l)
{
	int top, pw = 42;

	memset(l, 0, sizeof *l);
	l->w = w;
	l->h = h;
	l->too_small = w < TUI_MIN_W || h < TUI_MIN_H;
	l->message = rect(h - 1, 0, 1, w); /* where questions go, even when too small */
	if (l->too_small)
		return;
	top = 13 + (h - TUI_MIN_H) / 3;
	if (top > 19)
		top = 19;
	l->title = rect(0, 0, 1, w);
	l->points = rect(1, 0, top, pw);
	l->info = rect(1, pw, top, w - pw);
	l->curve = rect(1 + top, 0, h - 3 - top, w);
	if (geom) {
		l->info = rect(1, pw, 0, 0);
		l->geom = rect(1, pw, h - 3, w - pw);
		l->curve.w = pw;
	}
	l->message = rect(h - 2, 0, 1, w);
	l->status = rect(h - 1, 0, 1, w);
}
