/* import-adams.c - Adams/Car subsystem and template files (.sub, .tpl):
 * the TeimOrbit text format's [UNITS] block and its [HARDPOINT] table.
 *
 * A TeimOrbit file is blocks: a line [NAME] starts one, `$` lines are
 * comments, and a block holds `KEY = value` lines or a table whose
 * column line is in braces.  The hard points are the rows of [HARDPOINT],
 *     {symmetry    hardpoint_name    x_value   y_value   z_value}
 *     'left/right' 'lca_front'       -200.0    -400.0    225.0
 * where symmetry is left/right (the row gives the left side; the right is
 * its mirror image in y = 0), left, right or single (on the centre line);
 * older files leave the column out and put the side in the name (hpl_,
 * hpr_, hps_).  Lengths are in [UNITS] LENGTH (mm by default); the frame
 * is x rearward, y to the right, z up, with y = 0 the centre plane.
 * TEMPLATE_NAME (in [SUBSYSTEM] or the header) says the topology.
 *
 * Export writes a subsystem with the design's points as left/right rows
 * of the left wheel: the [HARDPOINT] block pastes into any subsystem. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "import.h"

#define MAC IMP_KIND(GEOM_MACPHERSON)
#define DW IMP_KIND(GEOM_WISHBONE)

/* The shared templates' hard-point names (without the hpl_ prefix). */
static const struct imp_name names[] = {
	{ "lca_outer", PT_A, 0, 0 },
	{ "lca_front", PT_E, 0, 0 },
	{ "lca_rear", PT_D, 0, 0 },
	{ "tierod_outer", PT_B, 0, 0 },
	{ "tierod_inner", PT_B0, 0, 0 },
	{ "wheel_center", PT_P, 0, 0 },
	{ "uca_outer", PT_C, DW, 0 },
	{ "uca_rear", PT_F, DW, 0 },
	{ "uca_front", PT_G, DW, 0 },
	{ "lwr_strut_mount", PT_C, MAC, 0 },
	{ "strut_lwr_mount", PT_C, MAC, 0 },
	{ "top_mount", PT_C0, MAC, 0 },
	{ "lwr_strut_mount", PT_S, DW, 0 },
	{ "top_mount", PT_S0, DW, 0 },
	{ "spring_lower", PT_S, MAC, 0 },
	{ "spring_upper", PT_S0, MAC, 0 },
	{ "lca_inner_front", PT_E, 0, 0 },
	{ "lca_inner_rear", PT_D, 0, 0 },
	{ "wheel_centre", PT_P, 0, 0 },
	{ NULL, 0, 0, 0 },
};

/* One [HARDPOINT] row as the file gives it. */
struct row {
	const char *name;   /* without its hpl_/hpr_/hps_ prefix */
	enum imp_side side;
	double v[3];        /* in the file's unit */
	long line;
};

struct rows { struct row *r; size_t n, cap; };

static int sniff(const char *text)
{
	if (strstr(text, "[HARDPOINT]"))
		return 90;
	if (strstr(text, "[MDI_HEADER]"))
		return 50;
	return 0;
}

static const struct { const char *word; enum imp_side side; } sym_words[] = {
	{ "left/right", IMP_BOTH }, { "left", IMP_LEFT }, { "right", IMP_RIGHT }, { "single", IMP_SINGLE },
};

static int symmetry(const char *w, enum imp_side *side)
{
	for (size_t i = 0; i < sizeof sym_words / sizeof sym_words[0]; i++)
		if (strcasecmp(w, sym_words[i].word) == 0) {
			*side = sym_words[i].side;
			return 0;
		}
	return -1;
}

/* The side in an old-style name (hpl_, hpr_, hps_), cut from it. */
static int prefix_side(const char **name, enum imp_side *side)
{
	static const char *const pre[] = { "hpl_", "hpr_", "hps_" };
	static const enum imp_side sides[] = { IMP_LEFT, IMP_RIGHT, IMP_SINGLE };
	for (int i = 0; i < 3; i++)
		if (strncasecmp(*name, pre[i], 4) == 0) {
			*name += 4;
			*side = sides[i];
			return 0;
		}
	return -1;
}

