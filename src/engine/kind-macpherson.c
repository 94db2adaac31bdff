/* kind-macpherson.c - the MacPherson strut topology driver.
 *
 * The strut axis is rigid in the upright and must pass through the top mount
 * C0.  With A placed by the lower arm, the distance d of A from that axis is
 * a body constant, so the angle between the axis and A->C0 follows from
 * |A C0| alone; what is left is a rotation about A-C0, which the tie rod
 * fixes (solve.c).  No I/O. */
#include "arm.h"
#include "equiv.h"
#include "loads.h"
#include "sketch.h"

#include <stddef.h>

/* A vector perpendicular to unit a, of length 0.8 to 1. */
static vec3 perp_any(vec3 a)
{
	return v3_cross(a, fabs(a.x) < 0.6 ? v3(1, 0, 0) : v3(0, 1, 0));
}

/* A unit vector perpendicular to unit a. */
static vec3 perp(vec3 a)
{
	return v3_unit(perp_any(a));
}

static enum solve_status mac_setup(struct rig *r, const char **why)
{
	struct rig_mac *m = &r->u.mac;
	const vec3 *p = r->g.pt;
	vec3 h;
	double along;

	m->u = v3_unit(v3_sub(p[PT_C0], p[PT_C]));
	along = v3_dot(v3_sub(p[PT_A], p[PT_C]), m->u);
	h = v3_axpy(p[PT_C], along, m->u);
	m->d = v3_dist(p[PT_A], h);
	m->e1 = m->d > 1e-9 ? v3_scale(v3_sub(h, p[PT_A]), 1.0 / m->d) : perp(m->u);
	m->sig_c = v3_dot(v3_sub(p[PT_C], p[PT_A]), m->u);
	m->sig_s = v3_dot(v3_sub(p[PT_C0], p[PT_A]), m->u) >= 0 ? 1.0 : -1.0;
	(void)why; /* the checks have excluded a degenerate strut axis */
	return SOLVE_OK;
}

static enum solve_status mac_upright(const struct rig *r, struct chain *c)
{
	const struct rig_mac *m = &r->u.mac;
	vec3 w = v3_sub(r->g.pt[PT_C0], c->A);
	double L2 = v3_norm2(w), s2 = L2 - m->d * m->d, s, L;
	vec3 b;

	if (!(s2 > 1e-12))
		return SOLVE_STRUT;
	s = m->sig_s * sqrt(s2);
	L = sqrt(L2);
	b = v3_scale(v3_axpy(v3_scale(m->e1, m->d), s, m->u), 1.0 / L);
	c->k = v3_scale(w, 1.0 / L);
	if (v3_dot(b, c->k) < -0.999999)
		return SOLVE_STRUT;
	c->Mc = m3_rot_between(b, c->k);
	c->Q = r->g.pt[PT_C0];
	c->strut = s - m->sig_c;
	return SOLVE_OK;
}

/* The strut's rate: its length s + sig_c from A's foot on the axis, s^2 =
 * |C0 - A|^2 - d^2 with d fixed, so ds = -(C0 - A) . dA / s. */
static double mac_strut_rate(const struct rig *r, const struct chain *c)
{
	return -v3_dot(v3_sub(r->g.pt[PT_C0], c->A), c->dA) / (c->strut + r->u.mac.sig_c);
}

static void mac_rows(const struct rig *r, const struct chain *c, vec3 row[2], double rhs[2])
{
	vec3 u = m3_apply(c->M, r->u.mac.u);
	vec3 w = v3_sub(r->g.pt[PT_C0], c->A);
	vec3 ea = perp_any(u), eb = v3_cross(u, ea); /* rows need not be unit */

	row[0] = v3_cross(w, ea);
	rhs[0] = -v3_dot(c->dA, ea);
	row[1] = v3_cross(w, eb);
	rhs[1] = -v3_dot(c->dA, eb);
}

static double mac_residual(const struct rig *r, const struct chain *c)
{
	vec3 u = m3_apply(c->M, r->u.mac.u);
	return v3_norm(v3_cross(v3_sub(r->g.pt[PT_C0], c->C), u));
}

/* The strut rod (loads.h): spherical at C0, sliding and turning in the
 * tube; with no axial force of its own (the damper at rest) it can put on
 * the upright only a force across the strut axis, through C0.  The
 * coaxial spring, when S and S0 are not given, pulls the upright along
 * the axis towards C0 (tension +). */
static void mac_upper_loads(const struct rig *r, const struct chain *c, struct load_upper *u)
{
	vec3 ax = m3_apply(c->M, r->u.mac.u), e1 = perp(ax);

	u->dir[0] = e1;
	u->dir[1] = v3_cross(ax, e1);
	u->at[0] = u->at[1] = r->g.pt[PT_C0];
	u->has_spring = 1;
	u->spring_at = c->C;
	u->spring_dir = ax;
	u->strut = 1;
}

