/* test-arb.c - unit tests of the anti-roll bar and the spring/damper
 * (arb.h, spring.h, mount.h; links libcmd for the command language).
 *
 * The exact lever and drop link against a circle-circle intersection
 * worked here, for an attachment moved by a known amount; eq. 3-28 by
 * hand; eq. 3-28 against the exact model where the link is vertical and
 * the lever horizontal (equal rates at design, small differences near
 * it); every exact rate (the attachment's, the twist's, the spring's,
 * the roll motion ratios of both models) against central differences of
 * solved poses, on both carriers, both kinds and steered poses; a
 * MacPherson spring from C to C0 against the strut's own length and
 * ratio; and designs without the points, which report nothing. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "engine.h"
#include "script.h"
#include "session.h"
#include "tap.h"

#define DEG (180.0 / M_PI)

static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }

/* The design a command text builds (a preset and the points). */
static int design_of(const char *text, struct design *d)
{
	struct session s;
	int rc;

	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	rc = script_run_text(&s, text, "test");
	*d = s.d;
	session_free(&s);
	tap_ok(rc == 0, "the design builds: %.60s", text);
	return rc;
}

static int rig_of(const struct design *d, struct rig *r)
{
	const char *why = NULL;
	return solve_setup(r, &d->g, &d->veh, &why) == SOLVE_OK;
}

static int steer_rig_of(const struct design *d, struct steer_rig *sr)
{
	const char *why = NULL;
	return steer_setup(sr, &d->g, &d->veh, &d->steer, &why) == SOLVE_OK;
}

static int at(const struct rig *r, double travel, double rack, struct charac *c)
{
	struct pose p;
	charac_solve(r, travel, rack, CM_ALL, NULL, &p, c);
	return c->status == SOLVE_OK;
}

/* --- the exact lever, with the attachment moved by hand ---------------- */

/* A rig and chain that move the upright, and so L on it, straight up by
 * dz with velocity (0, 0, 1) per mm of travel: a known movement. */
static void lifted(const struct geom *g, double dz, struct rig *r, struct chain *c)
{
	memset(r, 0, sizeof *r);
	memset(c, 0, sizeof *c);
	r->g = *g;
	r->fwd = geom_fwd(g);
	r->a0 = g->pt[PT_A]; /* the chain's reference point at design */
	c->A = v3_add(g->pt[PT_A], v3(0, 0, dz));
	c->M = m3_identity();
	c->dA = v3(0, 0, 1);
	c->dTz = 1;
}

/* Where a circle of radius a about the origin meets one of radius b about
 * (u, w), in the x-z plane: the intersection nearer (x0, z0). */
static void circles(double a, double b, double u, double w, double x0, double z0, double *x,
                    double *z)
{
	double d = hypot(u, w), m = (a * a - b * b + d * d) / (2 * d), h = sqrt(a * a - m * m);
	double px = m * u / d, pz = m * w / d, x1 = px - h * w / d, z1 = pz + h * u / d;
	double x2 = px + h * w / d, z2 = pz - h * u / d;
	int first = hypot(x1 - x0, z1 - z0) < hypot(x2 - x0, z2 - z0);
	*x = first ? x1 : x2;
	*z = first ? z1 : z2;
}

static void test_hand(void)
{
	struct design d;
	struct rig r;
	struct chain c;
	struct arb_wheel w;
	double x, z, l = 250, h = 200, dz = 30, twist, ratio;

	/* The bar's axis through K along y, the lever 250 mm forward of it
	 * (forward is -x), the drop link 200 mm straight down to L on the
	 * upright; then the upright rises 30 mm. */
	if (design_of("preset peugeot405; set arb-carrier upright; point K 600 500 300; "
	              "point L0 350 500 300; point L 350 500 100", &d) < 0)
		return;
	lifted(&d.g, dz, &r, &c);
	arb_wheel(&r, &c, &w);
	tap_near(w.dz, 30, 1e-12, "hand: L rises 30 mm");
	tap_near(w.dz_ratio, 1, 1e-12, "hand: L rises 1 mm per mm");
	/* eq. 3-28: asin(30 / 250) = 0.1202899 rad = 6.892102 deg */
	tap_near(w.twist_eq, 6.892102, 1e-6, "hand: eq. 3-28 twist asin(30/250) = 6.8921 deg");
	/* exact: the lever end on the circle of radius 250 about K and at
	 * 200 mm from L (both in the plane y = 500, the lever's), in
	 * coordinates forward and up from K: L at (250, -170) */
	circles(l, h, l, dz - h, l, 0, &x, &z);
	twist = atan2(z, x) * DEG;
	tap_near(w.twist, twist, 1e-9, "hand: exact twist by two circles");
	tap_ok(twist > 0 && twist < 6.892102, "hand: the exact twist %.4f deg is + and below eq. 3-28's",
	       twist);
	tap_near(w.link, atan2(l - x, z - (dz - h)) * DEG, 1e-9, "hand: the link's lean");
	/* the rate: the lever end moves along the circle, the link keeps
	 * its length: d(twist)/d(dz) = (link . up) / (link . (lever end velocity)) */
	ratio = (z - (dz - h)) / ((x - l) * (-z) + (z - (dz - h)) * x) * DEG;
	tap_near(w.dtwist, ratio, 1e-9 * fabs(ratio), "hand: exact twist rate");
}

