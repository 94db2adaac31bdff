/* sweep.c - travel, rack and grid sweeps into a table of characteristics. */
#include "sweep.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "xalloc.h"

size_t sweep_count(const struct range *r)
{
	double n;

	if (!isfinite(r->from) || !isfinite(r->to) || !isfinite(r->step) || !(r->step > 0))
		return 0;
	n = floor(fabs(r->to - r->from) / r->step + 1e-9) + 1;
	if (n > SWEEP_MAX_ROWS)
		return 0;
	return (size_t)n;
}

double sweep_at(const struct range *r, size_t i)
{
	double dir = r->to >= r->from ? 1.0 : -1.0;
	return r->from + dir * r->step * (double)i;
}

void table_init(struct table *t)
{
	memset(t, 0, sizeof *t);
}

void table_free(struct table *t)
{
	free(t->row);
	table_init(t);
}

static void table_reserve(struct table *t, size_t n)
{
	if (n > t->cap) {
		t->row = xrealloc(t->row, n * sizeof *t->row);
		t->cap = n;
	}
	t->n = 0;
}

size_t table_failures(const struct table *t)
{
	size_t k = 0;
	for (size_t i = 0; i < t->n; i++)
		k += t->row[i].status != SOLVE_OK;
	return k;
}

static void add_pose(const struct rig *r, double travel, double rack,
                     struct solve_warm *w, struct table *t)
{
	struct pose p;
	solve_pose(r, travel, rack, w, &p);
	charac_compute(r, &p, t->mask, &t->row[t->n++]);
}

static void run_travel(const struct rig *r, const struct range *tr, double rack,
                       struct solve_warm *w, struct table *t)
{
	size_t n = sweep_count(tr);
	for (size_t i = 0; i < n; i++)
		add_pose(r, sweep_at(tr, i), rack, w, t);
}

/* The block of t whose rack is -q (within rounding of the range), or -1. */
static long opposite_block(const struct sweep_spec *s, size_t nr, double q)
{
	double dir, k;

	if (s->kind == SWEEP_TRAVEL)
		return -1;
	dir = s->rack.to >= s->rack.from ? 1.0 : -1.0;
	k = floor((-q - s->rack.from) / (dir * s->rack.step) + 0.5);
	if (!(k >= 0 && k < (double)nr))
		return -1;
	return fabs(sweep_at(&s->rack, (size_t)k) + q) <= 1e-9 * (1 + fabs(q)) ? (long)k : -1;
}

/* Roll centres of block j of t (rack q, not 0) from block o at rack -q. */
static void pair_block(const struct rig *r, struct table *t, size_t j, size_t o)
{
	size_t nt = t->ntravel;

	for (size_t i = 0; i < nt; i++) {
		struct charac *c = &t->row[j * nt + i];
		if (c->status == SOLVE_OK)
			charac_pair(r, c, NULL, &t->row[o * nt + i]);
	}
}

/* The opposite block of block j, or -1 (also for rack 0, which
 * charac_compute pairs itself). */
static long block_opposite(const struct sweep_spec *s, const struct table *t, size_t j)
{
	double q = t->row[j * t->ntravel].v[CH_RACK];
	return q == 0 ? -1 : opposite_block(s, t->nrack, q);
}

/* Block j is solved: pair it with its opposite block if that is solved,
 * and that block with it if j is its opposite, while both are still in
 * the cache (a grid's table is larger).  Every block is paired once, with
 * its own opposite block, in pair_solved or pair_rest; none when the
 * roll centre was not asked for. */
static void pair_solved(const struct rig *r, const struct sweep_spec *s, struct table *t,
                        size_t j)
{
	long o = (t->mask & CM(CG_PAIR)) ? block_opposite(s, t, j) : -1;

	if (o < 0 || (size_t)o > j)
		return;
	pair_block(r, t, j, (size_t)o);
	if ((size_t)o < j && block_opposite(s, t, (size_t)o) == (long)j)
		pair_block(r, t, (size_t)o, j);
}

/* The rows at rack not 0 that pair_solved did not pair: with their
 * opposite block solved later that was not paired back, or without one
 * in the sweep, from a pose solved at the opposite rack. */
static void pair_rest(const struct rig *r, const struct sweep_spec *s, struct table *t)
{
	size_t nt = t->ntravel;

	if (!(t->mask & CM(CG_PAIR)))
		return;
	for (size_t j = 0; j < t->nrack; j++) {
		double q = t->row[j * nt].v[CH_RACK];
		long o = block_opposite(s, t, j);
		struct solve_warm w = { 0 };
		if (q == 0 || (o >= 0 && ((size_t)o <= j || block_opposite(s, t, (size_t)o) == (long)j)))
			continue;
		if (o >= 0) {
			pair_block(r, t, j, (size_t)o);
			continue;
		}
		for (size_t i = 0; i < nt; i++) {
			struct charac *c = &t->row[j * nt + i], extra;
			struct pose p;
			if (c->status != SOLVE_OK)
				continue;
			solve_pose(r, c->v[CH_TRAVEL], -q, &w, &p);
			charac_compute(r, &p, CM(CG_VELOCITY), &extra);
			charac_pair(r, c, NULL, &extra);
		}
	}
}

int sweep_run(const struct rig *r, const struct sweep_spec *s, charac_mask want, struct table *t,
              const char **why)
{
	size_t nt = s->kind == SWEEP_RACK ? 1 : sweep_count(&s->travel);
	size_t nr = s->kind == SWEEP_TRAVEL ? 1 : sweep_count(&s->rack);
	struct solve_warm w = { 0 };

	if (nt == 0 || nr == 0 || nt * nr > SWEEP_MAX_ROWS) {
		*why = "the sweep range is not valid (FROM TO STEP, finite, STEP > 0, at most 1000000 poses)";
		return -1;
	}
	table_reserve(t, nt * nr);
	t->mask = charac_mask_close(want | r->charac_also);
	t->ntravel = nt;
	t->nrack = nr;
	if (s->kind == SWEEP_TRAVEL) {
		run_travel(r, &s->travel, s->rack.from, &w, t);
	} else if (s->kind == SWEEP_RACK) {
		for (size_t j = 0; j < nr; j++) {
			add_pose(r, s->travel.from, sweep_at(&s->rack, j), &w, t);
			pair_solved(r, s, t, j);
		}
	} else {
		for (size_t j = 0; j < nr; j++) {
			double rack = sweep_at(&s->rack, j);
			struct solve_warm row = w; /* first point warm from the last row's */
			add_pose(r, sweep_at(&s->travel, 0), rack, &row, t);
			w = row;
			for (size_t i = 1; i < nt; i++)
				add_pose(r, sweep_at(&s->travel, i), rack, &row, t);
			pair_solved(r, s, t, j);
		}
	}
	pair_rest(r, s, t);
	return 0;
}
