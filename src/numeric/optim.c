/* optim.c - the optimizer's NLopt driver (the only file that includes
 * NLopt): the local methods, the global multi-start, the polish. */
#include "optim.h"
#include "optim-eval.h"

#include <limits.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "engine.h"

#define FD_STEP 1e-6   /* forward-difference step, scaled units (0.2 um on 200 mm) */
#define POLISH_MAX 4   /* polish runs at most */
#define POLISH_GAIN 1e-7 /* a polish run that gains less (relative) ends it */
#define POLISH_FLOOR 1e-5 /* a cost or min-max this far below its start value is nothing left to gain */

void optim_opts_init(struct optim_opts *o)
{
	memset(o, 0, sizeof *o);
	o->starts = 8;
	o->maxeval = 100000;
	o->xtol = 1e-4;
	o->ftol = 1e-14;
	o->algo = "slsqp";
	o->tie_elim = 1;
	o->polish = 1;
	o->explore = 1;
	o->gn = 1;
	o->obj.kind = OBJ_COST;
}

/* NLopt's view: forward differences of the objective, n + 1 points per
 * gradient; every point evaluated once (optim_point caches). */
static double objective(unsigned n, const double *x, double *grad, void *data)
{
	struct ctx *c = data;
	const struct point *q = optim_point(c, x);
	double f0 = q->f, xs[VAR_MAX];

	if (isnan(f0))
		f0 = 1e12;
	if (c->stopped || c->spent || optim_retreating(c, x, grad != NULL)) {
		nlopt_force_stop(c->nl);
		return f0;
	}
	if (grad) { /* once stopped, the rest is not computed: NLopt discards it */
		memcpy(xs, x, n * sizeof *x);
		for (unsigned i = 0; i < n; i++) {
			double h = x[i] + FD_STEP <= 1 ? FD_STEP : -FD_STEP, f;
			if (c->stopped || c->spent) {
				grad[i] = 0;
				continue;
			}
			xs[i] = x[i] + h;
			f = optim_point(c, xs)->f;
			grad[i] = ((isnan(f) ? 1e12 : f) - f0) / h;
			xs[i] = x[i];
		}
	}
	return f0;
}

/* Every constraint at once (NLopt mconstraint), gradients by forward
 * differences at the objective's own points. */
static void cons_all(unsigned m, double *result, unsigned n, const double *x, double *grad, void *data)
{
	struct ctx *c = data;
	double xs[VAR_MAX], f0[CONS_MAX];

	memcpy(f0, optim_point(c, x)->cons, m * sizeof *f0);
	if (grad) {
		memcpy(xs, x, n * sizeof *x);
		memset(grad, 0, (size_t)m * n * sizeof *grad);
		for (unsigned i = 0; i < n && !c->stopped && !c->spent; i++) {
			double h = x[i] + FD_STEP <= 1 ? FD_STEP : -FD_STEP;
			const struct point *q;
			xs[i] = x[i] + h;
			q = optim_point(c, xs);
			xs[i] = x[i];
			for (unsigned j = 0; j < m; j++)
				grad[j * n + i] = (q->cons[j] - f0[j]) / h;
		}
	}
	memcpy(result, f0, m * sizeof *result);
}

