/* cost.c - the weighted cost of a design over the travel x rack grid.
 *
 * Errors: toe, camber, caster and KPI are taken relative to the same rack
 * travel at zero wheel travel (steering itself is not an error: what counts
 * is how wheel travel changes them at each steering position); track is
 * taken relative to design, so track change by steering counts too, as the
 * thesis wants (Figures 35, 44).  Each grid cell is weighted by the
 * interval of the weight grid its centre falls in; cells integrate by the
 * trapezoid rule.
 *
 * Units: the cost is evaluated in SI units, radians and metres, for the
 * errors and for the integration variables, as the thesis's model
 * evidently was: only then are its weights balanced (toe 10, track 5; a
 * steering weight of 90 "equal to the weight of toe changes near the
 * working point", 10 x 9).  In millimetres and degrees track would
 * outweigh toe a thousandfold.
 *
 * Forms: "squares" (the default) sums W w e^2 per characteristic, so the
 * steering weight compares with W w as the thesis says, and errors of
 * different characteristics cannot cancel.  "literal" is eq. 5-2 as
 * printed: (sum of sqrt(W) w e)^2, which is W (sum w e)^2 when the grids
 * agree; there a toe error can cancel a camber error.  No I/O. */
#include "cost.h"

#include <string.h>
#include <strings.h>

#include "sweep.h"


/* to SI: degrees to radians, millimetres to metres */
#define RAD_PER_DEG (M_PI / 180.0)
/* The cost's characteristics (their names are the characteristic
 * table's, whose CF_COST flag marks the same set) and their SI factors. */
static const struct { int charac; double si; } cc[CC_COUNT] = {
	[CC_TOE] = { CH_TOE, RAD_PER_DEG },
	[CC_CAMBER] = { CH_CAMBER, RAD_PER_DEG },
	[CC_TRACK] = { CH_TRACK, 1e-3 },
	[CC_CASTER] = { CH_CASTER, RAD_PER_DEG },
	[CC_KPI] = { CH_KPI, RAD_PER_DEG },
	[CC_RC] = { CH_RC_HEIGHT, 1e-3 },
};
/* The statics: the design pose's characteristics (named by the
 * characteristic table), then the two that are not characteristics. */
#define ST_CHARACS 4
static const int st_charac[ST_CHARACS] = {
	[ST_CASTER] = CH_CASTER, [ST_KPI] = CH_KPI, [ST_SCRUB] = CH_SCRUB, [ST_TRAIL] = CH_TRAIL,
};
static const char *const st_own[ST_COUNT - ST_CHARACS] = {
	[ST_TIE_ROD - ST_CHARACS] = "tie-rod", [ST_LOCK_RACK - ST_CHARACS] = "lock-rack",
};

const char *cost_char_name(int c) { return c >= 0 && c < CC_COUNT ? charac_info(cc[c].charac)->name : "?"; }

const char *static_name(enum static_id id)
{
	if (id < ST_CHARACS)
		return charac_info(st_charac[id])->name;
	return id < ST_COUNT ? st_own[id - ST_CHARACS] : "?";
}

int cost_char_find(const char *name)
{
	for (int i = 0; i < CC_COUNT; i++)
		if (strcasecmp(name, charac_info(cc[i].charac)->name) == 0)
			return i;
	return -1;
}

int static_find(const char *name)
{
	for (int i = 0; i < ST_COUNT; i++)
		if (strcasecmp(name, static_name((enum static_id)i)) == 0)
			return i;
	return -1;
}

void cost_spec_init(struct cost_spec *c)
{
	static const double table3[3][3] = { { 1.5, 4.5, 2.5 }, { 3, 9, 5 }, { 1, 3, 1.5 } };
	static const double w2[CC_COUNT] = { 10, 1, 5, 0, 0, 0 };

	memset(c, 0, sizeof *c);
	for (int k = 0; k < CC_COUNT; k++) {
		c->w[k] = w2[k];
		memcpy(c->grid[k], table3, sizeof table3);
	}
	c->w_steer = 90;
	c->bounds[0] = -80;
	c->bounds[1] = -40;
	c->bounds[2] = 40;
	c->bounds[3] = 80;
	c->split = 1.0 / 3.0;
	c->step = 10;
	c->nodes = 13;
	c->form = FORM_SQUARES;
}

charac_mask cost_mask(const struct cost_spec *c)
{
	charac_mask m = CM(CG_WHEEL); /* the steering error's angles */
	for (int k = 0; k < CC_COUNT; k++)
		if (c->w[k] != 0)
			m |= charac_mask_of(cc[k].charac);
	return m;
}

