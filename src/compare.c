/* compare.c - the side-by-side comparison of two designs. */
#include "compare.h"

#include <math.h>
#include <string.h>

#include "evaluate.h"
#include "report.h"
#include "steer.h"
#include "strbuf.h"
#include "sweep.h"


/* What is compared: statics at design, then min and max over each sweep. */
static const int statics_ids[] = {
	CH_CAMBER, CH_TOE, CH_CASTER, CH_KPI, CH_SCRUB, CH_TRAIL, CH_STRUT, CH_STRUT_RATIO,
};
static const int travel_ids[] = {
	CH_CAMBER, CH_TOE, CH_TRACK, CH_CASTER, CH_KPI, CH_SCRUB, CH_TRAIL, CH_WHEELBASE,
	CH_STRUT_RATIO,
};
static const int rack_ids[] = {
	CH_STEER, CH_CAMBER, CH_CASTER, CH_KPI, CH_SCRUB, CH_TRAIL,
};
#define N(a) (sizeof a / sizeof a[0])

enum { LOCK_RACK, LOCK_INNER, LOCK_OUTER, LOCK_ERROR, LOCK_ACK, LOCK_N };
static const struct { const char *label, *unit; int dec; } lock_rows[LOCK_N] = {
	[LOCK_RACK] = { "rack", "mm", 3 }, [LOCK_INNER] = { "inner", "deg", 4 },
	[LOCK_OUTER] = { "outer", "deg", 4 }, [LOCK_ERROR] = { "error", "deg", 4 },
	[LOCK_ACK] = { "ackermann", "%", 2 },
};

/* The numbers of one design, NaN where not defined or not solved. */
struct side {
	double statics[N(statics_ids)];
	double tmin[N(travel_ids)], tmax[N(travel_ids)];
	double rmin[N(rack_ids)], rmax[N(rack_ids)];
	size_t tfail, rfail;
	double tie_rod;
	double lock[LOCK_N];
	double cost[3];     /* total, travel part, steering part */
	size_t cost_failed; /* grid poses the cost could not solve */
};

static void minmax(const struct table *t, const int *ids, size_t n, double *lo, double *hi,
                   size_t *fail)
{
	for (size_t j = 0; j < n; j++)
		lo[j] = hi[j] = NAN;
	*fail = table_failures(t);
	for (size_t i = 0; i < t->n; i++)
		for (size_t j = 0; j < n; j++) {
			double v = t->row[i].v[ids[j]];
			if (t->row[i].status != SOLVE_OK || isnan(v))
				continue;
			if (isnan(lo[j]) || v < lo[j]) lo[j] = v;
			if (isnan(hi[j]) || v > hi[j]) hi[j] = v;
		}
}

static void left_lock(const struct design *d, double *v)
{
	struct steer_rig sr;
	struct steer_pose p;
	double rack;

	for (int i = 0; i < LOCK_N; i++)
		v[i] = NAN;
	if (steer_setup(&sr, &d->g, &d->veh, &d->steer, NULL) != SOLVE_OK ||
	    steer_full_lock(&sr, 1, &rack) != NULL ||
	    steer_solve(&sr, 0, rack, NULL, &p) != SOLVE_OK)
		return;
	v[LOCK_RACK] = rack;
	v[LOCK_INNER] = p.d_in;
	v[LOCK_OUTER] = p.d_out;
	v[LOCK_ERROR] = p.error;
	v[LOCK_ACK] = p.ack_angle;
}

/* The cost of d under ref's weights and grid. */
static void cost_under(const struct design *d, const struct design *ref, struct side *out)
{
	struct design w = *d;
	struct cost_result c;

	w.cost = ref->cost;
	cost_eval(&w, &c);
	out->cost[0] = c.ok ? c.total : NAN;
	out->cost[1] = c.ok ? c.travel_part : NAN;
	out->cost[2] = c.ok ? c.steer_part : NAN;
	out->cost_failed = c.ok ? c.failed : 0;
}

/* Sweep design d over the ranges of ref (rack 0, then travel 0). */
static int measure(const struct design *d, const struct design *ref, struct side *out,
                   const char **why)
{
	struct rig r;
	struct pose p;
	struct charac c;
	struct table t;
	struct sweep_spec tr = { SWEEP_TRAVEL, ref->travel, { 0, 0, 1 } };
	struct sweep_spec rk = { SWEEP_RACK, { 0, 0, 1 }, ref->rack };
	int rc = -1;

	if (solve_setup(&r, &d->g, &d->veh, why) != SOLVE_OK)
		return -1;
	solve_pose(&r, 0, 0, NULL, &p);
	charac_compute(&r, &p, &c);
	for (size_t j = 0; j < N(statics_ids); j++)
		out->statics[j] = c.v[statics_ids[j]];
	out->tie_rod = sqrt(r.l_tie2);
	table_init(&t);
	if (sweep_run(&r, &tr, &t, why) == 0) {
		minmax(&t, travel_ids, N(travel_ids), out->tmin, out->tmax, &out->tfail);
		if (sweep_run(&r, &rk, &t, why) == 0) {
			minmax(&t, rack_ids, N(rack_ids), out->rmin, out->rmax, &out->rfail);
			rc = 0;
		}
	}
	table_free(&t);
	left_lock(d, out->lock);
	cost_under(d, ref, out);
	return rc;
}

