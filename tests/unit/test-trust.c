/* test-trust.c - issue 15's tests of the optimizer an engineer can trust.
 *
 * Each task of the trust benchmark (bench/trust-tasks.c), from a fixed
 * seeded start, reaches the best cost known within 1 %: the best of a
 * global run made here and of the run itself, never a typed number.  The
 * optimality measure is small at an optimum and large at a run stopped
 * by its budget.  A named-metric objective, a min-max and a metric
 * constraint do what they say, checked against sweeps solved here;
 * maxeval bounds the evaluations of a whole run. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine.h"
#include "optim.h"
#include "optim-eval.h"
#include "tap.h"
#include "trust-tasks.h"

#define SEED 15
#define GLOBAL_EVALS 80000 /* cost evaluations over its 8 starts */

static struct optim_result *run(const struct design *d, const struct optim_opts *o)
{
	struct optim_result *r = xcalloc(1, sizeof *r);
	const char *why = NULL;
	if (optim_run(d, o, NULL, r, &why) != 0)
		tap_ok(0, "the optimizer runs (%s)", why);
	return r;
}

static void test_task(const struct trust_task *t)
{
	struct design *d = xmalloc(sizeof *d), *s = xmalloc(sizeof *s);
	struct optim_opts o;
	struct optim_result *r;
	double best;

	if (trust_load(t, d) != 0 || trust_start(d, SEED, 0, s) < 0) {
		tap_ok(0, "%s: loads and has a start", t->name);
		free(d);
		free(s);
		return;
	}
	optim_opts_init(&o);
	r = run(s, &o);
	best = trust_best(d, GLOBAL_EVALS, r->feasible ? r->cost : INFINITY);
	tap_ok(r->feasible && trust_success(r->cost, best), "%s: from seed %d the default run ends at %.6g, best %.6g (%s)",
	       t->name, SEED, r->cost, best, r->reason);
	tap_ok(problem_violation(&r->best) <= 1e-6, "%s: and holds every constraint (%.1e)", t->name,
	       problem_violation(&r->best));
	free(r);
	free(d);
	free(s);
}

/* Toe over the travel sweep at rack 0, solved here: its range and the
 * largest |change from travel 0|. */
static void toe_sweep(const struct design *d, double *range, double *maxdev)
{
	struct rig rg;
	struct pose p;
	struct charac c;
	double lo = INFINITY, hi = -INFINITY, t0;

	solve_setup(&rg, &d->g, &d->veh, NULL);
	solve_pose(&rg, 0, 0, NULL, &p);
	charac_compute(&rg, &p, CM_ALL, &c);
	t0 = c.v[CH_TOE];
	*maxdev = 0;
	for (double t = d->travel.from; t <= d->travel.to + 1e-9; t += d->travel.step) {
		solve_pose(&rg, t, 0, NULL, &p);
		charac_compute(&rg, &p, CM_ALL, &c);
		lo = fmin(lo, c.v[CH_TOE]);
		hi = fmax(hi, c.v[CH_TOE]);
		*maxdev = fmax(*maxdev, fabs(c.v[CH_TOE] - t0));
	}
	*range = hi - lo;
}

static const struct trust_task *task(const char *name)
{
	for (int i = 0; i < trust_ntasks; i++)
		if (!strcmp(trust_tasks[i].name, name))
			return &trust_tasks[i];
	return NULL;
}

/* The KKT measure: small at the optimum, as a global run from the task
 * finds it (the best of its starts, whose restarts polish it), and large
 * at a run stopped by a small budget (maxeval) from the same start, on a
 * problem with bounds only (bump-peugeot: B and B0 free) and on a case
 * study with 21 constraints and keep-tie-rod (family-step1). */
static void kkt_on(const char *name, long stop_at)
{
	struct design *d = xmalloc(sizeof *d);
	struct optim_opts o;
	struct optim_result *r;

	trust_load(task(name), d);
	optim_opts_init(&o);
	o.global = 1;
	o.starts = 4;
	r = run(d, &o);
	tap_ok(r->feasible && optim_kkt_small(r) && optim_kkt_rel(r) < KKT_SMALL,
	       "%s, at the optimum of a global run (cost %.6g): KKT residual %.2g, %.2g of its objective or gradient "
	       "(%d constraints, %d bounds active)", name, r->cost, r->kkt, optim_kkt_rel(r), r->kkt_cons, r->kkt_bounds);
	free(r);
	optim_opts_init(&o);
	o.maxeval = stop_at;
	o.polish = 0;
	o.explore = 0;
	r = run(d, &o);
	tap_ok(r->exhausted && !optim_kkt_small(r) && optim_kkt_rel(r) > 10 * KKT_SMALL,
	       "%s, stopped after %ld evaluations (cost %.6g): KKT residual %.2g, %.2g of its objective or gradient: "
	       "NOT small", name, stop_at, r->cost, r->kkt, optim_kkt_rel(r));
	free(r);
	free(d);
}

