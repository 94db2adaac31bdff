/* import-lsa.c - Lotus Suspension Analysis point tables, as its .shk data
 * and its text report print them.
 *
 * What is read: the numbered point rows
 *     POINT ( 3) = Lower wishbone outer ball joint    4092.0   723.5   167.1
 * matched by their labels, not by number or column (the numbers differ
 * between suspension types; the label names the point); the suspension
 * type line (TYPE = Steerable Macpherson Strut, SUSPENSION TYPE :
 * Double Wishbone, ...), which says the topology; the tyre rolling radius
 * of the general data (any line naming "rolling radius" and a number);
 * and an optional UNITS line (mm by default).  The wheel spindle point
 * with the wheel centre gives the wheel's spin axis, so static camber and
 * toe.  Every other line is left alone; other point rows are listed as
 * ignored.  LSA's frame is x rearward, y to the right, z up, y = 0 the
 * centre plane; the wheel described is the side of its wheel centre.
 *
 * Export writes the same rows, with LSA's numbers for the type. */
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

/* LSA's labels, with its point numbers for types 1 (double wishbone,
 * damper to lower wishbone) and 3 (steerable MacPherson strut). */
static const struct imp_name names[] = {
	{ "Lower wishbone front pivot", PT_E, 0, 1 },
	{ "Lower wishbone rear pivot", PT_D, 0, 2 },
	{ "Lower wishbone outer ball joint", PT_A, 0, 3 },
	{ "Upper wishbone front pivot", PT_G, DW, 5 },
	{ "Upper wishbone rear pivot", PT_F, DW, 6 },
	{ "Strut slider axis point", PT_C, MAC, 6 },
	{ "Upper wishbone outer ball joint", PT_C, DW, 7 },
	{ "Strut top point", PT_C0, MAC, 7 },
	{ "Outer track rod ball joint", PT_B, 0, 11 },
	{ "Inner track rod ball joint", PT_B0, 0, 12 },
	{ "Upper spring pivot point", PT_S0, 0, 16 },
	{ "Lower spring pivot point", PT_S, 0, 17 },
	{ "Wheel spindle point", IMP_PT_SPINDLE, 0, 18 },
	{ "Wheel centre point", PT_P, 0, 19 },
	{ NULL, 0, 0, 0 },
};

static const char *const type_title[GEOM_NKINDS] = {
	[GEOM_MACPHERSON] = "Steerable Macpherson Strut",
	[GEOM_WISHBONE] = "Double Wishbone, damper to lower wishbone",
};

#define LSA_MAX 99   /* the highest point number; each at most once */
#define SPINDLE_MM 50.0 /* how far inboard of the wheel centre export puts the spindle point */

/* The rest of "POINT ( n ) ..." after the ')', with n; NULL if not one. */
static char *point_row(char *t, long *no)
{
	char *e;

	if (strncasecmp(t, "POINT", 5) != 0)
		return NULL;
	for (t += 5; *t == ' ' || *t == '\t'; t++)
		;
	if (*t != '(')
		return NULL;
	*no = strtol(t + 1, &e, 10);
	while (*e == ' ' || *e == '\t')
		e++;
	if (e == t + 1 || *e != ')')
		return NULL;
	return e + 1;
}

/* Does a line of text start with POINT ( n )? */
static int sniff(const char *text)
{
	for (const char *p = text; *p; ) {
		char buf[40];
		long no;
		size_t n;
		while (*p == ' ' || *p == '\t')
			p++;
		n = strcspn(p, "\n");
		snprintf(buf, sizeof buf, "%.*s", (int)(n < 39 ? n : 39), p);
		if (point_row(buf, &no))
			return 80;
		p += n + (p[n] == '\n');
	}
	return 0;
}

/* "KEY = value" or "KEY : value" after a key word: the value, or NULL. */
static char *after_key(char *t, const char *key)
{
	size_t n = strlen(key);
	char *v;

	if (strncasecmp(t, key, n) != 0)
		return NULL;
	for (v = t + n; *v == ' ' || *v == '\t'; v++)
		;
	if (*v != '=' && *v != ':')
		return NULL;
	return imp_trim(v + 1);
}

