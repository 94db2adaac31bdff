/* test-rear.c - the swing arms against the hand formulas of their motion.
 *
 * The semi-trailing arm's wheel turns about the pivot axis D-E: the wheel
 * centre and the spin axis by Rodrigues' formula, the travel from the
 * contact patch under them, inverted here by bisection; camber and toe
 * follow in closed form, and at design their rates are the textbook
 * first-order formulas (camber gain -a_x, toe gain -a_z fwd, per unit of
 * the arm's turn, over the patch's rise per unit turn).  The trailing arm
 * keeps camber and toe, moves the wheel centre on a circle about its
 * pivot in the side view, puts its side-view instant centre at the pivot
 * and its roll centre at the ground. */
#include <math.h>
#include <string.h>

#include "engine.h"
#include "preset-load.h"
#include "tap.h"

#define DEG (180.0 / M_PI)

static struct vehicle veh;

static int load(const char *name, struct geom *g, struct rig *r)
{
	struct design d;
	if (preset_load(name, &d) != 0)
		return 0;
	*g = d.g;
	veh = d.veh;
	return solve_setup(r, g, &veh, NULL) == SOLVE_OK;
}

/* Rodrigues: v turned by theta about the unit axis a. */
static vec3 turn(vec3 v, vec3 a, double th)
{
	return v3_add(v3_add(v3_scale(v, cos(th)), v3_scale(v3_cross(a, v), sin(th))),
	              v3_scale(a, v3_dot(a, v) * (1 - cos(th))));
}

struct hand { vec3 o, a, P0, s0, fwd, out; double R; };

static void hand_at(const struct hand *h, double th, vec3 *P, vec3 *s, vec3 *T)
{
	vec3 m;
	*P = v3_add(h->o, turn(v3_sub(h->P0, h->o), h->a, th));
	*s = turn(h->s0, h->a, th);
	m = v3_axpy(v3(0, 0, -1), s->z, *s);
	*T = v3_axpy(*P, h->R / v3_norm(m), m);
}

