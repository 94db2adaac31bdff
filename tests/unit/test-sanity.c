/* test-sanity.c - the plausibility checks (sanity.c) on hand-built designs.
 *
 * The Peugeot 405 strut (thesis Table 1) and the SUV wishbone, typed in
 * here, give no warning.  Each check is then triggered by moving one or
 * two points as a new user might, and its warning is compared with a hand
 * calculation: caster and KPI from the axis A-C0 in side and front view,
 * the scrub radius from where that axis meets the ground, the wheel
 * centre's inboard distance, the ground clearance of A, and a tie rod laid
 * through the axis (lever 0).  Every warning names its points. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine.h"
#include "tap.h"

#define DEG (M_PI / 180)
#define BIT(p) (1u << (p))

static void mac405(struct geom *g)
{
	geom_init(g);
	g->kind = GEOM_MACPHERSON;
	g->frame.fwd = -1;
	g->frame.out = 1;
	g->frame.side = SIDE_RIGHT;
	g->radius = 300;
	geom_set_point(g, PT_A, v3(503.46, 687.25, 191.5));
	geom_set_point(g, PT_B, v3(639.178, 664.471, 292.165));
	geom_set_point(g, PT_C, v3(525.478, 583.66, 403.968));
	geom_set_point(g, PT_C0, v3(534.42, 567.875, 868.4));
	geom_set_point(g, PT_D, v3(789.02, 379.5, 259.37));
	geom_set_point(g, PT_E, v3(501.17, 379, 243.67));
	geom_set_point(g, PT_B0, v3(670.85, 312.5, 341));
	geom_set_point(g, PT_P, v3(509.23, 748.94, 279.66));
}

static void suv(struct geom *g)
{
	geom_init(g);
	g->kind = GEOM_WISHBONE;
	g->frame.fwd = 1;
	g->frame.out = 1;
	g->frame.side = SIDE_LEFT;
	g->radius = 400;
	geom_set_point(g, PT_A, v3(9.8, -10, -187));
	geom_set_point(g, PT_B, v3(150, -48.39, 11.31));
	geom_set_point(g, PT_C, v3(-11, -65.77, 210));
	geom_set_point(g, PT_C0, v3(-11, -356.77, 160));
	geom_set_point(g, PT_D, v3(-250, -410, -187));
	geom_set_point(g, PT_E, v3(150, -410, -187));
	geom_set_point(g, PT_B0, v3(190, -451.56, 4.11));
	geom_set_point(g, PT_P, v3(0, 0, 0));
}

/* The warning of check id among w[0..n), or NULL. */
static const struct sanity_warning *find(const struct sanity_warning *w, size_t n, int id)
{
	for (size_t i = 0; i < n; i++)
		if ((int)w[i].id == id)
			return &w[i];
	return NULL;
}

/* Check id fired, naming exactly the points want and the words in text. */
static const struct sanity_warning *expect(const struct geom *g, int id, unsigned want,
                                           const char *text, const char *what)
{
	static struct sanity_warning w[SANITY_MAX];
	size_t n = sanity_run(g, w);
	const struct sanity_warning *x = find(w, n, id);

	tap_ok(x != NULL, "%s: check %s warns (%zu warnings)", what, sanity_info(id)->name, n);
	if (!x)
		return NULL;
	tap_ok(x->points == want, "%s: the warning names its points (mask %#x, want %#x)", what,
	       x->points, want);
	tap_ok(strstr(x->text, text) != NULL, "%s: '%s' says '%s'", what, x->text, text);
	return x;
}

static void none(const struct geom *g, const char *what)
{
	struct sanity_warning w[SANITY_MAX];
	size_t n = sanity_run(g, w);

	tap_ok(n == 0, "%s: no warning (%s)", what, n ? w[0].text : "none");
}

/* Where the axis through a and c meets the plane z = zg, less x of the
 * contact patch at (px, py, zg): scrub across a wheel whose spin axis is y. */
static double scrub_by_hand(vec3 a, vec3 c, vec3 p, double radius)
{
	double zg = p.z - radius, t = (zg - a.z) / (c.z - a.z);
	return p.y - (a.y + t * (c.y - a.y));
}

