/* distance.c - distances between points, segments, boxes and rings
 * (distance.h).  No I/O, no allocation. */
#include "distance.h"

#include <math.h>

#define GOLDEN 0.6180339887498949

static double clamp01(double x) { return x < 0 ? 0 : x > 1 ? 1 : x; }
static vec3 along(vec3 a, vec3 d, double t) { return v3_axpy(a, t, d); }

/* The closest points of two segments (Ericson, Real-Time Collision
 * Detection 5.1.9), with the degenerate cases of a point segment. */
double dist_seg_seg(vec3 a0, vec3 a1, vec3 b0, vec3 b1, double *sp, double *tp)
{
	vec3 d1 = v3_sub(a1, a0), d2 = v3_sub(b1, b0), r = v3_sub(a0, b0);
	double a = v3_dot(d1, d1), e = v3_dot(d2, d2), f = v3_dot(d2, r), s, t;

	if (a <= 1e-24 && e <= 1e-24) {
		s = t = 0;
	} else if (a <= 1e-24) {
		s = 0;
		t = clamp01(f / e);
	} else {
		double c = v3_dot(d1, r);
		if (e <= 1e-24) {
			t = 0;
			s = clamp01(-c / a);
		} else {
			double b = v3_dot(d1, d2), den = a * e - b * b;
			s = den > 1e-12 * a * e ? clamp01((b * f - c * e) / den) : 0;
			t = (b * s + f) / e;
			if (t < 0) {
				t = 0;
				s = clamp01(-c / a);
			} else if (t > 1) {
				t = 1;
				s = clamp01((b - c) / a);
			}
		}
	}
	if (sp)
		*sp = s;
	if (tp)
		*tp = t;
	return v3_dist(along(a0, d1, s), along(b0, d2, t));
}

double dist_point_box(vec3 p, const struct box *k)
{
	double out2 = 0, in = -INFINITY;

	for (int i = 0; i < 3; i++) {
		double x = v3_get(p, i), d = fmax(v3_get(k->lo, i) - x, x - v3_get(k->hi, i));
		if (d > 0)
			out2 += d * d;
		in = fmax(in, d);
	}
	return out2 > 0 ? sqrt(out2) : in;
}

/* Golden-section minimum of a function of t on [lo, hi] that is convex
 * there (or unimodal), to 1e-12 of the bracket; *t gets its argument. */
struct line_fn {
	double (*f)(const void *ctx, vec3 p);
	const void *ctx;
	vec3 a, d;
};

static double line_at(const struct line_fn *l, double t)
{
	return l->f(l->ctx, along(l->a, l->d, t));
}

static double golden(const struct line_fn *l, double lo, double hi, double *t)
{
	double x1 = hi - GOLDEN * (hi - lo), x2 = lo + GOLDEN * (hi - lo);
	double f1 = line_at(l, x1), f2 = line_at(l, x2), flo = line_at(l, lo), fhi = line_at(l, hi);
	double best, tb;

	while (hi - lo > 1e-12) {
		if (f1 <= f2) {
			hi = x2;
			x2 = x1;
			f2 = f1;
			x1 = hi - GOLDEN * (hi - lo);
			f1 = line_at(l, x1);
		} else {
			lo = x1;
			x1 = x2;
			f1 = f2;
			x2 = lo + GOLDEN * (hi - lo);
			f2 = line_at(l, x2);
		}
	}
	best = f1 <= f2 ? f1 : f2;
	tb = f1 <= f2 ? x1 : x2;
	if (flo < best) {
		best = flo;
		tb = lo;
	}
	if (fhi < best) {
		best = fhi;
		tb = hi;
	}
	*t = tb;
	return best;
}

static double box_fn(const void *ctx, vec3 p) { return dist_point_box(p, ctx); }

double dist_seg_box(vec3 a, vec3 b, const struct box *k, double *t)
{
	struct line_fn l = { box_fn, k, a, v3_sub(b, a) };
	double tt, d = golden(&l, 0, 1, &tt);

	if (t)
		*t = tt;
	return d;
}

/* ---- rings ---- */

/* The section's core: the rectangle the corners are rounded about. */
static double core_a(const struct ring *g) { return g->lo + g->round; }
static double core_b(const struct ring *g) { return g->hi - g->round; }
static double core_e(const struct ring *g) { return g->hw - g->round; }

/* Signed distance in the section's half-plane: the core rectangle's,
 * less the rounding (exact for a convex core). */
