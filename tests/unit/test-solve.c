/* test-solve.c - unit tests of the kinematic engine (links the engine only).
 *
 * Every check compares the solver with something computed here: rigid
 * distances and joint constraints rebuilt from the solved points, a
 * Gauss-Newton solve on distance constraints between point coordinates,
 * the statics worked by hand, and mirror symmetry. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine.h"
#include "preset-load.h"
#include "arm.h"
#include "tap.h"

#define DEG (180.0 / M_PI)
static const int body[] = { PT_A, PT_B, PT_C, PT_P };

static double urand(double lo, double hi)
{
	return lo + (hi - lo) * ((double)rand() / RAND_MAX);
}

/* The car of the preset load_rig read last (the default one before). */
static struct vehicle veh;

static struct rig load_rig(const char *name, struct geom *g)
{
	struct design d;
	struct rig r;
	const char *why;
	preset_load(name, &d);
	*g = d.g;
	veh = d.veh;
	if (solve_setup(&r, g, &veh, &why) != SOLVE_OK)
		fprintf(stderr, "setup %s: %s\n", name, why ? why : "?");
	return r;
}

/* Rotation taking the design upright onto the solved one, from A, B, P. */
static mat3 frame_of(vec3 a, vec3 b, vec3 p)
{
	vec3 e1 = v3_unit(v3_sub(b, a)), w = v3_sub(p, a);
	vec3 e2 = v3_unit(v3_axpy(w, -v3_dot(w, e1), e1));
	mat3 f = { e1, e2, v3_cross(e1, e2) };
	return f;
}

static mat3 transpose(mat3 m)
{
	mat3 t = { v3(m.c0.x, m.c1.x, m.c2.x), v3(m.c0.y, m.c1.y, m.c2.y), v3(m.c0.z, m.c1.z, m.c2.z) };
	return t;
}

static vec3 point_of(const struct chain *c, int pt)
{
	switch (pt) {
	case PT_A: return c->A;
	case PT_B: return c->B;
	case PT_C: return c->C;
	case PT_P: return c->P;
	default: return v3(0, 0, 0);
	}
}

/* The upper arm's pivot axis as the test reads the design: F-G when both
 * are given, else through C0 parallel to D-E (the thesis's assumption). */
static void upper_axis(const struct geom *g, vec3 *o, vec3 *n)
{
	const vec3 *d = g->pt;
	if (geom_has(g, PT_F) && geom_has(g, PT_G)) {
		*o = d[PT_F];
		*n = v3_unit(v3_sub(d[PT_G], d[PT_F]));
	} else {
		*o = d[PT_C0];
		*n = v3_unit(v3_sub(d[PT_E], d[PT_D]));
	}
}

/* Each kind's own joints, checked here independently of the solver: the
 * largest violation of every joint at a solved pose, rebuilt from its
 * points, and an independent solve of a pose (Gauss-Newton on point
 * coordinates: a general least squares on the joints), as the largest
 * distance of its upright points from the solver's. */
struct kind_test {
	double (*violation)(const struct geom *g, const struct rig *r, const struct pose *p);
	double (*independent)(const struct geom *g, const struct rig *r, double travel, double rack,
	                      const struct pose *p);
};
static const struct kind_test kind_tests[GEOM_NKINDS];

/* Rack travel where the kind has a rack, else 0. */
static double rack_of(const struct rig *r, double q) { return r->steers ? q : 0; }

/* The rotation of the upright from design, from the solved A, B, P. */
static mat3 upright_rot(const struct geom *g, const struct chain *c)
{
	const vec3 *d = g->pt;
	return m3_mul(frame_of(c->A, c->B, c->P), transpose(frame_of(d[PT_A], d[PT_B], d[PT_P])));
}

/* An upright point of the design where the solved upright has it. */
static vec3 carried(const struct geom *g, const struct chain *c, mat3 rot, int pt)
{
	return v3_add(c->A, m3_apply(rot, v3_sub(g->pt[pt], g->pt[PT_A])));
}

/* The contact patch under a wheel centre P with spin axis spin. */
static vec3 patch_of(vec3 P, vec3 spin, double radius)
{
	vec3 m = v3_axpy(v3(0, 0, -1), spin.z, spin);
	return v3_axpy(P, radius / v3_norm(m), m);
}

static double link_err(vec3 a, vec3 b, const struct geom *g, int pa, int pb)
{
	return fabs(v3_dist(a, b) - v3_dist(g->pt[pa], g->pt[pb]));
}

/* The joints every kind with an upright A, B, C, P has: the upright
 * rigid, the tie rod, the travel. */
