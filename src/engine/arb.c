/* arb.c - the anti-roll bar's attachment, lever and twist (arb.h). */
#include "arb.h"

#include "arm.h"
#include "mount.h"

#define DEG (180.0 / M_PI)
#define RAD (M_PI / 180.0)

/* The lever of one wheel at design: L0 = K + par + perp, turning about
 * the unit axis a; b = a x perp, the lever end's velocity per radian. */
struct lever {
	vec3 K, a, par, perp, b;
	double link2;  /* the drop link's length squared */
	int sig;       /* the design's branch of a cos + b sin = c */
};

double arb_lever_length(const struct geom *g)
{
	vec3 r;
	double len;

	if (g->arb_lever > 0)
		return g->arb_lever;
	if (!geom_has(g, PT_L0) || !geom_has(g, PT_K))
		return NAN;
	r = v3_sub(g->pt[PT_L0], g->pt[PT_K]);
	len = hypot(r.x, r.z); /* the bar's axis is along y */
	return len > 1e-6 ? len : NAN;
}

/* a cos x + b sin x = c for the lever's rotation x that puts its end at
 * the drop link's length from L. */
static void lever_coeffs(const struct lever *lv, vec3 L, double abc[3])
{
	vec3 q = v3_sub(v3_sub(L, lv->K), lv->par);
	abc[0] = v3_dot(q, lv->perp);
	abc[1] = v3_dot(q, lv->b);
	abc[2] = 0.5 * (v3_norm2(q) + v3_norm2(lv->perp) - lv->link2);
}

static int lever_setup(const struct geom *g, vec3 fwd, struct lever *lv)
{
	const vec3 *p = g->pt;
	vec3 r;
	double abc[3];

	if (!geom_has(g, PT_L) || !geom_has(g, PT_L0) || !geom_has(g, PT_K))
		return 0;
	lv->K = p[PT_K];
	lv->a = v3(0, 1, 0);
	r = v3_sub(p[PT_L0], p[PT_K]);
	lv->par = v3(0, r.y, 0);
	lv->perp = v3(r.x, 0, r.z);
	lv->link2 = v3_norm2(v3_sub(p[PT_L], p[PT_L0]));
	if (!(v3_norm(lv->perp) > 1e-6) || !(lv->link2 > 1e-12))
		return 0; /* L0 on the bar's axis, or L on L0 */
	lv->b = v3_cross(lv->a, lv->perp);
	/* + raises the lever end; for an upright lever, moves it forward */
	if (fabs(lv->b.z) > 1e-9 * v3_norm(lv->b) ? lv->b.z < 0 : v3_dot(lv->b, fwd) < 0) {
		lv->a = v3_scale(lv->a, -1);
		lv->b = v3_scale(lv->b, -1);
	}
	lever_coeffs(lv, p[PT_L], abc);
	return solve_branch(abc[0], abc[1], abc[2], &lv->sig) > 1 - 1e-9;
}

/* The exact model at L moving with velocity dL per mm: the twist (deg),
 * its rate (deg/mm) and the drop link's lean from the vertical (deg). */
static void lever_terms(const struct lever *lv, vec3 L, vec3 dL, struct arb_wheel *w)
{
	double abc[3], co, si, den;
	vec3 n, link, dn;

	lever_coeffs(lv, L, abc);
	if (!solve_cos_sin(abc[0], abc[1], abc[2], lv->sig, &co, &si))
		return; /* the link cannot reach the lever: not defined here */
	n = v3_add(v3_add(v3_add(lv->K, lv->par), v3_scale(lv->perp, co)), v3_scale(lv->b, si));
	dn = v3_sub(v3_scale(lv->b, co), v3_scale(lv->perp, si)); /* dN/dx */
	link = v3_sub(L, n);
	w->twist = geom_atan2(si, co) * DEG;
	w->link = acos(fmin(1.0, fabs(link.z) / v3_norm(link))) * DEG;
	den = v3_dot(link, dn);
	if (fabs(den) > 1e-9 * v3_norm(link) * v3_norm(dn)) /* else the link is dead on the lever */
		w->dtwist = v3_dot(link, dL) / den * DEG;
}

