/* test-distance.c - the distances of packaging (distance.h) against hand
 * calculations and brute force.
 *
 * Segments, points and boxes: cases worked by hand (a skew pair at right
 * angles, parallel and collinear segments, an endpoint against an
 * interior, a line past a box's edge at its distance from the corner, a
 * segment through a box).  Rings: a tyre of radius 300 mm on a 380 mm
 * rim, 195 mm wide with 20 mm shoulders, whose distances over the tread,
 * beside the side wall, past a shoulder, from the axis and inside the
 * rubber follow from its section by hand; then segments and boxes against
 * a tilted ring by brute force (the minimum over dense samples of the
 * other solid can only be above the one reported, and by at most the
 * samples' spacing). */
#include <math.h>
#include <stdio.h>

#include "engine.h"
#include "tap.h"

static void seg_seg(void)
{
	double s, t;

	tap_near(dist_seg_seg(v3(0, 0, 0), v3(10, 0, 0), v3(5, -5, 3), v3(5, 5, 3), &s, &t), 3, 1e-12,
	         "skew segments at right angles: 3 apart");
	tap_ok(fabs(s - 0.5) < 1e-12 && fabs(t - 0.5) < 1e-12, "their closest points are the middles (%g, %g)", s, t);
	tap_near(dist_seg_seg(v3(0, 0, 0), v3(10, 0, 0), v3(2, 4, 0), v3(8, 4, 0), NULL, NULL), 4, 1e-12,
	         "parallel segments 4 apart");
	tap_near(dist_seg_seg(v3(0, 0, 0), v3(1, 0, 0), v3(4, 4, 0), v3(5, 5, 0), NULL, NULL), 5, 1e-12,
	         "end (1,0,0) to end (4,4,0): 3-4-5");
	tap_near(dist_seg_seg(v3(-1, 0, 0), v3(1, 0, 0), v3(0, -1, 0), v3(0, 1, 0), NULL, NULL), 0, 1e-12,
	         "crossing segments: 0");
	tap_near(dist_seg_seg(v3(3, 4, 0), v3(3, 4, 0), v3(0, 0, 0), v3(0, 0, 10), NULL, NULL), 5, 1e-12,
	         "a point 5 from a segment");
	tap_near(dist_seg_seg(v3(0, 0, 0), v3(10, 0, 0), v3(5, 0, 0), v3(15, 0, 0), NULL, NULL), 0, 1e-12,
	         "overlapping collinear segments: 0");
	tap_near(dist_seg_seg(v3(0, 0, 0), v3(10, 0, 0), v3(12, 3, 0), v3(12, -3, 0), &s, &t), 2, 1e-12,
	         "an end 2 short of the other's middle");
	tap_ok(s == 1 && fabs(t - 0.5) < 1e-12, "at s 1, t 0.5 (%g, %g)", s, t);
}

static void boxes(void)
{
	struct box k = { v3(0, 0, 0), v3(2, 4, 6) };
	double t;

	tap_near(dist_point_box(v3(5, 1, 1), &k), 3, 1e-12, "a point 3 beyond a face");
	tap_near(dist_point_box(v3(3, 5, 7), &k), sqrt(3), 1e-12, "a point beyond a corner: sqrt 3");
	tap_near(dist_point_box(v3(1, 1, 0.5), &k), -0.5, 1e-12, "inside, 0.5 from the nearest face: -0.5");
	tap_near(dist_point_box(v3(1, 2, 3), &k), -1, 1e-12, "at the centre: -1");
	tap_near(dist_seg_box(v3(-5, 2, 9), v3(5, 2, 9), &k, &t), 3, 1e-9, "a segment 3 above the top");
	tap_near(dist_seg_box(v3(8, 0, 3), v3(0, 8, 3), &k, &t), sqrt(2), 1e-9,
	         "the line x + y = 8 past the edge at (2, 4): sqrt 2");
	tap_near(t, 5.0 / 8.0, 1e-6, "at its point (3, 5, 3)");
	tap_near(dist_seg_box(v3(1, -1, 3), v3(1, 5, 3), &k, &t), -1, 1e-9, "a segment through the centre: -1");
}

