/* velocity.c - instant centres, roll centre, anti-dive and anti-lift from
 * the velocity state of a solved pose.
 *
 * A point x of the upright moves at v(x) = v(T) + w x (x - T).  In the
 * transverse plane through T, x = T + (0, a, b), the y and z components
 * vanish at a = -vT.z / w.x, b = vT.y / w.x: the FVIC, at infinity when
 * w.x = 0, which the homogeneous form (T.y w.x - vT.z, T.z w.x + vT.y, w.x)
 * keeps.  The side view is the same with w.y.  The roll-centre line runs
 * from T along (-vT.z, vT.y), which is the direction of the FVIC from T,
 * finite or not.  The per-pose hot path is inline in velocity.h.  No I/O. */
#include "velocity.h"

#include "kind.h"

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

int vel_arm_fvic(const struct rig *r, const struct chain *c, struct vpt *out)
{
	const vec3 *p = r->g.pt;
	double lo[3], up[3];
	vec3 n, q;

	if (!r->kind->upper_plane || !r->kind->upper_plane(r, c, &n, &q))
		return 0;
	trace(v3_cross(v3_sub(p[PT_E], p[PT_D]), v3_sub(c->A, p[PT_D])), c->A, c->T.x, lo);
	trace(n, q, c->T.x, up);
	*out = vel_meet3(lo, up);
	return 1;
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