static double upright_violation(const struct geom *g, const struct rig *r, const struct pose *p)
{
	const vec3 *d = g->pt;
	const struct chain *c = &p->c;
	mat3 rot = upright_rot(g, c);
	double e = 0;

	for (int i = 0; i < 4; i++)
		for (int j = i + 1; j < 4; j++)
			e = fmax(e, link_err(point_of(c, body[i]), point_of(c, body[j]), g, body[i], body[j]));
	e = fmax(e, fabs(v3_dist(c->B, v3_axpy(d[PT_B0], p->rack, v3(0, 1, 0))) -
	                 v3_dist(d[PT_B], d[PT_B0])));
	e = fmax(e, fabs(patch_of(c->P, m3_apply(rot, r->spin0), g->radius).z - r->T0.z - p->travel));
	return e;
}

static double lower_arm_violation(const struct geom *g, const struct chain *c)
{
	return fmax(link_err(c->A, g->pt[PT_D], g, PT_A, PT_D), link_err(c->A, g->pt[PT_E], g, PT_A, PT_E));
}

static double mac_violation(const struct geom *g, const struct rig *r, const struct pose *p)
{
	const vec3 *d = g->pt;
	const struct chain *c = &p->c;
	vec3 u = m3_apply(upright_rot(g, c), v3_unit(v3_sub(d[PT_C0], d[PT_C])));
	double e = fmax(upright_violation(g, r, p), lower_arm_violation(g, c));
	return fmax(e, v3_norm(v3_cross(v3_sub(d[PT_C0], c->C), u)));
}

static double dw_violation(const struct geom *g, const struct rig *r, const struct pose *p)
{
	const vec3 *d = g->pt;
	const struct chain *c = &p->c;
	vec3 o, n, w0, w1;
	double r0, r1, e = fmax(upright_violation(g, r, p), lower_arm_violation(g, c));
	upper_axis(g, &o, &n);
	w0 = v3_sub(d[PT_C], o);
	w1 = v3_sub(c->C, o);
	r0 = v3_norm(v3_cross(w0, n));
	r1 = v3_norm(v3_cross(w1, n));
	e = fmax(e, fabs(r1 - r0));
	return fmax(e, fabs(v3_dot(v3_sub(c->C, d[PT_C]), n)));
}

/* The five-link's rods: D-A, E-A2, F-C, G-C2 (A2, C2 where given, else
 * A and C), each of its design length. */
static double ml_violation(const struct geom *g, const struct rig *r, const struct pose *p)
{
	const vec3 *d = g->pt;
	const struct chain *c = &p->c;
	mat3 rot = upright_rot(g, c);
	int a2 = geom_has(g, PT_A2) ? PT_A2 : PT_A, c2 = geom_has(g, PT_C2) ? PT_C2 : PT_C;
	double e = upright_violation(g, r, p);
	e = fmax(e, link_err(c->A, d[PT_D], g, PT_A, PT_D));
	e = fmax(e, link_err(carried(g, c, rot, a2), d[PT_E], g, a2, PT_E));
	e = fmax(e, link_err(c->C, d[PT_F], g, PT_C, PT_F));
	return fmax(e, link_err(carried(g, c, rot, c2), d[PT_G], g, c2, PT_G));
}

/* The whole check of a pose: the kind's. */
static double violation(const struct geom *g, const struct rig *r, const struct pose *p)
{
	return kind_tests[g->kind].violation(g, r, p);
}

static void test_random_poses(void)
{
	for (size_t k = 0; preset_name(k); k++) {
		struct geom g;
		struct rig r = load_rig(preset_name(k), &g);
		double worst = 0;
		int solved = 0, n = 400;
		for (int i = 0; i < n; i++) {
			struct pose p;
			double t = urand(-80, 80), q = rack_of(&r, urand(-40, 40));
			if (solve_pose(&r, t, q, NULL, &p) != SOLVE_OK)
				continue;
			solved++;
			worst = fmax(worst, violation(&g, &r, &p));
		}
		tap_ok(solved == n, "%s: %d of %d random poses solved", preset_name(k), solved, n);
		tap_ok(worst <= 1e-9, "%s: rigid links, joints, tie rod and travel hold (worst %.2e mm)",
		       preset_name(k), worst);
	}
}

/* Warm-started poses along a fine sweep (where the last Newton step is
 * taken to first order) hold every constraint just as cold ones do. */
static void test_warm_sweep(void)
{
	for (size_t k = 0; preset_name(k); k++) {
		struct geom g;
		struct rig r = load_rig(preset_name(k), &g);
		double worst = 0;
		int bad = 0;
		for (double q = -40; q <= 40; q += 20) {
			struct solve_warm w = { 0 };
			if (!r.steers && q != 0)
				continue;
			for (double t = -80; t <= 80; t += 0.5) {
				struct pose p;
				if (solve_pose(&r, t, q, &w, &p) != SOLVE_OK) {
					bad++;
					continue;
				}
				worst = fmax(worst, violation(&g, &r, &p));
			}
		}
		tap_ok(!bad && worst <= 1e-9, "%s: warm-started fine sweeps are exact too (worst %.2e mm)",
		       preset_name(k), worst);
	}
}