/* One line: label, unit, both values and their difference. */
static void row(struct strbuf *b, const char *label, const char *unit, double va, double vb,
                int dec)
{
	sb_printf(b, "  %-18s %-4s", label, unit);
	report_num(b, va, 13, dec);
	report_num(b, vb, 13, dec);
	report_num(b, vb - va, 13, dec);
	sb_add(b, "\n");
}

static int dec_of(int id)
{
	const char *u = charac_info(id)->unit;
	return strcmp(u, "deg") == 0 || !*u ? 4 : 3;
}

static void ranges(struct strbuf *b, const int *ids, size_t n, const double *amin,
                   const double *amax, const double *bmin, const double *bmax)
{
	char label[40];
	for (size_t j = 0; j < n; j++) {
		const struct charac_info *in = charac_info(ids[j]);
		if (isnan(amin[j]) && isnan(bmin[j]))
			continue;
		snprintf(label, sizeof label, "%s min", in->name);
		row(b, label, in->unit, amin[j], bmin[j], dec_of(ids[j]));
		snprintf(label, sizeof label, "%s max", in->name);
		row(b, label, in->unit, amax[j], bmax[j], dec_of(ids[j]));
	}
}

static void print_sides(struct strbuf *b, const struct design *a, const struct side *x,
                        const struct side *y)
{
	sb_add(b, "statics at design\n");
	for (size_t j = 0; j < N(statics_ids); j++) {
		const struct charac_info *in = charac_info(statics_ids[j]);
		if (!isnan(x->statics[j]) || !isnan(y->statics[j]))
			row(b, in->name, in->unit, x->statics[j], y->statics[j], dec_of(statics_ids[j]));
	}
	row(b, "tie-rod", "mm", x->tie_rod, y->tie_rod, 3);
	sb_printf(b, "over wheel travel %g to %g step %g mm, rack 0\n", a->travel.from,
	          a->travel.to, a->travel.step);
	ranges(b, travel_ids, N(travel_ids), x->tmin, x->tmax, y->tmin, y->tmax);
	row(b, "unsolved poses", "", (double)x->tfail, (double)y->tfail, 0);
	sb_printf(b, "over rack travel %g to %g step %g mm, travel 0\n", a->rack.from,
	          a->rack.to, a->rack.step);
	ranges(b, rack_ids, N(rack_ids), x->rmin, x->rmax, y->rmin, y->rmax);
	row(b, "unsolved poses", "", (double)x->rfail, (double)y->rfail, 0);
	sb_add(b, "at full left lock (each design's own turn-radius; Ackermann % by angle)\n");
	for (int i = 0; i < LOCK_N; i++)
		row(b, lock_rows[i].label, lock_rows[i].unit, x->lock[i], y->lock[i], lock_rows[i].dec);
	sb_add(b, "cost, both under the first design's weights (help cost)\n");
	row(b, "cost", "", x->cost[0], y->cost[0], 6);
	row(b, "travel part", "", x->cost[1], y->cost[1], 6);
	row(b, "steering part", "", x->cost[2], y->cost[2], 6);
	row(b, "unsolved poses", "", (double)x->cost_failed, (double)y->cost_failed, 0);
}

int compare_report(struct session *s, const struct design *a, const char *la,
                   const struct design *b, const char *lb)
{
	struct side x, y;
	struct strbuf out;
	const char *why = NULL;

	if (measure(a, a, &x, &why) != 0)
		return session_err(s, "%s cannot be solved: %s", la, why ? why : "bad design");
	if (measure(b, a, &y, &why) != 0)
		return session_err(s, "%s cannot be solved: %s", lb, why ? why : "bad design");
	sb_init(&out);
	sb_printf(&out, "compare %s with %s\n", la, lb);
	sb_printf(&out, "%-25s %13.13s %13.13s %13s\n", "quantity", la, lb, "difference");
	print_sides(&out, a, &x, &y);
	session_out(s, "%s", sb_str(&out));
	sb_free(&out);
	return 0;
}
