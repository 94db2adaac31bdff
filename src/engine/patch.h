/* patch.h - the tyre's contact patch of a placed chain, and its rate.
 *
 * The contact patch is the lowest point of the tyre circle: the wheel
 * centre plus R along the component of -z perpendicular to the spin axis.
 * Its rate follows from the chain's velocity state (dA and omega per unit
 * of the chain's parameter).  Every kind's solve places it the same way;
 * header-only, so each solver's inner loop inlines it.  No I/O. */
#ifndef HP_PATCH_H
#define HP_PATCH_H

#include "rig.h"

/* Place c->T, c->n and c->mlen from c->P and c->spin; 0 when the spin
 * axis is vertical (no lowest point). */
static inline int patch_place(double radius, struct chain *c)
{
	vec3 m = v3_axpy(v3(0, 0, -1), c->spin.z, c->spin);
	c->mlen = v3_norm(m);
	if (!(c->mlen > 1e-9))
		return 0;
	c->n = v3_scale(m, 1.0 / c->mlen);
	c->T = v3_axpy(c->P, radius, c->n);
	return 1;
}

/* c->dT and c->dTz from c->dA and c->omega, at a placed patch. */
static inline void patch_rate(double radius, struct chain *c)
{
	vec3 n = c->n;
	double mlen = c->mlen;
	vec3 dP = v3_add(c->dA, v3_cross(c->omega, v3_sub(c->P, c->A)));
	vec3 ds = v3_cross(c->omega, c->spin);
	vec3 dm = v3_add(v3_scale(c->spin, ds.z), v3_scale(ds, c->spin.z));
	vec3 dn = v3_scale(v3_axpy(dm, -v3_dot(n, dm), n), 1.0 / mlen);
	c->dT = v3_axpy(dP, radius, dn);
	c->dTz = c->dT.z;
}

/* The design's spin axis: outward, turned by static toe (in) and camber. */
static inline vec3 patch_design_spin(const struct geom *g)
{
	double t = g->toe0 * M_PI / 180, cam = g->camber0 * M_PI / 180;
	vec3 h = v3_add(v3_scale(geom_out(g), cos(t)), v3_scale(geom_fwd(g), sin(t)));
	return v3_axpy(v3_scale(h, cos(cam)), -sin(cam), v3(0, 0, 1));
}

#endif
