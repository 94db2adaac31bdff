/* plot-geom-construct.c - the constructions of plot geometry's front and
 * side views (plot-geom-int.h), from the solver's velocity state
 * (velocity.h), as `solve` reports them.
 *
 * Front view: from each wheel's contact patch the line to its front-view
 * instant centre (the roll-centre line, perpendicular to the patch's
 * front-view velocity), and the roll centre where the two lines meet.
 * Side view: the side-view instant centre and the anti-dive line, from
 * the contact patch (brakes outboard) or the wheel centre (inboard)
 * through it, and the anti-lift line from the wheel centre when the axle
 * is driven.  A line reaches to the edge of the picture; a centre outside
 * it is given in the subtitle. */
#include "plot-geom-construct.h"

#include <math.h>
#include <stdio.h>

#define REACH 20.0   /* a line towards a far centre is cut at this many pictures' size */

struct cons {
	struct vbuild *b;
	size_t k;
	int note;        /* the pose of a still, or the first frame's: say what is off the picture */
	struct vf_layer *lines, *points, *labels, *notes;
};

static double box_size(const struct vbuild *b)
{
	return v3_dist(b->lo, b->hi);
}

/* Text at x: a centre's name (labels) or a line's figure (notes). */
static void label(struct cons *c, struct vf_layer *l, vec3 x, const char *text, const char *name)
{
	char tag[24];

	vb_tag(tag, sizeof tag, 0, 0, c->k, name);
	vfig_label(l, x, vfig_part_rgb(VF_PART_CONSTRUCT), -1, text, tag);
}

static void point(struct cons *c, vec3 x, const char *text, const char *name)
{
	char tag[24];

	vb_tag(tag, sizeof tag, 0, 0, c->k, name);
	vfig_point(c->points, x, vfig_part_rgb(VF_PART_CONSTRUCT), VF_PART_CONSTRUCT, -1, tag);
	label(c, c->labels, x, text, name);
}

/* The line from `from` to `to`, cut to the picture.  Returns 1 with *end
 * the place for its label (most of the way along what is drawn), when
 * some of it is in the picture. */
static int ray(struct cons *c, int w, vec3 from, vec3 to, const char *name, vec3 *end)
{
	vec3 a, e;
	char ta[24], tb[24];

	if (!vb_clip(from, to, c->b->lo, c->b->hi, &a, &e))
		return 0;
	vb_tag(ta, sizeof ta, 0, w, c->k, name);
	vb_tag(tb, sizeof tb, 0, w, c->k, name);
	vfig_seg(c->lines, a, e, vfig_part_rgb(VF_PART_CONSTRUCT), VF_PART_CONSTRUCT, ta, tb);
	*end = v3_add(a, v3_scale(v3_sub(e, a), 0.7)); /* where its label goes: inside the picture */
	return 1;
}

/* The far end of a line from (u0, v0) towards view point p, in the
 * plane given by its third coordinate: u, v are y, z (front) or x, z
 * (side); at infinity along p's direction, signed by sgn_u. */
static vec3 towards(const struct cons *c, struct vpt p, vec3 o, int front, double sgn_u, int *finite)
{
	double u0 = front ? o.y : o.x, u, v, len = REACH * box_size(c->b);
	double d = vpt_place(p, u0, o.z, &u, &v);

	*finite = isfinite(d);
	if (!*finite) {
		double n = hypot(p.u, p.v), du = p.u / n, dv = p.v / n;
		if (du * sgn_u < 0 || (du == 0 && dv < 0)) {
			du = -du;
			dv = -dv;
		}
		u = u0 + len * du;
		v = o.z + len * dv;
	}
	return front ? v3(o.x, u, v) : v3(u, o.y, v);
}

