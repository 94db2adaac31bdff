/* optim-eval.c - the optimizer's points: variables, objective,
 * constraints, the best design so far, progress.  No NLopt here. */
#include "optim-eval.h"

#include <string.h>
#include <time.h>

#include "engine.h"

double optim_now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int optim_collect(struct ctx *c, const struct design *d)
{
	c->tie0 = v3_dist(d->g.pt[PT_B], d->g.pt[PT_B0]);
	c->have_dep = c->o->tie_elim && tie_dep_choose(&d->prob, &d->g, c->tie0, &c->dep) == 0;
	c->equality = d->prob.keep_tie_rod && !c->have_dep;
	c->n = 0;
	for (int i = 0; i < PT_COUNT; i++)
		for (int a = 0; a < 3; a++) {
			if (!d->prob.free[i][a] || !geom_has(&d->g, i))
				continue;
			if (c->have_dep && i == c->dep.pt && a == c->dep.axis) {
				c->dep_lo = d->prob.lo[i][a];
				c->dep_hi = d->prob.hi[i][a];
				continue;
			}
			c->pt[c->n] = i;
			c->axis[c->n] = a;
			c->lo[c->n] = d->prob.lo[i][a];
			c->hi[c->n] = d->prob.hi[i][a];
			c->n++;
		}
	c->nx = c->n;
	c->nhalf = 0;
	for (int i = 0; i < d->prob.ncons; i++)
		c->nhalf += constraint_halves(&d->prob.cons[i], &c->half[c->nhalf]);
	c->ncons = c->nhalf + (c->have_dep ? 3 : 0);
	return c->n;
}

/* A range metric's sweep values at d, as changes from the first (-1: cannot). */
static int range_values(const struct design *d, const struct steer_rig *sr, int metric, double *y)
{
	int n = metric_range_values(d, sr, metric, y, EPI_MAX);
	for (int i = n - 1; i >= 0; i--)
		y[i] -= y[0];
	return n;
}

int optim_epi_values(const struct ctx *c, const struct design *d, const struct steer_rig *sr, double *y)
{
	const struct objective *ob = &c->o->obj;
	int n;

	if (ob->kind == OBJ_MINIMAX) { /* max |e| is half the range of {e, -e} */
		n = cost_sweep_errors(&d->cost, sr, &d->travel, ob->charac, y, EPI_MAX);
		for (int i = 0; i < n; i++)
			y[n + i] = -y[i];
		return n < 0 ? -1 : 2 * n;
	}
	return range_values(d, sr, ob->metric, y); /* the range of the changes from the first */
}

/* Add two variables over [-span, span], span from values y of d. */
static int add_pair(struct ctx *c, const double *y, int n)
{
	double big = 0;
	for (int i = 0; i < n; i++)
		big = fmax(big, fabs(y[i]));
	for (int k = 0; k < 2; k++) {
		c->lo[c->n] = -(5 * big + 1);
		c->hi[c->n] = 5 * big + 1;
		c->n++;
	}
	return c->n - 2;
}

/* The range metric a constraint bounds from above, or -1. */
static int range_bounded(const struct constraint *k)
{
	const struct operand *o = k->less ? &k->lhs : &k->rhs;
	return o->kind == OPD_METRIC && metric_is_range(o->metric) ? o->metric : -1;
}

/* Widen pair v (and v + 1) to hold the n values y as add_pair would. */
static void widen_pair(struct ctx *c, int v, const double *y, int n)
{
	double big = 0;
	for (int i = 0; i < n; i++)
		big = fmax(big, fabs(y[i]));
	for (int k = v; k < v + 2; k++) {
		c->lo[k] = fmin(c->lo[k], -(5 * big + 1));
		c->hi[k] = fmax(c->hi[k], 5 * big + 1);
	}
}

void optim_epi_widen(struct ctx *c, const struct design *d)
{
	struct steer_rig sr;
	double y[2 * EPI_MAX];
	int n;

	if ((!c->epi && !c->nrc) || steer_setup(&sr, &d->g, &d->veh, &d->steer, NULL) != SOLVE_OK)
		return;
	if (c->epi && (n = optim_epi_values(c, d, &sr, y)) > 0)
		widen_pair(c, c->nx, y, n);
	for (int k = 0; k < c->nrc; k++)
		if ((n = range_values(d, &sr, c->rc[k].metric, y)) > 0)
			widen_pair(c, c->rc[k].var, y, n);
}

