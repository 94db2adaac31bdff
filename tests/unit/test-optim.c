/* test-optim.c - the optimizer on the thesis's case studies.
 *
 * From perturbed starts it must lower the cost, return a design that holds
 * every constraint and its bounds and assembles over the whole cost grid;
 * stopped early (as Ctrl-C does) it keeps the best feasible design. */
#include <math.h>
#include <stdlib.h>

#include "engine.h"
#include "cmd.h"
#include "optim.h"
#include "preset.h"
#include "script.h"
#include "session.h"
#include "tap.h"

static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }

static int load(struct session *s, const char *name)
{
	session_init(s);
	s->sink.out = s->sink.err = quiet;
	return script_run_text(s, preset_find(name)->text, name);
}

static double *coord(struct design *d, int pt, int a)
{
	return a == 0 ? &d->g.pt[pt].x : a == 1 ? &d->g.pt[pt].y : &d->g.pt[pt].z;
}

/* Move every free coordinate by up to +-15 mm, staying feasible. */
static void perturb(struct design *d, unsigned seed)
{
	srand(seed);
	for (int tries = 0; tries < 50; tries++) {
		struct design t = *d;
		struct cost_result r;
		int ok = 1;
		for (int i = 0; i < PT_COUNT; i++)
			for (int a = 0; a < 3; a++)
				if (t.prob.free[i][a])
					*coord(&t, i, a) += 30.0 * rand() / RAND_MAX - 15.0;
		for (int k = 0; k < t.prob.ncons; k++)
			ok &= constraint_violation(&t, &t.prob.cons[k]) <= 0;
		cost_eval(&t, &r);
		if (ok && r.ok && r.failed == 0) {
			*d = t;
			return;
		}
	}
}

static double worst_violation(const struct design *d)
{
	double v = 0;
	for (int k = 0; k < d->prob.ncons; k++)
		v = fmax(v, constraint_violation(d, &d->prob.cons[k]));
	for (int i = 0; i < PT_COUNT; i++)
		for (int a = 0; a < 3; a++)
			if (d->prob.free[i][a]) {
				double x = *coord((struct design *)d, i, a);
				v = fmax(v, fmax(d->prob.lo[i][a] - x, x - d->prob.hi[i][a]));
			}
	return v;
}

static void test_study(const char *name)
{
	struct session s;
	struct optim_opts o;
	struct optim_result *r = malloc(sizeof *r);
	struct cost_result c0, c1;
	const char *why = NULL;

	if (load(&s, name) != 0) {
		tap_ok(0, "%s loads", name);
		free(r);
		return;
	}
	perturb(&s.d, 7);
	cost_eval(&s.d, &c0);
	optim_opts_init(&o);
	o.maxeval = 4000;
	if (optim_run(&s.d, &o, NULL, r, &why) != 0) {
		tap_ok(0, "%s: optimizer runs (%s)", name, why);
		free(r);
		return;
	}
	cost_eval(&r->best, &c1);
	tap_ok(r->feasible && c1.total < c0.total, "%s: cost %.4g -> %.4g from a perturbed start (%s)",
	       name, c0.total, c1.total, r->reason);
	tap_ok(worst_violation(&r->best) <= 1e-6, "%s: the result holds every constraint and bound (%.1e)",
	       name, worst_violation(&r->best));
	tap_ok(c1.failed == 0, "%s: the result assembles over the whole grid", name);
	if (r->best.prob.keep_tie_rod)
		tap_near(v3_dist(r->best.g.pt[PT_B], r->best.g.pt[PT_B0]),
		         v3_dist(s.d.g.pt[PT_B], s.d.g.pt[PT_B0]), 1e-5, "the tie-rod length is kept");
	session_free(&s);
	free(r);
}

static long stop_after;
static int stop_cb(void *ctx) { (void)ctx; return --stop_after < 0; }

static void test_stop(void)
{
	struct session s;
	struct optim_opts o;
	struct optim_cb cb = { NULL, stop_cb, NULL };
	struct optim_result *r = malloc(sizeof *r);
	struct cost_result c1;
	const char *why;

	load(&s, "sports-study");
	optim_opts_init(&o);
	stop_after = 60;
	optim_run(&s.d, &o, &cb, r, &why);
	cost_eval(&r->best, &c1);
	tap_ok(r->interrupted && r->evals < 200, "a stop request ends the run (%ld evaluations)", r->evals);
	tap_ok(r->feasible && c1.total <= r->cost0 * (1 + 1e-9) && worst_violation(&r->best) <= 1e-6,
	       "and keeps the best feasible design (feasible %d, %.6g <= %.6g, violation %.1e)",
	       r->feasible, c1.total, r->cost0, worst_violation(&r->best));
	session_free(&s);
	free(r);
}

/* Multi-start includes the local run from the start, so with the same
 * budget per start it can only do as well or better. */
static void test_global(void)
{
	struct session s;
	struct optim_opts o;
	struct optim_result *a = malloc(sizeof *a), *b = malloc(sizeof *b);
	const char *why;

	load(&s, "family-step2");
	optim_opts_init(&o);
	o.maxeval = 4000;
	optim_run(&s.d, &o, NULL, a, &why);
	o.global = 1;
	o.starts = 3;
	o.maxeval = 12000;
	optim_run(&s.d, &o, NULL, b, &why);
	tap_ok(b->feasible && b->starts == 3 && b->cost <= a->cost * (1 + 1e-9),
	       "global (3 starts, best from start %d) %.6g <= local %.6g", b->best_start, b->cost, a->cost);
	tap_ok(worst_violation(&b->best) <= 1e-6, "the global result holds every constraint and bound");
	session_free(&s);
	free(a);
	free(b);
}

int main(void)
{
	test_study("family-step1");
	test_study("family-step2");
	test_study("sports-study");
	test_study("suv-study");
	test_stop();
	test_global();
	return tap_done();
}
