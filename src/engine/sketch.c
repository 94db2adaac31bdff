/* sketch.c - the mechanism at a pose as line segments (sketch.h): the
 * bodies every kind shares and the tyre here, the kind's own through its
 * registry entry (kind.h, .sketch). */
#include "sketch.h"

#include "arb.h"
#include "kind.h"
#include "mount.h"
#include "spring.h"

_Static_assert(SKETCH_MAX_SEGS >= SKETCH_TYRE_SEGS + SKETCH_BODY_SEGS, "room for every body");

static const char *const part_names[SK_NPARTS] = {
	[SK_LOWER_ARM] = "lower arm", [SK_UPPER_ARM] = "upper arm", [SK_STRUT] = "strut",
	[SK_UPRIGHT] = "upright", [SK_TIE_ROD] = "tie rod", [SK_RACK] = "rack",
	[SK_SPRING] = "spring/damper", [SK_ARB] = "anti-roll bar", [SK_TYRE] = "tyre",
	[SK_ARM] = "arm",
};

const char *sketch_part_name(enum sketch_part p)
{
	return p < SK_NPARTS ? part_names[p] : "?";
}

double sketch_tyre_width(const struct geom *g)
{
	return 0.65 * g->radius;
}

void sketch_add(struct sketch *s, enum sketch_part p, vec3 a, int pa, vec3 b, int pb)
{
	if (s->nseg == SKETCH_MAX_SEGS)
		return;
	s->seg[s->nseg++] = (struct sketch_seg){ a, b, p, pa, pb };
}

void sketch_link(struct sketch *s, enum sketch_part p, int a, int b)
{
	if ((s->has & (1u << a)) && (s->has & (1u << b)))
		sketch_add(s, p, s->pt[a], a, s->pt[b], b);
}

void sketch_lower_arm(struct sketch *s)
{
	sketch_link(s, SK_LOWER_ARM, PT_D, PT_A);
	sketch_link(s, SK_LOWER_ARM, PT_E, PT_A);
	sketch_link(s, SK_LOWER_ARM, PT_D, PT_E);
}

static void put(struct sketch *s, int pt, vec3 x)
{
	s->pt[pt] = x;
	s->has |= 1u << pt;
}

/* The body an accessory's point rides: a kind without a lower arm of its
 * own (the swing arms) has its wheel carrier for one. */
static enum geom_carrier carrier(const struct rig *r, enum geom_carrier on)
{
	return on == CARRIER_ARM && !r->arm ? CARRIER_UPRIGHT : on;
}

/* Where each point the kind uses is: on the body where the registry says
 * so, B0 on the rack, the accessories' on their carriers, every other on
 * the wheel carrier (the upright, or the swing arm), which the chain
 * moves from its reference point a0 by M. */
static void points(const struct rig *r, const struct chain *c, struct sketch *s)
{
	const struct geom *g = &r->g;
	vec3 L, N;
	mat3 lever;

	for (int pt = 0; pt < PT_COUNT; pt++) {
		if (!geom_has(g, pt) || !kind_uses(g->kind, pt))
			continue;
		if ((r->kind->chassis & (1u << pt)) || (pt == PT_B0 && !r->steers))
			put(s, pt, g->pt[pt]);
		else if (pt == PT_B0)
			put(s, pt, c->B0);
		else if (pt == PT_S)
			put(s, pt, mount_place(r, c, carrier(r, g->spring_carrier), g->pt[pt]));
		else if (pt == PT_L)
			put(s, pt, mount_place(r, c, carrier(r, g->arb_carrier), g->pt[pt]));
		else if (pt == PT_L0 && arb_link_at(r, c, &L, &N, &lever))
			put(s, pt, N); /* else the link cannot reach the lever here: nowhere */
		else if (pt != PT_L0)
			put(s, pt, pt == PT_A ? c->A : pt == PT_B ? c->B : pt == PT_C ? c->C : pt == PT_P ? c->P
			                      : v3_add(c->A, m3_apply(c->M, v3_sub(g->pt[pt], r->a0))));
	}
}