void optim_range_setup(struct ctx *c, const struct design *d, const struct steer_rig *sr)
{
	for (int i = 0; i < c->nhalf && c->nrc < RANGE_CONS_MAX; i++) {
		struct range_con *rc = &c->rc[c->nrc];
		double y[EPI_MAX];
		if ((rc->metric = range_bounded(&c->half[i])) < 0 ||
		    (rc->n = range_values(d, sr, rc->metric, y)) <= 0)
			continue;
		rc->con = i;
		rc->var = add_pair(c, y, rc->n);
		rc->base = c->ncons;
		c->ncons += 2 * rc->n;
		c->nrc++;
	}
}

int optim_epi_setup(struct ctx *c, const struct design *d, const struct steer_rig *sr)
{
	const struct objective *ob = &c->o->obj;
	double y[2 * EPI_MAX];
	int n;

	if (!(ob->kind == OBJ_MINIMAX || (ob->kind == OBJ_METRIC && !ob->maximize && metric_is_range(ob->metric))))
		return 0;
	if ((n = optim_epi_values(c, d, sr, y)) < 0)
		return -1;
	c->epi = n;
	c->epi_k = ob->kind == OBJ_MINIMAX ? 0.5 : 1;
	c->epi_base = c->ncons;
	c->ncons += 2 * n;
	add_pair(c, y, n);
	return 0;
}

void optim_apply(struct ctx *c, const double *x)
{
	for (int i = 0; i < c->nx; i++)
		*v3_at(&c->d.g.pt[c->pt[i]], c->axis[i]) = c->lo[i] + x[i] * (c->hi[i] - c->lo[i]);
	if (c->have_dep)
		tie_dep_apply(&c->dep, &c->d.g);
}

/* A variable's scaled value. */
static double scaled(const struct ctx *c, int i, double v)
{
	return (v - c->lo[i]) / (c->hi[i] - c->lo[i]);
}

/* An epigraph's lo and hi (variables v, v + 1): the values' own extremes. */
static void pair_of(const struct ctx *c, int v, const double *y, int n, double *x)
{
	double lo = 0, hi = 0;
	for (int i = 0; i < n; i++) {
		lo = fmin(lo, y[i]);
		hi = fmax(hi, y[i]);
	}
	x[v] = fmax(0, scaled(c, v, lo));
	x[v + 1] = fmin(1, scaled(c, v + 1, hi));
}

void optim_scaled_of(const struct ctx *c, const struct design *d, double *x)
{
	struct steer_rig sr;
	double y[2 * EPI_MAX];
	int ok, n;

	for (int i = 0; i < c->nx; i++)
		x[i] = scaled(c, i, v3_get(d->g.pt[c->pt[i]], c->axis[i]));
	if (!c->epi && !c->nrc)
		return;
	ok = steer_setup(&sr, &d->g, &d->veh, &d->steer, NULL) == SOLVE_OK;
	if (c->epi)
		pair_of(c, c->nx, y, ok && (n = optim_epi_values(c, d, &sr, y)) > 0 ? n : 0, x);
	for (int k = 0; k < c->nrc; k++)
		pair_of(c, c->rc[k].var, y, ok && (n = range_values(d, &sr, c->rc[k].metric, y)) > 0 ? n : 0, x);
}

/* The epigraph's objective and constraints at x. */
static double epi_point(struct ctx *c, const struct steer_rig *sr, const double *x, double *cons)
{
	double y[2 * EPI_MAX];
	double lo = c->lo[c->nx] + x[c->nx] * (c->hi[c->nx] - c->lo[c->nx]);
	double hi = c->lo[c->nx + 1] + x[c->nx + 1] * (c->hi[c->nx + 1] - c->lo[c->nx + 1]);

	if (optim_epi_values(c, &c->d, sr, y) != c->epi)
		return NAN;
	for (int i = 0; i < c->epi; i++) {
		cons[2 * i] = y[i] - hi;
		cons[2 * i + 1] = lo - y[i];
	}
	return c->epi_k * (hi - lo);
}

double optim_objective(const struct ctx *c, const struct design *d, const struct steer_rig *sr,
                       struct cost_result *r)
{
	const struct objective *ob = &c->o->obj;
	double m[MT_COUNT], v;

	cost_eval_rig(&d->cost, sr, r);
	if (!r->ok)
		return NAN;
	switch (ob->kind) {
	case OBJ_METRIC:
		metric_eval_rig(d, sr, METRIC_BIT(ob->metric), m, NULL);
		v = m[ob->metric];
		break;
	case OBJ_MINIMAX: {
		double e[EPI_MAX];
		int n = cost_sweep_errors(&d->cost, sr, &d->travel, ob->charac, e, EPI_MAX);
		v = n > 0 ? 0 : NAN;
		for (int k = 0; k < n; k++)
			v = fmax(v, fabs(e[k]));
		break;
	}
	default:
		return r->total;
	}
	if (ob->maximize)
		v = -v;
	return isnan(v) ? NAN : v + r->penalty;
}

