/* study.c - sensitivity, tolerance and parametric studies on copies of a
 * design.
 *
 * The solver's velocity analysis differentiates along the motion (with
 * respect to the lower-arm angle), not with respect to the hard points,
 * so the sensitivities are central differences; SENS_STEP is small
 * against the mechanism (links of 100s of mm) and large against the
 * solver's noise (1e-12 deg), and the tests check it against twice the
 * step.  No I/O. */
#include "evaluate.h"
#include "study.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cost.h"
#include "design.h"
#include "rng.h"
#include "xalloc.h"

size_t study_all_coords(const struct design *d, struct coord *c)
{
	size_t n = 0;
	for (int p = 0; p < PT_COUNT; p++)
		for (int a = 0; geom_has(&d->g, p) && a < 3; a++)
			c[n++] = (struct coord){ p, a };
	return n;
}

size_t study_free_coords(const struct design *d, struct coord *c)
{
	size_t n = 0;
	for (int p = 0; p < PT_COUNT; p++)
		for (int a = 0; a < 3; a++)
			if (d->prob.free[p][a])
				c[n++] = (struct coord){ p, a };
	return n;
}

static double *coord_at(struct design *d, struct coord c)
{
	return v3_at(&d->g.pt[c.pt], c.axis);
}

static int stopped(const struct study_cb *cb)
{
	return cb && cb->stop && cb->stop(cb->ctx);
}

static void progress(const struct study_cb *cb, size_t done, size_t n)
{
	if (cb && cb->progress)
		cb->progress(cb->ctx, done, n);
}

/* ---- sensitivity ---- */

size_t sens_eval(const struct design *d, const struct coord *c, size_t n, metric_set want,
                 double h, double *out, double base[MT_COUNT])
{
	struct design *w = xmalloc(sizeof *w);
	size_t bad = 0;

	*w = *d;
	metric_eval(d, want, base, NULL);
	for (size_t i = 0; i < n; i++) {
		double *x = coord_at(w, c[i]), x0 = *x, hi[MT_COUNT], lo[MT_COUNT];
		int nan = 0;
		*x = x0 + h;
		metric_eval(w, want, hi, NULL);
		*x = x0 - h;
		metric_eval(w, want, lo, NULL);
		*x = x0;
		for (int k = 0; k < MT_COUNT; k++) {
			double *o = &out[i * MT_COUNT + (size_t)k];
			*o = (want & METRIC_BIT(k)) ? (hi[k] - lo[k]) / (2 * h) : NAN;
			if (fabs(*o) < SENS_NOISE)
				*o = 0;
			nan |= (want & METRIC_BIT(k)) && isnan(*o);
		}
		bad += (size_t)nan;
	}
	free(w);
	return bad;
}

/* ---- tolerance ---- */

static int tol_check(const struct tol_spec *sp, const char **why)
{
	if (sp->n < 1 || sp->n > TOL_MAX_SAMPLES)
		return *why = "the sample count must be 1 to 100000 (run more seeds for more)", -1;
	if (sp->nc < 1 || sp->nc > STUDY_MAX_COORDS)
		return *why = "no coordinates to perturb", -1;
	for (size_t j = 0; j < sp->nc; j++)
		if (!(sp->tol[j] >= 0 && sp->tol[j] <= 1000))
			return *why = "a tolerance must be 0 to 1000 mm", -1;
	if (!sp->want)
		return *why = "no metrics", -1;
	return 0;
}

static int breaks_constraints(const struct design *d)
{
	return problem_violation(d) > 0;
}

static void one_sample(const struct design *d, const struct tol_spec *sp, size_t i,
                       struct design *w, struct tol_result *r)
{
	struct rng g;
	double *dx = &r->dx[i * sp->nc], *m = &r->m[i * MT_COUNT];

	*w = *d;
	rng_stream(&g, sp->seed, i);
	for (size_t j = 0; j < sp->nc; j++) {
		double u = sp->dist == TOL_UNIFORM ? 2 * rng_uniform(&g) - 1 : rng_normal(&g) / 3;
		dx[j] = sp->tol[j] * u;
		*coord_at(w, sp->c[j]) += dx[j];
	}
	for (int k = 0; k < MT_COUNT; k++)
		m[k] = NAN;
	r->status[i] = metric_eval(w, sp->want, m, NULL) ? TOL_FAILED : TOL_OK;
	r->breaks[i] = r->status[i] == TOL_OK && breaks_constraints(w);
	if (r->status[i] == TOL_FAILED)
		for (int k = 0; k < MT_COUNT; k++)
			m[k] = NAN;
	r->failed += r->status[i] == TOL_FAILED;
	r->breaking += r->breaks[i];
}

