/* test-view.c - plot geometry draws the solver's poses.
 *
 * For each design (the 405, the SUV, a wishbone with F, G, an anti-roll
 * bar and a spring on both carriers, a five-link with A2 and C2, the
 * semi-trailing and the trailing arm), each view and a set of
 * requests (design, a pose, sweeps over travel, rack and roll, both
 * wheels), the gnuplot script is made as `plot geometry` makes it and its
 * datablock read back.  Every datum tagged with a hard point is compared
 * (1e-9 mm) with the view's coordinates of that point solved here on its
 * own: solve_pose at the pose, cold, on the design or on its mirror image
 * in the centre plane (geom_mirror), with the roll's wheel travels from
 * eq. 3-27 worked here.  The points the chain does not give are checked
 * by what defines them: an accessory point on the lower arm or the
 * upright keeps its distances to three points of that body, the lever's
 * end keeps its distance from the bar's axis, its y and the drop link's
 * length.  Tyre data lie on the sidewall circles (distance R from the
 * spin axis at +-width/2 from P, in the 3-D view).  Each 2-D view's data
 * are the 3-D view's, projected; the ranges hold every datum; the scales
 * are equal (size ratio -1, view equal xyz); the way each axis runs
 * shows the car unmirrored (screen right x screen up points to the
 * viewer: ahead, the car's left, above).  With 'both', at rack 0 the
 * second wheel is the first mirrored, and at rack r the mirror of the
 * first at -r. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "cmd-plot-geom.h"
#include "plot-geom.h"
#include "plot-view.h"
#include "preset-load.h"
#include "session.h"
#include "strbuf.h"
#include "tap.h"

#define TOL 1e-9

struct datum {
	double c[2][3];   /* the ends (a segment) or the point, in the view's coordinates */
	int seg;
	char tag[2][32];
	int layer;
	char look[32];    /* the layer's look, from its comment */
};

struct data { struct datum *d; size_t n, cap; };

static void quiet(void *ctx, const char *text) { (void)ctx; (void)text; }

static int run(struct session *s, const char *line)
{
	return cmd_run_line(s, line);
}

/* ---- reading the script ---- */

static void add(struct data *v, const struct datum *d)
{
	if (v->n == v->cap) {
		v->cap = v->cap ? 2 * v->cap : 256;
		v->d = realloc(v->d, v->cap * sizeof *v->d);
	}
	v->d[v->n++] = *d;
}

/* The rows of the first datablock: dims coordinates a point, 2 dims a
 * segment, then the colour and the tags. */
static int read_rows(const char *script, int dims, struct data *v)
{
	const char *p = strstr(script, "$HP << EOD\n");
	int layer = -1;
	char look[32] = "";

	if (!p)
		return -1;
	p += strlen("$HP << EOD\n");
	while (*p && strncmp(p, "EOD\n", 4) != 0) {
		size_t len = strcspn(p, "\n");
		char line[512], *q = line, *end;
		double num[8];
		int k = 0;
		struct datum d = { .layer = layer };
		snprintf(line, sizeof line, "%.*s", (int)len, p);
		p += len + (p[len] == '\n');
		if (line[0] == '#') {
			int at = 0;
			sscanf(line, "# layer %d: subject %*d, %n", &layer, &at);
			snprintf(look, sizeof look, "%s", at ? line + at : "");
			continue;
		}
		if (!line[0])
			continue;
		while (k < 8 && (num[k] = strtod(q, &end), end != q) && (*end == ' ' || !*end)) {
			q = end;
			k++;
		}
		d.layer = layer;
		snprintf(d.look, sizeof d.look, "%s", look);
		d.seg = k == 2 * dims + 1;
		if (!(k == dims + 1 || d.seg))
			return -1;
		for (int e = 0; e <= d.seg; e++)
			for (int i = 0; i < dims; i++)
				d.c[e][i] = num[e * dims + i];
		if (sscanf(q, " %31s %31s", d.tag[0], d.tag[1]) < 1)
			return -1;
		if (!d.seg)
			snprintf(d.tag[1], sizeof d.tag[1], "%s", d.tag[0]);
		add(v, &d);
	}
	return 0;
}

