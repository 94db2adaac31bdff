/* report-loads.c - the load cases and the static loads as text: one case
 * in full (every member's axial force, every joint's force vector, the
 * strut, the steering, jacking and the force-based centres), or a table
 * of many (axial forces and joint magnitudes, one column per case).
 * Numbers come from the engine (loads.h). */
#include "report.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine.h"

#define WIDE 78  /* a table block's width */

static const char *const at_name[] = { [LOAD_AT_CONTACT] = "contact", [LOAD_AT_CENTRE] = "wheel-centre" };

static void wheel_row(struct strbuf *b, const struct load_wheel *w, int pad)
{
	report_num(b, w->fx, 9, 1);
	report_num(b, w->fy, 9, 1);
	report_num(b, w->fz, 9, 1);
	report_num(b, w->mz, 7, 1);
	sb_printf(b, "  %-*s", pad, at_name[w->at]);
}

void report_cases(struct session *s, const struct design *d, int id)
{
	const struct load_spec *sp = &d->loads;
	struct strbuf b;

	sb_init(&b);
	sb_add(&b, "load cases (N, N.m; the tyre's axes: x along the heading, y left, z up):\n");
	sb_printf(&b, "  %-17s%9s%9s%9s%7s  %-12s  the other wheel: Fx, Fy, Fz\n", "case", "Fx", "Fy", "Fz", "Mz", "at");
	for (int i = 0; i < loads_case_count(sp); i++) {
		struct load_pair p;
		const char *why;
		if (id >= 0 && i != id)
			continue;
		sb_printf(&b, "  %-17s", loads_case_name(sp, i));
		if ((why = loads_case_pair(sp, &d->veh, &d->g, i, &p)) != NULL) {
			sb_printf(&b, "%s\n", why);
			continue;
		}
		wheel_row(&b, &p.mod, 12);
		report_num(&b, p.other.fx, 9, 1);
		report_num(&b, p.other.fy, 9, 1);
		report_num(&b, p.other.fz, 9, 1);
		sb_add(&b, "\n");
		if (id >= 0)
			sb_printf(&b, "  %s\n", loads_case_summary(sp, i));
	}
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
}

/* The case's pair and both wheels' loads: NULL, or why not. */
static const char *solve_case(const struct design *d, const struct load_pose *lp, int id,
                              struct load_pair *p, struct load_axle *ax)
{
	const char *why = loads_case_pair(&d->loads, &d->veh, &d->g, id, p);

	if (why)
		return why;
	if (loads_axle(&lp->fm, lp->mir, p, d->steer.pinion_radius, ax) != LOAD_OK)
		return ax->why;
	return NULL;
}

static void header(struct strbuf *b, const struct load_pose *lp)
{
	sb_printf(b, "at travel %g mm, rack %g mm (N, tension +; help loads)\n", lp->p.travel, lp->p.rack);
}

/* --- one case in full -------------------------------------------------- */

static const char *held_by(const struct loads *w, const struct vehicle *v)
{
	if (w->wheel_torque == 0)
		return "nothing (none to hold)";
	if (w->wheel_torque > 0)
		return w->shaft ? "the inboard brakes, through the drive shaft" : "the brakes, on the upright";
	return w->shaft ? "the drive shaft" : v->front_driven ? "the brakes" : "the brakes (the axle is not driven)";
}

static void members_full(struct strbuf *b, const struct loads *w)
{
	sb_add(b, "members: axial force\n");
	for (int i = 0; i < LM_COUNT; i++) {
		const struct load_name *n = loads_member_info(i);
		if (isnan(w->member[i]))
			continue;
		sb_printf(b, "  %-12s", n->name);
		report_num(b, w->member[i], 10, 1);
		sb_printf(b, "  %s", n->summary);
		if (i == LM_SPRING)
			sb_printf(b, "; holds %.1f N of vertical wheel load", w->wheel_load);
		sb_add(b, "\n");
	}
}

static void joint_row(struct strbuf *b, const char *name, vec3 f, const char *summary)
{
	sb_printf(b, "  %-12s", name);
	report_num(b, f.x, 10, 1);
	report_num(b, f.y, 10, 1);
	report_num(b, f.z, 10, 1);
	report_num(b, v3_norm(f), 10, 1);
	sb_printf(b, "  %s\n", summary);
}

static void joints_full(struct strbuf *b, const struct load_axle *ax)
{
	const struct loads *w = &ax->wheel[0];

	sb_add(b, "joints: the force of the part nearer the wheel on the part nearer the body\n");
	sb_printf(b, "  %-12s%10s%10s%10s%10s\n", "", "x", "y", "z", "|F|");
	for (int i = 0; i < LJ_COUNT; i++) {
		vec3 f = i == LJ_K ? ax->K : w->joint[i];
		if (v3_finite(f))
			joint_row(b, loads_joint_info(i)->name, f, loads_joint_info(i)->summary);
	}
	if (v3_finite(w->upper_moment))
		sb_printf(b, "  the single upper-arm axis also takes %.1f N.m (about C0)\n", v3_norm(w->upper_moment));
	if (v3_finite(w->pivot_moment))
		sb_printf(b, "  the arm's pivot also takes %.1f N.m (about D, across the axis)\n", v3_norm(w->pivot_moment));
}