/* The rod's force on the upright, its bending at the guide C (the
 * prismatic joint, thesis 3.4), and the top mount: the rod's force on the
 * body, and the coaxial spring's. */
static void mac_upper_result(const struct rig *r, const struct chain *c, const struct load_upper *u,
                             const double x[2], double spring, int own_spring, struct loads *out)
{
	vec3 rod = v3_add(v3_scale(u->dir[0], x[0]), v3_scale(u->dir[1], x[1]));
	vec3 top = v3_scale(rod, -1);

	(void)r;
	if (own_spring)
		top = v3_axpy(top, -spring, u->spring_dir);
	out->side = rod;
	out->side_load = v3_norm(rod);
	out->bending = out->side_load * c->strut / 1000.0;
	out->joint[LJ_C0] = top;
}

static const char *mac_check(const struct geom *g)
{
	const char *why = arm_check(g);
	if (!why && v3_dist(g->pt[PT_C], g->pt[PT_C0]) < 1e-6)
		return "strut points C and C0 coincide";
	return why;
}

/* Built from another kind (equiv.h): the top mount C0 on the steering
 * axis, spec->mount above the wheel centre (default two wheel radii); the
 * strut axis along the velocity there of the upright point at C0, so that
 * point slides along the strut.  C is the point of that axis nearest the
 * source's C (the top of the upright), or halfway down to A. */
static const char *mac_equiv(const struct equiv_ctx *x, struct geom *dst)
{
	const struct geom *g = x->src;
	double h = x->spec->mount > 0 ? x->spec->mount : 2 * g->radius, s;
	vec3 m, u;
	const char *why = equiv_axis_at(x, g->pt[PT_P].z + h, &m, &u);

	if (why)
		return why;
	if (u.z < 0)
		u = v3_scale(u, -1);
	s = v3_dot(v3_sub(m, g->pt[PT_C]), u);
	if (!(s > 1.0))
		s = 0.5 * v3_dist(m, x->A);
	geom_set_point(dst, PT_C0, m);
	geom_set_point(dst, PT_C, v3_axpy(m, -s, u));
	return NULL;
}

/* The lower arm, and the strut: from C, rigid with the upright, up its
 * axis to the top mount C0. */
static void mac_sketch(const struct rig *r, const struct chain *c, struct sketch *s)
{
	(void)r;
	(void)c;
	sketch_lower_arm(s);
	sketch_link(s, SK_STRUT, PT_C, PT_C0);
}

#define BIT(p) (1u << (p))
#define MAC_POINTS (BIT(PT_A) | BIT(PT_B) | BIT(PT_C) | BIT(PT_C0) | BIT(PT_D) | \
                    BIT(PT_E) | BIT(PT_B0) | BIT(PT_P))

static const char *const mac_aliases[] = { "strut", NULL };

const struct kind kind_macpherson = {
	.name = "macpherson",
	.aliases = mac_aliases,
	.title = "MacPherson strut",
	.summary = "MacPherson strut: lower arm D-E-A, strut C-C0, tie rod B-B0",
	.used = MAC_POINTS | KIND_ACCESSORY_POINTS,
	.required = MAC_POINTS,
	.chassis = BIT(PT_D) | BIT(PT_E) | BIT(PT_C0) | KIND_ACCESSORY_CHASSIS,
	.own = BIT(PT_C) | BIT(PT_C0),
	.point_summary = {
		[PT_A] = "lower ball joint (lower arm outer)",
		[PT_B] = "tie-rod outer (on the upright)",
		[PT_C] = "point on the strut axis, rigid with the upright",
		[PT_C0] = "strut top mount on the body",
		[PT_D] = "lower arm chassis pivot",
		[PT_E] = "lower arm chassis pivot",
		[PT_F] = "(not used by the strut)",
		[PT_G] = "(not used by the strut)",
		[PT_B0] = "tie-rod inner (on the rack)",
		[PT_P] = "wheel centre",
	},
	.axis_top = PT_C0,
	.steers = 1,
	.check = mac_check,
	ARM_FAMILY,
	/* lower arm, upright, strut rod, tie rod, rack; D-E revolute, strut and
	 * rack prismatic, B0 universal, A, B, C0 spherical (thesis eq. 3-3) */
	.bodies = 5, .revolute = 1, .prismatic = 2, .universal = 1, .spherical = 3,
	.setup = mac_setup,
	.upright = mac_upright,
	.rows = mac_rows,
	.strut_rate = mac_strut_rate,
	.residual = mac_residual,
	.joints = (1u << JT_A) | (1u << JT_B) | (1u << JT_B0) | (1u << JT_C0),
	.upper_loads = mac_upper_loads,
	.upper_result = mac_upper_result,
	.equiv = mac_equiv,
	.sketch = mac_sketch,
};