/* keep-tie-rod as an equality (when it cannot be eliminated). */
static double tie_fn(unsigned n, const double *x, double *grad, void *data)
{
	struct ctx *c = data;
	if (grad) {
		double xs[VAR_MAX], h = 1e-5;
		memcpy(xs, x, n * sizeof *x);
		for (unsigned i = 0; i < n; i++) {
			double a = fmax(0, x[i] - h), b = fmin(1, x[i] + h), fp;
			xs[i] = b;
			fp = optim_tie_error(c, xs);
			xs[i] = a;
			grad[i] = (fp - optim_tie_error(c, xs)) / (b - a);
			xs[i] = x[i];
		}
	}
	return optim_tie_error(c, x);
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

static nlopt_opt make_opt(struct ctx *c, nlopt_algorithm alg)
{
	nlopt_opt opt = nlopt_create(alg, (unsigned)c->n);
	double lb[VAR_MAX], ub[VAR_MAX], xt[VAR_MAX], step[VAR_MAX];

	for (int i = 0; i < c->n; i++) {
		lb[i] = 0;
		ub[i] = 1;
		xt[i] = c->o->xtol / (c->hi[i] - c->lo[i]);
		step[i] = 0.05;
	}
	nlopt_set_lower_bounds(opt, lb);
	nlopt_set_upper_bounds(opt, ub);
	nlopt_set_xtol_abs(opt, xt);
	nlopt_set_ftol_rel(opt, c->phase1 ? 0 : c->o->ftol);
	/* the budget is optim_point's; NLopt's own count (of calls, cached
	 * points too) is only a guard against a method that stops moving */
	nlopt_set_maxeval(opt, (int)fmin(1e9, 10.0 * (double)(c->limit - c->evals) + 100));
	nlopt_set_initial_step(opt, step);
	nlopt_set_min_objective(opt, objective, c);
	if (c->ncons > 0 && !c->phase1) {
		double tol[CONS_MAX];
		for (int i = 0; i < c->ncons; i++)
			tol[i] = FEAS_TOL / 10;
		nlopt_add_inequality_mconstraint(opt, (unsigned)c->ncons, cons_all, c, tol);
	}
	if (c->equality)
		nlopt_add_equality_constraint(opt, tie_fn, c, FEAS_TOL / 10);
	return opt;
}

/* One local run from x (overwritten with its end point) of at most
 * limit evaluations in all (c->evals counts them); the stop callback is
 * polled at every point. */
static nlopt_result local_run(struct ctx *c, nlopt_algorithm alg, double *x, long limit)
{
	nlopt_opt opt;
	nlopt_result r;
	double f;

	c->limit = limit;
	c->spent = 0;
	if (c->evals >= limit)
		return NLOPT_MAXEVAL_REACHED;
	if (c->nres && !c->phase1 && alg == NLOPT_LD_SLSQP && optim_gn(c, x))
		return c->spent ? NLOPT_MAXEVAL_REACHED : NLOPT_FORCED_STOP;
	opt = make_opt(c, alg);
	c->nl = opt;
	r = nlopt_optimize(opt, x, &f);
	c->nl = NULL;
	nlopt_destroy(opt);
	return c->spent ? NLOPT_MAXEVAL_REACHED : r;
}

double optim_kkt_rel(const struct optim_result *r)
{
	return r->kkt / fmax(fmax(fabs(r->kkt_f), r->kkt_grad), 1e-300);
}

int optim_kkt_small(const struct optim_result *r)
{
	return optim_kkt_rel(r) <= KKT_SMALL;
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

/* The starts share the budget: each may use its part of what the ones
 * before it left. */
static nlopt_result run_starts(struct ctx *c, nlopt_algorithm alg, const double *x0, long budget)
{
	const struct optim_opts *o = c->o;
	int starts = o->global ? (o->starts > 0 ? o->starts : 1) : 1;
	unsigned seed = 1;
	nlopt_result best_r = NLOPT_SUCCESS;

	for (c->start = 0; c->start < starts && !c->stopped; c->start++) {
		double x[VAR_MAX];
		nlopt_result r;
		if (c->start == 0)
			memcpy(x, x0, (size_t)c->n * sizeof *x);
		else
			random_start(x, x0, c->n, c->start, &seed);
		r = local_run(c, alg, x, c->evals + (budget - c->evals) / (starts - c->start));
		if (c->start == 0 || c->best_start == c->start)
			best_r = r; /* the reason of the run that found the best */
	}
	c->nstarts = c->start;
	return best_r;
}

/* The evaluation limit of one restart (explore, polish): as many
 * evaluations as the starts took, twice over, within the budget.  A
 * restart that has not got anywhere with that is not going to; on a
 * min-max whose objective keeps shrinking towards 0 one restart would
 * otherwise take the whole budget. */
static long restart_limit(const struct ctx *c, long budget)
{
	long more = 2 * (c->start_evals > 100 ? c->start_evals : 100);
	return c->evals + more < budget ? c->evals + more : budget;
}

/* Has a nonnegative objective (the weighted cost, a min-max deviation)
 * fallen to POLISH_FLOOR of its start value f0?  Relative gains there
 * measure nothing an engineer can use (a min-max of 2e-6 deg halved), and
 * restarts chasing them would spend the whole budget. */
static int at_floor(const struct ctx *c, double f0)
{
	return c->o->obj.kind != OBJ_METRIC && f0 > 0 && c->best >= 0 && c->best <= POLISH_FLOOR * f0;
}

/* Restart the local method from the best design while that gains: a
 * fresh start drops the quasi-Newton model the last run ended with.  The
 * relative gain of the last restart is the run's optimality measure. */
static double polish(struct ctx *c, nlopt_algorithm alg, long budget, double f0, int *runs)
{
	double gain = NAN;

	for (*runs = 0; *runs < POLISH_MAX && c->have_best && !c->stopped && c->evals < budget &&
	     !at_floor(c, f0); (*runs)++) {
		double x[VAR_MAX], before = c->best;
		optim_scaled_of(c, &c->best_d, x);
		local_run(c, alg, x, restart_limit(c, budget));
		gain = (before - c->best) / fmax(fabs(before), 1e-300);
		if (gain < POLISH_GAIN) {
			(*runs)++;
			return gain;
		}
	}
	return gain;
}

/* From the best design, each fore-aft (x) coordinate of a tie-rod end
 * (B, B0) that ended on a bound is moved to its other bound and the local
 * method run again: a tie rod swung forward and one swung back are two
 * basins no local method crosses.  A restart whose coordinate stays back
 * within RETREAT of the bound it left is heading for the basin it came
 * from, and is ended there (the points it evaluated still count).  Both
 * rules are measured on the trust benchmark (help optimize): every
 * restart that gained was one of B0.x, and it stayed at least 0.06 of its
 * range away from the bound it left but for a first step; restarts of
 * other coordinates (the SUV's B.z, B0.z, C0, D, the sports car's C)
 * never gained, and each cost a whole local run.  At most EXPLORE_MAX
 * restarts; the best result is kept. */
#define EXPLORE_MAX 8
static int explore(struct ctx *c, nlopt_algorithm alg, long budget, double f0)
{
	double xb[VAR_MAX];
	int runs = 0;

	if (!c->have_best || at_floor(c, f0))
		return 0;
	optim_scaled_of(c, &c->best_d, xb);
	for (int i = 0; i < c->nx && runs < EXPLORE_MAX && !c->stopped && c->evals < budget; i++) {
		double x[VAR_MAX];
		if ((c->pt[i] != PT_B && c->pt[i] != PT_B0) || c->axis[i] != 0 || (xb[i] > 1e-6 && xb[i] < 1 - 1e-6))
			continue;
		memcpy(x, xb, (size_t)c->n * sizeof *x);
		x[i] = xb[i] <= 1e-6 ? 1 : 0;
		c->watch = i;
		c->watch_from = xb[i];
		c->watch_iters = 0;
		local_run(c, alg, x, restart_limit(c, budget));
		c->watch = -1;
		runs++;
	}
	return runs;
}

/* No feasible point found: minimise the squared violations within the
 * bounds (a method started outside the constraints often stops short,
 * SLSQP with a failed line search), and if that reaches a feasible point run the method from it.
 * Returns the feasibility phase's evaluations. */
static long feasibility(struct ctx *c, nlopt_algorithm alg, const double *x0, long budget)
{
	double x[VAR_MAX];
	long before = c->evals;

	if (c->have_best || !c->have_least || c->stopped || c->evals >= budget)
		return 0;
	c->phase1 = 1;
	c->ncache = c->next = 0; /* the cached points' f is the objective's */
	/* from the start (the method may have left it for a basin of its
	 * objective's, where the violations have a local minimum of their
	 * own), then again from the least infeasible point while that gains */
	memcpy(x, x0, (size_t)c->n * sizeof *x);
	for (int k = 0; k < POLISH_MAX && c->least_viol > FEAS_TOL && !c->stopped && c->evals < budget; k++) {
		double was = c->least_sq;
		if (k > 0)
			optim_scaled_of(c, &c->least_d, x);
		local_run(c, alg, x, restart_limit(c, budget));
		if (k > 0 && !(c->least_sq < (1 - 1e-3) * was))
			break;
	}
	c->phase1 = 0;
	c->ncache = c->next = 0;
	before = c->evals - before;
	if (c->least_viol <= FEAS_TOL && !c->stopped) {
		optim_epi_widen(c, &c->least_d);
		optim_scaled_of(c, &c->least_d, x);
		local_run(c, alg, x, budget);
	}
	return before;
}

static int prepare(struct ctx *c, const struct design *start, nlopt_algorithm *alg, const char **why)
{
	int bounds_only;

	c->d = *start;
	*alg = pick(c->o->algo, &bounds_only);
	if (*alg == NLOPT_NUM_ALGORITHMS) {
		*why = "unknown algorithm; expected cobyla, slsqp, bobyqa or sbplx";
		return -1;
	}
	if (optim_collect(c, start) == 0) {
		*why = "no free coordinates: use 'free POINT[.x|.y|.z] [+-RANGE | LO HI]'";
		return -1;
	}
	if (bounds_only && (c->ncons > 0 || c->equality)) {
		*why = "bobyqa and sbplx handle bounds only: use cobyla or slsqp with constraints";
		return -1;
	}
	if (c->o->obj.kind == OBJ_METRIC && !metric_info(c->o->obj.metric)) {
		*why = "unknown metric to minimize";
		return -1;
	}
	return 0;
}

static void finish(struct ctx *c, const struct design *start, double f0, struct optim_result *out)
{
	double x[VAR_MAX];

	out->nvar = c->nx;
	out->cost0 = f0;
	out->interrupted = c->stopped;
	out->starts = c->nstarts;
	out->best_start = c->best_start + 1;
	out->best = c->have_best ? c->best_d : *start;
	out->feasible = c->have_best;
	out->cost = f0;
	if (c->have_best) { /* the objective itself, not the epigraph's bound on it */
		struct steer_rig sr;
		struct cost_result r;
		out->cost = c->best;
		if (steer_setup(&sr, &c->best_d.g, &c->best_d.veh, &c->best_d.steer, NULL) == SOLVE_OK)
			out->cost = optim_objective(c, &c->best_d, &sr, &r);
	}
	out->kkt = out->kkt_grad = NAN;
	out->exhausted = c->evals >= c->o->maxeval;
	c->limit = LONG_MAX; /* the checks below are not the method's */
	c->d = out->best;
	optim_scaled_of(c, &out->best, x);
	c->ncache = c->next = 0; /* (a cleared cache fills from its first entry) */
	out->viol = optim_violation(c, x);
	out->viol0 = out->viol;
	/* the declared constraints' own violations (not the epigraphs') */
	out->least = c->have_least && !c->have_best ? c->least_d : out->best;
	out->least_viol = fmax(0, problem_violation(&out->least));
	out->viol0 = fmax(0, problem_violation(start));
	if (c->have_best && !c->stopped) {
		struct kkt k;
		out->kkt = optim_kkt(c, x, &k);
		out->kkt_grad = k.gradient;
		out->kkt_cons = k.constraints;
		out->kkt_bounds = k.bounds;
		out->kkt_f = optim_point(c, x)->f;
	}
	out->evals = c->evals;
}

/* Whether a declared constraint is undefined at the start. */
static int undefined_constraint(const struct design *d, const struct steer_rig *sr, struct cost_result *r)
{
	if (!r->have_statics)
		cost_statics_rig(sr, r->statics);
	for (int i = 0; i < d->prob.ncons; i++)
		if (isnan(constraint_violation_rig(d, sr, &d->prob.cons[i], r->statics)))
			return 1;
	return 0;
}

static int run(struct ctx *c, const struct design *start, struct optim_result *out, const char **why)
{
	double x0[VAR_MAX], t0 = optim_now(), f0;
	const struct optim_opts *o = c->o;
	struct cost_result r0;
	struct steer_rig sr;
	nlopt_algorithm alg;
	nlopt_result res;
	long budget;

	if (prepare(c, start, &alg, why) < 0)
		return -1;
	if (steer_setup(&sr, &start->g, &start->veh, &start->steer, why) != SOLVE_OK) {
		if (!*why)
			*why = "the start design cannot be evaluated";
		return -1;
	}
	f0 = optim_objective(c, start, &sr, &r0);
	if (!r0.ok || isnan(f0)) {
		*why = r0.why ? r0.why : "the start design cannot be evaluated";
		return -1;
	}
	if (undefined_constraint(start, &sr, &r0)) {
		*why = "a constraint cannot be evaluated on the start design ('constrain' lists it as undefined)";
		return -1;
	}
	if (optim_epi_setup(c, start, &sr) < 0) {
		*why = "the objective's travel sweep cannot be solved at the start (or has over 64 poses)";
		return -1;
	}
	optim_range_setup(c, start, &sr);
	if (alg == NLOPT_LD_SLSQP)
		optim_gn_setup(c, start);
	optim_store(c);
	optim_scaled_of(c, start, x0);
	budget = o->maxeval;
	res = run_starts(c, alg, x0, budget);
	c->start_evals = c->evals;
	memset(out, 0, sizeof *out);
	out->reason = reason_of(res, c->stopped);
	out->optimality = NAN;
	/* the restarts go on from the best start's result: they are its, not
	 * starts of their own */
	c->start = c->best_start;
	if (o->explore)
		out->explored = explore(c, alg, budget, f0);
	out->phase1_evals = feasibility(c, alg, x0, budget);
	if (o->polish)
		out->optimality = polish(c, alg, budget, f0, &out->polishes);
	if ((out->floor = at_floor(c, f0)) != 0)
		out->optimality = NAN; /* a relative gain down there measures nothing */
	out->reason = reason_of(res, c->stopped);
	if (res != NLOPT_MAXEVAL_REACHED && !c->stopped && c->evals >= o->maxeval)
		out->reason = "the evaluation budget is used up in the restarts";
	finish(c, start, f0, out);
	out->seconds = optim_now() - t0;
	optim_report(c, out->cost, out->viol, 1);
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
	c->o = o;
	c->watch = -1;
	*why = NULL;
	rc = run(c, start, out, why);
	free(c->store);
	free(c->work);
	free(c);
	return rc;
}
