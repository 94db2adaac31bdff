/* trust-tasks.c - the trust benchmark's tasks, starts and best costs. */
#include "trust-tasks.h"

#include <math.h>
#include <stdlib.h>

#include "engine.h"
#include "optim.h"
#include "preset.h"
#include "script.h"
#include "session.h"

const struct trust_task trust_tasks[] = {
	{ "family-step1", "family-step1", NULL },
	{ "family-step2", "family-step2", NULL },
	{ "sports-study", "sports-study", NULL },
	{ "suv-study", "suv-study", NULL },
	{ "bump-peugeot", "peugeot405", "free B 20\nfree B0 20\n" },
	{ "bump-suv", "suv", "free B 20\nfree B0 20\n" },
	{ "bump-sports", "sports", "free B 20\nfree B0 20\n" },
};
const int trust_ntasks = (int)(sizeof trust_tasks / sizeof trust_tasks[0]);

static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }

int trust_load(const struct trust_task *t, struct design *d)
{
	struct session s;
	const struct preset *p = preset_find(t->preset);
	int rc = -1;

	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	if (p && script_run_text(&s, p->text, t->preset) == 0 &&
	    (!t->commands || script_run_text(&s, t->commands, t->name) == 0)) {
		*d = s.d;
		rc = 0;
	}
	session_free(&s);
	return rc;
}

/* Inside the bounds, and with keep-tie-rod at the task's tie-rod length. */
static int admissible(const struct design *d, struct design *s)
{
	struct tie_dep t;
	double v;

	if (tie_dep_choose(&d->prob, &d->g, v3_dist(d->g.pt[PT_B], d->g.pt[PT_B0]), &t) != 0)
		return 1;
	if (tie_dep_apply(&t, &s->g) > 0)
		return 0;
	v = v3_get(s->g.pt[t.pt], t.axis);
	return v >= d->prob.lo[t.pt][t.axis] && v <= d->prob.hi[t.pt][t.axis];
}

int trust_start(const struct design *d, uint64_t seed, uint64_t k, struct design *out)
{
	struct rng g;

	rng_stream(&g, seed, k);
	for (int draw = 1; draw <= 1000; draw++) {
		struct cost_result r;
		*out = *d;
		for (int i = 0; i < PT_COUNT; i++)
			for (int a = 0; a < 3; a++)
				if (d->prob.free[i][a] && geom_has(&d->g, i))
					*v3_at(&out->g.pt[i], a) = d->prob.lo[i][a] +
						rng_uniform(&g) * (d->prob.hi[i][a] - d->prob.lo[i][a]);
		if (!admissible(d, out))
			continue;
		cost_eval(out, &r);
		if (r.ok && r.failed == 0)
			return draw;
	}
	return -1;
}

double trust_best(const struct design *d, long maxeval, double best_local)
{
	struct optim_opts o;
	struct optim_result *r = xcalloc(1, sizeof *r);
	const char *why;
	double best = best_local;

	optim_opts_init(&o);
	o.global = 1;
	o.maxeval = maxeval;
	if (optim_run(d, &o, NULL, r, &why) == 0 && r->feasible && r->cost < best)
		best = r->cost;
	free(r);
	return best;
}

int trust_success(double cost, double best)
{
	return cost <= best + TRUST_TOL * fabs(best);
}
