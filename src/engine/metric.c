/* metric.c - the metric table and metric_eval.
 *
 * The travel sweep is the design's (setting travel: FROM TO STEP) at rack
 * 0, warm-started as sweep_run does; its "bump end" is the largest travel
 * and its "rebound end" the smallest.  Changes are taken from the solved
 * design pose (travel 0, rack 0).  The camber gain is exact: the spin
 * axis turns with the upright's angular velocity omega per unit lower-arm
 * angle, and the travel with dTz, both from the solver's velocity
 * analysis.  Full lock is the left turn whose inner wheel reaches the
 * angle of the minimum turning radius (eq. 4-19, or 4-21 for the anti
 * target), at travel 0; the right turn is its mirror image.  No I/O. */
#include "metric.h"

#include <math.h>
#include <string.h>
#include <strings.h>

#include "cost.h"
#include "design.h"
#include "roll.h"
#include "steer.h"
#include "velocity.h"

#define DEG (180.0 / M_PI)

static const struct metric_info info[MT_COUNT] = {
	[MT_TOE_BUMP] = { "toe-bump", "deg", "toe_bump_deg",
		"toe change from design to the bump end of the travel sweep (rack 0)", MN_DESIGN | MN_SWEEP, CH_TOE, MH_CODE },
	[MT_TOE_REBOUND] = { "toe-rebound", "deg", "toe_rebound_deg",
		"toe change from design to the rebound end of the travel sweep (rack 0)", MN_DESIGN | MN_SWEEP, CH_TOE, MH_CODE },
	[MT_TOE_RANGE] = { "toe-range", "deg", "toe_range_deg",
		"bump steer: largest minus smallest toe over the travel sweep (rack 0)", MN_SWEEP, CH_TOE, MH_RANGE },
	[MT_CAMBER_CHANGE] = { "camber-change", "deg", "camber_change_deg",
		"camber at the bump end minus camber at the rebound end of the travel sweep", MN_SWEEP, CH_CAMBER, MH_CODE },
	[MT_CAMBER_GAIN] = { "camber-gain", "deg/mm", "camber_gain_deg_per_mm",
		"d camber / d travel at design (exact, from the velocity analysis)", MN_DESIGN },
	[MT_TRACK_RANGE] = { "track-range", "mm", "track_range_mm",
		"largest minus smallest half-track change over the travel sweep", MN_SWEEP, CH_TRACK, MH_RANGE },
	[MT_CASTER] = { "caster", "deg", "caster_deg", "caster angle at design", MN_DESIGN, CH_CASTER, MH_DESIGN },
	[MT_KPI] = { "kpi", "deg", "kpi_deg", "kingpin inclination at design", MN_DESIGN, CH_KPI, MH_DESIGN },
	[MT_SCRUB] = { "scrub", "mm", "scrub_mm", "scrub radius at design", MN_DESIGN, CH_SCRUB, MH_DESIGN },
	[MT_TRAIL] = { "trail", "mm", "trail_mm", "mechanical trail at design", MN_DESIGN, CH_TRAIL, MH_DESIGN },
	[MT_RC_HEIGHT] = { "rc-height", "mm", "rc_height_mm", "kinematic roll-centre height above the ground at design", MN_DESIGN, CH_RC_HEIGHT, MH_DESIGN },
	[MT_RC_MIGRATION] = { "rc-migration", "mm", "rc_migration_mm",
		"largest minus smallest roll-centre height over the travel sweep (rack 0)", MN_SWEEP, CH_RC_HEIGHT, MH_RANGE },
	[MT_ANTI_DIVE] = { "anti-dive", "%", "anti_dive_pct", "anti-dive at design (help roll-centre)", MN_DESIGN, CH_ANTI_DIVE, MH_DESIGN },
	[MT_ANTI_LIFT] = { "anti-lift", "%", "anti_lift_pct", "anti-lift at design, front-driven on", MN_DESIGN, CH_ANTI_LIFT, MH_DESIGN },
	[MT_ROLL_CAMBER] = { "roll-camber", "deg/deg", "roll_camber_deg_per_deg",
		"camber to the ground per deg of body roll that puts this wheel in bump, at design (exact)", MN_DESIGN },
	[MT_ROLL_STEER] = { "roll-steer", "deg/deg", "roll_steer_deg_per_deg",
		"toe per deg of body roll that puts this wheel in bump, at design (exact)", MN_DESIGN },
	[MT_ACKERMANN] = { "ackermann", "%", "ackermann_pct",
		"Ackermann % (by angle difference) at full left lock, travel 0", MN_LOCK, CH_STEER, MH_CODE },
	[MT_STEER_ERROR] = { "steer-error", "deg", "steer_error_deg",
		"steering error (outer angle minus the target's) at full left lock", MN_LOCK, CH_STEER, MH_CODE },
	[MT_COST] = { "cost", "", "cost", "the weighted cost (see 'help cost'), with its penalties", MN_COST },
	[MT_ARB_DZ_RATIO] = { "arb-dz-ratio", "", "arb_dz_ratio",
		"anti-roll bar attachment's vertical motion ratio at design (point L; help arb)", MN_DESIGN, CH_ARB_DZ_RATIO, MH_DESIGN },
	[MT_ARB_DTWIST] = { "arb-dtwist", "deg/mm", "arb_dtwist_deg_per_mm",
		"d(bar twist)/d(travel) of one wheel at design, exact drop link (L, L0, K)", MN_DESIGN, CH_ARB_TWIST_RATE, MH_DESIGN },
	[MT_ARB_RATIO_EQ] = { "arb-ratio-eq", "", "arb_ratio_eq",
		"anti-roll bar roll motion ratio d(twist)/d(roll) at design by eqs. 3-28/3-29", MN_DESIGN, CH_ARB_TWIST_EQ, MH_CODE },
	[MT_ARB_RATIO] = { "arb-ratio", "", "arb_ratio",
		"anti-roll bar roll motion ratio d(twist)/d(roll) at design, exact drop link", MN_DESIGN, CH_ARB_TWIST, MH_CODE },
	[MT_ARB_ROLL_K_EQ] = { "arb-roll-k-eq", "N.m/deg", "arb_roll_k_eq_nm_per_deg",
		"roll stiffness the bar adds at design, arb-rate x arb-ratio-eq^2", MN_DESIGN, CH_ARB_TWIST_EQ, MH_CODE },
	[MT_ARB_ROLL_K] = { "arb-roll-k", "N.m/deg", "arb_roll_k_nm_per_deg",
		"roll stiffness the bar adds at design, arb-rate x arb-ratio^2", MN_DESIGN, CH_ARB_TWIST, MH_CODE },
	[MT_SPRING_RATIO] = { "spring-ratio", "", "spring_ratio",
		"spring/damper motion ratio at design (points S, S0; help spring)", MN_DESIGN, CH_SPRING_RATIO, MH_DESIGN },
	[MT_WHEEL_RATE] = { "wheel-rate", "N/mm", "wheel_rate_n_per_mm",
		"the spring's rate at the wheel at design, spring-rate x spring-ratio^2", MN_DESIGN, CH_WHEEL_RATE, MH_DESIGN },
	[MT_SIDE_LOAD] = { "strut-side-load", "N", "strut_side_load_n",
		"the strut rod's side load at design under the static case (help loads)", MN_DESIGN, CH_TRAVEL, MH_CODE },
	[MT_SIDE_OFFSET] = { "side-load-offset", "mm", "side_load_offset_mm",
		"the shift of the spring's line that cancels the static side load", MN_DESIGN, CH_TRAVEL, MH_CODE },
	[MT_MAX_JOINT] = { "max-joint-load", "N", "max_joint_load_n",
		"the largest ball-joint force (A, B, C) at design over every load case", MN_DESIGN, CH_TRAVEL, MH_CODE },
	[MT_MAX_MEMBER] = { "max-member-force", "N", "max_member_force_n",
		"the largest |axial force| of a member at design over every load case", MN_DESIGN, CH_TRAVEL, MH_CODE },
	[MT_JACKING] = { "jacking", "N", "jacking_n",
		"both wheels' jacking force at design, cornering (corner-outer), + lifts", MN_DESIGN, CH_TRAVEL, MH_CODE },
};