static int parse_row(struct session *s, char *line, struct rows *rs)
{
	char *w[6];
	int n = imp_words(line, w, 5), k = 0;
	struct row r = { 0 };

	if (n != 4 && n != 5)
		return session_err(s, "[HARDPOINT]: expected a row {symmetry name x y z}, got %d words", n);
	r.name = w[0];
	if (n == 5) {
		if (symmetry(w[0], &r.side) < 0)
			return session_err(s, "[HARDPOINT]: symmetry '%.40s' is not left/right, left, right or single", w[0]);
		r.name = w[1];
		k = 1;
		prefix_side(&r.name, &(enum imp_side){ 0 });
	} else if (prefix_side(&r.name, &r.side) < 0) {
		return session_err(s, "[HARDPOINT]: '%.40s' has no symmetry column and no hpl_, hpr_ or hps_ prefix",
		                   w[0]);
	}
	for (int a = 0; a < 3; a++) {
		static const struct imp_unit raw = { "", "", 1, 1 };
		if (imp_number(s, a == 0 ? "x" : a == 1 ? "y" : "z", w[k + 1 + a], &raw, &r.v[a]) < 0)
			return -1;
	}
	r.line = s->loc->line;
	if (rs->n == rs->cap) {
		rs->cap = rs->cap ? 2 * rs->cap : 32;
		rs->r = xrealloc(rs->r, rs->cap * sizeof *rs->r);
	}
	rs->r[rs->n++] = r;
	return 0;
}

/* KEY = value in a block: the key and the trimmed value, or 0. */
static int key_value(char *line, char **key, char **val)
{
	char *eq = strchr(line, '=');
	if (!eq)
		return 0;
	*eq = '\0';
	*key = imp_trim(line);
	*val = imp_trim(eq + 1);
	return 1;
}

struct state {
	char block[40];
	long unit_line;
	const struct imp_unit *unit;
	int kind;            /* from TEMPLATE_NAME, or -1 */
	char tname[64];
	long hp_line;        /* the [HARDPOINT] line */
};

static int block_line(struct session *s, struct state *st, char *line, struct imp_result *r)
{
	char *end = strchr(line, ']');
	size_t n;

	if (!end)
		return session_err(s, "a block name in [ ] has no closing ']'");
	n = (size_t)(end - line - 1);
	snprintf(st->block, sizeof st->block, "%.*s", (int)(n < 39 ? n : 39), line + 1);
	if (strcasecmp(st->block, "HARDPOINT") == 0)
		st->hp_line = s->loc->line;
	else if (strcasecmp(st->block, "UNITS") && strcasecmp(st->block, "MDI_HEADER") &&
	         strcasecmp(st->block, "SUBSYSTEM"))
		imp_ignore(r, line, s->loc->line);
	return 0;
}

static int setting(struct session *s, struct state *st, char *key, char *val)
{
	if (strcasecmp(st->block, "UNITS") == 0 && strcasecmp(key, "LENGTH") == 0) {
		if (!(st->unit = imp_unit_find(val)))
			return session_err(s, "[UNITS] LENGTH '%.40s' is not a length hardpoint reads (%s)",
			                   val, imp_unit_list());
		st->unit_line = s->loc->line;
	}
	if (strcasecmp(key, "TEMPLATE_NAME") == 0) {
		const char *base = strrchr(val, '/');
		snprintf(st->tname, sizeof st->tname, "%.63s", base ? base + 1 : val);
		if (imp_contains(val, "macpherson"))
			st->kind = GEOM_MACPHERSON;
		else if (imp_contains(val, "wishbone") || imp_contains(val, "dwb"))
			st->kind = GEOM_WISHBONE;
	}
	return 0;
}

static int read_lines(struct session *s, char *text, struct state *st, struct rows *rs,
                      struct imp_result *r)
{
	struct imp_lines it = { text, s };
	char *line;

	while ((line = imp_next_line(&it)) != NULL) {
		char *t = imp_trim(line), *key, *val;
		if (!*t || *t == '$' || *t == '!')
			continue;
		if (*t == '[') {
			if (block_line(s, st, t, r) < 0)
				return -1;
		} else if (strcasecmp(st->block, "HARDPOINT") == 0) {
			if (*t != '{' && parse_row(s, t, rs) < 0)
				return -1;
		} else if (key_value(t, &key, &val) && setting(s, st, key, val) < 0) {
			return -1;
		}
	}
	return 0;
}

/* Which side to read: the option, else the design's when the file has
 * both, else the one it has. */