int tol_run(const struct design *d, const struct tol_spec *sp, const struct study_cb *cb,
            struct tol_result *r, const char **why)
{
	struct design *w;

	memset(r, 0, sizeof *r);
	if (tol_check(sp, why) < 0)
		return -1;
	w = xmalloc(sizeof *w);
	r->nc = sp->nc;
	r->dx = xcalloc(sp->n * sp->nc, sizeof *r->dx);
	r->m = xcalloc(sp->n * MT_COUNT, sizeof *r->m);
	r->status = xcalloc(sp->n, 1);
	r->breaks = xcalloc(sp->n, 1);
	for (size_t i = 0; i < sp->n; i++) {
		if (stopped(cb)) {
			r->stopped = 1;
			break;
		}
		one_sample(d, sp, i, w, r);
		r->n = i + 1;
		if ((i + 1) % 500 == 0)
			progress(cb, i + 1, sp->n);
	}
	free(w);
	return 0;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static double quantile(const double *v, size_t n, double q)
{
	double pos = q * (double)(n - 1), f = floor(pos);
	size_t i = (size_t)f;
	return i + 1 < n ? v[i] + (pos - f) * (v[i + 1] - v[i]) : v[n - 1];
}

void tol_stats(const struct tol_result *r, int k, struct tol_stat *st)
{
	double *v = xmalloc((r->n ? r->n : 1) * sizeof *v), sum = 0, ss = 0;
	size_t n = 0;

	for (size_t i = 0; i < r->n; i++)
		if (r->status[i] == TOL_OK)
			v[n++] = r->m[i * MT_COUNT + (size_t)k];
	memset(st, 0, sizeof *st);
	st->n = n;
	st->mean = st->sd = st->min = st->max = st->p5 = st->p95 = NAN;
	if (n > 0) {
		for (size_t i = 0; i < n; i++) /* shifted by the first: exact when all are equal */
			sum += v[i] - v[0];
		st->mean = v[0] + sum / (double)n;
		for (size_t i = 0; i < n; i++)
			ss += (v[i] - st->mean) * (v[i] - st->mean);
		st->sd = n > 1 ? sqrt(ss / (double)(n - 1)) : 0;
		qsort(v, n, sizeof *v, cmp_double);
		st->min = v[0];
		st->max = v[n - 1];
		st->p5 = quantile(v, n, 0.05);
		st->p95 = quantile(v, n, 0.95);
	}
	free(v);
}

void tol_free(struct tol_result *r)
{
	free(r->dx);
	free(r->m);
	free(r->status);
	free(r->breaks);
	memset(r, 0, sizeof *r);
}

/* ---- parametric ---- */

int param_run(const struct design *d, const struct param_spec *sp, const struct study_cb *cb,
              struct param_result *r, const char **why)
{
	struct design *w;

	memset(r, 0, sizeof *r);
	r->n[0] = sweep_count(&sp->r[0]);
	r->n[1] = sp->ndim == 2 ? sweep_count(&sp->r[1]) : 1;
	if (r->n[0] == 0 || r->n[1] == 0 || r->n[0] * r->n[1] > PARAM_MAX_ROWS)
		return *why = "the study range is not valid (FROM TO STEP, STEP > 0, at most 100000 designs)", -1;
	r->x = xcalloc(r->n[0] * r->n[1] * 2, sizeof *r->x);
	r->m = xcalloc(r->n[0] * r->n[1] * MT_COUNT, sizeof *r->m);
	w = xmalloc(sizeof *w);
	*w = *d;
	for (size_t j = 0; j < r->n[1] && !r->stopped; j++)
		for (size_t i = 0; i < r->n[0]; i++) {
			size_t row = j * r->n[0] + i;
			double *x = &r->x[row * 2], *m = &r->m[row * MT_COUNT];
			if ((r->stopped = stopped(cb)) != 0)
				break;
			x[0] = sweep_at(&sp->r[0], i);
			x[1] = sp->ndim == 2 ? sweep_at(&sp->r[1], j) : NAN;
			*coord_at(w, sp->c[0]) = x[0];
			if (sp->ndim == 2)
				*coord_at(w, sp->c[1]) = x[1];
			for (int k = 0; k < MT_COUNT; k++)
				m[k] = NAN;
			r->failed += metric_eval(w, sp->want, m, NULL) != 0;
			r->rows = row + 1;
			if ((row + 1) % 200 == 0)
				progress(cb, row + 1, r->n[0] * r->n[1]);
		}
	free(w);
	return 0;
}

void param_free(struct param_result *r)
{
	free(r->x);
	free(r->m);
	memset(r, 0, sizeof *r);
}
