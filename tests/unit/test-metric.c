/* test-metric.c - the metric table against independent computations
 * (engine only).
 *
 * On the Peugeot 405 and the SUV: the sweep metrics against the extremes
 * and ends of a sweep_run table at a finer step whose nodes include the
 * metric sweep's (sweep.c, not metric.c); the camber gain against a
 * central difference of the camber over travel; the statics against
 * cost_statics; the Ackermann % and steering error at full lock against
 * the definitions, at a lock found here by bisection on the inner angle
 * of eq. 4-19; the cost against cost_eval.  Then metric operands in
 * constraints, and failures: NaN and a count, never a number. */
#include <math.h>
#include <string.h>

#include "engine.h"
#include "preset-load.h"
#include "tap.h"

#define DEG (180.0 / M_PI)

static void check_sweep(const struct design *d, const double *m, const char *name)
{
	struct rig r;
	struct table t;
	struct sweep_spec sp = { SWEEP_TRAVEL, { -80, 80, 10 }, { 0, 0, 1 } };
	double lo[4] = { 1e9, 1e9, 1e9, 1e9 }, hi[4] = { -1e9, -1e9, -1e9, -1e9 }, at0 = NAN;
	static const int ch[4] = { CH_TOE, CH_CAMBER, CH_TRACK, CH_RC_HEIGHT };
	const char *why;
	char what[120];

	table_init(&t);
	solve_setup(&r, &d->g, &d->veh, NULL);
	sweep_run(&r, &sp, CM_ALL, &t, &why);
	for (size_t i = 0; i < t.n; i++) {
		for (int k = 0; k < 4; k++) {
			lo[k] = fmin(lo[k], t.row[i].v[ch[k]]);
			hi[k] = fmax(hi[k], t.row[i].v[ch[k]]);
		}
		if (t.row[i].v[CH_TRAVEL] == 0)
			at0 = t.row[i].v[CH_TOE];
	}
	snprintf(what, sizeof what, "%s: toe-range is max - min toe of the sweep", name);
	tap_near(m[MT_TOE_RANGE], hi[0] - lo[0], 1e-9, what);
	snprintf(what, sizeof what, "%s: track-range is max - min track of the sweep", name);
	tap_near(m[MT_TRACK_RANGE], hi[2] - lo[2], 1e-9, what);
	snprintf(what, sizeof what, "%s: rc-migration is max - min roll-centre height of the sweep", name);
	tap_near(m[MT_RC_MIGRATION], hi[3] - lo[3], 1e-9, what);
	snprintf(what, sizeof what, "%s: toe-bump is toe(80) - toe(0)", name);
	tap_near(m[MT_TOE_BUMP], t.row[t.n - 1].v[CH_TOE] - at0, 1e-9, what);
	snprintf(what, sizeof what, "%s: toe-rebound is toe(-80) - toe(0)", name);
	tap_near(m[MT_TOE_REBOUND], t.row[0].v[CH_TOE] - at0, 1e-9, what);
	snprintf(what, sizeof what, "%s: camber-change is camber(80) - camber(-80)", name);
	tap_near(m[MT_CAMBER_CHANGE], t.row[t.n - 1].v[CH_CAMBER] - t.row[0].v[CH_CAMBER], 1e-9, what);
	table_free(&t);
}

static double camber_at(const struct rig *r, double travel)
{
	struct pose p;
	struct charac c;
	solve_pose(r, travel, 0, NULL, &p);
	charac_compute(r, &p, CM_ALL, &c);
	return c.v[CH_CAMBER];
}

/* Inner angle of a left turn at rack q. */
static double inner(const struct steer_rig *sr, double q, struct steer_pose *p)
{
	steer_solve(sr, 0, q, CM_ALL, NULL, p);
	return p->wheel[WHEEL_LEFT].v[CH_STEER];
}

