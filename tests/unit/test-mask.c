/* test-mask.c - a pose computes what its consumer asks for, and asking
 * for less changes no value.
 *
 * The characteristic groups (charac.h): every group needs only groups
 * above it in the table, every characteristic is in a group, and a mask
 * closes over what its groups need.  Then, on every preset and on each
 * kind's design with its accessories, every consumer is run twice at the
 * same poses: as it runs (asking for its groups) and on rigs whose
 * charac_also makes every pose compute every group, the full
 * computation.  Their values must be identical, bit for bit: one pose
 * for every subset of the groups (and NaN for every characteristic not
 * asked for, so that nothing not asked for can be printed as a number),
 * sweeps of travel, rack and the grid, both wheels with steering and
 * body roll, the cost and its residuals, every metric, the range
 * metrics' values, a tolerance study's samples and the sensitivities.
 * The design studies build their rigs themselves, so their samples are
 * recomputed here on full rigs from the same perturbed designs. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine.h"
#include "preset-load.h"
#include "tap.h"

/* The same double, bit for bit (NaN equal to NaN). */
static int same(double a, double b)
{
	return memcmp(&a, &b, sizeof a) == 0 || (isnan(a) && isnan(b));
}

static int same_n(const double *a, const double *b, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!same(a[i], b[i]))
			return 0;
	return 1;
}

/* c was asked for want: its groups' values are the full pose's, the
 * others NaN.  Returns the number of values that break this. */
static int check_charac(const struct charac *c, const struct charac *full, charac_mask want)
{
	int bad = c->status != full->status || c->mask != charac_mask_close(want);
	for (int id = 0; id < CH_COUNT; id++)
		bad += charac_has(c, id) ? !same(c->v[id], full->v[id]) : !isnan(c->v[id]);
	return bad;
}

/* ---- the table of groups ---- */

static void group_table(void)
{
	int bad = 0, in[CG_COUNT] = { 0 };

	for (int g = 0; g < CG_COUNT; g++) {
		const struct charac_group_info *gi = charac_group(g);
		bad += !gi || !gi->name || (gi->needs & ~(CM(g) - 1)) != 0 || (g > 0) != (gi->compute != NULL);
		for (int h = 0; h < g; h++)
			bad += strcmp(gi->name, charac_group(h)->name) == 0;
	}
	tap_ok(bad == 0 && !charac_group(CG_COUNT) && !charac_group(-1),
	       "the %d groups: named once, each needing only groups above it, each computed but pose's",
	       CG_COUNT);
	bad = 0;
	for (int id = 0; id < CH_COUNT; id++) {
		int g = (int)charac_info(id)->group;
		bad += g < 0 || g >= CG_COUNT;
		if (g >= 0 && g < CG_COUNT)
			in[g]++;
	}
	for (int g = 0; g < CG_COUNT; g++)
		bad += in[g] == 0;
	tap_ok(bad == 0, "every characteristic is in a group, and every group holds one");
	bad = 0;
	for (charac_mask m = 0; m <= CM_ALL; m++) {
		charac_mask c = charac_mask_close(m);
		bad += (c & m) != m || !(c & CM(CG_POSE)) || charac_mask_close(c) != c;
		for (int g = 0; g < CG_COUNT; g++)
			bad += (c & CM(g)) && (c & charac_group(g)->needs) != charac_group(g)->needs;
	}
	tap_ok(bad == 0 && charac_mask_close(0) == CM(CG_POSE) && charac_mask_close(CM_ALL) == CM_ALL,
	       "a mask closes over what its groups need");
	tap_ok(charac_mask_of(CH_RC_HEIGHT) == (CM(CG_POSE) | CM(CG_PAIR) | CM(CG_VELOCITY)) &&
	       charac_mask_of(CH_CAMBER) == (CM(CG_POSE) | CM(CG_WHEEL)) &&
	       charac_mask_of(-1) == CM(CG_POSE) && charac_mask_flag(0) == CM_ALL,
	       "the groups of a characteristic, of none, and of every one");
}

/* ---- the designs ---- */

#define NDESIGNS 16
static struct design designs[NDESIGNS];
static const char *names[NDESIGNS];
static int ndesigns;

/* Every preset, and each kind's design with an anti-roll bar and a
 * spring (the accessories no preset has), and with caster and the roll
 * centre in the cost. */