double desired_at(const struct desired *w, double t)
{
	switch (w->kind) {
	case DESIRED_ZERO: return 0;
	case DESIRED_GAIN: return w->gain * t;
	case DESIRED_TABLE: break;
	}
	if (w->n == 0)
		return 0;
	if (t <= w->t[0])
		return w->v[0];
	for (int i = 1; i < w->n; i++)
		if (t <= w->t[i])
			return w->v[i - 1] + (w->v[i] - w->v[i - 1]) * (t - w->t[i - 1]) / (w->t[i] - w->t[i - 1]);
	return w->v[w->n - 1];
}

#define GRID_MAX COST_GRID_MAX

/* The grid of one evaluation.  On an axle without a rack it is one row
 * at rack 0 (nr = 1), taken as the one row of cells, of width 1. */
struct grid {
	size_t nt, nr;
	double t[GRID_MAX], r[GRID_MAX];
	double width[GRID_MAX]; /* each row of cells' share of the steering measure */
	double lock;   /* rack travel of full left lock, mm; NaN without a rack */
	double sigma;  /* +1: the modelled wheel is inner for positive steer */
	double umax[2]; /* largest inner (0) and outer (1) steer at zero travel */
	double u[GRID_MAX]; /* signed inner-ness of each rack node */
	charac_mask want;   /* what the poses compute (cost_mask) */
};

static int travel_interval(const struct cost_spec *c, double t)
{
	return t >= c->bounds[2] ? 0 : t >= c->bounds[1] ? 1 : 2; /* bump first */
}

static int steer_interval(const struct cost_spec *c, const struct grid *g, double u)
{
	if (u >= 0)
		return u >= c->split * g->umax[0] && g->umax[0] > 0 ? 0 : 1;
	return -u >= c->split * g->umax[1] && g->umax[1] > 0 ? 2 : 1;
}

/* The grid's travel and rack node counts under spec c; -1 if not valid. */
static int grid_size(const struct cost_spec *c, size_t *nt, size_t *nr)
{
	struct range tr = { c->bounds[0], c->bounds[3], c->step };
	*nt = sweep_count(&tr);
	*nr = (size_t)c->nodes;
	return *nt < 2 || *nt > GRID_MAX || *nr < 3 || *nr > GRID_MAX ? -1 : 0;
}

/* Travel nodes over the interval bounds; rack nodes evenly from right to
 * left full lock (eq. 4-19 or 4-21 from the turning radius), found for
 * this geometry.  The steering measure is s = rack / lock rack, in
 * [-1, 1], so a change of steering ratio neither helps nor hurts. */
static const char *make_grid(const struct cost_spec *c, const struct steer_rig *sr, struct grid *g)
{
	struct range tr = { c->bounds[0], c->bounds[3], c->step };
	const char *why;

	if (grid_size(c, &g->nt, &g->nr) < 0)
		return "the cost grid is not valid (cost-bounds, cost-step, cost-nodes)";
	for (size_t i = 0; i < g->nt; i++)
		g->t[i] = sweep_at(&tr, i);
	if (!sr->axle.wheel[sr->axle.mod].steers) {
		g->nr = 1;
		g->r[0] = 0;
		g->width[0] = 1;
		g->lock = NAN;
		return NULL;
	}
	if ((why = steer_full_lock(sr, 1, &g->lock)) != NULL)
		return why;
	for (size_t j = 0; j < g->nr; j++)
		g->r[j] = g->lock * (-1.0 + 2.0 * (double)j / (double)(g->nr - 1));
	for (size_t j = 0; j + 1 < g->nr; j++)
		g->width[j] = fabs(g->r[j + 1] - g->r[j]) / fabs(g->lock);
	return NULL;
}

/* Reference values and steering errors at zero travel, per rack node. */
struct refs { double v[GRID_MAX][CC_COUNT]; double err[GRID_MAX]; int ok[GRID_MAX]; };

/* The groups of the statics' characteristics. */
static charac_mask statics_mask(void)
{
	return charac_mask_ids(st_charac, ST_CHARACS);
}

static void zero_travel(const struct steer_rig *sr, int mod, struct grid *g, struct refs *rf,
                        struct cost_result *out)
{
	struct solve_warm w[2] = { { 0 }, { 0 } };
	charac_mask want = g->want;

