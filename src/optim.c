/* optim.c - the optimizer on NLopt (the only file that includes it). */
#include "evaluate.h"
#include "optim.h"

#include <nlopt.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#include "evaluate.h"
#include "xalloc.h"

#define VAR_MAX (PT_COUNT * 3)
#define FEAS_TOL 1e-6
#define CACHE 64
#define FD_STEP 1e-6   /* forward-difference step, scaled units (0.2 um on 200 mm) */

struct ctx {
	const struct optim_cb *cb;
	struct design d;             /* work copy: the variables applied */
	int n, pt[VAR_MAX], axis[VAR_MAX];
	double lo[VAR_MAX], hi[VAR_MAX];
	double tie0;
	long evals;
	double best, last_report;
	int have_best, start, stopped, best_start, nstarts;
	struct design best_d;
	nlopt_opt opt;
	struct point { double x[VAR_MAX], cost, cons[CONSTRAINT_MAX]; } cache[CACHE]; /* recent points */
	int ncache, next;
};

void optim_opts_init(struct optim_opts *o)
{
	o->global = 0;
	o->starts = 8;
	o->maxeval = 3000;
	o->xtol = 1e-2;
	o->ftol = 1e-9;
	o->algo = "slsqp";
}

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Variables are scaled to [0, 1] over their bounds. */
static void apply(struct ctx *c, const double *x)
{
	for (int i = 0; i < c->n; i++)
		*v3_at(&c->d.g.pt[c->pt[i]], c->axis[i]) = c->lo[i] + x[i] * (c->hi[i] - c->lo[i]);
}

/* Everything at x, over one rig prepared there: the cost and each
 * declared constraint's violation.  NLopt asks the cost and the
 * constraints at the same points, so the last CACHE points are kept. */
static const struct point *point_at(struct ctx *c, const double *x, struct cost_result *r)
{
	struct point *q;
	struct steer_rig sr;
	const char *why = NULL;

	for (int i = 0; !r && i < c->ncache; i++)
		if (memcmp(x, c->cache[i].x, (size_t)c->n * sizeof *x) == 0)
			return &c->cache[i];
	q = &c->cache[c->next];
	c->next = (c->next + 1) % CACHE;
	if (c->ncache < CACHE)
		c->ncache++;
	memcpy(q->x, x, (size_t)c->n * sizeof *x);
	apply(c, x);
	if (steer_setup(&sr, &c->d.g, &c->d.veh, &c->d.steer, &why) != SOLVE_OK) {
		q->cost = NAN;
		for (int i = 0; i < c->d.prob.ncons; i++)
			q->cons[i] = 1e6;
		if (r) {
			memset(r, 0, sizeof *r);
			r->why = why;
		}
		return q;
	}
	struct cost_result own;
	if (!r)
		r = &own;
	cost_eval_rig(&c->d.cost, &sr, r);
	c->evals++;
	q->cost = r->ok ? r->total : NAN;
	if (!r->have_statics)
		cost_statics_rig(&sr, r->statics);
	for (int i = 0; i < c->d.prob.ncons; i++)
		q->cons[i] = constraint_violation_rig(&c->d, &sr, &c->d.prob.cons[i], r->statics);
	return q;
}

static double violation(struct ctx *c, const double *x)
{
	const struct point *q = point_at(c, x, NULL);
	double v = 0;
	for (int i = 0; i < c->d.prob.ncons; i++)
		v = fmax(v, q->cons[i]);
	if (c->d.prob.keep_tie_rod) {
		apply(c, x);
		v = fmax(v, fabs(v3_dist(c->d.g.pt[PT_B], c->d.g.pt[PT_B0]) - c->tie0));
	}
	return v;
}

static void report(struct ctx *c, double cost, double viol, int force)
{
	struct optim_progress p = { c->evals, cost, c->have_best ? c->best : NAN, viol, c->start };
	double t = now();
	if (c->cb && c->cb->progress && (force || t - c->last_report > 0.1)) {
		c->last_report = t;
		c->cb->progress(c->cb->ctx, &p);
	}
}

