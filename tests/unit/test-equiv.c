/* test-equiv.c - the other topology built as an equivalent design.
 *
 * On every preset, to every other kind whose registry entry can build
 * its equivalent (.equiv), and back again when the preset's kind can be
 * built too: the built upper link satisfies its velocity
 * constraints under the source's motion (checked here by hand from the
 * constraint definitions), the two mechanisms' solved velocity states
 * agree to 1e-9, central differences of both solved mechanisms agree,
 * the steering axis is one line, the statics of the axis agree, a second-
 * order quantity differs, and every pose of the travel x rack grid either
 * holds its joints (checked here from the link lengths) or carries a
 * status.  Presets are read through the program's own loader. */
#include <math.h>
#include <string.h>

#include "engine.h"
#include "preset-load.h"
#include "tap.h"

/* The equivalence is the wheel's alone: any car serves, the default one. */
static struct vehicle veh;

static int load_geom(const char *name, struct geom *g)
{
	struct design d;
	int rc = preset_load(name, &d);
	*g = d.g;
	return rc;
}

static int design_state(const struct geom *g, struct rig *r, struct pose *p, struct vstate *s)
{
	return solve_setup(r, g, &veh, NULL) == SOLVE_OK && solve_pose(r, 0, 0, NULL, p) == SOLVE_OK &&
	       vel_state(&p->c, s);
}

static double line_dist(vec3 x, vec3 q, vec3 k)
{
	vec3 d = v3_sub(x, q);
	return v3_norm(v3_sub(d, v3_scale(k, v3_dot(d, k))));
}

/* Each kind's own link, checked here independently of the solver and of
 * the construction: the built link under the source's velocity state s
 * (relative: 0 when it moves with the source's upright), and its joint
 * at a solved pose c of the built design b (mm). */
struct equiv_test {
	double (*moves)(const struct geom *b, const struct vstate *s);
	double (*joint)(const struct geom *b, const struct chain *c);
};

/* A wishbone: C's velocity is normal to the pivot axis and to the arm. */
static double dw_moves(const struct geom *b, const struct vstate *s)
{
	const vec3 *p = b->pt;
	vec3 v = vel_point(s, p[PT_C]), e = v3_unit(v3_sub(p[PT_G], p[PT_F]));
	vec3 foot = v3_axpy(p[PT_F], v3_dot(v3_sub(p[PT_C], p[PT_F]), e), e);
	return fmax(fabs(v3_dot(v, e)), fabs(v3_dot(v, v3_unit(v3_sub(p[PT_C], foot))))) / v3_norm(v);
}

/* A wishbone: C stays on its circle about F-G. */
static double dw_joint(const struct geom *b, const struct chain *c)
{
	const vec3 *p = b->pt;
	vec3 f = p[PT_F], u = v3_unit(v3_sub(p[PT_G], f));
	return fmax(fabs(line_dist(c->C, f, u) - line_dist(p[PT_C], f, u)),
	            fabs(v3_dot(v3_sub(c->C, p[PT_C]), u)));
}

/* A strut: the upright point at C0 moves along the strut axis C-C0. */
static double mac_moves(const struct geom *b, const struct vstate *s)
{
	const vec3 *p = b->pt;
	vec3 v = vel_point(s, p[PT_C0]), u = v3_unit(v3_sub(p[PT_C0], p[PT_C]));
	return v3_norm(v3_cross(v, u)) / v3_norm(v);
}

/* A strut: C0 stays on the strut axis through C, turned with the upright. */
static double mac_joint(const struct geom *b, const struct chain *c)
{
	const vec3 *p = b->pt;
	vec3 u = m3_apply(c->M, v3_unit(v3_sub(p[PT_C0], p[PT_C])));
	return line_dist(p[PT_C0], c->C, u);
}

/* A five-link built paired: C's velocity is normal to both upper rods. */
static double ml_moves(const struct geom *b, const struct vstate *s)
{
	const vec3 *p = b->pt;
	vec3 v = vel_point(s, p[PT_C]);
	return fmax(fabs(v3_dot(v, v3_unit(v3_sub(p[PT_C], p[PT_F])))),
	            fabs(v3_dot(v, v3_unit(v3_sub(p[PT_C], p[PT_G]))))) / v3_norm(v);
}

/* A five-link: the upper rods keep their lengths. */
static double ml_joint(const struct geom *b, const struct chain *c)
{
	const vec3 *p = b->pt;
	return fmax(fabs(v3_dist(c->C, p[PT_F]) - v3_dist(p[PT_C], p[PT_F])),
	            fabs(v3_dist(c->C, p[PT_G]) - v3_dist(p[PT_C], p[PT_G])));
}

/* A kind that can be built (.equiv) needs its check here; test_equiv_tests
 * says so. */
