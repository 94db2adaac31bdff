/* joint.c - ball-joint angles and the limits of a pose (joint.h).
 *
 * Angles between directions are atan2(|u x v|, u . v), which keeps its
 * digits near 0 and 180 deg where acos of the dot product loses them.
 * No I/O. */
#include "joint.h"

#include <math.h>
#include <stdio.h>
#include <strings.h>

#include "arb.h"
#include "kind.h"
#include "mount.h"
#include "spring.h"

#define DEG (180.0 / M_PI)
#define BIT(j) (1u << (j))

#define INFO_ROW(id, lc, nm, p, ax, sum) [id] = { nm, #lc, p, ax, sum },
static const struct joint_info info[JT_COUNT] = { GEOM_JOINTS(INFO_ROW) };

const struct joint_info *joint_info(int j)
{
	return j >= 0 && j < JT_COUNT ? &info[j] : NULL;
}

int joint_find(const char *name)
{
	for (int j = 0; j < JT_COUNT; j++)
		if (strcasecmp(name, info[j].name) == 0)
			return j;
	return -1;
}

static double angle_between(vec3 u, vec3 v)
{
	return atan2(v3_norm(v3_cross(u, v)), v3_dot(u, v));
}

/* The drop link of the anti-roll bar (arb.h) and the spring/damper. */
static int bar_defined(const struct geom *g)
{
	return geom_has(g, PT_L) && geom_has(g, PT_L0) && geom_has(g, PT_K);
}

int joint_defined(const struct geom *g, int j)
{
	if (j < 0 || j >= JT_COUNT)
		return 0;
	if (j == JT_L || j == JT_L0)
		return bar_defined(g);
	if (j == JT_S || j == JT_S0)
		return spring_defined(g);
	return (kind_get(g->kind)->joints & BIT(j)) != 0;
}

/* The link a joint carries at design: from the joint along the link
 * (the lower and upper arms: square to their axes, towards them). */
static vec3 link_at_design(const struct rig *r, int j)
{
	const vec3 *p = r->g.pt;
	vec3 o, n;

	switch (j) {
	case JT_A: return v3_sub(r->jt.footA, p[PT_A]);
	case JT_B: return v3_sub(p[PT_B0], p[PT_B]);
	case JT_B0: return v3_sub(p[PT_B], p[PT_B0]);
	case JT_C:
		r->kind->upper_axis(r, &o, &n);
		return v3_sub(o, p[PT_C]);
	case JT_C0: return v3_sub(p[PT_C], p[PT_C0]);
	case JT_L: return v3_sub(p[PT_L0], p[PT_L]);
	case JT_L0: return v3_sub(p[PT_L], p[PT_L0]);
	case JT_S: return v3_sub(p[PT_S0], p[PT_S]);
	case JT_S0: return v3_sub(p[PT_S], p[PT_S0]);
	}
	return v3(0, 0, 0);
}

static int any_limit(const struct geom_limits *l)
{
	int any = !isnan(l->strut_min) || !isnan(l->strut_max) || !isnan(l->spring_min) ||
	          !isnan(l->spring_max);
	for (int j = 0; j < JT_COUNT; j++)
		any |= !isnan(l->joint_max[j]);
	return any;
}

const char *joint_prepare(struct rig *r)
{
	struct rig_joints *jt = &r->jt;
	const struct geom *g = &r->g;
	vec3 d = r->g.pt[PT_D];

	jt->footA = v3_axpy(d, v3_dot(v3_sub(g->pt[PT_A], d), r->uDE), r->uDE);
	jt->defined = 0;
	for (int j = 0; j < JT_COUNT; j++) {
		vec3 link, s = g->lim.stud[j];
		if (!joint_defined(g, j) || (j == JT_C && !r->kind->upper_axis))
			continue;
		link = link_at_design(r, j);
		if (!(v3_norm(link) > 1e-9))
			continue; /* a link of no length (A on D-E): no angle */
		if (s.x == 0 && s.y == 0 && s.z == 0)
			s = info[j].on_axis && r->kind->axis_top != KIND_NO_AXIS
			    ? v3_sub(g->pt[r->kind->axis_top], g->pt[PT_A]) : link;
		if (!v3_finite(s) || !(v3_norm(s) > 1e-12))
			return "a stud axis is not a direction (set stud-NAME auto or DX DY DZ)";
		jt->s0[j] = v3_unit(s);
		jt->beta0[j] = angle_between(jt->s0[j], link);
		jt->defined |= BIT(j);
	}
	jt->limited = any_limit(&g->lim);
	return NULL;
}

/* Rodrigues: v turned about unit k by the angle of cosine co, sine si. */
static vec3 turn(vec3 v, vec3 k, double co, double si)
{
	return v3_add(v3_add(v3_scale(v, co), v3_scale(v3_cross(k, v), si)),
	              v3_scale(k, v3_dot(k, v) * (1 - co)));
}

/* The upper arm's turn about its axis, from C's place on its circle. */
static vec3 upper_arm_turn(const struct rig *r, const struct chain *c, vec3 v)
{
	vec3 o, n, r0, r1;
	double co, si, len;

	r->kind->upper_axis(r, &o, &n);
	r0 = v3_sub(r->g.pt[PT_C], o);
	r1 = v3_sub(c->C, o);
	len = v3_norm2(r0);
	co = v3_dot(r1, r0) / len;
	si = v3_dot(r1, v3_cross(n, r0)) / len;
	return turn(v, n, co, si);
}

