/* trust.c - the trust benchmark (issue 15): how often the default local
 * optimizer reaches the best cost any method finds, and how fast.
 *
 *   bench/trust [-n STARTS] [-g GLOBAL_EVALS] [-t TASK] [-a METHOD]...
 *
 * For each task (trust-tasks.c), STARTS (20) seeded starts inside the
 * bounds; each runs the default local optimizer, and each -a METHOD given
 * for comparison: an algorithm (cobyla, slsqp, bobyqa, sbplx) and flags,
 * comma-separated: noelim (keep-tie-rod as an equality), nopolish (no
 * restart from the result), noexplore (no bound-flip restarts), nogn (no
 * Gauss-Newton steps before SLSQP), loose
 * (xtol 1e-2 mm, ftol 1e-9); "before" is slsqp,noelim,nopolish,noexplore,nogn,loose,
 * the default before issue 15.  Bounds-only
 * methods skip constrained tasks.  The best cost is the lowest of every run and of a
 * global run of GLOBAL_EVALS (200000) cost evaluations from the preset.  A run
 * succeeds within 1 % of the best.  Times are wall clock, each run alone;
 * the machine is shared, so compare columns of one run only.  Figures
 * only; nothing here passes or fails. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "optim.h"
#include "trust-tasks.h"
#include "engine.h"

#define STARTS_MAX 200
#define METHODS_MAX 6
#define SEED 15

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

struct method { const char *name, *algo; double cost[STARTS_MAX], secs[STARTS_MAX]; int ran; };

static int cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static double median(const double *v, int n)
{
	double s[STARTS_MAX];
	memcpy(s, v, (size_t)n * sizeof *v);
	qsort(s, (size_t)n, sizeof *s, cmp);
	return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

static int has(const char *list, const char *word)
{
	size_t n = strlen(word);
	for (const char *p = list; (p = strstr(p, word)) != NULL; p += n)
		if ((p == list || p[-1] == ',') && (p[n] == ',' || p[n] == 0))
			return 1;
	return 0;
}

/* The options of a method. */
static void method_opts(const char *m, struct optim_opts *o)
{
	static const char *const algos[] = { "cobyla", "slsqp", "bobyqa", "sbplx" };

	optim_opts_init(o);
	if (!m)
		return;
	for (int i = 0; i < 4; i++)
		if (has(m, algos[i]))
			o->algo = algos[i];
	if (has(m, "noelim") || has(m, "before"))
		o->tie_elim = 0;
	if (has(m, "nopolish") || has(m, "before"))
		o->polish = 0;
	if (has(m, "noexplore") || has(m, "before"))
		o->explore = 0;
	if (has(m, "nogn") || has(m, "before"))
		o->gn = 0;
	if (has(m, "loose") || has(m, "before")) {
		o->xtol = 1e-2;
		o->ftol = 1e-9;
	}
}

/* One local run from start; its best feasible cost (INFINITY if none). */
static double run_one(const struct design *start, const char *method, double *secs)
{
	struct optim_opts o;
	struct optim_result *r = xcalloc(1, sizeof *r);
	const char *why;
	double t0 = now(), cost = INFINITY;

	method_opts(method, &o);
	if (optim_run(start, &o, NULL, r, &why) == 0 && r->feasible)
		cost = r->cost;
	*secs = now() - t0;
	free(r);
	return cost;
}

static void bench_task(const struct trust_task *t, struct method *m, int nm, int n, long gevals)
{
	struct design *d = xmalloc(sizeof *d), *s = xmalloc(sizeof *s);
	double best = INFINITY;

	if (trust_load(t, d) != 0) {
		printf("%-14s cannot be loaded\n", t->name);
		goto out;
	}
	for (int j = 0; j < nm; j++)
		m[j].ran = !(m[j].algo && (d->prob.ncons > 0 || d->prob.keep_tie_rod) &&
		             (has(m[j].algo, "bobyqa") || has(m[j].algo, "sbplx")));
	for (int k = 0; k < n; k++) {
		if (trust_start(d, SEED, (uint64_t)k, s) < 0) {
			printf("%-14s start %d cannot be drawn\n", t->name, k);
			goto out;
		}
		for (int j = 0; j < nm; j++)
			if (m[j].ran) {
				m[j].cost[k] = run_one(s, m[j].algo, &m[j].secs[k]);
				best = fmin(best, m[j].cost[k]);
			}
	}
	best = trust_best(d, gevals, best);
	for (int j = 0; j < nm; j++) {
		int ok = 0;
		double worst = 0;
		if (!m[j].ran)
			continue;
		for (int k = 0; k < n; k++) {
			ok += trust_success(m[j].cost[k], best);
			worst = fmax(worst, m[j].cost[k] / best);
		}
		printf("%-14s %-16s %2d/%d  median %5.2f s  worst %8.4g x best  (best %.6g)\n", t->name,
		       m[j].name, ok, n, median(m[j].secs, n), worst, best);
	}
	fflush(stdout);
out:
	free(d);
	free(s);
}

int main(int argc, char **argv)
{
	static struct method m[METHODS_MAX] = { { "default", NULL, { 0 }, { 0 }, 0 } };
	int nm = 1, n = 20;
	long gevals = 200000;
	const char *only = NULL;

	for (int i = 1; i + 1 < argc; i += 2) {
		if (!strcmp(argv[i], "-n"))
			n = atoi(argv[i + 1]);
		else if (!strcmp(argv[i], "-g"))
			gevals = atol(argv[i + 1]);
		else if (!strcmp(argv[i], "-t"))
			only = argv[i + 1];
		else if (!strcmp(argv[i], "-a") && nm < METHODS_MAX) {
			m[nm].name = m[nm].algo = argv[i + 1];
			nm++;
		}
	}
	if (n < 1 || n > STARTS_MAX)
		n = 20;
	printf("trust benchmark: %d seeded starts per task, best of every run and a %ld-evaluation global run;\n"
	       "success: within 1 %% of the best (goal: 18 of 20, median under 0.5 s)\n", n, gevals);
	for (int i = 0; i < trust_ntasks; i++)
		if (!only || !strcmp(only, trust_tasks[i].name))
			bench_task(&trust_tasks[i], m, nm, n, gevals);
	return 0;
}