static void test_design_pose(void)
{
	for (size_t k = 0; preset_name(k); k++) {
		struct geom g;
		struct rig r = load_rig(preset_name(k), &g);
		struct pose p;
		double e = 0;
		solve_pose(&r, 0, 0, NULL, &p);
		for (int i = 0; i < 4; i++)
			if (geom_has(&g, body[i]) && kind_uses(g.kind, body[i]))
				e = fmax(e, v3_dist(point_of(&p.c, body[i]), g.pt[body[i]]));
		tap_ok(p.status == SOLVE_OK && e <= 1e-10, "%s: (0, 0) is the design pose (%.2e mm)",
		       preset_name(k), e);
	}
}

static void test_mirror(void)
{
	const int ids[] = { CH_CAMBER, CH_TOE, CH_TRACK, CH_CASTER, CH_KPI, CH_SCRUB, CH_TRAIL, CH_STRUT };
	for (size_t k = 0; preset_name(k); k++) {
		struct geom g, m;
		struct rig r = load_rig(preset_name(k), &g), rm;
		double e = 0;
		geom_mirror(&g, veh.centre_y, &m);
		solve_setup(&rm, &m, &veh, NULL);
		for (int i = 0; i < 50; i++) {
			double t = urand(-80, 80), q = rack_of(&r, urand(-40, 40));
			struct pose p, pm;
			struct charac c, cm;
			solve_pose(&r, t, q, NULL, &p);
			solve_pose(&rm, t, -q, NULL, &pm);
			charac_compute(&r, &p, CM_ALL, &c);
			charac_compute(&rm, &pm, CM_ALL, &cm);
			for (size_t j = 0; j < sizeof ids / sizeof ids[0]; j++)
				if (!isnan(c.v[ids[j]]) || !isnan(cm.v[ids[j]]))
					e = fmax(e, fabs(c.v[ids[j]] - cm.v[ids[j]]));
			e = fmax(e, fabs(c.v[CH_STEER] + cm.v[CH_STEER]));
			e = fmax(e, fabs(p.c.P.y - (2 * veh.centre_y - pm.c.P.y)));
		}
		tap_ok(e <= 1e-9, "%s: the mirrored wheel gives mirrored results (%.2e)", preset_name(k), e);
	}
}

/* ---- an independent solve: Gauss-Newton on point coordinates ---- */

/* The unknowns x[0..n) are upright points; the residuals are the kind's
 * joints (and the travel).  A kind's solve fills a struct gn. */
#define GN_MAXX 4
#define GN_MAXF 14
struct gn {
	const struct geom *g;
	const struct rig *r;
	double travel, rack;
	double cs[3], cu[3], ca2[3], cc2[3]; /* body vectors in the basis B-A, C-A, P-A */
	int nx;
	int (*res)(const struct gn *s, const vec3 *x, double *f);
};

/* Coefficients of a body vector in the basis B-A, C-A, P-A at design. */
static void body_coeffs(const vec3 *d, vec3 v, double out[3])
{
	vec3 b = v3_sub(d[PT_B], d[PT_A]), c = v3_sub(d[PT_C], d[PT_A]), p = v3_sub(d[PT_P], d[PT_A]);
	double det = v3_dot(b, v3_cross(c, p));
	out[0] = v3_dot(v, v3_cross(c, p)) / det;
	out[1] = v3_dot(b, v3_cross(v, p)) / det;
	out[2] = v3_dot(b, v3_cross(c, v)) / det;
}

static vec3 combine(const vec3 *x, const double c[3])
{
	vec3 v = v3_scale(v3_sub(x[1], x[0]), c[0]);
	v = v3_axpy(v, c[1], v3_sub(x[2], x[0]));
	return v3_axpy(v, c[2], v3_sub(x[3], x[0]));
}

/* The upright A, B, C, P rigid, the tie rod and the travel: 8 rows. */
static int upright_residuals(const struct gn *s, const vec3 *x, double *f)
{
	const vec3 *d = s->g->pt;
	vec3 spin = v3_unit(combine(x, s->cs));
	int n = 0;

	for (int i = 0; i < 4; i++)
		for (int j = i + 1; j < 4; j++)
			f[n++] = v3_dist(x[i], x[j]) - v3_dist(d[body[i]], d[body[j]]);
	f[n++] = v3_dist(x[1], v3_axpy(d[PT_B0], s->rack, v3(0, 1, 0))) - v3_dist(d[PT_B], d[PT_B0]);
	f[n++] = patch_of(x[3], spin, s->g->radius).z - s->r->T0.z - s->travel;
	return n;
}

