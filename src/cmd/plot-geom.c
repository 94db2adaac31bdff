/* plot-geom.c - the picture of plot geometry, as data (plot-geom.h).
 *
 * Every design drawn (the live one, then those after 'with', each built
 * as data) is set up as an axle (axle.h): the modelled wheel and its
 * mirror image on one rack.  Both wheels are solved at every pose, the
 * roll centre needing the pair; the second is drawn with 'both' and over
 * body roll.  The picture is then made of layers by the makers of
 * `layers[]`, in drawing order, once per frame (a still is one frame):
 * each maker adds its layers to the figure for the pose k of that frame.
 * To draw something new in every view, in every terminal and in the
 * full-screen view, write a maker and give it a row there. */
#include "plot-geom.h"
#include "plot-geom-construct.h"
#include "plot-geom-util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GHOST_LIGHT 0.6     /* the other poses of a sweep: this much towards white */
#define OVERLAY_LIGHT 0.2   /* the designs after 'with' */
#define MARGIN 0.08         /* the references and constructions reach this far beyond the bodies */

void geom_request_init(struct geom_request *q)
{
	memset(q, 0, sizeof *q);
	q->view = VIEW_FRONT;
	q->labels = 1;
}

/* ---- the poses ---- */

/* The wheel travels (modelled, other) and rack of pose value v. */
static void pose_inputs(const struct vbuild *b, const struct axle *a, double v, double tr[2],
                        double *rack)
{
	const struct geom_request *q = b->q;
	double roll[2] = { 0, 0 };

	*rack = q->over == OVER_RACK ? v : q->rack;
	tr[0] = tr[1] = q->over == OVER_TRAVEL ? v : q->travel;
	if (q->over != OVER_ROLL)
		return;
	axle_roll(a, v, roll);
	tr[0] += roll[a->mod];
	tr[1] += roll[1 - a->mod];
}

/* What a pose needs computed besides its chain: the instant centres and
 * the roll centre for the constructions, else nothing. */
static charac_mask wanted(const struct geom_request *q)
{
	return q->constructions ? charac_mask_close(CM(CG_VELOCITY) | CM(CG_PAIR)) : CM(CG_POSE);
}

static void solve_poses(struct vbuild *b, struct vb_subject *u)
{
	struct solve_warm warm[2] = { { 0 }, { 0 } };
	const struct axle *a = &u->ax;
	charac_mask want = wanted(b->q);

	for (size_t k = 0; k < b->npose; k++) {
		struct vb_pose *p = &u->p[k];
		struct charac ch[2];
		struct pose po[2];
		double tr[2], rack, lr[2];
		int m = a->mod;

		p->value = b->q->over ? sweep_at(&b->q->range, k) : 0;
		pose_inputs(b, a, p->value, tr, &rack);
		lr[m] = tr[0];
		lr[1 - m] = tr[1];
		p->status = axle_solve_poses(a, lr[WHEEL_LEFT], lr[WHEEL_RIGHT], rack, want, warm, ch, po);
		p->pose[0] = po[m];
		p->pose[1] = po[1 - m];
		p->ch[0] = ch[m];
		p->ch[1] = ch[1 - m];
	}
}

/* The pose a still draws in full: the sweep's value nearest the pose
 * asked for (travel, rack) or no roll. */
static size_t main_pose(const struct vbuild *b)
{
	const struct geom_request *q = b->q;
	double want = q->over == OVER_TRAVEL ? q->travel : q->over == OVER_RACK ? q->rack : 0;
	size_t best = 0;

	for (size_t k = 1; k < b->npose; k++)
		if (fabs(sweep_at(&q->range, k) - want) < fabs(sweep_at(&q->range, best) - want))
			best = k;
	return best;
}

static const char *over_name(enum geom_over o)
{
	return o == OVER_TRAVEL ? "wheel travel" : o == OVER_RACK ? "rack travel" : "body roll";
}

static const char *over_unit(enum geom_over o) { return o == OVER_ROLL ? "deg" : "mm"; }