	g->umax[0] = g->umax[1] = 0;
	for (size_t j = 0; j < g->nr; j++) {
		struct steer_pose p;
		rf->ok[j] = steer_solve(sr, 0, g->r[j], g->r[j] == 0 ? want | statics_mask() : want, w, &p) == SOLVE_OK;
		out->poses++;
		if (!rf->ok[j]) {
			out->failed++;
			continue;
		}
		for (int k = 0; k < CC_COUNT; k++)
			rf->v[j][k] = p.wheel[mod].v[cc[k].charac];
		if (g->r[j] == 0) { /* the design pose */
			for (int i = 0; i < ST_CHARACS; i++)
				out->statics[i] = p.wheel[mod].v[st_charac[i]];
			out->have_statics = 1;
		}
		rf->err[j] = p.inner < 0 ? 0 : p.error;
		g->u[j] = g->sigma * p.wheel[mod].v[CH_STEER];
		if (g->u[j] > g->umax[0]) g->umax[0] = g->u[j];
		if (-g->u[j] > g->umax[1]) g->umax[1] = -g->u[j];
	}
}

/* Per-characteristic errors of one grid node; 0 if it failed. */
static int node_errors(const struct cost_spec *c, const struct rig *r, const struct grid *g,
                       const struct refs *rf, double t, double rack, size_t j, struct solve_warm *w,
                       double e[CC_COUNT])
{
	struct pose p;
	struct charac ch;

	if (!rf->ok[j])
		return 0;
	if (c->w[CC_RC] != 0) { /* the roll centre needs the other wheel too */
		if (charac_solve(r, t, rack, g->want, w, &p, &ch) != SOLVE_OK || !isfinite(ch.v[CH_RC_HEIGHT]))
			return 0;
	} else {
		if (solve_pose(r, t, rack, w, &p) != SOLVE_OK)
			return 0;
		charac_compute(r, &p, g->want, &ch);
	}
	for (int k = 0; k < CC_COUNT; k++) {
		double ref = k == CC_TRACK ? 0 : rf->v[j][k], v = ch.v[cc[k].charac];
		/* a characteristic without weight is not computed, and one not
		 * defined at the reference nor here the kind has not (a swing
		 * arm's caster and KPI): either weighs nothing */
		e[k] = c->w[k] == 0 || (isnan(v) && isnan(ref)) ? 0
		       : (v - ref - desired_at(&c->want[k], t)) * cc[k].si;
	}
	return 1;
}

/* Integrand pieces of one node for one cell's weights: per characteristic
 * (squares form) or the literal combined square. */
static void node_terms(const struct cost_spec *c, int ti, int si, const double e[CC_COUNT],
                       double terms[CC_COUNT + 1])
{
	double sum = 0;
	for (int k = 0; k < CC_COUNT; k++) {
		double W = c->grid[k][ti][si];
		terms[k] = W * c->w[k] * e[k] * e[k];
		sum += sqrt(W) * c->w[k] * e[k];
	}
	terms[CC_COUNT] = sum * sum;
}

/* The rows of cells of g, and the rack nodes at the edges of row j. */
static size_t cell_rows(const struct grid *g) { return g->nr > 1 ? g->nr - 1 : 1; }
static size_t edge(const struct grid *g, size_t j, int upper) { return g->nr > 1 ? j + (size_t)upper : 0; }

static void add_cell(const struct cost_spec *c, const struct grid *g, size_t i, size_t j,
                     double e[4][CC_COUNT], struct cost_result *out)
{
	double area = 1e-3 * (g->t[i + 1] - g->t[i]) * g->width[j];
	int ti = travel_interval(c, 0.5 * (g->t[i] + g->t[i + 1]));
	int si = steer_interval(c, g, 0.5 * (g->u[edge(g, j, 0)] + g->u[edge(g, j, 1)]));
	double acc[CC_COUNT + 1] = { 0 }, cell;

	for (int q = 0; q < 4; q++) {
		double terms[CC_COUNT + 1];
		node_terms(c, ti, si, e[q], terms);
		for (int k = 0; k <= CC_COUNT; k++)
			acc[k] += 0.25 * area * terms[k];
	}
	cell = 0;
	for (int k = 0; k < CC_COUNT; k++) {
		out->by_char[k] += acc[k];
		cell += acc[k];
	}
	if (c->form == FORM_LITERAL)
		cell = acc[CC_COUNT];
	out->by_cell[ti][si] += cell;
	out->travel_part += cell;
}

/* Node errors for every travel at rack node j (row[i][k]); bad[i] marks failures. */
static void solve_row(const struct cost_spec *c, const struct rig *r, const struct grid *g,
                      const struct refs *rf, size_t j, double row[][CC_COUNT], int *bad,
                      struct solve_warm *first, struct cost_result *out)
{
	struct solve_warm w = *first; /* the row starts where the last one did */
	for (size_t i = 0; i < g->nt; i++) {
		bad[i] = !node_errors(c, r, g, rf, g->t[i], g->r[j], j, &w, row[i]);
		if (i == 0)
			*first = w;
		out->poses++;
		out->failed += (size_t)bad[i];
	}
}

