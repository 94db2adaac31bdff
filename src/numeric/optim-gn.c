/* optim-gn.c - Gauss-Newton steps on the weighted cost, before SLSQP.
 *
 * The squares form of the cost is a sum of squares of residuals r(x)
 * (cost.h), small at a good design: there the Gauss-Newton model
 * |r + J d|^2, J the residuals' Jacobian, is the cost's curvature to
 * within those residuals.  SLSQP, whose quasi-Newton model is built from
 * gradients alone, crawls along the narrow valleys of such a cost (185
 * iterations on the SUV's 18 coordinates, 3500 evaluations); with the
 * model it takes a dozen or two steps.  Each step: the Jacobians of the
 * residuals and of the constraints by forward differences (n + 1 cost
 * evaluations, as one SLSQP gradient), then the step that minimises the
 * model under the linearised constraints within a trust region, damped
 * Levenberg-Marquardt fashion (step: a least-distance problem, solved
 * exactly through nonnegative least squares, optim-nnls.c).  If the
 * linearised constraints cannot be held within the region, each violation
 * is halved instead, or held.  The step is taken if it lowers the merit
 * cost + M max(0, violation) by a fair part of what the model promised;
 * the region and the damping follow that agreement.  It ends when the
 * model promises no more, the region is below the finite differences'
 * reach, or a point cannot be evaluated (a failed pose: its residuals
 * are not the cost's).  SLSQP then goes on from its last point (optim.c),
 * so that what stops the run, and what the run reports, is SLSQP's, as
 * without it.  No NLopt here. */
#include "optim-eval.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "engine.h"

#define GN_ITERS 60      /* steps at most */
#define GN_STEP 1e-6     /* forward-difference step, scaled units (as optim.c's) */
#define GN_REGION 0.2    /* first trust region, scaled units (a fifth of each range) */
#define GN_REGION_MIN 1e-7
#define GN_DAMP 1e-3     /* first damping, of J'J's largest diagonal */
#define GN_DAMP_MIN 1e-9
#define GN_PROMISE 1e-12 /* a model that promises less (relative) ends it */

int optim_gn_setup(struct ctx *c, const struct design *start)
{
	const struct optim_opts *o = c->o;

	if (!o->gn || o->obj.kind != OBJ_COST || c->epi || c->nrc || c->equality || c->n != c->nx)
		return 0;
	if ((c->nres = cost_residual_count(&start->cost)) == 0)
		return 0;
	c->work = xmalloc(c->nres * sizeof *c->work);
	return 1;
}

/* The state at the current point: residuals, constraints, cost. */
struct here { double *r, *g, f, v; };

static void take(const struct ctx *c, const struct point *q, struct here *h)
{
	memcpy(h->r, q->res, c->nres * sizeof *h->r);
	memcpy(h->g, q->cons, (size_t)c->ncons * sizeof *h->g);
	h->f = q->f;
	h->v = 0;
	for (int k = 0; k < c->ncons; k++)
		h->v = fmax(h->v, q->cons[k]);
}

struct model { double *J, *G, H[VAR_MAX * VAR_MAX], b[VAR_MAX]; };

/* The Jacobians at x by forward differences, then H = J'J and b = J'r.
 * -1: a point could not be evaluated; 1: the run is to stop. */
static int jacobians(struct ctx *c, const double *x, const struct here *h, struct model *md)
{
	int n = c->n, m = c->ncons;
	size_t nr = c->nres;
	double xs[VAR_MAX];

	memcpy(xs, x, (size_t)n * sizeof *x);
	for (int i = 0; i < n; i++) {
		double dx = x[i] + GN_STEP <= 1 ? GN_STEP : -GN_STEP;
		const struct point *q;
		xs[i] = x[i] + dx;
		q = optim_point(c, xs);
		xs[i] = x[i];
		if (c->stopped || c->spent)
			return 1;
		if (!q->ok || !q->res)
			return -1;
		for (size_t k = 0; k < nr; k++)
			md->J[k * (size_t)n + (size_t)i] = (q->res[k] - h->r[k]) / dx;
		for (int k = 0; k < m; k++)
			md->G[k * n + i] = (q->cons[k] - h->g[k]) / dx;
	}
	memset(md->H, 0, sizeof md->H);
	memset(md->b, 0, sizeof md->b);
	for (size_t k = 0; k < nr; k++) {
		const double *row = md->J + k * (size_t)n;
		for (int i = 0; i < n; i++) {
			md->b[i] += row[i] * h->r[k];
			for (int j = 0; j <= i; j++)
				md->H[i * n + j] += row[i] * row[j];
		}
	}
	for (int i = 0; i < n; i++)
		for (int j = 0; j < i; j++)
			md->H[j * n + i] = md->H[i * n + j];
	return 0;
}