/* "travel 20 mm, rack 0 mm" or "roll 2 deg" of subject u's pose k. */
static void pose_text(const struct vbuild *b, size_t k, char *buf, size_t size)
{
	const struct geom_request *q = b->q;
	double v = b->sub[0].p[k].value;

	if (q->over == OVER_ROLL)
		snprintf(buf, size, "roll %g deg, rack %g mm", v, q->rack);
	else
		snprintf(buf, size, "travel %g mm, rack %g mm", q->over == OVER_TRAVEL ? v : q->travel,
		         q->over == OVER_RACK ? v : q->rack);
}

static int setup_subjects(struct vbuild *b)
{
	for (int u = 0; u < b->nsub; u++) {
		struct vb_subject *v = &b->sub[u];
		const char *why = NULL;
		enum solve_status st = axle_setup(&v->ax, &v->sj->d.g, &v->sj->d.veh, &why);
		if (st != SOLVE_OK)
			return session_err(b->s, "%s cannot be solved: %s", v->sj->name,
			                   why ? why : solve_reason(st));
		v->p = xcalloc(b->npose, sizeof *v->p);
		solve_poses(b, v);
		if (v->p[b->main].status != SOLVE_OK) {
			char at[96];
			pose_text(b, b->main, at, sizeof at);
			return session_err(b->s, "%s cannot be solved at %s: %s", v->sj->name, at,
			                   solve_reason(v->p[b->main].status));
		}
	}
	return 0;
}

/* ---- the bodies ---- */

/* A segment's ends: the hard point's name, "tyre" on the tyre's
 * outline, "end" for the rack's, the bar's and an axis's other end. */
static const char *end_name(const struct sketch_seg *g, int pt)
{
	return pt >= 0 ? geom_point_name(pt) : g->part == SK_TYRE ? "tyre" : "end";
}

/* Subject u's bodies at pose k into layer l, each part's colour made
 * lighter by light; the parts' legend entries when key is set. */
static void bodies(struct vbuild *b, struct vf_layer *l, int u, size_t k, double light, int key)
{
	const struct vb_pose *p = &b->sub[u].p[k];
	struct sketch sk;

	for (int w = 0; w < 1 + vb_both(b); w++) {
		sketch_pose(vb_rig(b, u, w), &p->pose[w].c, &sk);
		for (size_t i = 0; i < sk.nseg; i++) {
			const struct sketch_seg *g = &sk.seg[i];
			unsigned rgb = vfig_lighter(vfig_part_rgb((int)g->part), light);
			char ta[24], tb[24];
			vb_tag(ta, sizeof ta, u, w, k, end_name(g, g->pa));
			vb_tag(tb, sizeof tb, u, w, k, end_name(g, g->pb));
			vfig_seg(l, g->a, g->b, rgb, (int)g->part, ta, tb);
			if (key)
				vfig_key(b->f, sketch_part_name(g->part), rgb, VL_BODY);
		}
	}
}

static void add_mechanism(struct vbuild *b, int fr, size_t k)
{
	bodies(b, vfig_layer(b->f, VF_LINES, VL_BODY, 0, fr, NULL), 0, k, 0, 1);
}

/* On a still picture of a sweep, its other poses, light and thin. */
static void add_ghosts(struct vbuild *b, int fr, size_t k)
{
	struct vf_layer *l;
	char title[120];

	if (!b->q->over || fr >= 0)
		return;
	l = vfig_layer(b->f, VF_LINES, VL_GHOST, 0, fr, NULL);
	for (size_t j = 0; j < b->npose; j++)
		if (j != k && b->sub[0].p[j].status == SOLVE_OK)
			bodies(b, l, 0, j, GHOST_LIGHT, 0);
	snprintf(title, sizeof title, "%s %g to %g %s", over_name(b->q->over), b->q->range.from,
	         b->q->range.to, over_unit(b->q->over));
	vfig_key(b->f, title, vfig_lighter(0x000000, GHOST_LIGHT), VL_GHOST);
}

