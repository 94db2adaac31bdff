/* plot-view.c - the gnuplot script of a picture of the mechanism
 * (plot-view.h).
 *
 * A datum is the hard-point frame's coordinates (u v for a 2-D view,
 * x y z for the 3-D one, each the shortest decimal that reads back as
 * exactly what the solver computed; a segment's row has both its ends), then its colour as 0xRRGGBB,
 * its tags, and a label's text.  A
 * layer is an index of its own, so each has its look: width, dash, point
 * style (looks[]).  The legend is keyentry lines, one per part and look.
 * Equal scales: `set size ratio -1` (2-D) or `set view equal xyz` (3-D),
 * over ranges that hold every frame's data, so an animation stands still
 * around the moving mechanism. */
#include "plot-view.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot-figure.h"

#define PAD 0.04     /* the ranges reach this much of their span beyond the data */

static const struct {
	const char *name;    /* in the datablock's comment */
	double width;
	const char *dash;
	int pt;              /* point type (0 none) */
	double ps;
} looks[VL_NLOOKS] = {
	[VL_BODY] = { "bodies", 2.0, "1", 0, 0 },
	[VL_GHOST] = { "other poses", 0.8, "1", 0, 0 },
	[VL_OVERLAY] = { "overlay", 1.5, "(6,4)", 0, 0 },
	[VL_REFERENCE] = { "references", 1.0, "(2,3)", 0, 0 },
	[VL_CONSTRUCT] = { "constructions", 1.2, "(8,3,2,3)", 0, 0 },
	[VL_MARK] = { "warnings", 2.0, "1", 6, 2.6 },
	[VL_POINT] = { "construction points", 1.5, "1", 7, 1.0 },
	[VL_LABEL] = { "labels", 1.0, "1", 7, 0.4 },
	[VL_NOTE] = { "notes", 1.0, "1", 0, 0 },
};

void view_gnuplot_angles(vec3 e, double *rot_x, double *rot_z)
{
	double el = asin(fmax(-1.0, fmin(1.0, e.z))) * 180 / M_PI, az;

	*rot_x = 90 - el;
	az = atan2(e.x, -e.y) * 180 / M_PI; /* at rot_z 0 gnuplot looks from -y */
	*rot_z = az < 0 ? az + 360 : az;
}

static int is3d(const struct vfig *f) { return f->view == VIEW_3D; }

/* The 3-D view draws y reversed when the frame is left-handed, so the car
 * is not seen mirrored. */
static int mirror_y(const struct vfig *f) { return is3d(f) && !view_right_handed(&f->frame); }

static int in_frame(const struct vf_layer *l, int frame)
{
	return l->frame < 0 || l->frame == frame;
}

/* ---- ranges ---- */

struct ranges { double lo[3], hi[3]; };

static void coords(const struct vfig *f, vec3 x, double c[3])
{
	if (is3d(f)) {
		c[0] = x.x;
		c[1] = x.y;
		c[2] = x.z;
	} else {
		view_project(&f->proj, x, &c[0], &c[1]);
		c[2] = 0;
	}
}

static void ranges(const struct vfig *f, struct ranges *r)
{
	for (int i = 0; i < 3; i++) {
		r->lo[i] = INFINITY;
		r->hi[i] = -INFINITY;
	}
	for (size_t i = 0; i < f->nl; i++)
		for (size_t j = 0; j < f->l[i].n; j++)
			for (int e = 0; e < 2; e++) {
				double c[3];
				coords(f, e ? f->l[i].it[j].b : f->l[i].it[j].a, c);
				for (int k = 0; k < 3; k++) {
					r->lo[k] = fmin(r->lo[k], c[k]);
					r->hi[k] = fmax(r->hi[k], c[k]);
				}
			}
	for (int k = 0; k < 3; k++) {
		double span = r->hi[k] - r->lo[k], pad = span > 1e-6 ? PAD * span : 10;
		if (!isfinite(span)) {
			r->lo[k] = -100;
			r->hi[k] = 100;
			continue;
		}
		r->lo[k] -= pad;
		r->hi[k] += pad;
	}
}