const struct metric_info *metric_info(int id)
{
	return id >= 0 && id < MT_COUNT ? &info[id] : NULL;
}

/* The names an engineer tries first (help metrics): the help calls
 * toe-range bump steer. */
static const struct { const char *alias; int id; } aliases[] = {
	{ "bump-steer", MT_TOE_RANGE },
};

int metric_find(const char *name)
{
	for (int i = 0; i < MT_COUNT; i++)
		if (strcasecmp(name, info[i].name) == 0 || strcasecmp(name, info[i].column) == 0)
			return i;
	for (size_t i = 0; i < sizeof aliases / sizeof aliases[0]; i++)
		if (strcasecmp(name, aliases[i].alias) == 0)
			return aliases[i].id;
	return -1;
}

const char *metric_alias(int i, int *id)
{
	if (i < 0 || (size_t)i >= sizeof aliases / sizeof aliases[0])
		return NULL;
	*id = aliases[i].id;
	return aliases[i].alias;
}

struct ctx {
	const struct design *d;
	const struct steer_rig *sr; /* both wheels, prepared from d */
	const struct rig *r;     /* the modelled wheel */
	double *out;
	metric_set want;
	const char *why;
};

/* The characteristic groups the poses of need (MN_DESIGN or MN_SWEEP)
 * compute for the metrics of want: those of the metrics' characteristics. */
