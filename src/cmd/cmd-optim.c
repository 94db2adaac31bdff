/* cmd-optim.c - optimize: run the optimizer, report like the thesis's
 * Table 4 (point, optimized, initial, change), then every metric before
 * and after, the cost's make-up and the optimality measure, and keep the
 * result. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "cmd-topo.h"
#include "cost-cmd.h"
#include "engine.h"
#include "handlers.h"
#include "optim.h"
#include "optim-explain.h"
#include "serial.h"
#include "strbuf.h"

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

enum { O_LOCAL, O_GLOBAL, O_MAXEVAL, O_TOL, O_STARTS, O_ALGO, O_MINIMIZE, O_MINIMAX };
static const struct optdef options[] = {
	[O_LOCAL] = { "local", 0 }, [O_GLOBAL] = { "global", 0 }, [O_MAXEVAL] = { "maxeval", 1 },
	[O_TOL] = { "tol", 1 }, [O_STARTS] = { "starts", 1 }, [O_ALGO] = { "algo", 1 },
	[O_MINIMIZE] = { "minimize", 1 }, [O_MINIMAX] = { "minimax", 1 }, { NULL, 0 },
};

/* minimize METRIC or minimax CHARACTERISTIC. */
static int parse_objective(struct session *s, const struct optargs *a, struct objective *ob)
{
	if (a->given[O_MINIMIZE] && a->given[O_MINIMAX])
		return session_err(s, "either minimize or minimax, not both");
	if (a->given[O_MINIMIZE]) {
		ob->kind = OBJ_METRIC;
		ob->metric = metric_find(a->val[O_MINIMIZE][0]);
		if (ob->metric < 0) {
			char dym[80];
			return session_err(s, "minimize: no metric called '%.40s' (help metrics)%s", a->val[O_MINIMIZE][0],
			                   did_you_mean_metric(a->val[O_MINIMIZE][0], dym, sizeof dym));
		}
	}
	if (a->given[O_MINIMAX]) {
		ob->kind = OBJ_MINIMAX;
		ob->charac = cost_char_find(a->val[O_MINIMAX][0]);
		if (ob->charac < 0)
			return session_err(s, "minimax: '%.40s' is not a characteristic of the cost (help weight)",
			                   a->val[O_MINIMAX][0]);
	}
	return 0;
}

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
	return parse_objective(s, &a, &o->obj);
}

static const char *objective_name(const struct objective *ob, char *buf, size_t n)
{
	if (ob->kind == OBJ_METRIC)
		snprintf(buf, n, "%s", metric_info(ob->metric)->name);
	else if (ob->kind == OBJ_MINIMAX)
		snprintf(buf, n, "max |%s change - desired| over the travel sweep", cost_char_name(ob->charac));
	else
		snprintf(buf, n, "cost");
	return buf;
}

/* The first-order optimality measure, said plainly when it is not small. */
#define GAIN_SMALL 1e-6
static void print_optimality(struct session *s, const struct optim_result *r)
{
	if (r->interrupted) {
		session_out(s, "optimality: not measured (stopped)\n");
		return;
	}
	if (r->exhausted)
		session_out(s, "optimality: NOT converged: the evaluation budget (maxeval) is used up; "
		            "run optimize again or raise maxeval\n");
	if (!isnan(r->kkt))
		session_out(s, "optimality: KKT residual %.2g, %.2g of the objective or its gradient (%.2g; "
		            "per bound width; %d constraints, %d bounds active): %s\n", r->kkt, optim_kkt_rel(r),
		            r->kkt_grad, r->kkt_cons, r->kkt_bounds,
		            optim_kkt_small(r) ? "small" : "NOT small: not a local optimum");
	if (r->floor && !r->exhausted)
		session_out(s, "optimality: the objective is %.2g of its start value (under 1e-5): nothing"
		            " left to gain, so the restarts stop\n", r->cost / r->cost0);
	if (isnan(r->optimality) || r->exhausted)
		return;
	if (r->optimality <= GAIN_SMALL)
		session_out(s, "optimality: a restart from the result gains %.2g of it (small: a local optimum)\n",
		            fmax(r->optimality, 0));
	else
		session_out(s, "optimality: NOT converged: a restart from the result still gains %.2g of it; "
		            "run optimize again or raise maxeval\n", r->optimality);
}

static void print_table(struct session *s, const struct design *a, const struct design *b, const char *head)
{
	static const char ax[3] = { 'x', 'y', 'z' };
	session_out(s, "%-8s %12s %12s %10s\n", "position", head, "initial", "change");
	for (int i = 0; i < PT_COUNT; i++) {
		int any = b->prob.free[i][0] || b->prob.free[i][1] || b->prob.free[i][2];
		for (int k = 0; any && k < 3; k++) {
			double o = v3_get(b->g.pt[i], k), n = v3_get(a->g.pt[i], k);
			session_out(s, "%s_%-5s %12.4f %12.4f %+10.4f%s\n", (char[]){ ax[k], 0 }, geom_point_name(i),
			            o, n, o - n, b->prob.free[i][k] ? "" : "  (fixed)");
		}
	}
}

/* The result's cost (when it was not the objective) and its make-up. */
static void print_makeup(struct session *s, const struct design *d, int objective)
{
	struct cost_result c;

	cost_eval(d, &c);
	if (!c.ok)
		return;
	if (objective != OBJ_COST)
		session_out(s, "cost of the result %.6g = wheel travel %.6g + steering %.6g\n", c.total,
		            c.travel_part, c.steer_part);
	cost_print_shares(s, &c, &d->cost, objective == OBJ_COST);
}

