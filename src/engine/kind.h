/* kind.h - the topology registry: one entry per kind of suspension.
 *
 * An entry holds everything the program knows about a topology: its name
 * and aliases, the hard points it uses and requires with their summaries,
 * its checks, its mobility count and its solver.  The solver is either the
 * kind's own (prepare, solve) or the shared arm + upright family (arm.h),
 * which then calls the kind's upright closure.  The list of kinds is
 * kind-list.h; every other file asks the registry.  No I/O. */
#ifndef HP_KIND_H
#define HP_KIND_H

#include "rig.h"

struct equiv_ctx;
struct load_upper;
struct loads;
struct sketch;

/* A rod of the kind with a ball joint at each end: from hard point a to
 * b, or to alt where the design does not give b (the five-link's links
 * paired at A and C).  A list ends with a NULL name. */
struct kind_link { const char *name; enum geom_pt a, b, alt; };

struct kind {
	const char *name;              /* "macpherson": type, save files, help topic */
	const char *const *aliases;    /* other accepted names, NULL-terminated */
	const char *title;             /* "MacPherson strut": its name in prose (--help) */
	const char *summary;           /* one line for statics */
	int bodies, revolute, prismatic, universal, spherical; /* eq. 3-2 */
	unsigned used, required;       /* bit masks over enum geom_pt */
	unsigned chassis;              /* the pivots on the body, of those used */
	unsigned own;                  /* its own points; the rest are shared (equiv.h) */
	const char *point_summary[PT_COUNT]; /* NULL: the common accessory summary */
	enum geom_pt axis_top;         /* the point reports name as the axis top; KIND_NO_AXIS: none */
	int steers;                    /* 1: a tie rod on the rack, so it can steer (a front axle) */
	const struct kind_link *links; /* its rods, for statics; NULL: the arm family's lines */
	/* Checks beyond "required points defined, finite, radius > 0":
	 * NULL if fine, else a static one-line reason. */
	const char *(*check)(const struct geom *g);

	/* The pose solve.  prepare fills the rig after the common part
	 * (g, kind, fwd, out) and sets *why on failure; solve solves one
	 * pose of a valid input and checks it (solve.h, solve_pose). */
	enum solve_status (*prepare)(struct rig *r, const char **why);
	enum solve_status (*solve)(const struct rig *r, double travel, double rack,
	                           struct solve_warm *warm, struct pose *out);

	/* Hooks of the arm + upright family (arm.h); unused by a kind that
	 * brings its own solve. */
	enum solve_status (*setup)(struct rig *r, const char **why);
	/* Given c->A, place the steering axis (c->k, c->Q) and c->Mc. */
	enum solve_status (*upright)(const struct rig *r, struct chain *c);
	/* Two velocity-constraint rows: row[i] . omega = rhs[i]. */
	void (*rows)(const struct rig *r, const struct chain *c, vec3 row[2], double rhs[2]);
	/* d(c->strut)/dtheta at c->strut, A and dA (NULL: no strut, NaN). */
	double (*strut_rate)(const struct rig *r, const struct chain *c);
	/* Largest residual (mm) of the kind's own joint constraints. */
	double (*residual)(const struct rig *r, const struct chain *c);
	int top_on_upright;            /* c->Q moves with the upright */
	/* The plane (normal n through q) the upper link holds its joint on
	 * the upright in at pose c: the second FVIC construction of
	 * velocity.c, with the lower arm D-E-A.  0 (or NULL) if the design
	 * has no such arms. */
	int (*upper_plane)(const struct rig *r, const struct chain *c, vec3 *n, vec3 *q);

	/* The ball joints it has (bit per enum joint_id, joint.h), besides
	 * the accessories'; and its upper arm's pivot axis (a point and the
	 * unit direction; NULL: no upper arm), which the upper ball joint's
	 * angle turns about. */
	unsigned joints;
	void (*upper_axis)(const struct rig *r, vec3 *o, vec3 *n);