/* --- eq. 3-28 against the exact model: vertical link, small angles ------ */

static void test_vertical(const char *kind_text)
{
	char text[512];
	struct design d;
	struct rig r;
	struct steer_rig sr;
	struct charac c0, c1;
	struct roll_pose rp;
	double l = 180;

	/* L on the lower arm; L0 200 mm straight above it; K 180 mm ahead
	 * of L0 at its height: a horizontal lever square to a vertical link. */
	snprintf(text, sizeof text, "%s; point L 620 600 200; point L0 620 600 400; "
	         "point K 440 600 400", kind_text);
	if (design_of(text, &d) < 0 || !rig_of(&d, &r) || !at(&r, 0, 0, &c0)) {
		tap_ok(0, "vertical link: set up");
		return;
	}
	tap_near(arb_lever_length(&d.g), l, 1e-12, "l_effective from L0 and K");
	tap_near(c0.v[CH_ARB_LINK], 0, 1e-12, "the link is vertical at design");
	tap_near(c0.v[CH_ARB_TWIST_RATE], c0.v[CH_ARB_DZ_RATIO] / l * DEG, 1e-10,
	         "vertical link: the exact twist rate is eq. 3-28's at design");
	for (double t = -2; t <= 2; t += 4) {
		at(&r, t, 0, &c1);
		tap_ok(fabs(c1.v[CH_ARB_TWIST] - c1.v[CH_ARB_TWIST_EQ]) < 2e-3 * fabs(c1.v[CH_ARB_TWIST]),
		       "vertical link, travel %+g: eq. 3-28 %.5f within 0.2%% of exact %.5f deg", t,
		       c1.v[CH_ARB_TWIST_EQ], c1.v[CH_ARB_TWIST]);
	}
	if (!steer_rig_of(&d, &sr) || roll_solve(&sr, 0, 0, CM_ALL, NULL, &rp) != SOLVE_OK) {
		tap_ok(0, "vertical link: roll set up");
		return;
	}
	tap_near(rp.arb.ratio, rp.arb.ratio_eq, 1e-9 * fabs(rp.arb.ratio),
	         "vertical link: eq. 3-29's ratio is the exact one at zero roll");
	tap_ok(rp.arb.twist == 0 && rp.arb.twist_eq == 0, "no twist at zero roll");
	/* the roll ratio at zero roll by hand: each wheel moves W/2 per
	 * radian of roll, each lever turns arb_dtwist per mm, the twist is
	 * the difference of two opposite turns */
	tap_near(rp.arb.ratio, 2 * 0.5 * roll_width(&sr) * M_PI / 180 * c0.v[CH_ARB_TWIST_RATE],
	         1e-9 * fabs(rp.arb.ratio), "roll ratio at 0 = W arb_dtwist (per radian)");
	tap_near(rp.arb.roll_k, d.veh.arb_rate * rp.arb.ratio * rp.arb.ratio, 1e-9 * rp.arb.roll_k,
	         "roll stiffness = arb-rate x ratio^2");
	{
		struct arb_roll a;
		struct arb_wheel w;
		charac_arb(&c0, &w);
		arb_at_design(&r, &w, &a);
		tap_near(a.ratio, rp.arb.ratio, 1e-9 * fabs(a.ratio), "statics: the exact ratio at design is the roll's");
		tap_near(a.ratio_eq, rp.arb.ratio_eq, 1e-9 * fabs(a.ratio), "statics: eq. 3-29's at design is the roll's");
	}
}

/* --- the exact rates against central differences ------------------------ */

static void cd_check(const struct rig *r, double t, double rack, int id, int rate, const char *what)
{
	const double h = 1e-3;
	struct charac a, b, c;
	double cd;

	if (!at(r, t, rack, &c) || !at(r, t + h, rack, &a) || !at(r, t - h, rack, &b)) {
		tap_ok(0, "%s: poses at %g, %g solve", what, t, rack);
		return;
	}
	cd = (a.v[id] - b.v[id]) / (2 * h);
	tap_ok(fabs(c.v[rate] - cd) < 1e-6 * (1 + fabs(cd)), "%s at travel %g, rack %g: %s %.8f = CD %.8f",
	       what, t, rack, charac_info(rate)->name, c.v[rate], cd);
}