static const struct equiv_test equiv_tests[GEOM_NKINDS] = {
	[GEOM_MACPHERSON] = { mac_moves, mac_joint },
	[GEOM_WISHBONE] = { dw_moves, dw_joint },
	[GEOM_FIVELINK] = { ml_moves, ml_joint },
};

static int buildable(int k) { return kind_get((enum geom_kind)k)->equiv != NULL; }

static void test_equiv_tests(void)
{
	for (int k = 0; k < GEOM_NKINDS; k++)
		if (buildable(k))
			tap_ok(equiv_tests[k].moves && equiv_tests[k].joint,
			       "%s: the test has an independent check of its built link",
			       kind_name((enum geom_kind)k));
}

static double link_violation(const struct geom *b, const struct vstate *s)
{
	return equiv_tests[b->kind].moves ? equiv_tests[b->kind].moves(b, s) : INFINITY;
}

/* d P / d travel by central differences of solved poses (h = 0.01 mm). */
static vec3 fd_wheel_centre(const struct rig *r)
{
	const double h = 1e-2;
	struct pose a, b;
	if (solve_pose(r, h, 0, NULL, &a) != SOLVE_OK || solve_pose(r, -h, 0, NULL, &b) != SOLVE_OK)
		return v3(NAN, NAN, NAN);
	return v3_scale(v3_sub(a.c.P, b.c.P), 0.5 / h);
}

static void check_pair(const char *label, const struct geom *a, const struct geom *b)
{
	struct rig ra, rb;
	struct pose pa, pb;
	struct vstate sa, sb;
	struct charac ca, cb;
	int ids[CH_COUNT], n = charac_list(CF_EQUIV, ids), worst = -1;
	double e = 0, top;

	if (!design_state(a, &ra, &pa, &sa) || !design_state(b, &rb, &pb, &sb)) {
		tap_ok(0, "%s: both designs solve at design", label);
		return;
	}
	tap_ok(link_violation(b, &sa) < 1e-12, "%s: the built link moves with the source's upright (%.1e)",
	       label, link_violation(b, &sa));
	tap_ok(v3_dist(sa.w, sb.w) <= 1e-9 * v3_norm(sa.w),
	       "%s: angular velocity per mm agrees (rel %.1e)", label,
	       v3_dist(sa.w, sb.w) / v3_norm(sa.w));
	tap_ok(v3_dist(sa.vP, sb.vP) <= 1e-9 * v3_norm(sa.vP),
	       "%s: wheel-centre velocity per mm agrees (rel %.1e)", label,
	       v3_dist(sa.vP, sb.vP) / v3_norm(sa.vP));
	tap_ok(v3_dist(sa.vT, sb.vT) <= 1e-9 * v3_norm(sa.vT),
	       "%s: contact-patch point velocity agrees (rel %.1e)", label,
	       v3_dist(sa.vT, sb.vT) / v3_norm(sa.vT));
	/* a second method: central differences of each solved mechanism */
	tap_ok(v3_dist(fd_wheel_centre(&ra), fd_wheel_centre(&rb)) < 1e-6,
	       "%s: d(wheel centre)/d(travel) by central differences agrees (%.1e)", label,
	       v3_dist(fd_wheel_centre(&ra), fd_wheel_centre(&rb)));
	top = 600;
	e = fmax(line_dist(pb.c.A, pa.c.A, pa.c.k),
	         line_dist(v3_axpy(pb.c.A, top, pb.c.k), pa.c.A, pa.c.k));
	tap_ok(e <= 1e-9, "%s: the steering axis is the same line (%.1e mm)", label, e);
	charac_compute(&ra, &pa, CM_ALL, &ca);
	charac_compute(&rb, &pb, CM_ALL, &cb);
	/* what the table says the construction matches (CF_EQUIV, the rows of
	 * compare topology): to 1e-9, relative beyond 1 (mm, deg, %) */
	e = 0;
	for (int i = 0; i < n; i++) {
		double u = ca.v[ids[i]], w = cb.v[ids[i]];
		double d = u == w ? 0 : fabs(u - w) / fmax(1, fabs(u));
		if (!(d <= e)) {
			e = d;
			worst = ids[i];
		}
	}
	tap_ok(n >= 12 && e <= 1e-9, "%s: the %d characteristics matched at design agree (%.1e%s%s)",
	       label, n, e, worst >= 0 ? ", worst " : "", worst >= 0 ? charac_info(worst)->name : "");
}

/* b's built points, where a has them too (three at least), are a's: the
 * construction came back to the source's own (a design it built itself,
 * of a kind whose points mean the same: the wishbone and the paired
 * five-link, both with the upper arm C, F, G). */