	/* The loads (loads.h): the upper link's two unit forces on the
	 * upright at pose c, and its own spring line if it has one; then
	 * the upper link's members and joints (and a strut's side load)
	 * from the sizes x of those two forces and the spring's force,
	 * into out. */
	void (*upper_loads)(const struct rig *r, const struct chain *c, struct load_upper *u);
	void (*upper_result)(const struct rig *r, const struct chain *c, const struct load_upper *u,
	                     const double x[2], double spring, int own_spring, struct loads *out);
	/* The lower legs' two unit forces on the upright and where they act
	 * (NULL: A-D and A-E at A, the lower arm's): the five-link's rods
	 * D-A and E-A2.  Where they act at two points the members' system
	 * is solved whole (loads.c). */
	void (*lower_loads)(const struct rig *r, const struct chain *c, struct load_upper *u);
	/* The wheel carrier is one arm on a body axis (the swing arms): the
	 * loads go through its bearings, not six members (loads-pivot.c). */
	int pivot;

	/* Place this kind's own points in dst (which has the shared ones) so
	 * that its design has the velocity state and steering axis of x
	 * (equiv.h).  NULL, or a static reason. */
	const char *(*equiv)(const struct equiv_ctx *x, struct geom *dst);

	/* Add the kind's own bodies (the strut, the upper arm) at chain c to
	 * a sketch whose points are placed (sketch.h, sketch_add).  NULL: the
	 * kind has none beyond the shared ones. */
	void (*sketch)(const struct rig *r, const struct chain *c, struct sketch *s);
};

/* The accessories' points (geom.h): every kind uses them, none requires
 * them, and the solve never reads them; `show points` lists them only
 * when defined.  Their summaries are common to the kinds (kind.c). */
#define KIND_ACCESSORY_POINTS ((1u << PT_L) | (1u << PT_L0) | (1u << PT_K) | (1u << PT_S) | \
                               (1u << PT_S0))
/* axis_top of a kind with no steering axis (an arm rigid with the wheel). */
#define KIND_NO_AXIS PT_COUNT

/* The body-side accessory points, for a kind's chassis mask. */
#define KIND_ACCESSORY_CHASSIS ((1u << PT_K) | (1u << PT_S0))

#define KIND(e, v) extern const struct kind v;
#include "kind-list.h"
#undef KIND

/* The entry of kind k (never NULL: an unknown kind gives the first). */
const struct kind *kind_get(enum geom_kind k);
const char *kind_name(enum geom_kind k);
/* By name or alias, ignoring case; -1 if unknown. */
int kind_find(const char *name);
/* "macpherson or wishbone": the names, for messages. */
const char *kind_list(void);

int kind_uses(enum geom_kind k, int pt);
int kind_requires(enum geom_kind k, int pt);
/* 1 if pt is one of the accessories' points (KIND_ACCESSORY_POINTS). */
int kind_accessory(int pt);
const char *kind_point_summary(enum geom_kind k, int pt);
/* The points kind k uses and can do without, as "F and G" (for messages). */
const char *kind_optional_list(enum geom_kind k);

/* Check the design can be solved at all: the points its kind needs,
 * finite values, a wheel, and the kind's own checks.  NULL if fine, else
 * a static one-line reason. */
const char *kind_check(const struct geom *g);

/* Kind k fits the axle of a design of kind `of`: every kind fits a rear
 * axle (an axle of a kind that does not steer); a front axle needs a
 * rack (kind.h, .steers). */
int kind_fits(enum geom_kind k, enum geom_kind of);

/* The topology `compare topology` and `plot ... with topology` set
 * beside kind k: the first other one in registry order that fits its
 * axle and can be built as an equivalent; k itself when there is none.
 * kind_next: the same after k in cyclic order (the TUI's t key). */
enum geom_kind kind_other(enum geom_kind k);
enum geom_kind kind_next(enum geom_kind k);

/* The length of link l at design (mm); NaN where an end is missing. */
double kind_link_length(const struct geom *g, const struct kind_link *l);

/* Mechanism degrees of freedom by Grubler's count (thesis eq. 3-2). */
int kind_dof(const struct kind *k);

#endif