/* optim_nnls against the optimality conditions of its own problem (a
 * convex one: they are sufficient): l >= 0 where bounded, and the
 * residual's pull on each column a_j . (g + A' l) zero where l_j is free
 * or positive, nonnegative where it is 0.  Random problems, 2 to 7 rows,
 * 1 to 9 columns (more than rows: dependent columns), one free. */
static void test_nnls(void)
{
	struct rng g;
	int bad = 0, tried = 0;

	rng_seed(&g, 15);
	for (int t = 0; t < 200; t++) {
		int n = 2 + (int)(rng_uniform(&g) * 6), k = 1 + (int)(rng_uniform(&g) * 9);
		double A[9 * 7], b[7], lmin[9], l[9], r[7], scale = 0, res;
		for (int j = 0; j < k * n; j++)
			A[j] = 2 * rng_uniform(&g) - 1;
		for (int i = 0; i < n; i++)
			b[i] = 2 * rng_uniform(&g) - 1;
		for (int j = 0; j < k; j++)
			lmin[j] = j == 0 && t % 3 == 0 ? -HUGE_VAL : 0;
		res = optim_nnls(n, k, b, A, lmin, l);
		for (int i = 0; i < n; i++) {
			r[i] = b[i];
			for (int j = 0; j < k; j++)
				r[i] += A[j * n + i] * l[j];
		}
		for (int j = 0; j < k; j++)
			scale = fmax(scale, fabs(l[j]));
		for (int j = 0; j < k; j++) {
			double w = 0;
			for (int i = 0; i < n; i++)
				w += A[j * n + i] * r[i];
			if (l[j] < lmin[j] || (l[j] != 0 || lmin[j] < 0 ? fabs(w) > 1e-9 * (1 + scale) : w < -1e-9))
				bad++;
		}
		tried++;
		(void)res;
	}
	tap_ok(bad == 0, "nonnegative least squares: %d problems, %d optimality conditions broken", tried, bad);
}

static void test_optimality(void)
{
	struct design *d = xmalloc(sizeof *d);
	struct optim_opts o;
	struct optim_result *r;

	test_nnls();
	kkt_on("bump-peugeot", 10);
	kkt_on("family-step1", 40);
	trust_load(task("bump-peugeot"), d);
	optim_opts_init(&o);
	o.maxeval = 3; /* stopped by the budget, long before the optimum */
	o.explore = 0;
	r = run(d, &o);
	*d = r->best;
	tap_ok(r->exhausted && isnan(r->optimality), "stopped by its budget: it says so, and claims no optimality");
	free(r);
	optim_opts_init(&o);
	r = run(d, &o);
	tap_ok(r->cost < (1 - 1e-3) * r->cost0, "and a run from its result still gains %.2g of it",
	       1 - r->cost / r->cost0);
	free(r);
	free(d);
}