/* A preset and anti-roll bar and spring points near its suspension. */
struct subject { const char *name, *base, *points; };
static const struct subject subjects[] = {
	{ "macpherson", "preset peugeot405", "point L 560 620 190; point L0 560 590 390; "
	  "point K 390 560 370; point S 530 640 210; point S0 540 560 700" },
	{ "wishbone", "preset suv", "point L -20 -150 -185; point L0 -20 -180 15; "
	  "point K -190 -220 35; point S 0 -100 -170; point S0 0 -200 300" },
};

static void test_rates(const struct subject *sj)
{
	static const char *const carriers[] = { "arm", "upright" };
	char text[512];
	struct design d;
	struct rig r;

	for (int k = 0; k < 2; k++) {
		snprintf(text, sizeof text, "%s; set arb-carrier %s; set spring-carrier %s; %s",
		         sj->base, carriers[k], carriers[1 - k], sj->points);
		if (design_of(text, &d) < 0 || !rig_of(&d, &r)) {
			tap_ok(0, "%s: set up", sj->name);
			continue;
		}
		for (double t = -60; t <= 60; t += 40)
			for (double rack = -30; rack <= 30; rack += 30) {
				snprintf(text, sizeof text, "%s, L on the %s", sj->name, carriers[k]);
				cd_check(&r, t, rack, CH_ARB_DZ, CH_ARB_DZ_RATIO, text);
				cd_check(&r, t, rack, CH_ARB_TWIST, CH_ARB_TWIST_RATE, text);
				cd_check(&r, t, rack, CH_SPRING, CH_SPRING_RATIO, text);
			}
	}
}

static void test_roll_rates(const struct subject *sj)
{
	char text[512];
	struct design d;
	struct steer_rig sr;
	const double h = 1e-4;

	snprintf(text, sizeof text, "%s; %s", sj->base, sj->points);
	if (design_of(text, &d) < 0 || !steer_rig_of(&d, &sr)) {
		tap_ok(0, "%s: roll set up", sj->name);
		return;
	}
	for (double phi = -4; phi <= 4; phi += 2) {
		struct roll_pose a, b, c;
		if (roll_solve(&sr, phi, 0, CM_ALL, NULL, &c) != SOLVE_OK ||
		    roll_solve(&sr, phi + h, 0, CM_ALL, NULL, &a) != SOLVE_OK ||
		    roll_solve(&sr, phi - h, 0, CM_ALL, NULL, &b) != SOLVE_OK) {
			tap_ok(0, "%s: roll %g solves", sj->name, phi);
			continue;
		}
		tap_near(c.arb.ratio, (a.arb.twist - b.arb.twist) / (2 * h), 1e-6 * fabs(c.arb.ratio),
		         "roll: exact motion ratio = CD of the exact twist");
		tap_near(c.arb.ratio_eq, (a.arb.twist_eq - b.arb.twist_eq) / (2 * h),
		         1e-6 * fabs(c.arb.ratio_eq), "roll: eq. 3-29 ratio = CD of eq. 3-28's twist");
		tap_near(c.arb.twist, c.wheel[WHEEL_RIGHT].v[CH_ARB_TWIST] - c.wheel[WHEEL_LEFT].v[CH_ARB_TWIST],
		         1e-12, "roll: twist = right lever minus left lever");
		tap_ok(phi == 0 ? c.arb.twist == 0 : c.arb.twist * phi > 0,
		       "%s, roll %+g: twist %+.4f deg has the roll's sign", sj->name, phi, c.arb.twist);
	}
}

/* --- the MacPherson spring on the strut is the strut --------------------- */

static void test_strut_spring(void)
{
	struct design d;
	struct rig r;
	struct charac c;

	if (design_of("preset peugeot405; set spring-carrier strut; point S 525.478 583.66 403.968; "
	              "point S0 534.42 567.875 868.4", &d) < 0 || !rig_of(&d, &r))
		return;
	for (double t = -80; t <= 80; t += 40)
		for (double rack = -40; rack <= 40; rack += 40) {
			if (!at(&r, t, rack, &c)) {
				tap_ok(0, "strut spring: pose %g %g", t, rack);
				continue;
			}
			tap_near(c.v[CH_SPRING], c.v[CH_STRUT], 1e-9, "spring C-C0 = strut length");
			tap_near(c.v[CH_SPRING_RATIO], c.v[CH_STRUT_RATIO], 1e-9, "spring ratio = strut ratio");
			tap_near(c.v[CH_WHEEL_RATE], d.veh.spring_rate * c.v[CH_STRUT_RATIO] * c.v[CH_STRUT_RATIO],
			         1e-7, "wheel rate = spring-rate x strut_ratio^2");
		}
}