/* The arm's angle for a travel, by bisection on the hand's own patch. */
static double hand_theta(const struct hand *h, double travel)
{
	vec3 P, s, T0, T;
	double lo = -1, hi = 1, dir;
	hand_at(h, 0, &P, &s, &T0);
	hand_at(h, 1e-3, &P, &s, &T);
	dir = T.z > T0.z ? 1 : -1;
	for (int i = 0; i < 200; i++) {
		double mid = 0.5 * (lo + hi);
		hand_at(h, mid, &P, &s, &T);
		if (dir * (T.z - T0.z - travel) < 0)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

static void test_semitrailing(void)
{
	struct geom g;
	struct rig r;
	struct hand h;
	double ec = 0, et = 0, ep = 0, rise, cg, tg;
	struct pose p;

	if (!load("semitrailing", &g, &r)) {
		tap_ok(0, "semitrailing loads");
		return;
	}
	h.o = g.pt[PT_D];
	h.a = v3_unit(v3_sub(g.pt[PT_E], g.pt[PT_D]));
	h.P0 = g.pt[PT_P];
	h.fwd = geom_fwd(&g);
	h.out = geom_out(&g);
	h.s0 = h.out; /* no static camber or toe */
	h.R = g.radius;
	for (double t = -80; t <= 80; t += 10) {
		struct charac c;
		vec3 P, s, T;
		double th = hand_theta(&h, t);
		hand_at(&h, th, &P, &s, &T);
		if (charac_solve(&r, t, 0, CM_ALL, NULL, &p, &c) != SOLVE_OK) {
			ec = INFINITY;
			continue;
		}
		ec = fmax(ec, fabs(c.v[CH_CAMBER] - atan2(-s.z, hypot(s.x, s.y)) * DEG));
		et = fmax(et, fabs(c.v[CH_TOE] - atan2(v3_dot(s, h.fwd), v3_dot(s, h.out)) * DEG));
		ep = fmax(ep, v3_dist(p.c.P, P));
	}
	tap_ok(ec <= 1e-9, "semi-trailing arm: camber over travel is the hand formula's (%.1e deg)", ec);
	tap_ok(et <= 1e-9, "semi-trailing arm: toe over travel is the hand formula's (%.1e deg)", et);
	tap_ok(ep <= 1e-9, "semi-trailing arm: the wheel centre turns about D-E (%.1e mm)", ep);
	/* first order at design: per unit turn the camber changes by -a.x, the
	 * toe by -a.z fwd (the spin axis outward), the patch rises by the
	 * upright point's (a x (P - D)).z */
	solve_pose(&r, 0, 0, NULL, &p);
	rise = v3_cross(h.a, v3_sub(h.P0, h.o)).z;
	cg = -h.a.x * h.out.y / rise * DEG;
	tg = -h.a.z * h.fwd.x / rise * DEG;
	tap_near(vel_camber_rate(&p.c), cg, 1e-12, "semi-trailing arm: camber gain at design, -a_x / rise");
	tap_near(vel_toe_rate(&p.c, h.fwd, h.out), tg, 1e-12, "semi-trailing arm: toe gain at design, -a_z fwd / rise");
	tap_ok(cg < 0, "semi-trailing arm: the camber goes negative in bump (%.4f deg/mm)", cg);
	{
		struct charac c;
		charac_compute(&r, &p, CM_ALL, &c);
		tap_ok(isnan(c.v[CH_CASTER]) && isnan(c.v[CH_KPI]) && isnan(c.v[CH_SCRUB]),
		       "semi-trailing arm: no steering axis, so no caster, KPI or scrub");
		solve_pose(&r, 10, 5, NULL, &p);
		tap_ok(p.status == SOLVE_NO_RACK, "semi-trailing arm: rack travel is refused (%s)",
		       solve_code(p.status));
	}
	tap_ok(kind_dof(kind_get(GEOM_SEMITRAILING)) == 1, "semi-trailing arm Grubler DOF is 1");
}

static void test_trailing(void)
{
	struct geom g;
	struct rig r;
	double e = 0, ew = 0, fwd;
	vec3 d;
	struct pose p;
	struct charac c;

	if (!load("trailing", &g, &r)) {
		tap_ok(0, "trailing loads");
		return;
	}
	d = v3_sub(g.pt[PT_P], g.pt[PT_D]);
	fwd = g.frame.fwd;
	for (double t = -80; t <= 80; t += 10) {
		/* the wheel centre on a circle about D in the side view: it rises
		 * by the travel (the spin axis stays along the pivot axis, the
		 * patch under the centre), its x from the circle's radius */
		double rho = hypot(d.x, d.z), x = copysign(sqrt(rho * rho - (d.z + t) * (d.z + t)), d.x);
		if (charac_solve(&r, t, 0, CM_ALL, NULL, &p, &c) != SOLVE_OK) {
			e = INFINITY;
			continue;
		}
		e = fmax(e, fmax(fabs(c.v[CH_CAMBER]), fabs(c.v[CH_TOE])));
		ew = fmax(ew, fabs(c.v[CH_WHEELBASE] - (x - d.x) * fwd));
	}
	tap_ok(e <= 1e-12, "trailing arm: camber and toe stay 0 over the travel (%.1e deg)", e);
	tap_ok(ew <= 1e-9, "trailing arm: the wheelbase change is the side-view circle's (%.1e mm)", ew);
	solve_pose(&r, 0, 0, NULL, &p);
	charac_compute(&r, &p, CM_ALL, &c);
	tap_near(c.v[CH_SVIC_X], g.pt[PT_D].x, 1e-9, "trailing arm: the side-view instant centre is the pivot (x)");
	tap_near(c.v[CH_SVIC_Z], g.pt[PT_D].z, 1e-9, "trailing arm: the side-view instant centre is the pivot (z)");
	tap_near(c.v[CH_RC_HEIGHT], 0, 1e-9, "trailing arm: the roll centre is on the ground");
	tap_ok(isinf(c.v[CH_FVSA]), "trailing arm: the front-view instant centre is at infinity");
}

int main(void)
{
	vehicle_init(&veh);
	test_semitrailing();
	test_trailing();
	return tap_done();
}
