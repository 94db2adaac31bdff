/* optim-kkt.c - the first-order optimality measure of a result.
 *
 * At a local optimum x of f under constraints c_k(x) <= 0 and the bounds,
 * the gradient of f is balanced by the active constraints' gradients with
 * nonnegative multipliers (the KKT conditions): grad f + sum l_k grad c_k
 * = 0, l_k >= 0, the bounds' own multipliers taking the components that
 * push out of the box.  The measure is what is left of that balance with
 * the best multipliers: the gradients by central differences in the
 * optimizer's scaled variables (each coordinate over its bounds' width, so
 * the residual is objective per bound width), the constraints within
 * ACTIVE of their limit (by their own linearisation, in the same scaled
 * units) or past it counted active, the multipliers fitted by nonnegative
 * least squares (optim_nnls).  A constraint whose fitted multiplier would
 * be negative (the objective falls by leaving it) is held at zero, and
 * what it would have balanced stays in the residual.  keep-tie-rod as an
 * equality has a multiplier of either sign.  With no constraint active it
 * is the projected gradient's norm.  No NLopt here. */
#include "optim-eval.h"

#include <stdlib.h>
#include <string.h>

#include "engine.h"

#define KKT_STEP 1e-5 /* central-difference step, scaled units */
#define ACTIVE 1e-4   /* a constraint this near its limit (scaled) is active */

/* The objective's and every constraint's gradient at x (central, or
 * one-sided at a bound): df[n], dc[ncons][n] row-major, dt[n] of the
 * tie-rod equality. */
static void gradients(struct ctx *c, const double *x, double *df, double *dc, double *dt)
{
	double xs[VAR_MAX];
	int n = c->n;

	memcpy(xs, x, (size_t)n * sizeof *x);
	for (int i = 0; i < n; i++) {
		double a = fmax(0, x[i] - KKT_STEP), b = fmin(1, x[i] + KKT_STEP);
		const struct point *p, *m;
		double tp = 0, tm = 0;
		xs[i] = b;
		p = optim_point(c, xs);
		if (c->equality)
			tp = optim_tie_error(c, xs);
		xs[i] = a;
		m = optim_point(c, xs);
		if (c->equality)
			tm = optim_tie_error(c, xs);
		xs[i] = x[i];
		df[i] = (p->f - m->f) / (b - a);
		dt[i] = (tp - tm) / (b - a);
		for (int k = 0; k < c->ncons; k++)
			dc[k * n + i] = (p->cons[k] - m->cons[k]) / (b - a);
	}
}

double optim_kkt(struct ctx *c, const double *x, struct kkt *out)
{
	int n = c->n, k = 0, most = c->ncons + 1 + n;
	double *dc = xmalloc(((size_t)c->ncons + 1) * (size_t)n * sizeof *dc);
	double *rows = xmalloc((size_t)most * (size_t)n * sizeof *rows);
	double *lmin = xmalloc((size_t)most * sizeof *lmin), *l = xmalloc((size_t)most * sizeof *l);
	double df[VAR_MAX], dt[VAR_MAX];
	const struct point *q;

	memset(out, 0, sizeof *out);
	gradients(c, x, df, dc, dt);
	q = optim_point(c, x);
	for (int j = 0; j < c->ncons; j++) {
		double norm = 0;
		for (int i = 0; i < n; i++)
			norm += dc[j * n + i] * dc[j * n + i];
		norm = sqrt(norm);
		if (norm == 0 || !(q->cons[j] >= -ACTIVE * norm))
			continue;
		memcpy(rows + k * n, dc + j * n, (size_t)n * sizeof *rows);
		lmin[k++] = 0;
		out->constraints++;
	}
	if (c->equality) {
		memcpy(rows + k * n, dt, (size_t)n * sizeof *rows);
		lmin[k++] = -HUGE_VAL;
		out->constraints++;
	}
	for (int i = 0; i < n; i++) /* x_i >= 0 is -x_i <= 0; x_i <= 1 is x_i - 1 <= 0 */
		if (x[i] <= 1e-9 || x[i] >= 1 - 1e-9) {
			memset(rows + k * n, 0, (size_t)n * sizeof *rows);
			rows[k * n + i] = x[i] <= 1e-9 ? -1 : 1;
			lmin[k++] = 0;
			out->bounds++;
		}
	for (int i = 0; i < n; i++)
		out->gradient += df[i] * df[i];
	out->gradient = sqrt(out->gradient);
	out->residual = optim_nnls(n, k, df, rows, lmin, l);
	free(dc);
	free(rows);
	free(lmin);
	free(l);
	return out->residual;
}