static int mac_residuals(const struct gn *s, const vec3 *x, double *f)
{
	const vec3 *d = s->g->pt;
	int n = upright_residuals(s, x, f);
	vec3 u = v3_unit(combine(x, s->cu)), e = v3_cross(v3_sub(d[PT_C0], x[2]), u);
	f[n++] = v3_dist(x[0], d[PT_D]) - v3_dist(d[PT_A], d[PT_D]);
	f[n++] = v3_dist(x[0], d[PT_E]) - v3_dist(d[PT_A], d[PT_E]);
	f[n++] = e.x; f[n++] = e.y; f[n++] = e.z;
	return n;
}

static int dw_residuals(const struct gn *s, const vec3 *x, double *f)
{
	const vec3 *d = s->g->pt;
	int n = upright_residuals(s, x, f);
	vec3 o, ax;
	upper_axis(s->g, &o, &ax);
	f[n++] = v3_dist(x[0], d[PT_D]) - v3_dist(d[PT_A], d[PT_D]);
	f[n++] = v3_dist(x[0], d[PT_E]) - v3_dist(d[PT_A], d[PT_E]);
	f[n++] = v3_norm(v3_cross(v3_sub(x[2], o), ax)) - v3_norm(v3_cross(v3_sub(d[PT_C], o), ax));
	f[n++] = v3_dot(v3_sub(x[2], d[PT_C]), ax);
	return n;
}

/* The five rods, their upright ends A2 and C2 as natural coordinates
 * of the basis (A, B, C, P). */
static int ml_residuals(const struct gn *s, const vec3 *x, double *f)
{
	const struct geom *g = s->g;
	const vec3 *d = g->pt;
	int n = upright_residuals(s, x, f);
	int a2 = geom_has(g, PT_A2) ? PT_A2 : PT_A, c2 = geom_has(g, PT_C2) ? PT_C2 : PT_C;
	f[n++] = v3_dist(x[0], d[PT_D]) - v3_dist(d[PT_A], d[PT_D]);
	f[n++] = v3_dist(v3_add(x[0], combine(x, s->ca2)), d[PT_E]) - v3_dist(d[a2], d[PT_E]);
	f[n++] = v3_dist(x[2], d[PT_F]) - v3_dist(d[PT_C], d[PT_F]);
	f[n++] = v3_dist(v3_add(x[0], combine(x, s->cc2)), d[PT_G]) - v3_dist(d[c2], d[PT_G]);
	return n;
}

/* Solve (J^T J) dx = -J^T f by Gaussian elimination with pivoting. */
static void normal_step(double J[GN_MAXF][3 * GN_MAXX], const double *f, int m, int nu, double *dx)
{
	double a[3 * GN_MAXX][3 * GN_MAXX + 1];
	for (int i = 0; i < nu; i++) {
		for (int j = 0; j < nu; j++) {
			a[i][j] = 0;
			for (int k = 0; k < m; k++)
				a[i][j] += J[k][i] * J[k][j];
		}
		a[i][nu] = 0;
		for (int k = 0; k < m; k++)
			a[i][nu] -= J[k][i] * f[k];
	}
	for (int c = 0; c < nu; c++) {
		int piv = c;
		for (int i = c + 1; i < nu; i++)
			if (fabs(a[i][c]) > fabs(a[piv][c]))
				piv = i;
		for (int j = 0; j <= nu; j++) {
			double t = a[c][j]; a[c][j] = a[piv][j]; a[piv][j] = t;
		}
		for (int i = c + 1; i < nu; i++) {
			double q = a[i][c] / a[c][c];
			for (int j = c; j <= nu; j++)
				a[i][j] -= q * a[c][j];
		}
	}
	for (int i = nu - 1; i >= 0; i--) {
		double v = a[i][nu];
		for (int j = i + 1; j < nu; j++)
			v -= a[i][j] * dx[j];
		dx[i] = v / a[i][i];
	}
}

static void gauss_newton(const struct gn *s, vec3 *x)
{
	int nu = 3 * s->nx;
	for (int it = 0; it < 60; it++) {
		double f[GN_MAXF], fp[GN_MAXF], fm[GN_MAXF], J[GN_MAXF][3 * GN_MAXX], dx[3 * GN_MAXX];
		double step = 0, *xs = (double *)x;
		int m = s->res(s, x, f);
		for (int j = 0; j < nu; j++) {
			double keep = xs[j], h = 1e-6;
			xs[j] = keep + h; s->res(s, x, fp);
			xs[j] = keep - h; s->res(s, x, fm);
			xs[j] = keep;
			for (int i = 0; i < m; i++)
				J[i][j] = (fp[i] - fm[i]) / (2 * h);
		}
		normal_step(J, f, m, nu, dx);
		for (int j = 0; j < nu; j++) {
			xs[j] += dx[j];
			step = fmax(step, fabs(dx[j]));
		}
		if (step < 1e-13)
			break;
	}
}