/* The script of `plot geometry WORDS` on the session's design, for a PNG. */
static int script_of(struct session *s, const char *words, struct strbuf *b)
{
	char line[400], *argv[CMD_MAX_ARGS];
	int argc = 0;
	struct geom_request q;
	struct vfig f;
	struct plot_term t = { .kind = PLOT_PNG, .file = "view.png" };
	const char *why;
	int rc;

	snprintf(line, sizeof line, "plot geometry %s", words);
	for (char *w = strtok(line, " "); w && argc < CMD_MAX_ARGS; w = strtok(NULL, " "))
		argv[argc++] = w;
	if (plot_geom_parse(s, argc, argv, &q) < 0)
		return -1;
	rc = plot_geom_build(s, &q, &f);
	if (rc == 0)
		rc = view_script(&f, &t, b, &why);
	vfig_free(&f);
	return rc;
}

/* ---- the poses, worked here ---- */

struct wheelrig { struct rig r; struct geom g; };

/* The modelled wheel (w 0) or its mirror image (w 1). */
static int wheel_rig(const struct design *d, int w, struct wheelrig *out)
{
	const char *why;
	if (w)
		geom_mirror(&d->g, d->veh.centre_y, &out->g);
	else
		out->g = d->g;
	return solve_setup(&out->r, &out->g, &d->veh, &why) == SOLVE_OK ? 0 : -1;
}

/* The wheel travels of a body roll (eq. 3-27): the patches' distance W
 * at design, each wheel dz = W/2 sin phi, the right one up for + roll. */
static void roll_travels(const struct design *d, double phi, double tr[2])
{
	struct wheelrig a, b;
	struct pose pa, pb;
	double w, dz;
	int right = d->g.frame.side == SIDE_RIGHT;

	wheel_rig(d, 0, &a);
	wheel_rig(d, 1, &b);
	solve_pose(&a.r, 0, 0, NULL, &pa);
	solve_pose(&b.r, 0, 0, NULL, &pb);
	w = v3_dist(pa.c.T, pb.c.T);
	dz = 0.5 * w * sin(phi * M_PI / 180);
	tr[0] = right ? dz : -dz;
	tr[1] = -tr[0];
}

/* A pose request: the values of its sweep, as `over` gives them. */
struct req {
	const char *words;
	int over;               /* 0, 't', 'r', 'o' (roll) */
	double from, step, travel, rack;
};

static void pose_inputs(const struct design *d, const struct req *q, size_t k, double tr[2], double *rack)
{
	double v = q->from + (double)k * q->step;

	tr[0] = tr[1] = q->over == 't' ? v : q->travel;
	*rack = q->over == 'r' ? v : q->rack;
	if (q->over == 'o') {
		roll_travels(d, v, tr);
		tr[0] += q->travel;
		tr[1] += q->travel;
	}
}

/* ---- checking a datum ---- */

struct ctx {
	const struct design *d;
	const struct req *q;
	enum view_kind view;
	struct view_proj proj;
	int dims;
	size_t checked, bad, unknown;
	char first_bad[200];
};

static void coords(const struct ctx *c, vec3 x, double out[3])
{
	if (c->dims == 3) {
		out[0] = x.x;
		out[1] = x.y;
		out[2] = x.z;
	} else {
		out[0] = v3_get(x, c->proj.u);
		out[1] = v3_get(x, c->proj.v);
	}
}

static void fail(struct ctx *c, const char *tag, const char *why)
{
	if (c->bad++ == 0)
		snprintf(c->first_bad, sizeof c->first_bad, "%s: %s", tag, why);
}