/* --- designs without the points ---------------------------------------- */

static void test_absent(void)
{
	static const int ids[] = { CH_ARB_DZ, CH_ARB_DZ_RATIO, CH_ARB_TWIST_EQ, CH_ARB_TWIST,
	                           CH_ARB_TWIST_RATE, CH_ARB_LINK, CH_SPRING, CH_SPRING_RATIO,
	                           CH_WHEEL_RATE };
	struct design d;
	struct rig r;
	struct charac c;
	int none = 1, only_dz = 1;

	if (design_of("preset peugeot405", &d) < 0 || !rig_of(&d, &r) || !at(&r, 20, 10, &c))
		return;
	for (size_t i = 0; i < sizeof ids / sizeof ids[0]; i++)
		none &= isnan(c.v[ids[i]]);
	tap_ok(none, "no accessory points: no accessory characteristic");
	tap_ok(isnan(arb_lever_length(&d.g)), "no L0, K or arb-lever: l_effective not defined");
	if (design_of("preset peugeot405; point L 560 620 190", &d) < 0 || !rig_of(&d, &r) ||
	    !at(&r, 20, 10, &c))
		return;
	for (size_t i = 0; i < sizeof ids / sizeof ids[0]; i++)
		only_dz &= (ids[i] == CH_ARB_DZ || ids[i] == CH_ARB_DZ_RATIO) != isnan(c.v[ids[i]]);
	tap_ok(only_dz, "L alone: the attachment's movement, no twist");
	if (design_of("preset peugeot405; point L 560 620 190; set arb-lever 200", &d) < 0 ||
	    !rig_of(&d, &r) || !at(&r, 20, 10, &c))
		return;
	tap_near(c.v[CH_ARB_TWIST_EQ], asin(c.v[CH_ARB_DZ] / 200) * DEG, 1e-12,
	         "L and arb-lever: eq. 3-28's twist");
	tap_ok(isnan(c.v[CH_ARB_TWIST]), "L and arb-lever: no exact twist without L0 and K");
}

/* --- the metrics (constraint operands) are the values at design -------- */

static void test_metrics(const struct subject *sj)
{
	char text[512];
	struct design d;
	struct rig r;
	struct charac c;
	struct arb_wheel w;
	struct arb_roll a;
	double m[MT_COUNT];
	const char *why = NULL;
	int bad;

	snprintf(text, sizeof text, "%s; %s", sj->base, sj->points);
	if (design_of(text, &d) < 0 || !rig_of(&d, &r) || !at(&r, 0, 0, &c))
		return;
	charac_arb(&c, &w);
	arb_at_design(&r, &w, &a);
	bad = metric_eval(&d, METRIC_ACCESSORY, m, &why);
	tap_ok(bad == 0 && m[MT_ARB_DZ_RATIO] == c.v[CH_ARB_DZ_RATIO] &&
	       m[MT_ARB_DTWIST] == c.v[CH_ARB_TWIST_RATE] && m[MT_SPRING_RATIO] == c.v[CH_SPRING_RATIO] &&
	       m[MT_WHEEL_RATE] == c.v[CH_WHEEL_RATE] && m[MT_ARB_RATIO] == a.ratio &&
	       m[MT_ARB_RATIO_EQ] == a.ratio_eq && m[MT_ARB_ROLL_K] == a.roll_k &&
	       m[MT_ARB_ROLL_K_EQ] == a.roll_k_eq,
	       "%s: the accessories' metrics are their values at design (%d NaN)", sj->name, bad);
	design_of(sj->base, &d);
	bad = metric_eval(&d, METRIC_ACCESSORY, m, &why);
	tap_ok(bad == __builtin_popcountl(METRIC_ACCESSORY) && why != NULL,
	       "%s without the points: every accessory metric NaN, with a reason (%s)", sj->name,
	       why ? why : "none");
	bad = metric_eval(&d, METRIC_ALL, m, &why);
	tap_ok(bad == 0, "%s without the points: METRIC_ALL has no NaN (%d)", sj->name, bad);
}

int main(void)
{
	test_hand();
	test_vertical("preset peugeot405");
	test_vertical("preset peugeot405; type wishbone");
	for (size_t i = 0; i < sizeof subjects / sizeof subjects[0]; i++) {
		test_rates(&subjects[i]);
		test_roll_rates(&subjects[i]);
		test_metrics(&subjects[i]);
	}
	test_strut_spring();
	test_absent();
	return tap_done();
}