static int same_points(const struct geom *a, const struct geom *b)
{
	unsigned built = kind_get(b->kind)->own;
	int n = 0;
	for (int i = 0; i < PT_COUNT; i++)
		if ((built & (1u << i)) && geom_has(b, i) && geom_has(a, i)) {
			if (v3_dist(a->pt[i], b->pt[i]) > 1e-9)
				return 0;
			n++;
		}
	return n >= 3;
}

/* Camber at +-80 mm: second order, so the construction is no copy; or,
 * where it came back to the source's own points, the same mechanism,
 * so the same camber. */
static void check_second_order(const char *label, const struct geom *a, const struct geom *b)
{
	struct rig ra, rb;
	double d = 0;
	int same = same_points(a, b);

	solve_setup(&ra, a, &veh, NULL);
	solve_setup(&rb, b, &veh, NULL);
	for (int sgn = -1; sgn <= 1; sgn += 2) {
		struct pose pa, pb;
		struct charac ca, cb;
		if (charac_solve(&ra, sgn * 80.0, 0, CM_ALL, NULL, &pa, &ca) != SOLVE_OK ||
		    charac_solve(&rb, sgn * 80.0, 0, CM_ALL, NULL, &pb, &cb) != SOLVE_OK)
			continue;
		d = fmax(d, fabs(ca.v[CH_CAMBER] - cb.v[CH_CAMBER]));
	}
	if (same)
		tap_ok(d <= 1e-9, "%s: the source's own points again, the same camber at +-80 mm (%.1e deg)",
		       label, d);
	else
		tap_ok(d > 1e-3, "%s: camber at +-80 mm differs (%.4f deg)", label, d);
}

/* Joints of the built design over its travel x rack grid, from the link
 * lengths at design: every pose holds them to 1e-9 mm or has a status. */
static void check_grid(const char *label, const struct geom *b)
{
	struct rig r;
	const vec3 *p = b->pt;
	double lad = v3_dist(p[PT_A], p[PT_D]), lae = v3_dist(p[PT_A], p[PT_E]);
	double ltie = v3_dist(p[PT_B], p[PT_B0]), e = 0;
	int ok = 0, failed = 0;

	if (solve_setup(&r, b, &veh, NULL) != SOLVE_OK) {
		tap_ok(0, "%s: the built design solves", label);
		return;
	}
	for (double q = -60; q <= 60; q += 10)
		for (double t = -100; t <= 100; t += 10) {
			struct pose ps;
			const struct chain *c = &ps.c;
			vec3 b0 = v3_axpy(p[PT_B0], q, v3(0, 1, 0));
			if (solve_pose(&r, t, q, NULL, &ps) != SOLVE_OK) {
				failed += ps.status < SOLVE_NSTATUS && *solve_reason(ps.status) ? 1 : 1000;
				continue;
			}
			ok++;
			e = fmax(e, fabs(v3_dist(c->A, p[PT_D]) - lad));
			e = fmax(e, fabs(v3_dist(c->A, p[PT_E]) - lae));
			e = fmax(e, fabs(v3_dist(c->B, b0) - ltie));
			e = fmax(e, fabs(v3_dist(c->A, c->C) - v3_dist(p[PT_A], p[PT_C])));
			e = fmax(e, equiv_tests[b->kind].joint ? equiv_tests[b->kind].joint(b, c)
			                                         : INFINITY);
		}
	tap_ok(ok > 0 && failed < 1000 && e <= 1e-9,
	       "%s: %d poses hold their joints (%.1e mm), %d carry a status", label, ok, e, failed);
}

/* Build kind `to` from a under label; check it; 0 if it could not be built. */
static int one_way(const char *label, const struct geom *a, enum geom_kind to, struct geom *b)
{
	struct equiv_spec sp;
	struct equiv_check chk;
	const char *why;

	equiv_spec_init(&sp);
	why = equiv_build(a, to, &sp, b, &chk);
	tap_ok(!why, "%s: built (%s)", label, why ? why : "ok");
	if (why)
		return 0;
	check_pair(label, a, b);
	check_second_order(label, a, b);
	check_grid(label, b);
	return 1;
}

/* The parts the built kinds share, as the test reads a design: a tie
 * rod B0-B and a lower arm D-E-A (no split lower link to A2). */
static int has_lower_arm(const struct geom *g)
{
	const int need[] = { PT_A, PT_B, PT_B0, PT_D, PT_E };
	for (size_t i = 0; i < sizeof need / sizeof need[0]; i++)
		if (!kind_requires(g->kind, need[i]))
			return 0;
	return !geom_has(g, PT_A2);
}