static int inside(const struct ctx *c, const double *x)
{
	for (int i = 0; i < c->n; i++)
		if (!(x[i] >= 0 && x[i] <= 1))
			return 0;
	return 1;
}

static double eval_at(struct ctx *c, const double *x)
{
	struct cost_result r;
	double viol;

	point_at(c, x, &r);
	if (!r.ok)
		return 1e12;
	viol = violation(c, x);
	if (r.failed == 0 && viol <= FEAS_TOL && inside(c, x) && (!c->have_best || r.total < c->best)) {
		c->best = r.total;
		apply(c, x);
		c->best_d = c->d;
		c->have_best = 1;
		c->best_start = c->start;
	}
	report(c, r.total, viol, 0);
	if (c->cb && c->cb->stop && c->cb->stop(c->cb->ctx)) {
		c->stopped = 1;
		nlopt_force_stop(c->opt);
	}
	return r.total;
}

/* Central differences in the scaled variables, shifted inwards at a bound
 * so that no evaluation leaves the box. */
static void fd_grad(unsigned n, const double *x, double *grad, double (*f)(unsigned, const double *, double *, void *), void *data)
{
	double xs[VAR_MAX], h = 1e-5;
	memcpy(xs, x, n * sizeof *x);
	for (unsigned i = 0; i < n; i++) {
		double a = fmax(0, x[i] - h), b = fmin(1, x[i] + h), fp, fm;
		xs[i] = b;
		fp = f(n, xs, NULL, data);
		xs[i] = a;
		fm = f(n, xs, NULL, data);
		xs[i] = x[i];
		grad[i] = (fp - fm) / (b - a);
	}
}


/* Forward differences of the cost: n + 1 evaluations per gradient.  Once
 * stopped (Ctrl-C, the evaluation budget), the rest of the gradient is
 * not computed: NLopt returns at once and discards it. */
static double objective(unsigned n, const double *x, double *grad, void *data)
{
	struct ctx *c = data;
	double f0 = eval_at(c, x), xs[VAR_MAX];
	if (grad) {
		memcpy(xs, x, n * sizeof *x);
		for (unsigned i = 0; i < n; i++) {
			double h = x[i] + FD_STEP <= 1 ? FD_STEP : -FD_STEP;
			xs[i] = x[i] + h;
			grad[i] = c->stopped ? 0 : (eval_at(c, xs) - f0) / h;
			xs[i] = x[i];
		}
	}
	return f0;
}

/* All declared constraints at once (NLopt mconstraint): the statics are
 * computed once per point, gradients by central differences. */
static void cons_values(struct ctx *c, const double *x, double *out)
{
	memcpy(out, point_at(c, x, NULL)->cons, (size_t)c->d.prob.ncons * sizeof *out);
}

static void cons_all(unsigned m, double *result, unsigned n, const double *x, double *grad, void *data)
{
	struct ctx *c = data;
	double xs[VAR_MAX], fp[CONSTRAINT_MAX], fm[CONSTRAINT_MAX];

	cons_values(c, x, fm);
	if (grad) { /* forward differences at the cost's own points */
		memcpy(xs, x, n * sizeof *x);
		for (unsigned i = 0; i < n; i++) {
			double h = x[i] + FD_STEP <= 1 ? FD_STEP : -FD_STEP;
			xs[i] = x[i] + h;
			cons_values(c, xs, fp);
			xs[i] = x[i];
			for (unsigned j = 0; j < m; j++)
				grad[j * n + i] = (fp[j] - fm[j]) / h;
		}
	}
	memcpy(result, fm, m * sizeof *result);
}

static double tie_fn(unsigned n, const double *x, double *grad, void *data)
{
	struct ctx *c = data;
	if (grad)
		fd_grad(n, x, grad, tie_fn, data);
	apply(c, x);
	return v3_dist(c->d.g.pt[PT_B], c->d.g.pt[PT_B0]) - c->tie0;
}

