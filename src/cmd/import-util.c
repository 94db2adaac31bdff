/* import-util.c - what every format's parser and writer shares: lines and
 * words, numbers with their unit, name tables, the tools' frames and the
 * exact printing of lengths in another unit.  Reads no file and prints
 * nothing: errors go through session_err at the line being read. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd.h"
#include "import.h"
#include "number.h"

static const struct imp_unit units[] = {
	{ "mm", "millimeter", 1, 1 }, { "cm", "centimeter", 10, 1 }, { "m", "meter", 1000, 1 },
	{ "in", "inch", 254, 10 }, { "ft", "foot", 3048, 10 },
};
#define NUNITS (sizeof units / sizeof units[0])

/* Every spelling the formats use, and the unit it is. */
static const struct { const char *word; int unit; } unit_words[] = {
	{ "mm", 0 }, { "millimeter", 0 }, { "millimeters", 0 }, { "millimetre", 0 }, { "millimetres", 0 },
	{ "cm", 1 }, { "centimeter", 1 }, { "centimeters", 1 }, { "centimetre", 1 }, { "centimetres", 1 },
	{ "m", 2 }, { "meter", 2 }, { "meters", 2 }, { "metre", 2 }, { "metres", 2 },
	{ "in", 3 }, { "inch", 3 }, { "inches", 3 },
	{ "ft", 4 }, { "foot", 4 }, { "feet", 4 },
};
_Static_assert(NUNITS == 5, "unit_words names five units");

const struct imp_unit *imp_unit_find(const char *name)
{
	char buf[32];
	size_t n;

	while (*name == ' ' || *name == '\'' || *name == '"')
		name++;
	n = strcspn(name, " '\"");
	if (n == 0 || n >= sizeof buf)
		return NULL;
	memcpy(buf, name, n);
	buf[n] = '\0';
	for (size_t i = 0; i < sizeof unit_words / sizeof unit_words[0]; i++)
		if (strcasecmp(buf, unit_words[i].word) == 0)
			return &units[unit_words[i].unit];
	return NULL;
}

double imp_mm(double v, const struct imp_unit *u)
{
	return u->den == 1 ? v * u->num : v * u->num / u->den;
}

const char *imp_unit_list(void)
{
	return "mm, cm, m, in, ft";
}

void imp_result_init(struct imp_result *r)
{
	memset(r, 0, sizeof *r);
	r->kind = -1;
	r->unit = &units[0];
	r->radius = r->track = r->camber0 = r->toe0 = NAN;
	sb_init(&r->ignored);
	sb_init(&r->notes);
}

void imp_result_free(struct imp_result *r)
{
	sb_free(&r->ignored);
	sb_free(&r->notes);
}

void imp_ignore(struct imp_result *r, const char *what, long line)
{
	if (r->ignored.n > 600) { /* a long file: say how it goes on, once */
		if (r->ignored.p[r->ignored.n - 1] != '.')
			sb_add(&r->ignored, ", ...");
		return;
	}
	sb_printf(&r->ignored, "%s%.40s", r->ignored.n ? ", " : "", what);
	if (line > 0)
		sb_printf(&r->ignored, " (line %ld)", line);
}

int imp_set(struct session *s, struct imp_result *r, int pt, vec3 v, const char *name)
{
	if (r->has & (1u << pt))
		return session_err(s, "point %s is given twice: '%.40s' here and '%s' on line %ld",
		                   geom_point_name(pt), name, r->src[pt], r->line[pt]);
	r->pt[pt] = v;
	r->has |= 1u << pt;
	r->line[pt] = s->loc ? s->loc->line : 0;
	snprintf(r->src[pt], sizeof r->src[pt], "%.40s", name);
	return 0;
}