static void range_line(struct strbuf *b, char axis, double lo, double hi, int reverse)
{
	sb_printf(b, "set %crange [%.10g:%.10g]\n", axis, reverse ? hi : lo, reverse ? lo : hi);
}

/* ---- the looks ---- */

static const char *const axis_names = "xyz";

static void look_lines(const struct vfig *f, const struct plot_term *t, struct strbuf *b)
{
	struct ranges r;
	int dumb = t->kind == PLOT_DUMB;

	ranges(f, &r);
	sb_add(b, "set title ");
	figure_quote_wrapped(b, f->title, dumb ? 70 : 80);
	if (!dumb && *f->subtitle) {
		sb_add(b, " . \"\\n\" . ");
		figure_quote_wrapped(b, f->subtitle, 100);
	}
	sb_add(b, "\nset key outside below center horizontal samplen 3 spacing 1.1\n");
	if (!dumb)
		sb_add(b, "set title font ',12'\nset grid linecolor rgb '#e4e4e4' linewidth 0.5\n"
		          "set tics out nomirror\n");
	if (is3d(f)) {
		double rx, rz;
		vec3 e = view_eye(&f->frame, f->azimuth, f->elevation);
		if (mirror_y(f))
			e.y = -e.y;
		view_gnuplot_angles(e, &rx, &rz);
		sb_printf(b, "set view %.6g, %.6g\nset view equal xyz\nset xyplane relative 0\n", rx, rz);
		sb_add(b, "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\nset zlabel 'z [mm]'\n");
		range_line(b, 'x', r.lo[0], r.hi[0], 0);
		range_line(b, 'y', r.lo[1], r.hi[1], mirror_y(f));
		range_line(b, 'z', r.lo[2], r.hi[2], 0);
		return;
	}
	sb_printf(b, "set size ratio -1\nset xlabel '%c [mm], hard-point frame'\nset ylabel '%c [mm]'\n",
	          axis_names[f->proj.u], axis_names[f->proj.v]);
	range_line(b, 'x', r.lo[0], r.hi[0], f->proj.flip_u);
	range_line(b, 'y', r.lo[1], r.hi[1], f->proj.flip_v);
}

/* ---- the data ---- */

static void coordinates(const struct vfig *f, struct strbuf *b, vec3 x)
{
	double c[3];

	coords(f, x, c);
	for (int i = 0; i < (is3d(f) ? 3 : 2); i++) {
		sb_num(b, c[i]);
		sb_add(b, " ");
	}
}

/* A label's text as a double-quoted datum: ours, but kept clean anyway. */
static void text_datum(struct strbuf *b, const char *text)
{
	sb_add(b, " \"");
	for (const char *p = text; *p; p++)
		sb_printf(b, "%c", *p == '"' || (unsigned char)*p < 0x20 ? '\'' : *p);
	sb_add(b, "\"");
}

/* A row per item: a segment is both its ends (drawn as a vector without
 * a head, so no blank line between segments makes splot draw a mesh),
 * then the colour and the tags; a point or a label its place, colour,
 * tag and text. */
static void layer_data(const struct vfig *f, const struct vf_layer *l, struct strbuf *b)
{
	for (size_t j = 0; j < l->n; j++) {
		const struct vf_item *it = &l->it[j];
		coordinates(f, b, it->a);
		if (l->kind == VF_LINES) {
			coordinates(f, b, it->b);
			sb_printf(b, "%u %s %s\n", it->rgb, it->tag[0], it->tag[1]);
			continue;
		}
		sb_printf(b, "%u %s", it->rgb, it->tag[0]);
		if (l->kind == VF_LABELS)
			text_datum(b, it->text);
		sb_add(b, "\n");
	}
}

