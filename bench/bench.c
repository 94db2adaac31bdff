/* bench.c - `make bench`: solver throughput in poses per second.
 *
 * A pose is one solved (travel, rack) state with all its characteristics.
 * Figures only; nothing here passes or fails.  Uses the compiled-in
 * presets through the command layer, so it measures what users run. */
#include <math.h>
#include <stdio.h>
#include <time.h>

#include "cmd.h"
#include "engine.h"
#include "optim.h"
#include "preset.h"
#include "script.h"
#include "session.h"

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }

/* Poses per second over repeated sweeps for 0.3 s; the best of five such
 * rounds, since other processes only ever slow a round down. */
static double poses_per_second(const struct rig *r, const struct sweep_spec *sp, size_t *n)
{
	struct table t;
	const char *why;
	double best = 0;

	table_init(&t);
	for (int round = 0; round < 5; round++) {
		double t0 = now(), dt;
		int reps = 0;
		do {
			sweep_run(r, sp, CM_ALL, &t, &why);
			reps++;
			dt = now() - t0;
		} while (dt < 0.3);
		if ((double)t.n * reps / dt > best)
			best = (double)t.n * reps / dt;
	}
	*n = t.n;
	table_free(&t);
	return best;
}

#define POSE_TARGET 3.1e6 /* poses per second, every preset (issue 10) */

/* What a figure is against the target: nothing when it is met. */
static const char *verdict(double pps)
{
	return pps >= POSE_TARGET ? "" : "  below the target";
}

static void bench_preset(const char *name)
{
	struct session s;
	const struct rig *r;
	struct sweep_spec travel = { SWEEP_TRAVEL, { -80, 80, 1 }, { 0, 0, 1 } };
	struct sweep_spec grid = { SWEEP_GRID, { -80, 80, 2 }, { -60, 60, 2 } };
	size_t n;
	double pps;

	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	script_run_text(&s, preset_find(name)->text, name);
	r = session_rig(&s);
	pps = poses_per_second(r, &travel, &n);
	printf("%-18s %-10s travel sweep (%4zu poses): %6.2f M poses/s%s\n", name,
	       kind_name(r->g.kind), n, pps / 1e6, verdict(pps));
	pps = poses_per_second(r, &grid, &n);
	printf("%-18s %-10s grid sweep   (%4zu poses): %6.2f M poses/s%s\n", name,
	       kind_name(r->g.kind), n, pps / 1e6, verdict(pps));
	session_free(&s);
}

/* ns per pose of fn over a travel sweep of rig r at rack 0, best of
 * five rounds of 0.2 s. */
struct loads_run {
	const struct rig *r;
	const struct design *d;
	int cases;          /* 0: the pose alone; else this many cases' loads */
	double sink;
};

static void loads_sweep(struct loads_run *x)
{
	struct solve_warm w = { 0 };
	for (int i = -80; i <= 80; i++) {
		struct load_pose lp;
		struct load_pair pair;
		struct load_axle ax;
		if (!x->cases) {
			solve_pose(x->r, i, 0, &w, &lp.p);
			x->sink += lp.p.c.theta;
			continue;
		}
		loads_pose(x->r, i, 0, &w, &lp);
		for (int k = 0; k < x->cases; k++) {
			loads_case_pair(&x->d->loads, &x->d->veh, &x->d->g, k, &pair);
			loads_axle(&lp.fm, lp.mir, &pair, 8, &ax);
			x->sink += ax.wheel[0].member[LM_SPRING];
		}
	}
}

static double ns_per_pose(struct loads_run *x)
{
	double best = 1e30;
	for (int round = 0; round < 5; round++) {
		double t0 = now(), dt;
		long reps = 0;
		do {
			loads_sweep(x);
			reps++;
			dt = now() - t0;
		} while (dt < 0.2);
		if (dt / (double)(reps * 161) < best)
			best = dt / (double)(reps * 161);
	}
	return best * 1e9;
}

/* The loads on top of the pose: the frame (members, factors, the per-N
 * responses) and one case on both wheels; and each case after it. */