char *imp_next_line(struct imp_lines *it)
{
	char *line = it->p, *nl;
	size_t n;

	if (!line || !*line)
		return NULL;
	if ((nl = strchr(line, '\n')) != NULL) {
		*nl = '\0';
		it->p = nl + 1;
	} else {
		it->p = line + strlen(line);
	}
	n = strlen(line);
	if (n && line[n - 1] == '\r')
		line[n - 1] = '\0';
	if (it->s->loc)
		it->s->loc->line++;
	return line;
}

char *imp_trim(char *t)
{
	char *e;

	while (*t == ' ' || *t == '\t')
		t++;
	e = t + strlen(t);
	while (e > t && (e[-1] == ' ' || e[-1] == '\t'))
		*--e = '\0';
	if (e - t >= 2 && (*t == '\'' || *t == '"') && e[-1] == *t) {
		e[-1] = '\0';
		t++;
	}
	return t;
}

int imp_words(char *t, char **w, int max)
{
	int n = 0;

	for (;;) {
		char q;
		while (*t == ' ' || *t == '\t')
			t++;
		if (!*t)
			return n;
		if (n == max)
			return max + 1;
		q = (*t == '\'' || *t == '"') ? *t : 0;
		if (q)
			t++;
		w[n++] = t;
		while (*t && (q ? *t != q : (*t != ' ' && *t != '\t')))
			t++;
		if (*t)
			*t++ = '\0';
	}
}

int imp_is_number(const char *t)
{
	double x;
	return number_parse(t, &x) == NUMBER_OK;
}

int imp_number(struct session *s, const char *what, const char *text, const struct imp_unit *u,
               double *mm)
{
	double x = 0;

	switch (number_parse(text, &x)) {
	case NUMBER_OK:
		break;
	case NUMBER_HEX:
		return session_err(s, "%s: '%.40s' is hexadecimal; only decimal numbers are read", what, text);
	case NUMBER_INFINITE:
		return session_err(s, "%s: '%.40s' is out of range (a finite number within +-1e6 mm)", what, text);
	default:
		return session_err(s, "%s: expected a number, got '%.40s'", what, text);
	}
	x = imp_mm(x, u);
	if (!(fabs(x) <= ARG_NUMBER_MAX))
		return session_err(s, "%s: '%.40s' %s is out of range (a finite number within +-1e6 mm)",
		                   what, text, u->name);
	*mm = x;
	return 0;
}

/* Next character of a name for comparing: runs of space, '_', '-' are one. */
static int name_char(const char **p)
{
	const char *s = *p;
	if (*s == ' ' || *s == '_' || *s == '-' || *s == '\t') {
		while (*s == ' ' || *s == '_' || *s == '-' || *s == '\t')
			s++;
		*p = s;
		return ' ';
	}
	*p = s + (*s != '\0');
	return tolower((unsigned char)*s);
}

int imp_same(const char *a, const char *b)
{
	for (;;) {
		int ca = name_char(&a), cb = name_char(&b);
		if (ca != cb)
			return 0;
		if (!ca)
			return 1;
	}
}

const struct imp_name *imp_lookup(const struct imp_name *t, const char *name, enum geom_kind k)
{
	for (; t->name; t++)
		if ((!t->kinds || (t->kinds & IMP_KIND(k))) && imp_same(t->name, name))
			return t;
	return NULL;
}

int imp_map_point(const struct imp_map *m, const char *name)
{
	for (int i = 0; m && i < m->n; i++)
		if (imp_same(m->name[i], name))
			return m->pt[i];
	return -1;
}

const struct imp_tool_frame IMP_FRAME_ADAMS = { -1, -1 };
const struct imp_tool_frame IMP_FRAME_OPTIMUMK = { 1, 1 };

void imp_set_frame(struct imp_result *r, const struct imp_tool_frame *tf, enum geom_side side)
{
	int left = side == SIDE_LEFT ? 1 : -1; /* the wheel's outward, as +-left */

	r->frame_set = 1;
	r->frame.fwd = tf->xs;
	r->frame.out = tf->ys * left;
	r->frame.side = side;
	r->centre = 0;
}

