/* velocity.c - instant centres, roll centre, anti-dive and anti-lift from
 * the velocity state of a solved pose.
 *
 * A point x of the upright moves at v(x) = v(T) + w x (x - T).  In the
 * transverse plane through T, x = T + (0, a, b), the y and z components
 * vanish at a = -vT.z / w.x, b = vT.y / w.x: the FVIC, at infinity when
 * w.x = 0, which the homogeneous form (T.y w.x - vT.z, T.z w.x + vT.y, w.x)
 * keeps.  The side view is the same with w.y.  The roll-centre line runs
 * from T along (-vT.z, vT.y), which is the direction of the FVIC from T,
 * finite or not.  No I/O. */
#include "velocity.h"

#include "kind.h"

#define PARALLEL 1e-12    /* |sin| of the angle between lines taken as parallel */
#define COINCIDE 1e-9     /* mm: parallel lines this close are one line */
#define AXIS_ZERO 1e-9    /* a direction component this small (relative) is none */

/* |(u, v)|: the values here are far from overflow, and libm's hypot costs
 * a tenth of a pose. */
static double len2(double u, double v)
{
	return sqrt(u * u + v * v);
}

int vel_state(const struct chain *c, struct vstate *s)
{
	double k = c->dTz;
	vec3 vA;

	if (!(fabs(k) > 1e-12))
		return 0;
	s->w = v3_scale(c->omega, 1.0 / k);
	vA = v3_scale(c->dA, 1.0 / k);
	s->T = c->T;
	s->P = c->P;
	s->vT = v3_add(vA, v3_cross(s->w, v3_sub(c->T, c->A)));
	s->vP = v3_add(vA, v3_cross(s->w, v3_sub(c->P, c->A)));
	return 1;
}

vec3 vel_point(const struct vstate *s, vec3 x)
{
	return v3_add(s->vT, v3_cross(s->w, v3_sub(x, s->T)));
}



/* The trace in the plane x = x0 of the plane with normal n through q, as a
 * homogeneous line (a, b, c): a y + b z + c = 0. */
static void trace(vec3 n, vec3 q, double x0, double l[3])
{
	l[0] = n.y;
	l[1] = n.z;
	l[2] = -(v3_dot(n, q) - n.x * x0);
}

static struct vpt meet3(const double a[3], const double b[3])
{
	struct vpt p = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
	                 a[0] * b[1] - a[1] * b[0] };
	return p;
}

int vel_arm_fvic(const struct rig *r, const struct chain *c, struct vpt *out)
{
	const vec3 *p = r->g.pt;
	double lo[3], up[3];
	vec3 n, q;

	if (!r->kind->upper_plane || !r->kind->upper_plane(r, c, &n, &q))
		return 0;
	trace(v3_cross(v3_sub(p[PT_E], p[PT_D]), v3_sub(c->A, p[PT_D])), c->A, c->T.x, lo);
	trace(n, q, c->T.x, up);
	*out = meet3(lo, up);
	return 1;
}

/* p relative to (u0, v0), scaled by p.w: finite in every case. */
static void offset(struct vpt p, double u0, double v0, double *du, double *dv)
{
	*du = p.u - u0 * p.w;
	*dv = p.v - v0 * p.w;
}

static double at_infinity(double d, double len, double w, double base)
{
	if (fabs(d) <= AXIS_ZERO * len)
		return base;
	return copysign(INFINITY, d) * copysign(1.0, w);
}

double vpt_place(struct vpt p, double u0, double v0, double *u, double *v)
{
	double du, dv, len, iw;

	offset(p, u0, v0, &du, &dv);
	len = len2(du, dv);
	if (!(len > 0) && !(fabs(p.w) > 0)) {
		*u = *v = NAN; /* no point at all */
		return NAN;
	}
	if (!(len <= VEL_FAR * fabs(p.w))) { /* far off */
		*u = at_infinity(du, len, p.w, u0);
		*v = at_infinity(dv, len, p.w, v0);
		return INFINITY;
	}
	iw = 1.0 / p.w;
	*u = u0 + du * iw;
	*v = v0 + dv * iw;
	return len * fabs(iw);
}