static int same(const struct ctx *c, const double *got, vec3 want)
{
	double w[3];
	coords(c, want, w);
	for (int i = 0; i < c->dims; i++)
		if (!(fabs(got[i] - w[i]) <= TOL))
			return 0;
	return 1;
}

/* Where a body's point is, by its distances to three points of the body,
 * at design and at the pose. */
static int keeps(const struct design *d, const struct geom *g, vec3 x, int pt, const int body[3],
                 const vec3 moved[3])
{
	(void)d;
	for (int i = 0; i < 3; i++)
		if (fabs(v3_dist(x, moved[i]) - v3_dist(g->pt[pt], g->pt[body[i]])) > 1e-7)
			return 0;
	return 1;
}

/* The accessories' points: the constraints that place them (only in 3-D,
 * where all of a point is drawn). */
static int accessory_ok(const struct ctx *c, const struct geom *g, const struct chain *ch, int pt,
                        const double *got)
{
	vec3 x = v3(got[0], got[1], got[2]);
	const int arm[3] = { PT_D, PT_E, PT_A }, up[3] = { PT_A, PT_B, PT_C };
	const vec3 arm_x[3] = { g->pt[PT_D], g->pt[PT_E], ch->A }, up_x[3] = { ch->A, ch->B, ch->C };
	enum geom_carrier on = pt == PT_S ? g->spring_carrier : g->arb_carrier;

	if (c->dims != 3)
		return 1;
	if (pt == PT_L0) { /* on the lever: its y, its distance from the bar's axis; the link's length */
		vec3 k = g->pt[PT_K], l0 = g->pt[PT_L0];
		return fabs(x.y - l0.y) < 1e-9 &&
		       fabs(hypot(x.x - k.x, x.z - k.z) - hypot(l0.x - k.x, l0.z - k.z)) < 1e-7;
	}
	return on == CARRIER_ARM ? keeps(c->d, g, x, pt, arm, arm_x) : keeps(c->d, g, x, pt, up, up_x);
}

/* The link L-L0 keeps its length (a segment of the bar's part). */
static void check_link(struct ctx *c, const struct datum *dt, const struct geom *g)
{
	if (c->dims != 3 || !dt->seg)
		return;
	if (strstr(dt->tag[0], ":L") && strstr(dt->tag[1], ":L0") && strlen(strchr(dt->tag[0], ':')) == 2 &&
	    fabs(v3_dist(v3(dt->c[0][0], dt->c[0][1], dt->c[0][2]), v3(dt->c[1][0], dt->c[1][1], dt->c[1][2])) -
	         v3_dist(g->pt[PT_L], g->pt[PT_L0])) > 1e-7)
		fail(c, dt->tag[0], "the drop link changed its length");
}

/* A tyre datum lies on a sidewall circle or the wheel plane's diameter. */
static int tyre_ok(const struct ctx *c, const struct geom *g, const struct chain *ch, const double *got)
{
	vec3 q;
	double along, radial, h = 0.5 * sketch_tyre_width(g);

	if (c->dims != 3)
		return 1;
	q = v3_sub(v3(got[0], got[1], got[2]), ch->P);
	along = v3_dot(q, ch->spin);
	radial = v3_norm(v3_sub(q, v3_scale(ch->spin, along)));
	return fabs(radial - g->radius) < 1e-7 && (fabs(fabs(along) - h) < 1e-7 || fabs(along) < 1e-7);
}

