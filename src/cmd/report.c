/* report.c - text reports of poses, sweep tables, CSV and statics. */
#include "report.h"

#include <math.h>
#include <string.h>

#include "engine.h"

static int decimals(int id)
{
	const char *u = charac_info(id)->unit;
	if (id == CH_TRAVEL || id == CH_RACK)
		return 2;
	return strncmp(u, "deg", 3) == 0 || !*u ? 4 : 3; /* deg, deg/mm */
}

void report_num(struct strbuf *b, double v, int width, int dec)
{
	if (isnan(v))
		sb_printf(b, "%*s", width, "-");
	else /* no "-0.0000" for rounding noise */
		sb_printf(b, "%*.*f", width, dec, fabs(v) < 0.5 * pow(10, -dec) ? 0.0 : v);
}

void report_csv_num(struct strbuf *b, double v)
{
	if (!isnan(v))
		sb_num(b, v);
	sb_add(b, ",");
}

void report_value(struct strbuf *b, int id, double v, int width)
{
	report_num(b, v, width, decimals(id));
}

void report_charac(struct session *s, const struct charac *c)
{
	struct strbuf b;
	char why[160];

	sb_init(&b);
	sb_printf(&b, "pose at travel %.3f mm, rack %.3f mm: %s\n", c->v[CH_TRAVEL],
	          c->v[CH_RACK], c->status == SOLVE_OK ? "ok" : charac_reason(c, why, sizeof why));
	for (int i = CH_CAMBER; i < CH_COUNT && c->status == SOLVE_OK; i++) {
		const struct charac_info *in = charac_info(i);
		if (isnan(c->v[i]))
			continue;
		sb_printf(&b, "  %-12s", in->name);
		report_value(&b, i, c->v[i], 11);
		sb_printf(&b, " %-4s %s\n", in->unit, in->summary);
	}
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
}

/* An accessory's point where its carrier has moved it, if defined. */
static void carried_point(struct session *s, const struct rig *r, const struct chain *c, int pt,
                          enum geom_carrier on)
{
	vec3 x, v;

	if (geom_has(&r->g, pt) && mount_point(r, c, on, r->g.pt[pt], &x, &v))
		session_out(s, "  %-5s %11.4f %11.4f %11.4f\n", geom_point_name(pt), x.x, x.y, x.z);
}

void report_points(struct session *s, const struct rig *r, const struct pose *p)
{
	const struct chain *c = &p->c;
	const struct geom *g = &r->g;
	struct { const char *name; vec3 v; } pts[] = {
		{ "A", c->A }, { "B", c->B }, { "C", c->C }, { "B0", c->B0 }, { "P", c->P },
		{ "patch", c->T },
	};
	session_out(s, "moved points (hard-point frame, mm):\n");
	for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++)
		session_out(s, "  %-5s %11.4f %11.4f %11.4f\n", pts[i].name, pts[i].v.x,
		            pts[i].v.y, pts[i].v.z);
	carried_point(s, r, c, PT_L, g->arb_carrier);
	carried_point(s, r, c, PT_S, g->spring_carrier);
}

/* The columns of the printed sweep table: the CF_TABLE characteristics. */
static void table_header(struct strbuf *b, const int *cols, int n)
{
	for (int j = 0; j < n; j++)
		sb_printf(b, "%9s", charac_info(cols[j])->name);
	sb_add(b, "  status\n");
	for (int j = 0; j < n; j++) {
		const char *u = charac_info(cols[j])->unit;
		sb_printf(b, "%9s", *u ? u : "-");
	}
	sb_add(b, "\n");
}

/* What ends the usable range at row i: its status, and why. */
static void range_end(struct strbuf *b, const char *side, const struct charac *c, int col)
{
	char why[160];

	sb_printf(b, "; %s ", side);
	sb_num(b, c->v[col]);
	sb_printf(b, ": %s (%s)", solve_code(c->status), charac_reason(c, why, sizeof why));
}

/* A travel or rack sweep with failed poses: the run of solved poses
 * around the one nearest 0, and what ends it on each side. */