/* Continuation from the design in eight steps, then the largest distance
 * of the points from the solver's. */
static double gn_solve(struct gn *s, vec3 *x, const vec3 *solved, double travel, double rack)
{
	double e = 0;
	for (int step = 1; step <= 8; step++) {
		s->travel = travel * step / 8;
		s->rack = rack * step / 8;
		gauss_newton(s, x);
	}
	for (int j = 0; j < s->nx; j++)
		e = fmax(e, v3_dist(x[j], solved[j]));
	return e;
}

/* The kinds with an upright A, B, C, P: its four points. */
static double upright_independent(const struct geom *g, const struct rig *r, double travel,
                                  double rack, const struct pose *p,
                                  int (*res)(const struct gn *, const vec3 *, double *))
{
	const vec3 *d = g->pt;
	struct gn s = { .g = g, .r = r, .nx = 4, .res = res };
	vec3 x[4] = { d[PT_A], d[PT_B], d[PT_C], d[PT_P] };
	vec3 solved[4] = { p->c.A, p->c.B, p->c.C, p->c.P };

	body_coeffs(d, r->spin0, s.cs);
	if (geom_has(g, PT_C0))
		body_coeffs(d, v3_unit(v3_sub(d[PT_C0], d[PT_C])), s.cu);
	body_coeffs(d, v3_sub(d[geom_has(g, PT_A2) ? PT_A2 : PT_A], d[PT_A]), s.ca2);
	body_coeffs(d, v3_sub(d[geom_has(g, PT_C2) ? PT_C2 : PT_C], d[PT_A]), s.cc2);
	return gn_solve(&s, x, solved, travel, rack);
}

static double mac_independent(const struct geom *g, const struct rig *r, double t, double q,
                              const struct pose *p)
{
	return upright_independent(g, r, t, q, p, mac_residuals);
}

static double dw_independent(const struct geom *g, const struct rig *r, double t, double q,
                             const struct pose *p)
{
	return upright_independent(g, r, t, q, p, dw_residuals);
}

static double ml_independent(const struct geom *g, const struct rig *r, double t, double q,
                             const struct pose *p)
{
	return upright_independent(g, r, t, q, p, ml_residuals);
}

/* ---- the swing arms: the arm turns about a body axis ---- */

/* Two points of the arm's axis: D-E, or D and D + 1000 y (trailing). */
static void swing_axis(const struct geom *g, vec3 *a, vec3 *b)
{
	*a = g->pt[PT_D];
	*b = g->kind == GEOM_TRAILING ? v3_axpy(g->pt[PT_D], 1000, v3(0, 1, 0)) : g->pt[PT_E];
}

/* Three points of the arm: P, and 100 mm from it along the spin axis and
 * along forward (at design).  Each keeps its distances from both axis
 * points, and from the others; and the travel. */
static void swing_points(const struct geom *g, vec3 P, mat3 M, vec3 spin0, vec3 x[3])
{
	x[0] = P;
	x[1] = v3_axpy(P, 100, m3_apply(M, spin0));
	x[2] = v3_axpy(P, 100, m3_apply(M, geom_fwd(g)));
}

static double swing_violation(const struct geom *g, const struct rig *r, const struct pose *p)
{
	const struct chain *c = &p->c;
	vec3 a, b, x[3], x0[3];
	double e = 0;
	swing_axis(g, &a, &b);
	swing_points(g, c->P, c->M, r->spin0, x);
	swing_points(g, g->pt[PT_P], m3_identity(), r->spin0, x0);
	for (int i = 0; i < 3; i++) {
		e = fmax(e, fabs(v3_dist(x[i], a) - v3_dist(x0[i], a)));
		e = fmax(e, fabs(v3_dist(x[i], b) - v3_dist(x0[i], b)));
		e = fmax(e, fabs(v3_dist(x[i], x[(i + 1) % 3]) - v3_dist(x0[i], x0[(i + 1) % 3])));
	}
	e = fmax(e, v3_dist(v3_axpy(c->P, 100, c->spin), x[1]));
	return fmax(e, fabs(patch_of(c->P, c->spin, g->radius).z - r->T0.z - p->travel));
}