static enum geom_side pick_side(const struct rows *rs, const struct imp_opts *o)
{
	int l = 0, rt = 0;
	for (size_t i = 0; i < rs->n; i++) {
		l |= rs->r[i].side == IMP_LEFT || rs->r[i].side == IMP_BOTH;
		rt |= rs->r[i].side == IMP_RIGHT || rs->r[i].side == IMP_BOTH;
	}
	if (o->side >= 0)
		return (enum geom_side)o->side;
	if (l && rt)
		return o->cur_side;
	return rt ? SIDE_RIGHT : SIDE_LEFT;
}

static int guess_kind(const struct rows *rs)
{
	int top = 0;
	for (size_t i = 0; i < rs->n; i++) {
		if (imp_same(rs->r[i].name, "uca_outer"))
			return GEOM_WISHBONE;
		top |= imp_same(rs->r[i].name, "top_mount");
	}
	return top ? GEOM_MACPHERSON : -1;
}

/* Rows a and b give one wheel's point twice. */
static int clash(const struct row *a, const struct row *b)
{
	int both = (a->side == IMP_BOTH) + (b->side == IMP_BOTH);
	return a->side == b->side || (both == 1 && a->side != IMP_SINGLE && b->side != IMP_SINGLE);
}

/* Names compared as imp_same does: lower case, runs of ' ', '_', '-' one '_'. */
static void name_key(const char *name, char *key, size_t n)
{
	size_t k = 0;
	for (const char *p = name; *p && k + 1 < n; p++) {
		int c = *p == ' ' || *p == '-' || *p == '\t' ? '_' : tolower((unsigned char)*p);
		if (c != '_' || k == 0 || key[k - 1] != '_')
			key[k++] = (char)c;
	}
	key[k] = '\0';
}

struct keyed { char key[48]; const struct row *r; };

static int by_key(const void *a, const void *b)
{
	const struct keyed *x = a, *y = b;
	int c = strcmp(x->key, y->key);
	return c ? c : (x->r->line > y->r->line) - (x->r->line < y->r->line);
}

/* The first row (in the file) that gives a point of one wheel again:
 * sorted by name, each name's rows are a short run.  -1 after the error. */
static int repeated(struct session *s, const struct rows *rs)
{
	struct keyed *k = xmalloc((rs->n ? rs->n : 1) * sizeof *k);
	const struct row *bad = NULL, *first = NULL;

	for (size_t i = 0; i < rs->n; i++) {
		name_key(rs->r[i].name, k[i].key, sizeof k[i].key);
		k[i].r = &rs->r[i];
	}
	qsort(k, rs->n, sizeof *k, by_key);
	for (size_t i = 0; i < rs->n; i++)
		for (size_t j = i; j-- > 0 && strcmp(k[j].key, k[i].key) == 0; )
			if (clash(k[i].r, k[j].r) && (!bad || k[i].r->line < bad->line)) {
				bad = k[i].r;
				first = k[j].r;
				break;
			}
	free(k);
	if (!bad)
		return 0;
	s->loc->line = bad->line;
	return session_err(s, "[HARDPOINT]: '%.40s' is given twice for one side (first on line %ld)",
	                   bad->name, first->line);
}

static int apply_row(struct session *s, const struct row *w, enum geom_side side, int kind,
                     const struct imp_opts *o, const struct imp_unit *u, struct imp_result *r)
{
	const struct imp_name *n;
	char label[64];
	int pt = imp_map_point(o->map, w->name);
	int mirror = w->side == IMP_BOTH && side == SIDE_RIGHT;
	vec3 v;

	if ((w->side == IMP_LEFT && side != SIDE_LEFT) || (w->side == IMP_RIGHT && side != SIDE_RIGHT))
		return 0; /* the other wheel's */
	if (pt < 0 && (n = imp_lookup(names, w->name, (enum geom_kind)kind)) != NULL)
		pt = n->pt;
	if (pt < 0) {
		imp_ignore(r, w->name, w->line);
		return 0;
	}
	s->loc->line = w->line;
	v = v3(imp_mm(w->v[0], u), imp_mm(mirror ? -w->v[1] : w->v[1], u), imp_mm(w->v[2], u));
	for (int a = 0; a < 3; a++)
		if (!(fabs(v3_get(v, a)) <= ARG_NUMBER_MAX))
			return session_err(s, "[HARDPOINT]: '%.40s' is out of range (within +-1e6 mm)", w->name);
	snprintf(label, sizeof label, "%.40s%s", w->name, mirror ? " (mirrored)" : "");
	return imp_set(s, r, pt, v, label);
}

