/* optim-explain.c - why an optimization found no feasible design: each
 * constraint the least infeasible design breaks, by how much; the best
 * value of each of its operands that the free coordinates reach within
 * their bounds (that operand alone optimized); the coordinates not free
 * that move it most (its sensitivity); and one sentence to act on. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "engine.h"
#include "optim-explain.h"
#include "serial.h"

#define REACH_MAXEVAL 4000  /* evaluations of one operand's own run */
#define SENS_SHOWN 3        /* coordinates not free named per operand */
#define VIOL_SHOWN 1e-6     /* a half broken by less holds (the optimizer's FEAS_TOL) */

/* The metric an operand is (a static by the metric of its name), or -1. */
static int operand_metric(const struct operand *o)
{
	if (o->kind == OPD_METRIC)
		return o->metric;
	if (o->kind == OPD_STATIC)
		return metric_find(static_name(o->id));
	return -1;
}

static const char *operand_text(const struct operand *o, char *buf, size_t n)
{
	struct strbuf b;
	sb_init(&b);
	design_write_operand(o, &b);
	snprintf(buf, n, "%s", sb_str(&b));
	sb_free(&b);
	return buf;
}

static const char *operand_unit(const struct operand *o)
{
	int m = operand_metric(o);
	return o->kind == OPD_COORD ? "mm" : m >= 0 ? metric_info(m)->unit : "";
}

/* The best value of operand o (down: its smallest, else its largest)
 * that the free coordinates of start reach within their bounds: a
 * coordinate's bound, or the operand alone optimized (keep-tie-rod kept,
 * no constraint).  NaN when it cannot be found. */
static double reachable(const struct design *start, const struct operand *o, int down)
{
	struct optim_opts op;
	struct optim_result *r;
	struct design *d;
	const char *why;
	double m[MT_COUNT], v = NAN;
	int id = operand_metric(o);

	if (o->kind == OPD_COORD) {
		if (!start->prob.free[o->pt][o->axis])
			return v3_get(start->g.pt[o->pt], o->axis);
		return down ? start->prob.lo[o->pt][o->axis] : start->prob.hi[o->pt][o->axis];
	}
	if (id < 0)
		return NAN;
	optim_opts_init(&op);
	op.maxeval = REACH_MAXEVAL;
	op.obj = (struct objective){ .kind = OBJ_METRIC, .metric = id, .maximize = !down };
	d = xmalloc(sizeof *d);
	r = xmalloc(sizeof *r);
	*d = *start;
	d->prob.ncons = 0;
	if (optim_run(d, &op, NULL, r, &why) == 0 && r->feasible &&
	    metric_eval(&r->best, METRIC_BIT(id), m, NULL) == 0)
		v = m[id];
	free(r);
	free(d);
	return v;
}

/* The coordinates not free of d that move metric id most, per mm. */
static void movers(struct session *s, const struct design *d, int id)
{
	size_t k0 = (size_t)id;
	struct coord all[STUDY_MAX_COORDS], c[STUDY_MAX_COORDS];
	double base[MT_COUNT], *g;
	size_t n = 0, na = study_all_coords(d, all);
	int shown = 0;

	for (size_t i = 0; i < na; i++)
		if (!d->prob.free[all[i].pt][all[i].axis])
			c[n++] = all[i];
	if (n == 0)
		return;
	g = xmalloc(n * MT_COUNT * sizeof *g);
	sens_eval(d, c, n, METRIC_BIT(id), SENS_STEP, g, base);
	session_out(s, "    not free, %s moves most with (per mm, `sensitivity %s`):", metric_info(id)->name,
	            metric_info(id)->name);
	for (int k = 0; k < SENS_SHOWN; k++) {
		size_t best = n;
		for (size_t i = 0; i < n; i++) {
			double v = g[i * MT_COUNT + k0];
			if (!isnan(v) && v != 0 && (best == n || fabs(v) > fabs(g[best * MT_COUNT + k0])))
				best = i;
		}
		if (best == n)
			break;
		session_out(s, "%s %s.%c %+.4g", shown++ ? "," : "", geom_point_name(c[best].pt),
		            "xyz"[c[best].axis], g[best * MT_COUNT + k0]);
		g[best * MT_COUNT + k0] = NAN;
	}
	session_out(s, "%s\n", shown ? "" : " none");
	free(g);
}

