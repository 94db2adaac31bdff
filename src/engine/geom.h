/* geom.h - the geometry of one wheel's suspension: topology, hard points,
 * wheel data and the frame they are given in (the car around it is
 * struct vehicle, vehicle.h).
 *
 * A plain value type the whole program shares.  Hard points are stored in
 * the hard-point frame the user types them in; the frame record says how the
 * car sits in it.  Nothing here solves or prints. */
#ifndef HP_GEOM_H
#define HP_GEOM_H

#include "vec3.h"

/* The topologies (kind-list.h); what each one is lives in kind.h. */
enum geom_kind {
#define KIND(e, v) e,
#include "kind-list.h"
#undef KIND
	GEOM_NKINDS
};

/* Hard points, thesis names (chapter 3, Figures 11 and 13), then the
 * optional points of the accessories, which no kind requires and the
 * mechanism does not need (kind.h, KIND_ACCESSORIES): the anti-roll bar's
 * drop-link attachment L on the suspension, the end L0 of its lever (the
 * link's other end) and a point K of the bar's axis on the body (thesis
 * 3.6, help arb), and the spring/damper's ends S (on the suspension) and
 * S0 (on the body, help spring); then the upright ends of the five-link's
 * second lower and second upper link, A2 (the link from E) and C2 (from
 * G), which a double wishbone pairs with A and C (help fivelink).  New
 * points go last: a saved file lists points in this order. */
enum geom_pt {
	PT_A, PT_B, PT_C, PT_C0, PT_D, PT_E, PT_F, PT_G, PT_B0, PT_P,
	PT_L, PT_L0, PT_K, PT_S, PT_S0, PT_A2, PT_C2, PT_COUNT
};
_Static_assert(PT_COUNT <= 32, "point masks are unsigned bit sets");

enum geom_side { SIDE_LEFT, SIDE_RIGHT };

/* The body an accessory's suspension-side point (L, S) is rigid with: the
 * lower arm (turning about D-E) or the upright (on a MacPherson, the
 * upright and the strut's lower tube, one body). */
enum geom_carrier { CARRIER_ARM, CARRIER_UPRIGHT };

/* The ball joints whose working angles are reported and limited, one
 * row each: the enum value, the lower-case name of its settings
 * (limit-NAME, stud-NAME), its name (the point it sits at), where its
 * stud points by default (1: along the steering axis, as the studs of the
 * upright's joints stand, so that steering turns them about themselves;
 * 0: along the link it carries), and what it joins.  The enum below, the
 * table of joint.c and the settings of param-pack.c are made from it;
 * nothing else lists joints.  X(id, lc, name, point, axis, summary). */
#define GEOM_JOINTS(X) \
	X(JT_A, a, "A", PT_A, 1, "lower ball joint: the upright on the lower arm") \
	X(JT_B, b, "B", PT_B, 1, "tie-rod outer joint: the tie rod on the upright") \
	X(JT_B0, b0, "B0", PT_B0, 0, "tie-rod inner joint: the tie rod on the rack") \
	X(JT_C, c, "C", PT_C, 1, "upper ball joint (double wishbone): the upright on the upper arm") \
	X(JT_C0, c0, "C0", PT_C0, 0, "strut top mount (MacPherson): the strut on the body") \
	X(JT_L, l, "L", PT_L, 0, "anti-roll bar drop link, lower joint: the link on its carrier") \
	X(JT_L0, l0, "L0", PT_L0, 0, "anti-roll bar drop link, upper joint: the link on the bar's lever") \
	X(JT_S, s, "S", PT_S, 0, "spring/damper lower mount: the damper on its carrier") \
	X(JT_S0, s0, "S0", PT_S0, 0, "spring/damper upper mount: the damper on the body")
#define GEOM_JOINT_ENUM(id, lc, name, pt, axis, summary) id,
enum joint_id { GEOM_JOINTS(GEOM_JOINT_ENUM) JT_COUNT };