static void check_end(struct ctx *c, const char *tag, const double *got)
{
	int u, w, pt;
	size_t k;
	char name[16];
	struct wheelrig wr;
	struct pose p;
	double tr[2], rack;
	vec3 want;

	if (sscanf(tag, "s%dw%dp%zu:%15s", &u, &w, &k, name) != 4 || u != 0) {
		c->unknown += u != 0 ? 0 : 1;
		return;
	}
	if (wheel_rig(c->d, w, &wr) < 0)
		return fail(c, tag, "cannot set up");
	pose_inputs(c->d, c->q, k, tr, &rack);
	if (solve_pose(&wr.r, tr[w], rack, NULL, &p) != SOLVE_OK)
		return fail(c, tag, "not solved here");
	c->checked++;
	if (strcmp(name, "tyre") == 0) {
		if (!tyre_ok(c, &wr.g, &p.c, got))
			fail(c, tag, "off the tyre");
		return;
	}
	if ((pt = geom_point_find(name)) < 0 || strcmp(geom_point_name(pt), name) != 0) {
		c->checked--;
		return; /* construction, ground, centre, an end: other checks */
	}
	switch (pt) {
	case PT_A: want = p.c.A; break;
	case PT_B: want = p.c.B; break;
	case PT_C: want = p.c.C; break;
	case PT_P: want = p.c.P; break;
	case PT_B0: want = p.c.B0; break;
	case PT_L: case PT_S: case PT_L0:
		if (!accessory_ok(c, &wr.g, &p.c, pt, got))
			fail(c, tag, "the accessory's constraints do not hold");
		return;
	case PT_A2: case PT_C2: /* on the upright: its distances to A, C and P kept */
		if (c->dims == 3 && !keeps(c->d, &wr.g, v3(got[0], got[1], got[2]), pt,
		                           (const int[3]){ PT_A, PT_C, PT_P }, (const vec3[3]){ p.c.A, p.c.C, p.c.P }))
			fail(c, tag, "off the upright");
		return;
	default: want = wr.g.pt[pt]; /* on the body */
	}
	if (!same(c, got, want)) {
		char why[120];
		snprintf(why, sizeof why, "drawn at %.12g %.12g, solved %.12g %.12g %.12g", got[0], got[1],
		         want.x, want.y, want.z);
		fail(c, tag, why);
	}
}

static void check_data(struct ctx *c, const struct data *v)
{
	for (size_t i = 0; i < v->n; i++) {
		const struct datum *dt = &v->d[i];
		int w = 0;
		struct wheelrig wr;
		for (int e = 0; e <= dt->seg; e++)
			check_end(c, dt->tag[e], dt->c[e]);
		if (sscanf(dt->tag[0], "s0w%d", &w) == 1 && wheel_rig(c->d, w, &wr) == 0)
			check_link(c, dt, &wr.g);
	}
}

/* ---- the checks of one request ---- */

static const char *const view_words[VIEW_COUNT] = { "front", "side", "top", "3d" };

/* Every datum inside the ranges the script sets. */
static int in_ranges(const char *script, const struct data *v, int dims)
{
	double lo[3], hi[3];
	const char *ax = "xyz";

	for (int i = 0; i < dims; i++) {
		char key[16];
		const char *p;
		double a, b;
		snprintf(key, sizeof key, "set %crange [", ax[i]);
		if (!(p = strstr(script, key)) || sscanf(p + strlen(key), "%lf:%lf", &a, &b) != 2)
			return 0;
		lo[i] = fmin(a, b);
		hi[i] = fmax(a, b);
	}
	for (size_t j = 0; j < v->n; j++)
		for (int e = 0; e <= v->d[j].seg; e++)
			for (int i = 0; i < dims; i++)
				if (v->d[j].c[e][i] < lo[i] || v->d[j].c[e][i] > hi[i])
					return 0;
	return 1;
}

