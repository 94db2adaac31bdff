/* loads-axle.c - both front wheels under one case (loads.h): the
 * anti-roll bar's share, the rack and steering-wheel torque, the jacking
 * forces, the force-based roll centre and anti-dive and anti-lift.
 *
 * The bar.  Each wheel's load asks its elastic elements for a force along
 * its travel, the wheel-load equivalent W (the vertical contact load that
 * alone would need the same spring force).  Their common part heaves the
 * axle, which the bar does not resist; half their difference rolls it by
 * z per wheel, resisted by both springs and the bar:
 *     W_m - W_o = (k_m + k_o + k_bar S^2) z,   S = dtheta_m + dtheta_o,
 * k the springs' wheel rates, dtheta each lever's turn per mm of travel.
 * The bar's torque k_bar S z then pulls each drop link by torque over its
 * lever; the springs carry the rest (the wheel's own solve).  So the bar
 * is in equilibrium about its axis by construction.
 *
 * The force-based roll centre (K&C): each wheel's lateral force puts a
 * vertical force on the body through the links (its jacking force); the
 * resultant of both wheels' lateral and jacking forces crosses the centre
 * plane at the force-based roll centre.  Each wheel's jacking line (its
 * contact patch, along its lateral force and jacking force per N) is,
 * by virtual work, its kinematic roll-centre line, so for a symmetric
 * pose the two agree.  No I/O. */
#include "loads.h"

#include <string.h>

#include "solve.h"
#include "velocity.h"

#define RAD_PER_DEG (M_PI / 180.0)

/* The other wheel's load as the mirror image on the modelled rig. */
static struct load_wheel mirrored(struct load_wheel w)
{
	w.fy = -w.fy;
	w.mz = -w.mz;
	return w;
}

/* A point of the other wheel, from its mirror image. */
static vec3 back(const struct rig *r, vec3 p)
{
	p.y = 2 * r->veh.centre_y - p.y;
	return p;
}

/* The drop links' tensions [mod, other] for the wheel-load equivalents. */
static void bar_share(const struct load_frame *m, const struct load_frame *o, double wm, double wo,
                      double t[2])
{
	double kbar = m->r->veh.arb_rate * 1000.0 / RAD_PER_DEG; /* N.mm per rad */
	double s = m->dtheta + o->dtheta, k = m->k_spring + o->k_spring + kbar * s * s, z;

	t[0] = t[1] = 0;
	if (!m->link || !o->link || !(k > 0) || !(fabs(m->lever) > 0) || !(fabs(o->lever) > 0))
		return;
	z = (wm - wo) / k;
	t[0] = kbar * s * z / m->lever;
	t[1] = -kbar * s * z / o->lever;
}

/* The bar on its bushes at K and K's mirror image, a beam along y: the
 * links' forces on the levers (the other's from its mirror image), the
 * bushes' forces from the moments about the other bush; the bar's
 * axial force shared by the two.  The bar on the body at K. */
static vec3 bar_bush(const struct load_frame *m, const struct load_frame *o, const double t[2])
{
	const struct rig *r = m->r;
	vec3 k = r->g.pt[PT_K], k2 = back(r, k), M;
	vec3 f0 = v3_scale(m->link_dir, -t[0]), f1 = v3_scale(o->link_dir, -t[1]);
	vec3 p0 = m->L0, p1 = back(r, o->L0);
	double d = k.y - k2.y;

	f1.y = -f1.y;
	if (!m->link || !o->link || !(fabs(d) > 1.0))
		return v3(NAN, NAN, NAN);
	M = v3_add(v3_cross(v3_sub(p0, k2), f0), v3_cross(v3_sub(p1, k2), f1));
	/* body on bar at K: R, with d y x R = -M; the bar on the body is -R */
	return v3(-M.z / d, 0.5 * (f0.y + f1.y), M.x / d);
}

/* Height of (u, v) above the line through the two contact patches. */
static double above(vec3 a, vec3 b, double u, double v)
{
	double gu = b.y - a.y, gv = b.z - a.z, g = sqrt(gu * gu + gv * gv), nu = -gv, nv = gu;

	if (nv < 0) {
		nu = -nu;
		nv = -nv;
	}
	return ((u - a.y) * nu + (v - a.z) * nv) / g;
}

