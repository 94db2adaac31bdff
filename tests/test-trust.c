/* test-trust.c - issue 15's tests of the optimizer an engineer can trust.
 *
 * Each task of the trust benchmark (bench/trust-tasks.c), from a fixed
 * seeded start, reaches the best cost known within 1 %: the best of a
 * global run made here and of the run itself, never a typed number.  The
 * optimality measure is small at an optimum and large at a run stopped
 * by its budget.  A named-metric objective, a min-max and a metric
 * constraint do what they say, checked against sweeps solved here. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "evaluate.h"
#include "metric.h"
#include "optim.h"
#include "solve.h"
#include "tap.h"
#include "trust-tasks.h"
#include "xalloc.h"

#define SEED 15
#define GLOBAL_EVALS 8000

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
	charac_compute(&rg, &p, &c);
	t0 = c.v[CH_TOE];
	*maxdev = 0;
	for (double t = d->travel.from; t <= d->travel.to + 1e-9; t += d->travel.step) {
		solve_pose(&rg, t, 0, NULL, &p);
		charac_compute(&rg, &p, &c);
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

static void test_optimality(void)
{
	struct design *d = xmalloc(sizeof *d);
	struct optim_opts o;
	struct optim_result *r;

	trust_load(task("bump-peugeot"), d);
	optim_opts_init(&o);
	r = run(d, &o);
	tap_ok(r->pgrad < 1e-6 * r->cost && r->optimality < 1e-6,
	       "at the optimum: projected gradient %.2g per mm (cost %.3g), last restart gains %.2g", r->pgrad, r->cost,
	       r->optimality);
	free(r);
	o.maxeval = 3; /* stopped by the budget, long before the optimum */
	o.polish = 0;
	o.explore = 0;
	r = run(d, &o);
	tap_ok(r->pgrad > 1e-3 * r->cost, "stopped by its budget (%s): projected gradient %.2g per mm (cost %.3g)",
	       r->reason, r->pgrad, r->cost);
	free(r);
	o.polish = 1;
	r = run(d, &o);
	tap_ok(r->optimality > 1e-3, "stopped by its budget: a restart from it still gains %.2g", r->optimality);
	free(r);
	free(d);
}

static void test_named(void)
{
	struct design *d = xmalloc(sizeof *d);
	struct optim_opts o;
	struct optim_result *r;
	double range0, dev0, range1, dev1, len0;

	struct constraint ack = { { OPD_METRIC, 0, 0, 0, 0, 0 }, { OPD_NUMBER, 0, 0, 20, 0, 0 }, 0 };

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
	free(d);
}

/* constrain toe-range < 0.05 on the weighted cost, from a start where it
 * holds (optimize minimize toe-range first: a range constraint is not
 * smooth, and SLSQP does not reach it from far outside). */
static void test_metric_constraint(void)
{
	struct design *d = xmalloc(sizeof *d);
	struct optim_opts o;
	struct optim_result *r;
	struct constraint c = { { OPD_METRIC, 0, 0, 0, 0, 0 }, { OPD_NUMBER, 0, 0, 0.05, 0, 0 }, 1 };
	double range, dev, cost0;

	trust_load(task("bump-peugeot"), d);
	optim_opts_init(&o);
	o.obj.kind = OBJ_METRIC;
	o.obj.metric = c.lhs.metric = metric_find("toe-range");
	r = run(d, &o);
	*d = r->best;
	free(r);
	d->prob.cons[d->prob.ncons++] = c;
	o.obj.kind = OBJ_COST;
	r = run(d, &o);
	cost0 = r->cost0;
	toe_sweep(&r->best, &range, &dev);
	tap_ok(r->feasible && range < 0.05 + 1e-6 && r->cost < 0.5 * cost0,
	       "constrain toe-range < 0.05: cost %.4g -> %.4g, the result's toe range %.5g (solved here)", cost0, r->cost,
	       range);
	free(r);
	free(d);
}

int main(void)
{
	for (int i = 0; i < trust_ntasks; i++)
		test_task(&trust_tasks[i]);
	test_optimality();
	test_named();
	test_metric_constraint();
	return tap_done();
}