static int collect(struct ctx *c, const struct design *d)
{
	c->n = 0;
	for (int i = 0; i < PT_COUNT; i++)
		for (int a = 0; a < 3; a++)
			if (d->prob.free[i][a] && geom_has(&d->g, i)) {
				c->pt[c->n] = i;
				c->axis[c->n] = a;
				c->lo[c->n] = d->prob.lo[i][a];
				c->hi[c->n] = d->prob.hi[i][a];
				c->n++;
			}
	return c->n;
}

static nlopt_algorithm pick(const char *name, int *bounds_only)
{
	*bounds_only = 0;
	if (!strcasecmp(name, "cobyla")) return NLOPT_LN_COBYLA;
	if (!strcasecmp(name, "slsqp")) return NLOPT_LD_SLSQP;
	*bounds_only = 1;
	if (!strcasecmp(name, "bobyqa")) return NLOPT_LN_BOBYQA;
	if (!strcasecmp(name, "sbplx")) return NLOPT_LN_SBPLX;
	return NLOPT_NUM_ALGORITHMS;
}

static const char *reason_of(nlopt_result r, int stopped)
{
	if (stopped)
		return "stopped by the user";
	switch (r) {
	case NLOPT_SUCCESS: return "converged";
	case NLOPT_STOPVAL_REACHED: return "cost reached its stop value";
	case NLOPT_FTOL_REACHED: return "converged: the cost changes less than the tolerance";
	case NLOPT_XTOL_REACHED: return "converged: the points move less than the tolerance";
	case NLOPT_MAXEVAL_REACHED: return "the evaluation budget is used up";
	case NLOPT_MAXTIME_REACHED: return "the time budget is used up";
	case NLOPT_FORCED_STOP: return "stopped";
	case NLOPT_ROUNDOFF_LIMITED: return "stopped by round-off";
	case NLOPT_OUT_OF_MEMORY: return "out of memory";
	case NLOPT_INVALID_ARGS: return "NLopt refused the problem (invalid arguments)";
	default: return "NLopt failed";
	}
}

static nlopt_opt make_opt(struct ctx *c, nlopt_algorithm alg, const struct optim_opts *o, long budget)
{
	nlopt_opt opt = nlopt_create(alg, (unsigned)c->n);
	double lb[VAR_MAX], ub[VAR_MAX], xt[VAR_MAX], step[VAR_MAX];

	for (int i = 0; i < c->n; i++) {
		lb[i] = 0;
		ub[i] = 1;
		xt[i] = o->xtol / (c->hi[i] - c->lo[i]);
		step[i] = 0.05;
	}
	nlopt_set_lower_bounds(opt, lb);
	nlopt_set_upper_bounds(opt, ub);
	nlopt_set_xtol_abs(opt, xt);
	nlopt_set_ftol_rel(opt, o->ftol);
	nlopt_set_maxeval(opt, (int)budget);
	nlopt_set_initial_step(opt, step);
	nlopt_set_min_objective(opt, objective, c);
	if (c->d.prob.ncons > 0) {
		double tol[CONSTRAINT_MAX];
		for (int i = 0; i < c->d.prob.ncons; i++)
			tol[i] = FEAS_TOL / 10;
		nlopt_add_inequality_mconstraint(opt, (unsigned)c->d.prob.ncons, cons_all, c, tol);
	}
	if (c->d.prob.keep_tie_rod)
		nlopt_add_equality_constraint(opt, tie_fn, c, FEAS_TOL / 10);
	return opt;
}

/* A deterministic pseudo-random start around x0: start k moves each
 * variable by up to +-10 k % of its range (at most +-50 %), so the first
 * starts stay near the (usually feasible) design and later ones roam. */
static void random_start(double *x, const double *x0, int n, int k, unsigned *seed)
{
	double spread = k < 5 ? 0.1 * k : 0.5;
	for (int i = 0; i < n; i++) {
		double u;
		*seed = *seed * 1103515245u + 12345u;
		u = ((*seed >> 8) & 0xffff) / 65535.0;
		x[i] = dmin(1, dmax(0, x0[i] + spread * (2 * u - 1)));
	}
}

