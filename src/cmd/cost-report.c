/* cost-report.c - the cost's make-up (each term's share, and a warning
 * when one term dominates) and the before/after of every metric, for
 * `cost` and `optimize`. */
#include <math.h>

#include "cost-cmd.h"
#include "engine.h"

/* One term's share of the cost above which the weights are called
 * unbalanced: the optimizer then spends its moves on that term alone. */
#define DOMINANT 0.9

void cost_print_shares(struct session *s, const struct cost_result *r, const struct cost_spec *c, int warn)
{
	const char *name[CC_COUNT + 2];
	double part[CC_COUNT + 2];
	int n = 0, top = 0;

	if (c->form == FORM_LITERAL) {
		name[n] = "wheel travel";
		part[n++] = r->travel_part;
	} else
		for (int k = 0; k < CC_COUNT; k++) {
			name[n] = cost_char_name(k);
			part[n++] = r->by_char[k];
		}
	name[n] = "steering";
	part[n++] = r->steer_part;
	if (r->penalty > 0) {
		name[n] = "penalty";
		part[n++] = r->penalty;
	}
	if (!(r->total > 0))
		return;
	session_out(s, "  shares:");
	for (int i = 0; i < n; i++) {
		session_out(s, "%s %s %.1f %%", i ? "," : "", name[i], 100 * part[i] / r->total);
		if (part[i] > part[top])
			top = i;
	}
	session_out(s, "\n");
	if (warn && part[top] > DOMINANT * r->total)
		session_warn(s, "%s is %.1f %% of the cost: an optimizer will spend its moves on it "
		             "(see 'weight', or optimize minimize METRIC)", name[top], 100 * part[top] / r->total);
}

/* The loads' metrics join the report when the run was about them: the
 * objective or a constraint is one. */
static metric_set loads_asked(const struct design *d, int mark)
{
	metric_set m = mark >= 0 && mark < MT_COUNT ? METRIC_BIT(mark) : 0;

	for (int i = 0; i < d->prob.ncons; i++) {
		const struct operand *o[2] = { &d->prob.cons[i].lhs, &d->prob.cons[i].rhs };
		for (int k = 0; k < 2; k++)
			if (o[k]->kind == OPD_METRIC)
				m |= METRIC_BIT(o[k]->metric);
	}
	return m & METRIC_LOADS ? METRIC_LOADS : 0;
}

void metrics_print_change(struct session *s, const struct design *before, const struct design *after,
                          int mark)
{
	double a[MT_COUNT], b[MT_COUNT];
	metric_set want = METRIC_ALL | METRIC_ACCESSORY | loads_asked(after, mark);

	for (int i = 0; i < MT_COUNT; i++)
		a[i] = b[i] = NAN;
	metric_eval(before, want, a, NULL);
	metric_eval(after, want, b, NULL);
	session_out(s, "%-15s %-6s %12s %12s %12s\n", "metric", "unit", "before", "after", "change");
	for (int i = 0; i < MT_COUNT; i++) {
		const struct metric_info *m = metric_info(i);
		if (!(METRIC_BIT(i) & want) || (isnan(a[i]) && isnan(b[i])))
			continue; /* not asked for, or the design has none (an accessory, a swing arm's axis) */
		session_out(s, "%-15s %-6s %12.6g %12.6g %+12.6g%s\n", m->name, m->unit, a[i], b[i], b[i] - a[i],
		            i == mark ? "  (the objective)" : "");
	}
	if (kind_requires(before->g.kind, PT_B0) && kind_requires(after->g.kind, PT_B0))
		session_out(s, "%-15s %-6s %12.6g %12.6g %+12.6g\n", "tie-rod", "mm",
		            v3_dist(before->g.pt[PT_B], before->g.pt[PT_B0]), v3_dist(after->g.pt[PT_B], after->g.pt[PT_B0]),
		            v3_dist(after->g.pt[PT_B], after->g.pt[PT_B0]) - v3_dist(before->g.pt[PT_B], before->g.pt[PT_B0]));
}