static void one(struct session *s, const char *design, const struct req *q, enum view_kind view)
{
	struct strbuf b;
	struct data v = { 0 };
	struct ctx c = { .d = &s->d, .q = q, .view = view, .dims = view == VIEW_3D ? 3 : 2 };
	char words[200];
	int rc;

	view_proj(view, &s->d.g.frame, &c.proj);
	snprintf(words, sizeof words, "%s %s", view_words[view], q->words);
	sb_init(&b);
	rc = script_of(s, words, &b);
	if (rc == 0)
		rc = read_rows(sb_str(&b), c.dims, &v);
	if (rc == 0)
		check_data(&c, &v);
	tap_ok(rc == 0 && c.bad == 0 && c.checked > 20, "%s: plot geometry %s: %zu drawn points are the"
	       " solver's to %g mm%s%s", design, words, c.checked, TOL, c.bad ? "; first off: " : "",
	       c.bad ? c.first_bad : "");
	tap_ok(rc == 0 && in_ranges(sb_str(&b), &v, c.dims), "%s: %s: every datum is inside the ranges set",
	       design, words);
	tap_ok(rc == 0 && strstr(sb_str(&b), view == VIEW_3D ? "set view equal xyz\n" : "set size ratio -1\n"),
	       "%s: %s: equal scales (%s)", design, words, view == VIEW_3D ? "view equal xyz" : "size ratio -1");
	free(v.d);
	sb_free(&b);
}

/* ---- projections, orientation, mirroring ---- */

/* A 2-D view's data are the 3-D view's, projected, datum by datum. */
static void projections(struct session *s, const char *design, const char *words)
{
	struct strbuf b3, b2;
	struct data v3d = { 0 }, v2d = { 0 };
	char w[200];
	struct view_proj pr;

	sb_init(&b3);
	snprintf(w, sizeof w, "3d %s", words);
	script_of(s, w, &b3);
	read_rows(sb_str(&b3), 3, &v3d);
	for (int view = VIEW_FRONT; view < VIEW_3D; view++) {
		size_t bad = 0, n = 0;
		sb_init(&b2);
		v2d.n = 0;
		snprintf(w, sizeof w, "%s %s", view_words[view], words);
		script_of(s, w, &b2);
		read_rows(sb_str(&b2), 2, &v2d);
		view_proj((enum view_kind)view, &s->d.g.frame, &pr);
		/* the mechanism's data (tagged s0w...:X) come in the same order */
		for (size_t i = 0, j = 0; i < v3d.n && j < v2d.n; i++) {
			if (strncmp(v3d.d[i].tag[0], "s0w", 3) || strstr(v3d.d[i].tag[0], "ground") ||
			    strstr(v3d.d[i].tag[0], "centre"))
				continue;
			while (j < v2d.n && (strncmp(v2d.d[j].tag[0], "s0w", 3) || strstr(v2d.d[j].tag[0], "ground") ||
			                     strstr(v2d.d[j].tag[0], "centre")))
				j++;
			if (j == v2d.n)
				break;
			for (int e = 0; e <= v3d.d[i].seg; e++)
				bad += strcmp(v3d.d[i].tag[e], v2d.d[j].tag[e]) != 0 ||
				       v3d.d[i].c[e][pr.u] != v2d.d[j].c[e][0] || v3d.d[i].c[e][pr.v] != v2d.d[j].c[e][1];
			n++;
			j++;
		}
		tap_ok(bad == 0 && n > 50, "%s: the %s view's %zu data are the 3-D view's %c and %c%s", design,
		       view_words[view], n, "xyz"[pr.u], "xyz"[pr.v], bad ? ": some differ" : "");
		sb_free(&b2);
	}
	free(v2d.d);
	free(v3d.d);
	sb_free(&b3);
}

/* Which way each axis runs shows the car from outside, unmirrored: the
 * picture's right x its up points to the viewer, who is ahead of the
 * car (front), on its left (side), above (top); forward is on the left
 * in the side and top views. */
