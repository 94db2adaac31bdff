/* import-table.c - plain tables of points, as CAD programs, CMM reports and
 * spreadsheets write them, and hardpoint's own `export points` CSV.
 *
 * The first line that is not blank or a # comment is the header: it names
 * the columns, in any case and any order: the point's name (name, point,
 * label, id or hardpoint) and x, y, z, each optionally with its unit
 * ("X [mm]", "y (in)", "z_m").  Fields are separated by commas,
 * semicolons or tabs, whichever the file uses (with semicolons, a
 * decimal comma is read as a point).  Each row after it is one point: a
 * hardpoint name (A B C C0 ...) or a name the user maps (`map
 * lca_front=E`).  Other columns are listed as ignored.  The rows update
 * the points they name; the others keep their values.  A table has no
 * frame: the design's stays.
 *
 * Export writes hardpoint's own form, name,x,y,z in the design's frame. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "import.h"
#include "points-csv.h"

/* The words a header may call the name column. */
static const char *const name_heads[] = { "name", "point", "label", "id", "hardpoint", "point name", NULL };

#define MAX_COLUMNS 64

struct cols { int name, xyz[3], n; const struct imp_unit *unit; };

static int sniff(const char *text)
{
	(void)text;
	return 1; /* the fallback: any table */
}

/* Is head the axis letter, alone or with a unit ("x [mm]", "X_mm")?
 * The unit, if any, into *u. */
static int axis_head(const char *head, char axis, const struct imp_unit **u)
{
	char buf[24];
	const char *rest;

	if (tolower((unsigned char)head[0]) != axis)
		return 0;
	rest = head + 1;
	if (!*rest)
		return 1;
	while (*rest == ' ' || *rest == '_' || *rest == '[' || *rest == '(')
		rest++;
	snprintf(buf, sizeof buf, "%.*s", (int)strcspn(rest, "])"), rest);
	return (*u = imp_unit_find(buf)) != NULL;
}

static int is_name_head(const char *h)
{
	for (int i = 0; name_heads[i]; i++)
		if (imp_same(h, name_heads[i]))
			return 1;
	return 0;
}

static int header(struct session *s, char *line, char sep, struct cols *c, struct imp_result *r)
{
	char *f[MAX_COLUMNS];
	int n = imp_fields(line, sep, f, MAX_COLUMNS);

	c->name = c->xyz[0] = c->xyz[1] = c->xyz[2] = -1;
	c->unit = NULL;
	for (int i = 0; i < n && i < MAX_COLUMNS; i++) {
		const struct imp_unit *u = NULL;
		int hit = 0;
		if (c->name < 0 && is_name_head(f[i]))
			hit = 1, c->name = i;
		for (int a = 0; a < 3 && !hit; a++)
			if (c->xyz[a] < 0 && axis_head(f[i], (char)("xyz"[a]), &u)) {
				hit = 1;
				c->xyz[a] = i;
				if (u)
					c->unit = u;
			}
		if (!hit)
			imp_ignore(r, *f[i] ? f[i] : "(an empty column)", 0);
	}
	c->n = n;
	if (c->name < 0 || c->xyz[0] < 0 || c->xyz[1] < 0 || c->xyz[2] < 0)
		return session_err(s, "expected the header line naming the columns " POINTS_CSV_HEADER
		                   " (any case, any order; name may be point, label or id)");
	return 0;
}

/* The point a row's name is: the user's map first, then hardpoint's names. */
static int row_point(struct session *s, const char *name, const struct imp_opts *o)
{
	int pt = imp_map_point(o->map, name);

	if (pt < 0)
		pt = geom_point_find(name);
	if (pt < 0)
		return session_err(s, "unknown point '%.40s'; expected one of %s, or map NAME=POINT", name,
		                   geom_point_list());
	return pt;
}

static int row(struct session *s, char *line, char sep, const struct cols *c, const struct imp_opts *o,
               struct imp_result *r)
{
	char *f[MAX_COLUMNS];
	int n = imp_fields(line, sep, f, MAX_COLUMNS), pt;
	double v[3];

	if (n != c->n)
		return session_err(s, "expected %d fields (as the header has), got %d", c->n, n);
	if ((pt = row_point(s, f[c->name], o)) < 0)
		return -1;
	for (int a = 0; a < 3; a++)
		if (imp_number(s, a == 0 ? "x" : a == 1 ? "y" : "z", f[c->xyz[a]], r->unit, &v[a]) < 0)
			return -1;
	return imp_set(s, r, pt, v3(v[0], v[1], v[2]), f[c->name]);
}

static int parse(struct session *s, char *text, const struct imp_opts *o, struct imp_result *r)
{
	struct imp_lines it = { text, s };
	struct cols c = { .n = 0 };
	char sep = imp_separator(text), *line;
	int have_header = 0;

	while ((line = imp_next_line(&it)) != NULL) {
		char *t = imp_trim(line);
		if (!*t || *t == '#')
			continue;
		if (!have_header) {
			if (header(s, line, sep, &c, r) < 0)
				return -1;
			r->unit = o->unit ? o->unit : c.unit ? c.unit : imp_unit_find("mm");
			have_header = 1;
		} else if (row(s, line, sep, &c, o, r) < 0) {
			return -1;
		}
	}
	if (!have_header)
		return session_err(s, "no header line: expected " POINTS_CSV_HEADER);
	if (!r->has)
		return session_err(s, "no points in the file (after its header '" POINTS_CSV_HEADER "')");
	snprintf(r->detail, sizeof r->detail, "separator '%s'", sep == '\t' ? "tab" : sep == ';' ? ";" : ",");
	return 0;
}

static int write(const struct design *d, const struct imp_unit *u, struct strbuf *b, const char **why)
{
	(void)why;
	if (u->num == u->den)
		sb_add(b, POINTS_CSV_HEADER "\n");
	else
		sb_printf(b, "name,x [%s],y [%s],z [%s]\n", u->name, u->name, u->name);
	for (int i = 0; i < PT_COUNT; i++) {
		if (!geom_has(&d->g, i))
			continue;
		sb_printf(b, "%s,", geom_point_name(i));
		imp_put_length(b, d->g.pt[i].x, u);
		sb_add(b, ",");
		imp_put_length(b, d->g.pt[i].y, u);
		sb_add(b, ",");
		imp_put_length(b, d->g.pt[i].z, u);
		sb_add(b, "\n");
	}
	return 0;
}

const struct imp_format imp_table = {
	.name = "points",
	.title = "table of points",
	.sniff = sniff,
	.parse = parse,
	.write = write,
	.names = NULL,
};