/* The designs after 'with', dashed, at the same pose. */
static void add_overlays(struct vbuild *b, int fr, size_t k)
{
	for (int u = 1; u < b->nsub; u++) {
		char title[200];
		if (b->sub[u].p[k].status != SOLVE_OK) {
			if (fr <= 0)
				vb_note(b, "%s not solved at this pose", b->sub[u].sj->name);
			continue;
		}
		bodies(b, vfig_layer(b->f, VF_LINES, VL_OVERLAY, u, fr, NULL), u, k, OVERLAY_LIGHT, 0);
		snprintf(title, sizeof title, "%s (dashed)", b->sub[u].sj->name);
		vfig_key(b->f, title, 0x444444, VL_OVERLAY);
	}
}

/* ---- the references: the ground and the vehicle centre plane ---- */

/* The ground through both contact patches of pose k, as it is seen from
 * the body (tilted when the body rolls), across the box. */
static void ground(struct vbuild *b, struct vf_layer *l, size_t k)
{
	const struct vb_pose *p = &b->sub[0].p[k];
	vec3 t0 = p->pose[0].c.T, t1 = p->pose[1].c.T, d = v3(0, t1.y - t0.y, t1.z - t0.z), e0, e1;
	unsigned rgb = vfig_part_rgb(VF_PART_GROUND);
	enum view_kind v = b->f->view;
	double s0, s1;
	char tag[24];

	d = fabs(d.y) > 1e-9 ? v3_scale(d, 1.0 / d.y) : v3(0, 1, 0); /* per mm of y */
	s0 = b->lo.y - t0.y;
	s1 = b->hi.y - t0.y;
	vb_tag(tag, sizeof tag, 0, 0, k, "ground");
	if (v == VIEW_FRONT || v == VIEW_3D)
		for (int i = 0; i < (v == VIEW_3D ? 2 : 1); i++) {
			double x = v == VIEW_3D ? (i ? b->hi.x : b->lo.x) : t0.x;
			e0 = v3_axpy(v3(x, t0.y, t0.z), s0, d);
			e1 = v3_axpy(v3(x, t0.y, t0.z), s1, d);
			vfig_seg(l, e0, e1, rgb, VF_PART_GROUND, tag, tag);
		}
	if (v == VIEW_SIDE || v == VIEW_3D)
		for (int i = 0; i < (v == VIEW_3D ? 2 : 1); i++) {
			vec3 o = v == VIEW_3D ? v3_axpy(t0, i ? s1 : s0, d) : t0;
			vfig_seg(l, v3(b->lo.x, o.y, o.z), v3(b->hi.x, o.y, o.z), rgb, VF_PART_GROUND, tag, tag);
		}
}

static void centre_plane(struct vbuild *b, struct vf_layer *l, size_t k)
{
	double c = b->sub[0].sj->d.veh.centre_y, z0 = b->sub[0].p[k].pose[0].c.T.z;
	unsigned rgb = vfig_part_rgb(VF_PART_CENTRE);
	enum view_kind v = b->f->view;
	char tag[24];

	vb_tag(tag, sizeof tag, 0, 0, k, "centre");
	if (v == VIEW_FRONT || v == VIEW_3D)
		vfig_seg(l, v3(b->lo.x, c, z0), v3(b->lo.x, c, b->hi.z), rgb, VF_PART_CENTRE, tag, tag);
	if (v == VIEW_TOP || v == VIEW_3D)
		vfig_seg(l, v3(b->lo.x, c, z0), v3(b->hi.x, c, z0), rgb, VF_PART_CENTRE, tag, tag);
}

static void add_references(struct vbuild *b, int fr, size_t k)
{
	struct vf_layer *l = vfig_layer(b->f, VF_LINES, VL_REFERENCE, 0, fr, NULL);

	if (b->f->view != VIEW_TOP)
		ground(b, l, k);
	if (b->f->view != VIEW_SIDE)
		centre_plane(b, l, k);
	vfig_key(b->f, b->f->view == VIEW_SIDE ? "ground" : b->f->view == VIEW_TOP ? "centre plane"
	         : "ground, centre plane", vfig_part_rgb(VF_PART_GROUND), VL_REFERENCE);
}

