/* test-cost.c - the cost function against hand computations (engine only).
 *
 * A double wishbone built as a parallelogram: horizontal arms of equal
 * length L = 300 mm, a vertical upright carrying the wheel centre on the
 * steering axis, a tie rod parallel to the arms.  The upright translates:
 * camber, caster and KPI never change, the contact patch stays on the
 * steering axis, so steering does not move it, and the track change is
 * L (cos theta - 1) with travel L sin theta, at every rack travel.  The
 * cost of track alone is then a one-dimensional trapezoid sum of that
 * formula, computed here without the solver. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine.h"
#include "preset-load.h"
#include "tap.h"

#define L 300.0

static void parallelogram(struct design *d)
{
	design_init(d);
	d->g.kind = GEOM_WISHBONE;
	d->g.frame.fwd = 1;
	d->g.frame.out = 1;
	d->g.frame.side = SIDE_LEFT;
	d->veh.centre_y = -1000;
	d->g.radius = 100;
	d->veh.track = 2600;
	geom_set_point(&d->g, PT_D, v3(-100, 0, 0));
	geom_set_point(&d->g, PT_E, v3(100, 0, 0));
	geom_set_point(&d->g, PT_A, v3(0, L, 0));
	geom_set_point(&d->g, PT_C0, v3(0, 0, 200));
	geom_set_point(&d->g, PT_C, v3(0, L, 200));
	geom_set_point(&d->g, PT_P, v3(0, L, 100));
	geom_set_point(&d->g, PT_B, v3(-100, L, 100));
	geom_set_point(&d->g, PT_B0, v3(-100, 0, 100));
	memset(d->cost.w, 0, sizeof d->cost.w);
	d->cost.w[CC_TRACK] = 5;
	d->cost.w_steer = 0;
	for (int i = 0; i < 3; i++) /* travel rows weighted 1, 2, 3 (bump first) */
		for (int j = 0; j < 3; j++)
			d->cost.grid[CC_TRACK][i][j] = i + 1;
}

/* Track error (m) at travel t (mm): L (cos theta - 1), sin theta = t / L. */
static double track_m(double t)
{
	return 1e-3 * L * (sqrt(1 - (t / L) * (t / L)) - 1);
}

/* Trapezoid over the travel nodes, rows weighted by interval; times the
 * span 2 of the steering measure (rack over lock rack, -1 to 1), since the
 * integrand does not depend on rack. */
static double hand_cost(const struct design *d, double wfac)
{
	const struct cost_spec *c = &d->cost;
	double J = 0, span = 2;
	for (double t = c->bounds[0]; t < c->bounds[3] - 1e-9; t += c->step) {
		double mid = t + c->step / 2, W = mid >= c->bounds[2] ? 1 : mid >= c->bounds[1] ? 2 : 3;
		double e0 = track_m(t), e1 = track_m(t + c->step);
		J += W * wfac * 0.5 * (e0 * e0 + e1 * e1) * 1e-3 * c->step;
	}
	return J * span;
}

static void test_parallelogram(void)
{
	struct design d;
	struct cost_result r;

	parallelogram(&d);
	cost_eval(&d, &r);
	tap_ok(r.ok && r.failed == 0, "parallelogram: %zu grid poses, none failed", r.poses);
	tap_near(r.total, hand_cost(&d, 5), 1e-12 + 1e-9 * hand_cost(&d, 5),
	         "squares form: W w e^2 integrated by hand");
	tap_near(r.by_char[CC_TRACK], r.total, 1e-15, "all of it is track");
	tap_near(r.by_cell[0][1] + r.by_cell[1][1] + r.by_cell[2][1] + r.by_cell[0][0] + r.by_cell[0][2] +
	         r.by_cell[1][0] + r.by_cell[1][2] + r.by_cell[2][0] + r.by_cell[2][2], r.total, 1e-15,
	         "the interval breakdown sums to the total");
	d.cost.form = FORM_LITERAL;
	cost_eval(&d, &r);
	tap_near(r.total, hand_cost(&d, 25), 1e-12 + 1e-9 * hand_cost(&d, 25),
	         "literal form: W (w e)^2 integrated by hand");
	d.cost.form = FORM_SQUARES;
	d.cost.want[CC_TRACK].kind = DESIRED_TABLE;
	d.cost.want[CC_TRACK].n = 0;
	for (double t = -80; t <= 80; t += 10) { /* the exact curve: nothing left */
		int n = d.cost.want[CC_TRACK].n++;
		d.cost.want[CC_TRACK].t[n] = t;
		d.cost.want[CC_TRACK].v[n] = 1e3 * track_m(t);
	}
	cost_eval(&d, &r);
	tap_ok(r.total < 1e-20, "a desired table equal to the motion leaves no cost (%.1e)", r.total);
}

