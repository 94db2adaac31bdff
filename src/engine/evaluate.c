/* evaluate.c - the design-level cost, statics and constraints: prepare
 * the rig once, evaluate over it. */
#include "evaluate.h"

#include <math.h>
#include <string.h>

#include "design.h"
#include "metric.h"

void cost_eval(const struct design *d, struct cost_result *out)
{
	struct steer_rig sr;
	const char *why = NULL;

	if (steer_setup(&sr, &d->g, &d->veh, &d->steer, &why) != SOLVE_OK) {
		memset(out, 0, sizeof *out);
		out->why = why ? why : "the design cannot be solved";
		return;
	}
	cost_eval_rig(&d->cost, &sr, out);
}

void cost_statics(const struct design *d, double out[ST_COUNT])
{
	struct steer_rig sr;

	if (steer_setup(&sr, &d->g, &d->veh, &d->steer, NULL) == SOLVE_OK) {
		cost_statics_rig(&sr, out);
		return;
	}
	for (int i = 0; i < ST_COUNT; i++)
		out[i] = NAN;
	out[ST_TIE_ROD] = geom_has(&d->g, PT_B) && geom_has(&d->g, PT_B0)
	                  ? v3_dist(d->g.pt[PT_B], d->g.pt[PT_B0]) : NAN;
}

/* A metric operand: over the rig when there is one. */
static double metric_value(const struct design *d, const struct steer_rig *sr, int id)
{
	double m[MT_COUNT];
	if (!metric_info(id))
		return NAN;
	if (sr)
		metric_eval_rig(d, sr, METRIC_BIT(id), m, NULL);
	else
		metric_eval(d, METRIC_BIT(id), m, NULL);
	return m[id];
}

static double value_at(const struct design *d, const struct steer_rig *sr,
                       const struct operand *o, const double *st)
{
	switch (o->kind) {
	case OPD_NUMBER: return o->value;
	case OPD_COORD: /* a point the design does not have (another topology's): undefined */
		return geom_has(&d->g, o->pt) ? v3_get(d->g.pt[o->pt], o->axis) : NAN;
	case OPD_STATIC: return st[o->id];
	case OPD_METRIC: return metric_value(d, sr, o->metric);
	}
	return NAN;
}

double constraint_violation_rig(const struct design *d, const struct steer_rig *sr,
                                const struct constraint *c, const double statics[ST_COUNT])
{
	double a = value_at(d, sr, &c->lhs, statics), b = value_at(d, sr, &c->rhs, statics), v;
	v = c->less ? a - b : b - a; /* NaN if either is */
	if (c->range) { /* the larger of the two halves' violations */
		double h = value_at(d, sr, &c->hi, statics), w = c->less ? b - h : h - b;
		v = isnan(w) ? w : isnan(v) ? v : fmax(v, w);
	}
	return v;
}

double operand_value(const struct design *d, const struct operand *o)
{
	double st[ST_COUNT] = { 0 };
	if (o->kind == OPD_STATIC)
		cost_statics(d, st);
	return value_at(d, NULL, o, st);
}

double constraint_violation(const struct design *d, const struct constraint *c)
{
	double st[ST_COUNT] = { 0 };
	if (c->lhs.kind == OPD_STATIC || c->rhs.kind == OPD_STATIC || (c->range && c->hi.kind == OPD_STATIC))
		cost_statics(d, st);
	return constraint_violation_rig(d, NULL, c, st);
}

double problem_violation(const struct design *d)
{
	struct steer_rig sr;
	double st[ST_COUNT], v = -INFINITY;
	int have;

	if (d->prob.ncons == 0)
		return 0;
	have = steer_setup(&sr, &d->g, &d->veh, &d->steer, NULL) == SOLVE_OK;
	if (have)
		cost_statics_rig(&sr, st);
	else
		cost_statics(d, st);
	for (int i = 0; i < d->prob.ncons; i++) {
		double c = constraint_violation_rig(d, have ? &sr : NULL, &d->prob.cons[i], st);
		if (isnan(c))
			return INFINITY; /* undefined: broken */
		v = fmax(v, c);
	}
	return v;
}