/* ---- what is marked and named ---- */

/* The points a plausibility warning names (check), on the live design. */
static void add_warnings(struct vbuild *b, int fr, size_t k)
{
	struct sanity_warning w[SANITY_MAX];
	size_t n = sanity_run(&b->s->d.g, w);
	unsigned mask = 0;
	char title[120] = "named by a warning:";
	struct vf_layer *l;
	struct sketch sk;

	if (!n)
		return;
	for (size_t i = 0; i < n; i++) {
		size_t len = strlen(title);
		mask |= w[i].points;
		snprintf(title + len, sizeof title - len, "%s %s", i ? "," : "", sanity_info((int)w[i].id)->name);
	}
	l = vfig_layer(b->f, VF_POINTS, VL_MARK, 0, fr, title);
	sketch_pose(vb_rig(b, 0, 0), &b->sub[0].p[k].pose[0].c, &sk);
	for (int pt = 0; pt < PT_COUNT; pt++)
		if ((mask & sk.has) & (1u << pt)) {
			char tag[24];
			vb_tag(tag, sizeof tag, 0, 0, k, geom_point_name(pt));
			vfig_point(l, sk.pt[pt], 0xD55E00, VF_PART_NONE, pt, tag);
		}
}

/* Every point's name, on the modelled wheel of the live design. */
static void add_labels(struct vbuild *b, int fr, size_t k)
{
	struct vf_layer *l;
	struct sketch sk;

	if (!b->q->labels)
		return;
	l = vfig_layer(b->f, VF_LABELS, VL_LABEL, 0, fr, NULL);
	sketch_pose(vb_rig(b, 0, 0), &b->sub[0].p[k].pose[0].c, &sk);
	for (int pt = 0; pt < PT_COUNT; pt++)
		if (sk.has & (1u << pt)) {
			char tag[24];
			vb_tag(tag, sizeof tag, 0, 0, k, geom_point_name(pt));
			vfig_label(l, sk.pt[pt], 0x000000, pt, geom_point_name(pt), tag);
		}
}

static void add_constructions(struct vbuild *b, int fr, size_t k)
{
	if (b->q->constructions)
		vb_constructions(b, fr, k);
}

/* The makers, in drawing order (later on top). */
static const struct {
	const char *name;
	void (*add)(struct vbuild *b, int frame, size_t k);
} layers[] = {
	{ "references", add_references },       /* the ground, the vehicle centre plane */
	{ "ghosts", add_ghosts },               /* a sweep's other poses, on a still */
	{ "overlays", add_overlays },           /* the designs after 'with' */
	{ "mechanism", add_mechanism },         /* the live design's bodies and tyre */
	{ "constructions", add_constructions }, /* instant centres, roll centre, anti-dive */
	{ "warnings", add_warnings },           /* points a plausibility warning names */
	{ "labels", add_labels },               /* the points' names */
};

/* ---- the box, the titles, the frames ---- */

/* Around every body of every pose drawn, with a margin. */
static void body_box(struct vbuild *b)
{
	vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
	double m;

	for (int u = 0; u < b->nsub; u++)
		for (size_t k = 0; k < b->npose; k++) {
			struct sketch sk;
			if (b->sub[u].p[k].status != SOLVE_OK)
				continue;
			for (int w = 0; w < 1 + vb_both(b); w++) {
				sketch_pose(vb_rig(b, u, w), &b->sub[u].p[k].pose[w].c, &sk);
				for (size_t i = 0; i < sk.nseg; i++) {
					lo = v3(fmin(lo.x, fmin(sk.seg[i].a.x, sk.seg[i].b.x)),
					        fmin(lo.y, fmin(sk.seg[i].a.y, sk.seg[i].b.y)),
					        fmin(lo.z, fmin(sk.seg[i].a.z, sk.seg[i].b.z)));
					hi = v3(fmax(hi.x, fmax(sk.seg[i].a.x, sk.seg[i].b.x)),
					        fmax(hi.y, fmax(sk.seg[i].a.y, sk.seg[i].b.y)),
					        fmax(hi.z, fmax(sk.seg[i].a.z, sk.seg[i].b.z)));
				}
			}
		}
	m = MARGIN * fmax(hi.x - lo.x, fmax(hi.y - lo.y, hi.z - lo.z));
	b->lo = v3_sub(lo, v3(m, m, m));
	b->hi = v3_add(hi, v3(m, m, m));
}