static void test_named(void)
{
	struct design *d = xmalloc(sizeof *d);
	struct optim_opts o;
	struct optim_result *r;
	double range0, dev0, range1, dev1, len0;

	struct constraint ack = { { OPD_METRIC, 0, 0, 0, 0, 0 }, { OPD_NUMBER, 0, 0, 20, 0, 0 }, .less = 0 };

	trust_load(task("bump-peugeot"), d); /* with keep-tie-rod and a metric constraint */
	d->prob.keep_tie_rod = 1;
	ack.lhs.metric = metric_find("ackermann");
	d->prob.cons[d->prob.ncons++] = ack;
	len0 = v3_dist(d->g.pt[PT_B], d->g.pt[PT_B0]);
	toe_sweep(d, &range0, &dev0);
	optim_opts_init(&o);
	o.obj.kind = OBJ_METRIC;
	o.obj.metric = metric_find("toe-range");
	r = run(d, &o);
	toe_sweep(&r->best, &range1, &dev1);
	tap_ok(r->feasible && range1 < 0.5 * range0, "minimize toe-range: %.4g -> %.4g deg (solved here)", range0, range1);
	tap_near(r->cost, range1, 1e-9, "minimize toe-range: the reported objective is the range itself");
	tap_ok(problem_violation(&r->best) <= 1e-6, "minimize toe-range: every constraint holds (%.1e)",
	       problem_violation(&r->best));
	tap_near(v3_dist(r->best.g.pt[PT_B], r->best.g.pt[PT_B0]), len0, 1e-6, "minimize toe-range: the tie-rod length is kept");
	free(r);
	trust_load(task("family-step1"), d); /* a case study: 21 constraints, keep-tie-rod */
	len0 = v3_dist(d->g.pt[PT_B], d->g.pt[PT_B0]);
	toe_sweep(d, &range0, &dev0);
	r = run(d, &o);
	toe_sweep(&r->best, &range1, &dev1);
	tap_ok(r->feasible && range1 < 0.1 * range0, "family-step1, minimize toe-range: %.4g -> %.4g deg", range0, range1);
	tap_ok(problem_violation(&r->best) <= 1e-6, "family-step1, minimize toe-range: every constraint holds (%.1e)",
	       problem_violation(&r->best));
	tap_near(v3_dist(r->best.g.pt[PT_B], r->best.g.pt[PT_B0]), len0, 1e-6,
	         "family-step1, minimize toe-range: the tie-rod length is kept");
	free(r);
	trust_load(task("bump-peugeot"), d);
	d->prob.keep_tie_rod = 1;
	d->prob.cons[d->prob.ncons++] = ack;
	toe_sweep(d, &range0, &dev0);
	o.obj.kind = OBJ_MINIMAX;
	o.obj.charac = CC_TOE;
	r = run(d, &o);
	toe_sweep(&r->best, &range1, &dev1);
	tap_ok(r->feasible && dev1 < 0.5 * dev0, "minimax toe: largest |toe change| %.4g -> %.4g deg (solved here)", dev0, dev1);
	tap_near(r->cost, dev1, 1e-9, "minimax toe: the reported objective is that largest change");
	tap_ok(problem_violation(&r->best) <= 1e-6, "minimax toe: every constraint holds");
	free(r);
	/* A min-max that falls to nothing: the restarts stop at the floor
	 * instead of spending the budget on relative gains of 1e-6 deg. */
	trust_load(task("family-step1"), d);
	toe_sweep(d, &range0, &dev0);
	r = run(d, &o);
	toe_sweep(&r->best, &range1, &dev1);
	tap_ok(r->feasible && dev1 <= 1e-5 * dev0 && r->floor && !r->exhausted && r->evals < o.maxeval / 5,
	       "family-step1, minimax toe: %.4g -> %.3g deg (solved here) in %ld of %ld evaluations, the restarts"
	       " stopped at the floor", dev0, dev1, r->evals, o.maxeval);
	tap_ok(problem_violation(&r->best) <= 1e-6, "family-step1, minimax toe: every constraint holds");
	free(r);
	free(d);
}

/* constrain toe-range < 0.05 on the weighted cost, from the preset,
 * where the range is 0.8: the range constraint is held in epigraph form,
 * so SLSQP reaches it from far outside; the result holds it, by a sweep
 * solved here.  On the peugeot's case study too (21 constraints more,
 * keep-tie-rod), and with the range on the right: 0.05 > toe-range. */
static void metric_constraint_on(const char *name, int right)
{
	struct design *d = xmalloc(sizeof *d);
	struct optim_opts o;
	struct optim_result *r;
	struct constraint c = { { OPD_METRIC, 0, 0, 0, 0, 0 }, { OPD_NUMBER, 0, 0, 0.05, 0, 0 }, .less = 1 };
	double range0, range, dev;

	c.lhs.metric = metric_find("toe-range");
	if (right) {
		struct operand t = c.lhs;
		c.lhs = c.rhs;
		c.rhs = t;
		c.less = 0;
	}
	trust_load(task(name), d);
	d->prob.cons[d->prob.ncons++] = c;
	toe_sweep(d, &range0, &dev);
	optim_opts_init(&o);
	r = run(d, &o);
	toe_sweep(&r->best, &range, &dev);
	tap_ok(range0 > 0.5 && r->feasible && range < 0.05 + 1e-6 && r->cost < 0.5 * r->cost0,
	       "%s, constrain %s: from toe range %.3g, cost %.4g -> %.4g, the result's toe range %.7g (solved here)",
	       name, right ? "0.05 > toe-range" : "toe-range < 0.05", range0, r->cost0, r->cost, range);
	tap_ok(problem_violation(&r->best) <= 1e-6, "%s: and every constraint holds (%.1e)", name,
	       problem_violation(&r->best));
	free(r);
	free(d);
}

