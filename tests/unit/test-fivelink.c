/* test-fivelink.c - the five-link kind against computations of its own.
 *
 * The paired case against the double wishbone (the SUV both ways: every
 * characteristic to 1e-9, and the steering axis A-C); a general five-link
 * (the SUV with its lower and upper links split) against an independent
 * solve in another formulation (the upright's position and rotation
 * vector, by Levenberg-Marquardt with a finite-difference Jacobian on the
 * five rod lengths and the travel), every rod's length at every pose of
 * warm sweeps, central differences of the velocity state, and the
 * steering axis from central differences of solved poses. */
#include <math.h>
#include <string.h>

#include "engine.h"
#include "preset-load.h"
#include "tap.h"

static struct vehicle veh;

static int load(const char *name, struct geom *g)
{
	struct design d;
	if (preset_load(name, &d) != 0)
		return -1;
	*g = d.g;
	veh = d.veh;
	return 0;
}

static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }

/* The design a command text builds (a preset and more). */
static int preset_text(const char *text, struct design *d)
{
	struct session s;
	int rc;

	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	rc = script_run_text(&s, text, "test");
	*d = s.d;
	veh = s.d.veh;
	session_free(&s);
	if (rc != 0)
		tap_ok(0, "the design builds: %.60s", text);
	return rc;
}

static int rig(const struct geom *g, struct rig *r)
{
	const char *why = NULL;
	if (solve_setup(r, g, &veh, &why) != SOLVE_OK) {
		tap_ok(0, "setup: %s", why ? why : "?");
		return 0;
	}
	return 1;
}

/* |a - b|, relative beyond 1 (instant centres far away); NaN only with NaN. */
static double diff(double a, double b)
{
	if (isnan(a) || isnan(b))
		return isnan(a) && isnan(b) ? 0 : INFINITY;
	if (a == b)
		return 0;
	return fabs(a - b) / fmax(1, fabs(a));
}

/* ---- the paired case is the double wishbone ---- */

static void test_suv_equal(void)
{
	struct geom w, m;
	struct rig rw, rm;
	double e = 0, et = 0;
	int n = 0, bad = 0;

	if (load("suv", &w) || load("suv-fivelink", &m) || !rig(&w, &rw) || !rig(&m, &rm))
		return;
	tap_ok(w.kind == GEOM_WISHBONE && m.kind == GEOM_FIVELINK, "suv is a wishbone, suv-fivelink a five-link");
	for (double q = -40; q <= 40; q += 10)
		for (double t = -80; t <= 80; t += 5) {
			struct pose pw, pm;
			struct charac cw, cm;
			charac_solve(&rw, t, q, CM_ALL, NULL, &pw, &cw);
			charac_solve(&rm, t, q, CM_ALL, NULL, &pm, &cm);
			if (cw.status != SOLVE_OK || cm.status != SOLVE_OK) {
				bad++;
				continue;
			}
			n++;
			for (int j = 0; j < CH_COUNT; j++)
				e = fmax(e, diff(cw.v[j], cm.v[j]));
		}
	tap_ok(n == 33 * 9 && !bad, "suv both ways: %d poses solved, %d not", n, bad);
	tap_ok(e <= 1e-9, "suv as a five-link: every characteristic equals the wishbone's (%.1e)", e);
	{ /* warm-started sweeps, both kinds */
		struct table a, b;
		struct sweep_spec sp = { SWEEP_GRID, { -80, 80, 2 }, { -40, 40, 8 } };
		const char *why;
		table_init(&a);
		table_init(&b);
		sweep_run(&rw, &sp, CM_ALL, &a, &why);
		sweep_run(&rm, &sp, CM_ALL, &b, &why);
		for (size_t i = 0; i < a.n && a.n == b.n; i++)
			for (int j = 0; j < CH_COUNT; j++)
				et = fmax(et, diff(a.row[i].v[j], b.row[i].v[j]));
		tap_ok(a.n == b.n && a.n == 81 * 11 && !table_failures(&b) && et <= 1e-9,
		       "suv grid sweeps, warm-started: the five-link's equals the wishbone's (%zu rows, %.1e)",
		       b.n, et);
		table_free(&a);
		table_free(&b);
	}
}

static double line_dist(vec3 x, vec3 q, vec3 k)
{
	vec3 d = v3_sub(x, q);
	return v3_norm(v3_sub(d, v3_scale(k, v3_dot(d, k))));
}