/* One operand of a broken half: its value, the best reachable, the
 * coordinates that would move it.  down: it must decrease. */
static void explain_operand(struct session *s, const struct design *start, const struct design *least,
                            const struct operand *o, const struct operand *bound, int down)
{
	char name[64];
	double now = operand_value(least, o), best = reachable(start, o, down);
	double b = operand_value(least, bound);
	const char *u = operand_unit(o);
	int id = operand_metric(o);

	if (o->kind == OPD_NUMBER)
		return;
	operand_text(o, name, sizeof name);
	if (o->kind == OPD_COORD && !start->prob.free[o->pt][o->axis])
		session_out(s, "    %s is not free: fixed at %.6g mm\n", name, now);
	else if (isnan(best))
		session_out(s, "    %s: its best value within the bounds is not known (%s is no metric to optimize)\n",
		            name, name);
	else
		session_out(s, "    %s %s %.6g %s at best within the free coordinates' bounds (%s alone %s); "
		            "the bound is %.6g%s\n", name, down ? "reaches down to" : "reaches up to", best, u, name,
		            o->kind == OPD_COORD ? "at its bound" : down ? "minimized" : "maximized", b,
		            (down ? best >= b : best <= b) ? ": out of reach" : "");
	if (id >= 0)
		movers(s, least, id);
}

/* The broken halves of constraint k (number i + 1) at the least infeasible design. */
static int explain_constraint(struct session *s, const struct design *start, const struct design *least,
                              int i)
{
	const struct constraint *k = &start->prob.cons[i];
	struct constraint h[2];
	struct strbuf b;
	double v = constraint_violation(least, k), v0 = constraint_violation(start, k);
	int n = constraint_halves(k, h);
	const char *u;

	if (!(v > VIOL_SHOWN))
		return 0;
	sb_init(&b);
	design_write_constraint(k, &b);
	u = operand_unit(k->lhs.kind != OPD_NUMBER ? &k->lhs : &k->rhs);
	session_out(s, "  constraint %d, %s: broken by %.4g%s%s at the least infeasible design (by %.4g at the start)\n",
	            i + 1, sb_str(&b) + strlen("constrain "), v, *u ? " " : "", u, v0);
	sb_free(&b);
	for (int j = 0; j < n; j++) {
		if (!(constraint_violation(least, &h[j]) > VIOL_SHOWN))
			continue;
		/* lhs < rhs broken: lhs down or rhs up; lhs > rhs: the other way */
		explain_operand(s, start, least, &h[j].lhs, &h[j].rhs, h[j].less);
		explain_operand(s, start, least, &h[j].rhs, &h[j].lhs, !h[j].less);
	}
	return i + 1;
}

void optim_explain(struct session *s, const struct design *start, const struct optim_result *r)
{
	int last = 0, nbroken = 0;

	session_out(s, "the least infeasible design evaluated breaks the constraints by %.4g at most "
	            "(the start by %.4g):\n", r->least_viol, r->viol0);
	for (int i = 0; i < start->prob.ncons; i++) {
		int k = explain_constraint(s, start, &r->least, i);
		if (k) {
			last = k;
			nbroken++;
		}
	}
	if (r->least_viol > VIOL_SHOWN && nbroken == 0)
		session_out(s, "  the tie-rod length cannot be kept within the free coordinates' bounds\n");
	session_out(s, "No design within the free coordinates' bounds was found to hold every constraint, so the "
	            "start is kept: free a coordinate named above, widen the bounds");
	if (last)
		session_out(s, " or relax constraint %d", last);
	session_out(s, "; `show optimize` shows the least infeasible design, `optimize apply` takes it.\n");
}