static int swing_residuals(const struct gn *s, const vec3 *x, double *f)
{
	const struct geom *g = s->g;
	vec3 a, b, x0[3];
	int n = 0;
	swing_axis(g, &a, &b);
	swing_points(g, g->pt[PT_P], m3_identity(), s->r->spin0, x0);
	for (int i = 0; i < 3; i++) {
		f[n++] = v3_dist(x[i], a) - v3_dist(x0[i], a);
		f[n++] = v3_dist(x[i], b) - v3_dist(x0[i], b);
		f[n++] = v3_dist(x[i], x[(i + 1) % 3]) - v3_dist(x0[i], x0[(i + 1) % 3]);
	}
	f[n++] = patch_of(x[0], v3_scale(v3_sub(x[1], x[0]), 0.01), g->radius).z - s->r->T0.z - s->travel;
	return n;
}

static double swing_independent(const struct geom *g, const struct rig *r, double travel,
                                double rack, const struct pose *p)
{
	struct gn s = { .g = g, .r = r, .nx = 3, .res = swing_residuals };
	vec3 x[3], solved[3];
	swing_points(g, g->pt[PT_P], m3_identity(), r->spin0, x);
	swing_points(g, p->c.P, p->c.M, r->spin0, solved);
	return gn_solve(&s, x, solved, travel, rack);
}

/* A new kind needs its independent check here; test_kind_tests says so. */
static const struct kind_test kind_tests[GEOM_NKINDS] = {
	[GEOM_MACPHERSON] = { mac_violation, mac_independent },
	[GEOM_WISHBONE] = { dw_violation, dw_independent },
	[GEOM_FIVELINK] = { ml_violation, ml_independent },
	[GEOM_SEMITRAILING] = { swing_violation, swing_independent },
	[GEOM_TRAILING] = { swing_violation, swing_independent },
};

static void test_kind_tests(void)
{
	for (int k = 0; k < GEOM_NKINDS; k++)
		tap_ok(kind_tests[k].violation && kind_tests[k].independent,
		       "%s: the test has an independent check of its joints", kind_name((enum geom_kind)k));
}

static void test_independent_solve(void)
{
	for (size_t k = 0; preset_name(k); k++) {
		struct geom g;
		struct rig r = load_rig(preset_name(k), &g);
		double e = 0;
		for (int i = 0; i < 12; i++) {
			double t = urand(-80, 80), q = rack_of(&r, urand(-40, 40));
			struct pose p;
			if (solve_pose(&r, t, q, NULL, &p) != SOLVE_OK) {
				e = INFINITY;
				continue;
			}
			e = fmax(e, kind_tests[g.kind].independent(&g, &r, t, q, &p));
		}
		tap_ok(e <= 1e-9, "%s: Gauss-Newton on point coordinates agrees (%.2e mm)",
		       preset_name(k), e);
	}
}

/* An explicit F-G axis along the implied one changes nothing; a tilted
 * one is solved exactly and agrees with the independent solve. */
static void test_upper_axis(void)
{
	struct geom g, h;
	struct rig r = load_rig("suv", &g), rh;
	vec3 n = v3_unit(v3_sub(g.pt[PT_E], g.pt[PT_D]));
	double e = 0, v = 0, gn = 0;

	h = g;
	geom_set_point(&h, PT_F, v3_axpy(g.pt[PT_C0], -150, n));
	geom_set_point(&h, PT_G, v3_axpy(g.pt[PT_C0], 250, n));
	solve_setup(&rh, &h, &veh, NULL);
	for (int i = 0; i < 100; i++) {
		double t = urand(-80, 80), q = urand(-40, 40);
		struct pose a, b;
		solve_pose(&r, t, q, NULL, &a);
		solve_pose(&rh, t, q, NULL, &b);
		for (int j = 0; j < 4; j++)
			e = fmax(e, v3_dist(point_of(&a.c, body[j]), point_of(&b.c, body[j])));
	}
	tap_ok(e <= 1e-9, "F-G along the implied axis gives the C0-only poses (%.1e mm)", e);
	h.pt[PT_G].z += 40; /* an inclined upper axis */
	h.pt[PT_F].y -= 25;
	solve_setup(&rh, &h, &veh, NULL);
	for (int i = 0; i < 100; i++) {
		struct pose p;
		if (solve_pose(&rh, urand(-80, 80), urand(-40, 40), NULL, &p) == SOLVE_OK)
			v = fmax(v, violation(&h, &rh, &p));
		else
			v = 1;
	}
	tap_ok(v <= 1e-9, "an inclined F-G axis: every joint holds (%.1e mm)", v);
	{
		struct pose p;
		solve_pose(&rh, 60, -25, NULL, &p);
		gn = dw_independent(&h, &rh, 60, -25, &p);
	}
	tap_ok(gn <= 1e-9, "and the independent solve agrees (%.1e mm)", gn);
}

/* ---- statics by hand ---- */