/* The tyre of the hand calculations: centre at the origin, axis y. */
static struct ring tyre(void)
{
	return (struct ring){ v3(0, 0, 0), v3(0, 1, 0), 190, 300, 97.5, 20 };
}

static void ring_points(void)
{
	struct ring g = tyre();

	tap_near(dist_point_ring(v3(0, 0, 350), &g), 50, 1e-12, "50 above the tread");
	tap_near(dist_point_ring(v3(0, 150, 250), &g), 52.5, 1e-12, "beside the side wall: 150 - 97.5");
	tap_near(dist_point_ring(v3(310, 117.5, 0), &g), 30, 1e-12,
	         "past the shoulder: 50 from the corner's centre (280, 77.5), less its 20");
	tap_near(dist_point_ring(v3(0, 0, 0), &g), 190, 1e-12, "on the axis: the bead's 190");
	tap_near(dist_point_ring(v3(0, 0, 260), &g), -40, 1e-12, "in the rubber, 40 under the tread");
	g.s = v3(0, 0, 1);
	tap_near(dist_point_ring(v3(350, 0, 0), &g), 50, 1e-12, "the same tyre about z: 50 beyond the tread");
}

static void ring_segments(void)
{
	struct ring g = tyre();
	double t, line = 280000 / sqrt(643600.0);

	tap_near(dist_seg_ring(v3(-500, 0, 350), v3(500, 0, 350), &g, INFINITY, &t), 50, 1e-9,
	         "a segment 50 over the top");
	tap_near(t, 0.5, 1e-6, "at its middle");
	tap_near(dist_seg_ring(v3(0, -500, 0), v3(0, 500, 0), &g, INFINITY, &t), 190, 1e-9,
	         "along the axis: 190");
	tap_near(dist_seg_ring(v3(-400, 0, 320), v3(400, 0, 380), &g, INFINITY, &t), line - 300, 1e-9,
	         "a slanted line in the wheel's plane, 280000 / sqrt(643600) from the axis, less 300");
	tap_near(dist_seg_ring(v3(0, 0, 200), v3(0, 0, 350), &g, INFINITY, &t), -55, 1e-9,
	         "through the rubber: 55 deep at its middle, r 245");
	tap_near(t, 0.3, 1e-6, "at r 245");
	tap_ok(dist_seg_ring(v3(-500, 0, 350), v3(500, 0, 350), &g, 10, &t) >= 10 - DIST_CERTIFY,
	       "with a cutoff below the minimum, a value not below it");
}

static void ring_boxes(void)
{
	struct ring g = tyre();
	struct box above = { v3(-50, -30, 320), v3(50, 30, 400) };
	struct box side = { v3(-50, 120, 220), v3(50, 200, 260) };
	struct box hole_side = { v3(-50, 120, -50), v3(50, 200, 50) };
	struct box into = { v3(-50, -30, 280), v3(50, 30, 400) };
	struct box hole = { v3(-50, -30, -50), v3(50, 30, 50) };
	vec3 q, n = v3_unit(v3(0, 1, 1));

	tap_near(dist_box_ring(&above, &g, INFINITY, NULL), 20, 1e-9, "a box 20 over the tread");
	tap_near(dist_box_ring(&side, &g, INFINITY, NULL), 22.5, 1e-9, "beside the side wall: 120 - 97.5");
	tap_near(dist_box_ring(&hole_side, &g, INFINITY, NULL), sqrt(pow(210 - 50 * sqrt(2), 2) + 42.5 * 42.5) - 20,
	         1e-6, "beside the hole: its corner (r 50 sqrt 2, h 120) to the bead's corner (210, 77.5), less 20");
	tap_near(dist_box_ring(&into, &g, INFINITY, NULL), -20, 1e-9, "the tread 20 into a box: -20");
	tap_near(dist_box_ring(&hole, &g, INFINITY, NULL), 210 - 50 * sqrt(2) - 20, 1e-6,
	         "a box in the hole: its corners to the bead");
	q = ring_support(&g, n, &above);
	tap_near(v3_dot(q, n), (77.5 + 280 + 40 / sqrt(2)) / sqrt(2), 1e-9,
	         "the support point at 45 deg: the corner (280, 77.5) and 20 more");
}