static int inside(const struct ctx *c, const double *x)
{
	for (int i = 0; i < c->n; i++)
		if (!(x[i] >= 0 && x[i] <= 1))
			return 0;
	return 1;
}

/* The tie-rod constraints of the elimination: the length can be kept (a
 * smooth margin), and the dependent coordinate inside its bounds. */
static void dep_cons(struct ctx *c, double *out)
{
	double v;
	tie_dep_apply(&c->dep, &c->d.g);
	out[0] = tie_dep_margin(&c->dep, &c->d.g);
	v = v3_get(c->d.g.pt[c->dep.pt], c->dep.axis);
	out[1] = c->dep_lo - v;
	out[2] = v - c->dep_hi;
}

/* A variable's value. */
static double unscaled(const struct ctx *c, const double *x, int i)
{
	return c->lo[i] + x[i] * (c->hi[i] - c->lo[i]);
}

/* A constraint's violation for NLopt: an undefined one is broken. */
static double defined(double v)
{
	return isnan(v) ? CONS_UNDEFINED : v;
}

/* The range constraints at x, in epigraph form: for "range < B", the
 * declared constraint's slot holds hi - lo - B (the range replaced by the
 * epigraph's bound on it), and lo <= y_i <= hi follow; the true
 * violation, of the range itself, goes to q->range_viol. */
static void range_cons(struct ctx *c, const struct steer_rig *sr, const double *statics, struct point *q)
{
	q->range_viol = -INFINITY;
	for (int k = 0; k < c->nrc; k++) {
		const struct range_con *rc = &c->rc[k];
		struct constraint e = c->half[rc->con];
		struct operand *o = e.less ? &e.lhs : &e.rhs;
		double y[EPI_MAX], lo = unscaled(c, q->x, rc->var), hi = unscaled(c, q->x, rc->var + 1);

		q->range_viol = fmax(q->range_viol, q->cons[rc->con]);
		if (range_values(&c->d, sr, rc->metric, y) != rc->n) {
			for (int i = 0; i < 2 * rc->n; i++)
				q->cons[rc->base + i] = CONS_UNDEFINED;
			continue;
		}
		for (int i = 0; i < rc->n; i++) {
			q->cons[rc->base + 2 * i] = y[i] - hi;
			q->cons[rc->base + 2 * i + 1] = lo - y[i];
		}
		*o = (struct operand){ .kind = OPD_NUMBER, .value = hi - lo };
		q->cons[rc->con] = defined(constraint_violation_rig(&c->d, sr, &e, statics));
	}
}

/* The feasibility phase's objective: the squared violations of every
 * constraint but the objective's own epigraph (which its two variables
 * always satisfy), the tie-rod equality's too. */
static double squared_violations(struct ctx *c, const struct point *q)
{
	double f = 0;
	for (int i = 0; i < c->ncons; i++)
		if (!c->epi || i < c->epi_base || i >= c->epi_base + 2 * c->epi)
			f += q->cons[i] > 0 ? q->cons[i] * q->cons[i] : 0;
	if (c->equality) {
		double e = optim_tie_error(c, q->x);
		f += e * e;
	}
	return f;
}

static void evaluate(struct ctx *c, struct point *q)
{
	struct steer_rig sr;
	struct cost_result r;
	int nc = c->nhalf;

	optim_apply(c, q->x);
	q->ok = 0;
	q->f = NAN;
	q->range_viol = c->nrc ? CONS_UNDEFINED : -INFINITY;
	for (int i = 0; i < c->ncons; i++)
		q->cons[i] = CONS_UNDEFINED;
	if (steer_setup(&sr, &c->d.g, &c->d.veh, &c->d.steer, NULL) != SOLVE_OK)
		return;
	if (q->res && !c->phase1) { /* the weighted cost, and its residuals */
		cost_eval_res(&c->d.cost, &sr, &r, q->res, c->work);
		q->f = r.ok ? r.total : NAN;
	} else {
		q->f = optim_objective(c, &c->d, &sr, &r);
	}
	c->evals++;
	if (c->epi && r.ok && !c->phase1)
		q->f = epi_point(c, &sr, q->x, &q->cons[c->epi_base]) + r.penalty;
	else if (c->epi) /* the feasibility phase leaves the objective's epigraph out */
		for (int i = 0; i < 2 * c->epi; i++)
			q->cons[c->epi_base + i] = 0;
	if (!r.ok || isnan(q->f))
		return;
	q->ok = r.failed == 0;
	if (!r.have_statics)
		cost_statics_rig(&sr, r.statics);
	for (int i = 0; i < nc; i++)
		q->cons[i] = defined(constraint_violation_rig(&c->d, &sr, &c->half[i], r.statics));
	if (c->have_dep)
		dep_cons(c, &q->cons[nc]);
	if (c->nrc)
		range_cons(c, &sr, r.statics, q);
	if (c->phase1)
		q->f = squared_violations(c, q) + r.penalty;
}