/* The price of a unit of violation in the merit cost + M max(0, c_k):
 * ten times the largest multiplier that a constraint near its limit
 * (within a twentieth of the box, linearised) or past it could need to
 * balance the cost's gradient alone.  Priced afresh at each point, so
 * that near the optimum, where the gradient is small, a violation of
 * round-off size does not outweigh the cost's last gains. */
static double price(const struct ctx *c, const struct model *md, const struct here *h)
{
	int n = c->n;
	double gb = 0, M = 0;

	for (int i = 0; i < n; i++)
		gb += 4 * md->b[i] * md->b[i];
	gb = sqrt(gb);
	for (int k = 0; k < c->ncons; k++) {
		double gn = 0;
		for (int i = 0; i < n; i++)
			gn += md->G[k * n + i] * md->G[k * n + i];
		gn = sqrt(gn);
		if (gn > 1e-12 && h->g[k] > -0.05 * gn)
			M = fmax(M, 10 * gb / gn);
	}
	return M;
}

/* H + eps I = R'R, R upper triangular (row-major); eps, mu of H's
 * largest diagonal, damps the model (Levenberg-Marquardt) and keeps it
 * definite where J has no rank. */
static void cholesky(const double *H, int n, double mu, double *R)
{
	double eps = 0;
	for (int i = 0; i < n; i++)
		eps = fmax(eps, H[i * n + i]);
	eps = mu * eps + 1e-300;
	memset(R, 0, (size_t)(n * n) * sizeof *R);
	for (int i = 0; i < n; i++)
		for (int j = i; j < n; j++) {
			double s = H[i * n + j] + (i == j ? eps : 0);
			for (int k = 0; k < i; k++)
				s -= R[k * n + i] * R[k * n + j];
			R[i * n + j] = i == j ? sqrt(fmax(s, eps)) : s / R[i * n + i];
		}
}

/* R' x = b (forward substitution). */
static void solve_rt(const double *R, int n, const double *b, double *x)
{
	for (int i = 0; i < n; i++) {
		double s = b[i];
		for (int k = 0; k < i; k++)
			s -= R[k * n + i] * x[k];
		x[i] = s / R[i * n + i];
	}
}

/* R x = y (back substitution). */
static void solve_r(const double *R, int n, const double *y, double *x)
{
	for (int i = n - 1; i >= 0; i--) {
		double s = y[i];
		for (int k = i + 1; k < n; k++)
			s -= R[i * n + k] * x[k];
		x[i] = s / R[i * n + i];
	}
}

/* The least-distance problem min |z| subject to Gz >= h (rows of A: -G,
 * and g: see step) by its dual, nonnegative least squares (Lawson and
 * Hanson, ch. 23): u >= 0 minimising |E u - f|, E = [G'; h'], f = e_n+1;
 * then z = -r_1..n / r_n+1 from the residual r.  -1 if the rows cannot
 * all hold (r = 0). */