/* The accessories ride the same on both: the spring and the bar on the
 * lower arm, and on the upright. */
static void test_suv_accessories(void)
{
	static const char *const extra[] = {
		"point S 20 -150 -175; point S0 20 -190 250; set spring-carrier arm; "
		"point L 40 -120 -180; point L0 40 -130 -30; point K -160 -130 -50; set arb-carrier arm",
		"point S 20 -60 0; point S0 20 -150 300; set spring-carrier upright; "
		"point L 40 -60 -100; point L0 40 -70 -230; point K -160 -70 -250; set arb-carrier upright",
	};
	double e = 0;
	int n = 0;

	for (size_t k = 0; k < sizeof extra / sizeof *extra; k++) {
		struct design dw, dm;
		struct rig rw, rm;
		char text[512];
		snprintf(text, sizeof text, "preset suv; %s", extra[k]);
		if (preset_text(text, &dw) || !rig(&dw.g, &rw))
			return;
		snprintf(text, sizeof text, "preset suv-fivelink; %s", extra[k]);
		if (preset_text(text, &dm) || !rig(&dm.g, &rm))
			return;
		for (double t = -80; t <= 80; t += 10) {
			struct pose pw, pm;
			struct charac cw, cm;
			if (charac_solve(&rw, t, 15, CM_ALL, NULL, &pw, &cw) != SOLVE_OK ||
			    charac_solve(&rm, t, 15, CM_ALL, NULL, &pm, &cm) != SOLVE_OK) {
				e = INFINITY;
				continue;
			}
			n++;
			for (int j = CH_ARB_DZ; j <= CH_WHEEL_RATE; j++)
				e = fmax(e, diff(cw.v[j], cm.v[j]));
		}
	}
	tap_ok(n == 34 && e <= 1e-9, "suv both ways, spring and bar on the arm and on the upright: "
	       "the accessories' figures agree (%d poses, %.1e)", n, e);
}

/* The instant axis of the paired case is the line A-C at every pose. */
static void test_axis_paired(void)
{
	struct geom m;
	struct rig r;
	double e = 0;

	if (load("suv-fivelink", &m) || !rig(&m, &r))
		return;
	for (double q = -40; q <= 40; q += 20)
		for (double t = -80; t <= 80; t += 20) {
			struct pose p;
			vec3 k;
			if (solve_pose(&r, t, q, NULL, &p) != SOLVE_OK) {
				e = INFINITY;
				continue;
			}
			k = v3_unit(v3_sub(p.c.C, p.c.A));
			e = fmax(e, line_dist(p.c.ax, p.c.A, k));
			e = fmax(e, line_dist(v3_axpy(p.c.ax, 400, p.c.k), p.c.A, k));
			e = fmax(e, v3_dist(p.c.ax, p.c.A));
			e = fmax(e, v3_dist(p.c.Q, p.c.C));
		}
	tap_ok(e <= 1e-9, "paired links: the instant screw axis is A-C, ax = A and Q = C (%.1e mm)", e);
}

/* ---- a general five-link: the SUV with its links split ---- */

static const int ends[5][2] = {
	{ PT_D, PT_A }, { PT_E, PT_A2 }, { PT_F, PT_C }, { PT_G, PT_C2 }, { PT_B0, PT_B },
};

/* The suv-fivelink with the rear lower and upper links moved to upright
 * joints of their own, 50 and 40 mm behind A and C: their lines no
 * longer meet, and the steering axis is virtual. */
static int split(struct geom *g)
{
	if (load("suv-fivelink", g))
		return -1;
	geom_set_point(g, PT_A2, v3_add(g->pt[PT_A], v3(-50, 8, 6)));
	geom_set_point(g, PT_C2, v3_add(g->pt[PT_C], v3(-40, -6, -4)));
	g->pt[PT_E] = v3_add(g->pt[PT_E], v3(-30, 20, 10));
	g->pt[PT_G] = v3_add(g->pt[PT_G], v3(0, 15, -12));
	return 0;
}

/* The upright's points, carried by the solver's A and M. */
static vec3 at(const struct geom *g, const struct pose *p, int pt)
{
	return v3_add(p->c.A, m3_apply(p->c.M, v3_sub(g->pt[pt], g->pt[PT_A])));
}

/* The rigid upright carried by p's M, checked on its own: A, B, C, P as
 * the chain has them, A2 and C2 where M carries them, every rod at its
 * design length, M a rotation, the travel from the patch of P and the
 * turned spin axis. */