/* Keep (or, after a feasible run, forget) the least infeasible design. */
static void keep_least(struct session *s, const struct optim_result *r)
{
	if (r->feasible) {
		free(s->opt_kept);
		s->opt_kept = NULL;
		return;
	}
	if (!s->opt_kept)
		s->opt_kept = xmalloc(2 * sizeof *s->opt_kept);
	s->opt_kept[0] = s->d;
	s->opt_kept[1] = r->least;
}

int optimize_show(struct session *s)
{
	if (!s->opt_kept)
		return session_err(s, "no optimize without a feasible design to show: each run that finds none "
		                   "keeps its least infeasible design here");
	session_out(s, "the last optimize found no feasible design; the least infeasible one it evaluated, "
	            "beside its start (`optimize apply` takes it):\n");
	print_table(s, &s->opt_kept[0], &s->opt_kept[1], "infeasible");
	metrics_print_change(s, &s->opt_kept[0], &s->opt_kept[1], -1);
	return 0;
}

static int optimize_apply(struct session *s)
{
	if (!s->opt_kept)
		return session_err(s, "no least infeasible design to apply: only an optimize that finds no "
		                   "feasible design keeps one");
	if (!design_equal(&s->d, &s->opt_kept[0]))
		return session_err(s, "the design has changed since the optimize that kept it: run optimize again");
	s->d = s->opt_kept[1];
	session_out(s, "the least infeasible design applied (undo goes back)\n");
	return 0;
}

/* An infeasible run: what it did, in a line, then why. */
static void print_infeasible(struct session *s, const struct optim_opts *o, const struct optim_result *r)
{
	char name[96];
	session_out(s, "%s %.6g at the start: NO feasible design found in %ld evaluations (%.2f s, %d free "
	            "coordinates%s); the start is kept\n", objective_name(&o->obj, name, sizeof name), r->cost0,
	            r->evals, r->seconds, r->nvar, r->interrupted ? ", stopped by the user" :
	            r->exhausted ? ", the evaluation budget used up" : "");
	optim_explain(s, &s->d, r);
}

/* The text of constraint i as `constrain` lists it, in b. */
static const char *cons_text(const struct session *s, int i, struct strbuf *b)
{
	sb_init(b);
	design_write_constraint(&s->d.prob.cons[i], b);
	return sb_str(b) + strlen("constrain ");
}

/* Refuse, before running, constraints no design can satisfy: 0, or -1
 * after saying which and why. */
static int refuse_contradiction(struct session *s)
{
	struct contradiction c;
	struct strbuf a, b;
	const struct constraint *k;
	int rc;

	if (!problem_contradiction(&s->d.prob, &s->d.g, &c))
		return 0;
	k = &s->d.prob.cons[c.a];
	sb_init(&a);
	sb_init(&b);
	if (c.b >= 0)
		rc = session_err(s, "constraints %d (%s) and %d (%s) contradict each other: no design holds both "
		                 "(not optimized)", c.a + 1, cons_text(s, c.a, &a), c.b + 1, cons_text(s, c.b, &b));
	else {
		const struct operand *x = k->lhs.kind == OPD_COORD ? &k->lhs : &k->rhs;
		if (k->range && k->rhs.kind == OPD_COORD)
			x = &k->rhs;
		rc = session_err(s, "constraint %d, %s, is out of reach: %s.%c is free from %g to %g mm only "
		                 "(not optimized; widen its bounds with free)", c.a + 1, cons_text(s, c.a, &a),
		                 geom_point_name(x->pt), "xyz"[x->axis], c.lo, c.hi);
	}
	sb_free(&a);
	sb_free(&b);
	return rc;
}

int cmd_optimize(struct session *s, int argc, char **argv)
{
	struct optim_opts o;
	struct run run = { s, 0 };
	struct optim_cb cb = { on_progress, on_stop, &run };
	static struct optim_result r;
	const char *why;
	int topologies = argc > 1 && strcasecmp(argv[1], "topologies") == 0;
	char name[96];

	if (argc == 2 && strcasecmp(argv[1], "apply") == 0)
		return optimize_apply(s);

	optim_opts_init(&o);
	if (parse_opts(s, argc - topologies, argv + topologies, &o) < 0)
		return -1;
	if (o.maxeval > s->limits.evals)
		o.maxeval = s->limits.evals;
	if (o.starts > s->limits.evals)
		o.starts = (int)s->limits.evals;
	if (refuse_contradiction(s) < 0)
		return -1;
	if (topologies) /* cmd-topo-optim.c */
		return optimize_topologies(s, &o, &cb);
	if (optim_run(&s->d, &o, &cb, &r, &why) < 0)
		return session_err(s, "%s", why);
	if (s->sink.progress)
		s->sink.progress(s->sink.ctx, NULL);
	keep_least(s, &r);
	if (!r.feasible) {
		print_infeasible(s, &o, &r);
		return 0;
	}
	print_table(s, &s->d, &r.best, "optimized");
	metrics_print_change(s, &s->d, &r.best, o.obj.kind == OBJ_METRIC ? o.obj.metric : -1);
	session_out(s, "%s %.6g -> %.6g (%s); %ld evaluations in %.2f s (%.0f /s), %d free coordinates, ",
	            objective_name(&o.obj, name, sizeof name), r.cost0, r.cost,
	            "feasible",
	            r.evals, r.seconds, (double)r.evals / (r.seconds > 0 ? r.seconds : 1), r.nvar);
	if (o.global)
		session_out(s, "global: best of %d starts from start %d, %s\n", r.starts, r.best_start, r.reason);
	else
		session_out(s, "local: %s\n", r.reason);
	if (r.viol > 1e-6)
		session_out(s, "largest constraint violation %.4g\n", r.viol);
	print_optimality(s, &r);
	print_makeup(s, &r.best, (int)o.obj.kind);
	s->d = r.best;
	return 0;
}