static void steering_axis_checks(void)
{
	struct geom g;
	const struct sanity_warning *x;
	double dz;

	mac405(&g);
	g.pt[PT_A].z = 900; /* issue 17: "caster 135.6 deg, scrub 3538 mm, status ok" */
	expect(&g, SAN_JOINT_ORDER, BIT(PT_A) | BIT(PT_C0), "A (z 900.0 mm) is above", "A above C0");
	x = expect(&g, SAN_CASTER, BIT(PT_A) | BIT(PT_C0), "caster 135.6 deg", "A above C0");
	if (x) /* forward is -x: caster atan2(dx, dz) of A -> C0 */
		tap_near(x->value, atan2(534.42 - 503.46, 868.4 - 900) / DEG, 1e-9, "caster by hand");
	x = expect(&g, SAN_KPI, BIT(PT_A) | BIT(PT_C0), "kingpin inclination 104.8 deg", "A above C0");
	if (x) /* outward is +y: KPI atan2(-dy, dz) */
		tap_near(x->value, atan2(-(567.875 - 687.25), 868.4 - 900) / DEG, 1e-9, "KPI by hand");
	expect(&g, SAN_SCRUB, BIT(PT_A) | BIT(PT_C0) | BIT(PT_P), "3538.4 mm is larger than the wheel radius 300.0",
	       "A above C0");

	mac405(&g); /* caster 20 deg: C0 rearward (+x) by tan 20 deg of the height */
	dz = g.pt[PT_C0].z - g.pt[PT_A].z;
	g.pt[PT_C0].x = g.pt[PT_A].x + tan(20 * DEG) * dz;
	x = expect(&g, SAN_CASTER, BIT(PT_A) | BIT(PT_C0), "outside the plausible -5 .. 15 deg", "caster 20");
	if (x)
		tap_near(x->value, 20, 1e-9, "caster 20 deg by hand");
	g.pt[PT_C0].x = g.pt[PT_A].x - tan(8 * DEG) * dz;
	x = expect(&g, SAN_CASTER, BIT(PT_A) | BIT(PT_C0), "caster -8.0 deg", "caster -8");
	if (x)
		tap_near(x->value, -8, 1e-9, "caster -8 deg by hand");

	mac405(&g); /* KPI 25 deg: C0 inboard (-y) by tan 25 deg of the height */
	g.pt[PT_C0].y = g.pt[PT_A].y - tan(25 * DEG) * dz;
	x = expect(&g, SAN_KPI, BIT(PT_A) | BIT(PT_C0), "kingpin inclination 25.0 deg", "KPI 25");
	if (x)
		tap_near(x->value, 25, 1e-9, "KPI 25 deg by hand");

	mac405(&g); /* the wheel 400 mm further out on a longer spindle: scrub beyond R */
	g.pt[PT_P].y += 400;
	x = expect(&g, SAN_SCRUB, BIT(PT_A) | BIT(PT_C0) | BIT(PT_P), "larger than the wheel radius 300.0 mm",
	           "P 400 mm out");
	if (x)
		tap_near(x->value, scrub_by_hand(g.pt[PT_A], g.pt[PT_C0], g.pt[PT_P], 300), 1e-6,
		         "scrub by hand (axis A-C0 meets the ground)");
	mac405(&g);
	tap_near(scrub_by_hand(g.pt[PT_A], g.pt[PT_C0], g.pt[PT_P], 300), 24.331, 1e-3,
	         "the hand scrub agrees with show statics for the 405 (24.331 mm)");
}

static void point_checks(void)
{
	struct geom g;
	const struct sanity_warning *x;

	suv(&g); /* wishbone: the upper end of the axis is the upper ball joint C */
	g.pt[PT_A].z = 250;
	expect(&g, SAN_JOINT_ORDER, BIT(PT_A) | BIT(PT_C), "steering axis C (z 210.0 mm)", "SUV, A above C");

	mac405(&g); /* ground at P.z - R = -20.34 */
	g.pt[PT_A].z = -40;
	x = expect(&g, SAN_JOINT_GROUND, BIT(PT_A) | BIT(PT_P), "below the ground", "A at z -40");
	if (x)
		tap_near(x->value, 279.66 - 300 + 40, 1e-9, "A's depth below the ground by hand");

	mac405(&g); /* D 11.06 mm outboard of the wheel centre */
	g.pt[PT_D].y = 760;
	x = expect(&g, SAN_WHEEL_INBOARD, BIT(PT_P) | BIT(PT_D), "P is 11.1 mm inboard of the chassis pivot D",
	           "D outboard of P");
	if (x)
		tap_near(x->value, 760 - 748.94, 1e-9, "inboard distance by hand");
	mac405(&g); /* P pulled in past the strut top mount */
	g.pt[PT_P].y = 370;
	x = expect(&g, SAN_WHEEL_INBOARD, BIT(PT_P) | BIT(PT_C0), "inboard of the chassis pivot C0",
	           "P inboard of C0");
	if (x)
		tap_near(x->value, 567.875 - 370, 1e-9, "inboard distance to C0 by hand");
	suv(&g); /* outward is +y in the SUV's frame too, from its centre plane */
	g.pt[PT_P].y = -380;
	x = expect(&g, SAN_WHEEL_INBOARD, BIT(PT_P) | BIT(PT_C0), "P is 23.2 mm inboard of the chassis pivot C0",
	           "SUV, P at y -380");
	if (x)
		tap_near(x->value, -356.77 + 380, 1e-9, "SUV inboard distance by hand");
}