static void bench_loads(const char *name)
{
	struct session s;
	struct loads_run x = { 0 };
	double pose, one, all;

	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	script_run_text(&s, preset_find(name)->text, name);
	if (s.d.g.kind == GEOM_WISHBONE)
		script_run_text(&s, "point S 20 -150 -175; point S0 20 -190 250", "bench");
	x.r = session_rig(&s);
	x.d = &s.d;
	pose = ns_per_pose(&x);
	x.cases = 1;
	one = ns_per_pose(&x);
	x.cases = LOAD_STANDARD;
	all = ns_per_pose(&x);
	printf("%-18s %-10s loads: pose %5.0f ns; + frame and one case %5.0f ns; + each further case %4.0f ns\n",
	       name, kind_name(x.r->g.kind), pose, one - pose, (all - one) / (LOAD_STANDARD - 1));
	session_free(&s);
}

/* The rig of a preset with extra commands run on it, in s. */
static const struct rig *rig_of(struct session *s, const char *name, const char *extra)
{
	session_init(s);
	s->sink.out = s->sink.err = quiet;
	script_run_text(s, preset_find(name)->text, name);
	if (extra)
		cmd_run_line(s, extra);
	return session_rig(s);
}

/* The pose time of each kind on one design: the SUV as a double wishbone,
 * as a five-link (paired, the same mechanism) and with its links split,
 * timed side by side (target: a five-link pose at most twice the
 * wishbone's). */
static void bench_kinds(void)
{
	static const char *const split = "point A2 -40.2 -2 -181; point C2 -51 -71.77 206";
	struct { const char *label, *preset, *extra; } k[] = {
		{ "suv (wishbone)", "suv", NULL },
		{ "suv-fivelink", "suv-fivelink", NULL },
		{ "split five-link", "suv-fivelink", split },
	};
	struct sweep_spec sweeps[2] = {
		{ SWEEP_TRAVEL, { -80, 80, 1 }, { 0, 0, 1 } },
		{ SWEEP_GRID, { -80, 80, 2 }, { -60, 60, 2 } },
	};
	struct session s[3];
	const struct rig *r[3];
	double ns[3][2];
	struct table t;

	table_init(&t);
	for (size_t i = 0; i < 3; i++) {
		r[i] = rig_of(&s[i], k[i].preset, k[i].extra);
		ns[i][0] = ns[i][1] = INFINITY;
	}
	/* rounds of each kind in turn, the best of each: load from other
	 * processes slows them alike */
	for (int round = 0; round < 9; round++)
		for (size_t i = 0; i < 3; i++)
			for (int j = 0; j < 2 && r[i]; j++) {
				double t0 = now(), dt;
				int reps = 0;
				const char *why;
				do {
					sweep_run(r[i], &sweeps[j], CM_ALL, &t, &why);
					reps++;
					dt = now() - t0;
				} while (dt < 0.1);
				ns[i][j] = fmin(ns[i][j], 1e9 * dt / ((double)t.n * reps));
			}
	for (size_t i = 0; i < 3; i++)
		session_free(&s[i]);
	table_free(&t);
	for (size_t i = 0; i < 3; i++)
		printf("%-18s travel sweep %6.0f ns/pose (%.2f x wishbone), grid %6.0f ns/pose (%.2f x)%s\n",
		       k[i].label, ns[i][0], ns[i][0] / ns[0][0], ns[i][1], ns[i][1] / ns[0][1],
		       i > 0 && fmax(ns[i][0] / ns[0][0], ns[i][1] / ns[0][1]) > 2 ? "  above the target" : "");
}

static void bench_study(const char *name)
{
	struct session s;
	struct optim_opts o;
	static struct optim_result r;
	const char *why;

	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	script_run_text(&s, preset_find(name)->text, name);
	optim_opts_init(&o);
	if (optim_run(&s.d, &o, NULL, &r, &why) != 0) {
		printf("%-14s optimize failed: %s\n", name, why);
	} else {
		printf("%-14s optimize: %5.2f s, %5ld evaluations, %6.0f evaluations/s, cost %.4g -> %.4g (%s)\n",
		       name, r.seconds, r.evals, (double)r.evals / r.seconds, r.cost0, r.cost, r.reason);
	}
	session_free(&s);
}

/* --- design studies --- */

static void load_preset(struct session *s, const char *name)
{
	session_init(s);
	s->sink.out = s->sink.err = quiet;
	script_run_text(s, preset_find(name)->text, name);
}