static double section_sd(const struct ring *g, double r, double h)
{
	double dx = fmax(core_a(g) - r, r - core_b(g)), dy = fabs(h) - core_e(g);

	if (dx > 0 || dy > 0) {
		double x = fmax(dx, 0), y = fmax(dy, 0);
		return sqrt(x * x + y * y) - g->round;
	}
	return fmax(dx, dy) - g->round;
}

/* A solid of revolution is as near a point as its section is to the
 * point's (radius, height): rotating any point of it into the point's
 * half-plane brings it nearer. */
double dist_point_ring(vec3 p, const struct ring *g)
{
	vec3 v = v3_sub(p, g->c);
	double h = v3_dot(v, g->s), r2 = v3_dot(v, v) - h * h;

	return section_sd(g, r2 > 0 ? sqrt(r2) : 0, h);
}

static double ring_fn(const void *ctx, vec3 p) { return dist_point_ring(p, ctx); }

/* Branch and bound on t in [0, 1]: f changes by at most L |dt|, so an
 * interval whose ends are f0 and f1 holds nothing below
 * (f0 + f1 - L (t1 - t0)) / 2.  Depth first, the lower half first; an
 * interval that cannot beat the best (or the cutoff) by DIST_CERTIFY is
 * dropped.  The depth is at most log2(L / 1e-9), so the stack holds it. */
struct iv { double t0, t1, f0, f1; };
#define BB_STACK 128

struct bb {
	const struct line_fn *l;
	double L, cutoff, best, tb, wb;
};

static void bb_consider(struct bb *b, double t, double f, double w)
{
	if (f < b->best) {
		b->best = f;
		b->tb = t;
		b->wb = w;
	}
}

static void bb_run(struct bb *b, struct iv first)
{
	struct iv st[BB_STACK];
	int n = 0;

	st[n++] = first;
	while (n > 0) {
		struct iv v = st[--n];
		double w = v.t1 - v.t0, lim = fmin(b->best, b->cutoff) - DIST_CERTIFY, tm, fm;
		if (0.5 * (v.f0 + v.f1) - 0.5 * b->L * w >= lim || b->L * w < 1e-9 || n + 2 > BB_STACK)
			continue;
		tm = v.t0 + 0.5 * w;
		fm = line_at(b->l, tm);
		bb_consider(b, tm, fm, 0.5 * w);
		/* the half with the lower end goes on top */
		if (v.f0 <= v.f1) {
			st[n++] = (struct iv){ tm, v.t1, fm, v.f1 };
			st[n++] = (struct iv){ v.t0, tm, v.f0, fm };
		} else {
			st[n++] = (struct iv){ v.t0, tm, v.f0, fm };
			st[n++] = (struct iv){ tm, v.t1, fm, v.f1 };
		}
	}
}

double dist_seg_ring(vec3 a, vec3 b, const struct ring *g, double cutoff, double *t)
{
	struct line_fn l = { ring_fn, g, a, v3_sub(b, a) };
	double f0 = line_at(&l, 0), f1 = line_at(&l, 1);
	struct bb s = { &l, v3_norm(l.d), cutoff, f0, 0, 0.5 };

	bb_consider(&s, 1, f1, 0.5);
	if (s.L > 1e-9) {
		bb_run(&s, (struct iv){ 0, 1, f0, f1 });
		if (s.best < cutoff) { /* the basin found, to the last digit */
			double tt, f = golden(&l, fmax(0, s.tb - s.wb), fmin(1, s.tb + s.wb), &tt);
			bb_consider(&s, tt, f, s.wb);
		}
	}
	if (t)
		*t = s.tb;
	return s.best;
}

/* The unit radial direction of n about the axis s (and its length, the
 * radial part of n); any normal of s when n is along it. */
static vec3 radial_of(vec3 n, vec3 s, double *len)
{
	vec3 u = v3_axpy(n, -v3_dot(n, s), s);
	*len = v3_norm(u);
	if (*len > 1e-12)
		return v3_scale(u, 1 / *len);
	u = fabs(s.x) < 0.9 ? v3_cross(s, v3(1, 0, 0)) : v3_cross(s, v3(0, 1, 0));
	return v3_unit(u);
}

/* x - base without its part along the axis s. */
static vec3 in_plane(vec3 x, vec3 base, vec3 s)
{
	vec3 v = v3_sub(x, base);
	return v3_axpy(v, -v3_dot(v, s), s);
}

/* Along n the ring's whole flat side is farthest (n along the axis): the
 * annulus about base of radii [a, b].  Its point nearest to the face box
 * `near`, which is parallel to it: in the face's plane the box's points lie
 * at distances [dmin, dmax] from the axis (its nearest point q, its
 * farthest corner); a radius in both ranges if there is one, else the
 * nearer end, in the direction of a point of the box at that distance
 * (along q towards the corner the distance grows). */
