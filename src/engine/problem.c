/* problem.c - the empty problem, and keep-tie-rod by elimination. */
#include "problem.h"

#include <math.h>
#include <string.h>

void problem_init(struct problem *p)
{
	memset(p, 0, sizeof *p);
}

int constraint_halves(const struct constraint *c, struct constraint h[2])
{
	h[0] = *c;
	h[0].range = 0;
	memset(&h[0].hi, 0, sizeof h[0].hi);
	if (!c->range)
		return 1;
	h[1] = h[0];
	h[1].lhs = c->rhs;
	h[1].rhs = c->hi;
	return 2;
}

static int same_operand(const struct operand *x, const struct operand *y)
{
	if (x->kind != y->kind)
		return 0;
	switch (x->kind) {
	case OPD_COORD: return x->pt == y->pt && x->axis == y->axis;
	case OPD_STATIC: return x->id == y->id;
	case OPD_METRIC: return x->metric == y->metric;
	default: return 0;
	}
}

/* A half "X < number" or "number < X" (either way round): 1 with X in
 * *x, and *lo, *hi the interval it allows (one of them infinite). */
static int bound_of(const struct constraint *h, const struct operand **x, double *lo, double *hi)
{
	int x_left = h->rhs.kind == OPD_NUMBER && h->lhs.kind != OPD_NUMBER;

	if (!x_left && !(h->lhs.kind == OPD_NUMBER && h->rhs.kind != OPD_NUMBER))
		return 0;
	*x = x_left ? &h->lhs : &h->rhs;
	*lo = -INFINITY;
	*hi = INFINITY;
	if (x_left == h->less) /* X < c, or c > X */
		*hi = x_left ? h->rhs.value : h->lhs.value;
	else
		*lo = x_left ? h->rhs.value : h->lhs.value;
	return 1;
}

/* The halves of every constraint, with the constraint each comes from. */
static int all_halves(const struct problem *p, struct constraint *h, int *from)
{
	int n = 0;

	for (int i = 0; i < p->ncons; i++) {
		int k = constraint_halves(&p->cons[i], h + n);
		for (int j = 0; j < k; j++)
			from[n++] = i;
	}
	return n;
}

/* A free coordinate's bounds against the interval lo..hi a half allows.
 * (Not a fixed one: optimize topologies builds the points of another
 * kind, and keep-tie-rod solves a coordinate.) */
static int out_of_reach(const struct problem *p, const struct geom *g, const struct operand *x, double lo,
                        double hi, struct contradiction *c)
{
	double blo = p->lo[x->pt][x->axis], bhi = p->hi[x->pt][x->axis];

	if (!p->free[x->pt][x->axis] || !geom_has(g, x->pt) || !(lo > bhi || hi < blo))
		return 0;
	c->b = -1;
	c->lo = blo;
	c->hi = bhi;
	return 1;
}

int problem_contradiction(const struct problem *p, const struct geom *g, struct contradiction *c)
{
	struct constraint h[2 * CONSTRAINT_MAX];
	int from[2 * CONSTRAINT_MAX], n = all_halves(p, h, from);

	for (int i = 0; i < n; i++) { /* each other first */
		const struct operand *x, *y;
		double lo, hi, lo2, hi2;
		if (!bound_of(&h[i], &x, &lo, &hi))
			continue;
		c->a = from[i];
		for (int j = i + 1; j < n; j++)
			if (bound_of(&h[j], &y, &lo2, &hi2) && same_operand(x, y) && (lo > hi2 || lo2 > hi)) {
				c->b = from[j];
				return 1;
			}
	}
	for (int i = 0; i < n; i++) {
		const struct operand *x;
		double lo, hi;
		c->a = from[i];
		if (bound_of(&h[i], &x, &lo, &hi) && x->kind == OPD_COORD && out_of_reach(p, g, x, lo, hi, c))
			return 1;
	}
	return 0;
}

int problem_fit(struct problem *p, const struct geom *g, struct problem_widened *w)
{
	int n = 0;

	for (int i = 0; i < PT_COUNT; i++)
		for (int a = 0; a < 3; a++) {
			double v = v3_get(g->pt[i], a);
			if (!p->free[i][a])
				continue;
			if (!geom_has(g, i)) {
				p->free[i][a] = 0;
				continue;
			}
			if (v >= p->lo[i][a] && v <= p->hi[i][a])
				continue;
			p->lo[i][a] = fmin(p->lo[i][a], v);
			p->hi[i][a] = fmax(p->hi[i][a], v);
			w[n++] = (struct problem_widened){ i, a, p->lo[i][a], p->hi[i][a], v };
		}
	return n;
}

int tie_dep_choose(const struct problem *p, const struct geom *g, double len, struct tie_dep *t)
{
	vec3 d = v3_sub(g->pt[PT_B0], g->pt[PT_B]);
	int a = 0;

	if (!p->keep_tie_rod || !(len > 0))
		return -1;
	for (int k = 1; k < 3; k++)
		if (fabs(v3_get(d, k)) > fabs(v3_get(d, a)))
			a = k;
	t->axis = a;
	t->len = len;
	if (p->free[PT_B0][a]) {
		t->pt = PT_B0;
		t->sign = v3_get(d, a) >= 0 ? 1 : -1;
	} else if (p->free[PT_B][a]) {
		t->pt = PT_B;
		t->sign = v3_get(d, a) >= 0 ? -1 : 1;
	} else
		return -1;
	return 0;
}

/* The squared distance of the rod's ends across the dependent axis. */
static double across(const struct tie_dep *t, const struct geom *g, int *other)
{
	vec3 d;
	double off = 0;

	*other = t->pt == PT_B0 ? PT_B : PT_B0;
	d = v3_sub(g->pt[t->pt], g->pt[*other]);
	for (int k = 0; k < 3; k++)
		if (k != t->axis)
			off += v3_get(d, k) * v3_get(d, k);
	return off;
}

double tie_dep_apply(const struct tie_dep *t, struct geom *g)
{
	int other;
	double off = across(t, g, &other), rad;

	rad = t->len * t->len - off;
	*v3_at(&g->pt[t->pt], t->axis) = v3_get(g->pt[other], t->axis) + (rad > 0 ? t->sign * sqrt(rad) : 0);
	return rad >= 0 ? 0 : sqrt(off) - t->len;
}

double tie_dep_margin(const struct tie_dep *t, const struct geom *g)
{
	int other;
	return (across(t, g, &other) - t->len * t->len) / (2 * t->len);
}