static double rods(const struct geom *g, const struct rig *r, const struct pose *p)
{
	const struct chain *c = &p->c;
	vec3 b0 = v3_axpy(g->pt[PT_B0], p->rack, v3(0, 1, 0)), m, T, s;
	double e = 0;
	mat3 M = c->M;

	e = fmax(e, v3_dist(c->B, at(g, p, PT_B)));
	e = fmax(e, v3_dist(c->C, at(g, p, PT_C)));
	e = fmax(e, v3_dist(c->P, at(g, p, PT_P)));
	for (int i = 0; i < 5; i++) {
		vec3 body = i == 4 ? b0 : g->pt[ends[i][0]];
		e = fmax(e, fabs(v3_dist(at(g, p, ends[i][1]), body) -
		                 v3_dist(g->pt[ends[i][1]], g->pt[ends[i][0]])));
	}
	e = fmax(e, 300 * fmax(fabs(v3_dot(M.c0, M.c1)), fmax(fabs(v3_dot(M.c0, M.c2)), fabs(v3_dot(M.c1, M.c2)))));
	e = fmax(e, 300 * fmax(fabs(v3_norm(M.c0) - 1), fmax(fabs(v3_norm(M.c1) - 1), fabs(v3_norm(M.c2) - 1))));
	s = m3_apply(M, r->spin0);
	m = v3_axpy(v3(0, 0, -1), s.z, s);
	T = v3_axpy(c->P, g->radius / v3_norm(m), m);
	return fmax(e, fabs(T.z - r->T0.z - p->travel));
}

static void test_rods(void)
{
	struct geom g;
	struct rig r;
	double e = 0;
	int bad = 0, n = 0;

	if (split(&g) || !rig(&g, &r))
		return;
	for (double q = -40; q <= 40; q += 10) {
		struct solve_warm w;
		memset(&w, 0, sizeof w);
		for (double t = -80; t <= 80; t += 1) {
			struct pose p;
			if (solve_pose(&r, t, q, &w, &p) != SOLVE_OK) {
				bad++;
				continue;
			}
			n++;
			e = fmax(e, rods(&g, &r, &p));
		}
	}
	for (int i = 0; i < 300; i++) {
		struct pose p;
		double t = -80 + 160.0 * i / 299, q = 40 * sin(i * 1.7);
		if (solve_pose(&r, t, q, NULL, &p) != SOLVE_OK) {
			bad++;
			continue;
		}
		n++;
		e = fmax(e, rods(&g, &r, &p));
	}
	tap_ok(!bad, "split five-link: %d poses solved, %d not", n, bad);
	tap_ok(e <= 1e-9, "split five-link: every rod and the travel hold at every pose, warm and cold (%.1e mm)", e);
}

/* ---- an independent solve: position and rotation vector, least squares ---- */

static mat3 rodrigues(vec3 w)
{
	double a = v3_norm(w);
	if (a < 1e-300)
		return m3_identity();
	return m3_rot_cs(v3_scale(w, 1 / a), cos(a), sin(a));
}

struct lsq { const struct geom *g; const struct rig *r; double travel, rack; };

/* The rods' length errors and the travel's, at A = x[0..3), turned by
 * the rotation vector x[3..6) from design. */
static void lsq_res(const struct lsq *s, const double *x, double f[6])
{
	const struct geom *g = s->g;
	vec3 A = v3(x[0], x[1], x[2]), P, sp, m;
	mat3 R = rodrigues(v3(x[3], x[4], x[5]));
	for (int i = 0; i < 5; i++) {
		vec3 u = v3_add(A, m3_apply(R, v3_sub(g->pt[ends[i][1]], g->pt[PT_A])));
		vec3 b = i == 4 ? v3_axpy(g->pt[PT_B0], s->rack, v3(0, 1, 0)) : g->pt[ends[i][0]];
		f[i] = v3_dist(u, b) - v3_dist(g->pt[ends[i][1]], g->pt[ends[i][0]]);
	}
	P = v3_add(A, m3_apply(R, v3_sub(g->pt[PT_P], g->pt[PT_A])));
	sp = m3_apply(R, s->r->spin0);
	m = v3_axpy(v3(0, 0, -1), sp.z, sp);
	f[5] = P.z + g->radius * m.z / v3_norm(m) - s->r->T0.z - s->travel;
}

