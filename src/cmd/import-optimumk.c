/* import-optimumk.c - OptimumKinematics suspension exports saved as CSV.
 *
 * OptimumK lays a suspension out as sections of rows: a section's first
 * row names it in the first column ("Double A-Arm") with the column heads
 * "Point Name", "Left" and "Right"; each point row then has the point's
 * name (CHAS_LowFor ...) and its X Y Z for the left wheel, an empty
 * column, and X Y Z for the right.  "User Options" has the "Length" unit
 * (millimeter, inch, meter); the "Wheels" section has the Half Track, the
 * Longitudinal, Lateral and Vertical Offsets of the wheel centre and the
 * Tire Diameter, one column per wheel: the wheel centre is at the
 * longitudinal offset, the half track plus the lateral offset out from
 * the centre plane, and half the tyre diameter plus the vertical offset
 * up.  Cells are matched by their text, not by column; the separator is
 * the file's (comma, semicolon or tab).  OptimumK's frame is x forward, y
 * to the left, z up, y = 0 the centre plane.
 *
 * The double A-arm's names are mapped; other sections' points (push rod,
 * rocker, anti-roll bar) are listed as ignored.  Export writes the double
 * A-arm section and the wheels, both wheels. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "import.h"

#define DW IMP_KIND(GEOM_WISHBONE)

static const struct imp_name names[] = {
	{ "CHAS_LowFor", PT_E, 0, 0 },
	{ "CHAS_LowAft", PT_D, 0, 0 },
	{ "UPRI_LowPnt", PT_A, 0, 0 },
	{ "CHAS_UppFor", PT_G, DW, 0 },
	{ "CHAS_UppAft", PT_F, DW, 0 },
	{ "UPRI_UppPnt", PT_C, DW, 0 },
	{ "CHAS_TiePnt", PT_B0, 0, 0 },
	{ "UPRI_TiePnt", PT_B, 0, 0 },
	{ NULL, 0, 0, 0 },
};

/* The rows of the Wheels section that give the wheel centre. */
enum wheel_row { W_HALF, W_LON, W_LAT, W_VERT, W_DIA, W_COUNT };
static const char *const wheel_label[W_COUNT] = {
	[W_HALF] = "Half Track", [W_LON] = "Longitudinal Offset", [W_LAT] = "Lateral Offset",
	[W_VERT] = "Vertical Offset", [W_DIA] = "Tire Diameter",
};

#define MAX_FIELDS 32

static int sniff(const char *text)
{
	for (const struct imp_name *n = names; n->name; n++)
		if (strstr(text, n->name))
			return 70;
	return 0;
}

struct state {
	const struct imp_unit *unit;
	int kind;                     /* from a section title, or -1 */
	char section[40];
	double wheel[W_COUNT][2];     /* in the file's unit; NaN: not given */
	long wheel_line[W_COUNT];
	int side;                     /* 0 left, 1 right: the column read */
};

/* Numbers after field i: left's three and right's three (empty fields
 * skipped).  The count. */
static int numbers_after(struct session *s, char **f, int n, int i, double v[6])
{
	static const struct imp_unit raw = { "", "", 1, 1 };
	int k = 0;

	for (int j = i + 1; j < n && k < 6; j++) {
		if (!*f[j])
			continue;
		if (imp_number(s, "coordinate", f[j], &raw, &v[k]) < 0)
			return -1;
		k++;
	}
	return k;
}

static int unit_row(struct session *s, struct state *st, char **f, int n, int i)
{
	for (int j = i + 1; j < n; j++)
		if (*f[j]) {
			if (!(st->unit = imp_unit_find(f[j])))
				return session_err(s, "User Options: length '%.40s' is not a unit hardpoint reads (%s)",
				                   f[j], imp_unit_list());
			return 0;
		}
	return session_err(s, "User Options: no unit after 'Length'");
}

static int wheel_row(struct session *s, struct state *st, char **f, int n, int i, int w)
{
	double v[6];
	int k = numbers_after(s, f, n, i, v);

	if (k < 0)
		return -1;
	if (k < 1)
		return session_err(s, "Wheels: '%s' has no number", wheel_label[w]);
	st->wheel[w][0] = v[0];
	st->wheel[w][1] = k > 1 ? v[1] : v[0];
	st->wheel_line[w] = s->loc->line;
	return 0;
}