static void strut_full(struct strbuf *b, const struct load_pose *lp, const struct load_pair *p,
                       const struct loads *w)
{
	double t = isnan(w->member[LM_DROP_LINK]) ? 0 : w->member[LM_DROP_LINK];
	vec3 e;
	const char *why;

	if (isnan(w->side_load))
		return;
	sb_printf(b, "strut: side load %.1f N (the rod's force across its axis), rod bending %.1f N.m at the guide C\n",
	          w->side_load, w->bending);
	if ((why = loads_cancel(&lp->fm, &p->mod, t, &e)) != NULL) {
		sb_printf(b, "  no spring offset cancels it: %s\n", why);
		return;
	}
	sb_printf(b, "  cancelled by the spring's line moved by (%.1f, %.1f, %.1f) mm, %.1f mm across it,\n",
	          e.x, e.y, e.z, v3_norm(e));
	if (loads_cancel_tilt(&lp->fm, &p->mod, t, &e) == NULL)
		sb_printf(b, "  or turned about its top by %.1f deg, to the axis (%.4f, %.4f, %.4f)\n",
		          acos(fmin(1, v3_dot(e, lp->fm.spring_dir))) * 180 / M_PI, e.x, e.y, e.z);
}

static void vehicle_full(struct strbuf *b, const struct design *d, const struct load_pose *lp,
                         const struct load_axle *ax)
{
	struct pose p;
	struct charac ch;
	const struct rig *r = lp->fm.r;
	double dive, lift;

	if (r->steers) { /* an axle without a rack has no steering */
		sb_add(b, "steering: rack force ");
		report_num(b, ax->rack, 0, 1);
		sb_add(b, " N (both tie rods, + along +y), steering-wheel torque ");
		report_num(b, ax->wheel_torque, 0, 2);
		sb_add(b, " N.m (no assist)\n");
	}
	sb_add(b, "jacking: this wheel ");
	report_num(b, ax->wheel[0].jacking, 0, 1);
	sb_add(b, " N, both wheels ");
	report_num(b, ax->jacking, 0, 1);
	sb_printf(b, " N (+ lifts the body; %.4f N per N of lateral force)\n", lp->fm.jack);
	charac_solve(r, lp->p.travel, lp->p.rack, CM(CG_PAIR), NULL, &p, &ch);
	sb_add(b, "roll centre: force-based ");
	if (isnan(ax->frc_height))
		sb_add(b, "- (no lateral force)");
	else
		sb_printf(b, "%.1f mm", ax->frc_height);
	sb_printf(b, "; the jacking lines cross at %.1f mm (lateral ", ax->lines_height);
	report_num(b, ax->lines_lateral, 0, 1);
	sb_printf(b, "); kinematic %.1f mm\n", ch.v[CH_RC_HEIGHT]);
	loads_anti(&lp->fm, &dive, &lift);
	sb_printf(b, "anti-dive %.1f %% (kinematic %.1f)", dive, ch.v[CH_ANTI_DIVE]);
	if (d->veh.front_driven)
		sb_printf(b, ", anti-lift %.1f %% (kinematic %.1f)", lift, ch.v[CH_ANTI_LIFT]);
	sb_add(b, ", force-based\n");
}

void report_loads_case(struct session *s, const struct design *d, const struct load_pose *lp, int id)
{
	struct load_pair p;
	struct load_axle ax;
	struct strbuf b;
	const char *why = solve_case(d, lp, id, &p, &ax);

	sb_init(&b);
	sb_printf(&b, "loads under %s ", loads_case_name(&d->loads, id));
	header(&b, lp);
	sb_printf(&b, "  %s\n", loads_case_summary(&d->loads, id));
	if (why) {
		sb_printf(&b, "  not solved: %s\n", why);
		session_out(s, "%s", sb_str(&b));
		sb_free(&b);
		return;
	}
	sb_printf(&b, "  %-14s%9s%9s%9s%7s  %s\n", "load", "Fx", "Fy", "Fz", "Mz", "at (tyre axes, N and N.m)");
	sb_printf(&b, "  %-14s", "this wheel");
	wheel_row(&b, &p.mod, 0);
	sb_printf(&b, "\n  %-14s", "other wheel");
	wheel_row(&b, &p.other, 0);
	sb_printf(&b, "\n  wheel torque %.1f N.m, held by %s\n", fabs(ax.wheel[0].wheel_torque),
	          held_by(&ax.wheel[0], &d->veh));
	members_full(&b, &ax.wheel[0]);
	joints_full(&b, &ax);
	strut_full(&b, lp, &p, &ax.wheel[0]);
	vehicle_full(&b, d, lp, &ax);
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
}

