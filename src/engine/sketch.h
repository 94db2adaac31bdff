/* sketch.h - the mechanism at a solved pose as an engineer sketches it.
 *
 * Each body is a few line segments between its joints, in the hard-point
 * frame.  The kind's own, through its registry entry's sketch hook
 * (kind.h): the lower arm's triangle D-A-E with its pivot axis, the strut
 * C-C0 or the upper arm (F-C-G, or C0-C and its axis), the five rods, the
 * swing arm.  Every kind's: the upright between the points it has (A, A2,
 * B, C, C2, P), the tie rod B-B0 and the rack from B0 to the vehicle
 * centre plane, the spring/damper S-S0, the anti-roll bar's drop link
 * L-L0, lever and bar, and the tyre: its two sidewall circles at the
 * wheel's camber and steer, joined at the top, bottom, front and rear,
 * and the wheel plane's vertical diameter through the contact patch.
 * Every end of a segment that is a hard point is named, and every point
 * the design defines is given where it is at the pose.  Plain data for
 * the views (plot geometry, the full-screen view's geometry panel), which
 * project it (view.h).  No I/O, no allocation. */
#ifndef HP_SKETCH_H
#define HP_SKETCH_H

#include <stddef.h>

#include "rig.h"

enum sketch_part {
	SK_LOWER_ARM, SK_UPPER_ARM, SK_STRUT, SK_UPRIGHT, SK_TIE_ROD, SK_RACK, SK_SPRING, SK_ARB,
	SK_TYRE, SK_ARM, SK_NPARTS
};

#define SKETCH_TYRE_SIDES 36        /* segments of each sidewall circle */
#define SKETCH_TYRE_SEGS (2 * SKETCH_TYRE_SIDES + 4 + 1)
#define SKETCH_BODY_SEGS 32         /* every body's segments but the tyre's, at most */
#define SKETCH_MAX_SEGS (SKETCH_TYRE_SEGS + SKETCH_BODY_SEGS)

/* A segment: its ends, the body it draws, and the hard points at its ends
 * (enum geom_pt, or -1 for a point of no name: the tyre's outline, the
 * rack's and the bar's ends at the centre plane, an axis's end). */
struct sketch_seg {
	vec3 a, b;
	enum sketch_part part;
	int pa, pb;
};

struct sketch {
	struct sketch_seg seg[SKETCH_MAX_SEGS];
	size_t nseg;
	vec3 pt[PT_COUNT];       /* each point the design defines, at the pose */
	unsigned has;            /* bit (1 << pt) per point of pt[] */
	vec3 T, spin;            /* contact patch; unit spin axis, outward */
	double width;            /* the tyre's drawn width, mm */
};

/* "lower arm", ... */
const char *sketch_part_name(enum sketch_part p);

/* The width the tyre is drawn with: 0.65 R (a 195/65 R15 on the 405's
 * R 300), until the design gives one. */
double sketch_tyre_width(const struct geom *g);

/* The sketch of chain c of rig r, a solved pose (solve_pose's out->c).
 * The rack and the bar end at the rig's vehicle centre plane. */
void sketch_pose(const struct rig *r, const struct chain *c, struct sketch *out);

/* For the kinds' sketch hooks.  Add a segment from a to b (points pa, pb
 * or -1) of part p; ignored when the sketch is full (SKETCH_MAX_SEGS is
 * sized so that it never is).  sketch_link: the segment between points a
 * and b where the sketch has both.  sketch_lower_arm: D-A, E-A, D-E. */
void sketch_add(struct sketch *s, enum sketch_part p, vec3 a, int pa, vec3 b, int pb);
void sketch_link(struct sketch *s, enum sketch_part p, int a, int b);
void sketch_lower_arm(struct sketch *s);

/* The point pt of the sketch (it must be in s->has). */
static inline vec3 sketch_point(const struct sketch *s, int pt) { return s->pt[pt]; }

#endif