/* The full sensitivity table (every coordinate x every metric), best of 5. */
static void bench_sensitivity(const char *name)
{
	struct session s;
	struct coord c[STUDY_MAX_COORDS];
	static double d[STUDY_MAX_COORDS * MT_COUNT];
	double base[MT_COUNT], best = 1e9;
	size_t n;

	load_preset(&s, name);
	n = study_all_coords(&s.d, c);
	for (int round = 0; round < 5; round++) {
		double t0 = now(), dt;
		sens_eval(&s.d, c, n, METRIC_ALL, SENS_STEP, d, base);
		dt = now() - t0;
		best = dt < best ? dt : best;
	}
	printf("%-14s sensitivity: %zu coordinates x %d metrics in %6.2f ms (target < 20 ms)\n",
	       name, n, MT_COUNT, 1e3 * best);
	session_free(&s);
}

/* A 10 000-sample tolerance study (+-0.5 mm normal on every coordinate)
 * over the 17-pose travel sweep: the metrics of the sweep and the design
 * pose; then with full lock too; and the cost alone on fewer samples. */
static void bench_tolerance(const char *name, metric_set want, size_t n, const char *what)
{
	struct session s;
	struct tol_spec sp = { .n = n, .dist = TOL_NORMAL, .seed = 1, .want = want };
	struct tol_result r;
	const char *why;
	double best = 1e9;

	load_preset(&s, name);
	sp.nc = study_all_coords(&s.d, sp.c);
	for (size_t j = 0; j < sp.nc; j++)
		sp.tol[j] = 0.5;
	for (int round = 0; round < 3; round++) {
		double t0 = now(), dt;
		tol_run(&s.d, &sp, NULL, &r, &why);
		dt = now() - t0;
		best = dt < best ? dt : best;
		tol_free(&r);
	}
	printf("%-14s tolerance: %6zu samples, %-34s %6.3f s, %7.0f samples/s\n", name, n, what, best,
	       (double)n / best);
	session_free(&s);
}

/* A 10 s dynamics run at 1 kHz output, with both road wheels solved at
 * every sample, through the command (best of 5; target < 0.1 s). */
static void bench_dynamics(const char *model)
{
	struct session s;
	char line[160];
	double best = 1e9;

	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	script_run_text(&s, preset_find("peugeot405")->text, "peugeot405");
	snprintf(line, sizeof line, "set dyn-assist %s; set dyn-time 10; set dyn-rate 1000", model);
	cmd_run_line(&s, line);
	for (int round = 0; round < 5; round++) {
		double t0 = now(), dt;
		if (cmd_run_line(&s, "dynamics sine 90 1") != 0) {
			printf("dynamics (%s) failed\n", model);
			session_free(&s);
			return;
		}
		dt = now() - t0;
		best = dt < best ? dt : best;
	}
	printf("dynamics %-9s 10 s at 1 kHz (10001 samples, road wheels solved at each): %6.1f ms\n", model,
	       best * 1e3);
	session_free(&s);
}

int main(void)
{
	printf("hardpoint benchmark: one core, poses with all characteristics, best of 5 rounds (target >= %.1f M/s, issue 10)\n",
	       POSE_TARGET / 1e6);
	bench_preset("peugeot405");
	bench_preset("sports");
	bench_preset("suv");
	bench_preset("suv-optimized");
	printf("static loads at one pose, on top of its solve (target: about 1 us, issue 25):\n");
	bench_loads("peugeot405");
	bench_loads("suv");
	printf("topologies (target: a five-link pose in at most twice the wishbone's time):\n");
	bench_kinds();
	printf("case studies (target: each converges in under 1 s):\n");
	bench_study("family-step1");
	bench_study("family-step2");
	bench_study("sports-study");
	bench_study("suv-study");
	printf("design studies (targets: sensitivity < 20 ms; 10 000 samples over the 17-pose sweep < 1 s):\n");
	bench_sensitivity("peugeot405");
	bench_sensitivity("suv");
	bench_tolerance("peugeot405", METRIC_ALL & ~(METRIC_BIT(MT_ACKERMANN) | METRIC_BIT(MT_STEER_ERROR) |
	                METRIC_BIT(MT_COST)), 10000, "sweep and design metrics,");
	bench_tolerance("peugeot405", METRIC_ALL & ~METRIC_BIT(MT_COST), 10000, "and full lock,");
	bench_tolerance("peugeot405", METRIC_ALL, 1000, "every metric with the cost,");
	printf("steering-column dynamics (target: under 100 ms each):\n");
	bench_dynamics("none");
	bench_dynamics("hydraulic");
	return 0;
}