struct state {
	int kind;              /* from the TYPE line, or -1 */
	char type[64];
	long type_line;
	const struct imp_unit *unit;
	long seen[LSA_MAX + 1];   /* the line of each point number */
	char *label[LSA_MAX];     /* rows: label and numbers, read after the units */
	char *num[LSA_MAX][3];
	long line[LSA_MAX];
	int nrows;
	double radius;         /* NaN: not given (in the file's unit) */
	long radius_line;
	char *radius_text;
};

static int type_line(struct session *s, struct state *st, char *v)
{
	snprintf(st->type, sizeof st->type, "%.63s", v);
	st->type_line = s->loc->line;
	if (imp_contains(v, "macpherson") || imp_contains(v, "mcpherson"))
		st->kind = GEOM_MACPHERSON;
	else if (imp_contains(v, "double wishbone"))
		st->kind = GEOM_WISHBONE;
	else
		return session_err(s, "suspension type '%.40s': hardpoint reads double wishbone and "
		                   "MacPherson strut types", v);
	return 0;
}

/* A POINT row: its label and three numbers (kept as text until the
 * unit is known). */
static int point_line(struct session *s, struct state *st, long no, char *rest)
{
	char *w[64];
	int n;

	if (no < 1 || no > LSA_MAX)
		return session_err(s, "POINT (%ld): LSA numbers points 1 to %d", no, LSA_MAX);
	if (st->seen[no])
		return session_err(s, "POINT (%ld) is given twice (first on line %ld)", no, st->seen[no]);
	while (*rest == ' ' || *rest == '\t' || *rest == '=' || *rest == ':')
		rest++;
	n = imp_words(rest, w, 63);
	if (n > 63 || n < 4)
		return session_err(s, "POINT (%ld): expected a label then X Y Z", no);
	for (int i = n - 5; i >= 0; i--) /* the label's words, joined again */
		w[i][strlen(w[i])] = ' ';
	st->seen[no] = s->loc->line;
	st->label[st->nrows] = w[0];
	for (int a = 0; a < 3; a++)
		st->num[st->nrows][a] = w[n - 3 + a];
	st->line[st->nrows++] = s->loc->line;
	return 0;
}

/* The number at the end of a "... rolling radius ... = 300" line. */
static int radius_line(struct session *s, struct state *st, char *t)
{
	char *w[16];
	int n = imp_words(t, w, 15);

	if (n < 1 || n > 15 || !imp_is_number(w[n - 1]))
		return session_err(s, "the tyre rolling radius line has no number at its end");
	st->radius_text = w[n - 1];
	st->radius_line = s->loc->line;
	return 0;
}

static int read_line(struct session *s, struct state *st, char *t)
{
	char *v, *rest;
	long no;

	if ((rest = point_row(t, &no)) != NULL)
		return point_line(s, st, no, rest);
	if ((v = after_key(t, "TYPE")) || (v = after_key(t, "SUSPENSION TYPE")))
		return type_line(s, st, v);
	if ((v = after_key(t, "UNITS")) != NULL) {
		if (!(st->unit = imp_unit_find(v)))
			return session_err(s, "UNITS '%.40s' is not a length hardpoint reads (%s)", v, imp_unit_list());
		return 0;
	}
	if (imp_contains(t, "rolling radius"))
		return radius_line(s, st, t);
	return 0;
}

static int row_point(struct session *s, const struct state *st, int i, const struct imp_opts *o,
                     struct imp_result *r, vec3 *spindle, int *has_spindle)
{
	const struct imp_name *n = imp_lookup(names, st->label[i], (enum geom_kind)st->kind);
	int pt = imp_map_point(o->map, st->label[i]);
	double v[3];

	if (pt < 0 && n)
		pt = n->pt;
	s->loc->line = st->line[i];
	if (pt == -1) {
		imp_ignore(r, st->label[i], st->line[i]);
		return 0;
	}
	for (int a = 0; a < 3; a++)
		if (imp_number(s, a == 0 ? "X" : a == 1 ? "Y" : "Z", st->num[i][a], r->unit, &v[a]) < 0)
			return -1;
	if (pt == IMP_PT_SPINDLE) {
		*spindle = v3(v[0], v[1], v[2]);
		*has_spindle = 1;
		return 0;
	}
	return imp_set(s, r, pt, v3(v[0], v[1], v[2]), st->label[i]);
}

