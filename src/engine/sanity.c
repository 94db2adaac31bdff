/* sanity.c - the table of plausibility checks and running it.
 *
 * Each check is a row: its name, what it flags (for `help check`), its
 * thresholds and a function that looks at the design (and at its solved
 * design pose, when there is one) and fills at most one warning.  The
 * steering axis is the solver's own (chain A towards Q, the strut top
 * mount or the upper ball joint) where the design solves, and the hard
 * points A and axis_top (one row per topology) for the checks that must
 * work where it does not.  No I/O. */
#include "sanity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "charac.h"
#include "kind.h"
#include "solve.h"

#define BIT(p) (1u << (p))

struct ctx {
	const struct geom *g;
	struct rig r;
	int set_up, solved;   /* the rig was prepared; the design pose solved */
	struct pose p;        /* the design pose */
	struct charac ch;     /* its characteristics */
	int upper;            /* the hard point at the axis's upper end, or -1 */
};

typedef int check_fn(const struct ctx *c, const struct sanity_info *in, struct sanity_warning *w);

static const char *name(int pt) { return geom_point_name(pt); }

/* ---- the checks ---- */

/* The steering axis must rise from A: else caster and KPI are beyond
 * 90 deg and the wheel steers about an axis pointing into the ground. */
static int joint_order(const struct ctx *c, const struct sanity_info *in, struct sanity_warning *w)
{
	const vec3 *pt = c->g->pt;

	(void)in;
	if (c->upper < 0 || pt[PT_A].z < pt[c->upper].z)
		return 0;
	w->points = BIT(PT_A) | BIT((unsigned)c->upper);
	w->value = pt[PT_A].z - pt[c->upper].z;
	snprintf(w->text, sizeof w->text, "the lower ball joint A (z %.1f mm) is %s the upper end of the "
	         "steering axis %s (z %.1f mm): the axis points down", pt[PT_A].z,
	         w->value > 0 ? "above" : "level with", name(c->upper), pt[c->upper].z);
	return 1;
}

/* The ground: the design contact patch (the solver's, or R cos(camber)
 * below P where the design cannot be set up). */
static int joint_ground(const struct ctx *c, const struct sanity_info *in, struct sanity_warning *w)
{
	const struct geom *g = c->g;
	double z = g->pt[PT_A].z, ground = c->set_up ? c->r.T0.z
	           : g->pt[PT_P].z - g->radius * cos(g->camber0 * M_PI / 180);

	(void)in;
	if (!geom_has(g, PT_A) || z >= ground)
		return 0;
	w->points = BIT(PT_A) | BIT(PT_P);
	w->value = ground - z;
	snprintf(w->text, sizeof w->text, "the lower ball joint A is %.1f mm below the ground "
	         "(the contact patch under wheel centre P, z %.1f mm)", w->value, ground);
	return 1;
}

/* An angle of the steering axis at design outside [lo, hi]. */
static int axis_angle(const struct ctx *c, const struct sanity_info *in, struct sanity_warning *w,
                      int ch)
{
	double v = c->ch.v[ch];

	if (!c->solved || c->upper < 0 || (v >= in->lo && v <= in->hi))
		return 0;
	w->points = BIT(PT_A) | BIT((unsigned)c->upper);
	w->value = v;
	snprintf(w->text, sizeof w->text, "%s %.1f deg is outside the plausible %g .. %g deg "
	         "(steering axis A-%s)", ch == CH_CASTER ? "caster" : "kingpin inclination", v,
	         in->lo, in->hi, name(c->upper));
	return 1;
}

static int caster(const struct ctx *c, const struct sanity_info *in, struct sanity_warning *w)
{
	return axis_angle(c, in, w, CH_CASTER);
}

static int kpi(const struct ctx *c, const struct sanity_info *in, struct sanity_warning *w)
{
	return axis_angle(c, in, w, CH_KPI);
}

static int scrub(const struct ctx *c, const struct sanity_info *in, struct sanity_warning *w)
{
	double v = c->ch.v[CH_SCRUB], rad = c->g->radius;

	(void)in;
	if (!c->solved || c->upper < 0 || !(fabs(v) > rad))
		return 0;
	w->points = BIT(PT_A) | BIT((unsigned)c->upper) | BIT(PT_P);
	w->value = v;
	snprintf(w->text, sizeof w->text, "the scrub radius %.1f mm is larger than the wheel radius "
	         "%.1f mm (steering axis A-%s, wheel centre P)", v, rad, name(c->upper));
	return 1;
}

/* The wheel centre outboard of every chassis pivot the design has. */
static int wheel_inboard(const struct ctx *c, const struct sanity_info *in, struct sanity_warning *w)
{
	const struct geom *g = c->g;
	vec3 out = geom_out(g);
	double worst = -INFINITY;
	int at = -1;

	(void)in;
	for (int i = 0; i < PT_COUNT; i++) {
		double d;
		if (!geom_has(g, i) || !(kind_get(g->kind)->chassis & (1u << i)))
			continue;
		d = v3_dot(v3_sub(g->pt[i], g->pt[PT_P]), out); /* > 0: pivot outboard of P */
		if (d > worst) {
			worst = d;
			at = i;
		}
	}
	if (at < 0 || worst < 0)
		return 0;
	w->points = BIT(PT_P) | BIT((unsigned)at);
	w->value = worst;
	snprintf(w->text, sizeof w->text, "the wheel centre P is %.1f mm inboard of the chassis pivot %s "
	         "(along the outward direction)", worst, name(at));
	return 1;
}