static void usable_range(struct strbuf *b, const struct table *t)
{
	int col = t->nrack == 1 ? CH_TRAVEL : CH_RACK;
	size_t n = t->n, at = n, lo, hi;
	const struct charac *r = t->row;

	if ((t->nrack != 1 && t->ntravel != 1) || n < 2)
		return;
	for (size_t i = 0; i < n; i++)
		if (r[i].status == SOLVE_OK && (at == n || fabs(r[i].v[col]) < fabs(r[at].v[col])))
			at = i;
	if (at == n) {
		sb_add(b, "no pose of the sweep can be solved\n");
		return;
	}
	for (lo = at; lo > 0 && r[lo - 1].status == SOLVE_OK; lo--)
		;
	for (hi = at; hi + 1 < n && r[hi + 1].status == SOLVE_OK; hi++)
		;
	sb_printf(b, "usable %s ", col == CH_TRAVEL ? "travel" : "rack");
	sb_num(b, fmin(r[lo].v[col], r[hi].v[col]));
	sb_add(b, " to ");
	sb_num(b, fmax(r[lo].v[col], r[hi].v[col]));
	sb_add(b, " mm");
	if (lo > 0)
		range_end(b, "at", &r[lo - 1], col);
	if (hi + 1 < n)
		range_end(b, "at", &r[hi + 1], col);
	sb_add(b, "\n");
}

void report_table(struct session *s, const struct table *t)
{
	struct strbuf b;
	int cols[CH_COUNT], n = charac_list(CF_TABLE, cols);

	sb_init(&b);
	table_header(&b, cols, n);
	for (size_t i = 0; i < t->n; i++) {
		const struct charac *c = &t->row[i];
		for (int j = 0; j < n; j++)
			report_value(&b, cols[j], c->v[cols[j]], 9);
		sb_printf(&b, "  %s\n", solve_code(c->status));
	}
	if (table_failures(t)) {
		sb_printf(&b, "%zu of %zu poses could not be solved (see the status column)\n",
		          table_failures(t), t->n);
		usable_range(&b, t);
	}
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
}

static void csv_row(const struct charac *c, struct strbuf *b)
{
	for (int j = 0; j < CH_COUNT; j++) {
		if (!isnan(c->v[j]))
			sb_num(b, c->v[j]);
		sb_add(b, ",");
	}
	sb_printf(b, "%s\n", solve_code(c->status));
}

void report_csv(const struct table *t, struct strbuf *b)
{
	for (int j = 0; j < CH_COUNT; j++)
		sb_printf(b, "%s,", charac_info(j)->column);
	sb_add(b, "status\n");
	for (size_t i = 0; i < t->n; i++)
		csv_row(&t->row[i], b);
}

/* The kind's rods and their lengths, where its entry lists them. */
static void statics_rods(struct session *s, const struct rig *r)
{
	const struct kind_link *l = r->kind->links;
	struct strbuf b;

	sb_init(&b);
	sb_add(&b, "  links                  ");
	for (int i = 0; l[i].name; i++)
		sb_printf(&b, "%s %s %.3f", i ? "," : "", l[i].name, kind_link_length(&r->g, &l[i]));
	session_out(s, "%s mm\n", sb_str(&b));
	sb_free(&b);
}

/* The steering axis at design: A to the axis top, the five-link's
 * instant screw axis through its points nearest the virtual joints, or
 * the swing arm's pivot axis (the arm without a steering axis). */
static void statics_axis(struct session *s, const struct rig *r, const struct pose *p)
{
	const struct kind *k = r->kind;
	const struct chain *c = &p->c;

	if (k->axis_top == KIND_NO_AXIS) {
		session_out(s, "  arm axis                through (%.3f %.3f %.3f) along (%.4f %.4f %.4f)\n",
		            r->a0.x, r->a0.y, r->a0.z, r->uDE.x, r->uDE.y, r->uDE.z);
		return;
	}
	if (k->links) {
		session_out(s, "  steering axis (instant) (%.3f %.3f %.3f) to (%.3f %.3f %.3f)\n", c->ax.x,
		            c->ax.y, c->ax.z, c->Q.x, c->Q.y, c->Q.z);
		return;
	}
	session_out(s, "  steering axis           A (%.3f %.3f %.3f) to %s (%.3f %.3f %.3f)\n",
	            r->g.pt[PT_A].x, r->g.pt[PT_A].y, r->g.pt[PT_A].z,
	            geom_point_name((int)k->axis_top), c->Q.x, c->Q.y, c->Q.z);
}

