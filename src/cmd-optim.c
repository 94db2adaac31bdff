/* cmd-optim.c - optimize: run the optimizer, report like the thesis's
 * Table 4 (point, optimized, initial, change) and keep the result. */
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "cmd-topo.h"
#include "handlers.h"
#include "optim.h"

/* The callbacks' context: the session, and the evaluations so far (each
 * evaluation polls on_stop once), held to the session's limit. */
struct run { struct session *s; long evals; };

static void on_progress(void *ctx, const struct optim_progress *p)
{
	struct session *s = ((struct run *)ctx)->s;
	char line[160];
	if (!s->sink.progress)
		return;
	snprintf(line, sizeof line, "optimize: start %d, %ld evaluations, cost %.6g, best %.6g, violation %.3g",
	         p->start + 1, p->evals, p->cost, p->best, p->viol);
	s->sink.progress(s->sink.ctx, line);
}

static int on_stop(void *ctx)
{
	struct run *r = ctx;
	return session_interrupted(r->s) || ++r->evals >= r->s->limits.evals;
}

enum { O_LOCAL, O_GLOBAL, O_MAXEVAL, O_TOL, O_STARTS, O_ALGO };
static const struct optdef options[] = {
	[O_LOCAL] = { "local", 0 }, [O_GLOBAL] = { "global", 0 }, [O_MAXEVAL] = { "maxeval", 1 },
	[O_TOL] = { "tol", 1 }, [O_STARTS] = { "starts", 1 }, [O_ALGO] = { "algo", 1 }, { NULL, 0 },
};

static int parse_opts(struct session *s, int argc, char **argv, struct optim_opts *o)
{
	struct optargs a;
	long n;
	double v;

	if (opts_parse(s, options, argc - 1, argv + 1, &a) < 0)
		return -1;
	if (a.npos > 0) {
		char what[80];
		snprintf(what, sizeof what, "unknown option '%.40s'", a.pos[0]);
		return cmd_usage_error(s, what, NULL);
	}
	if (a.given[O_LOCAL] && a.given[O_GLOBAL])
		return session_err(s, "either local or global, not both");
	o->global = a.given[O_GLOBAL] ? 1 : a.given[O_LOCAL] ? 0 : o->global;
	if (a.given[O_MAXEVAL]) {
		if (arg_count(s, "maxeval", a.val[O_MAXEVAL][0], 10, 10000000, &n) < 0)
			return -1;
		o->maxeval = n;
	}
	if (a.given[O_STARTS]) {
		if (arg_count(s, "starts", a.val[O_STARTS][0], 1, 1000, &n) < 0)
			return -1;
		o->starts = (int)n;
	}
	if (a.given[O_TOL]) {
		if (arg_number(s, "tol", a.val[O_TOL][0], &v) < 0)
			return -1;
		if (!(v > 0))
			return session_err(s, "tol must be > 0 (mm)");
		o->xtol = v;
	}
	if (a.given[O_ALGO])
		o->algo = a.val[O_ALGO][0];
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
	struct run run = { s, 0 };
	struct optim_cb cb = { on_progress, on_stop, &run };
	static struct optim_result r;
	const char *why;
	int topologies = argc > 1 && strcasecmp(argv[1], "topologies") == 0;

	optim_opts_init(&o);
	if (parse_opts(s, argc - topologies, argv + topologies, &o) < 0)
		return -1;
	if (o.maxeval > s->limits.evals)
		o.maxeval = s->limits.evals;
	if (o.starts > s->limits.evals)
		o.starts = (int)s->limits.evals;
	if (topologies) /* cmd-topo-optim.c */
		return optimize_topologies(s, &o, &cb);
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