static int least_distance(int n, int m, const double *G, const double *h, double *z)
{
	double *A = xmalloc((size_t)m * (size_t)(n + 1) * sizeof *A), *u = xmalloc((size_t)m * sizeof *u);
	double *lmin = xcalloc((size_t)m, sizeof *lmin), f[VAR_MAX + 1] = { 0 }, r[VAR_MAX + 1];
	int ok;

	f[n] = -1;
	for (int k = 0; k < m; k++) {
		memcpy(A + k * (n + 1), G + k * n, (size_t)n * sizeof *A);
		A[k * (n + 1) + n] = h[k];
	}
	optim_nnls(n + 1, m, f, A, lmin, u);
	memcpy(r, f, sizeof r);
	for (int k = 0; k < m; k++)
		for (int i = 0; i <= n; i++)
			r[i] += A[k * (n + 1) + i] * u[k];
	ok = r[n] < -1e-12;
	for (int i = 0; i < n; i++)
		z[i] = ok ? -r[i] / r[n] : 0;
	free(A);
	free(u);
	free(lmin);
	return ok ? 0 : -1;
}

/* Whether d holds the linearised constraints g + G d <= 0 to within a
 * tenth of the feasibility tolerance (the dual's round-off). */
static int holds(int n, int m, const double *G, const double *g, const double *d)
{
	for (int k = 0; k < m; k++) {
		double s = g[k];
		for (int i = 0; i < n; i++)
			s += G[k * n + i] * d[i];
		if (s > FEAS_TOL / 10)
			return 0;
	}
	return 1;
}

/* The step d within [lo, hi] that minimises the model under the
 * linearised constraints: in y = R d the model is |y + c|^2 (c = R^-T b,
 * plus a constant), so the step is the point of the polyhedron nearest
 * -c, a least-distance problem in z = y + c.  The box becomes rows of
 * R^-1.  If the linearised constraints cannot be held within the region,
 * each violation is halved; if not even that, held where it is. */
static void step(const struct ctx *c, const struct model *md, const struct here *h, const double *lo,
                 const double *hi, double mu, double *d)
{
	static const double zero[VAR_MAX];
	int n = c->n, m = c->ncons, rows = m + 2 * n;
	double R[VAR_MAX * VAR_MAX], cv[VAR_MAX], y[VAR_MAX], e[VAR_MAX], w[VAR_MAX];
	double *A = xmalloc((size_t)rows * (size_t)n * sizeof *A), *Gz = xmalloc((size_t)rows * (size_t)n * sizeof *Gz);
	double *g = xmalloc((size_t)rows * sizeof *g), *hz = xmalloc((size_t)rows * sizeof *hz);

	cholesky(md->H, n, mu, R);
	solve_rt(R, n, md->b, cv);
	for (int k = 0; k < m; k++)
		solve_rt(R, n, md->G + k * n, A + k * n); /* row k of G R^-1 */
	for (int i = 0; i < n; i++) {
		memcpy(e, zero, sizeof e);
		e[i] = 1;
		solve_rt(R, n, e, w); /* row i of R^-1 */
		for (int j = 0; j < n; j++) {
			A[(m + 2 * i) * n + j] = w[j];
			A[(m + 2 * i + 1) * n + j] = -w[j];
		}
		g[m + 2 * i] = -hi[i];
		g[m + 2 * i + 1] = lo[i];
	}
	memcpy(d, zero, (size_t)n * sizeof *d);
	for (int tries = 0; tries < 3; tries++) {
		for (int k = 0; k < m; k++)
			g[k] = h->g[k] - 0.5 * tries * fmax(0, h->g[k]);
		for (int k = 0; k < rows; k++) { /* g + A y <= 0, y = z - c: -A z >= g - A c */
			hz[k] = g[k];
			for (int j = 0; j < n; j++) {
				Gz[k * n + j] = -A[k * n + j];
				hz[k] -= A[k * n + j] * cv[j];
			}
		}
		if (least_distance(n, rows, Gz, hz, y) < 0)
			continue;
		for (int j = 0; j < n; j++)
			y[j] -= cv[j];
		solve_r(R, n, y, d);
		for (int i = 0; i < n; i++)
			d[i] = fmin(hi[i], fmax(lo[i], d[i]));
		if (holds(n, m, md->G, g, d))
			break;
		memcpy(d, zero, (size_t)n * sizeof *d);
	}
	free(A);
	free(Gz);
	free(g);
	free(hz);
}

