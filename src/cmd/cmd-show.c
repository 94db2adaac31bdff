/* cmd-show.c - show: read any part of the design or of the last results. */
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "cost-cmd.h"
#include "handlers.h"
#include "engine.h"
#include "param.h"
#include "report.h"

static void point_line(struct session *s, int i, int has, vec3 v, const char *what)
{
	if (has)
		session_out(s, "  %-3s %10.3f %10.3f %10.3f  %s\n", geom_point_name(i), v.x, v.y, v.z, what);
	else
		session_out(s, "  %-3s %32s  %s\n", geom_point_name(i), "(not defined)", what);
}

/* The own points kept for the inactive kind k (topo.h). */
static void kept_points(struct session *s, enum geom_kind k)
{
	const struct topo_store *t = &s->d.topo;

	if (!t->has[k]) {
		session_out(s, "%s's own: none kept (type %s builds the equivalent design)\n",
		            kind_name(k), kind_name(k));
		return;
	}
	session_out(s, "%s's own, kept (type %s restores them):\n", kind_name(k), kind_name(k));
	for (int i = 0; i < PT_COUNT; i++)
		if (topo_owns(k, i) && (t->has[k] & (1u << i) || kind_requires(k, i)))
			point_line(s, i, (t->has[k] & (1u << i)) != 0, t->pt[k][i], kind_point_summary(k, i));
}

static int show_points(struct session *s)
{
	const struct geom *g = &s->d.g;
	session_out(s, "%s: hard points (mm), forward %s, outward %s, %s wheel\n",
	            kind_name(g->kind), g->frame.fwd > 0 ? "+x" : "-x",
	            g->frame.out > 0 ? "+y" : "-y", g->frame.side == SIDE_LEFT ? "left" : "right");
	session_out(s, "      %10s %10s %10s\n", "x", "y", "z");
	for (int own = 0; own < 2; own++) {
		session_out(s, own ? "%s's own:\n" : "shared by the topologies:\n", kind_name(g->kind));
		for (int i = 0; i < PT_COUNT; i++) {
			if (!geom_has(g, i) && (!kind_uses(g->kind, i) || kind_accessory(i)))
				continue; /* not used, or an accessory's point not given */
			if (topo_owns(g->kind, i) == own)
				point_line(s, i, geom_has(g, i), g->pt[i], kind_point_summary(g->kind, i));
		}
	}
	for (int k = 0; k < GEOM_NKINDS; k++) /* the other topologies of the axle with points of their own */
		if (k != (int)g->kind && kind_fits((enum geom_kind)k, g->kind) && kind_get((enum geom_kind)k)->own &&
		    (s->d.topo.has[k] || kind_get((enum geom_kind)k)->equiv))
			kept_points(s, (enum geom_kind)k);
	return 0;
}

static int show_params(struct session *s)
{
	size_t n = param_count();
	struct strbuf b;

	sb_init(&b);
	for (size_t i = 0; i < n; i++) {
		const struct param *p = param_get(i);
		size_t start = b.n;
		sb_printf(&b, "  %-14s ", p->name);
		param_format(p, &s->d, &b);
		while (b.n - start < 34)
			sb_add(&b, " ");
		sb_printf(&b, " %-4s %s\n", p->unit, p->help);
	}
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
	return 0;
}

static int show_pose(struct session *s)
{
	char *argv[] = { "solve", "0", "0" };
	return cmd_solve(s, 3, argv);
}

static int show_sweep(struct session *s)
{
	if (!s->have_table)
		return session_err(s, "no sweep yet: run 'sweep travel', 'sweep rack' or 'sweep grid'");
	report_table(s, &s->table);
	return 0;
}

static int show_all(struct session *s)
{
	if (show_points(s) || show_params(s))
		return -1;
	return report_statics(s);
}

static int show_steering(struct session *s)
{
	char *argv[] = { "steer" };
	return cmd_steer(s, 1, argv);
}

static int (*const topic_fn[])(struct session *) = {
	show_points, show_params, report_statics, show_pose, show_sweep, show_all, show_steering, optimize_show,
};
static const struct choice topics[] = {
	{ "points", 0 }, { "params", 1 }, { "statics", 2 }, { "pose", 3 }, { "sweep", 4 },
	{ "all", 5 }, { "steering", 6 }, { "optimize", 7 }, { "optimise", 7 }, { NULL, 0 },
};

int cmd_show(struct session *s, int argc, char **argv)
{
	const char *what = argc > 1 ? argv[1] : "all";
	const struct param *p;
	struct lookup l, lt;
	char dym[80];
	int t, rc;

	if (geom_point_find(what) >= 0) { /* exact point names first: "A" is not "all" */
		char *av[] = { "point", argv[1] };
		return cmd_point(s, 2, av);
	}
	/* Then the topics, then the settings: "show static" is the statics. */
	if ((rc = choice_lookup(topics, what, &t, &lt)) == 0)
		return topic_fn[t](s);
	if (rc == LOOKUP_AMBIGUOUS)
		return lookup_error(s, "topic", rc, &lt, what, NULL);
	if ((p = param_find(what, &l)) != NULL) {
		struct strbuf b;
		sb_init(&b);
		param_format(p, &s->d, &b);
		session_out(s, "%s %s\n", p->name, sb_str(&b));
		sb_free(&b);
		return 0;
	}
	if (lookup_result(&l) == LOOKUP_AMBIGUOUS)
		return lookup_error(s, "setting", LOOKUP_AMBIGUOUS, &l, what, NULL);
	if (!*did_you_mean(&lt, dym, sizeof dym))
		did_you_mean(&l, dym, sizeof dym);
	return session_err(s, "nothing called '%.40s'; expected points, params, statics, pose, sweep, steering, optimize, all, a setting or a point%s", what, dym);
}
