/* test-charac.c - the flags of the characteristic table and the lists made
 * from them.
 *
 * The constraint operands are the metric table's (metric.c): every
 * characteristic flagged CF_CONSTRAIN must be a metric of the same name
 * ('_' typed as '-') that needs only the design pose, and on every preset
 * that metric must be the characteristic at design, solved here on a rig
 * of its own; conversely no design-pose metric named after a
 * characteristic may lack the flag.  The other flags nest as the front
 * ends need: what the TUI cycles and what the cost weighs are plottable,
 * and charac_list gives exactly the flagged ids in table order. */
#include <math.h>
#include <string.h>

#include "engine.h"
#include "preset-load.h"
#include "tap.h"

/* The metric named like characteristic id ('_' -> '-'), or -1. */
static int metric_of(int id)
{
	char name[64];
	snprintf(name, sizeof name, "%s", charac_info(id)->name);
	for (char *p = name; *p; p++)
		if (*p == '_')
			*p = '-';
	return metric_find(name);
}

static void test_constrain(void)
{
	for (int id = 0; id < CH_COUNT; id++) {
		int m = metric_of(id), flagged = (charac_info(id)->flags & CF_CONSTRAIN) != 0;
		int design_only = m >= 0 && metric_info(m)->needs == MN_DESIGN;
		if (flagged || design_only)
			tap_ok(flagged == design_only, "%s: CF_CONSTRAIN %s and a design-pose metric %s",
			       charac_info(id)->name, flagged ? "set" : "not set",
			       design_only ? metric_info(m)->name : "none");
	}
	for (size_t k = 0; preset_name(k); k++) {
		struct design d;
		struct rig r;
		struct pose p;
		struct charac c;
		double mv[MT_COUNT];
		int ids[CH_COUNT], n = charac_list(CF_CONSTRAIN, ids);
		double e = 0;

		preset_load(preset_name(k), &d);
		metric_eval(&d, METRIC_ALL | METRIC_ACCESSORY, mv, NULL);
		if (solve_setup(&r, &d.g, &d.veh, NULL) != SOLVE_OK ||
		    charac_solve(&r, 0, 0, CM_ALL, NULL, &p, &c) != SOLVE_OK) {
			tap_ok(0, "%s: the design pose solves", preset_name(k));
			continue;
		}
		for (int i = 0; i < n; i++) {
			double a = mv[metric_of(ids[i])], b = c.v[ids[i]];
			e = isnan(a) && isnan(b) ? e : fmax(e, fabs(a - b));
		}
		tap_ok(n > 0 && e == 0, "%s: the %d constraint characteristics are their metrics at design (%.1e)",
		       preset_name(k), n, e);
	}
}

static void test_lists(void)
{
	int ids[CH_COUNT], n, bad = 0;

	for (int id = 0; id < CH_COUNT; id++) {
		unsigned f = charac_info(id)->flags;
		if (((f & CF_TUI) || (f & CF_COST) || (f & CF_CONSTRAIN)) && !(f & CF_PLOT))
			bad++, tap_ok(0, "%s: shown, weighed or constrained, so plottable", charac_info(id)->name);
	}
	tap_ok(!bad, "every TUI curve, cost term and constraint operand is plottable");
	for (unsigned flag = CF_TABLE; flag <= CF_CONSTRAIN; flag <<= 1) {
		int want = 0, ordered = 1;
		n = charac_list(flag, ids);
		for (int id = 0; id < CH_COUNT; id++)
			want += (charac_info(id)->flags & flag) != 0;
		for (int i = 0; i < n; i++)
			ordered &= (charac_info(ids[i])->flags & flag) && (i == 0 || ids[i - 1] < ids[i]);
		tap_ok(n == want && ordered && n > 0, "flag %#x: charac_list gives the %d flagged ids in order",
		       flag, want);
	}
	n = charac_list(CF_TABLE, ids);
	tap_ok(n >= 2 && ids[0] == CH_TRAVEL && ids[1] == CH_RACK,
	       "the sweep table starts with its two variables, travel and rack");
}

int main(void)
{
	test_lists();
	test_constrain();
	return tap_done();
}