/* The violation step d leaves, of the linearisation. */
static double left(const struct ctx *c, const struct model *md, const struct here *h, const double *d)
{
	double t = 0;
	for (int k = 0; k < c->ncons; k++) {
		double s = h->g[k];
		for (int i = 0; i < c->n; i++)
			s += md->G[k * c->n + i] * d[i];
		t = fmax(t, s);
	}
	return t;
}

/* The model's merit at step d: |r + J d|^2 + M t, t the violation left. */
static double model_at(const struct ctx *c, const struct model *md, const struct here *h, const double *d,
                       double t, double M)
{
	int n = c->n;
	double f = h->f;
	for (int i = 0; i < n; i++) {
		double hd = 0;
		for (int j = 0; j < n; j++)
			hd += md->H[i * n + j] * d[j];
		f += d[i] * (hd + 2 * md->b[i]);
	}
	return f + M * t;
}

/* One run; see the file's comment. */
static int gn_run(struct ctx *c, double *x, struct model *md, struct here *h, struct here *trial)
{
	int n = c->n, fresh = 1;
	double region = GN_REGION, M = 0, mu = GN_DAMP;
	const struct point *q = optim_point(c, x);

	if (c->stopped || c->spent)
		return 1;
	if (!q->ok || !q->res)
		return 0;
	take(c, q, h);
	for (int it = 0; it < GN_ITERS; it++) {
		double lo[VAR_MAX], hi[VAR_MAX], d[VAR_MAX], xt[VAR_MAX], t, big = 0, merit, pred, rho;
		if (fresh) {
			int rc = jacobians(c, x, h, md);
			if (rc)
				return rc > 0;
			M = price(c, md, h);
			fresh = 0;
		}
		for (int i = 0; i < n; i++) {
			lo[i] = fmax(-x[i], -region);
			hi[i] = fmin(1 - x[i], region);
		}
		step(c, md, h, lo, hi, mu, d);
		t = left(c, md, h, d);
		merit = h->f + M * h->v;
		pred = merit - model_at(c, md, h, d, t, M);
		if (!(pred > GN_PROMISE * merit))
			return 0;
		for (int i = 0; i < n; i++) {
			xt[i] = fmin(1, fmax(0, x[i] + d[i]));
			big = fmax(big, fabs(d[i]));
		}
		q = optim_point(c, xt);
		if (c->stopped || c->spent)
			return 1;
		rho = -1;
		if (q->ok && q->res) {
			take(c, q, trial);
			rho = (merit - (trial->f + M * trial->v)) / pred;
		}
		if (rho > 0.1) {
			struct here s = *h;
			*h = *trial;
			*trial = s;
			memcpy(x, xt, (size_t)n * sizeof *x);
			fresh = 1;
			if (optim_retreating(c, x, 1))
				return 1;
		}
		if (rho < 0.25) {
			region = 0.25 * big;
			mu = fmin(1, 4 * mu);
		} else if (rho > 0.75) {
			mu = fmax(GN_DAMP_MIN, mu / 4);
			if (big > 0.9 * region)
				region = fmin(1, 2 * region);
		}
		if (region < GN_REGION_MIN)
			return 0;
	}
	return 0;
}

int optim_gn(struct ctx *c, double *x)
{
	struct model *md = xmalloc(sizeof *md);
	struct here *h = xmalloc(2 * sizeof *h);
	int rc;

	md->J = xmalloc(c->nres * (size_t)c->n * sizeof *md->J);
	md->G = xmalloc(((size_t)c->ncons + 1) * (size_t)c->n * sizeof *md->G);
	for (int i = 0; i < 2; i++) {
		h[i].r = xmalloc(c->nres * sizeof *h[i].r);
		h[i].g = xmalloc(((size_t)c->ncons + 1) * sizeof *h[i].g);
	}
	rc = gn_run(c, x, md, &h[0], &h[1]);
	for (int i = 0; i < 2; i++) {
		free(h[i].r);
		free(h[i].g);
	}
	free(h);
	free(md->J);
	free(md->G);
	free(md);
	return rc;
}
