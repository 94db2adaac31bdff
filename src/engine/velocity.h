/* velocity.h - the velocity state of a solved pose and what follows from
 * it: the front- and side-view instant centres, the roll-centre line of
 * one wheel, the roll centre of two, anti-dive and anti-lift.
 *
 * The velocity state is the solver's own: the upright's angular velocity
 * and the velocity of A per unit lower-arm angle, from the linear velocity
 * constraints (solve.c), divided by the contact patch's rise per unit
 * angle.  So every rate here is per mm of wheel travel at fixed rack, and
 * exact: no finite differences.  Everything is in the hard-point frame;
 * the views are its y-z plane (front view) and x-z plane (side view).
 * An instant centre at infinity is a normal result: the homogeneous form
 * keeps its direction, and what is derived from it stays finite.  No I/O. */
#ifndef HP_VELOCITY_H
#define HP_VELOCITY_H

#include "solve.h"

/* Farther than this from the contact patch, an instant centre is at
 * infinity (mm): parallel links give 1e15 and more from rounding alone. */
#define VEL_FAR 1e12

struct vstate {
	vec3 w;      /* upright angular velocity relative to the body, rad per mm */
	vec3 vT;     /* velocity of the upright-fixed point at the contact patch */
	vec3 vP;     /* velocity of the wheel centre, mm per mm */
	vec3 T, P;   /* the contact patch and the wheel centre */
};

/* A point of a view, homogeneous: (u/w, v/w); w = 0 puts it at infinity
 * in the direction (u, v). */
struct vpt { double u, v, w; };

/* A line of a view: through (u0, v0), direction (du, dv). */
struct vline { double u0, v0, du, dv; };

/* The per-pose hot path is inline (a pose computes it for every
 * characteristic of the velocity and pair groups, charac.c): these
 * helpers, and the functions below with a body. */
#define VEL_PARALLEL 1e-12    /* |sin| of the angle between lines taken as parallel */
#define VEL_COINCIDE 1e-9     /* mm: parallel lines this close are one line */
#define VEL_AXIS_ZERO 1e-9    /* a direction component this small (relative) is none */

/* |(u, v)|: the values here are far from overflow, and libm's hypot costs
 * a tenth of a pose. */
static inline double vel_len2(double u, double v)
{
	return sqrt(u * u + v * v);
}

/* p relative to (u0, v0), scaled by p.w: finite in every case. */
static inline void vpt_offset(struct vpt p, double u0, double v0, double *du, double *dv)
{
	*du = p.u - u0 * p.w;
	*dv = p.v - v0 * p.w;
}

static inline double vpt_at_infinity(double d, double len, double w, double base)
{
	if (fabs(d) <= VEL_AXIS_ZERO * len)
		return base;
	return copysign(INFINITY, d) * copysign(1.0, w);
}

static inline struct vpt vel_meet3(const double a[3], const double b[3])
{
	struct vpt p = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
	                 a[0] * b[1] - a[1] * b[0] };
	return p;
}

static inline void vline_homog(struct vline a, double l[3])
{
	l[0] = -a.dv;
	l[1] = a.du;
	l[2] = a.dv * a.u0 - a.du * a.v0;
}

/* Height above the ground line through both contact patches and lateral
 * offset from the centre plane of the point (u/w, v/w), w not 0.  The
 * ground line's upward normal is (nu, nv) / g, g its length: one division
 * by w g serves both. */
static inline void vel_rc_place(struct vline a, struct vline b, double u, double v, double w,
                                double centre, double left, double *height, double *lateral)
{
	double gu = b.u0 - a.u0, gv = b.v0 - a.v0, g = vel_len2(gu, gv), iwg = 1.0 / (w * g);
	double nu = -gv, nv = gu;

	if (nv < 0) {
		nu = -nu;
		nv = -nv;
	}
	*height = ((u - a.u0 * w) * nu + (v - a.v0 * w) * nv) * iwg;
	*lateral = (u - centre * w) * (iwg * g) * left;
}

/* The velocity state of a solved chain; 0 if the contact patch does not
 * rise with the lower arm there (then nothing below is defined). */
static inline int vel_state(const struct chain *c, struct vstate *s)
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

/* Velocity of the upright-fixed point x, per mm of travel. */
vec3 vel_point(const struct vstate *s, vec3 x);

/* Front-view instant centre (u = y, v = z): the point of the transverse
 * plane through the contact patch whose y and z velocities vanish.
 * Side-view instant centre (u = x, v = z): the same in the longitudinal
 * plane through the contact patch, x and z velocities. */
static inline struct vpt vel_fvic(const struct vstate *s)
{
	struct vpt p = { s->T.y * s->w.x - s->vT.z, s->T.z * s->w.x + s->vT.y, s->w.x };
	return p;
}

static inline struct vpt vel_svic(const struct vstate *s)
{
	struct vpt p = { s->T.x * s->w.y + s->vT.z, s->T.z * s->w.y - s->vT.x, s->w.y };
	return p;
}

/* The classical front-view construction of a double wishbone: the traces
 * of the two arm planes (each through its pivot axis and its ball joint)
 * in the transverse plane through the contact patch, and where they meet.
 * Ignores the steering rotation the tie rod adds.  Returns 0 (and leaves
 * *out) for other topologies. */
int vel_arm_fvic(const struct rig *r, const struct chain *c, struct vpt *out);