static void test_desired(void)
{
	struct desired w = { DESIRED_GAIN, -0.02, 0, { 0 }, { 0 } };
	tap_near(desired_at(&w, 50), -1.0, 1e-15, "a gain of -0.02 per mm at 50 mm");
	w.kind = DESIRED_TABLE;
	w.n = 3;
	w.t[0] = -80; w.t[1] = 0; w.t[2] = 80;
	w.v[0] = 1; w.v[1] = 0; w.v[2] = -2;
	tap_near(desired_at(&w, 40), -1.0, 1e-15, "a table interpolates linearly");
	tap_near(desired_at(&w, 100), -2.0, 1e-15, "and holds its end values");
}

static void test_steer_part(void)
{
	struct design d;
	struct cost_result r;
	struct steer_rig sr;
	double J = 0, prev = 0, lock, r1 = sqrt(5500.0 * 5500 - 1500.0 * 1500);

	preset_load_wheel(&d, "peugeot405");
	memset(d.cost.w, 0, sizeof d.cost.w);
	d.cost.w_steer = 90;
	cost_eval(&d, &r);
	steer_setup(&sr, &d.g, &d.veh, &d.steer, NULL);
	/* full lock: the inner angle of eq. 4-19 */
	steer_rack_for_inner(&sr, 0, 1, atan(2500 / (r1 - 1714.5 / 2)) * 180 / M_PI, &lock);
	tap_near(r.lock, lock, 1e-9, "the steering grid ends at the eq. 4-19 lock");
	for (int j = 0; j <= 12; j++) { /* trapezoid of (d_out - target)^2 in rad over s = rack/lock */
		struct steer_pose p;
		double e;
		steer_solve(&sr, 0, lock * (-1 + j / 6.0), CM_ALL, NULL, &p);
		e = (p.inner < 0 ? 0 : p.d_out - p.target_out) * M_PI / 180;
		if (j)
			J += 0.5 * (1 / 6.0) * (prev * prev + e * e);
		prev = e;
	}
	tap_near(r.steer_part, 90 * J, 1e-12, "steering part: W_s times the trapezoid of the squared error");
	tap_near(r.travel_part, 0, 1e-18, "with the characteristic weights at zero, only steering counts");
}

static void test_constraints(void)
{
	struct design d;
	struct constraint c = { .lhs = { .kind = OPD_COORD, .pt = PT_A, .axis = 1 },
	                         .rhs = { .kind = OPD_COORD, .pt = PT_P, .axis = 1 }, .less = 1 };
	preset_load_wheel(&d, "peugeot405");
	tap_near(constraint_violation(&d, &c), 687.25 - 748.94, 1e-12, "A.y < P.y holds by 61.69 mm");
	c.lhs = (struct operand){ .kind = OPD_STATIC, .id = ST_CASTER };
	c.rhs = (struct operand){ .kind = OPD_NUMBER, .value = 2 };
	c.less = 0;
	tap_near(constraint_violation(&d, &c), 2 - atan2(534.42 - 503.46, 868.4 - 191.5) * 180 / M_PI, 1e-9,
	         "caster > 2 holds by the hand-computed caster");
}

/* The roll-centre term against a trapezoid of its own: both wheels
 * solved as an axle (the cost pairs each node with its mirror image at
 * the opposite rack instead), the change from zero travel at the same
 * rack, in metres, every cell weighted 1. */
