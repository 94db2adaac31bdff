/* cmd-points.c - hard points in and out as CSV: import points, and the
 * text of export points.
 *
 * The format is one header line, name,x,y,z, then one row per point: its
 * name (geom_point_list: A B C C0 D E F G B0 P L L0 K S S0) and coordinates in mm, in the hard-point
 * frame.  Blank lines and lines starting with # are skipped, CR LF line
 * ends, a UTF-8 byte-order mark (the reader drops both) and spaces around
 * fields are allowed.  An import checks every row
 * before it sets any point. */
#include <string.h>
#include <strings.h>
#include <stdlib.h>

#include "cmd.h"
#include "handlers.h"
#include "points-csv.h"
#include "reader.h"

void points_csv(const struct geom *g, struct strbuf *b)
{
	sb_add(b, POINTS_CSV_HEADER "\n");
	for (int i = 0; i < PT_COUNT; i++) {
		if (!geom_has(g, i))
			continue;
		sb_printf(b, "%s,", geom_point_name(i));
		sb_num(b, g->pt[i].x);
		sb_add(b, ",");
		sb_num(b, g->pt[i].y);
		sb_add(b, ",");
		sb_num(b, g->pt[i].z);
		sb_add(b, "\n");
	}
}

/* Cut line at commas into at most max trimmed fields; the count. */
static int fields(char *line, char **f, int max)
{
	int n = 0;
	for (char *p = line; ; ) {
		char *c = strchr(p, ','), *e;
		if (c)
			*c = '\0';
		while (*p == ' ' || *p == '\t')
			p++;
		e = p + strlen(p);
		while (e > p && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r'))
			*--e = '\0';
		if (n < max)
			f[n] = p;
		n++;
		if (!c)
			return n;
		p = c + 1;
	}
}

struct row { int pt; vec3 v; };

static int parse_row(struct session *s, char *line, struct row *r, const int *seen)
{
	char *f[4];
	int n = fields(line, f, 4);

	if (n != 4)
		return session_err(s, "expected 4 fields (name,x,y,z), got %d", n);
	if ((r->pt = geom_point_find(f[0])) < 0)
		return session_err(s, "unknown point '%.40s'; expected one of %s", f[0],
		                   geom_point_list());
	if (seen[r->pt])
		return session_err(s, "point %s is given twice (first on line %d)", geom_point_name(r->pt),
		                   seen[r->pt]);
	return arg_number(s, "x", f[1], &r->v.x) || arg_number(s, "y", f[2], &r->v.y) ||
	       arg_number(s, "z", f[3], &r->v.z) ? -1 : 0;
}

/* One line of the file: the header first, then a row; blank lines and
 * comments skipped.  0, or -1 after an error. */
static int parse_line(struct session *s, char *line, int *header, struct row *rows, int *n, int *seen)
{
	char *t = line + strspn(line, " \t\r");

	if (!*t || *t == '#')
		return 0;
	if (!*header) {
		char *f[4];
		int k = fields(line, f, 4);
		if (k != 4 || strcasecmp(f[0], "name") || strcasecmp(f[1], "x") ||
		    strcasecmp(f[2], "y") || strcasecmp(f[3], "z"))
			return session_err(s, "expected the header line '" POINTS_CSV_HEADER "'");
		*header = 1;
		return 0;
	}
	if (parse_row(s, line, &rows[*n], seen) < 0)
		return -1;
	seen[rows[*n].pt] = (int)s->loc->line;
	(*n)++;
	return 0;
}

/* Read every row of the file into rows (at most one per point). */
static int parse_points(struct session *s, struct reader *r, struct row *rows, int *n)
{
	int seen[PT_COUNT] = { 0 }, header = 0, got;
	char *line;

	*n = 0;
	while ((got = reader_line(r, &line)) > 0)
		if (parse_line(s, line, &header, rows, n, seen) < 0)
			return -1;
	if (got < 0)
		return -1;
	if (*n == 0) /* at the last line read: the header, or what ends the file */
		return session_err(s, "no points in the file (after its header '" POINTS_CSV_HEADER "')");
	return 0;
}

int cmd_import(struct session *s, int argc, char **argv)
{
	struct row rows[PT_COUNT];
	struct reader r;
	int n, rc;

	(void)argc;
	if (strcasecmp(argv[1], "points") != 0)
		return session_err(s, "expected 'points', got '%.40s'; usage: import points FILE", argv[1]);
	if (reader_open(&r, s, argv[2], 0) < 0)
		return -1;
	rc = parse_points(s, &r, rows, &n);
	if (reader_close(&r) < 0 || rc < 0)
		return -1;
	for (int i = 0; i < n; i++)
		geom_set_point(&s->d.g, rows[i].pt, rows[i].v);
	return 0;
}