static void statics_links(struct session *s, const struct rig *r, const struct pose *p)
{
	const struct geom *g = &r->g;
	const struct kind *k = r->kind;

	session_out(s, "mechanism: %s\n", k->summary);
	session_out(s, "  DOF (Grubler, eq. 3-2)  %d = 6*%d - (5*%d + 4*%d + 3*%d)\n",
	            kind_dof(k), k->bodies, k->revolute + k->prismatic, k->universal, k->spherical);
	if (k->links) {
		statics_rods(s, r);
	} else if (kind_requires(g->kind, PT_B0)) {
		session_out(s, "  tie-rod length          %.3f mm\n", r->l_tie);
		session_out(s, "  lower arm A-D, A-E      %.3f, %.3f mm\n", r->dAD, r->dAE);
	}
	statics_axis(s, r, p);
	session_out(s, "  contact patch           (%.3f %.3f %.3f)\n", r->T0.x, r->T0.y, r->T0.z);
	if (isfinite(r->k0))
		session_out(s, "  patch rise per arm turn %.3f mm/rad\n", r->k0);
	session_out(s, "vehicle: track %.1f mm, wheelbase %.1f mm, turning radius %.1f mm, rear axle to CG %.1f mm\n",
	            vehicle_track(&r->veh, g), r->veh.wheelbase, r->veh.turn_radius, r->veh.rear_to_cg);
}

static const char *carrier_name(enum geom_carrier c)
{
	return c == CARRIER_ARM ? "the lower arm" : "the upright";
}

/* The accessories at design, when the design has them (help arb, help
 * spring); their characteristics at design are in the list above. */
static void statics_accessories(struct session *s, const struct rig *r, const struct charac *c)
{
	const struct geom *g = &r->g;
	double l = arb_lever_length(g);
	struct arb_roll a;
	struct arb_wheel w;

	if (geom_has(g, PT_L)) {
		session_out(s, "anti-roll bar: attachment L on %s, ", carrier_name(g->arb_carrier));
		if (isnan(l))
			session_out(s, "l_effective not defined (arb-lever, or L0 and K)\n");
		else
			session_out(s, "l_effective %.3f mm (%s)\n", l,
			            g->arb_lever > 0 ? "arb-lever" : "L0 from the axis through K");
		if (geom_has(g, PT_L0))
			session_out(s, "  drop link L-L0          %.3f mm\n", v3_dist(g->pt[PT_L], g->pt[PT_L0]));
		charac_arb(c, &w);
		arb_at_design(r, &w, &a);
		if (!isnan(a.ratio_eq))
			session_out(s, "  eq. 3-29 roll ratio     %.4f deg/deg, roll stiffness %.1f N.m/deg\n",
			            a.ratio_eq, a.roll_k_eq);
		if (!isnan(a.ratio))
			session_out(s, "  exact roll ratio        %.4f deg/deg, roll stiffness %.1f N.m/deg\n",
			            a.ratio, a.roll_k);
		session_out(s, "  (arb-rate %g N.m/deg of twist; roll stiffness = rate x ratio^2)\n",
		            r->veh.arb_rate);
	}
	if (geom_has(g, PT_S) || geom_has(g, PT_S0))
		session_out(s, "spring/damper: S on %s, S0 on the body, spring-rate %g N/mm%s\n",
		            carrier_name(g->spring_carrier), r->veh.spring_rate,
		            spring_defined(g) ? "" : " (needs both S and S0)");
}

int report_statics(struct session *s)
{
	const struct rig *r = session_rig(s);
	struct pose p;
	struct charac c;

	if (!r)
		return -1;
	solve_pose(r, 0, 0, NULL, &p);
	charac_compute(r, &p, CM_ALL, &c); /* every characteristic, and the accessories' */
	session_out(s, "statics at design (%s, %s wheel; forward %s, outward %s):\n",
	            kind_name(r->g.kind), r->g.frame.side == SIDE_LEFT ? "left" : "right",
	            r->g.frame.fwd > 0 ? "+x" : "-x", r->g.frame.out > 0 ? "+y" : "-y");
	report_charac(s, &c);
	if (p.status == SOLVE_OK) {
		statics_links(s, r, &p);
		statics_accessories(s, r, &c);
		report_ride(s, r, &c);
	}
	return 0;
}