static void note_best(struct ctx *c, const struct point *q)
{
	double viol = optim_violation(c, q->x), sq = q->ok ? squared_violations(c, q) : 0;
	/* the least infeasible: the smallest largest violation, and of equal
	 * ones the smallest squared violations (one bound out of reach leaves
	 * the others to tell the points apart) */
	if (q->ok && inside(c, q->x) && (!c->have_least || viol < c->least_viol - 1e-9 * fabs(c->least_viol) ||
	                                 (viol <= c->least_viol + 1e-9 * fabs(c->least_viol) && sq < c->least_sq))) {
		c->least_viol = viol;
		c->least_sq = sq;
		optim_apply(c, q->x);
		c->least_d = c->d;
		c->have_least = 1;
	}
	if (q->ok && viol <= FEAS_TOL && inside(c, q->x) && !c->phase1 && (!c->have_best || q->f < c->best)) {
		c->best = q->f;
		optim_apply(c, q->x);
		c->best_d = c->d;
		c->have_best = 1;
		c->best_start = c->start;
	}
	optim_report(c, q->f, viol, 0);
	if (c->cb && c->cb->stop && c->cb->stop(c->cb->ctx))
		c->stopped = 1;
}

void optim_store(struct ctx *c)
{
	size_t each = (size_t)c->n + (size_t)c->ncons + c->nres;
	double *p = c->store = xcalloc((CACHE + 1) * each, sizeof *c->store);

	for (int i = 0; i <= CACHE; i++) {
		struct point *q = i < CACHE ? &c->cache[i] : &c->refused;
		q->x = p;
		q->cons = p + c->n;
		q->res = c->nres && i < CACHE ? p + c->n + c->ncons : NULL;
		p += each;
	}
}

const struct point *optim_point(struct ctx *c, const double *x)
{
	struct point *q;

	for (int i = 0; i < c->ncache; i++)
		if (memcmp(x, c->cache[i].x, (size_t)c->n * sizeof *x) == 0)
			return &c->cache[i];
	if (c->evals >= c->limit) {
		q = &c->refused;
		memcpy(q->x, x, (size_t)c->n * sizeof *x);
		q->ok = 0;
		q->f = NAN;
		q->range_viol = CONS_UNDEFINED;
		for (int i = 0; i < c->ncons; i++)
			q->cons[i] = CONS_UNDEFINED;
		c->spent = 1;
		return q;
	}
	q = &c->cache[c->next];
	c->next = (c->next + 1) % CACHE;
	if (c->ncache < CACHE)
		c->ncache++;
	memcpy(q->x, x, (size_t)c->n * sizeof *x);
	evaluate(c, q);
	note_best(c, q);
	return q;
}

/* A bound-flip restart gone back: its coordinate has been within RETREAT
 * of its range from the bound it was flipped from at RETREAT_ITERS
 * iterations in a row.  (A first step may overshoot back and then go on
 * into the other basin.) */
#define RETREAT 0.02
#define RETREAT_ITERS 3
int optim_retreating(struct ctx *c, const double *x, int iteration)
{
	if (c->watch < 0 || !iteration)
		return 0;
	if (fabs(x[c->watch] - c->watch_from) >= RETREAT) {
		c->watch_iters = 0;
		return 0;
	}
	if (++c->watch_iters < RETREAT_ITERS)
		return 0;
	c->retreats++;
	return 1;
}

double optim_tie_error(struct ctx *c, const double *x)
{
	optim_apply(c, x);
	return v3_dist(c->d.g.pt[PT_B], c->d.g.pt[PT_B0]) - c->tie0;
}

double optim_violation(struct ctx *c, const double *x)
{
	const struct point *q = optim_point(c, x);
	double v = 0;

	for (int i = 0; i < c->ncons; i++)
		v = fmax(v, q->cons[i]);
	v = fmax(v, q->range_viol);
	if (c->equality)
		v = fmax(v, fabs(optim_tie_error(c, x)));
	return v;
}

void optim_report(struct ctx *c, double f, double viol, int force)
{
	struct optim_progress p = { c->evals, f, c->have_best ? c->best : NAN, viol, c->start };
	double t = optim_now();
	if (c->cb && c->cb->progress && (force || t - c->last_report > 0.1)) {
		c->last_report = t;
		c->cb->progress(c->cb->ctx, &p);
	}
}