/* A stud in a body of known turn against a housing in another: the tilt
 * between the two turns of the same axis. */
static double rigid_pair(vec3 s_stud, vec3 s_housing)
{
	return angle_between(s_stud, s_housing);
}

/* A stud against a two-force link, free to spin about itself. */
static double free_link(const struct rig *r, int j, vec3 s, vec3 from, vec3 to)
{
	vec3 d = v3_sub(to, from);
	return fabs(angle_between(s, d) - r->jt.beta0[j]);
}

static double bar_joint(const struct rig *r, const struct chain *c, int j)
{
	vec3 L, L0, s = r->jt.s0[j];
	mat3 lever;

	if (!arb_link_at(r, c, &L, &L0, &lever))
		return NAN;
	if (j == JT_L)
		return free_link(r, j, m3_apply(mount_turn(r, c, r->g.arb_carrier), s), L, L0);
	return free_link(r, j, m3_apply(lever, s), L0, L);
}

static double spring_joint(const struct rig *r, const struct chain *c, int j)
{
	vec3 S = mount_place(r, c, r->g.spring_carrier, r->g.pt[PT_S]), s = r->jt.s0[j];

	if (j == JT_S)
		return free_link(r, j, m3_apply(mount_turn(r, c, r->g.spring_carrier), s), S,
		                 r->g.pt[PT_S0]);
	return free_link(r, j, s, r->g.pt[PT_S0], S);
}

double joint_angle(const struct rig *r, const struct chain *c, int j)
{
	vec3 s;
	double a;

	if (j < 0 || j >= JT_COUNT || !(r->jt.defined & BIT(j)))
		return NAN;
	s = r->jt.s0[j];
	switch (j) {
	case JT_A: a = rigid_pair(m3_apply(c->M, s), turn(s, r->uDE, c->ct, c->st)); break;
	case JT_B: a = free_link(r, j, m3_apply(c->M, s), c->B, c->B0); break;
	case JT_B0: a = free_link(r, j, s, c->B0, c->B); break;
	case JT_C: a = rigid_pair(m3_apply(c->M, s), upper_arm_turn(r, c, s)); break;
	case JT_C0: a = free_link(r, j, s, r->g.pt[PT_C0], c->C); break;
	case JT_L: case JT_L0: a = bar_joint(r, c, j); break;
	default: a = spring_joint(r, c, j); break;
	}
	return a * DEG;
}

double joint_strut(const struct chain *c)
{
	return c->strut;
}

double joint_spring(const struct rig *r, const struct chain *c)
{
	if (!spring_defined(&r->g))
		return NAN;
	return v3_dist(mount_place(r, c, r->g.spring_carrier, r->g.pt[PT_S]), r->g.pt[PT_S0]);
}

/* value below lo or above hi (NaN limits are none): a hit. */
static int stop(struct limit_hit *hit, double v, double lo, double hi, int id_lo, int id_hi)
{
	if (v < lo) {
		*hit = (struct limit_hit){ id_lo, v, lo };
		return 1;
	}
	if (v > hi) {
		*hit = (struct limit_hit){ id_hi, v, hi };
		return 1;
	}
	return 0;
}

enum solve_status limit_check(const struct rig *r, const struct chain *c, struct limit_hit *hit)
{
	const struct geom_limits *l = &r->g.lim;

	if (stop(hit, joint_strut(c), l->strut_min, l->strut_max, LIM_STRUT_MIN, LIM_STRUT_MAX))
		return SOLVE_STROKE;
	if ((!isnan(l->spring_min) || !isnan(l->spring_max)) &&
	    stop(hit, joint_spring(r, c), l->spring_min, l->spring_max, LIM_SPRING_MIN, LIM_SPRING_MAX))
		return SOLVE_STROKE;
	for (int j = 0; j < JT_COUNT; j++) {
		double a;
		if (isnan(l->joint_max[j]) || !(r->jt.defined & BIT(j)))
			continue;
		a = joint_angle(r, c, j);
		if (a > l->joint_max[j]) {
			*hit = (struct limit_hit){ j, a, l->joint_max[j] };
			return SOLVE_JOINT;
		}
	}
	return SOLVE_OK;
}

const char *limit_setting(int id, char *buf, size_t size)
{
	static const char *const stops[] = { "strut-min", "strut-max", "spring-min", "spring-max" };

	if (id >= 0 && id < JT_COUNT)
		snprintf(buf, size, "limit-%s", info[id].setting);
	else if (id >= JT_COUNT && id < LIM_COUNT)
		snprintf(buf, size, "%s", stops[id - JT_COUNT]);
	else
		snprintf(buf, size, "?");
	return buf;
}

void limit_text(const struct limit_hit *h, char *buf, size_t size)
{
	char set[32];

	limit_setting(h->id, set, sizeof set);
	if (h->id >= 0 && h->id < JT_COUNT)
		snprintf(buf, size, "joint %s at %.2f deg, past %s %g deg", info[h->id].name, h->value, set,
		         h->limit);
	else
		snprintf(buf, size, "the %s at %.2f mm, %s than %s %g mm",
		         h->id < LIM_SPRING_MIN ? "strut" : "spring/damper", h->value,
		         h->id == LIM_STRUT_MIN || h->id == LIM_SPRING_MIN ? "shorter" : "longer", set,
		         h->limit);
}
