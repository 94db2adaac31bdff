/* cmd-design.c - commands that edit the design: type, point, move, set.
 *
 * Handlers validate everything before they write, and the dispatcher
 * restores the design if they fail anyway. */
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "handlers.h"
#include "engine.h"
#include "param.h"


static int find_point(struct session *s, const char *name)
{
	int pt = geom_point_find(name);
	char dym[80];
	if (pt < 0)
		session_err(s, "unknown point '%.40s'; expected one of %s%s", name, geom_point_list(),
		            did_you_mean_of(name, geom_point_name, PT_COUNT, dym, sizeof dym));
	return pt;
}

static int read_xyz(struct session *s, char **argv, vec3 *v)
{
	if (arg_number(s, "x", argv[0], &v->x) || arg_number(s, "y", argv[1], &v->y) ||
	    arg_number(s, "z", argv[2], &v->z))
		return -1;
	return 0;
}

static void show_point(struct session *s, int pt)
{
	const struct geom *g = &s->d.g;
	if (!geom_has(g, pt)) {
		session_out(s, "%-3s (not defined)\n", geom_point_name(pt));
		return;
	}
	session_out(s, "%-3s %10.3f %10.3f %10.3f\n", geom_point_name(pt), g->pt[pt].x,
	            g->pt[pt].y, g->pt[pt].z);
}

/* point NAME [X Y Z | none] KIND with KIND not the active topology: a
 * point kept for it (topo.h), which must be one of its own. */
static int kept_point(struct session *s, int pt, enum geom_kind k, int argc, char **argv)
{
	struct topo_store *t = &s->d.topo;
	vec3 v;

	if (!topo_owns(k, pt))
		return session_err(s, "point %s is not the %s's own (it is shared): set it without a topology",
		                   geom_point_name(pt), kind_name(k));
	if (argc == 2) {
		if (t->has[k] & (1u << pt))
			session_out(s, "%-3s %10.3f %10.3f %10.3f  (kept for the %s)\n", geom_point_name(pt),
			            t->pt[k][pt].x, t->pt[k][pt].y, t->pt[k][pt].z, kind_name(k));
		else
			session_out(s, "%-3s (not kept for the %s)\n", geom_point_name(pt), kind_name(k));
		return 0;
	}
	if (argc == 3 && strcasecmp(argv[2], "none") == 0) {
		topo_clear_point(t, k, pt);
		return 0;
	}
	if (argc != 5)
		return session_err(s, "expected X Y Z (mm) or 'none'; usage: point NAME [X Y Z | none] [TOPOLOGY]");
	if (read_xyz(s, argv + 2, &v) < 0)
		return -1;
	topo_keep_point(t, k, pt, v);
	return 0;
}

int cmd_point(struct session *s, int argc, char **argv)
{
	int pt = find_point(s, argv[1]), k = argc > 2 ? kind_find(argv[argc - 1]) : -1;
	vec3 v;

	if (pt < 0)
		return -1;
	if (k >= 0 && k != (int)s->d.g.kind)
		return kept_point(s, pt, (enum geom_kind)k, argc - 1, argv);
	if (k >= 0)
		argc--;
	if (argc == 2) {
		show_point(s, pt);
		return 0;
	}
	if (argc == 3 && strcasecmp(argv[2], "none") == 0) {
		if (kind_requires(s->d.g.kind, pt))
			return session_err(s, "only the optional points %s can be removed",
			                   kind_optional_list(s->d.g.kind));
		geom_clear_point(&s->d.g, pt);
		return 0;
	}
	if (argc != 5)
		return session_err(s, "expected X Y Z (mm) or 'none'; usage: point NAME [X Y Z | none] [TOPOLOGY]");
	if (read_xyz(s, argv + 2, &v) < 0)
		return -1;
	geom_set_point(&s->d.g, pt, v);
	return 0;
}

int cmd_move(struct session *s, int argc, char **argv)
{
	int pt = find_point(s, argv[1]);
	vec3 v;

	(void)argc;
	if (pt < 0)
		return -1;
	if (!geom_has(&s->d.g, pt))
		return session_err(s, "point %s is not defined; set it with 'point'", geom_point_name(pt));
	if (read_xyz(s, argv + 2, &v) < 0)
		return -1;
	geom_set_point(&s->d.g, pt, v3_add(s->d.g.pt[pt], v));
	return 0;
}

int cmd_set(struct session *s, int argc, char **argv)
{
	struct lookup l;
	const struct param *p = param_find(argv[1], &l);
	const char *why;

	if (!p && lookup_result(&l) == LOOKUP_AMBIGUOUS)
		return lookup_error(s, "setting", LOOKUP_AMBIGUOUS, &l, argv[1], NULL);
	if (!p) {
		char dym[80];
		return session_err(s, "unknown setting '%.40s' (type 'show params' for the list)%s", argv[1],
		                   did_you_mean(&l, dym, sizeof dym));
	}
	if (argc == 2) {
		struct strbuf b;
		sb_init(&b);
		param_format(p, &s->d, &b);
		session_out(s, "%s %s\n", p->name, sb_str(&b));
		sb_free(&b);
		return 0;
	}
	if ((why = param_set(p, &s->d, argc - 2, argv + 2)) != NULL)
		return session_err(s, "%s: %s", p->name, why);
	return 0;
}
