/* cmd-optim.c - optimize: run the optimizer, report like the thesis's
 * Table 4 (point, optimized, initial, change) and keep the result. */
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "handlers.h"
#include "optim.h"

static void on_progress(void *ctx, const struct optim_progress *p)
{
	struct session *s = ctx;
	char line[160];
	if (!s->sink.progress)
		return;
	snprintf(line, sizeof line, "optimize: start %d, %ld evaluations, cost %.6g, best %.6g, violation %.3g",
	         p->start + 1, p->evals, p->cost, p->best, p->viol);
	s->sink.progress(s->sink.ctx, line);
}

static int on_stop(void *ctx)
{
	return ((struct session *)ctx)->interrupted;
}

static int parse_opts(struct session *s, int argc, char **argv, struct optim_opts *o)
{
	for (int i = 1; i < argc; i++) {
		long n;
		double v;
		if (!strcasecmp(argv[i], "local"))
			o->global = 0;
		else if (!strcasecmp(argv[i], "global"))
			o->global = 1;
		else if (i + 1 < argc && !strcasecmp(argv[i], "maxeval")) {
			if (arg_count(s, "maxeval", argv[++i], 10, 10000000, &n) < 0)
				return -1;
			o->maxeval = n;
		} else if (i + 1 < argc && !strcasecmp(argv[i], "starts")) {
			if (arg_count(s, "starts", argv[++i], 1, 1000, &n) < 0)
				return -1;
			o->starts = (int)n;
		} else if (i + 1 < argc && !strcasecmp(argv[i], "tol")) {
			if (arg_number(s, "tol", argv[++i], &v) < 0)
				return -1;
			if (!(v > 0))
				return session_err(s, "tol must be > 0 (mm)");
			o->xtol = v;
		} else if (i + 1 < argc && !strcasecmp(argv[i], "algo"))
			o->algo = argv[++i];
		else
			return session_err(s, "unknown option '%.40s'; usage: optimize [local|global] [maxeval N] [tol MM] [starts N] [algo cobyla|slsqp|bobyqa|sbplx]", argv[i]);
	}
	return 0;
}

static void print_table(struct session *s, const struct design *a, const struct design *b)
{
	static const char ax[3] = { 'x', 'y', 'z' };
	session_out(s, "%-8s %12s %12s %10s\n", "position", "optimized", "initial", "change");
	for (int i = 0; i < PT_COUNT; i++) {
		int any = b->prob.free[i][0] || b->prob.free[i][1] || b->prob.free[i][2];
		for (int k = 0; any && k < 3; k++) {
			double o = v3_get(b->g.pt[i], k), n = v3_get(a->g.pt[i], k);
			session_out(s, "%s_%-5s %12.4f %12.4f %+10.4f%s\n", (char[]){ ax[k], 0 }, geom_point_name(i),
			            o, n, o - n, b->prob.free[i][k] ? "" : "  (fixed)");
		}
	}
}

int cmd_optimize(struct session *s, int argc, char **argv)
{
	struct optim_opts o;
	struct optim_cb cb = { on_progress, on_stop, s };
	static struct optim_result r;
	const char *why;

	optim_opts_init(&o);
	if (parse_opts(s, argc, argv, &o) < 0)
		return -1;
	if (optim_run(&s->d, &o, &cb, &r, &why) < 0)
		return session_err(s, "%s", why);
	if (s->sink.progress)
		s->sink.progress(s->sink.ctx, NULL);
	print_table(s, &s->d, &r.best);
	session_out(s, "cost %.6g -> %.6g (%s); %ld evaluations in %.2f s (%.0f /s), %d free coordinates, ",
	            r.cost0, r.cost, r.feasible ? "feasible" : "NO feasible design found, kept the start",
	            r.evals, r.seconds, r.evals / (r.seconds > 0 ? r.seconds : 1), r.nvar);
	if (o.global)
		session_out(s, "global: best of %d starts from start %d, %s\n", r.starts, r.best_start, r.reason);
	else
		session_out(s, "local: %s\n", r.reason);
	if (r.viol > 1e-6)
		session_out(s, "largest constraint violation %.4g\n", r.viol);
	if (r.feasible)
		s->d = r.best;
	return 0;
}