static void check_lock(const struct design *d, const double *m, const char *name)
{
	struct steer_rig sr;
	struct steer_pose p;
	double w = vehicle_track(&d->veh, &d->g), l = d->veh.wheelbase, r1 = sqrt(5500.0 * 5500 - 1500.0 * 1500);
	double din = atan(l / (r1 - w / 2)) * DEG, lo = 0, hi = 0, ack, dout;
	char what[120];

	steer_setup(&sr, &d->g, &d->veh, &d->steer, NULL);
	while (inner(&sr, hi, &p) < din) /* the rack direction that turns left */
		hi += sr.left_dir * 5.0;
	for (int i = 0; i < 200; i++) {
		double mid = 0.5 * (lo + hi);
		if (inner(&sr, mid, &p) < din) lo = mid; else hi = mid;
	}
	inner(&sr, 0.5 * (lo + hi), &p);
	dout = p.wheel[WHEEL_RIGHT].v[CH_STEER];
	ack = atan(l / (r1 + w / 2)) * DEG; /* the Ackermann outer angle for din */
	snprintf(what, sizeof what, "%s: ackermann is 100 (di - do) / (di - do_ack) at lock", name);
	tap_near(m[MT_ACKERMANN], 100 * (din - dout) / (din - ack), 1e-7, what);
	snprintf(what, sizeof what, "%s: steer-error is do - do_ack at lock", name);
	tap_near(m[MT_STEER_ERROR], dout - ack, 1e-8, what);
}

/* roll-camber and roll-steer (exact, from the velocity analysis) against
 * central differences of camber to the ground and toe over body roll
 * (roll_solve, eq. 3-27), taken towards the modelled wheel's bump. */
static void check_roll(const struct design *d, const double *m, const char *name)
{
	struct steer_rig sr;
	struct roll_pose p[2];
	double h = 0.001;
	char what[120];
	int w;

	steer_setup(&sr, &d->g, &d->veh, &d->steer, NULL);
	w = sr.axle.mod;
	roll_solve(&sr, h, 0, CM_ALL, NULL, &p[1]);
	roll_solve(&sr, -h, 0, CM_ALL, NULL, &p[0]);
	snprintf(what, sizeof what, "%s (%s wheel): roll-camber vs a central difference over roll", name,
	         w == WHEEL_LEFT ? "left" : "right");
	tap_near(m[MT_ROLL_CAMBER], roll_side_sign(w) * (p[1].camber[w] - p[0].camber[w]) / (2 * h), 1e-8, what);
	snprintf(what, sizeof what, "%s (%s wheel): roll-steer vs a central difference over roll", name,
	         w == WHEEL_LEFT ? "left" : "right");
	tap_near(m[MT_ROLL_STEER], roll_side_sign(w) * (p[1].wheel[w].v[CH_TOE] - p[0].wheel[w].v[CH_TOE]) / (2 * h),
	         1e-8, what);
}

static void check_design(const char *name)
{
	struct design d;
	struct rig r;
	struct cost_result c;
	double m[MT_COUNT], mr[MT_COUNT], st[ST_COUNT], h = 0.01, fd;
	const char *why;
	char what[120];
	int bad;

	preset_load_wheel(&d, name);
	bad = metric_eval(&d, METRIC_ALL, m, &why);
	tap_ok(bad == 0 && why == NULL, "%s: every metric computed (%d NaN)", name, bad);
	check_sweep(&d, m, name);
	solve_setup(&r, &d.g, &d.veh, NULL);
	fd = (camber_at(&r, h) - camber_at(&r, -h)) / (2 * h);
	snprintf(what, sizeof what, "%s: camber-gain (exact) vs central difference over travel", name);
	tap_near(m[MT_CAMBER_GAIN], fd, 1e-8, what);
	cost_statics(&d, st);
	tap_ok(m[MT_CASTER] == st[ST_CASTER] && m[MT_KPI] == st[ST_KPI] && m[MT_SCRUB] == st[ST_SCRUB] &&
	       m[MT_TRAIL] == st[ST_TRAIL], "%s: the statics are cost_statics'", name);
	check_lock(&d, m, name);
	check_roll(&d, m, name);
	d.g.frame.side = d.g.frame.side == SIDE_LEFT ? SIDE_RIGHT : SIDE_LEFT; /* set side */
	metric_eval(&d, METRIC_BIT(MT_ROLL_CAMBER) | METRIC_BIT(MT_ROLL_STEER), mr, NULL);
	tap_ok(fabs(mr[MT_ROLL_CAMBER] - m[MT_ROLL_CAMBER]) < 1e-12 && fabs(mr[MT_ROLL_STEER] - m[MT_ROLL_STEER]) < 1e-12,
	       "%s: as the other side's wheel, roll-camber and roll-steer are the same (%.9g, %.9g)", name,
	       mr[MT_ROLL_CAMBER], mr[MT_ROLL_STEER]);
	check_roll(&d, mr, name);
	d.g.frame.side = d.g.frame.side == SIDE_LEFT ? SIDE_RIGHT : SIDE_LEFT;
	cost_eval(&d, &c);
	tap_ok(m[MT_COST] == c.total, "%s: cost is cost_eval's total", name);
}