static void load_designs(void)
{
	size_t np;
	const struct preset *p = preset_table(&np);
	static const struct { const char *preset, *extra; } acc[] = {
		{ "peugeot405", "point L 503 610 205; point L0 503 600 325; point K 283 560 325;"
		                " point S 530 640 210; point S0 540 560 700; weight rc_height 2; weight caster 1" },
		{ "suv", "point F -200 -360 160; point G 200 -360 160; point L -50 -300 -180;"
		         " point L0 -50 -300 -100; point K -50 -500 -100; point S 0 -300 -150;"
		         " point S0 0 -320 300; weight rc_height 1; weight kpi 3; set cost-form literal" },
	};

	for (size_t i = 0; i < np && ndesigns < NDESIGNS - 2; i++)
		if (preset_load(p[i].name, &designs[ndesigns]) == 0)
			names[ndesigns++] = p[i].name;
	for (size_t i = 0; i < sizeof acc / sizeof acc[0]; i++) {
		struct session s;
		session_init(&s);
		s.sink.out = s.sink.err = preset_quiet;
		if (script_run_text(&s, preset_find(acc[i].preset)->text, acc[i].preset) == 0 &&
		    script_run_text(&s, acc[i].extra, "accessories") == 0) {
			designs[ndesigns] = s.d;
			names[ndesigns++] = i ? "suv with accessories" : "peugeot405 with accessories";
		} else {
			tap_ok(0, "%s with accessories loads", acc[i].preset);
		}
		session_free(&s);
	}
}

/* Both rigs of d: as the consumers ask (0), and computing every group. */
static int setup(const struct design *d, struct steer_rig sr[2])
{
	for (int k = 0; k < 2; k++) {
		if (steer_setup(&sr[k], &d->g, &d->veh, &d->steer, NULL) != SOLVE_OK)
			return -1;
		if (k)
			sr[k].axle.wheel[0].charac_also = sr[k].axle.wheel[1].charac_also = CM_ALL;
	}
	return 0;
}

/* ---- poses and sweeps ---- */

static void poses(const char *name, const struct steer_rig sr[2])
{
	static const double at[][2] = { { 0, 0 }, { 35, 0 }, { -60, 0 }, { 20, 30 }, { -40, -25 }, { 70, 55 } };
	const struct rig *r = &sr[0].axle.wheel[sr[0].axle.mod], *rf = &sr[1].axle.wheel[sr[1].axle.mod];
	int bad = 0, n = 0;

	for (size_t i = 0; i < sizeof at / sizeof at[0]; i++)
		for (charac_mask m = 0; m <= CM_ALL; m++) {
			struct pose p, q;
			struct charac c, f;
			charac_solve(r, at[i][0], at[i][1], m, NULL, &p, &c);
			charac_solve(rf, at[i][0], at[i][1], 0, NULL, &q, &f);
			bad += check_charac(&c, &f, m);
			n++;
		}
	tap_ok(bad == 0, "%s: %d poses, each for every subset of the groups, agree with the full ones",
	       name, n);
}

static void sweeps(const char *name, const struct steer_rig sr[2])
{
	static const struct sweep_spec specs[] = {
		{ SWEEP_TRAVEL, { -80, 80, 5 }, { 0, 0, 1 } },
		{ SWEEP_TRAVEL, { -80, 80, 5 }, { 22, 0, 1 } },
		{ SWEEP_RACK, { 10, 0, 1 }, { -50, 50, 5 } },
		{ SWEEP_GRID, { -80, 80, 20 }, { -60, 60, 10 } },
		{ SWEEP_GRID, { -60, 60, 30 }, { -45, 20, 5 } }, /* blocks without their opposite */
	};
	static const charac_mask masks[] = {
		CM(CG_WHEEL), CM(CG_WHEEL) | CM(CG_AXIS), CM(CG_VELOCITY), CM(CG_PAIR), CM(CG_ACCESSORY),
		CM(CG_AXIS) | CM(CG_PAIR),
	};
	const struct rig *r = &sr[0].axle.wheel[sr[0].axle.mod], *rf = &sr[1].axle.wheel[sr[1].axle.mod];
	struct table t, full;
	const char *why;
	int bad = 0, n = 0;

	table_init(&t);
	table_init(&full);
	for (size_t i = 0; i < sizeof specs / sizeof specs[0]; i++) {
		sweep_run(rf, &specs[i], 0, &full, &why);
		for (size_t k = 0; k < sizeof masks / sizeof masks[0]; k++) {
			sweep_run(r, &specs[i], masks[k], &t, &why);
			bad += t.n != full.n || t.mask != charac_mask_close(masks[k]);
			for (size_t j = 0; j < t.n && t.n == full.n; j++)
				bad += check_charac(&t.row[j], &full.row[j], masks[k]);
			n++;
		}
	}
	table_free(&t);
	table_free(&full);
	tap_ok(bad == 0, "%s: %d sweeps (travel, rack, grids) agree with the full ones", name, n);
}