/* --- a table of cases --------------------------------------------------- */

enum { ROW_FX, ROW_FY, ROW_FZ, ROW_MEMBER, ROW_JOINT = ROW_MEMBER + LM_COUNT,
       ROW_SIDE = ROW_JOINT + LJ_COUNT, ROW_BENDING, ROW_RACK, ROW_WHEEL, ROW_JACK, ROW_FRC, ROW_COUNT };

static double row_value(const struct load_pair *p, const struct load_axle *ax, int row)
{
	const struct loads *w = &ax->wheel[0];

	switch (row) {
	case ROW_FX: return p->mod.fx;
	case ROW_FY: return p->mod.fy;
	case ROW_FZ: return p->mod.fz;
	case ROW_SIDE: return w->side_load;
	case ROW_BENDING: return w->bending;
	case ROW_RACK: return ax->rack;
	case ROW_WHEEL: return ax->wheel_torque;
	case ROW_JACK: return ax->jacking;
	case ROW_FRC: return ax->frc_height;
	}
	if (row < ROW_JOINT)
		return w->member[row - ROW_MEMBER];
	return v3_norm(row - ROW_JOINT == LJ_K ? ax->K : w->joint[row - ROW_JOINT]);
}

static void row_name(struct strbuf *b, int row)
{
	static const char *const fixed[ROW_COUNT] = {
		[ROW_FX] = "load Fx", [ROW_FY] = "load Fy", [ROW_FZ] = "load Fz",
		[ROW_SIDE] = "side load", [ROW_BENDING] = "bending N.m", [ROW_RACK] = "rack",
		[ROW_WHEEL] = "steering N.m", [ROW_JACK] = "jacking", [ROW_FRC] = "force rc mm",
	};
	if (fixed[row])
		sb_printf(b, "  %-13s", fixed[row]);
	else if (row < ROW_JOINT)
		sb_printf(b, "  %-13s", loads_member_info(row - ROW_MEMBER)->name);
	else
		sb_printf(b, "  |%s|%-*s", loads_joint_info(row - ROW_JOINT)->name,
		          11 - (int)strlen(loads_joint_info(row - ROW_JOINT)->name), "");
}

struct column {
	const char *name, *why;
	struct load_pair p;
	struct load_axle ax;
	int width;
};

/* Rows that have a number in some column of the block. */
static int row_shown(const struct column *c, int n, int row)
{
	for (int i = 0; i < n; i++)
		if (!c[i].why && !isnan(row_value(&c[i].p, &c[i].ax, row)))
			return 1;
	return 0;
}

static void block(struct strbuf *b, const struct column *c, int n)
{
	sb_printf(b, "  %-13s", "");
	for (int i = 0; i < n; i++)
		sb_printf(b, "%*s", c[i].width, c[i].name);
	sb_add(b, "\n");
	for (int row = 0; row < ROW_COUNT; row++) {
		if (!row_shown(c, n, row))
			continue;
		row_name(b, row);
		for (int i = 0; i < n; i++)
			if (c[i].why)
				sb_printf(b, "%*s", c[i].width, row ? "" : "(not solved)");
			else
				report_num(b, row_value(&c[i].p, &c[i].ax, row), c[i].width, 1);
		sb_add(b, "\n");
	}
	for (int i = 0; i < n; i++)
		if (c[i].why)
			sb_printf(b, "  %s: %s\n", c[i].name, c[i].why);
}

void report_loads_table(struct session *s, const struct design *d, const struct load_pose *lp,
                        const int *ids, int n)
{
	struct column *c = xcalloc((size_t)n, sizeof *c);
	struct strbuf b;
	int first = 0, width = 15;

	for (int i = 0; i < n; i++) {
		c[i].name = loads_case_name(&d->loads, ids[i]);
		c[i].why = solve_case(d, lp, ids[i], &c[i].p, &c[i].ax);
		c[i].width = (int)strlen(c[i].name) + 2 > 10 ? (int)strlen(c[i].name) + 2 : 10;
	}
	sb_init(&b);
	sb_add(&b, "loads ");
	header(&b, lp);
	sb_add(&b, "  members: axial force; |J|: a joint's force, the outer part's on the inner\n");
	for (int i = 0; i <= n; i++) {
		if (i == n || (width + c[i].width > WIDE && i > first)) {
			block(&b, c + first, i - first);
			first = i;
			width = 15;
		}
		if (i < n)
			width += c[i].width;
	}
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
	free(c);
}