/* The tie rod's lever about the steering axis at design: the moment of a
 * unit force along the rod B0 -> B about the axis A -> upper point.  Near
 * zero, the rod points through the axis and the rack can hardly turn the
 * wheel.  From the hard points themselves: the design pose is them. */
static int tie_rod_axis(const struct ctx *c, const struct sanity_info *in, struct sanity_warning *w)
{
	const vec3 *pt = c->g->pt;
	vec3 rod = v3_sub(pt[PT_B], pt[PT_B0]), axis;
	double len = v3_norm(rod), lever;

	if (c->upper < 0 || !(len > 0) || !geom_has(c->g, PT_B) || !geom_has(c->g, PT_B0))
		return 0;
	axis = v3_unit(v3_sub(pt[c->upper], pt[PT_A]));
	lever = fabs(v3_dot(axis, v3_cross(v3_sub(pt[PT_B], pt[PT_A]), v3_scale(rod, 1 / len))));
	if (lever >= in->lo)
		return 0;
	w->points = BIT(PT_B) | BIT(PT_B0) | BIT(PT_A) | BIT((unsigned)c->upper);
	w->value = lever;
	snprintf(w->text, sizeof w->text, "the tie rod B0-B passes %.1f mm from the steering axis A-%s "
	         "(its lever; at least %g mm): the rack can hardly turn the wheel", lever,
	         name(c->upper), in->lo);
	return 1;
}

/* ---- the table ---- */

static const struct { struct sanity_info in; check_fn *fn; } checks[SAN_COUNT] = {
	[SAN_JOINT_ORDER] = { { "joint-order", "the lower ball joint A at or above the upper end of the "
	                        "steering axis (the strut top mount C0, or the upper ball joint C)", 0, 0 },
	                      joint_order },
	[SAN_JOINT_GROUND] = { { "joint-ground", "the lower ball joint A below the ground (the design "
	                         "contact patch, radius below the wheel centre P)", 0, 0 }, joint_ground },
	[SAN_CASTER] = { { "caster", "caster at design outside -5 .. 15 deg", -5, 15 }, caster },
	[SAN_KPI] = { { "kpi", "kingpin inclination at design outside -5 .. 20 deg", -5, 20 }, kpi },
	[SAN_SCRUB] = { { "scrub", "a scrub radius at design larger (either sign) than the wheel "
	                  "radius", 0, 0 }, scrub },
	[SAN_WHEEL_INBOARD] = { { "wheel-inboard", "the wheel centre P not outboard of every chassis "
	                          "pivot the design has (D, E, C0, F, G)", 0, 0 }, wheel_inboard },
	[SAN_TIE_ROD_AXIS] = { { "tie-rod-axis", "the tie rod B0-B passing within 20 mm of the steering "
	                         "axis at design (its lever about the axis)", 20, 0 }, tie_rod_axis },
};

const struct sanity_info *sanity_info(int id)
{
	return id >= 0 && id < SAN_COUNT ? &checks[id].in : NULL;
}

/* The upper end of the steering axis of each topology: the point the
 * driver steers about with A (its chain's Q).  Known without solving, as
 * a design whose tie rod runs through the axis cannot be solved (it is
 * singular) and must still be told why; tests/test-sanity.c checks it is
 * the solver's Q. */
int sanity_axis_top(enum geom_kind kind)
{
	enum geom_pt top = kind_get(kind)->axis_top;

	return kind >= 0 && kind < GEOM_NKINDS && top != KIND_NO_AXIS ? (int)top : -1;
}

/* The rig and, when it solves, the design pose.  The checks look at the
 * wheel alone, so any vehicle serves: the default one. */
static void prepare(const struct geom *g, struct ctx *c)
{
	static const int ids[] = { CH_CASTER, CH_KPI, CH_SCRUB }; /* what the checks look at */
	struct vehicle v;

	memset(c, 0, sizeof *c);
	vehicle_init(&v);
	c->g = g;
	c->upper = sanity_axis_top(g->kind);
	c->set_up = solve_setup(&c->r, g, &v, NULL) == SOLVE_OK;
	if (!c->set_up || solve_pose(&c->r, 0, 0, NULL, &c->p) != SOLVE_OK)
		return;
	c->solved = 1;
	charac_compute(&c->r, &c->p, charac_mask_ids(ids, (int)(sizeof ids / sizeof ids[0])), &c->ch);
}

size_t sanity_run(const struct geom *g, struct sanity_warning *out)
{
	struct ctx c;
	size_t n = 0;

	if (kind_check(g) != NULL)
		return 0;
	prepare(g, &c);
	for (int i = 0; i < SAN_COUNT; i++) {
		struct sanity_warning *w = &out[n];
		memset(w, 0, sizeof *w);
		w->id = (enum sanity_id)i;
		n += (size_t)checks[i].fn(&c, &checks[i].in, w);
	}
	return n;
}

unsigned sanity_mask(const struct sanity_warning *w, size_t n)
{
	unsigned m = 0;
	for (size_t i = 0; i < n; i++)
		m |= 1u << w[i].id;
	return m;
}