static vec3 flat_side(const struct ring *g, vec3 base, const struct box *near)
{
	vec3 q = base, far = near->lo, dir;
	double a = core_a(g), b = core_b(g), dmin, dmax = -1, r, lo = 0, hi = 1;

	for (int i = 0; i < 3; i++)
		*v3_at(&q, i) = fmin(fmax(v3_get(base, i), v3_get(near->lo, i)), v3_get(near->hi, i));
	dmin = v3_norm(in_plane(q, base, g->s));
	for (int c = 0; c < 8; c++) {
		vec3 v = v3(c & 1 ? near->hi.x : near->lo.x, c & 2 ? near->hi.y : near->lo.y,
		            c & 4 ? near->hi.z : near->lo.z);
		double d = v3_norm(in_plane(v, base, g->s));
		if (d > dmax) {
			dmax = d;
			far = v;
		}
	}
	r = dmax < a ? a : dmin > b ? b : fmax(dmin, a);
	if (r > dmax)
		lo = 1;
	else
		for (int i = 0; i < 60; i++) {
			double m = 0.5 * (lo + hi);
			if (v3_norm(in_plane(v3_add(q, v3_scale(v3_sub(far, q), m)), base, g->s)) < r)
				lo = m;
			else
				hi = m;
		}
	dir = in_plane(v3_add(q, v3_scale(v3_sub(far, q), lo)), base, g->s);
	if (v3_norm(dir) < 1e-12)
		dir = radial_of(v3(1, 0, 0), g->s, &hi);
	return v3_axpy(base, r, v3_unit(dir));
}

vec3 ring_support(const struct ring *g, vec3 n, const struct box *near)
{
	double wr, wa = v3_dot(n, g->s), wn, h, rr;
	vec3 u = radial_of(n, g->s, &wr);

	wn = sqrt(wr * wr + wa * wa);
	if (wr <= 1e-12) { /* the flat side: a circle's worth of points */
		vec3 base = v3_axpy(g->c, (wa > 0 ? 1 : -1) * g->hw, g->s);
		return flat_side(g, base, near);
	}
	rr = core_b(g) + g->round * wr / wn;
	if (fabs(wa) <= 1e-12) { /* the tread: a segment across the ring */
		vec3 p = v3_axpy(g->c, rr, u), e = v3_scale(g->s, core_e(g)), q0 = v3_sub(p, e);
		double t;
		dist_seg_box(q0, v3_add(p, e), near, &t);
		return v3_axpy(q0, 2 * t, e);
	}
	h = (wa > 0 ? core_e(g) : -core_e(g)) + g->round * wa / wn;
	return v3_axpy(v3_axpy(g->c, rr, u), h, g->s);
}

/* Face f (axis f / 2, the high side if f odd) of k as a flat box. */
static struct box face_of(const struct box *k, int f)
{
	struct box b = *k;
	int i = f / 2;
	double x = f & 1 ? v3_get(k->hi, i) : v3_get(k->lo, i);

	*v3_at(&b.lo, i) = x;
	*v3_at(&b.hi, i) = x;
	return b;
}

double dist_box_ring(const struct box *k, const struct ring *g, double cutoff, vec3 *at)
{
	double best = INFINITY;
	vec3 where = g->c;

	for (int f = 0; f < 6; f++) { /* the ring's farthest point towards each face */
		struct box fb = face_of(k, f);
		vec3 n = v3(0, 0, 0), q;
		double d;
		*v3_at(&n, f / 2) = f & 1 ? -1.0 : 1.0; /* from the face into the box */
		q = ring_support(g, n, &fb);
		d = dist_point_box(q, k);
		if (d < best) {
			best = d;
			where = q;
		}
	}
	for (int e = 0; e < 12; e++) { /* the edges: along axis e / 4, the other two at e % 4 */
		int ax = e / 4, o1 = (ax + 1) % 3, o2 = (ax + 2) % 3;
		vec3 p0 = k->lo, p1;
		double t, d;
		*v3_at(&p0, o1) = e & 1 ? v3_get(k->hi, o1) : v3_get(k->lo, o1);
		*v3_at(&p0, o2) = e & 2 ? v3_get(k->hi, o2) : v3_get(k->lo, o2);
		p1 = p0;
		*v3_at(&p1, ax) = v3_get(k->hi, ax);
		d = dist_seg_ring(p0, p1, g, fmin(best, cutoff), &t);
		if (d < best) {
			best = d;
			where = along(p0, v3_sub(p1, p0), t);
		}
	}
	if (at)
		*at = where;
	return best;
}
