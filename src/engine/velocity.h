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

/* The velocity state of a solved chain; 0 if the contact patch does not
 * rise with the lower arm there (then nothing below is defined). */
int vel_state(const struct chain *c, struct vstate *s);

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

/* Cartesian coordinates of p.  Farther than VEL_FAR from (u0, v0) it is at
 * infinity: each coordinate is +-inf along its direction, or u0 (v0) if
 * the direction has no component there. */
void vpt_coords(struct vpt p, double u0, double v0, double *u, double *v);
/* Distance of p from (u0, v0); inf at infinity. */
double vpt_dist(struct vpt p, double u0, double v0);
/* Both at once: vpt_coords into *u, *v, and returns vpt_dist. */
double vpt_place(struct vpt p, double u0, double v0, double *u, double *v);

/* The line through (u0, v0) and p (p may be at infinity). */
struct vline vline_through(double u0, double v0, struct vpt p);
/* Where two lines meet; w = 0 when they are parallel. */
struct vpt vline_meet(struct vline a, struct vline b);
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
void vel_roll_centre(struct vline a, struct vline b, double centre, double left,
                     double *height, double *lateral);

/* tan of the side-view angle to the ground of the line from the contact
 * patch (at_centre = 0) or the wheel centre (1) to the SVIC, + rising
 * rearward; fwd is the vehicle's forward along x (+1 or -1).  Finite at
 * an SVIC at infinity; for the contact patch it is the forward velocity
 * of the upright-fixed point there per mm of travel. */
double vel_anti_tan(const struct vstate *s, int fwd, int at_centre);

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