static void orientation(const struct design *d, const char *design)
{
	vec3 fwd = geom_fwd(&d->g), left = d->g.frame.side == SIDE_LEFT ? geom_out(&d->g)
	                                                          : v3_scale(geom_out(&d->g), -1);
	const vec3 viewer[3] = { fwd, left, v3(0, 0, 1) };
	const vec3 unit[3] = { v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1) };

	for (int view = VIEW_FRONT; view < VIEW_3D; view++) {
		struct view_proj p;
		vec3 right, up;
		int ok;
		view_proj((enum view_kind)view, &d->g.frame, &p);
		right = v3_scale(unit[p.u], p.flip_u ? -1 : 1);
		up = v3_scale(unit[p.v], p.flip_v ? -1 : 1);
		ok = v3_dot(v3_cross(right, up), viewer[view]) > 0.5;
		if (view != VIEW_FRONT)
			ok = ok && v3_dot(right, fwd) < -0.5;
		if (view != VIEW_TOP)
			ok = ok && up.z > 0.5;
		tap_ok(ok, "%s: the %s view runs %c%s across and %c%s up: seen from outside, unmirrored", design,
		       view_words[view], "xyz"[p.u], p.flip_u ? " leftwards" : "", "xyz"[p.v],
		       p.flip_v ? " downwards" : "");
	}
}

/* With 'both': at rack 0 the second wheel is the first mirrored in the
 * centre plane; at rack r, the mirror of the first at rack -r. */
static void mirroring(struct session *s, const char *design, int steers)
{
	static const double racks[] = { 0, 17 };
	double c = s->d.veh.centre_y;

	for (size_t i = 0; i < (steers ? 2u : 1u); i++) {
		struct strbuf a, m;
		struct data va = { 0 }, vm = { 0 };
		char w[120];
		size_t n = 0, bad = 0;

		sb_init(&a);
		sb_init(&m);
		snprintf(w, sizeof w, "3d both at 30 %g labels off", racks[i]);
		script_of(s, w, &a);
		snprintf(w, sizeof w, "3d both at 30 %g labels off", -racks[i]);
		script_of(s, w, &m);
		read_rows(sb_str(&a), 3, &va);
		read_rows(sb_str(&m), 3, &vm);
		/* wheel 1's point X of a against wheel 0's X of m, mirrored */
		for (size_t j = 0; j < va.n; j++)
			for (int e = 0; e <= va.d[j].seg; e++) {
				int pt;
				char name[16];
				if (sscanf(va.d[j].tag[e], "s0w1p0:%15s", name) != 1 || (pt = geom_point_find(name)) < 0 ||
				    strcmp(geom_point_name(pt), name))
					continue;
				for (size_t k = 0; k < vm.n; k++)
					for (int f = 0; f <= vm.d[k].seg; f++) {
						char want[32];
						snprintf(want, sizeof want, "s0w0p0:%s", name);
						if (strcmp(vm.d[k].tag[f], want))
							continue;
						n++;
						bad += fabs(va.d[j].c[e][0] - vm.d[k].c[f][0]) > TOL ||
						       fabs(va.d[j].c[e][1] - (2 * c - vm.d[k].c[f][1])) > TOL ||
						       fabs(va.d[j].c[e][2] - vm.d[k].c[f][2]) > TOL;
					}
			}
		tap_ok(n > (steers ? 20u : 1u) && bad == 0, "%s: both at rack %g: the second wheel's %zu points are the first's at"
		       " rack %g, mirrored in y = %g", design, racks[i], n, -racks[i], c);
		free(va.d);
		free(vm.d);
		sb_free(&a);
		sb_free(&m);
	}
}

/* ---- what is marked, and the constructions ---- */

/* The points a plausibility warning names are marked, and only those. */
static void warnings(struct session *s, const char *design)
{
	struct sanity_warning w[SANITY_MAX];
	struct strbuf b;
	struct data v = { 0 };
	unsigned mask = 0, marked = 0;
	size_t n = sanity_run(&s->d.g, w);

	for (size_t i = 0; i < n; i++)
		mask |= w[i].points;
	sb_init(&b);
	script_of(s, "front", &b);
	read_rows(sb_str(&b), 2, &v);
	for (size_t i = 0; i < v.n; i++) {
		char name[16];
		int pt;
		if (strcmp(v.d[i].look, "warnings") == 0 && sscanf(v.d[i].tag[0], "s0w0p0:%15s", name) == 1 &&
		    (pt = geom_point_find(name)) >= 0)
			marked |= 1u << pt;
	}
	tap_ok(n > 0 && marked == mask, "%s: the %zu warnings' points are marked (%#x), and only they (%#x)",
	       design, n, mask, marked);
	free(v.d);
	sb_free(&b);
}