/* The frame's datablock $HP: an index per layer with items. */
static size_t data_block(const struct vfig *f, int frame, struct strbuf *b)
{
	size_t k = 0;

	sb_add(b, "$HP << EOD\n");
	for (size_t i = 0; i < f->nl; i++) {
		const struct vf_layer *l = &f->l[i];
		if (!l->n || !in_frame(l, frame))
			continue;
		sb_add(b, k++ ? "\n\n" : "");
		sb_printf(b, "# layer %zu: subject %d, %s\n", i, l->subject, looks[l->look].name);
		layer_data(f, l, b);
	}
	sb_add(b, "EOD\n");
	return k;
}

/* The columns of a layer's rows: u v [u2 v2] rgb (2-D), x y z [x2 y2 z2]
 * rgb (3-D); vectors take the second end less the first. */
static void columns(const struct vfig *f, const struct vf_layer *l, struct strbuf *b)
{
	int n = is3d(f) ? 3 : 2;

	if (l->kind != VF_LINES)
		sb_printf(b, "%s:%d", n == 3 ? "1:2:3" : "1:2", l->kind == VF_LABELS ? n + 3 : n + 1);
	else if (n == 3)
		sb_add(b, "1:2:3:($4-$1):($5-$2):($6-$3):7");
	else
		sb_add(b, "1:2:($3-$1):($4-$2):5");
}

static void layer_style(const struct vfig *f, const struct vf_layer *l, size_t k, int dumb,
                        struct strbuf *b)
{
	sb_printf(b, "$HP index %zu using ", k);
	columns(f, l, b);
	if (*l->title) {
		sb_add(b, " title ");
		plot_quote(b, l->title);
	} else {
		sb_add(b, " notitle");
	}
	switch (l->kind) {
	case VF_LINES:
		sb_printf(b, " with vectors nohead lc rgb variable lw %.1f dt %s", looks[l->look].width,
		          looks[l->look].dash);
		break;
	case VF_POINTS:
		sb_printf(b, " with points lc rgb variable pt %d ps %.1f lw %.1f", looks[l->look].pt,
		          looks[l->look].ps, looks[l->look].width);
		break;
	default: /* text has no colour on dumb, and a point there is a letter */
		sb_printf(b, " with labels left offset character 0.5,0.5 font ',9' tc rgb '#%06x'",
		          l->it[0].rgb);
		if (!dumb && looks[l->look].pt)
			sb_printf(b, " point pt %d ps %.1f lc rgb '#%06x'", looks[l->look].pt,
			          looks[l->look].ps, l->it[0].rgb);
	}
}

static void key_entries(const struct vfig *f, struct strbuf *b)
{
	for (size_t i = 0; i < f->nkey; i++) {
		const struct vf_key *k = &f->key[i];
		sb_printf(b, ", \\\n     keyentry with lines lc rgb '#%06x' lw %.1f dt %s title ", k->rgb,
		          looks[k->look].width, looks[k->look].dash);
		plot_quote(b, k->title);
	}
}

static void plot_frame(const struct vfig *f, int frame, int dumb, struct strbuf *b)
{
	size_t n = data_block(f, frame, b), k = 0;

	sb_add(b, is3d(f) ? "splot " : "plot ");
	for (size_t i = 0; i < f->nl; i++) {
		const struct vf_layer *l = &f->l[i];
		if (!l->n || !in_frame(l, frame))
			continue;
		sb_add(b, k ? ", \\\n     " : "");
		layer_style(f, l, k++, dumb, b);
	}
	if (n == 0) /* nothing to draw: an empty frame keeps the animation's count */
		sb_add(b, "NaN notitle");
	if (!dumb) /* the parts' colours: dumb has none */
		key_entries(f, b);
	sb_add(b, "\n");
}

int view_script(const struct vfig *f, const struct plot_term *t, struct strbuf *b, const char **why)
{
	int frames = t->kind == PLOT_GIF && t->animate ? f->nframes : 1;

	sb_add(b, "reset\nset encoding utf8\n");
	if (figure_terminal(t, f->frame_ms, b, why) < 0)
		return -1;
	look_lines(f, t, b);
	for (int k = 0; k < frames; k++)
		plot_frame(f, f->nframes > 1 ? k : -1, t->kind == PLOT_DUMB, b);
	sb_add(b, "set output\nundefine $HP\n");
	return 0;
}