/* The limits of the parts a pose moves (joint.h): each ball joint's
 * working angle about its stud's axis, and the strut's and the
 * spring/damper's shortest and longest length (their bump and rebound
 * stops).  NaN: no limit.  A zero stud axis is the default, the link's
 * direction at design. */
struct geom_limits {
	double joint_max[JT_COUNT];   /* deg */
	vec3 stud[JT_COUNT];          /* direction in the hard-point frame at design */
	double strut_min, strut_max;  /* mm, C to C0 (MacPherson) */
	double spring_min, spring_max; /* mm, S to S0 */
};

/* The wheel's size beyond its radius (packaging, pack.h): 0 means the
 * default derived from the radius (wheel_size in pack.h). */
struct geom_wheel {
	double tyre_width, rim_diameter, rim_width; /* mm */
};

struct geom_frame {
	int fwd;  /* +1: forward is +x, -1: forward is -x */
	int out;  /* +1: outward (for the modelled wheel) is +y, -1: -y */
	enum geom_side side; /* which wheel of the car the points describe */
};

struct geom {
	enum geom_kind kind;
	vec3 pt[PT_COUNT];
	unsigned has;            /* bit per point: set when the design defines it */
	double radius;           /* loaded wheel radius R, mm */
	double camber0, toe0;    /* static camber and toe at design, deg */
	struct geom_frame frame;
	enum geom_carrier arb_carrier;    /* carries L (anti-roll bar, arb.h) */
	enum geom_carrier spring_carrier; /* carries S (spring/damper, spring.h) */
	double arb_lever;        /* l_effective of eq. 3-28, mm; 0 = from L0 and K */
	struct geom_limits lim;  /* joint angles and strokes (joint.h) */
	struct geom_wheel wheel; /* tyre and rim (pack.h) */
};

/* Name <-> index of hard points.  geom_point_find returns -1 if unknown;
 * matching ignores case.  What a point is for depends on the kind
 * (kind_point_summary). */
int geom_point_find(const char *name);
const char *geom_point_name(int pt);
/* Every point name, "A B C ... P", for messages. */
const char *geom_point_list(void);

void geom_init(struct geom *g);      /* empty design with defaults */
static inline int geom_has(const struct geom *g, int pt) /* every pose asks */
{
	return (g->has & (1u << pt)) != 0;
}
void geom_set_point(struct geom *g, int pt, vec3 p);
void geom_clear_point(struct geom *g, int pt);

/* Unit vectors of the vehicle in the hard-point frame. */
vec3 geom_fwd(const struct geom *g);
vec3 geom_out(const struct geom *g);

/* atan2(y, x): for x > 0 (every pose's camber, toe, caster and kingpin
 * angle) as atan(y / x), the same angle to within an ulp of its own (the
 * quotient's rounding) at under half libm's cost of atan2. */
static inline double geom_atan2(double y, double x)
{
	return x > 0 ? atan(y / x) : atan2(y, x);
}

/* Camber and toe angles (deg) of a wheel's spin axis s, with fwd and out
 * those of geom_fwd and geom_out: the solver keeps those of the design's
 * own axis (struct rig), and every pose reports its change from them. */
static inline double geom_camber_at(double sz, double hs) /* hs: |s| in the ground plane */
{
	return geom_atan2(-sz, hs) * (180.0 / M_PI);
}
static inline double geom_camber_of(vec3 s)
{
	return geom_camber_at(s.z, sqrt(s.x * s.x + s.y * s.y));
}
static inline double geom_toe_of(vec3 fwd, vec3 out, vec3 s)
{
	return geom_atan2(v3_dot(s, fwd), v3_dot(s, out)) * (180.0 / M_PI);
}

/* The same design with every point mirrored in the plane y = centre_y
 * (the vehicle centre plane): the other wheel of the axle, in the same
 * hard-point frame. */
void geom_mirror(const struct geom *src, double centre_y, struct geom *dst);

/* The first coordinate of a defined point whose magnitude is not within
 * limit (or is not a number): 1 with *pt and *axis set, else 0. */
int geom_out_of_range(const struct geom *g, double limit, int *pt, int *axis);

#endif