static void test_rc_term(void)
{
	struct design d;
	struct cost_result r;
	struct axle a;
	double J = 0, rc[13][17], lock;
	int mod;

	parallelogram(&d);
	d.g.pt[PT_D].z = -20; /* arms that converge: the roll centre moves with travel */
	d.g.pt[PT_E].z = -20;
	memset(d.cost.w, 0, sizeof d.cost.w);
	d.cost.w[CC_RC] = 1;
	for (int i = 0; i < 9; i++)
		d.cost.grid[CC_RC][i / 3][i % 3] = 1;
	cost_eval(&d, &r);
	tap_ok(r.ok && r.failed == 0 && d.cost.nodes == 13, "rc term: %zu grid poses, none failed", r.poses);
	axle_setup(&a, &d.g, &d.veh, NULL);
	mod = a.mod;
	lock = r.lock;
	for (int j = 0; j < 13; j++) {
		double rack = lock * (-1 + j / 6.0), at0 = NAN;
		struct charac ch[2];
		axle_solve(&a, 0, 0, rack, CM_ALL, NULL, ch);
		at0 = ch[mod].v[CH_RC_HEIGHT];
		for (int i = 0; i < 17; i++) {
			double t = -80 + 10 * i;
			axle_solve(&a, t, t, rack, CM_ALL, NULL, ch);
			rc[j][i] = 1e-3 * (ch[mod].v[CH_RC_HEIGHT] - at0);
		}
	}
	for (int j = 0; j < 12; j++)
		for (int i = 0; i < 16; i++)
			J += 0.25 * 1e-3 * 10 * (1 / 6.0) *
			     (rc[j][i] * rc[j][i] + rc[j][i + 1] * rc[j][i + 1] + rc[j + 1][i] * rc[j + 1][i] +
			      rc[j + 1][i + 1] * rc[j + 1][i + 1]);
	tap_ok(J > 1e-9, "rc term: the roll centre moves with travel (%.3g)", J);
	tap_near(r.by_char[CC_RC], J, 1e-9 * J, "rc term: W w e^2 of the roll-centre change, integrated over an axle");
	tap_near(r.total, J, 1e-9 * J, "rc term: all of the cost");
}

/* The cost's characteristics are the table's CF_COST ones, by name. */
static void test_names(void)
{
	int ids[CH_COUNT], n = charac_list(CF_COST, ids), same = n == CC_COUNT;

	for (int i = 0; i < n && same; i++)
		same = cost_char_find(charac_info(ids[i])->name) >= 0;
	tap_ok(same, "the cost weighs the %d characteristics flagged CF_COST (%d)", n, CC_COUNT);
}

/* The squares form as a sum of squares: its residuals' squares add up to
 * the trapezoid integration's travel and steering parts, on the case
 * studies, with every characteristic weighed (and a desired camber gain,
 * and a grid of unequal cells: steps of 7 mm, 9 rack nodes).  The literal
 * form has none. */
static void test_residuals(void)
{
	static const char *const names[] = { "family-step1", "suv-study", "sports-study" };
	struct design d;

	for (int v = 0; v < 6; v++) {
		struct cost_result r;
		struct steer_rig sr;
		double *res, sum = 0;
		size_t n;

		preset_load(names[v % 3], &d);
		if (v >= 3) {
			for (int k = 0; k < CC_COUNT; k++)
				d.cost.w[k] = 1 + k;
			d.cost.want[CC_CAMBER].kind = DESIRED_GAIN;
			d.cost.want[CC_CAMBER].gain = -0.01;
			d.cost.step = 7;
			d.cost.nodes = 9;
		}
		n = cost_residual_count(&d.cost);
		res = calloc(2 * n, sizeof *res);
		steer_setup(&sr, &d.g, &d.veh, &d.steer, NULL);
		cost_eval_res(&d.cost, &sr, &r, res, res + n);
		for (size_t i = 0; i < n; i++)
			sum += res[i] * res[i];
		tap_ok(r.ok && r.failed == 0 && n > 0, "%s%s: %zu residuals, every pose solved", names[v % 3],
		       v >= 3 ? ", all weighed" : "", n);
		tap_ok(fabs(sum - r.travel_part - r.steer_part) <= 1e-12 * sum,
		       "%s: the squares of the residuals sum to the cost: %.15g vs %.15g", names[v % 3], sum,
		       r.travel_part + r.steer_part);
		free(res);
	}
	d.cost.form = FORM_LITERAL;
	tap_ok(cost_residual_count(&d.cost) == 0, "the literal form has no residuals (its squares are of sums)");
}

int main(void)
{
	test_residuals();
	test_names();
	test_parallelogram();
	test_rc_term();
	test_desired();
	test_steer_part();
	test_constraints();
	return tap_done();
}
