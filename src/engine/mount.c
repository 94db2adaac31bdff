/* mount.c - points carried by the lower arm or the upright (mount.h). */
#include "mount.h"

mat3 mount_turn(const struct rig *r, const struct chain *c, enum geom_carrier on)
{
	return on == CARRIER_ARM ? m3_rot_cs(r->uDE, c->ct, c->st) : c->M;
}

vec3 mount_place(const struct rig *r, const struct chain *c, enum geom_carrier on, vec3 x0)
{
	vec3 o = on == CARRIER_ARM ? r->g.pt[PT_D] : c->A, o0 = on == CARRIER_ARM ? o : r->a0;

	if (on == CARRIER_ARM && c->theta == 0)
		return x0;
	return v3_add(o, m3_apply(mount_turn(r, c, on), v3_sub(x0, o0)));
}

int mount_point(const struct rig *r, const struct chain *c, enum geom_carrier on, vec3 x0,
                vec3 *x, vec3 *v)
{
	const vec3 *p = r->g.pt;
	double per_mm;

	if (!(fabs(c->dTz) > 1e-12) || (on == CARRIER_ARM && !r->arm))
		return 0;
	per_mm = 1.0 / c->dTz;
	if (on == CARRIER_ARM) { /* a rotation by theta about D-E, as A's (arm.c) */
		vec3 d = p[PT_D];
		*x = c->theta == 0 ? x0
		                   : v3_add(d, m3_apply(m3_rot_cs(r->uDE, cos(c->theta), sin(c->theta)),
		                                        v3_sub(x0, d)));
		*v = v3_scale(v3_cross(r->uDE, v3_sub(*x, d)), c->dtheta * per_mm);
	} else { /* rigid with the upright: follows A and turns by M (omega) */
		*x = v3_add(c->A, m3_apply(c->M, v3_sub(x0, r->a0)));
		*v = v3_scale(v3_add(c->dA, v3_cross(c->omega, v3_sub(*x, c->A))), per_mm);
	}
	return 1;
}