/* A design without them: every build is refused, with that reason. */
static void refused(const char *name, const struct geom *a)
{
	struct equiv_spec sp;
	struct equiv_check chk;
	struct geom b;
	int ok = 1;

	equiv_spec_init(&sp);
	for (int to = 0; to < GEOM_NKINDS; to++) {
		const char *why;
		if (to == (int)a->kind || !buildable(to))
			continue;
		why = equiv_build(a, (enum geom_kind)to, &sp, &b, &chk);
		ok = ok && why && strstr(why, "no lower arm");
	}
	tap_ok(ok, "%s: no lower arm and tie rod to share: every build is refused, saying so", name);
}

/* Every preset to every other kind that can be built, and back to the
 * preset's own kind when it can be built too; every buildable kind is
 * built from some preset. */
static void test_presets(void)
{
	size_t n;
	const struct preset *t = preset_table(&n);
	int built[GEOM_NKINDS] = { 0 };

	for (size_t i = 0; i < n; i++) {
		struct geom a, b, c;
		char label[128];
		if (load_geom(t[i].name, &a) != 0 || kind_check(&a)) {
			tap_ok(0, "%s loads", t[i].name);
			continue;
		}
		if (!has_lower_arm(&a)) {
			refused(t[i].name, &a);
			continue;
		}
		for (int to = 0; to < GEOM_NKINDS; to++) {
			const char *name = kind_name((enum geom_kind)to);
			if (to == (int)a.kind || !buildable(to))
				continue;
			snprintf(label, sizeof label, "%s -> %s", t[i].name, name);
			if (!one_way(label, &a, (enum geom_kind)to, &b))
				continue;
			built[to]++;
			if (!buildable((int)a.kind))
				continue;
			snprintf(label, sizeof label, "%s -> %s -> back", t[i].name, name);
			if (one_way(label, &b, a.kind, &c))
				built[a.kind]++;
		}
	}
	for (int k = 0; k < GEOM_NKINDS; k++)
		if (buildable(k))
			tap_ok(built[k] > 0, "%s: built from the presets %d times", kind_name((enum geom_kind)k),
			       built[k]);
}

/* The free choices move the built points and keep the velocity state. */
static void test_free_choices(void)
{
	struct geom a, b1, b2, s1, s2;
	struct equiv_spec sp;
	struct equiv_check chk;

	load_geom("peugeot405", &a);
	equiv_spec_init(&sp);
	sp.upper = 200;
	sp.arm = 250;
	equiv_build(&a, GEOM_WISHBONE, &sp, &b1, &chk);
	sp.sweep = 15;
	tap_ok(!equiv_build(&a, GEOM_WISHBONE, &sp, &b2, &chk), "405: wishbone with the free choices set");
	tap_near(b2.pt[PT_C].z - a.pt[PT_P].z, 200, 1e-9, "equiv-upper puts C 200 mm above the wheel centre");
	tap_near(line_dist(b2.pt[PT_C], b2.pt[PT_F], v3_unit(v3_sub(b2.pt[PT_G], b2.pt[PT_F]))), 250,
	         1e-9, "equiv-arm: C 250 mm from the pivot axis");
	tap_near(acos(v3_dot(v3_unit(v3_sub(b2.pt[PT_G], b2.pt[PT_F])),
	                     v3_unit(v3_sub(b1.pt[PT_G], b1.pt[PT_F])))) * 180 / M_PI,
	         15, 1e-6, "equiv-sweep turns the pivot axis by 15 deg in its plane");
	check_pair("405 -> wishbone, set choices", &a, &b2);
	equiv_spec_init(&sp);
	load_geom("suv", &a);
	equiv_build(&a, GEOM_MACPHERSON, &sp, &s1, &chk);
	tap_near(s1.pt[PT_C0].z - a.pt[PT_P].z, 2 * a.radius, 1e-9, "suv -> strut: top mount two radii up by default");
	sp.mount = 500;
	tap_ok(!equiv_build(&a, GEOM_MACPHERSON, &sp, &s2, &chk), "suv -> strut, mount 500");
	tap_near(s2.pt[PT_C0].z - a.pt[PT_P].z, 500, 1e-9, "equiv-mount puts C0 500 mm above the wheel centre");
	check_pair("suv -> strut, mount 500", &a, &s2);
	/* a source that does not solve at design: refused with its reason */
	load_geom("peugeot405", &a);
	geom_set_point(&a, PT_C0, a.pt[PT_C]);
	{
		const char *why = equiv_build(&a, GEOM_WISHBONE, &sp, &b1, &chk);
		tap_ok(why && strstr(why, "coincide"), "an unsolvable source is refused: %s", why ? why : "(built)");
	}
}

int main(void)
{
	vehicle_init(&veh);
	test_equiv_tests();
	test_presets();
	test_free_choices();
	return tap_done();
}