void arb_wheel(const struct rig *r, const struct chain *c, struct arb_wheel *w)
{
	const struct geom *g = &r->g;
	double l, x;
	struct lever lv;
	vec3 L, dL;

	w->dz = w->dz_ratio = w->twist_eq = w->twist = w->dtwist = w->link = NAN;
	if (!geom_has(g, PT_L) || !mount_point(r, c, g->arb_carrier, g->pt[PT_L], &L, &dL))
		return;
	l = arb_lever_length(g);
	w->dz = L.z - g->pt[PT_L].z;
	w->dz_ratio = dL.z;
	x = w->dz / l; /* NaN without l_effective */
	if (fabs(x) <= 1)
		w->twist_eq = asin(x) * DEG;
	if (lever_setup(g, r->fwd, &lv))
		lever_terms(&lv, L, dL, w);
}

int arb_link_at(const struct rig *r, const struct chain *c, vec3 *L, vec3 *L0, mat3 *lever)
{
	const struct geom *g = &r->g;
	struct lever lv;
	double abc[3], co, si;

	if (!lever_setup(g, r->fwd, &lv))
		return 0;
	*L = mount_place(r, c, g->arb_carrier, g->pt[PT_L]);
	lever_coeffs(&lv, *L, abc);
	if (!solve_cos_sin(abc[0], abc[1], abc[2], lv.sig, &co, &si))
		return 0;
	*L0 = v3_add(v3_add(v3_add(lv.K, lv.par), v3_scale(lv.perp, co)), v3_scale(lv.b, si));
	*lever = m3_rot_cs(lv.a, co, si);
	return 1;
}

int arb_link_rate(const struct rig *r, const struct chain *c, struct arb_link *out)
{
	const struct geom *g = &r->g;
	double abc[3], co, si, den;
	struct lever lv;
	vec3 dn, link;

	if (!geom_has(g, PT_L) || !lever_setup(g, r->fwd, &lv) ||
	    !mount_point(r, c, g->arb_carrier, g->pt[PT_L], &out->L, &out->dL))
		return 0;
	lever_coeffs(&lv, out->L, abc);
	if (!solve_cos_sin(abc[0], abc[1], abc[2], lv.sig, &co, &si))
		return 0;
	out->L0 = v3_add(v3_add(v3_add(lv.K, lv.par), v3_scale(lv.perp, co)), v3_scale(lv.b, si));
	dn = v3_sub(v3_scale(lv.b, co), v3_scale(lv.perp, si)); /* dL0 per radian, a x (L0 - K) */
	link = v3_sub(out->L, out->L0);
	den = v3_dot(link, dn);
	if (!(fabs(den) > 1e-9 * v3_norm(link) * v3_norm(dn)))
		return 0; /* the link is dead on the lever */
	out->dtheta = v3_dot(link, out->dL) / den;
	out->lever = v3_dot(dn, link) / v3_norm(link);
	return 1;
}

void arb_at_design(const struct rig *r, const struct arb_wheel *w, struct arb_roll *out)
{
	arb_roll_terms(r, w, w, 0, fabs(r->T0.y - r->veh.centre_y), out);
}

void arb_roll_terms(const struct rig *r, const struct arb_wheel *lw,
                    const struct arb_wheel *rw, double phi, double half_w, struct arb_roll *out)
{
	double k = r->veh.arb_rate, l = arb_lever_length(&r->g), x = (rw->dz - lw->dz) / l;
	double dt = half_w * cos(phi * RAD) * RAD; /* mm of travel per degree of roll */

	out->twist_eq = out->ratio_eq = NAN;
	if (fabs(x) < 1) { /* NaN without l_effective or without L */
		out->twist_eq = asin(x) * DEG;
		out->ratio_eq = dt * (rw->dz_ratio + lw->dz_ratio) / (l * sqrt(1 - x * x)) * DEG;
	}
	out->twist = rw->twist - lw->twist;
	out->ratio = dt * (rw->dtwist + lw->dtwist);
	out->roll_k_eq = k * out->ratio_eq * out->ratio_eq;
	out->roll_k = k * out->ratio * out->ratio;
}
