/* tui-geom.c - the geometry panel's picture: the front, side or top view
 * of the design pose as cells of the terminal.
 *
 * The picture is `plot geometry`'s (plot-geom.h): the same figure, its
 * layers drawn here instead of by gnuplot, so what the panel shows is
 * what a plot of the same view shows.  On a UTF-8 terminal each cell is a
 * braille character, 2 x 4 dots, which are about square; otherwise one
 * character per cell, a cell twice as tall as wide, lines drawn with
 * - | / \.  Both keep the scales equal.  The points' names are written
 * beside them, the selected one marked.  No curses (tui-screen.c draws
 * the cells). */
#include "tui-model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot-geom.h"
#include "view-fig.h"

/* Dots of a cell: 2 across, 4 down (Unicode's braille numbering). */
static const unsigned char dot_bit[4][2] = { { 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 }, { 0x40, 0x80 } };

struct fit {
	double ulo, vhi, umax, vlo, scale; /* scale: dots (or columns) per mm across */
	int flip_u, flip_v, sx, sy;        /* sub-cells per cell across and down */
	struct view_proj proj;
};

void tui_geo_free(struct tui_geo *g)
{
	free(g->dots);
	free(g->ch);
	free(g->cls);
	memset(g, 0, sizeof *g);
}

static void clear(struct tui_geo *g, int w, int h, int braille)
{
	size_t n = (size_t)(w > 0 ? w : 0) * (size_t)(h > 0 ? h : 0);

	g->w = w > 0 ? w : 0;
	g->h = h > 0 ? h : 0;
	g->braille = braille;
	g->dots = xrealloc(g->dots, n + 1);
	g->ch = xrealloc(g->ch, n + 1);
	g->cls = xrealloc(g->cls, n + 1);
	memset(g->dots, 0, n);
	memset(g->ch, ' ', n);
	memset(g->cls, GEO_BLANK, n);
	g->why[0] = '\0';
}

/* The class a part is drawn in. */
static int part_class(int part)
{
	switch (part) {
	case SK_LOWER_ARM: case SK_ARM: return GEO_LOWER;
	case SK_UPPER_ARM: return GEO_UPPER;
	case SK_STRUT: case SK_SPRING: return GEO_STRUT;
	case SK_TIE_ROD: case SK_RACK: return GEO_TIE;
	case SK_ARB: return GEO_ARB;
	case SK_TYRE: return GEO_TYRE;
	case SK_UPRIGHT: return GEO_UPRIGHT;
	default: return GEO_REF;
	}
}

/* ---- the fit: the view's box into the cells, equal scales ---- */

static void extent(const struct vfig *f, const struct view_proj *p, double lo[2], double hi[2])
{
	lo[0] = lo[1] = INFINITY;
	hi[0] = hi[1] = -INFINITY;
	for (size_t i = 0; i < f->nl; i++)
		for (size_t j = 0; j < f->l[i].n; j++)
			for (int e = 0; e < 2; e++) {
				double u, v;
				view_project(p, e ? f->l[i].it[j].b : f->l[i].it[j].a, &u, &v);
				lo[0] = fmin(lo[0], u);
				hi[0] = fmax(hi[0], u);
				lo[1] = fmin(lo[1], v);
				hi[1] = fmax(hi[1], v);
			}
}