/* The distance of (u, v) from the line through (u0, v0) and (u1, v1). */
static double off_line(double u, double v, double u0, double v0, double u1, double v1)
{
	return fabs((u1 - u0) * (v - v0) - (v1 - v0) * (u - u0)) / hypot(u1 - u0, v1 - v0);
}

/* The roll centre drawn is where `solve` puts it (rc_height above the
 * ground, rc_lateral to the left); each line of the front view runs
 * through its patch and its FVIC, the side view's from the patch
 * (outboard brakes) through the SVIC, as the characteristics give them. */
static void constructions(struct session *s, const char *design, double travel, double rack)
{
	struct wheelrig wr;
	struct pose p;
	struct charac ch;
	struct strbuf b;
	struct data v = { 0 };
	char w[120];
	int left = view_left_y(&s->d.g.frame), rc = 0;
	size_t lines = 0, bad = 0;

	wheel_rig(&s->d, 0, &wr);
	charac_solve(&wr.r, travel, rack, CM_ALL, NULL, &p, &ch);
	sb_init(&b);
	snprintf(w, sizeof w, "front both constructions at %g %g", travel, rack);
	script_of(s, w, &b);
	read_rows(sb_str(&b), 2, &v);
	for (size_t i = 0; i < v.n; i++) {
		const struct datum *d = &v.d[i];
		if (strcmp(d->tag[0], "s0w0p0:rc") == 0 && strcmp(d->look, "construction points") == 0) {
			rc++;
			bad += fabs(d->c[0][1] - p.c.T.z - ch.v[CH_RC_HEIGHT]) > 1e-6 ||
			       fabs(d->c[0][0] - s->d.veh.centre_y - left * ch.v[CH_RC_LATERAL]) > 1e-6;
		}
		if (strcmp(d->tag[0], "s0w0p0:fvic-line") == 0 && d->seg) {
			lines++;
			for (int e = 0; e < 2 && isfinite(ch.v[CH_FVIC_Y]) && isfinite(ch.v[CH_FVIC_Z]); e++)
				bad += off_line(d->c[e][0], d->c[e][1], p.c.T.y, p.c.T.z, ch.v[CH_FVIC_Y],
				                ch.v[CH_FVIC_Z]) > 1e-6;
			/* an FVIC at infinity: the line runs level (dv 0) or as its direction */
			if (!isfinite(ch.v[CH_FVIC_Y]) && isfinite(ch.v[CH_FVIC_Z]))
				bad += fabs(d->c[0][1] - d->c[1][1]) > 1e-6 || fabs(d->c[0][1] - ch.v[CH_FVIC_Z]) > 1e-6;
		}
	}
	tap_ok(rc == 1 && lines == 1 && bad == 0, "%s: %s: the roll centre is solve's (%.3f mm high, %.3f"
	       " mm left) and the line runs through the patch and the FVIC (%.1f, %.1f)", design, w,
	       ch.v[CH_RC_HEIGHT], ch.v[CH_RC_LATERAL], ch.v[CH_FVIC_Y], ch.v[CH_FVIC_Z]);
	b.n = 0;
	v.n = 0;
	snprintf(w, sizeof w, "side constructions at %g %g", travel, rack);
	sb_free(&b);
	sb_init(&b);
	script_of(s, w, &b);
	read_rows(sb_str(&b), 2, &v);
	lines = bad = 0;
	for (size_t i = 0; i < v.n; i++) {
		const struct datum *d = &v.d[i];
		vec3 from = s->d.veh.brakes_inboard ? p.c.P : p.c.T;
		if (strcmp(d->tag[0], "s0w0p0:anti-dive") != 0 || !d->seg)
			continue;
		lines++;
		for (int e = 0; e < 2 && isfinite(ch.v[CH_SVIC_X]); e++)
			bad += off_line(d->c[e][0], d->c[e][1], from.x, from.z, ch.v[CH_SVIC_X], ch.v[CH_SVIC_Z]) > 1e-6;
	}
	tap_ok(lines == 1 && bad == 0, "%s: %s: the anti-dive line runs through the patch and the SVIC"
	       " (%.1f, %.1f)", design, w, ch.v[CH_SVIC_X], ch.v[CH_SVIC_Z]);
	free(v.d);
	sb_free(&b);
}