static int parse(struct session *s, char *text, const struct imp_opts *o, struct imp_result *r)
{
	struct state st = { .kind = -1 };
	struct imp_lines it = { text, s };
	char *line;
	vec3 spindle = v3(0, 0, 0);
	int has_spindle = 0;
	enum geom_side side;

	st.unit = imp_unit_find("mm");
	while ((line = imp_next_line(&it)) != NULL)
		if (read_line(s, &st, imp_trim(line)) < 0)
			return -1;
	if (st.kind < 0)
		return session_err(s, "no suspension TYPE line: it says which topology the points are");
	if (st.nrows == 0)
		return session_err(s, "no POINT ( n ) rows in the file");
	r->unit = o->unit ? o->unit : st.unit;
	for (int i = 0; i < st.nrows; i++)
		if (row_point(s, &st, i, o, r, &spindle, &has_spindle) < 0)
			return -1;
	if (st.radius_text) {
		s->loc->line = st.radius_line;
		if (imp_number(s, "tyre rolling radius", st.radius_text, r->unit, &r->radius) < 0)
			return -1;
		if (!(r->radius > 0))
			return session_err(s, "the tyre rolling radius must be positive");
	}
	side = o->side >= 0 ? (enum geom_side)o->side
	     : (r->has & (1u << PT_P)) && r->pt[PT_P].y < 0 ? SIDE_LEFT : SIDE_RIGHT;
	imp_set_frame(r, &IMP_FRAME_ADAMS, side);
	if (has_spindle && (r->has & (1u << PT_P))) {
		vec3 a = v3_sub(r->pt[PT_P], spindle);
		if (v3_norm(a) < 1e-6)
			return session_err(s, "the wheel spindle point is the wheel centre: no spin axis");
		imp_camber_toe(r, a, &r->camber0, &r->toe0);
	}
	s->loc->line = st.type_line;
	r->kind = st.kind;
	r->replace = 1;
	snprintf(r->detail, sizeof r->detail, "TYPE %s, %s wheel", st.type, side == SIDE_LEFT ? "left" : "right");
	return 0;
}

static void put_row(struct strbuf *b, int no, const char *label, vec3 v, const struct imp_unit *u)
{
	sb_printf(b, "POINT (%2d) = %-34s ", no, label);
	imp_put_length(b, v.x, u);
	sb_add(b, "  ");
	imp_put_length(b, v.y, u);
	sb_add(b, "  ");
	imp_put_length(b, v.z, u);
	sb_add(b, "\n");
}

static int write(const struct design *d, const struct imp_unit *u, struct strbuf *b, const char **why)
{
	enum geom_kind k = d->g.kind;
	enum geom_side side = d->g.frame.side;
	struct geom g;

	if (!type_title[k]) {
		*why = "Lotus Suspension Analysis has no type for this topology";
		return -1;
	}
	imp_export_geom(d, &g);
	sb_printf(b, "LOTUS SUSPENSION ANALYSIS - FRONT SUSPENSION (written by hardpoint)\n"
	          "TYPE = %s\nUNITS = %s\n\n", type_title[k], u->name);
	for (const struct imp_name *n = names; n->name; n++) {
		if (n->kinds && !(n->kinds & IMP_KIND(k)))
			continue;
		if (n->pt == IMP_PT_SPINDLE) {
			vec3 sp = v3_axpy(g.pt[PT_P], -SPINDLE_MM, imp_spin_axis(&g));
			put_row(b, n->no, n->name, imp_to_tool(d, &IMP_FRAME_ADAMS, side, sp), u);
		} else if (geom_has(&g, n->pt)) {
			put_row(b, n->no, n->name, imp_to_tool(d, &IMP_FRAME_ADAMS, side, g.pt[n->pt]), u);
		}
	}
	sb_add(b, "\nTyre rolling radius = ");
	imp_put_length(b, g.radius, u);
	sb_add(b, "\n");
	return 0;
}

const struct imp_format imp_lsa = {
	.name = "lsa",
	.title = "Lotus Suspension Analysis point table",
	.sniff = sniff,
	.parse = parse,
	.write = write,
	.names = names,
};
