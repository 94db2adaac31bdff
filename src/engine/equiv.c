/* equiv.c - building the other topology as an equivalent design (equiv.h):
 * the source's state at design, the kind's placement hook, the check. */
#include "equiv.h"

#include <stddef.h>

#include "kind.h"

#define AXIS_SPAN 500.0   /* mm along the axis: the second point the axes are compared at */

void equiv_spec_init(struct equiv_spec *sp)
{
	sp->upper = sp->arm = sp->sweep = sp->mount = 0;
}

/* Distance of x from the line through q along unit k. */
static double line_dist(vec3 x, vec3 q, vec3 k)
{
	vec3 d = v3_sub(x, q);
	return v3_norm(v3_sub(d, v3_scale(k, v3_dot(d, k))));
}

/* Solve g at design: its chain and velocity state.  NULL or why not.
 * The velocity state is the wheel's alone: any vehicle serves. */
static const char *at_design(const struct geom *g, struct pose *p, struct vstate *vs)
{
	struct rig r;
	struct vehicle v;
	const char *why = NULL;
	enum solve_status st;

	vehicle_init(&v);
	st = solve_setup(&r, g, &v, &why);

	if (st != SOLVE_OK)
		return why ? why : solve_reason(st);
	if ((st = solve_pose(&r, 0, 0, NULL, p)) != SOLVE_OK)
		return solve_reason(st);
	if (!vel_state(&p->c, vs))
		return "the contact patch does not rise with the lower arm at design";
	return NULL;
}

/* |a - b| relative to scale (1 where scale is 0). */
static double rel(vec3 a, vec3 b, double scale)
{
	return v3_dist(a, b) / (scale > 0 ? scale : 1);
}

const char *equiv_compare(const struct geom *a, const struct geom *b, struct equiv_check *chk)
{
	struct pose pa, pb;
	struct vstate va, vb;
	const char *why;

	if ((why = at_design(a, &pa, &va)) != NULL || (why = at_design(b, &pb, &vb)) != NULL)
		return why;
	/* An upright that barely turns: w relative to |vP| per metre. */
	chk->w_rel = rel(vb.w, va.w, dmax(v3_norm(va.w), v3_norm(va.vP) / 1000.0));
	chk->v_rel = rel(vb.vP, va.vP, v3_norm(va.vP));
	chk->axis_mm = dmax(line_dist(pb.c.ax, pa.c.ax, pa.c.k),
	                    line_dist(v3_axpy(pb.c.ax, AXIS_SPAN, pb.c.k), pa.c.ax, pa.c.k));
	return NULL;
}

const char *equiv_axis_at(const struct equiv_ctx *x, double z, vec3 *at, vec3 *dir)
{
	double t;
	vec3 v;

	if (!(x->k.z > 0.1))
		return "the steering axis is too far from vertical to place a point on it by height";
	t = (z - x->A.z) / x->k.z;
	if (!(t > 1.0))
		return "the height asked for is not above the lower ball joint";
	*at = v3_axpy(x->A, t, x->k);
	v = vel_point(&x->vs, *at);
	if (!(v3_norm(v) > 1e-9))
		return "the upright point there does not move with the wheel";
	*dir = v3_unit(v);
	return NULL;
}

static const char no_share[] =
	"the design has no lower arm D-E-A and tie rod B-B0 to share with another topology";

/* The design has the parts every built kind shares: a lower arm D-E-A
 * (the arm kinds, the five-link with its lower links paired) and a tie
 * rod B0-B. */
static int shares(const struct geom *g)
{
	unsigned need = (1u << PT_A) | (1u << PT_B) | (1u << PT_B0) | (1u << PT_D) | (1u << PT_E);
	return (kind_get(g->kind)->required & need) == need && !geom_has(g, PT_A2);
}

/* The unit direction of the upper arm's pivot axis in the plane normal to
 * unit v: the lower arm's D-E projected into it, turned by spec->sweep
 * about v.  NULL, or why there is none. */
static const char *upper_axis(const struct equiv_ctx *x, vec3 v, vec3 *e)
{
	const struct geom *g = x->src;
	double a = x->spec->sweep * M_PI / 180.0;
	vec3 d = v3_unit(v3_sub(g->pt[PT_E], g->pt[PT_D]));

	d = v3_sub(d, v3_scale(v, v3_dot(d, v)));
	if (!(v3_norm(d) > 0.1))
		return "the lower arm axis is along the upper ball joint's velocity";
	d = v3_unit(d);
	*e = v3_add(v3_scale(d, cos(a)), v3_scale(v3_cross(v, d), sin(a)));
	return NULL;
}

const char *equiv_upper_arm(const struct equiv_ctx *x, vec3 *C, vec3 *C0, vec3 *F, vec3 *G)
{
	const struct geom *g = x->src;
	const struct equiv_spec *sp = x->spec;
	double h = sp->upper > 0 ? sp->upper : g->pt[PT_C].z - g->pt[PT_P].z;
	double len = sp->arm > 0 ? sp->arm : EQUIV_ARM_SHARE * x->lower;
	double half = 0.5 * v3_dist(g->pt[PT_D], g->pt[PT_E]);
	vec3 v, e, r;
	const char *why = equiv_axis_at(x, g->pt[PT_P].z + h, C, &v);

	if (why || (why = upper_axis(x, v, &e)) != NULL)
		return why;
	r = v3_cross(v, e);
	if (v3_dot(r, geom_out(g)) > 0)
		r = v3_scale(r, -1);
	*C0 = v3_axpy(*C, len, r);
	*F = v3_axpy(*C0, -half, e);
	*G = v3_axpy(*C0, half, e);
	return NULL;
}

/* The source's steering axis and velocity state at design. */
static const char *context(const struct geom *src, const struct equiv_spec *sp,
                           struct equiv_ctx *x)
{
	struct pose p;
	const char *why = shares(src) ? at_design(src, &p, &x->vs) : no_share;
	vec3 d = src->pt[PT_D], u;

	if (why)
		return why;
	x->src = src;
	x->spec = sp;
	x->A = p.c.ax;
	x->k = p.c.k.z < 0 ? v3_scale(p.c.k, -1) : p.c.k;
	u = v3_unit(v3_sub(src->pt[PT_E], d));
	x->lower = line_dist(src->pt[PT_A], d, u);
	return NULL;
}

const char *equiv_build(const struct geom *src, enum geom_kind to, const struct equiv_spec *sp,
                        struct geom *dst, struct equiv_check *chk)
{
	const struct kind *k = kind_get(to);
	struct equiv_ctx x;
	const char *why = context(src, sp, &x);

	if (why)
		return why;
	if (!k->equiv)
		return "this topology cannot be built as an equivalent";
	*dst = *src;
	dst->kind = to;
	for (int i = 0; i < PT_COUNT; i++)
		if ((kind_get(src->kind)->own | k->own) & (1u << i))
			geom_clear_point(dst, i);
	if ((why = k->equiv(&x, dst)) != NULL)
		return why;
	if ((why = equiv_compare(src, dst, chk)) != NULL)
		return why;
	if (!(chk->w_rel <= EQUIV_TOL && chk->v_rel <= EQUIV_TOL && chk->axis_mm <= EQUIV_TOL))
		return "the built design does not reproduce the velocity state (singular at design)";
	return NULL;
}