/* Levenberg-Marquardt on the six unknowns (central-difference Jacobian). */
static void lsq_solve(const struct lsq *s, double *x)
{
	double lambda = 1e-3;
	for (int it = 0; it < 200; it++) {
		double f[6], J[6][6], a[6][7], dx[6], f2[6], x2[6], c0 = 0, c1 = 0;
		lsq_res(s, x, f);
		for (int j = 0; j < 6; j++) {
			double keep = x[j], h = j < 3 ? 1e-5 : 1e-8, fp[6], fm[6];
			x[j] = keep + h; lsq_res(s, x, fp);
			x[j] = keep - h; lsq_res(s, x, fm);
			x[j] = keep;
			for (int i = 0; i < 6; i++)
				J[i][j] = (fp[i] - fm[i]) / (2 * h);
		}
		for (int i = 0; i < 6; i++) {
			c0 += f[i] * f[i];
			for (int j = 0; j < 6; j++) {
				a[i][j] = 0;
				for (int k = 0; k < 6; k++)
					a[i][j] += J[k][i] * J[k][j];
			}
			a[i][i] *= 1 + lambda;
			a[i][6] = 0;
			for (int k = 0; k < 6; k++)
				a[i][6] -= J[k][i] * f[k];
		}
		for (int c = 0; c < 6; c++) {
			int p = c;
			for (int i = c + 1; i < 6; i++)
				if (fabs(a[i][c]) > fabs(a[p][c]))
					p = i;
			for (int j = 0; j < 7; j++) {
				double t = a[c][j]; a[c][j] = a[p][j]; a[p][j] = t;
			}
			for (int i = c + 1; i < 6; i++) {
				double q = a[i][c] / a[c][c];
				for (int j = c; j < 7; j++)
					a[i][j] -= q * a[c][j];
			}
		}
		for (int i = 5; i >= 0; i--) {
			double v = a[i][6];
			for (int j = i + 1; j < 6; j++)
				v -= a[i][j] * dx[j];
			dx[i] = v / a[i][i];
		}
		for (int j = 0; j < 6; j++)
			x2[j] = x[j] + dx[j];
		lsq_res(s, x2, f2);
		for (int i = 0; i < 6; i++)
			c1 += f2[i] * f2[i];
		if (c1 < c0) {
			memcpy(x, x2, sizeof x2);
			lambda *= 0.1;
			if (c1 < 1e-28)
				break;
		} else {
			lambda *= 10;
		}
	}
}

static void test_independent(void)
{
	struct geom g;
	struct rig r;
	double e = 0;

	if (split(&g) || !rig(&g, &r))
		return;
	for (int i = 0; i < 30; i++) {
		double t = -80 + 160.0 * i / 29, q = 40 * cos(i * 2.3);
		double x[6] = { g.pt[PT_A].x, g.pt[PT_A].y, g.pt[PT_A].z, 0, 0, 0 };
		struct lsq s = { &g, &r, 0, 0 };
		struct pose p;
		for (int step = 1; step <= 8; step++) { /* continuation from the design */
			s.travel = t * step / 8;
			s.rack = q * step / 8;
			lsq_solve(&s, x);
		}
		if (solve_pose(&r, t, q, NULL, &p) != SOLVE_OK) {
			e = INFINITY;
			continue;
		}
		{
			mat3 R = rodrigues(v3(x[3], x[4], x[5]));
			vec3 A = v3(x[0], x[1], x[2]);
			const int pts[] = { PT_A, PT_A2, PT_B, PT_C, PT_C2, PT_P };
			for (size_t j = 0; j < sizeof pts / sizeof pts[0]; j++)
				e = fmax(e, v3_dist(v3_add(A, m3_apply(R, v3_sub(g.pt[pts[j]], g.pt[PT_A]))),
				                    at(&g, &p, pts[j])));
		}
	}
	tap_ok(e <= 1e-9, "split five-link: least squares on position and rotation vector agrees (%.1e mm)", e);
}

/* ---- the velocity state and the steering axis by central differences ---- */

/* The twist of the upright between poses a and b, h apart: A's velocity
 * and the angular velocity, from the solved points alone. */
