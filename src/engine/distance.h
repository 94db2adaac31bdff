/* distance.h - distances between the simple solids of packaging.
 *
 * Points, segments (a capsule is a segment with a radius: subtract it),
 * boxes with faces along the axes of their own frame, and rings: the
 * solid of revolution of a rounded rectangle about an axis, which is how
 * a tyre and a rim barrel are modelled.  Every distance is signed: > 0
 * apart, < 0 overlapping (then its magnitude is the depth found, which
 * for the pairs whose exact depth has no closed form is a lower bound of
 * the true one).  Pure functions, no I/O, no allocation.
 *
 * Exact where there is a closed form (segment-segment, point-box,
 * point-ring).  Along a segment the distance to a box is convex, and is
 * minimised by golden section to 1e-12 of the segment's length; to a ring
 * it is not, and is minimised by a Lipschitz branch and bound (the
 * distance changes by at most the segment's length per unit of its
 * parameter) that proves no point of the segment is closer than the
 * minimum found by more than DIST_CERTIFY mm, then refined by golden
 * section.  A ring and a box: the box's twelve edges against the ring, and
 * for each face the ring's point farthest out towards it (DESIGN.md 8.5
 * says why these are every candidate for a box apart from the ring). */
#ifndef HP_DISTANCE_H
#define HP_DISTANCE_H

#include "vec3.h"

/* No point of a segment is nearer a ring than the reported minimum by
 * more than this (mm). */
#define DIST_CERTIFY 1e-3

struct box { vec3 lo, hi; };   /* lo < hi along each axis */

/* The section of a ring, in the half-plane of radius r >= 0 from the axis
 * and height h along it: lo <= r <= hi, |h| <= hw, its four corners
 * rounded by round (0 <= round <= min((hi - lo) / 2, hw)). */
struct ring {
	vec3 c, s;            /* centre and unit axis */
	double lo, hi, hw, round;
};

/* Segments a0-a1 and b0-b1: their distance, and (if not NULL) the
 * parameters 0..1 of the closest points. */
double dist_seg_seg(vec3 a0, vec3 a1, vec3 b0, vec3 b1, double *s, double *t);

/* Signed distance from p to box k (< 0 inside: minus the distance to the
 * nearest face). */
double dist_point_box(vec3 p, const struct box *k);

/* The smallest signed distance to box k of the segment a-b, and its
 * parameter (0..1) in *t if not NULL. */
double dist_seg_box(vec3 a, vec3 b, const struct box *k, double *t);

/* Signed distance from p to ring g. */
double dist_point_ring(vec3 p, const struct ring *g);

/* The smallest signed distance to ring g of the segment a-b, and its
 * parameter in *t.  cutoff: a caller that only needs minima below it
 * passes it (INFINITY otherwise); a result >= cutoff only says the
 * minimum is not below cutoff - DIST_CERTIFY. */
double dist_seg_ring(vec3 a, vec3 b, const struct ring *g, double cutoff, double *t);

/* The smallest signed distance between box k and ring g (see above), and
 * the point of the box or ring where it was found in *at if not NULL;
 * cutoff as for dist_seg_ring. */
double dist_box_ring(const struct box *k, const struct ring *g, double cutoff, vec3 *at);

/* A point of ring g farthest along the unit direction n (a support
 * point): where a flat of the ring is farthest (the tread across, a side
 * wall), its point nearest to the box near.  For dist_box_ring; exported
 * for the tests. */
vec3 ring_support(const struct ring *g, vec3 n, const struct box *near);

#endif
