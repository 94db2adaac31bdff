/* spring.c - the spring/damper's length and motion ratio (spring.h). */
#include "spring.h"

#include "mount.h"

int spring_defined(const struct geom *g)
{
	return geom_has(g, PT_S) && geom_has(g, PT_S0) && v3_dist(g->pt[PT_S], g->pt[PT_S0]) > 1e-6;
}

int spring_at(const struct rig *r, const struct chain *c, double *len, double *ratio,
              double *wheel_rate)
{
	vec3 s, ds, d;
	double n;

	if (!spring_defined(&r->g) || !mount_point(r, c, r->g.spring_carrier, r->g.pt[PT_S], &s, &ds))
		return 0;
	d = v3_sub(s, r->g.pt[PT_S0]);
	n = v3_norm(d);
	if (!(n > 1e-9))
		return 0;
	*len = n;
	*ratio = v3_dot(d, ds) / n;
	*wheel_rate = r->veh.spring_rate * *ratio * *ratio;
	return 1;
}
