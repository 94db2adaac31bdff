/* loads-metric.c - the loads' scalar metrics of a design (loads.h), for
 * metric.c: at the design pose, the strut's side load and its cancelling
 * spring offset under the static case, the largest ball-joint and
 * member force over every case, and the axle's jacking force when this
 * wheel is outside a turn.  No I/O. */
#include "loads.h"

#include "design.h"

/* The largest ball-joint force (A, B, C) and |axial force| of one wheel. */
static void largest(const struct loads *w, double *joint, double *member)
{
	static const int ball[] = { LJ_A, LJ_B, LJ_C };

	for (size_t i = 0; i < sizeof ball / sizeof ball[0]; i++)
		if (v3_finite(w->joint[ball[i]]))
			*joint = dmax(*joint, v3_norm(w->joint[ball[i]]));
	for (int i = 0; i < LM_COUNT; i++)
		if (!isnan(w->member[i]))
			*member = dmax(*member, fabs(w->member[i]));
}

static void blank(struct load_metrics *m, const char *why)
{
	m->side = m->offset = m->joint = m->member = m->jacking = NAN;
	m->why = why;
}

void loads_metrics(const struct design *d, const struct rig *r, struct load_metrics *m)
{
	struct load_pose lp;
	double joint = 0, member = 0;
	int outer = loads_case_find(&d->loads, "corner-outer");

	blank(m, NULL);
	if (loads_pose(r, 0, 0, NULL, &lp) != LOAD_OK) {
		blank(m, lp.p.status != SOLVE_OK ? solve_reason(lp.p.status) : lp.fm.why);
		return;
	}
	for (int id = 0; id < loads_case_count(&d->loads); id++) {
		struct load_pair p;
		struct load_axle ax;
		const char *why = loads_case_pair(&d->loads, &d->veh, &d->g, id, &p);
		if (why || loads_axle(&lp.fm, lp.mir, &p, d->steer.pinion_radius, &ax) != LOAD_OK) {
			blank(m, why ? why : ax.why);
			return;
		}
		largest(&ax.wheel[0], &joint, &member);
		if (id == 0) { /* static */
			vec3 e;
			double t = ax.wheel[0].member[LM_DROP_LINK];
			m->side = ax.wheel[0].side_load;
			if (!isnan(m->side) && loads_cancel(&lp.fm, &p.mod, isnan(t) ? 0 : t, &e) == NULL)
				m->offset = v3_norm(e);
		}
		if (id == outer)
			m->jacking = ax.jacking;
	}
	m->joint = joint;
	m->member = member;
	if (isnan(m->side))
		m->why = "only a MacPherson strut has a side load";
}