static void check_subsets(void)
{
	struct design d;
	double all[MT_COUNT], one[MT_COUNT];
	int same = 1;

	preset_load_wheel(&d, "peugeot405");
	metric_eval(&d, METRIC_ALL, all, NULL);
	for (int i = 0; i < MT_COUNT; i++) {
		if (!(METRIC_ALL & METRIC_BIT(i)))
			continue; /* an accessory's: not defined on the preset (test-arb) */
		for (int k = 0; k < MT_COUNT; k++)
			one[k] = -12345;
		metric_eval(&d, METRIC_BIT(i), one, NULL);
		same &= one[i] == all[i];
		for (int k = 0; k < MT_COUNT; k++)
			same &= k == i || one[k] == -12345;
	}
	tap_ok(same, "each metric alone equals its value among all, and touches nothing else");
	tap_ok(metric_find("toe-range") == MT_TOE_RANGE && metric_find("TOE_RANGE_DEG") == MT_TOE_RANGE &&
	       metric_find("toe") < 0, "metrics are found by name or column, ignoring case");
}

static void check_constraint(void)
{
	struct design d;
	struct constraint c = { { .kind = OPD_METRIC, .metric = MT_TOE_RANGE }, { .kind = OPD_NUMBER, .value = 0.05 }, .less = 1 };
	double m[MT_COUNT];

	preset_load_wheel(&d, "peugeot405");
	metric_eval(&d, METRIC_BIT(MT_TOE_RANGE), m, NULL);
	tap_near(constraint_violation(&d, &c), m[MT_TOE_RANGE] - 0.05, 1e-15,
	         "toe-range < 0.05: the violation is toe-range - 0.05");
	c.less = 0;
	tap_ok(constraint_violation(&d, &c) < 0, "toe-range > 0.05 holds on the Peugeot");
}

static void check_failures(void)
{
	struct design d;
	double m[MT_COUNT];
	const char *why;
	int bad;

	preset_load_wheel(&d, "peugeot405");
	d.travel = (struct range){ -400, 400, 10 };
	bad = metric_eval(&d, METRIC_ALL, m, &why);
	tap_ok(bad == 6 && isnan(m[MT_TOE_RANGE]) && isnan(m[MT_TOE_BUMP]) && isnan(m[MT_CAMBER_CHANGE]) &&
	       isnan(m[MT_RC_MIGRATION]) && isfinite(m[MT_RC_HEIGHT]) &&
	       isfinite(m[MT_KPI]) && isfinite(m[MT_CAMBER_GAIN]) && why,
	       "a sweep beyond lock-up: its six metrics NaN (%d), the statics kept (%s)", bad, why);
	preset_load_wheel(&d, "peugeot405");
	d.g.pt[PT_B0] = d.g.pt[PT_B];
	bad = metric_eval(&d, METRIC_ALL, m, &why);
	tap_ok(bad == __builtin_popcountl(METRIC_ALL) && why,
	       "a tie rod that cannot close: every metric NaN (%s)", why);
}

int main(void)
{
	check_design("peugeot405");
	check_design("suv");
	check_subsets();
	check_constraint();
	check_failures();
	return tap_done();
}
