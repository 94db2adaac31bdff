/* cmd-topo.c - the topology of a design: type (switch, restoring the kept
 * points or building the equivalent, topo.h), and the table of what the
 * two topologies share at design. */
#include <math.h>
#include <string.h>
#include <strings.h>

#include "engine.h"
#include "cmd.h"
#include "cmd-topo.h"
#include "compare.h"
#include "handlers.h"
#include "report.h"

static const struct choice hows[] = {
	{ "build", TOPO_BUILD }, { "keep", TOPO_KEEP }, { NULL, 0 } };

/* The figures the construction makes equal at design, then two it does
 * not (second order): for both designs. */
struct figures {
	double v[CH_COUNT];       /* at design */
	double gain, rate;        /* camber and toe per mm of travel, deg/mm */
	double lo[2], hi[2];      /* camber and roll-centre height at -80 and +80 mm */
	int ok;
};

/* Matched at design: the characteristics with CF_EQUIV (charac.h).  Not
 * matched: these two at +-FAR_TRAVEL. */
static const int far_ids[2] = { CH_CAMBER, CH_RC_HEIGHT };
#define FAR_TRAVEL 80.0

static void at_travel(const struct rig *r, double t, double out[2])
{
	struct pose p;
	struct charac c;

	out[0] = out[1] = NAN;
	if (charac_solve(r, t, 0, charac_mask_ids(far_ids, 2), NULL, &p, &c) == SOLVE_OK)
		for (int k = 0; k < 2; k++)
			out[k] = c.v[far_ids[k]];
}

static void measure(const struct geom *g, const struct vehicle *v, struct figures *f)
{
	struct rig r;
	struct pose p;
	struct charac c;

	f->ok = 0;
	if (solve_setup(&r, g, v, NULL) != SOLVE_OK ||
	    charac_solve(&r, 0, 0, charac_mask_flag(CF_EQUIV), NULL, &p, &c) != SOLVE_OK)
		return;
	memcpy(f->v, c.v, sizeof f->v);
	f->gain = vel_camber_rate(&p.c);
	f->rate = vel_toe_rate(&p.c, r.fwd, r.out);
	at_travel(&r, -FAR_TRAVEL, f->lo);
	at_travel(&r, FAR_TRAVEL, f->hi);
	f->ok = 1;
}

static void row(struct strbuf *b, const char *label, const char *unit, double x, double y, int dec)
{
	sb_printf(b, "  %-16s %-6s", label, unit);
	report_num(b, x, 12, dec);
	report_num(b, y, 12, dec);
	report_num(b, y - x, 12, dec);
	sb_add(b, "\n");
}

void topo_table(struct strbuf *b, const struct geom *a, const struct geom *g,
                const struct vehicle *v)
{
	struct figures x, y;
	char label[40];
	int ids[CH_COUNT], nids = charac_list(CF_EQUIV, ids);

	measure(a, v, &x);
	measure(g, v, &y);
	if (!x.ok || !y.ok) {
		sb_add(b, "  (one of the designs does not solve at design)\n");
		return;
	}
	sb_printf(b, "  %-23s %12s %12s %12s\n", "at design", kind_name(a->kind), kind_name(g->kind),
	          "difference");
	for (int i = 0; i < nids; i++) {
		const struct charac_info *in = charac_info(ids[i]);
		row(b, in->name, in->unit, x.v[ids[i]], y.v[ids[i]], 4);
	}
	row(b, "camber-gain", "deg/mm", x.gain, y.gain, 6);
	row(b, "bump-steer", "deg/mm", x.rate, y.rate, 6);
	sb_printf(b, "  second order (not matched) at %g and +%g mm\n", -FAR_TRAVEL, FAR_TRAVEL);
	for (int k = 0; k < 2; k++) {
		const char *name = charac_info(far_ids[k])->name, *unit = charac_info(far_ids[k])->unit;
		snprintf(label, sizeof label, "%s %g", name, -FAR_TRAVEL);
		row(b, label, unit, x.lo[k], y.lo[k], k ? 2 : 4);
		snprintf(label, sizeof label, "%s +%g", name, FAR_TRAVEL);
		row(b, label, unit, x.hi[k], y.hi[k], k ? 2 : 4);
	}
}