/* x with its y moved to the vehicle centre plane. */
static vec3 at_centre(const struct rig *r, vec3 x)
{
	return v3(x.x, r->veh.centre_y, x.z);
}

/* The upright between the points it has (none on a swing arm, whose
 * carrier is the kind's own), the tie rod and the rack, the accessories. */
static void shared_bodies(const struct rig *r, struct sketch *s)
{
	static const int upright[][2] = {
		{ PT_A, PT_C }, { PT_A, PT_B }, { PT_B, PT_C }, { PT_A, PT_P }, { PT_C, PT_P },
		{ PT_A, PT_A2 }, { PT_C, PT_C2 }, { PT_A2, PT_P }, { PT_C2, PT_P },
	};

	for (size_t i = 0; i < sizeof upright / sizeof upright[0]; i++)
		sketch_link(s, SK_UPRIGHT, upright[i][0], upright[i][1]);
	sketch_link(s, SK_TIE_ROD, PT_B, PT_B0);
	if (r->steers && (s->has & (1u << PT_B0)))
		sketch_add(s, SK_RACK, s->pt[PT_B0], PT_B0, at_centre(r, s->pt[PT_B0]), -1);
	if (spring_defined(&r->g))
		sketch_link(s, SK_SPRING, PT_S, PT_S0);
	if ((s->has & (1u << PT_L0)) && geom_has(&r->g, PT_K)) { /* link, lever, bar */
		vec3 k = r->g.pt[PT_K], root = v3(k.x, s->pt[PT_L0].y, k.z);
		sketch_link(s, SK_ARB, PT_L, PT_L0);
		sketch_add(s, SK_ARB, s->pt[PT_L0], PT_L0, root, -1);
		sketch_add(s, SK_ARB, root, -1, at_centre(r, root), -1);
	}
}

/* The tyre: sidewall circles at P +- width/2 along the spin axis, radius
 * R, joined at the wheel's top, bottom, front and rear; and the wheel
 * plane's vertical diameter from the contact patch up. */
static void tyre(const struct rig *r, const struct chain *c, struct sketch *s)
{
	double R = r->g.radius, h = 0.5 * s->width;
	vec3 up = v3_scale(c->n, -1), ahead = v3_cross(up, c->spin);

	for (int side = -1; side <= 1; side += 2) {
		vec3 o = v3_axpy(c->P, side * h, c->spin), last = v3_axpy(o, R, up);
		for (int i = 1; i <= SKETCH_TYRE_SIDES; i++) {
			double f = 2 * M_PI * i / SKETCH_TYRE_SIDES;
			vec3 x = v3_axpy(v3_axpy(o, R * cos(f), up), R * sin(f), ahead);
			sketch_add(s, SK_TYRE, last, -1, x, -1);
			last = x;
		}
	}
	for (int q = 0; q < 4; q++) {
		vec3 d = q == 0 ? up : q == 1 ? ahead : q == 2 ? v3_scale(up, -1) : v3_scale(ahead, -1);
		vec3 m = v3_axpy(c->P, R, d);
		sketch_add(s, SK_TYRE, v3_axpy(m, -h, c->spin), -1, v3_axpy(m, h, c->spin), -1);
	}
	sketch_add(s, SK_TYRE, c->T, -1, v3_axpy(c->P, R, up), -1);
}

void sketch_pose(const struct rig *r, const struct chain *c, struct sketch *s)
{
	s->nseg = 0;
	s->has = 0;
	s->T = c->T;
	s->spin = c->spin;
	s->width = sketch_tyre_width(&r->g);
	points(r, c, s);
	shared_bodies(r, s);
	if (r->kind->sketch)
		r->kind->sketch(r, c, s);
	tyre(r, c, s);
}