void vpt_coords(struct vpt p, double u0, double v0, double *u, double *v)
{
	(void)vpt_place(p, u0, v0, u, v);
}

double vpt_dist(struct vpt p, double u0, double v0)
{
	double u, v;
	return vpt_place(p, u0, v0, &u, &v);
}

struct vline vline_through(double u0, double v0, struct vpt p)
{
	struct vline l = { u0, v0, 0, 0 };
	offset(p, u0, v0, &l.du, &l.dv);
	return l;
}

static void homog(struct vline a, double l[3])
{
	l[0] = -a.dv;
	l[1] = a.du;
	l[2] = a.dv * a.u0 - a.du * a.v0;
}

struct vpt vline_meet(struct vline a, struct vline b)
{
	double la[3], lb[3];
	homog(a, la);
	homog(b, lb);
	return meet3(la, lb);
}



/* Height above the ground line through both contact patches and lateral
 * offset from the centre plane of the point (u/w, v/w), w not 0.  The
 * ground line's upward normal is (nu, nv) / g, g its length: one division
 * by w g serves both. */
static void place(struct vline a, struct vline b, double u, double v, double w, double centre,
                  double left, double *height, double *lateral)
{
	double gu = b.u0 - a.u0, gv = b.v0 - a.v0, g = len2(gu, gv), iwg = 1.0 / (w * g);
	double nu = -gv, nv = gu;

	if (nv < 0) {
		nu = -nu;
		nv = -nv;
	}
	*height = ((u - a.u0 * w) * nu + (v - a.v0 * w) * nv) * iwg;
	*lateral = (u - centre * w) * (iwg * g) * left;
}

void vel_roll_centre(struct vline a, struct vline b, double centre, double left,
                     double *height, double *lateral)
{
	struct vpt m = vline_meet(a, b);
	double la2 = a.du * a.du + a.dv * a.dv, lb2 = b.du * b.du + b.dv * b.dv;

	*height = *lateral = NAN;
	if (!(la2 > 0) || !(lb2 > 0))
		return;
	if (m.w * m.w <= PARALLEL * PARALLEL * la2 * lb2) {
		double la = sqrt(la2), off = fabs(a.du * (b.v0 - a.v0) - a.dv * (b.u0 - a.u0)) / la;
		double du = a.dv < 0 ? -a.du : a.du;
		if (off > COINCIDE) { /* parallel: they meet at infinity */
			*height = INFINITY;
			*lateral = du == 0 ? NAN : copysign(INFINITY, du * left);
			return;
		}
		if (a.du == 0) /* one vertical line: it never crosses the centre plane */
			return;
		place(a, b, centre, a.v0 + (centre - a.u0) * a.dv / a.du, 1, centre, left, height, lateral);
		return;
	}
	place(a, b, m.u, m.v, m.w, centre, left, height, lateral);
}

double vel_anti_tan(const struct vstate *s, int fwd, int at_centre)
{
	struct vpt h = vel_svic(s);
	vec3 q = at_centre ? s->P : s->T;
	double du, dv;

	offset(h, q.x, q.z, &du, &dv);
	return -fwd * dv / du;
}


#define DEG (180.0 / M_PI)

double vel_camber_rate(const struct chain *c)
{
	vec3 s = c->spin, ds = v3_cross(c->omega, s);
	double h = sqrt(s.x * s.x + s.y * s.y), a = -s.z;
	double dh = (s.x * ds.x + s.y * ds.y) / h, da = -ds.z;

	return (h * da - a * dh) / (a * a + h * h) * DEG / c->dTz;
}

double vel_toe_rate(const struct chain *c, vec3 fwd, vec3 out)
{
	vec3 s = c->spin, ds = v3_cross(c->omega, s);
	double a = v3_dot(s, out), b = v3_dot(s, fwd);
	double da = v3_dot(ds, out), db = v3_dot(ds, fwd);

	return (a * db - b * da) / (a * a + b * b) * DEG / c->dTz;
}