static nlopt_result run_starts(struct ctx *c, nlopt_algorithm alg, const struct optim_opts *o,
                               const double *x0)
{
	int starts = o->global ? (o->starts > 0 ? o->starts : 1) : 1;
	long budget = o->maxeval / starts > 20 ? o->maxeval / starts : 20;
	unsigned seed = 1;
	nlopt_result best_r = NLOPT_SUCCESS;

	for (c->start = 0; c->start < starts && !c->stopped; c->start++) {
		double x[VAR_MAX], f;
		nlopt_result r;
		if (c->start == 0)
			memcpy(x, x0, (size_t)c->n * sizeof *x);
		else
			random_start(x, x0, c->n, c->start, &seed);
		c->opt = make_opt(c, alg, o, budget);
		r = nlopt_optimize(c->opt, x, &f);
		nlopt_destroy(c->opt);
		if (c->start == 0 || c->best_start == c->start)
			best_r = r; /* the reason of the run that found the best */
	}
	c->nstarts = c->start;
	return best_r;
}

static int prepare(struct ctx *c, const struct design *start, const struct optim_opts *o,
                   nlopt_algorithm *alg, const char **why)
{
	int bounds_only;

	c->d = *start;
	if (collect(c, start) == 0) {
		*why = "no free coordinates: use 'free POINT[.x|.y|.z] [+-RANGE | LO HI]'";
		return -1;
	}
	*alg = pick(o->algo, &bounds_only);
	if (*alg == NLOPT_NUM_ALGORITHMS) {
		*why = "unknown algorithm; expected cobyla, slsqp, bobyqa or sbplx";
		return -1;
	}
	if (bounds_only && (start->prob.ncons > 0 || start->prob.keep_tie_rod)) {
		*why = "bobyqa and sbplx handle bounds only: use cobyla or slsqp with constraints";
		return -1;
	}
	c->tie0 = v3_dist(start->g.pt[PT_B], start->g.pt[PT_B0]);
	return 0;
}

/* The scaled variables of design d. */
static void scaled_of(const struct ctx *c, const struct design *d, double *x)
{
	for (int i = 0; i < c->n; i++)
		x[i] = (v3_get(d->g.pt[c->pt[i]], c->axis[i]) - c->lo[i]) / (c->hi[i] - c->lo[i]);
}

static int run(struct ctx *c, const struct design *start, const struct optim_opts *o,
               struct optim_result *out, const char **why)
{
	double x0[VAR_MAX], t0 = now();
	struct cost_result r0;
	nlopt_algorithm alg;
	nlopt_result res;

	if (prepare(c, start, o, &alg, why) < 0)
		return -1;
	cost_eval(start, &r0);
	if (!r0.ok) {
		*why = r0.why ? r0.why : "the start design cannot be evaluated";
		return -1;
	}
	scaled_of(c, start, x0);
	res = run_starts(c, alg, o, x0);
	memset(out, 0, sizeof *out);
	out->nvar = c->n;
	out->cost0 = r0.total;
	out->evals = c->evals;
	out->interrupted = c->stopped;
	out->reason = reason_of(res, c->stopped);
	out->starts = c->nstarts;
	out->best_start = c->best_start + 1;
	out->best = c->have_best ? c->best_d : *start;
	out->feasible = c->have_best;
	out->cost = c->have_best ? c->best : r0.total;
	c->d = out->best;
	scaled_of(c, &out->best, x0);
	c->ncache = 0;
	out->viol = violation(c, x0);
	out->seconds = now() - t0;
	report(c, out->cost, out->viol, 1);
	return 0;
}

/* The run's state lives on the heap, one per call: runs may nest or run
 * side by side (the topology comparison, sensitivity studies). */
int optim_run(const struct design *start, const struct optim_opts *o,
              const struct optim_cb *cb, struct optim_result *out, const char **why)
{
	struct ctx *c = xcalloc(1, sizeof *c);
	int rc;

	c->cb = cb;
	rc = run(c, start, o, out, why);
	free(c);
	return rc;
}