static void twist(const struct geom *g, const struct pose *a, const struct pose *b, double h, vec3 *vA,
                  vec3 *w)
{
	/* points of the upright: A, B, C, P; their velocities v_i = vA + w x (x_i - A) */
	vec3 pa[4] = { a->c.A, a->c.B, a->c.C, a->c.P }, pb[4] = { b->c.A, b->c.B, b->c.C, b->c.P };
	vec3 v[4], x[4];
	for (int i = 0; i < 4; i++) {
		v[i] = v3_scale(v3_sub(pa[i], pb[i]), 1 / h);
		x[i] = v3_scale(v3_add(pa[i], pb[i]), 0.5);
	}
	*vA = v[0];
	{ /* w from two relative velocities: dv = w x d, for d1, d2 not parallel */
		vec3 d1 = v3_sub(x[1], x[0]), d2 = v3_sub(x[3], x[0]);
		vec3 e1 = v3_sub(v[1], v[0]), e2 = v3_sub(v[3], v[0]);
		/* w = (e1 x e2) ... solve by least squares: w = (d1 x e1 + d2 x e2 ...) */
		double M[3][3] = { { 0 } }, rhs[3] = { 0 };
		vec3 ds[2] = { d1, d2 }, es[2] = { e1, e2 };
		for (int k = 0; k < 2; k++) { /* e = w x d = -[d]x w: rows of -[d]x */
			vec3 d = ds[k], ee = es[k];
			double S[3][3] = { { 0, d.z, -d.y }, { -d.z, 0, d.x }, { d.y, -d.x, 0 } };
			double ev[3] = { ee.x, ee.y, ee.z };
			for (int i = 0; i < 3; i++)
				for (int j = 0; j < 3; j++) {
					for (int l = 0; l < 3; l++)
						M[i][j] += S[l][i] * S[l][j];
				}
			for (int i = 0; i < 3; i++)
				for (int l = 0; l < 3; l++)
					rhs[i] += S[l][i] * ev[l];
		}
		{
			double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
			             M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
			             M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
			double s[3];
			for (int c = 0; c < 3; c++) {
				double T[3][3];
				memcpy(T, M, sizeof T);
				for (int i = 0; i < 3; i++)
					T[i][c] = rhs[i];
				s[c] = (T[0][0] * (T[1][1] * T[2][2] - T[1][2] * T[2][1]) -
				        T[0][1] * (T[1][0] * T[2][2] - T[1][2] * T[2][0]) +
				        T[0][2] * (T[1][0] * T[2][1] - T[1][1] * T[2][0])) / det;
			}
			*w = v3(s[0], s[1], s[2]);
		}
	}
	(void)g;
}

/* Where the lines p1-q1 and p2-q2 come nearest: the midpoint. */
static vec3 nearest(vec3 p1, vec3 q1, vec3 p2, vec3 q2)
{
	vec3 u = v3_sub(q1, p1), v = v3_sub(q2, p2), w0 = v3_sub(p1, p2);
	double a = v3_dot(u, u), b = v3_dot(u, v), c = v3_dot(v, v), d = v3_dot(u, w0), e = v3_dot(v, w0);
	double den = a * c - b * b, s = (b * e - c * d) / den, t = (a * e - b * d) / den;
	return v3_scale(v3_add(v3_axpy(p1, s, u), v3_axpy(p2, t, v)), 0.5);
}

static void test_rates(void)
{
	struct geom g;
	struct rig r;
	const double h = 1e-3;
	double ev = 0, ew = 0, ea = 0;

	if (split(&g) || !rig(&g, &r))
		return;
	for (int i = 0; i < 20; i++) {
		double t = -70 + 140.0 * i / 19, q = 30 * sin(i * 1.3);
		struct pose p, tp, tm, rp, rm;
		vec3 vt, wt, vr, wr, X, w, vA, pax, k;
		double lt, lr, s;
		if (solve_pose(&r, t, q, NULL, &p) || solve_pose(&r, t + h, q, NULL, &tp) ||
		    solve_pose(&r, t - h, q, NULL, &tm) || solve_pose(&r, t, q + h, NULL, &rp) ||
		    solve_pose(&r, t, q - h, NULL, &rm)) {
			ev = INFINITY;
			continue;
		}
		twist(&g, &tp, &tm, 2 * h, &vt, &wt);
		twist(&g, &rp, &rm, 2 * h, &vr, &wr);
		ev = fmax(ev, v3_dist(vt, v3_scale(p.c.dA, 1 / p.c.dTz)) / v3_norm(vt));
		ew = fmax(ew, v3_dist(wt, v3_scale(p.c.omega, 1 / p.c.dTz)) / v3_norm(wt));
		/* the steering motion: the rack's, with the travel's added to hold
		 * the virtual lower joint (where the lower rods' lines meet) level */
		X = nearest(g.pt[PT_D], p.c.A, g.pt[PT_E], at(&g, &p, PT_A2));
		lt = vt.z + v3_cross(wt, v3_sub(X, p.c.A)).z;
		lr = vr.z + v3_cross(wr, v3_sub(X, p.c.A)).z;
		s = lr / lt;
		w = v3_axpy(wr, -s, wt);
		vA = v3_axpy(vr, -s, vt);
		pax = v3_add(p.c.A, v3_scale(v3_cross(w, vA), 1 / v3_norm2(w)));
		k = v3_unit(w);
		ea = fmax(ea, line_dist(p.c.ax, pax, k));
		ea = fmax(ea, line_dist(v3_axpy(p.c.ax, 400, p.c.k), pax, k));
		ea = fmax(ea, fabs(v3_dot(v3_sub(X, p.c.ax), p.c.k))); /* ax: the axis's point nearest X */
	}
	tap_ok(ev <= 1e-7, "split five-link: A's velocity per mm of travel matches central differences (rel %.1e)", ev);
	tap_ok(ew <= 1e-7, "split five-link: the angular velocity matches central differences (rel %.1e)", ew);
	tap_ok(ea <= 1e-5, "split five-link: the steering axis matches the instant screw axis by central differences (%.1e mm)", ea);
}

