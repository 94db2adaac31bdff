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

/* One name per thing: a characteristic's or metric's CSV column is its
 * name (a metric's - as _) and its unit (lower case, . left out, / as
 * _per_, % as pct), derived here from the tables, so that arm_rc and
 * arm_rc_height_mm cannot be two names of one quantity again. */
static void column_of(const char *name, const char *unit, char *out, size_t size)
{
	size_t n = 0;
	for (const char *p = name; *p && n + 1 < size; p++)
		out[n++] = *p == '-' ? '_' : *p;
	if (*unit && n + 1 < size)
		out[n++] = '_';
	for (const char *p = unit; *p && n + 6 < size; p++) {
		if (*p == '.')
			continue;
		if (*p == '/') {
			memcpy(out + n, "_per_", 5);
			n += 5;
		} else if (*p == '%') {
			memcpy(out + n, "pct", 3);
			n += 3;
		} else
			out[n++] = (char)(*p >= 'A' && *p <= 'Z' ? *p + 32 : *p);
	}
	out[n] = '\0';
}

static void test_one_name(void)
{
	char want[96];
	int bad = 0;

	for (int i = 0; i < CH_COUNT; i++) {
		const struct charac_info *c = charac_info(i);
		column_of(c->name, c->unit, want, sizeof want);
		if (strcmp(want, c->column) != 0) {
			tap_ok(0, "characteristic %s: column %s, from its name and unit %s", c->name, c->column, want);
			bad++;
		}
	}
	for (int i = 0; i < MT_COUNT; i++) {
		const struct metric_info *m = metric_info(i);
		column_of(m->name, m->unit, want, sizeof want);
		if (strcmp(want, m->column) != 0) {
			tap_ok(0, "metric %s: column %s, from its name and unit %s", m->name, m->column, want);
			bad++;
		}
	}
	tap_ok(bad == 0, "every characteristic's and metric's CSV column is its name and unit (%d of %d)",
	       CH_COUNT + MT_COUNT - bad, CH_COUNT + MT_COUNT);
}

int main(void)
{
	test_lists();
	test_constrain();
	test_one_name();
	return tap_done();
}