/* Both force-based roll centres, in the front view: the resultant's,
 * and the lines'.  A wheel's lateral force is along its tyre's y, whose
 * front-view part is its y component (the other wheel's, mirrored back,
 * has its mirror image's y component). */
static void force_centre(const struct load_frame *m, const struct load_frame *o,
                         const struct load_pair *lp, struct load_axle *out)
{
	const struct rig *r = m->r;
	double c = r->veh.centre_y, left = r->g.frame.side == SIDE_LEFT ? r->out.y : -r->out.y;
	vec3 tm = m->c->T, to = back(r, o->c->T);
	double fm = lp->mod.fy * m->left.y, fo = lp->other.fy * o->left.y, jm = out->wheel[0].jacking,
	       jo = out->wheel[1].jacking, sum = fm + fo;
	struct vline a = { tm.y, tm.z, m->left.y, m->jack }, b = { to.y, to.z, o->left.y, -o->jack };

	out->frc_height = NAN;
	if (fabs(sum) > 1e-9 * (fabs(fm) + fabs(fo)) && sum != 0) {
		double h = (tm.z * fm + to.z * fo - (tm.y - c) * jm - (to.y - c) * jo) / sum;
		out->frc_height = above(tm, to, c, h);
	}
	vel_roll_centre(a, b, c, left, &out->lines_height, &out->lines_lateral);
}

static int same(const struct load_wheel *a, const struct load_wheel *b)
{
	return a->fx == b->fx && a->fy == b->fy && a->fz == b->fz && a->mz == b->mz && a->at == b->at;
}

static enum load_status fail(struct load_axle *out, const struct loads *w)
{
	out->why = w->why;
	return out->status = w->status;
}

static void blank(struct load_axle *out)
{
	out->K = v3(NAN, NAN, NAN);
	out->rack = out->wheel_torque = out->jacking = out->frc_height = NAN;
	out->lines_height = out->lines_lateral = NAN;
	out->why = NULL;
}

enum load_status loads_axle(const struct load_frame *mod, const struct load_frame *mir,
                            const struct load_pair *lp, double pinion, struct load_axle *out)
{
	struct load_wheel om = mirrored(lp->other);
	double t[2] = { 0, 0 };

	blank(out);
	if (mod->status == LOAD_OK && mir->status == LOAD_OK && mod->link && mir->link)
		bar_share(mod, mir, loads_spring_only(mod, &lp->mod) / mod->spring_per_n,
		          loads_spring_only(mir, &om) / mir->spring_per_n, t);
	if (loads_wheel(mod, &lp->mod, t[0], &out->wheel[0]) != LOAD_OK)
		return fail(out, &out->wheel[0]);
	if (mir == mod && same(&om, &lp->mod) && t[1] == t[0]) /* its mirror image is this wheel */
		out->wheel[1] = out->wheel[0];
	else if (loads_wheel(mir, &om, t[1], &out->wheel[1]) != LOAD_OK)
		return fail(out, &out->wheel[1]);
	out->K = bar_bush(mod, mir, t);
	out->rack = out->wheel[0].rack - out->wheel[1].rack;
	out->wheel_torque = -out->rack * pinion / 1000.0;
	out->jacking = out->wheel[0].jacking + out->wheel[1].jacking;
	force_centre(mod, mir, lp, out);
	return out->status = LOAD_OK;
}

enum load_status loads_pose(const struct rig *r, double travel, double rack,
                            struct solve_warm *warm, struct load_pose *lp)
{
	enum load_status s;

	solve_pose(r, travel, rack, warm, &lp->p);
	s = loads_frame(r, &lp->p, &lp->fm);
	lp->mir = &lp->fm;
	if (rack == 0 || s != LOAD_OK)
		return s;
	solve_pose(r, travel, -rack, NULL, &lp->q);
	lp->mir = &lp->fo;
	return loads_frame(r, &lp->q, &lp->fo);
}
