/* dyn-run.c - running a dynamics request: the column model built from the
 * design's settings (column.c), integrated or swept in frequency through
 * column-gsl.c, with both road wheels solved at every sample's rack
 * travel.  Progress goes to the session's status line; Ctrl-C stops. */
#include "dyn-run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "column-gsl.h"
#include "dyn-state.h"
#include "session.h"
#include "engine.h"

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

struct sampler {
	struct session *s;
	struct dyn_run *r;
	const struct steer_rig *sr;
	struct solve_warm w[2];
	double t_end, last;
};

static void progress(struct sampler *p, double t)
{
	char line[120];
	double clock = now();

	if (!p->s->sink.progress || clock - p->last < 0.25)
		return;
	p->last = clock;
	snprintf(line, sizeof line, "dynamics: t = %.3f of %.3f s", t, p->t_end);
	p->s->sink.progress(p->s->sink.ctx, line);
}

static int on_sample(void *ctx, const struct column_out *o)
{
	struct sampler *p = ctx;
	struct dyn_row *w = &p->r->rows[p->r->n++];
	struct steer_pose pose;

	w->o = *o;
	w->status = (int)steer_solve(p->sr, 0, p->sr->left_dir * o->rack, charac_mask_of(CH_STEER), p->w, &pose);
	w->left = w->status == SOLVE_OK ? pose.wheel[WHEEL_LEFT].v[CH_STEER] : NAN;
	w->right = w->status == SOLVE_OK ? pose.wheel[WHEEL_RIGHT].v[CH_STEER] : NAN;
	w->d_in = pose.d_in;
	w->d_out = pose.d_out;
	if ((p->r->n & 1023) == 0)
		progress(p, o->t);
	return p->s->interrupted;
}

/* The window: a rerun's, dyn-time, or (dyn-time auto) column_window of
 * the slowest mode's time constant.  -1 after an error. */
static int window(struct session *s, const struct column_model *m, struct dyn_run *r)
{
	double re[COLUMN_MAX_STATES], im[COLUMN_MAX_STATES];

	r->tau = NAN;
	if (r->t_end > 0)
		return 0;
	if (s->d.column.time > 0) {
		r->t_end = s->d.column.time;
		return 0;
	}
	if (column_modes(m, re, im) < 0 || isnan(r->tau = column_slowest_tau(re, m->n)))
		return session_err(s, "dyn-time auto: no mode of the model decays; set dyn-time SECONDS");
	r->t_end = fmin(3600, fmax(0.001, column_window(&r->in, r->tau)));
	return 0;
}

static int run_time(struct session *s, const struct column_model *m, struct dyn_run *r)
{
	const struct column_spec *c = &s->d.column;
	struct steer_rig sr;
	struct sampler p = { s, r, &sr, { { 0 }, { 0 } }, 0, now() };
	const char *why = NULL;
	double count;
	int stopped;
	long k;

	if (window(s, m, r) < 0)
		return -1;
	p.t_end = r->t_end;
	count = floor(r->t_end * c->rate + 1e-9) + 1;
	if (count > DYN_MAX_SAMPLES)
		return session_err(s, "dyn-time x dyn-rate gives %.0f samples; at most %d", count, DYN_MAX_SAMPLES);
	if (steer_setup(&sr, &s->d.g, &s->d.veh, &s->d.steer, &why) != SOLVE_OK)
		return session_err(s, "the design cannot be solved: %s", why ? why : "setup failed");
	r->cap = (size_t)count;
	r->rows = xrealloc(r->rows, r->cap * sizeof *r->rows);
	r->n = 0;
	k = column_simulate(m, &r->in, r->t_end, c->rate, on_sample, &p, &stopped, &why);
	if (s->sink.progress)
		s->sink.progress(s->sink.ctx, NULL);
	if (k < 0)
		return session_err(s, "%s", why);
	if (stopped)
		return session_err(s, "interrupted at t = %.3f s; the %zu samples so far are kept",
		                   r->n ? r->rows[r->n - 1].o.t : 0.0, r->n);
	return 0;
}

/* Phase in degrees, continued from the previous one (no 360 deg jumps). */
static double unwrap(double re, double im, double prev, int first)
{
	double ph = atan2(im, re) * 180 / M_PI;
	while (!first && ph - prev > 180)
		ph -= 360;
	while (!first && ph - prev < -180)
		ph += 360;
	return ph;
}

static int run_bode(struct session *s, const struct column_model *m, struct dyn_run *r)
{
	r->freq = xrealloc(r->freq, (size_t)r->nfreq * sizeof *r->freq);
	r->nf = 0;
	for (long i = 0; i < r->nfreq; i++) {
		struct dyn_freq *f = &r->freq[r->nf];
		double rack[2], torque[2];
		f->hz = r->from * pow(r->to / r->from, (double)i / (double)(r->nfreq - 1));
		if (s->interrupted)
			return session_err(s, "interrupted");
		if (column_response(m, f->hz, rack, torque) < 0)
			return session_err(s, "the model is singular at %g Hz", f->hz);
		f->rack_mag = hypot(rack[0], rack[1]);
		f->torque_mag = hypot(torque[0], torque[1]);
		f->rack_phase = unwrap(rack[0], rack[1], i ? f[-1].rack_phase : 0, i == 0);
		f->torque_phase = unwrap(torque[0], torque[1], i ? f[-1].torque_phase : 0, i == 0);
		r->nf++;
	}
	return 0;
}

int dyn_model_build(struct session *s, int hydraulic, struct column_model *m)
{
	struct column_spec c = s->d.column;
	const char *why;

	c.hydraulic = hydraulic;
	if (column_model_build(&c, s->d.steer.pinion_radius, m, &why) < 0)
		return session_err(s, "%s", why);
	return 0;
}

int dyn_execute(struct session *s, struct dyn_run *r)
{
	struct column_model m;

	if (dyn_model_build(s, r->hydraulic, &m) < 0)
		return -1;
	r->have = 1;
	return r->bode ? run_bode(s, &m, r) : run_time(s, &m, r);
}

int dyn_rerun(struct session *s, struct dyn_run *dst, const struct dyn_run *src, int hydraulic)
{
	dyn_run_free(dst);
	dst->bode = src->bode;
	dst->in = src->in;        /* a table input's samples stay owned by src */
	dst->from = src->from;
	dst->to = src->to;
	dst->nfreq = src->nfreq;
	dst->hydraulic = hydraulic;
	memcpy(dst->label, src->label, sizeof dst->label);
	dst->t_end = src->t_end;  /* one window for both models */
	return dyn_execute(s, dst);
}

