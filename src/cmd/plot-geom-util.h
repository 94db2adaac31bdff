/* plot-geom-util.h - what the builders of plot geometry's picture share
 * (plot-geom.c: the poses and the layers of the mechanism;
 * plot-geom-construct.c: the constructions): the solved poses of every
 * design drawn, and small helpers.  Private to them. */
#ifndef HP_PLOT_GEOM_UTIL_H
#define HP_PLOT_GEOM_UTIL_H

#include "plot-geom-req.h"
#include "plot-subject.h"
#include "view-fig.h"

/* Wheel 0 is the modelled wheel (the design's points), 1 the other one. */
struct vb_pose {
	double value;             /* the swept input: mm or deg; the pose's own without a sweep */
	enum solve_status status; /* the first wheel's failure, or OK */
	struct pose pose[2];
	struct charac ch[2];      /* with the roll centre of the pair */
};

struct vb_subject {
	const struct subject *sj;
	struct axle ax;
	struct vb_pose *p;        /* [npose] */
};

struct vbuild {
	struct session *s;
	const struct geom_request *q;
	struct vfig *f;
	struct vb_subject *sub;   /* [nsub]: the live design, then the designs after 'with' */
	int nsub;
	size_t npose, main;       /* poses of each subject; the one a still draws in full */
	vec3 lo, hi;              /* the box around the bodies drawn, with a margin */
	char note[256];           /* what the subtitle adds */
};

/* The rig of wheel w (0 modelled, 1 other) of subject u. */
const struct rig *vb_rig(const struct vbuild *b, int u, int w);

/* Whether wheel 1 is drawn. */
int vb_both(const struct vbuild *b);

/* "s0w1p3:NAME" into buf: what a datum is, for the tests. */
void vb_tag(char *buf, size_t size, int u, int w, size_t k, const char *name);

/* Append to b->note, with "; " between. */
void vb_note(struct vbuild *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The segment p0-p1 within the box lo..hi: 1 with *a, *b the part
 * inside, else 0. */
int vb_clip(vec3 p0, vec3 p1, vec3 lo, vec3 hi, vec3 *a, vec3 *b);

/* Whether x is within the box. */
int vb_inside(vec3 x, vec3 lo, vec3 hi);

#endif