static void front(struct cons *c, const struct vb_pose *p)
{
	const struct design *d = &c->b->sub[0].sj->d;
	struct vpt rc;
	vec3 end;

	for (int w = 0; w < 2; w++) {
		struct vstate vs;
		vec3 t = p->pose[w].c.T, f;
		int finite;
		if (!vel_state(&p->pose[w].c, &vs))
			continue;
		f = towards(c, vel_fvic(&vs), t, 1, d->veh.centre_y - t.y, &finite);
		if (ray(c, w, t, f, "fvic-line", &end) && finite && vb_inside(f, c->b->lo, c->b->hi))
			point(c, f, "FVIC", w ? "fvic1" : "fvic");
		else if (w == 0 && c->note && finite)
			vb_note(c->b, "FVIC at y %.1f, z %.1f", f.y, f.z);
		else if (w == 0 && c->note)
			vb_note(c->b, "FVIC at infinity");
	}
	rc = vline_meet(p->ch[0].rc, p->ch[1].rc);
	if (rc.w != 0) {
		vec3 x = v3(p->pose[0].c.T.x, rc.u / rc.w, rc.v / rc.w);
		if (vb_inside(x, c->b->lo, c->b->hi))
			point(c, x, "RC", "rc");
	} else if (isfinite(p->ch[0].v[CH_RC_HEIGHT]) && isfinite(p->ch[0].v[CH_RC_LATERAL])) {
		/* the lines coincide (a trailing arm's, along the ground): where
		 * the characteristics put it, above the ground at the centre */
		vec3 t = p->pose[0].c.T;
		vec3 x = v3(t.x, d->veh.centre_y + view_left_y(&d->g.frame) * p->ch[0].v[CH_RC_LATERAL],
		            t.z + p->ch[0].v[CH_RC_HEIGHT]);
		if (vb_inside(x, c->b->lo, c->b->hi))
			point(c, x, "RC", "rc");
	}
}

static void side(struct cons *c, const struct vb_pose *p)
{
	const struct design *d = &c->b->sub[0].sj->d;
	const struct chain *ch = &p->pose[0].c;
	struct vstate vs;
	vec3 s, end, from = d->veh.brakes_inboard ? ch->P : ch->T;
	int finite;
	char text[80];

	if (!vel_state(ch, &vs))
		return;
	s = towards(c, vel_svic(&vs), ch->T, 0, -d->g.frame.fwd, &finite);
	if (finite && vb_inside(s, c->b->lo, c->b->hi))
		point(c, s, "SVIC", "svic");
	else if (c->note && finite)
		vb_note(c->b, "SVIC at x %.1f, z %.1f", s.x, s.z);
	else if (c->note)
		vb_note(c->b, "SVIC at infinity");
	if (!finite) /* through the patch (or centre) along the centre's direction */
		s = v3_add(from, v3_sub(s, ch->T));
	snprintf(text, sizeof text, "anti-dive %.1f %%", p->ch[0].v[CH_ANTI_DIVE]);
	if (d->veh.brakes_inboard && d->veh.front_driven)
		snprintf(text, sizeof text, "anti-dive %.1f %%, anti-lift %.1f %%",
		         p->ch[0].v[CH_ANTI_DIVE], p->ch[0].v[CH_ANTI_LIFT]);
	if (ray(c, 0, from, v3_add(from, v3_scale(v3_sub(s, from), REACH * box_size(c->b) /
	                                         fmax(v3_dist(s, from), 1e-9))), "anti-dive", &end))
		label(c, c->notes, end, text, "anti-dive");
	if (!d->veh.front_driven || d->veh.brakes_inboard)
		return;
	if (!finite)
		s = v3_add(ch->P, v3_sub(s, from));
	snprintf(text, sizeof text, "anti-lift %.1f %%", p->ch[0].v[CH_ANTI_LIFT]);
	if (ray(c, 0, ch->P, v3_add(ch->P, v3_scale(v3_sub(s, ch->P), REACH * box_size(c->b) /
	                                          fmax(v3_dist(s, ch->P), 1e-9))), "anti-lift", &end))
		label(c, c->notes, end, text, "anti-lift");
}

void vb_constructions(struct vbuild *b, int fr, size_t k)
{
	struct cons c = { b, k, fr <= 0, NULL, NULL, NULL, NULL };
	const struct vb_pose *p = &b->sub[0].p[k];
	enum view_kind v = b->f->view;

	if (v != VIEW_FRONT && v != VIEW_SIDE)
		return;
	c.lines = vfig_layer(b->f, VF_LINES, VL_CONSTRUCT, 0, fr, NULL);
	c.points = vfig_layer(b->f, VF_POINTS, VL_POINT, 0, fr, NULL);
	c.labels = vfig_layer(b->f, VF_LABELS, VL_LABEL, 0, fr, NULL);
	c.notes = vfig_layer(b->f, VF_LABELS, VL_NOTE, 0, fr, NULL);
	vfig_key(b->f, v == VIEW_FRONT ? "lines to the instant centres, roll centre"
	                               : "side-view instant centre, anti-dive line",
	         vfig_part_rgb(VF_PART_CONSTRUCT), VL_CONSTRUCT);
	if (v == VIEW_FRONT)
		front(&c, p);
	else
		side(&c, p);
}
