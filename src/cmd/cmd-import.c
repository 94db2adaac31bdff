/* cmd-import.c - import FILE and export FORMAT FILE: hard points in and
 * out of other tools' files (import.h has the formats).
 *
 * An import reads the file through the checked reader, recognises its
 * format from the content (or takes `format NAME`), lets the format's
 * parser read it, then builds the new design aside: the file's topology,
 * points, frame, units and wheel data, with every point the topology
 * requires.  Only then does it replace the live design, and it says what
 * it read, what it mapped to which point, what it ignored and the frame
 * and units it set.  Any error leaves the design as it was. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "handlers.h"
#include "import.h"
#include "save.h"
#include "reader.h"

static const struct imp_format *const formats[] = {
	&imp_adams, &imp_lsa, &imp_optimumk, &imp_table, NULL,
};

const struct imp_format *const *imp_formats(void)
{
	return formats;
}

static const struct imp_format *format_find(struct session *s, const char *word)
{
	struct lookup l;
	int id;

	lookup_init(&l, word);
	for (int i = 0; formats[i]; i++)
		lookup_name(&l, formats[i]->name, i);
	if ((id = lookup_result(&l)) >= 0)
		return formats[id];
	lookup_error(s, "format", id, &l, word, "adams|lsa|optimumk|points");
	return NULL;
}

/* --- the words of the command ------------------------------------------------ */

struct request {
	const char *file;
	const struct imp_format *fmt;   /* NULL: by the content */
	struct imp_opts o;
	struct imp_map map;
};

static const struct choice sides[] = { { "left", SIDE_LEFT }, { "right", SIDE_RIGHT }, { NULL, 0 } };

static int map_word(struct session *s, struct imp_map *m, const char *w)
{
	const char *eq = strchr(w, '=');
	int pt;

	if (!eq || eq == w || !eq[1])
		return session_err(s, "map: expected NAME=POINT, got '%.40s'", w);
	if ((pt = geom_point_find(eq + 1)) < 0)
		return session_err(s, "map: unknown point '%.40s'; expected one of %s", eq + 1, geom_point_list());
	if (m->n == IMP_MAP_MAX)
		return session_err(s, "map: at most %d names", IMP_MAP_MAX);
	m->name[m->n] = w;
	m->pt[m->n++] = pt;
	((char *)eq)[0] = '\0'; /* the name ends at '=' */
	return 0;
}

/* import [points] FILE [format F] [units U] [side S] [map N=P ...] */
static int parse_request(struct session *s, int argc, char **argv, struct request *q)
{
	int i = 1, side;

	memset(q, 0, sizeof *q);
	q->o.side = -1;
	q->o.map = &q->map;
	if (argc > 2 && strcmp(argv[1], "points") == 0) { /* the old form */
		q->fmt = &imp_table;
		i = 2;
	}
	q->file = argv[i++];
	for (; i < argc; i++) {
		const char *w = argv[i];
		if (strcmp(w, "map") == 0) {
			if (i + 1 >= argc)
				return session_err(s, "map: expected NAME=POINT words after it");
			while (i + 1 < argc && strchr(argv[i + 1], '='))
				if (map_word(s, &q->map, argv[++i]) < 0)
					return -1;
			continue;
		}
		if (i + 1 >= argc)
			return cmd_usage_error(s, "expected format NAME, units U, side S or map NAME=POINT", NULL);
		if (strcmp(w, "format") == 0) {
			if (!(q->fmt = format_find(s, argv[++i])))
				return -1;
		} else if (strcmp(w, "units") == 0) {
			if (!(q->o.unit = imp_unit_find(argv[++i])))
				return session_err(s, "units: unknown '%.40s'; expected one of %s", argv[i], imp_unit_list());
		} else if (strcmp(w, "side") == 0) {
			if (arg_choice(s, "side", sides, argv[++i], &side) < 0)
				return -1;
			q->o.side = side;
		} else {
			return cmd_usage_error(s, "expected format NAME, units U, side S or map NAME=POINT", NULL);
		}
	}
	return 0;
}

/* --- reading ------------------------------------------------------------------------ */

static const struct imp_format *recognise(const char *text)
{
	const struct imp_format *best = NULL;
	int score = 0;
	for (int i = 0; formats[i]; i++) {
		int k = formats[i]->sniff(text);
		if (k > score) {
			score = k;
			best = formats[i];
		}
	}
	return best;
}