/* The residuals of grid g: per node and characteristic, and per rack node. */
static size_t residual_count(const struct grid *g)
{
	return g->nt * g->nr * CC_COUNT + g->nr;
}

/* The errors of row j into errs (travel node i at (j nt + i) CC_COUNT; 0 where it failed). */
static void keep_row(const struct grid *g, size_t j, double row[][CC_COUNT], const int *bad, double *errs)
{
	if (!errs)
		return;
	errs += j * g->nt * CC_COUNT;
	for (size_t i = 0; i < g->nt; i++)
		for (size_t k = 0; k < CC_COUNT; k++)
			errs[i * CC_COUNT + k] = bad[i] ? 0 : row[i][k];
}

/* The cost's wheel-travel part; the node errors into errs too, if given. */
static void travel_cost(const struct cost_spec *c, const struct rig *r, const struct grid *g,
                        const struct refs *rf, double *errs, struct cost_result *out)
{
	double rows[2][GRID_MAX][CC_COUNT];
	int bad[2][GRID_MAX];
	size_t nr = cell_rows(g);
	struct solve_warm first = { 0 };

	solve_row(c, r, g, rf, 0, rows[0], bad[0], &first, out);
	keep_row(g, 0, rows[0], bad[0], errs);
	if (g->nr == 1) { /* no rack: the one row is both edges of its cells */
		memcpy(rows[1], rows[0], g->nt * sizeof rows[0][0]);
		memcpy(bad[1], bad[0], g->nt * sizeof bad[0][0]);
	}
	for (size_t j = 0; j < nr; j++) {
		int a = (int)(j & 1), b = 1 - a;
		if (g->nr > 1) {
			solve_row(c, r, g, rf, j + 1, rows[b], bad[b], &first, out);
			keep_row(g, j + 1, rows[b], bad[b], errs);
		}
		for (size_t i = 0; i + 1 < g->nt; i++) {
			double e[4][CC_COUNT];
			if (bad[a][i] || bad[a][i + 1] || bad[b][i] || bad[b][i + 1])
				continue;
			memcpy(e[0], rows[a][i], sizeof e[0]);
			memcpy(e[1], rows[a][i + 1], sizeof e[0]);
			memcpy(e[2], rows[b][i], sizeof e[0]);
			memcpy(e[3], rows[b][i + 1], sizeof e[0]);
			add_cell(c, g, i, j, e, out);
		}
	}
}

static void steer_cost(const struct cost_spec *c, const struct grid *g, const struct refs *rf,
                       struct cost_result *out)
{
	double J = 0;
	for (size_t j = 0; j + 1 < g->nr; j++)
		if (rf->ok[j] && rf->ok[j + 1])
			J += 0.5 * g->width[j] * (rf->err[j] * rf->err[j] + rf->err[j + 1] * rf->err[j + 1]);
	out->steer_part = c->w_steer * J * RAD_PER_DEG * RAD_PER_DEG;
}

/* The residuals' weights, squared: each node's share of the cells around
 * it (a quarter of each valid cell's area, times its weights), and each
 * rack node's share of the steering integral. */
static void residual_weights(const struct cost_spec *c, const struct grid *g, const struct refs *rf,
                             double *res)
{
	size_t nt = g->nt;
	for (size_t j = 0; j < cell_rows(g); j++)
		for (size_t i = 0; i + 1 < nt; i++) {
			double area = 1e-3 * (g->t[i + 1] - g->t[i]) * g->width[j];
			int ti = travel_interval(c, 0.5 * (g->t[i] + g->t[i + 1]));
			int si = steer_interval(c, g, 0.5 * (g->u[edge(g, j, 0)] + g->u[edge(g, j, 1)]));
			for (size_t q = 0; q < 4; q++) {
				size_t node = edge(g, j, q >= 2) * nt + i + q % 2;
				for (size_t k = 0; k < CC_COUNT; k++)
					res[node * CC_COUNT + k] += 0.25 * area * c->grid[k][ti][si] * c->w[k];
			}
		}
	res += nt * g->nr * CC_COUNT;
	for (size_t j = 0; j + 1 < g->nr; j++) {
		double h = 0.5 * g->width[j] * c->w_steer * RAD_PER_DEG * RAD_PER_DEG;
		if (rf->ok[j] && rf->ok[j + 1]) {
			res[j] += h;
			res[j + 1] += h;
		}
	}
}