static int point_row(struct session *s, struct state *st, char **f, int n, int i,
                     const struct imp_opts *o, struct imp_result *r)
{
	const struct imp_name *nm = imp_lookup(names, f[i], st->kind < 0 ? GEOM_WISHBONE : (enum geom_kind)st->kind);
	int pt = imp_map_point(o->map, f[i]);
	double v[6];
	int k;

	if (pt < 0 && nm)
		pt = nm->pt;
	if (pt < 0) {
		imp_ignore(r, f[i], s->loc->line);
		return 0;
	}
	if ((k = numbers_after(s, f, n, i, v)) < 0)
		return -1;
	if (k < 3 * (st->side + 1))
		return session_err(s, "%.40s: expected X Y Z for the %s wheel", f[i], st->side ? "right" : "left");
	for (int a = 0; a < 3; a++) {
		double *x = &v[3 * st->side + a];
		*x = imp_mm(*x, r->unit);
		if (!(fabs(*x) <= ARG_NUMBER_MAX))
			return session_err(s, "%.40s: a coordinate is out of range (within +-1e6 mm)", f[i]);
	}
	return imp_set(s, r, pt, v3(v[3 * st->side], v[3 * st->side + 1], v[3 * st->side + 2]), f[i]);
}

/* A section title in the first field: the topology it says. */
static void section(struct state *st, const char *t)
{
	int k = -1;

	if (imp_same(t, "Double A-Arm") || imp_contains(t, "wishbone"))
		k = GEOM_WISHBONE;
	else if (imp_contains(t, "pherson") || imp_contains(t, "strut"))
		k = GEOM_MACPHERSON;
	if (k >= 0 && st->kind < 0) {
		st->kind = k;
		snprintf(st->section, sizeof st->section, "%.39s", t);
	}
}

static int row(struct session *s, struct state *st, char **f, int n, const struct imp_opts *o,
               struct imp_result *r)
{
	if (n > 1 && *f[0] && imp_same(f[1], "Point Name"))
		section(st, f[0]);
	for (int i = 0; i < n && i < MAX_FIELDS; i++) {
		if (!*f[i] || imp_is_number(f[i]))
			continue;
		if (imp_same(f[i], "Length"))
			return unit_row(s, st, f, n, i);
		for (int w = 0; w < W_COUNT; w++)
			if (imp_same(f[i], wheel_label[w]))
				return wheel_row(s, st, f, n, i, w);
		if (imp_lookup(names, f[i], GEOM_WISHBONE) || imp_map_point(o->map, f[i]) >= 0 ||
		    (i > 0 && !*f[0] && n > i + 3 && imp_is_number(f[i + 1])))
			return point_row(s, st, f, n, i, o, r);
		return 0;
	}
	return 0;
}

/* The wheel centre and radius from the Wheels rows. */
static int wheel_centre(struct session *s, struct state *st, struct imp_result *r)
{
	double v[W_COUNT], lsign = st->side ? -1 : 1;
	vec3 p;

	for (int w = 0; w < W_COUNT; w++)
		if (isnan(st->wheel[w][0]) && w != W_LAT && w != W_LON && w != W_VERT)
			return 0; /* no wheel centre: the required check says so */
	for (int w = 0; w < W_COUNT; w++)
		v[w] = isnan(st->wheel[w][0]) ? 0 : imp_mm(st->wheel[w][st->side], r->unit);
	s->loc->line = st->wheel_line[W_DIA];
	if (!(v[W_DIA] > 0))
		return session_err(s, "Wheels: the Tire Diameter must be positive");
	p = v3(v[W_LON], lsign * (v[W_HALF] + v[W_LAT]), v[W_DIA] / 2 + v[W_VERT]);
	s->loc->line = st->wheel_line[W_HALF];
	if (imp_set(s, r, PT_P, p, "the Wheels rows") < 0)
		return -1;
	r->radius = v[W_DIA] / 2;
	r->track = 2 * v[W_HALF];
	return 0;
}

/* Read the units first: point rows need them. */
static int find_unit(struct session *s, const char *text, char sep, struct state *st)
{
	char *copy = xstrdup(text), *line, *f[MAX_FIELDS];
	struct imp_lines it = { copy, s };
	long at = s->loc->line;
	int rc = 0;

	while (rc == 0 && (line = imp_next_line(&it)) != NULL) {
		int n = imp_fields(line, sep, f, MAX_FIELDS);
		for (int i = 0; i < n && i < MAX_FIELDS; i++)
			if (imp_same(f[i], "Length")) {
				rc = unit_row(s, st, f, n < MAX_FIELDS ? n : MAX_FIELDS, i);
				break;
			}
	}
	free(copy);
	if (rc == 0)
		s->loc->line = at;
	return rc;
}