static void test_statics_peugeot(void)
{
	struct geom g;
	struct rig r = load_rig("peugeot405", &g);
	struct pose p;
	struct charac c;
	/* steering axis A -> C0, from Table 1 */
	double kx = 534.42 - 503.46, ky = 567.875 - 687.25, kz = 868.4 - 191.5;
	double Tz = 279.66 - 300, t = (Tz - 191.5) / kz;
	double gx = 503.46 + t * kx, gy = 687.25 + t * ky;

	solve_pose(&r, 0, 0, NULL, &p);
	charac_compute(&r, &p, CM_ALL, &c);
	tap_near(c.v[CH_CASTER], atan2(kx, kz) * DEG, 1e-9, "peugeot405 caster (x rearward)");
	tap_near(c.v[CH_KPI], atan2(-ky, kz) * DEG, 1e-9, "peugeot405 KPI");
	tap_near(c.v[CH_SCRUB], 748.94 - gy, 1e-9, "peugeot405 scrub radius");
	tap_near(c.v[CH_TRAIL], 509.23 - gx, 1e-9, "peugeot405 trail (forward is -x)");
	tap_near(c.v[CH_STRUT], sqrt(pow(534.42 - 525.478, 2) + pow(567.875 - 583.66, 2) +
	                             pow(868.4 - 403.968, 2)), 1e-9, "peugeot405 strut length C-C0");
	tap_near(c.v[CH_CAMBER], 0, 1e-12, "peugeot405 camber at design");
	tap_near(c.v[CH_TOE], 0, 1e-12, "peugeot405 toe at design");
	tap_ok(kind_dof(r.kind) == 2, "MacPherson Grubler DOF is 2 (thesis eq. 3-3)");
}

static void test_statics_suv(void)
{
	struct geom g;
	struct rig r = load_rig("suv", &g);
	struct pose p;
	struct charac c;
	double kx = -11 - 9.8, ky = -65.77 + 10, kz = 210 + 187; /* A -> C, Table 9 */
	double t = (-400 + 187) / kz, gx = 9.8 + t * kx, gy = -10 + t * ky;

	solve_pose(&r, 0, 0, NULL, &p);
	charac_compute(&r, &p, CM_ALL, &c);
	tap_near(c.v[CH_CASTER], atan2(-kx, kz) * DEG, 1e-9, "suv caster (x forward)");
	tap_near(c.v[CH_KPI], atan2(-ky, kz) * DEG, 1e-9, "suv KPI");
	tap_near(c.v[CH_SCRUB], 0 - gy, 1e-9, "suv scrub radius");
	tap_near(c.v[CH_TRAIL], gx - 0, 1e-9, "suv trail");
	tap_ok(isnan(c.v[CH_STRUT]), "suv has no strut length");
	tap_ok(kind_dof(r.kind) == 2, "double wishbone Grubler DOF is 2");
}

/* Static camber and toe at design are reported back exactly. */
static void test_static_settings(void)
{
	struct geom g;
	struct rig r = load_rig("peugeot405", &g);
	struct pose p;
	struct charac c;
	g.camber0 = -1.25;
	g.toe0 = 0.2;
	solve_setup(&r, &g, &veh, NULL);
	solve_pose(&r, 0, 0, NULL, &p);
	charac_compute(&r, &p, CM_ALL, &c);
	tap_near(c.v[CH_CAMBER], -1.25, 1e-12, "static camber reported at design");
	tap_near(c.v[CH_TOE], 0.2, 1e-12, "static toe reported at design");
	tap_near(c.v[CH_STEER], 0, 1e-12, "steer angle is zero at design with static toe");
}

/* ---- outcomes that cannot be met ---- */

static void test_statuses(void)
{
	struct geom g, bad;
	struct rig r = load_rig("peugeot405", &g), rb;
	struct pose p;
	const char *why = NULL;
	enum solve_status s;

	tap_ok(solve_pose(&r, NAN, 0, NULL, &p) == SOLVE_BAD_INPUT, "NaN travel is refused");
	tap_ok(solve_pose(&r, 0, INFINITY, NULL, &p) == SOLVE_BAD_INPUT, "inf rack is refused");
	tap_ok(solve_pose(&r, 1e9, 0, NULL, &p) == SOLVE_BAD_INPUT, "absurd travel is refused");
	solve_pose(&r, 0, 500, NULL, &p);
	tap_ok(p.status == SOLVE_TIE_ROD, "rack 500 mm: the tie rod cannot close (%s)",
	       solve_code(p.status));
	solve_pose(&r, 600, 0, NULL, &p);
	tap_ok(p.status != SOLVE_OK && *solve_reason(p.status),
	       "travel +600 mm is not met: %s", solve_reason(p.status));
	solve_pose(&r, -600, 0, NULL, &p);
	tap_ok(p.status != SOLVE_OK, "travel -600 mm is not met: %s", solve_reason(p.status));
	bad = g;
	bad.pt[PT_A] = v3_add(g.pt[PT_D], v3_scale(v3_sub(g.pt[PT_E], g.pt[PT_D]), 0.5));
	s = solve_setup(&rb, &bad, &veh, &why);
	tap_ok(s == SOLVE_BAD_GEOM && why, "A on the D-E axis is refused: %s", why ? why : "");
	bad = g;
	geom_clear_point(&bad, PT_C0);
	s = solve_setup(&rb, &bad, &veh, &why);
	tap_ok(s == SOLVE_BAD_GEOM && why, "missing C0 is refused: %s", why ? why : "");
	for (int k = 0; k < SOLVE_NSTATUS; k++)
		if (!*solve_reason((enum solve_status)k) || !*solve_code((enum solve_status)k))
			tap_ok(0, "status %d has a reason and a code", k);
}