/* ---- brute force against a tilted ring ---- */

static struct ring tilted(void)
{
	struct ring g = tyre();
	g.c = v3(10, -20, 30);
	g.s = v3_unit(v3(0.05, 1, -0.12));
	return g;
}

static void brute_segments(void)
{
	struct ring g = tilted();
	const vec3 ends[][2] = {
		{ v3(-300, -150, 250), v3(200, 80, 420) },  /* over the tread, slanted */
		{ v3(-120, -200, -40), v3(150, 260, 90) },  /* through the hole */
		{ v3(-60, 130, 150), v3(90, 140, -300) },   /* past the side wall */
		{ v3(0, -30, 150), v3(40, 60, 420) },       /* through the rubber */
	};
	for (size_t k = 0; k < sizeof ends / sizeof ends[0]; k++) {
		vec3 a = ends[k][0], b = ends[k][1];
		double t, got = dist_seg_ring(a, b, &g, INFINITY, &t), brute = INFINITY;
		int n = 200000;
		for (int i = 0; i <= n; i++)
			brute = fmin(brute, dist_point_ring(v3_axpy(a, (double)i / n, v3_sub(b, a)), &g));
		tap_ok(got <= brute + 1e-9 && brute - got <= v3_dist(a, b) / n + 1e-9,
		       "segment %zu against the tilted ring: %.9f, brute force %.9f", k, got, brute);
	}
}

/* The minimum over a grid of m x m points on each face of k. */
static double box_surface_min(const struct box *k, const struct ring *g, int m)
{
	double best = INFINITY;
	for (int f = 0; f < 6; f++)
		for (int i = 0; i <= m; i++)
			for (int j = 0; j <= m; j++) {
				int ax = f / 2, u = (ax + 1) % 3, w = (ax + 2) % 3;
				vec3 p = k->lo;
				*v3_at(&p, ax) = f & 1 ? v3_get(k->hi, ax) : v3_get(k->lo, ax);
				*v3_at(&p, u) = v3_get(k->lo, u) + (v3_get(k->hi, u) - v3_get(k->lo, u)) * i / m;
				*v3_at(&p, w) = v3_get(k->lo, w) + (v3_get(k->hi, w) - v3_get(k->lo, w)) * j / m;
				best = fmin(best, dist_point_ring(p, g));
			}
	return best;
}

static void brute_boxes(void)
{
	struct ring g = tilted();
	const struct box k[] = {
		{ v3(-80, -60, 340), v3(120, 90, 500) },     /* over the tread */
		{ v3(-40, 140, 100), v3(60, 260, 300) },     /* beside the side wall */
		{ v3(-250, -100, 260), v3(-150, 0, 400) },   /* past the shoulder, ahead */
		{ v3(-30, -40, -30), v3(40, 20, 60) },       /* in the hole */
	};
	int m = 400;
	for (size_t i = 0; i < sizeof k / sizeof k[0]; i++) {
		double got = dist_box_ring(&k[i], &g, INFINITY, NULL), brute = box_surface_min(&k[i], &g, m);
		double h = 0;
		for (int a = 0; a < 3; a++)
			h = fmax(h, v3_get(k[i].hi, a) - v3_get(k[i].lo, a));
		tap_ok(got <= brute + 1e-9 && brute - got <= h / m + 1e-9,
		       "box %zu against the tilted ring: %.9f, brute force %.9f", i, got, brute);
	}
}

int main(void)
{
	seg_seg();
	boxes();
	ring_points();
	ring_segments();
	ring_boxes();
	brute_segments();
	brute_boxes();
	return tap_done();
}