static void titles(struct vbuild *b)
{
	const struct geom_request *q = b->q;
	struct vfig *f = b->f;
	size_t n = 0, failed = 0, first = 0;
	char at[96];

	n += (size_t)snprintf(f->title, sizeof f->title, "%s of %s", view_title(q->view), b->sub[0].sj->name);
	for (int u = 1; u < b->nsub && n < sizeof f->title; u++)
		n += (size_t)snprintf(f->title + n, sizeof f->title - n, " vs %s", b->sub[u].sj->name);
	pose_text(b, b->main, at, sizeof at);
	if (q->over && n < sizeof f->title)
		snprintf(f->title + n, sizeof f->title - n, " over %s %g to %g %s", over_name(q->over),
		         q->range.from, q->range.to, over_unit(q->over));
	else if (n < sizeof f->title)
		snprintf(f->title + n, sizeof f->title - n, " at %s", at);
	for (size_t k = b->npose; k-- > 0;)
		if (b->sub[0].p[k].status != SOLVE_OK) {
			failed++;
			first = k;
		}
	if (failed)
		vb_note(b, "%zu of %zu poses not solved, the first at %g %s: %s", failed, b->npose,
		        b->sub[0].p[first].value, over_unit(q->over), solve_reason(b->sub[0].p[first].status));
	snprintf(f->subtitle, sizeof f->subtitle, "hard-point frame, mm; tyre drawn %.0f mm wide%s%s",
	         sketch_tyre_width(&b->s->d.g), *b->note ? "; " : "", b->note);
	if (q->title)
		snprintf(f->title, sizeof f->title, "%s", q->title);
}

static void draw_frames(struct vbuild *b)
{
	int anim = b->q->animate && b->q->over;
	int frame = 0;

	for (size_t k = 0; k < (anim ? b->npose : 1); k++) {
		size_t pose = anim ? k : b->main;
		if (b->sub[0].p[pose].status != SOLVE_OK)
			continue;
		for (size_t i = 0; i < sizeof layers / sizeof layers[0]; i++)
			layers[i].add(b, anim ? frame : -1, pose);
		frame++;
	}
	b->f->nframes = anim ? frame : 1;
}

int plot_geom_build(struct session *s, const struct geom_request *q, struct vfig *f)
{
	struct subject *sj = xcalloc((size_t)q->nwith + 1, sizeof *sj);
	struct vbuild b = { .s = s, .q = q, .f = f, .nsub = q->nwith + 1 };
	int rc;

	vfig_init(f);
	f->view = q->view;
	f->frame = s->d.g.frame;
	view_proj(q->view, &s->d.g.frame, &f->proj);
	f->azimuth = s->d.view.azimuth;
	f->elevation = s->d.view.elevation;
	f->frame_ms = s->d.view.frame_ms;
	b.npose = q->over ? sweep_count(&q->range) : 1;
	b.main = q->over ? main_pose(&b) : 0;
	b.sub = xcalloc((size_t)b.nsub, sizeof *b.sub);
	if (q->untitled) { /* naming the design builds every preset to compare: not per frame */
		sj[0].d = s->d;
		snprintf(sj[0].name, sizeof sj[0].name, "design");
		b.nsub = 1;
		rc = 0;
	} else {
		rc = plot_load_subjects(s, q->with, q->nwith, sj);
	}
	for (int u = 0; u < b.nsub; u++)
		b.sub[u].sj = &sj[u];
	if (rc == 0)
		rc = setup_subjects(&b);
	if (rc == 0) {
		body_box(&b);
		draw_frames(&b);
		titles(&b);
	}
	for (int u = 0; u < b.nsub; u++)
		free(b.sub[u].p);
	free(b.sub);
	free(sj);
	return rc;
}
