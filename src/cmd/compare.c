/* compare.c - the side-by-side comparison of two designs. */
#include "compare.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "engine.h"
#include "report.h"
#include "strbuf.h"


/* What is compared: the characteristics with CF_CMP_DESIGN at design,
 * the min and max of those with CF_CMP_TRAVEL / CF_CMP_RACK over each
 * sweep (the table's flags, charac.h), and the left-lock turn. */
static const struct {
	const char *label, *unit;
	int dec;
	size_t off; /* of the value in struct steer_pose */
} lock_rows[] = {
	{ "rack", "mm", 3, offsetof(struct steer_pose, rack) },
	{ "inner", "deg", 4, offsetof(struct steer_pose, d_in) },
	{ "outer", "deg", 4, offsetof(struct steer_pose, d_out) },
	{ "error", "deg", 4, offsetof(struct steer_pose, error) },
	{ "ackermann", "%", 2, offsetof(struct steer_pose, ack_angle) },
};
#define LOCK_N (sizeof lock_rows / sizeof lock_rows[0])

/* The numbers of one design, by characteristic id, NaN where not
 * defined, not solved or not compared. */
struct side {
	double statics[CH_COUNT];
	double tmin[CH_COUNT], tmax[CH_COUNT];
	double rmin[CH_COUNT], rmax[CH_COUNT];
	size_t tfail, rfail;
	double tie_rod;
	double lock[LOCK_N];
	double cost[3];     /* total, travel part, steering part */
	size_t cost_failed; /* grid poses the cost could not solve */
};

/* Min and max over table t of the characteristics with flag. */
static void minmax(const struct table *t, unsigned flag, double *lo, double *hi, size_t *fail)
{
	int ids[CH_COUNT];
	int n = charac_list(flag, ids);

	for (int j = 0; j < CH_COUNT; j++)
		lo[j] = hi[j] = NAN;
	*fail = table_failures(t);
	for (size_t i = 0; i < t->n; i++)
		for (int j = 0; j < n; j++) {
			int id = ids[j];
			double v = t->row[i].v[id];
			if (t->row[i].status != SOLVE_OK || isnan(v))
				continue;
			if (isnan(lo[id]) || v < lo[id]) lo[id] = v;
			if (isnan(hi[id]) || v > hi[id]) hi[id] = v;
		}
}

static void left_lock(const struct design *d, double *v)
{
	struct steer_rig sr;
	struct steer_pose p;
	double rack;

	for (size_t i = 0; i < LOCK_N; i++)
		v[i] = NAN;
	if (steer_setup(&sr, &d->g, &d->veh, &d->steer, NULL) != SOLVE_OK ||
	    steer_full_lock(&sr, 1, &rack) != NULL ||
	    steer_solve(&sr, 0, rack, CM(CG_WHEEL), NULL, &p) != SOLVE_OK)
		return;
	for (size_t i = 0; i < LOCK_N; i++)
		memcpy(&v[i], (const char *)&p + lock_rows[i].off, sizeof v[i]);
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
	charac_compute(&r, &p, charac_mask_flag(CF_CMP_DESIGN), &c);
	for (int j = 0; j < CH_COUNT; j++)
		out->statics[j] = charac_info(j)->flags & CF_CMP_DESIGN ? c.v[j] : NAN;
	out->tie_rod = r.l_tie;
	table_init(&t);
	if (sweep_run(&r, &tr, charac_mask_flag(CF_CMP_TRAVEL), &t, why) == 0) {
		minmax(&t, CF_CMP_TRAVEL, out->tmin, out->tmax, &out->tfail);
		if (sweep_run(&r, &rk, charac_mask_flag(CF_CMP_RACK), &t, why) == 0) {
			minmax(&t, CF_CMP_RACK, out->rmin, out->rmax, &out->rfail);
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

/* The min and max rows of the characteristics with flag. */
static void ranges(struct strbuf *b, unsigned flag, const double *amin, const double *amax,
                   const double *bmin, const double *bmax)
{
	char label[40];
	int ids[CH_COUNT];
	int n = charac_list(flag, ids);

	for (int j = 0; j < n; j++) {
		const struct charac_info *in = charac_info(ids[j]);
		int id = ids[j];
		if (isnan(amin[id]) && isnan(bmin[id]))
			continue;
		snprintf(label, sizeof label, "%s min", in->name);
		row(b, label, in->unit, amin[id], bmin[id], dec_of(id));
		snprintf(label, sizeof label, "%s max", in->name);
		row(b, label, in->unit, amax[id], bmax[id], dec_of(id));
	}
}

static void print_sides(struct strbuf *b, const struct design *a, const struct side *x,
                        const struct side *y)
{
	int ids[CH_COUNT];
	int n = charac_list(CF_CMP_DESIGN, ids);

	sb_add(b, "statics at design\n");
	for (int j = 0; j < n; j++) {
		const struct charac_info *in = charac_info(ids[j]);
		int id = ids[j];
		if (!isnan(x->statics[id]) || !isnan(y->statics[id]))
			row(b, in->name, in->unit, x->statics[id], y->statics[id], dec_of(id));
	}
	row(b, "tie-rod", "mm", x->tie_rod, y->tie_rod, 3);
	sb_printf(b, "over wheel travel %g to %g step %g mm, rack 0\n", a->travel.from,
	          a->travel.to, a->travel.step);
	ranges(b, CF_CMP_TRAVEL, x->tmin, x->tmax, y->tmin, y->tmax);
	row(b, "unsolved poses", "", (double)x->tfail, (double)y->tfail, 0);
	sb_printf(b, "over rack travel %g to %g step %g mm, travel 0\n", a->rack.from,
	          a->rack.to, a->rack.step);
	ranges(b, CF_CMP_RACK, x->rmin, x->rmax, y->rmin, y->rmax);
	row(b, "unsolved poses", "", (double)x->rfail, (double)y->rfail, 0);
	sb_add(b, "at full left lock (each design's own turn-radius; Ackermann % by angle)\n");
	for (size_t i = 0; i < LOCK_N; i++)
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