static void test_metric_constraint(void)
{
	metric_constraint_on("bump-peugeot", 0);
	metric_constraint_on("bump-peugeot", 1);
	metric_constraint_on("family-step1", 0);
}

/* maxeval counts cost evaluations over every start and restart: a run
 * that needs more stops at the budget, plus at most 1 + 2 n for the final
 * checks (the violation, the projected gradient), and says so. */
static void test_budget(void)
{
	struct design *d = xmalloc(sizeof *d);
	struct optim_opts o;
	struct optim_result *r;
	static const long budgets[] = { 10, 50, 150 }; /* a local run takes some 240 */

	trust_load(task("bump-peugeot"), d);
	for (int k = 0; k < 3; k++)
		for (int global = 0; global < 2; global++) {
			optim_opts_init(&o);
			o.maxeval = budgets[k];
			o.global = global;
			r = run(d, &o);
			tap_ok(r->exhausted && r->evals >= budgets[k] && r->evals <= budgets[k] + 1 + 2 * r->nvar,
			       "%s, maxeval %ld: %ld evaluations in all, budget used up (%s)", global ? "global" : "local",
			       budgets[k], r->evals, r->reason);
			free(r);
		}
	optim_opts_init(&o);
	r = run(d, &o);
	tap_ok(!r->exhausted && r->evals < o.maxeval, "the default budget is not what stops a local run (%ld evaluations)",
	       r->evals);
	free(r);
	free(d);
}

/* A constraint on a metric the design cannot evaluate (the anti-roll
 * bar's, without its points) is undefined: NaN, not a number that looks
 * like a violation; the design breaks its constraints; and optimize
 * refuses to start, saying why, instead of a run that cannot succeed. */
static void test_undefined(void)
{
	struct design *d = xmalloc(sizeof *d);
	struct constraint c = { { OPD_METRIC, 0, 0, 0, 0, 0 }, { OPD_NUMBER, 0, 0, 1, 0, 0 }, .less = 1 };
	struct optim_opts o;
	struct optim_result *r = xcalloc(1, sizeof *r);
	const char *why = NULL;
	int rc;

	trust_load(task("bump-peugeot"), d);
	c.lhs.metric = metric_find("arb-ratio");
	tap_ok(!geom_has(&d->g, PT_L) && isnan(constraint_violation(d, &c)),
	       "a constraint on arb-ratio without the bar's points is undefined (NaN)");
	d->prob.cons[d->prob.ncons++] = c;
	tap_ok(problem_violation(d) == INFINITY, "and the design breaks its constraints (%g)", problem_violation(d));
	optim_opts_init(&o);
	rc = optim_run(d, &o, NULL, r, &why);
	tap_ok(rc < 0 && why && strstr(why, "cannot be evaluated"), "optimize refuses to start: %s", why ? why : "(ran)");
	free(r);
	free(d);
}

/* A global run names which of its starts found the result: one of
 * them, the restarts from its result being that start's. */
static void test_best_start(void)
{
	struct design *d = xmalloc(sizeof *d);
	struct optim_opts o;
	struct optim_result *r;

	trust_load(task("bump-peugeot"), d);
	optim_opts_init(&o);
	o.global = 1;
	o.starts = 3;
	r = run(d, &o);
	tap_ok(r->starts == 3 && r->best_start >= 1 && r->best_start <= 3 && r->polishes + r->explored > 0,
	       "global, 3 starts and %d restarts: the result is start %d's", r->polishes + r->explored, r->best_start);
	free(r);
	free(d);
}

int main(void)
{
	test_best_start();
	test_undefined();
	for (int i = 0; i < trust_ntasks; i++)
		test_task(&trust_tasks[i]);
	test_optimality();
	test_named();
	test_metric_constraint();
	test_budget();
	return tap_done();
}