static int parse(struct session *s, char *text, const struct imp_opts *o, struct imp_result *r)
{
	struct state st = { .kind = -1 };
	char sep = imp_separator(text), *line, *f[MAX_FIELDS];
	struct imp_lines it = { text, s };

	st.unit = imp_unit_find("mm");
	for (int w = 0; w < W_COUNT; w++)
		st.wheel[w][0] = st.wheel[w][1] = NAN;
	st.side = o->side >= 0 ? o->side == SIDE_RIGHT : o->cur_side == SIDE_RIGHT;
	if (find_unit(s, text, sep, &st) < 0)
		return -1;
	r->unit = o->unit ? o->unit : st.unit;
	while ((line = imp_next_line(&it)) != NULL) {
		int n = imp_fields(line, sep, f, MAX_FIELDS);
		if (row(s, &st, f, n < MAX_FIELDS ? n : MAX_FIELDS, o, r) < 0)
			return -1;
	}
	if (wheel_centre(s, &st, r) < 0)
		return -1;
	r->kind = st.kind >= 0 ? st.kind : (r->has & (1u << PT_C)) ? GEOM_WISHBONE : -1;
	if (r->kind < 0)
		return session_err(s, "no section says the topology (Double A-Arm), and there is no UPRI_UppPnt");
	r->replace = 1;
	imp_set_frame(r, &IMP_FRAME_OPTIMUMK, st.side ? SIDE_RIGHT : SIDE_LEFT);
	snprintf(r->detail, sizeof r->detail, "section %s, %s wheel",
	         st.section[0] ? st.section : "(none)", st.side ? "right" : "left");
	return 0;
}

/* The offset v with base + v == want exactly, if a neighbour of want -
 * base gives it. */
static double exact_offset(double want, double base)
{
	double v = want - base, lo = v, hi = v;

	for (int i = 0; i < 8 && base + v != want; i++) {
		lo = nextafter(lo, -INFINITY);
		hi = nextafter(hi, INFINITY);
		v = base + lo == want ? lo : base + hi == want ? hi : v;
	}
	return v;
}

static void cells(struct strbuf *b, const char *label, double l, double r, const struct imp_unit *u)
{
	sb_printf(b, ",%s,", label);
	imp_put_length(b, l, u);
	sb_add(b, ",,,,");
	imp_put_length(b, r, u);
	sb_add(b, "\n");
}

static void point(struct strbuf *b, const char *name, vec3 l, const struct imp_unit *u)
{
	vec3 v[2] = { l, v3(l.x, -l.y, l.z) };
	sb_printf(b, ",%s", name);
	for (int k = 0; k < 2; k++) {
		for (int a = 0; a < 3; a++) {
			sb_add(b, ",");
			imp_put_length(b, v3_get(v[k], a), u);
		}
		if (k == 0)
			sb_add(b, ",");
	}
	sb_add(b, "\n");
}

static const char *unit_word(const struct imp_unit *u)
{
	return u->word;
}

static int write(const struct design *d, const struct imp_unit *u, struct strbuf *b, const char **why)
{
	struct geom g;
	vec3 p;

	if (d->g.kind != GEOM_WISHBONE) {
		*why = "OptimumKinematics's double A-arm layout is a double wishbone; this design is not one";
		return -1;
	}
	imp_export_geom(d, &g);
	sb_printf(b, "Name:,hardpoint design\nType:,Suspension\n\nUser Options,Length,%s,%s\n"
	          ",Angle,degree,deg\n\nDouble A-Arm,Point Name,Left,,,,Right\n,,X,Y,Z,,X,Y,Z\n",
	          unit_word(u), u->name);
	for (const struct imp_name *n = names; n->name; n++)
		if (geom_has(&g, n->pt))
			point(b, n->name, imp_to_tool(d, &IMP_FRAME_OPTIMUMK, SIDE_LEFT, g.pt[n->pt]), u);
	p = imp_to_tool(d, &IMP_FRAME_OPTIMUMK, SIDE_LEFT, g.pt[PT_P]);
	sb_add(b, "\nWheels,Point Name,Left,,,,Right\n");
	cells(b, "Half Track", p.y, p.y, u);
	cells(b, "Longitudinal Offset", p.x, p.x, u);
	cells(b, "Lateral Offset", 0, 0, u);
	cells(b, "Vertical Offset", exact_offset(p.z, g.radius), exact_offset(p.z, g.radius), u);
	cells(b, "Tire Diameter", 2 * g.radius, 2 * g.radius, u);
	return 0;
}

const struct imp_format imp_optimumk = {
	.name = "optimumk",
	.title = "OptimumKinematics CSV export",
	.sniff = sniff,
	.parse = parse,
	.write = write,
	.names = names,
};