static int fit(const struct tui_geo *g, const struct vfig *f, struct fit *t)
{
	double lo[2], hi[2], su, sv;

	t->proj = f->proj;
	t->sx = g->braille ? 2 : 1;
	t->sy = g->braille ? 4 : 1;
	extent(f, &f->proj, lo, hi);
	if (!(hi[0] > lo[0]) || !(hi[1] > lo[1]))
		return 0;
	/* braille dots are about square; a character cell is twice as tall as wide */
	su = (g->w * t->sx - 1) / (hi[0] - lo[0]);
	sv = (g->h * t->sy - 1) / (hi[1] - lo[1]) * (g->braille ? 1 : 2);
	t->scale = fmin(su, sv);
	/* centred in the panel */
	t->ulo = 0.5 * (lo[0] + hi[0]) - 0.5 * (g->w * t->sx - 1) / t->scale;
	t->umax = 0.5 * (lo[0] + hi[0]) + 0.5 * (g->w * t->sx - 1) / t->scale;
	t->vlo = 0.5 * (lo[1] + hi[1]) - 0.5 * (g->h * t->sy - 1) / t->scale * (g->braille ? 1 : 2);
	t->vhi = 0.5 * (lo[1] + hi[1]) + 0.5 * (g->h * t->sy - 1) / t->scale * (g->braille ? 1 : 2);
	t->flip_u = f->proj.flip_u;
	t->flip_v = f->proj.flip_v;
	return 1;
}

/* Sub-cell coordinates (dots, or cells) of a point, x right, y down. */
static void place(const struct fit *t, int braille, vec3 x, double *px, double *py)
{
	double u, v, vs = t->scale / (braille ? 1 : 2);

	view_project(&t->proj, x, &u, &v);
	*px = t->flip_u ? (t->umax - u) * t->scale : (u - t->ulo) * t->scale;
	*py = t->flip_v ? (v - t->vlo) * vs : (t->vhi - v) * vs;
}

/* ---- drawing ---- */

static void set_dot(struct tui_geo *g, int x, int y, int cls, char ascii)
{
	int cx = g->braille ? x / 2 : x, cy = g->braille ? y / 4 : y;
	size_t k;

	if (x < 0 || y < 0 || cx >= g->w || cy >= g->h)
		return;
	k = (size_t)cy * (size_t)g->w + (size_t)cx;
	if (g->braille)
		g->dots[k] |= dot_bit[y % 4][x % 2];
	else
		g->ch[k] = ascii;
	g->cls[k] = (unsigned char)cls;
}

/* The character of a line of slope dy/dx (y down) on a text terminal,
 * whose cells are twice as tall as wide. */
static char slope_char(double dx, double dy)
{
	double ax = fabs(dx), ay = 2 * fabs(dy);

	if (ax > 2.4 * ay)
		return '-';
	if (ay > 2.4 * ax)
		return '|';
	return (dx > 0) == (dy > 0) ? '\\' : '/';
}

static void line(struct tui_geo *g, double x0, double y0, double x1, double y1, int cls)
{
	double dx = x1 - x0, dy = y1 - y0;
	int n = (int)ceil(fmax(fabs(dx), fabs(dy)));
	char c = slope_char(dx, dy);

	if (n > 100000) /* far off the panel: nothing sensible to draw */
		return;
	for (int k = 0; k <= n; k++) {
		double s = n ? (double)k / n : 0;
		set_dot(g, (int)lround(x0 + s * dx), (int)lround(y0 + s * dy), cls, c);
	}
}

static void lines(struct tui_geo *g, const struct fit *t, const struct vf_layer *l, int tyres)
{
	for (size_t j = 0; j < l->n; j++) {
		const struct vf_item *it = &l->it[j];
		double x0, y0, x1, y1;
		int cls = part_class(it->part);
		if ((cls == GEO_TYRE || cls == GEO_REF) != tyres)
			continue;
		place(t, g->braille, it->a, &x0, &y0);
		place(t, g->braille, it->b, &x1, &y1);
		line(g, x0, y0, x1, y1, cls);
	}
}

/* Text at cell (x, y) if it fits on blank cells or lines (not over
 * another label). */
static int text(struct tui_geo *g, int x, int y, const char *s, int cls)
{
	size_t n = strlen(s);

	if (y < 0 || y >= g->h || x < 0 || x + (int)n > g->w)
		return 0;
	for (size_t i = 0; i < n; i++) {
		int c = g->cls[(size_t)y * (size_t)g->w + (size_t)x + i];
		if (c == GEO_LABEL || c == GEO_SELECTED || c == GEO_WARN || c == GEO_POINT)
			return 0;
	}
	for (size_t i = 0; i < n; i++) {
		size_t k = (size_t)y * (size_t)g->w + (size_t)x + i;
		g->ch[k] = s[i];
		g->dots[k] = 0;
		g->cls[k] = (unsigned char)cls;
	}
	return 1;
}