static charac_mask groups_for(metric_set want, unsigned need)
{
	charac_mask m = CM(CG_POSE);
	for (int i = 0; i < MT_COUNT; i++)
		if ((want & METRIC_BIT(i)) && (info[i].needs & need))
			m |= charac_mask_of(info[i].ch);
	return m;
}

static void fail(struct ctx *x, unsigned needs, const char *why)
{
	for (int i = 0; i < MT_COUNT; i++)
		if ((x->want & METRIC_BIT(i)) && (info[i].needs & needs))
			x->out[i] = NAN;
	if (!x->why)
		x->why = why;
}

/* The anti-roll bar's and the spring's at design (arb.h, spring.h). */
static void accessories(struct ctx *x, const struct charac *ch)
{
	struct arb_wheel w;
	struct arb_roll a;

	charac_arb(ch, &w);
	arb_at_design(x->r, &w, &a);
	x->out[MT_ARB_DZ_RATIO] = w.dz_ratio;
	x->out[MT_ARB_DTWIST] = w.dtwist;
	x->out[MT_ARB_RATIO_EQ] = a.ratio_eq;
	x->out[MT_ARB_RATIO] = a.ratio;
	x->out[MT_ARB_ROLL_K_EQ] = a.roll_k_eq;
	x->out[MT_ARB_ROLL_K] = a.roll_k;
	x->out[MT_SPRING_RATIO] = ch->v[CH_SPRING_RATIO];
	x->out[MT_WHEEL_RATE] = ch->v[CH_WHEEL_RATE];
	if (!x->why && (x->want & METRIC_ACCESSORY))
		for (int i = MT_ARB_DZ_RATIO; i <= MT_WHEEL_RATE; i++)
			if ((x->want & METRIC_BIT(i)) && isnan(x->out[i])) {
				x->why = i < MT_SPRING_RATIO ? "the anti-roll bar's points do not define it (help arb)"
				                             : "the design has no spring/damper (points S and S0)";
				break;
			}
}

/* The roll coefficients of the modelled wheel (roll.h), signed so that
 * the roll puts this wheel in bump: a left wheel's are the negated ones
 * of + roll. */