/* Cartesian coordinates of p into *u, *v (vpt_coords), and its distance
 * from (u0, v0) (vpt_dist), at once.  Farther than VEL_FAR from (u0, v0)
 * it is at infinity: each coordinate is +-inf along its direction, or u0
 * (v0) if the direction has no component there, and the distance inf. */
static inline double vpt_place(struct vpt p, double u0, double v0, double *u, double *v)
{
	double du, dv, len, iw;

	vpt_offset(p, u0, v0, &du, &dv);
	len = vel_len2(du, dv);
	if (!(len > 0) && !(fabs(p.w) > 0)) {
		*u = *v = NAN; /* no point at all */
		return NAN;
	}
	if (!(len <= VEL_FAR * fabs(p.w))) { /* far off */
		*u = vpt_at_infinity(du, len, p.w, u0);
		*v = vpt_at_infinity(dv, len, p.w, v0);
		return INFINITY;
	}
	iw = 1.0 / p.w;
	*u = u0 + du * iw;
	*v = v0 + dv * iw;
	return len * fabs(iw);
}

/* The coordinates alone, and the distance alone. */
static inline void vpt_coords(struct vpt p, double u0, double v0, double *u, double *v)
{
	(void)vpt_place(p, u0, v0, u, v);
}

static inline double vpt_dist(struct vpt p, double u0, double v0)
{
	double u, v;
	return vpt_place(p, u0, v0, &u, &v);
}

/* The line through (u0, v0) and p (p may be at infinity). */
static inline struct vline vline_through(double u0, double v0, struct vpt p)
{
	struct vline l = { u0, v0, 0, 0 };
	vpt_offset(p, u0, v0, &l.du, &l.dv);
	return l;
}

/* Where two lines meet; w = 0 when they are parallel. */
static inline struct vpt vline_meet(struct vline a, struct vline b)
{
	double la[3], lb[3];
	vline_homog(a, la);
	vline_homog(b, lb);
	return vel_meet3(la, lb);
}

/* The line mirrored in the plane y = c (front view). */
static inline struct vline vline_mirror(struct vline a, double c)
{
	struct vline m = { 2 * c - a.u0, a.v0, -a.du, a.dv };
	return m;
}

/* The roll-centre line of one wheel (front view): through the contact
 * patch, perpendicular to the front-view velocity of the upright-fixed
 * point there.  It passes through the FVIC and stays defined when that
 * is at infinity. */
static inline struct vline vel_rc_line(const struct vstate *s)
{
	struct vline l = { s->T.y, s->T.z, -s->vT.z, s->vT.y };
	return l;
}

/* The roll centre of two wheels' roll-centre lines a and b (front view),
 * each through its contact patch.  height: distance above the ground line
 * through both contact patches; lateral: distance from the centre plane
 * y = centre, + along left (the unit y of the vehicle's left, +1 or -1).
 * Lines that coincide meet at the centre plane; parallel lines meet at
 * infinity (height +inf, lateral +-inf). */
static inline void vel_roll_centre(struct vline a, struct vline b, double centre, double left,
                                   double *height, double *lateral)
{
	struct vpt m = vline_meet(a, b);
	double la2 = a.du * a.du + a.dv * a.dv, lb2 = b.du * b.du + b.dv * b.dv;

	*height = *lateral = NAN;
	if (!(la2 > 0) || !(lb2 > 0))
		return;
	if (m.w * m.w <= VEL_PARALLEL * VEL_PARALLEL * la2 * lb2) {
		double la = sqrt(la2), off = fabs(a.du * (b.v0 - a.v0) - a.dv * (b.u0 - a.u0)) / la;
		double du = a.dv < 0 ? -a.du : a.du;
		if (off > VEL_COINCIDE) { /* parallel: they meet at infinity */
			*height = INFINITY;
			*lateral = du == 0 ? NAN : copysign(INFINITY, du * left);
			return;
		}
		if (a.du == 0) /* one vertical line: it never crosses the centre plane */
			return;
		vel_rc_place(a, b, centre, a.v0 + (centre - a.u0) * a.dv / a.du, 1, centre, left, height, lateral);
		return;
	}
	vel_rc_place(a, b, m.u, m.v, m.w, centre, left, height, lateral);
}

/* tan of the side-view angle to the ground of the line from the contact
 * patch (at_centre = 0) or the wheel centre (1) to the SVIC, + rising
 * rearward; fwd is the vehicle's forward along x (+1 or -1).  Finite at
 * an SVIC at infinity; for the contact patch it is the forward velocity
 * of the upright-fixed point there per mm of travel. */
static inline double vel_anti_tan(const struct vstate *s, int fwd, int at_centre)
{
	struct vpt h = vel_svic(s);
	vec3 q = at_centre ? s->P : s->T;
	double du, dv;

	vpt_offset(h, q.x, q.z, &du, &dv);
	return -fwd * dv / du;
}

/* d camber / d travel and d toe / d travel of a solved chain, deg per mm,
 * exact: the spin axis turns with the upright (ds = w x s).  Camber and toe
 * as charac.h defines them; fwd and out are the vehicle's directions. */
double vel_camber_rate(const struct chain *c);
double vel_toe_rate(const struct chain *c, vec3 fwd, vec3 out);

/* Anti-dive or anti-lift, %: 100 share (wheelbase / cg_height) tan. */
static inline double vel_anti_pct(double tan_theta, double share, double wheelbase, double cg_height)
{
	return 100.0 * share * wheelbase / cg_height * tan_theta;
}

#endif