/* A point's name beside it: right, else left, else above or below; the
 * point's own cell marked. */
static void label(struct tui_geo *g, const struct fit *t, const struct vf_item *it, int cls)
{
	double px, py;
	int cx, cy, n = (int)strlen(it->text);

	place(t, g->braille, it->a, &px, &py);
	cx = (int)lround(px) / t->sx;
	cy = (int)lround(py) / t->sy;
	if (cx >= 0 && cy >= 0 && cx < g->w && cy < g->h) { /* the joint itself */
		size_t k = (size_t)cy * (size_t)g->w + (size_t)cx;
		if (g->cls[k] != GEO_LABEL && g->cls[k] != GEO_SELECTED) {
			g->ch[k] = cls == GEO_SELECTED ? '@' : 'o';
			g->dots[k] = 0;
			g->cls[k] = (unsigned char)(cls == GEO_LABEL ? GEO_POINT : cls);
		}
	}
	if (!text(g, cx + 1, cy, it->text, cls) && !text(g, cx - n, cy, it->text, cls) &&
	    !text(g, cx, cy - 1, it->text, cls))
		text(g, cx, cy + 1, it->text, cls);
}

static void labels(struct tui_geo *g, const struct fit *t, const struct vfig *f, int selected,
                   unsigned warned)
{
	for (size_t i = 0; i < f->nl; i++)
		if (f->l[i].kind == VF_LABELS)
			for (size_t j = 0; j < f->l[i].n; j++) {
				const struct vf_item *it = &f->l[i].it[j];
				int cls = it->pt == selected ? GEO_SELECTED
				          : it->pt >= 0 && (warned & (1u << it->pt)) ? GEO_WARN : GEO_LABEL;
				label(g, t, it, cls);
			}
}

/* The points marked by a warning (the figure's marks layer). */
static unsigned warned_points(const struct vfig *f)
{
	unsigned m = 0;
	for (size_t i = 0; i < f->nl; i++)
		if (f->l[i].look == VL_MARK)
			for (size_t j = 0; j < f->l[i].n; j++)
				if (f->l[i].it[j].pt >= 0)
					m |= 1u << f->l[i].it[j].pt;
	return m;
}

static void draw(struct tui_geo *g, const struct vfig *f, int selected)
{
	struct fit t;

	if (!fit(g, f, &t)) {
		snprintf(g->why, sizeof g->why, "nothing to draw");
		return;
	}
	g->mm = (t.sx / t.scale); /* one cell across */
	for (int pass = 1; pass >= 0; pass--) /* the tyre and the references under the bodies */
		for (size_t i = 0; i < f->nl; i++)
			if (f->l[i].kind == VF_LINES)
				lines(g, &t, &f->l[i], pass);
	labels(g, &t, f, selected, warned_points(f));
}

void tui_geo_draw(struct tui_geo *g, struct session *s, enum view_kind view, int w, int h, int braille,
                  int selected)
{
	struct geom_request q;
	struct vfig f;
	struct tui_capture c;

	clear(g, w, h, braille);
	if (w < 10 || h < 4) {
		snprintf(g->why, sizeof g->why, "(too small to draw)");
		return;
	}
	geom_request_init(&q);
	q.view = view;
	q.untitled = 1;
	tui_capture_begin(s, &c);
	if (plot_geom_build(s, &q, &f) != 0)
		snprintf(g->why, sizeof g->why, "%.*s", (int)strcspn(sb_str(&c.err), "\n"), sb_str(&c.err));
	else
		draw(g, &f, selected);
	tui_capture_end(s, &c);
	vfig_free(&f);
}