static int parse(struct session *s, char *text, const struct imp_opts *o, struct imp_result *r)
{
	struct state st = { .kind = -1 };
	struct rows rs = { 0 };
	enum geom_side side;
	int rc = -1, kind;

	st.unit = imp_unit_find("mm");
	if (read_lines(s, text, &st, &rs, r) < 0)
		goto out;
	if (!st.hp_line) {
		rc = session_err(s, "no [HARDPOINT] block in the file");
		goto out;
	}
	if (repeated(s, &rs) < 0)
		goto out;
	kind = st.kind >= 0 ? st.kind : guess_kind(&rs);
	if (kind < 0) {
		s->loc->line = st.hp_line;
		rc = session_err(s, "no TEMPLATE_NAME says the topology, and the rows have neither "
		                 "uca_outer (double wishbone) nor top_mount (MacPherson)");
		goto out;
	}
	side = pick_side(&rs, o);
	r->unit = o->unit ? o->unit : st.unit;
	for (size_t i = 0; i < rs.n; i++)
		if (apply_row(s, &rs.r[i], side, kind, o, r->unit, r) < 0)
			goto out;
	s->loc->line = st.hp_line;
	r->kind = kind;
	r->replace = 1;
	imp_set_frame(r, &IMP_FRAME_ADAMS, side);
	snprintf(r->detail, sizeof r->detail, "template %s, %s side",
	         st.tname[0] ? st.tname : "(not named)", side == SIDE_LEFT ? "left" : "right");
	rc = 0;
out:
	free(rs.r);
	return rc;
}

static const char *const tpl_name[GEOM_NKINDS] = {
	[GEOM_MACPHERSON] = "_macpherson", [GEOM_WISHBONE] = "_double_wishbone",
};

/* The name export writes for point pt of kind k: the table's first. */
static const char *name_of(int pt, enum geom_kind k)
{
	for (const struct imp_name *n = names; n->name; n++)
		if (n->pt == pt && (!n->kinds || (n->kinds & IMP_KIND(k))))
			return n->name;
	return NULL;
}

static void header(struct strbuf *b, enum geom_kind k, const struct imp_unit *u)
{
	sb_add(b, "$---------------------------------------------------------------------MDI_HEADER\n"
	          "[MDI_HEADER]\n FILE_TYPE  =  'sub'\n FILE_VERSION  =  4.0\n FILE_FORMAT  =  'ASCII'\n"
	          "(COMMENTS)\n{comment_string}\n'written by hardpoint'\n"
	          "$--------------------------------------------------------------------------UNITS\n"
	          "[UNITS]\n");
	sb_printf(b, " LENGTH  =  '%s'\n ANGLE  =  'degrees'\n FORCE  =  'newton'\n MASS  =  'kg'\n"
	          " TIME  =  'second'\n", u->word);
	sb_printf(b, "$----------------------------------------------------------------------SUBSYSTEM\n"
	          "[SUBSYSTEM]\n MAJOR_ROLE  =  'suspension'\n MINOR_ROLE  =  'front'\n"
	          " TEMPLATE_NAME  =  'mdids://acar_shared/templates.tbl/%s.tpl'\n", tpl_name[k]);
}

static int write(const struct design *d, const struct imp_unit *u, struct strbuf *b, const char **why)
{
	enum geom_kind k = d->g.kind;
	struct geom g;

	imp_export_geom(d, &g);
	if (!tpl_name[k]) {
		*why = "Adams/Car has no template for this topology";
		return -1;
	}
	header(b, k, u);
	sb_add(b, "$----------------------------------------------------------------------HARDPOINT\n"
	          "[HARDPOINT]\n{symmetry    hardpoint_name    x_value    y_value    z_value}\n");
	for (int pt = 0; pt < PT_COUNT; pt++) {
		const char *n = name_of(pt, k);
		vec3 v;
		if (!n || !geom_has(&g, pt))
			continue;
		v = imp_to_tool(d, &IMP_FRAME_ADAMS, SIDE_LEFT, g.pt[pt]);
		sb_printf(b, "'left/right'  '%s'  ", n);
		imp_put_length(b, v.x, u);
		sb_add(b, "  ");
		imp_put_length(b, v.y, u);
		sb_add(b, "  ");
		imp_put_length(b, v.z, u);
		sb_add(b, "\n");
	}
	return 0;
}

const struct imp_format imp_adams = {
	.name = "adams",
	.title = "Adams/Car subsystem (TeimOrbit)",
	.sniff = sniff,
	.parse = parse,
	.write = write,
	.names = names,
};