/* Both wheels: steering and body roll, the fields each group gives. */
static void axle(const char *name, const struct steer_rig sr[2])
{
	static const charac_mask masks[] = { 0, CM(CG_AXIS), CM(CG_PAIR), CM(CG_ACCESSORY) };
	int bad = 0;

	for (size_t k = 0; k < sizeof masks / sizeof masks[0]; k++)
		for (double q = -40; q <= 40; q += 20) {
			struct steer_pose a, b;
			struct roll_pose x, y;
			charac_mask m = charac_mask_close(masks[k] | CM(CG_WHEEL));
			steer_solve(&sr[0], 15, q, masks[k], NULL, &a);
			steer_solve(&sr[1], 15, q, 0, NULL, &b);
			bad += !same(a.error, b.error) || !same(a.d_in, b.d_in) || !same(a.d_out, b.d_out) ||
			       !same(a.ack_angle, b.ack_angle) || !same(a.ratio, b.ratio) || a.inner != b.inner;
			for (int w = 0; w < 2; w++)
				bad += check_charac(&a.wheel[w], &b.wheel[w], m);
			roll_solve(&sr[0], 3.5, q, masks[k], NULL, &x);
			roll_solve(&sr[1], 3.5, q, 0, NULL, &y);
			bad += !same_n(x.camber, y.camber, 2) || !same(x.track, y.track);
			bad += (m & CM(CG_PAIR)) ? !same(x.rc_height, y.rc_height) : !isnan(x.rc_height);
			bad += (m & CM(CG_ACCESSORY)) ? !same(x.arb.ratio, y.arb.ratio) || !same(x.arb.twist_eq, y.arb.twist_eq)
			                              : !isnan(x.arb.ratio);
			for (int w = 0; w < 2; w++)
				bad += check_charac(&x.wheel[w], &y.wheel[w], m);
		}
	tap_ok(bad == 0, "%s: both wheels, steered and rolled, agree with the full computation", name);
}

/* ---- the consumers ---- */

static int same_cost(const struct cost_result *a, const struct cost_result *b)
{
	return same(a->total, b->total) && same(a->travel_part, b->travel_part) &&
	       same(a->steer_part, b->steer_part) && same_n(a->by_char, b->by_char, CC_COUNT) &&
	       same_n(&a->by_cell[0][0], &b->by_cell[0][0], 9) && a->poses == b->poses &&
	       a->failed == b->failed && same(a->lock, b->lock) && same_n(a->statics, b->statics, ST_COUNT) &&
	       a->have_statics == b->have_statics && a->ok == b->ok;
}

static void cost(const char *name, const struct design *d, const struct steer_rig sr[2])
{
	struct cost_result a, b;
	size_t n = cost_residual_count(&d->cost);
	double *res = xcalloc(2 * n + 1, sizeof *res), *work = xcalloc(n + 1, sizeof *work);
	double sa[ST_COUNT], sb[ST_COUNT], ea[64], eb[64];
	int bad = 0;

	cost_eval_res(&d->cost, &sr[0], &a, n ? res : NULL, work);
	cost_eval_res(&d->cost, &sr[1], &b, n ? res + n : NULL, work);
	bad += !same_cost(&a, &b) || !same_n(res, res + n, n);
	cost_statics_rig(&sr[0], sa);
	cost_statics_rig(&sr[1], sb);
	bad += !same_n(sa, sb, ST_COUNT);
	for (int k = 0; k < CC_COUNT; k++) {
		int na = cost_sweep_errors(&d->cost, &sr[0], &d->travel, k, ea, 64);
		int nb = cost_sweep_errors(&d->cost, &sr[1], &d->travel, k, eb, 64);
		bad += na != nb || (na > 0 && !same_n(ea, eb, (size_t)na));
	}
	tap_ok(bad == 0 && a.ok, "%s: the cost (%.6g), its %zu residuals, statics and sweep errors agree",
	       name, a.total, n);
	free(res);
	free(work);
}

static void metrics(const char *name, const struct design *d, const struct steer_rig sr[2])
{
	double a[MT_COUNT], b[MT_COUNT], ya[64], yb[64];
	metric_set all = (1ul << MT_COUNT) - 1;
	int bad = 0;

	for (int k = 0; k < MT_COUNT; k++) {
		int na, nb;
		metric_eval_rig(d, &sr[0], METRIC_BIT(k), a, NULL);
		metric_eval_rig(d, &sr[1], METRIC_BIT(k), b, NULL);
		bad += !same(a[k], b[k]);
		na = metric_range_values(d, &sr[0], k, ya, 64);
		nb = metric_range_values(d, &sr[1], k, yb, 64);
		bad += na != nb || (na > 0 && !same_n(ya, yb, (size_t)na));
	}
	metric_eval_rig(d, &sr[0], all, a, NULL);
	metric_eval_rig(d, &sr[1], all, b, NULL);
	bad += !same_n(a, b, MT_COUNT);
	tap_ok(bad == 0, "%s: every metric, alone and all at once, and the range values agree", name);
}