/* A wishbone whose upper arm is too short for the travel asked. */
static void test_wishbone_limits(void)
{
	struct geom g;
	struct rig r = load_rig("suv", &g);
	struct pose p;
	int fails = 0;
	for (double t = 100; t <= 600; t += 50) {
		solve_pose(&r, t, 0, NULL, &p);
		fails += p.status != SOLVE_OK;
		if (p.status == SOLVE_OK && violation(&g, &r, &p) > 1e-9)
			tap_ok(0, "suv pose at %g mm is exact", t);
	}
	tap_ok(fails > 0, "suv: large bump travel ends in a status, not a wrong pose (%d fail)", fails);
}

/* ---- sweeps and derivatives ---- */

static void test_sweep_matches_cold(void)
{
	struct geom g;
	struct rig r = load_rig("suv", &g);
	struct table t;
	struct sweep_spec sp = { SWEEP_GRID, { -80, 80, 5 }, { -40, 40, 10 } };
	const char *why;
	double e = 0;

	table_init(&t);
	sweep_run(&r, &sp, CM_ALL, &t, &why);
	tap_ok(t.n == 33 * 9 && t.ntravel == 33 && t.nrack == 9, "grid has 33 x 9 rows");
	for (size_t i = 0; i < t.n; i++) {
		struct pose p;
		struct charac c;
		charac_solve(&r, t.row[i].v[CH_TRAVEL], t.row[i].v[CH_RACK], CM_ALL, NULL, &p, &c);
		for (int j = 0; j < CH_COUNT; j++) /* relative beyond 1: far instant centres */
			if (isnan(c.v[j]) != isnan(t.row[i].v[j]))
				e = INFINITY;
			else if (!isnan(c.v[j]) && c.v[j] != t.row[i].v[j])
				e = fmax(e, fabs(c.v[j] - t.row[i].v[j]) / fmax(1, fabs(c.v[j])));
	}
	tap_ok(e <= 1e-9, "warm-started grid equals cold solves, roll centres too (%.2e)", e);
	table_free(&t);
}

static void test_derivatives(void)
{
	struct geom g;
	struct rig r = load_rig("peugeot405", &g);
	double e = 0, em = 0;
	for (int i = 0; i < 40; i++) {
		double th = urand(-0.2, 0.2), q = urand(-30, 30), h = 1e-6, t = urand(-70, 70);
		struct chain a, b, c;
		struct pose pp, pm, p0;
		struct charac cp, cm, c0;
		arm_chain(&r, th, q, &c);
		arm_chain(&r, th + h, q, &a);
		arm_chain(&r, th - h, q, &b);
		e = fmax(e, fabs((a.T.z - b.T.z) / (2 * h) - c.dTz) / fabs(c.dTz));
		solve_pose(&r, t + 1e-3, q, NULL, &pp);
		solve_pose(&r, t - 1e-3, q, NULL, &pm);
		solve_pose(&r, t, q, NULL, &p0);
		charac_compute(&r, &pp, CM_ALL, &cp);
		charac_compute(&r, &pm, CM_ALL, &cm);
		charac_compute(&r, &p0, CM_ALL, &c0);
		em = fmax(em, fabs((cp.v[CH_STRUT] - cm.v[CH_STRUT]) / 2e-3 - c0.v[CH_STRUT_RATIO]));
	}
	tap_ok(e < 1e-7, "d(patch z)/d(arm angle) matches central differences (rel %.1e)", e);
	tap_ok(em < 1e-6, "strut motion ratio matches central differences (%.1e)", em);
}

int main(void)
{
	srand(12345);
	vehicle_init(&veh);
	test_kind_tests();
	test_random_poses();
	test_warm_sweep();
	test_design_pose();
	test_mirror();
	test_independent_solve();
	test_upper_axis();
	test_statics_peugeot();
	test_statics_suv();
	test_static_settings();
	test_statuses();
	test_wishbone_limits();
	test_sweep_matches_cold();
	test_derivatives();
	return tap_done();
}