static void roll_metrics(struct ctx *x)
{
	double camber[2], steer[2];
	int w = x->sr->axle.mod;

	if (roll_coefficients(x->sr, 0, camber, steer) != SOLVE_OK)
		return; /* the design pose failed: design_pose has said why */
	x->out[MT_ROLL_CAMBER] = roll_side_sign(w) * camber[w];
	x->out[MT_ROLL_STEER] = roll_side_sign(w) * steer[w];
}

/* The loads' (loads.h), only when asked for: they solve every case. */
static void loads_terms(struct ctx *x)
{
	struct load_metrics m;

	loads_metrics(x->d, x->r, &m);
	x->out[MT_SIDE_LOAD] = m.side;
	x->out[MT_SIDE_OFFSET] = m.offset;
	x->out[MT_MAX_JOINT] = m.joint;
	x->out[MT_MAX_MEMBER] = m.member;
	x->out[MT_JACKING] = m.jacking;
	for (int i = MT_SIDE_LOAD; !x->why && i < MT_COUNT; i++)
		if ((x->want & METRIC_BIT(i)) && isnan(x->out[i]))
			x->why = m.why ? m.why : "the loads cannot be solved at design";
}

static void design_pose(struct ctx *x, struct charac *ch)
{
	charac_mask want = groups_for(x->want, MN_DESIGN);
	struct pose p;

	if (solve_pose(x->r, 0, 0, NULL, &p) != SOLVE_OK) {
		memset(ch, 0, sizeof *ch);
		ch->status = p.status;
		fail(x, MN_DESIGN | MN_SWEEP, solve_reason(p.status));
		return;
	}
	charac_compute(x->r, &p, want, ch);
	if (x->want & METRIC_LOADS)
		loads_terms(x);
	x->out[MT_CAMBER_GAIN] = vel_camber_rate(&p.c);
	for (int i = 0; i < MT_COUNT; i++)
		if (info[i].how == MH_DESIGN && (x->want & METRIC_BIT(i)))
			x->out[i] = ch->v[info[i].ch];
	if (ch->mask & CM(CG_ACCESSORY))
		accessories(x, ch);
}

int metric_is_range(int id)
{
	return id >= 0 && id < MT_COUNT && info[id].how == MH_RANGE;
}

static void travel_sweep(struct ctx *x, const struct charac *at0)
{
	const struct range *tr = &x->d->travel;
	charac_mask want = groups_for(x->want, MN_SWEEP);
	size_t n = sweep_count(tr);
	struct solve_warm w = { 0 };
	double lo[MT_COUNT], hi[MT_COUNT];
	double end[2][2]; /* [rebound, bump][toe, camber] */
	int up = tr->to >= tr->from;

	if (n == 0) {
		fail(x, MN_SWEEP, "the travel sweep range is not valid");
		return;
	}
	for (int k = 0; k < MT_COUNT; k++) {
		lo[k] = INFINITY;
		hi[k] = -INFINITY;
	}
	for (size_t i = 0; i < n; i++) {
		struct pose p;
		struct charac c;
		if (solve_pose(x->r, sweep_at(tr, i), 0, &w, &p) != SOLVE_OK) {
			fail(x, MN_SWEEP, "a pose of the travel sweep cannot be solved");
			return;
		}
		charac_compute(x->r, &p, want, &c);
		for (int k = 0; k < MT_COUNT; k++)
			if (info[k].how == MH_RANGE && (x->want & METRIC_BIT(k))) {
				lo[k] = dmin(lo[k], c.v[info[k].ch]);
				hi[k] = dmax(hi[k], c.v[info[k].ch]);
			}
		if (i == 0 || i == n - 1) {
			int e = (i == 0) != up; /* 1: the bump end */
			end[e][0] = c.v[CH_TOE];
			end[e][1] = c.v[CH_CAMBER];
		}
	}
	for (int k = 0; k < MT_COUNT; k++)
		if (info[k].how == MH_RANGE && (x->want & METRIC_BIT(k)))
			x->out[k] = hi[k] - lo[k];
	x->out[MT_CAMBER_CHANGE] = end[1][1] - end[0][1];
	if (at0->status == SOLVE_OK) {
		x->out[MT_TOE_BUMP] = end[1][0] - at0->v[CH_TOE];
		x->out[MT_TOE_REBOUND] = end[0][0] - at0->v[CH_TOE];
	}
}