/* The residuals: each weight's root times its error (of the spec's
 * count, cost_residual_count; a grid without a rack fills fewer and
 * leaves the rest 0). */
static void residuals(const struct cost_spec *c, const struct grid *g, const struct refs *rf,
                      const double *errs, double *res)
{
	size_t n = g->nt * g->nr * CC_COUNT;

	memset(res, 0, cost_residual_count(c) * sizeof *res);
	residual_weights(c, g, rf, res);
	for (size_t i = 0; i < n; i++)
		res[i] = sqrt(fmax(0, res[i])) * errs[i];
	for (size_t j = 0; j < g->nr; j++)
		res[n + j] = sqrt(fmax(0, res[n + j])) * rf->err[j];
}

/* The tie rod's (or toe link's) length; NaN for a kind without one. */
static double tie_rod(const struct geom *g)
{
	return geom_has(g, PT_B) && geom_has(g, PT_B0) ? v3_dist(g->pt[PT_B], g->pt[PT_B0]) : NAN;
}

size_t cost_residual_count(const struct cost_spec *c)
{
	struct grid g;
	if (c->form != FORM_SQUARES || grid_size(c, &g.nt, &g.nr) < 0)
		return 0;
	return residual_count(&g);
}

void cost_eval_rig(const struct cost_spec *c, const struct steer_rig *sr, struct cost_result *out)
{
	cost_eval_res(c, sr, out, NULL, NULL);
}

void cost_eval_res(const struct cost_spec *c, const struct steer_rig *sr, struct cost_result *out, double *res,
                   double *work)
{
	struct refs rf = { { { 0 } }, { 0 }, { 0 } };
	struct grid g;
	int mod = sr->axle.mod;
	const struct geom *dg = &sr->axle.wheel[mod].g;

	memset(out, 0, sizeof *out);
	if ((out->why = make_grid(c, sr, &g)) != NULL)
		return;
	out->lock = g.lock;
	g.want = cost_mask(c);
	out->statics[ST_TIE_ROD] = tie_rod(dg);
	out->statics[ST_LOCK_RACK] = fabs(g.lock);
	g.sigma = mod == WHEEL_LEFT ? 1 : -1;
	zero_travel(sr, mod, &g, &rf, out);
	travel_cost(c, &sr->axle.wheel[mod], &g, &rf, res ? work : NULL, out);
	steer_cost(c, &g, &rf, out);
	if (res)
		residuals(c, &g, &rf, work, res);
	out->penalty = COST_FAIL_PENALTY * (double)out->failed;
	out->total = out->travel_part + out->steer_part + out->penalty;
	out->ok = 1;
}

void cost_statics_rig(const struct steer_rig *sr, double out[ST_COUNT])
{
	const struct rig *r = &sr->axle.wheel[sr->axle.mod];
	struct pose p;
	struct charac c;
	double q;

	for (int i = 0; i < ST_CHARACS; i++)
		out[i] = NAN;
	if (solve_pose(r, 0, 0, NULL, &p) == SOLVE_OK) {
		charac_compute(r, &p, statics_mask(), &c);
		for (int i = 0; i < ST_CHARACS; i++)
			out[i] = c.v[st_charac[i]];
	}
	out[ST_TIE_ROD] = tie_rod(&r->g);
	out[ST_LOCK_RACK] = r->steers && steer_full_lock(sr, 1, &q) == NULL ? fabs(q) : NAN;
}

int cost_sweep_errors(const struct cost_spec *c, const struct steer_rig *sr,
                      const struct range *travel, int k, double *e, int max)
{
	const struct rig *r = &sr->axle.wheel[sr->axle.mod];
	size_t n = sweep_count(travel);
	struct solve_warm w = { 0 };
	struct pose p;
	struct charac ch;
	charac_mask want;
	double ref;

	if (k < 0 || k >= CC_COUNT || n == 0 || n > (size_t)max || solve_pose(r, 0, 0, NULL, &p) != SOLVE_OK)
		return -1;
	want = charac_mask_of(cc[k].charac);
	charac_compute(r, &p, want, &ch);
	ref = k == CC_TRACK ? 0 : ch.v[cc[k].charac];
	for (size_t i = 0; i < n; i++) {
		double t = sweep_at(travel, i);
		if (solve_pose(r, t, 0, &w, &p) != SOLVE_OK)
			return -1;
		charac_compute(r, &p, want, &ch);
		e[i] = ch.v[cc[k].charac] - ref - desired_at(&c->want[k], t);
	}
	return (int)n;
}