/* B on the line from B0 through a point of the axis A-C0, beyond it. */
static void tie_rod_check(void)
{
	struct geom g;
	const struct sanity_warning *x;
	vec3 a, c, b0, on, b, k, u;
	double lever;

	mac405(&g);
	a = g.pt[PT_A];
	c = g.pt[PT_C0];
	b0 = g.pt[PT_B0];
	b = g.pt[PT_B];
	k = v3_unit(v3_sub(c, a));
	u = v3_unit(v3_sub(b, b0));
	lever = fabs(v3_dot(k, v3_cross(v3_sub(b, a), u)));
	tap_ok(lever > 20, "the 405's tie rod has a lever of %.1f mm about its axis", lever);
	on = v3_add(a, v3_scale(v3_sub(c, a), 0.2));
	geom_set_point(&g, PT_B, v3_add(b0, v3_scale(v3_sub(on, b0), 1.15)));
	x = expect(&g, SAN_TIE_ROD_AXIS, BIT(PT_B) | BIT(PT_B0) | BIT(PT_A) | BIT(PT_C0),
	           "tie rod B0-B passes 0.0 mm from the steering axis A-C0", "tie rod through the axis");
	if (x)
		tap_near(x->value, 0, 1e-9, "its lever is 0");
}

/* help/check.txt (under $srcdir) names every check with its thresholds. */
static void help_lists_checks(void)
{
	const char *dir = getenv("srcdir");
	char path[4096], text[16384], want[64];
	FILE *f;
	size_t n = 0;

	snprintf(path, sizeof path, "%s/help/check.txt", dir ? dir : ".");
	f = fopen(path, "r");
	if (f) {
		n = fread(text, 1, sizeof text - 1, f);
		fclose(f);
	}
	text[n] = '\0';
	tap_ok(n > 0, "%s can be read", path);
	for (int i = 0; i < SAN_COUNT; i++) {
		const struct sanity_info *in = sanity_info(i);
		snprintf(want, sizeof want, "\n  %s ", in->name);
		tap_ok(strstr(text, want) != NULL, "help check describes %s", in->name);
		if (in->hi > in->lo)
			snprintf(want, sizeof want, "%g .. %g deg", in->lo, in->hi);
		else if (in->lo > 0)
			snprintf(want, sizeof want, "within %g mm", in->lo);
		else
			continue;
		tap_ok(strstr(text, want) != NULL, "help check gives %s's threshold '%s'", in->name, want);
	}
}

/* sanity_axis_top is the solver's upper axis point Q at design. */
static void axis_top_is_q(const struct geom *g, const char *what)
{
	struct rig r;
	struct pose p;
	struct vehicle v;
	int top = sanity_axis_top(g->kind);

	vehicle_init(&v);
	tap_ok(solve_setup(&r, g, &v, NULL) == SOLVE_OK && solve_pose(&r, 0, 0, NULL, &p) == SOLVE_OK &&
	       top >= 0 && v3_dist(p.c.Q, g->pt[top]) < 1e-9,
	       "%s: the axis top %s is the solver's Q", what, geom_point_name(top));
}

int main(void)
{
	struct geom g;
	struct sanity_warning w[SANITY_MAX];

	mac405(&g);
	none(&g, "the Peugeot 405 strut");
	axis_top_is_q(&g, "the 405 strut");
	suv(&g);
	none(&g, "the SUV wishbone");
	axis_top_is_q(&g, "the SUV wishbone");
	geom_clear_point(&g, PT_B);
	tap_ok(sanity_run(&g, w) == 0, "an incomplete design is not checked (kind_check says why)");
	for (int i = 0; i < SAN_COUNT; i++)
		tap_ok(sanity_info(i) && *sanity_info(i)->name && *sanity_info(i)->what,
		       "check %d has a name and a description", i);
	tap_ok(sanity_info(SAN_COUNT) == NULL && sanity_info(-1) == NULL, "no check beyond the table");
	steering_axis_checks();
	point_checks();
	tie_rod_check();
	help_lists_checks();
	return tap_done();
}
