/* poses.c - pose rates of one tree, for bench/compare.sh: poses per
 * second over sweeps of each preset, for each set of characteristics.
 *
 * The same file builds against this tree and against an older one (the
 * comparison's base, 29e0c86 by default), whose pose computes its whole,
 * smaller table and has no characteristic mask: there it measures that
 * one set.  Output, one line per preset and set:
 *
 *     rate PRESET SET POSES_PER_SECOND
 *
 * With -n N it instead runs N sweeps of each and prints "count PRESET SET
 * POSES" lines, for a run under callgrind (instructions, not time).  A
 * preset name, and a set's name after it, measure only those.  Figures
 * only; nothing here passes or fails. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#if __has_include("engine.h")
#include "engine.h"
#endif /* else compare.sh gives the old tree's headers with -include */
#ifdef CM_ALL
#define HAVE_MASK 1
#else
#define HAVE_MASK 0
#endif
#include "preset.h"
#include "script.h"
#include "session.h"

/* The loads group (issue 25): CM(CG_LOADS) once it exists.  Until then
 * the set "loads" is not measured. */
#define BENCH_LOADS 0

struct set { const char *name; unsigned mask; };

#if HAVE_MASK
/* The cost's kinematic set: what the cost's poses compute when every one
 * of its characteristics but the roll centre carries a weight. */
static unsigned cost_set(void)
{
	struct cost_spec c;
	cost_spec_init(&c);
	for (int k = 0; k < CC_COUNT; k++)
		c.w[k] = k == CC_RC ? 0 : 1;
	return cost_mask(&c);
}
#endif

static int sets(struct set *s)
{
	int n = 0;
#if HAVE_MASK
	s[n++] = (struct set){ "cost", cost_set() };
	s[n++] = (struct set){ "full", CM_ALL & ~(unsigned)BENCH_LOADS };
	if (BENCH_LOADS)
		s[n++] = (struct set){ "loads", CM_ALL };
#else
	s[n++] = (struct set){ "all", 0 };
#endif
	return n;
}

static void sweep(const struct rig *r, const struct sweep_spec *sp, unsigned mask, struct table *t)
{
	const char *why;
#if HAVE_MASK
	sweep_run(r, sp, mask, t, &why);
#else
	(void)mask;
	sweep_run(r, sp, t, &why);
#endif
}

/* The process's CPU time, not the wall clock: on a shared machine the
 * time other processes hold the core is not this tree's. */
static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }

/* Poses per second over repeated sweeps for 0.2 s of CPU time, best of
 * five rounds: other processes only ever slow a round down. */
static double rate(const struct rig *r, const struct sweep_spec *sp, unsigned mask, struct table *t)
{
	double best = 0;

	for (int round = 0; round < 5; round++) {
		double t0 = now(), dt;
		long reps = 0;
		do {
			sweep(r, sp, mask, t);
			reps++;
			dt = now() - t0;
		} while (dt < 0.2);
		if ((double)t->n * (double)reps / dt > best)
			best = (double)t->n * (double)reps / dt;
	}
	return best;
}

int main(int argc, char **argv)
{
	static const char *const presets[] = { "peugeot405", "sports", "suv", "suv-optimized" };
	/* the grid of `make bench`: travel -80..80 by 2, rack -60..60 by 2 */
	struct sweep_spec grid = { SWEEP_GRID, { -80, 80, 2 }, { -60, 60, 2 } };
	struct set s[3];
	int ns = sets(s);
	long count = argc >= 3 && strcmp(argv[1], "-n") == 0 ? atol(argv[2]) : 0;
	const char *only = argc > (count ? 3 : 1) ? argv[count ? 3 : 1] : NULL;
	const char *only_set = argc > (count ? 4 : 2) ? argv[count ? 4 : 2] : NULL;

	for (size_t i = 0; i < sizeof presets / sizeof presets[0]; i++) {
		struct session ses;
		struct table t;
		const struct rig *r;

		if (only && strcmp(only, presets[i]) != 0)
			continue;
		session_init(&ses);
		ses.sink.out = ses.sink.err = quiet;
		script_run_text(&ses, preset_find(presets[i])->text, presets[i]);
		r = session_rig(&ses);
		table_init(&t);
		for (int k = 0; k < ns; k++) {
			if (only_set && strcmp(only_set, s[k].name) != 0)
				continue;
			if (count > 0) {
				for (long j = 0; j < count; j++)
					sweep(r, &grid, s[k].mask, &t);
				printf("count %s %s %zu\n", presets[i], s[k].name, t.n * (size_t)count);
			} else {
				printf("rate %s %s %.0f\n", presets[i], s[k].name, rate(r, &grid, s[k].mask, &t));
			}
			fflush(stdout);
		}
		table_free(&t);
		session_free(&ses);
	}
	return 0;
}