/* The tool's name for point pt of kind k, for a message ("" if none). */
static const char *tool_name(const struct imp_format *f, int pt, enum geom_kind k)
{
	for (const struct imp_name *n = f->names; n && n->name; n++)
		if (n->pt == pt && (!n->kinds || (n->kinds & IMP_KIND(k))))
			return n->name;
	return NULL;
}

/* --- the new design ----------------------------------------------------------------- */

static void apply_points(struct design *d, const struct imp_result *r)
{
	if (r->replace) {
		d->g.kind = (enum geom_kind)r->kind;
		for (int pt = 0; pt < PT_COUNT; pt++)
			geom_clear_point(&d->g, pt);
		topo_store_init(&d->topo);
	}
	for (int pt = 0; pt < PT_COUNT; pt++)
		if (r->has & (1u << pt))
			geom_set_point(&d->g, pt, r->pt[pt]);
	/* A wishbone's upper axis F-G given without C0: C0 on it, midway. */
	if (d->g.kind == GEOM_WISHBONE && geom_has(&d->g, PT_F) && geom_has(&d->g, PT_G) &&
	    !geom_has(&d->g, PT_C0))
		geom_set_point(&d->g, PT_C0, v3_scale(v3_add(d->g.pt[PT_F], d->g.pt[PT_G]), 0.5));
}

static void apply_wheel(struct design *d, const struct imp_result *r)
{
	if (r->frame_set) {
		d->g.frame = r->frame;
		d->veh.centre_y = r->centre;
		d->veh.track = isnan(r->track) ? 0 : r->track;
	}
	if (!isnan(r->radius))
		d->g.radius = r->radius;
	if (!isnan(r->camber0)) {
		d->g.camber0 = r->camber0;
		d->g.toe0 = r->toe0;
	}
}

/* Every point the topology requires, or an error naming the first one
 * missing (and the tool's name for it). */
static int check_required(struct session *s, const struct design *d, const struct imp_format *f)
{
	const struct kind *k = kind_get(d->g.kind);
	for (int pt = 0; pt < PT_COUNT; pt++) {
		const char *tn;
		if (!(k->required & (1u << pt)) || geom_has(&d->g, pt))
			continue;
		if ((tn = tool_name(f, pt, d->g.kind)) != NULL)
			return session_err(s, "the file has no point %s (%s) of a %s: %s calls it '%s'",
			                   geom_point_name(pt), kind_point_summary(d->g.kind, pt), k->title,
			                   f->title, tn);
		return session_err(s, "the file has no point %s (%s) of a %s", geom_point_name(pt),
		                   kind_point_summary(d->g.kind, pt), k->title);
	}
	return 0;
}

/* --- the report --------------------------------------------------------------------- */

static const char *frame_text(const struct design *d, char *buf, size_t n)
{
	snprintf(buf, n, "forward %cx, outward %cy, side %s, centre %g", d->g.frame.fwd > 0 ? '+' : '-',
	         d->g.frame.out > 0 ? '+' : '-', d->g.frame.side == SIDE_LEFT ? "left" : "right",
	         d->veh.centre_y);
	return buf;
}

static void report(struct session *s, const char *file, const struct imp_format *f,
                   const struct imp_result *r, const struct design *old, const struct design *d)
{
	char fr[96];
	unsigned cleared = 0;

	session_out(s, "imported %s: %s%s%s; units %s; %s\n", file, f->title, r->detail[0] ? ", " : "",
	            r->detail, r->unit->name, kind_get(d->g.kind)->title);
	for (int pt = 0; pt < PT_COUNT; pt++)
		if (r->has & (1u << pt))
			session_out(s, "  %-3s <- %s (line %ld)\n", geom_point_name(pt), r->src[pt], r->line[pt]);
	if (r->ignored.n)
		session_out(s, "  ignored: %s\n", sb_str(&r->ignored));
	for (int pt = 0; r->replace && pt < PT_COUNT; pt++)
		if (geom_has(&old->g, pt) && !geom_has(&d->g, pt))
			cleared |= 1u << pt;
	if (cleared) {
		session_out(s, "  cleared (not in the file):");
		for (int pt = 0; pt < PT_COUNT; pt++)
			if (cleared & (1u << pt))
				session_out(s, " %s", geom_point_name(pt));
		session_out(s, "\n");
	}
	if (r->frame_set && d->veh.track > 0)
		session_out(s, "  frame set: %s, track %g mm\n", frame_text(d, fr, sizeof fr), d->veh.track);
	else if (r->frame_set)
		session_out(s, "  frame set: %s, track auto\n", frame_text(d, fr, sizeof fr));
	else
		session_out(s, "  frame kept: %s (a table has none)\n", frame_text(d, fr, sizeof fr));
	if (!isnan(r->radius))
		session_out(s, "  radius set: %g mm\n", d->g.radius);
	else if (r->replace)
		session_out(s, "  radius kept: %g mm (not in the file)\n", d->g.radius);
	if (!isnan(r->camber0))
		session_out(s, "  static camber %.6g deg and static toe %.6g deg set from the spin axis\n",
		            d->g.camber0, d->g.toe0);
	if (r->notes.n)
		session_out(s, "%s", sb_str(&r->notes));
}