/* The metrics of design w over a full rig. */
static void full_metrics(const struct design *w, metric_set want, double m[MT_COUNT])
{
	struct steer_rig sr[2];

	for (int k = 0; k < MT_COUNT; k++)
		m[k] = NAN;
	if (setup(w, sr) == 0)
		metric_eval_rig(w, &sr[1], want, m, NULL);
	else
		metric_eval(w, want, m, NULL);
}

static double *coord(struct design *d, struct coord c)
{
	return v3_at(&d->g.pt[c.pt], c.axis);
}

static void studies(const char *name, const struct design *d)
{
	struct tol_spec sp = { .n = 12, .dist = TOL_NORMAL, .seed = 7, .want = METRIC_ALL };
	struct tol_result r;
	struct coord c[STUDY_MAX_COORDS];
	static double sens[STUDY_MAX_COORDS * MT_COUNT];
	double base[MT_COUNT], m[MT_COUNT];
	const char *why;
	size_t nc = study_all_coords(d, c);
	int bad = 0;

	metric_eval(d, METRIC_ACCESSORY, m, NULL); /* those the design defines */
	for (int k = 0; k < MT_COUNT; k++)
		if ((METRIC_ACCESSORY & METRIC_BIT(k)) && isfinite(m[k]))
			sp.want |= METRIC_BIT(k);
	sp.nc = nc;
	memcpy(sp.c, c, nc * sizeof c[0]);
	for (size_t j = 0; j < nc; j++)
		sp.tol[j] = 0.4;
	if (tol_run(d, &sp, NULL, &r, &why) != 0) {
		tap_ok(0, "%s: tolerance runs (%s)", name, why);
		return;
	}
	for (size_t i = 0; i < r.n; i++) {
		struct design w = *d;
		for (size_t j = 0; j < nc; j++)
			*coord(&w, c[j]) += r.dx[i * nc + j];
		full_metrics(&w, sp.want, m);
		for (int k = 0; k < MT_COUNT; k++)
			bad += (sp.want & METRIC_BIT(k)) && r.status[i] == TOL_OK && !same(r.m[i * MT_COUNT + (size_t)k], m[k]);
	}
	tol_free(&r);
	tap_ok(bad == 0, "%s: the tolerance study's %zu samples are the full metrics of their designs", name,
	       sp.n);
	bad = 0;
	nc = nc > 6 ? 6 : nc;
	sens_eval(d, c, nc, sp.want, SENS_STEP, sens, base);
	for (size_t i = 0; i < nc; i++) {
		struct design w = *d;
		double hi[MT_COUNT], lo[MT_COUNT], x0 = *coord(&w, c[i]);
		*coord(&w, c[i]) = x0 + SENS_STEP;
		full_metrics(&w, sp.want, hi);
		*coord(&w, c[i]) = x0 - SENS_STEP;
		full_metrics(&w, sp.want, lo);
		for (int k = 0; k < MT_COUNT; k++) {
			double e = (hi[k] - lo[k]) / (2 * SENS_STEP);
			if (!(sp.want & METRIC_BIT(k)))
				continue;
			bad += !same(sens[i * MT_COUNT + (size_t)k], fabs(e) < SENS_NOISE ? 0 : e);
		}
	}
	full_metrics(d, sp.want, m);
	for (int k = 0; k < MT_COUNT; k++)
		bad += (sp.want & METRIC_BIT(k)) && !same(base[k], m[k]);
	tap_ok(bad == 0, "%s: the sensitivities of %zu coordinates are the full metrics' differences", name, nc);
}

int main(void)
{
	group_table();
	load_designs();
	tap_ok(ndesigns >= 4, "%d designs to compare on", ndesigns);
	for (int i = 0; i < ndesigns; i++) {
		struct steer_rig sr[2];
		if (setup(&designs[i], sr) != 0) {
			tap_ok(0, "%s: the rigs set up", names[i]);
			continue;
		}
		poses(names[i], sr);
		sweeps(names[i], sr);
		axle(names[i], sr);
		cost(names[i], &designs[i], sr);
		metrics(names[i], &designs[i], sr);
		studies(names[i], &designs[i]);
	}
	return tap_done();
}