/* ---- the designs ---- */

static const struct req reqs[] = {
	{ "", 0, 0, 0, 0, 0 },
	{ "at 35 -12", 0, 0, 0, 35, -12 },
	{ "both at -40 20", 0, 0, 0, -40, 20 },
	{ "over travel -60 60 30", 't', -60, 30, 0, 0 },
	{ "both over rack -30 30 15 at 10", 'r', -30, 15, 10, 0 },
	{ "over roll -3 3 1.5", 'o', -3, 1.5, 0, 0 },
};

/* An axle without a rack (a swing arm) is drawn at rack 0 only. */
static void design_checks(struct session *s, const char *design)
{
	int steers = kind_get(s->d.g.kind)->steers;

	for (size_t i = 0; i < sizeof reqs / sizeof reqs[0]; i++)
		for (int v = 0; v < VIEW_COUNT; v++)
			if (steers || (reqs[i].rack == 0 && reqs[i].over != 'r' && !strstr(reqs[i].words, "at -40 20")))
				one(s, design, &reqs[i], (enum view_kind)v);
	projections(s, design, steers ? "both at 25 10" : "both at 25");
	orientation(&s->d, design);
	mirroring(s, design, steers);
	constructions(s, design, 0, 0);
	if (steers)
		constructions(s, design, 30, 12);
}

static int load(struct session *s, const char *preset)
{
	char line[80];
	snprintf(line, sizeof line, "preset %s", preset);
	return run(s, line);
}

int main(void)
{
	struct session s;

	session_init(&s);
	s.sink.out = s.sink.err = quiet;
	if (load(&s, "peugeot405") == 0)
		design_checks(&s, "peugeot405");
	/* the strut with the bar's L on the upright, the spring on the arm */
	run(&s, "point L 560 640 250; point L0 600 560 160; point K 700 560 160; set arb-carrier upright");
	run(&s, "point S 600 560 245; point S0 560 540 700; set spring-carrier arm");
	design_checks(&s, "peugeot405 with a bar and a spring");
	run(&s, "point A 503.46 687.25 900");
	warnings(&s, "peugeot405 with A above C0");
	if (load(&s, "suv") == 0)
		design_checks(&s, "suv");
	/* the wishbone with F, G; the bar on the arm, the spring on the upright */
	run(&s, "point F -240 -356.77 160; point G 160 -356.77 160");
	run(&s, "point L 80 -300 -190; point L0 80 -300 -60; point K 180 -300 -60; set arb-carrier arm");
	run(&s, "point S 0 -120 -150; point S0 0 -150 250; set spring-carrier upright");
	design_checks(&s, "suv with F, G, a bar and a spring");
	if (load(&s, "suv-fivelink") == 0)
		run(&s, "point A2 70 -15 -185; point C2 30 -70 205");
	design_checks(&s, "suv-fivelink with A2 and C2");
	if (load(&s, "semitrailing") == 0)
		design_checks(&s, "semitrailing");
	if (load(&s, "trailing") == 0)
		design_checks(&s, "trailing");
	session_free(&s);
	return tap_done();
}