/* The whole file through the checked reader (reader.h): regular files
 * only, the size limit, whole lines, no NUL, CR LF and a byte-order mark
 * taken care of. */
static int read_text(struct session *s, const char *path, char **text)
{
	size_t len;

	return reader_slurp(s, path, 0, text, &len) < 0 ? -1 : 0;
}

static int import_text(struct session *s, struct request *q, char *text, struct imp_result *r,
                       struct design *nd)
{
	if (!q->fmt)
		q->fmt = recognise(text);
	q->o.cur_side = s->d.g.frame.side;
	q->o.cur_kind = s->d.g.kind;
	if (q->fmt->parse(s, text, &q->o, r) < 0)
		return -1;
	apply_points(nd, r);
	apply_wheel(nd, r);
	return check_required(s, nd, q->fmt);
}

int cmd_import(struct session *s, int argc, char **argv)
{
	struct script_loc loc = { NULL, 0, s->loc }, *saved = s->loc;
	struct request q;
	struct imp_result r;
	struct design nd;
	char *text;
	int rc;

	if (parse_request(s, argc, argv, &q) < 0 || read_text(s, q.file, &text) < 0)
		return -1;
	loc.file = q.file;
	imp_result_init(&r);
	nd = s->d;
	s->loc = &loc;
	rc = import_text(s, &q, text, &r, &nd);
	if (rc == 0) {
		s->loc = saved;
		report(s, q.file, q.fmt, &r, &s->d, &nd);
		s->d = nd;
	}
	s->loc = saved;
	imp_result_free(&r);
	free(text);
	return rc;
}

int imp_export_kind(struct session *s, const char *word)
{
	struct lookup l;
	int id;

	lookup_init(&l, word);
	lookup_name(&l, "csv", IMP_EXPORT_CSV);
	for (int i = 0; formats[i]; i++)
		lookup_name(&l, formats[i]->name, i);
	if ((id = lookup_result(&l)) >= 0)
		return id;
	return lookup_error(s, "format", id, &l, word, "csv|points|adams|lsa|optimumk");
}

/* --- export ------------------------------------------------------------------------- */

int cmd_export_format(struct session *s, int argc, char **argv)
{
	const struct imp_format *f = format_find(s, argv[1]);
	const struct imp_unit *u = imp_unit_find("mm");
	struct strbuf b;
	const char *why = NULL;
	int rc = 0;

	if (!f)
		return -1;
	if (argc == 4 || (argc == 5 && strcmp(argv[3], "units") != 0))
		return session_err(s, "usage: export %s FILE|- [units U]", f->name);
	if (argc == 5 && !(u = imp_unit_find(argv[4])))
		return session_err(s, "units: unknown '%.40s'; expected one of %s", argv[4], imp_unit_list());
	sb_init(&b);
	if (f->write(&s->d, u, &b, &why) < 0)
		rc = session_err(s, "cannot export as %s: %s", f->title, why);
	else if (strcmp(argv[2], "-") == 0)
		session_data(s, sb_str(&b));
	else if (session_check_path(s, argv[2]) < 0)
		rc = -1;
	else if (save_atomic(argv[2], sb_str(&b), b.n, &why) != 0)
		rc = session_err(s, "cannot write '%s': %s", argv[2], why);
	sb_free(&b);
	return rc;
}