int metric_range_values(const struct design *d, const struct steer_rig *sr, int id, double *y, int max)
{
	const struct rig *r = &sr->axle.wheel[sr->axle.mod];
	size_t n = sweep_count(&d->travel);
	struct solve_warm w = { 0 };

	if (!metric_is_range(id) || n == 0 || n > (size_t)max)
		return -1;
	for (size_t i = 0; i < n; i++) {
		struct pose p;
		struct charac c;
		if (solve_pose(r, sweep_at(&d->travel, i), 0, &w, &p) != SOLVE_OK)
			return -1;
		charac_compute(r, &p, charac_mask_of(info[id].ch), &c);
		y[i] = c.v[info[id].ch];
	}
	return (int)n;
}

static void full_lock(struct ctx *x)
{
	double rack;
	struct steer_pose p;
	const char *why = steer_full_lock(x->sr, 1, &rack);

	if (!why && steer_solve(x->sr, 0, rack, groups_for(x->want, MN_LOCK), NULL, &p) != SOLVE_OK)
		why = "the full-lock inner angle cannot be reached";
	if (why) {
		fail(x, MN_LOCK, why);
		return;
	}
	x->out[MT_ACKERMANN] = p.ack_angle;
	x->out[MT_STEER_ERROR] = p.error;
}

static unsigned needs_of(metric_set want)
{
	unsigned n = 0;
	for (int i = 0; i < MT_COUNT; i++)
		if (want & METRIC_BIT(i))
			n |= info[i].needs;
	return n;
}

static void cost_metric(struct ctx *x)
{
	struct cost_result r;

	cost_eval_rig(&x->d->cost, x->sr, &r);
	x->out[MT_COST] = r.ok ? r.total : NAN;
	if (!r.ok && !x->why)
		x->why = r.why ? r.why : "the cost cannot be computed";
}

int metric_eval_rig(const struct design *d, const struct steer_rig *sr, metric_set want,
                    double out[MT_COUNT], const char **why)
{
	double v[MT_COUNT];
	struct ctx x = { .d = d, .sr = sr, .r = &sr->axle.wheel[sr->axle.mod], .out = v, .want = want };
	unsigned needs = needs_of(want);
	int bad = 0;

	for (int i = 0; i < MT_COUNT; i++)
		v[i] = NAN;
	if (needs & (MN_DESIGN | MN_SWEEP)) {
		struct charac at0;
		design_pose(&x, &at0);
		if (want & (METRIC_BIT(MT_ROLL_CAMBER) | METRIC_BIT(MT_ROLL_STEER)))
			roll_metrics(&x);
		if ((needs & MN_SWEEP) && at0.status == SOLVE_OK)
			travel_sweep(&x, &at0);
	}
	if (needs & MN_LOCK)
		full_lock(&x);
	if (needs & MN_COST)
		cost_metric(&x);
	for (int i = 0; i < MT_COUNT; i++) {
		if (!(want & METRIC_BIT(i)))
			continue;
		out[i] = isfinite(v[i]) ? v[i] : NAN;
		bad += !isfinite(v[i]);
	}
	if (why)
		*why = bad ? (x.why ? x.why : "not defined for this design") : NULL;
	return bad;
}

int metric_eval(const struct design *d, metric_set want, double out[MT_COUNT], const char **why)
{
	struct steer_rig sr;
	const char *w = NULL;
	int bad = 0;

	if (steer_setup(&sr, &d->g, &d->veh, &d->steer, &w) == SOLVE_OK)
		return metric_eval_rig(d, &sr, want, out, why);
	if (!w)
		w = "the design cannot be solved";
	for (int i = 0; i < MT_COUNT; i++)
		if (want & METRIC_BIT(i)) {
			out[i] = NAN;
			bad++;
		}
	if (why)
		*why = bad ? w : NULL;
	return bad;
}
