/* cmd-topo-optim.c - optimize topologies: the design's problem run for
 * each topology from the equivalent start, and which reaches the lower
 * cost under the same constraints.
 *
 * The free points map between topologies by role (kind.h: .own, .chassis):
 * a topology's own point on the upright (C) frees the other's own point on
 * the upright (C); its own points on the body (the strut's top mount C0;
 * the wishbone's pivots F and G, or C0 without them) free the other's
 * body points in use.  Each mapped coordinate keeps its bounds as offsets
 * from its start; shared points keep theirs.  Constraints stay as
 * written.  The live design is not changed. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cmd-topo.h"
#include "engine.h"
#include "optim.h"

#define BIT(p) (1u << (p))

/* The own points of g that its solve uses on the body, or on the upright. */
static unsigned own_in_use(const struct geom *g, int body)
{
	const struct kind *k = kind_get(g->kind);
	unsigned m = k->own & (body ? k->chassis : ~k->chassis) & g->has;

	if ((m & BIT(PT_F)) && (m & BIT(PT_G)))
		m &= ~BIT(PT_C0); /* a wishbone with F and G does not use C0 */
	return m;
}

/* Widen the bounds of to's point j, axis a, to hold the offsets of from's
 * point i (its bounds less its start). */
static void map_axis(const struct design *from, int i, struct design *to, int j, int a, int *first)
{
	const struct problem *p = &from->prob;
	double at = v3_get(from->g.pt[i], a), there = v3_get(to->g.pt[j], a);
	double lo = there + (p->lo[i][a] - at), hi = there + (p->hi[i][a] - at);

	if (*first || lo < to->prob.lo[j][a])
		to->prob.lo[j][a] = lo;
	if (*first || hi > to->prob.hi[j][a])
		to->prob.hi[j][a] = hi;
	to->prob.free[j][a] = 1;
	*first = 0;
}

/* to (the same design as another topology, problem copied from `from`):
 * its own points' free coordinates from `from`'s by role. */
static void map_problem(const struct design *from, struct design *to)
{
	unsigned own = kind_get(from->g.kind)->own | kind_get(to->g.kind)->own;

	to->prob = from->prob;
	for (int i = 0; i < PT_COUNT; i++)
		if (own & BIT(i))
			memset(to->prob.free[i], 0, sizeof to->prob.free[i]);
	for (int body = 0; body < 2; body++) {
		unsigned src = own_in_use(&from->g, body), dst = own_in_use(&to->g, body);
		for (int a = 0; a < 3; a++)
			for (int j = 0; j < PT_COUNT; j++) {
				int first = 1;
				for (int i = 0; (dst & BIT(j)) && i < PT_COUNT; i++)
					if ((src & BIT(i)) && from->prob.free[i][a])
						map_axis(from, i, to, j, a, &first);
			}
	}
}

struct outcome {
	struct design start;
	struct optim_result r;
	const char *why;       /* the run could not be made */
	char whybuf[200];      /* why, when it is a line of its own */
};

static void report_run(struct session *s, const struct outcome *x)
{
	const struct design *d = &x->r.best;
	static const char ax[3] = { 'x', 'y', 'z' };

	session_out(s, "%s: ", kind_name(x->start.g.kind));
	if (x->why) {
		session_out(s, "not run: %s\n", x->why);
		return;
	}
	session_out(s, "cost %.6g -> %.6g (%s), %ld evaluations, %d free coordinates\n", x->r.cost0,
	            x->r.cost, x->r.feasible ? "feasible" : "NO feasible design found", x->r.evals,
	            x->r.nvar);
	for (int i = 0; i < PT_COUNT; i++)
		for (int a = 0; a < 3; a++)
			if (d->prob.free[i][a])
				session_out(s, "  %s.%c %12.4f -> %12.4f\n", geom_point_name(i), ax[a],
				            v3_get(x->start.g.pt[i], a), v3_get(d->g.pt[i], a));
}

/* The curves that decide: camber and toe over the travel sweep. */
static void curves(struct session *s, const struct outcome *x)
{
	struct design a = x->r.best;
	double v[2][2] = { { NAN, NAN }, { NAN, NAN } };
	static const int ids[2] = { CH_CAMBER, CH_TOE };
	struct rig r;

	if (x->why || solve_setup(&r, &a.g, &a.veh, NULL) != SOLVE_OK)
		return;
	for (double t = a.travel.from; t <= a.travel.to + 1e-9; t += a.travel.step) {
		struct pose p;
		struct charac c;
		if (charac_solve(&r, t, 0, charac_mask_ids(ids, 2), NULL, &p, &c) != SOLVE_OK)
			continue;
		for (int k = 0; k < 2; k++) {
			double y = c.v[ids[k]];
			v[k][0] = isnan(v[k][0]) || y < v[k][0] ? y : v[k][0];
			v[k][1] = isnan(v[k][1]) || y > v[k][1] ? y : v[k][1];
		}
	}
	session_out(s, "  %-10s camber %.4f .. %.4f deg, toe %.4f .. %.4f deg over travel %g..%g mm\n",
	            kind_name(a.g.kind), v[0][0], v[0][1], v[1][0], v[1][1], a.travel.from, a.travel.to);
}

int optimize_topologies(struct session *s, const struct optim_opts *o, const struct optim_cb *cb)
{
	static struct outcome x[GEOM_NKINDS];
	int best = -1, fits[GEOM_NKINDS];

	for (int k = 0; k < GEOM_NKINDS; k++) {
		enum topo_done done;
		x[k].why = NULL;
		if (!(fits[k] = kind_fits((enum geom_kind)k, s->d.g.kind)))
			continue;
		if (k == (int)s->d.g.kind) {
			x[k].start = s->d;
		} else if ((x[k].why = topo_other_why(s, (enum geom_kind)k, &x[k].start, &done)) != NULL) {
			snprintf(x[k].whybuf, sizeof x[k].whybuf, "%s", x[k].why);
			x[k].why = x[k].whybuf;
			x[k].start.g.kind = (enum geom_kind)k;
			continue;
		} else {
			map_problem(&s->d, &x[k].start);
		}
		if (optim_run(&x[k].start, o, cb, &x[k].r, &x[k].why) < 0)
			continue;
		if (x[k].r.feasible && (best < 0 || x[k].r.cost < x[best].r.cost))
			best = k;
	}
	if (s->sink.progress)
		s->sink.progress(s->sink.ctx, NULL);
	for (int k = 0; k < GEOM_NKINDS; k++)
		if (fits[k])
			report_run(s, &x[k]);
	for (int k = 0; k < GEOM_NKINDS; k++)
		if (fits[k])
			curves(s, &x[k]);
	if (best < 0)
		session_out(s, "no topology reached a feasible design\n");
	else
		session_out(s, "lower cost: %s (%.6g); the design is not changed\n",
		            kind_name((enum geom_kind)best), x[best].r.cost);
	return 0;
}