/* A warm grid equals cold solves of every pose. */
static void test_sweep_cold(void)
{
	struct geom g;
	struct rig r;
	struct table t;
	struct sweep_spec sp = { SWEEP_GRID, { -80, 80, 5 }, { -40, 40, 10 } };
	const char *why;
	double e = 0;

	if (split(&g) || !rig(&g, &r))
		return;
	table_init(&t);
	sweep_run(&r, &sp, CM_ALL, &t, &why);
	for (size_t i = 0; i < t.n; i++) {
		struct pose p;
		struct charac c;
		charac_solve(&r, t.row[i].v[CH_TRAVEL], t.row[i].v[CH_RACK], CM_ALL, NULL, &p, &c);
		for (int j = 0; j < CH_COUNT; j++)
			e = fmax(e, diff(c.v[j], t.row[i].v[j]));
	}
	tap_ok(t.n == 33 * 9 && !table_failures(&t) && e <= 1e-9,
	       "split five-link: the warm grid equals cold solves (%.1e)", e);
	table_free(&t);
}

/* What cannot be reached gets a status, never a wrong pose or a NaN. */
static void test_statuses(void)
{
	struct geom g;
	struct rig r;
	struct pose p;
	struct charac c;
	int nan = 0;

	if (split(&g) || !rig(&g, &r))
		return;
	solve_pose(&r, 0, 500, NULL, &p);
	tap_ok(p.status == SOLVE_TIE_ROD, "rack 500 mm: the tie rod cannot close (%s)", solve_code(p.status));
	solve_pose(&r, 600, 0, NULL, &p);
	tap_ok(p.status != SOLVE_OK && *solve_reason(p.status), "travel +600 mm: %s", solve_reason(p.status));
	solve_pose(&r, -600, 0, NULL, &p);
	tap_ok(p.status != SOLVE_OK, "travel -600 mm: %s", solve_reason(p.status));
	charac_solve(&r, 40, 20, CM_ALL, NULL, &p, &c);
	for (int j = 0; j < CH_COUNT; j++)
		nan += isnan(c.v[j]) && j != CH_STRUT && j != CH_STRUT_RATIO && j != CH_THETA &&
		       j != CH_ARM_FVIC_Y && j != CH_ARM_FVIC_Z && j != CH_ARM_RC_HEIGHT &&
		       (j < CH_ARB_DZ || j > CH_WHEEL_RATE);
	tap_ok(c.status == SOLVE_OK && !nan, "split five-link: every characteristic it has is a number (%d NaN)", nan);
	tap_ok(isnan(c.v[CH_THETA]), "split lower links: no lower arm angle");
	tap_ok(kind_dof(kind_get(GEOM_FIVELINK)) == 2, "five-link Grubler DOF is 2 (travel and rack)");
	geom_clear_point(&g, PT_F);
	tap_ok(kind_check(&g) != NULL, "a five-link without F is refused: %s", kind_check(&g));
}

int main(void)
{
	vehicle_init(&veh);
	test_suv_equal();
	test_suv_accessories();
	test_axis_paired();
	test_rods();
	test_independent();
	test_rates();
	test_sweep_cold();
	test_statuses();
	return tap_done();
}