vec3 imp_to_tool(const struct design *d, const struct imp_tool_frame *tf, enum geom_side as, vec3 p)
{
	const struct geom *g = &d->g;
	int lsign = g->frame.side == SIDE_LEFT ? g->frame.out : -g->frame.out;
	double f = g->frame.fwd * p.x, l;

	if (lsign * tf->ys > 0 && d->veh.centre_y == 0) /* the tool's own y: exact */
		l = p.y * tf->ys;
	else
		l = lsign * (p.y - d->veh.centre_y);
	if (as != g->frame.side)
		l = -l;
	return v3(tf->xs * f, tf->ys * l, p.z);
}

void imp_put_length(struct strbuf *b, double mm, const struct imp_unit *u)
{
	double v = mm * u->den / u->num, lo = v, hi = v;

	if (imp_mm(v, u) != mm)
		for (int i = 0; i < 8; i++) {
			lo = nextafter(lo, -INFINITY);
			hi = nextafter(hi, INFINITY);
			if (imp_mm(lo, u) == mm) { v = lo; break; }
			if (imp_mm(hi, u) == mm) { v = hi; break; }
		}
	sb_num(b, v);
}

vec3 imp_spin_axis(const struct geom *g)
{
	double t = g->toe0 * M_PI / 180, cam = g->camber0 * M_PI / 180;
	vec3 h = v3_add(v3_scale(geom_out(g), cos(t)), v3_scale(geom_fwd(g), sin(t)));
	return v3_axpy(v3_scale(h, cos(cam)), -sin(cam), v3(0, 0, 1));
}

void imp_camber_toe(const struct imp_result *r, vec3 s, double *camber, double *toe)
{
	vec3 fwd = v3(r->frame.fwd, 0, 0), out = v3(0, r->frame.out, 0);

	*camber = geom_camber_of(s) + 0.0; /* never -0 */
	*toe = geom_toe_of(fwd, out, s) + 0.0;
}

void imp_export_geom(const struct design *d, struct geom *g)
{
	*g = d->g;
	if (g->kind == GEOM_WISHBONE && !geom_has(g, PT_F) && geom_has(g, PT_C0)) {
		vec3 h = v3_scale(v3_sub(g->pt[PT_E], g->pt[PT_D]), 0.5);
		geom_set_point(g, PT_F, v3_sub(g->pt[PT_C0], h));
		geom_set_point(g, PT_G, v3_add(g->pt[PT_C0], h));
	}
}

int imp_contains(const char *text, const char *word)
{
	size_t n = strlen(word);
	for (; *text; text++)
		if (strncasecmp(text, word, n) == 0)
			return 1;
	return 0;
}

char imp_separator(const char *text)
{
	size_t tab = 0, semi = 0, comma = 0;
	int lines = 0;

	for (const char *p = text; *p && lines < 8; p++) {
		if (*p == '#' && (p == text || p[-1] == '\n')) {
			p += strcspn(p, "\n");
			if (!*p)
				break;
			continue;
		}
		tab += *p == '\t';
		semi += *p == ';';
		comma += *p == ',';
		lines += *p == '\n';
	}
	return tab > semi && tab > comma ? '\t' : semi > comma / 2 && semi ? ';' : ',';
}

/* "1,5" -> "1.5": one comma between digits, no point. */
static void decimal_comma(char *t)
{
	char *c = strchr(t, ',');
	if (c && c > t && isdigit((unsigned char)c[-1]) && isdigit((unsigned char)c[1]) &&
	    !strchr(c + 1, ',') && !strchr(t, '.'))
		*c = '.';
}

int imp_fields(char *line, char sep, char **f, int max)
{
	int n = 0;

	for (char *p = line; ; ) {
		char *c = strchr(p, sep);
		if (c)
			*c = '\0';
		if (n < max) {
			f[n] = imp_trim(p);
			if (sep == ';')
				decimal_comma(f[n]);
		}
		n++;
		if (!c)
			return n;
		p = c + 1;
	}
}