/* What a switch did, and the table against the design before it. */
static void report(struct session *s, const struct geom *before, enum topo_done done)
{
	const struct geom *g = &s->d.g;
	struct strbuf b;
	unsigned own = kind_get(g->kind)->own;

	if (done == TOPO_SAME || done == TOPO_LITERAL)
		return;
	sb_init(&b);
	sb_printf(&b, "%s:", kind_name(g->kind));
	for (int i = 0; i < PT_COUNT; i++)
		if (own & (1u << i) && geom_has(g, i))
			sb_printf(&b, " %s", geom_point_name(i));
	sb_printf(&b, " %s; the %s's own points are kept (type %s restores them)\n",
	          done == TOPO_BUILT ? "built as the equivalent design" : "restored as kept",
	          kind_name(before->kind), kind_name(before->kind));
	for (int i = 0; done == TOPO_BUILT && i < PT_COUNT; i++)
		if (own & (1u << i) && geom_has(g, i))
			sb_printf(&b, "  %-3s %10.3f %10.3f %10.3f  %s\n", geom_point_name(i), g->pt[i].x,
			          g->pt[i].y, g->pt[i].z, kind_point_summary(g->kind, i));
	topo_table(&b, before, g, &s->d.veh);
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
}

/* Kind k's kept points, about to be used, when shared points have moved
 * since they were kept: one warning naming them. */
static void warn_stale(struct session *s, enum geom_kind k)
{
	unsigned moved = topo_moved_since_kept(&s->d.g, &s->d.topo, k);
	char names[80] = "";

	if (!moved)
		return;
	for (int i = 0; i < PT_COUNT; i++)
		if (moved & (1u << i))
			snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s",
			         *names ? ", " : "", geom_point_name(i));
	session_warn(s, "%s moved since the %s's points were kept, so they are not its equivalent"
	             " any more (type %s build rebuilds it)", names, kind_name(k), kind_name(k));
}

int cmd_type(struct session *s, int argc, char **argv)
{
	struct geom before = s->d.g;
	enum topo_done done;
	const char *why;
	int k, how = TOPO_AUTO;
	struct lookup l;

	if (argc == 1) {
		session_out(s, "%s\n", kind_name(s->d.g.kind));
		return 0;
	}
	k = kind_find(argv[1]);
	if (k < 0)
		return kind_unknown(s, argv[1]);
	if (argc == 3) {
		int rc = choice_lookup(hows, argv[2], &how, &l);
		if (rc < 0)
			return lookup_error(s, "type option", rc, &l, argv[2], choice_list(hows));
	}
	if (how == TOPO_BUILD && k == (int)s->d.g.kind)
		return session_err(s, "the design is a %s already; build makes another topology",
		                   kind_name((enum geom_kind)k));
	if (how == TOPO_AUTO)
		warn_stale(s, (enum geom_kind)k);
	why = topo_switch(&s->d.g, &s->d.topo, &s->d.equiv, (enum geom_kind)k, (enum topo_how)how,
	                  &done);
	if (why)
		return session_err(s, "cannot build the %s: %s (type %s keep reads the points as they are)",
		                   kind_name((enum geom_kind)k), why, kind_name((enum geom_kind)k));
	report(s, &before, done);
	return 0;
}

const char *topo_other_why(struct session *s, enum geom_kind k, struct design *out,
                           enum topo_done *done)
{
	static char msg[200];
	const char *why;

	*out = s->d;
	if (k == s->d.g.kind)
		return "the design is that topology already";
	warn_stale(s, k);
	why = topo_view(&s->d.g, &s->d.topo, &s->d.equiv, k, &out->g, done);
	if (why) {
		snprintf(msg, sizeof msg, "cannot build the %s: %s", kind_name(k), why);
		return msg;
	}
	if (*done == TOPO_LITERAL) {
		snprintf(msg, sizeof msg, "the %s cannot be built from a %s: %s", kind_name(k),
		         kind_name(s->d.g.kind), kind_get(s->d.g.kind)->own
		         ? "the design has none of its own points to build it from"
		         : "it has no points of its own that another topology could be built from");
		return msg;
	}
	topo_store_init(&out->topo);
	return NULL;
}

int topo_other(struct session *s, enum geom_kind k, struct design *out, enum topo_done *done)
{
	const char *why = topo_other_why(s, k, out, done);
	return why ? session_err(s, "%s", why) : 0;
}

int compare_topology(struct session *s, int argc, char **argv)
{
	struct design other;
	enum topo_done done;
	enum geom_kind k = kind_other(s->d.g.kind);
	struct strbuf b;
	int rc;

	(void)argv;
	if (argc > 2)
		return session_err(s, "expected at most a topology after 'compare topology'");
	if (argc == 2) {
		int f = kind_find(argv[1]);
		if (f < 0)
			return kind_unknown(s, argv[1]);
		k = (enum geom_kind)f;
	}
	if (topo_other(s, k, &other, &done) < 0)
		return -1;
	if ((rc = compare_report(s, &s->d, kind_name(s->d.g.kind), &other, kind_name(k))) < 0)
		return rc;
	sb_init(&b);
	sb_printf(&b, "the %s: %s\n", kind_name(k), done == TOPO_BUILT
	          ? "built as the equivalent design (type builds the same)"
	          : "its kept points (type restores them)");
	topo_table(&b, &s->d.g, &other.g, &s->d.veh);
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
	return 0;
}
