/* loads.h - static loads at a solved pose: what every link, joint and
 * mount carries under a load case, the jacking force, the force-based
 * roll centre and the force-based anti-dive and anti-lift.
 *
 * The suspension is massless and at rest.  The upright (with the wheel)
 * is held by six members whose forces a 6 x 6 linear system gives: the
 * two legs of the lower arm (A-D, A-E), the upper link's two forces (the
 * upper arm's legs C-F, C-G, or the two in-plane forces of a single
 * upper-arm axis, or the strut rod's force across its axis at C0), the
 * tie rod and the spring, which holds the wheel's one freedom at fixed
 * rack.  The anti-roll bar's drop link carries the bar's torque, which
 * follows from the difference of the two wheels' loads (loads-axle.c);
 * it enters the system as a known force.  An arm that carries the spring
 * or the drop link turns about its pivot axis under them: the force
 * across the plane of its legs that A then takes balances it.
 *
 * Every force is in N, in the hard-point frame; tension is positive.  A
 * joint's force is the one the part nearer the wheel puts on the part
 * nearer the body (the upright on the arm at A, the tie rod on the rack
 * at B0, the arm on the body at D).  Moments are in N.m.  Loads are given
 * in the tyre's ISO 8855 axes (x along the wheel's heading, y left, z up).  Each solve
 * checks its own equilibrium and says why when the members cannot hold
 * the upright; no value it gives is a NaN it did not mean (NaN: the
 * design has no such member).  No I/O. */
#ifndef HP_LOADS_H
#define HP_LOADS_H

#include "rig.h"

#define LOAD_G 9.80665 /* m/s^2, standard gravity */

enum load_at { LOAD_AT_CONTACT, LOAD_AT_CENTRE };

/* A load on one wheel: a force, an aligning moment, where it acts.  The
 * tyre's axes (ISO 8855): x along the wheel's heading on the road, y
 * across it to the left, z up; at zero steer and toe the vehicle's. */
struct load_wheel {
	double fx, fy, fz;  /* N: x braking (-) or driving (+), y lateral, z vertical */
	double mz;          /* N.m about the vertical, + turning left */
	enum load_at at;    /* at the contact patch or at the wheel centre */
};

/* A load case: the modelled wheel's load and the other front wheel's. */
struct load_pair {
	struct load_wheel mod, other;
};

/* The user's own cases (the case command): both wheels carry the same
 * load in their tyre axes. */
#define LOAD_NAME_MAX 24
#define LOAD_USER_MAX 16
struct load_case {
	char name[LOAD_NAME_MAX];
	struct load_wheel w;
};

/* The settings of the standard cases, and the user's cases. */
struct load_spec {
	double bump;              /* bump: multiple of the static corner load */
	double brake;             /* braking deceleration, g */
	double drive;             /* traction acceleration, g */
	double corner;            /* cornering lateral acceleration, g */
	double combined;          /* braking in a turn: deceleration and lateral acceleration, g each */
	double impact_x, impact_z; /* pothole at the wheel centre: rearward and upward force,
	                            * multiples of the static corner load */
	int n;                    /* user cases */
	struct load_case user[LOAD_USER_MAX];
};

void loads_spec_init(struct load_spec *s);

/* The cases: the standard ones (built from the vehicle data), then the
 * user's, ids 0 .. loads_case_count(s) - 1. */
#define LOAD_STANDARD 9
int loads_case_count(const struct load_spec *s);
const char *loads_case_name(const struct load_spec *s, int id);
const char *loads_case_summary(const struct load_spec *s, int id);
/* By name, ignoring case; -1 if none. */
int loads_case_find(const struct load_spec *s, const char *name);
/* Both wheels' loads of case id for the car v and the wheel of g (its
 * side says which way is inward).  NULL, or a static reason. */
const char *loads_case_pair(const struct load_spec *s, const struct vehicle *v,
                            const struct geom *g, int id, struct load_pair *out);
/* The static load of one front wheel, N: the car's mass on the front
 * axle (rear-cg / wheelbase), halved. */
double loads_corner_static(const struct vehicle *v);

/* A user case: NULL if name and w may be one, else a static reason. */
const char *loads_case_check(const char *name, const struct load_wheel *w);
/* Add the case (or replace the one of that name): 0, or -1 when the
 * table is full.  Delete by name: 0, or -1 if there is none. */
int loads_case_set(struct load_spec *s, const char *name, const struct load_wheel *w);
int loads_case_delete(struct load_spec *s, const char *name);

/* The two-force members (axial force, tension +) and the joints. */
enum load_member {
	LM_LEG_AD, LM_LEG_AE, LM_LEG_CF, LM_LEG_CG, LM_TIE_ROD, LM_SPRING, LM_DROP_LINK, LM_COUNT
};
enum load_joint {
	LJ_A, LJ_B, LJ_C, LJ_D, LJ_E, LJ_F, LJ_G, LJ_UPPER, LJ_B0, LJ_C0, LJ_S0, LJ_K, LJ_COUNT
};
struct load_name {
	const char *name;    /* "tie-rod", "A" */
	const char *column;  /* CSV column: "tie_rod_n", "joint_a_n" */
	const char *summary;
};
const struct load_name *loads_member_info(int id);
const struct load_name *loads_joint_info(int id);

enum load_status {
	LOAD_OK,
	LOAD_BAD_POSE,   /* the pose is not solved */
	LOAD_NO_SPRING,  /* nothing holds the wheel's travel */
	LOAD_SINGULAR,   /* the members cannot hold the upright here */
	LOAD_CHECK,      /* the equilibrium did not close to 1e-9 of the load */
	LOAD_NSTATUS
};
const char *loads_code(enum load_status s);

/* One wheel's loads under one case. */
struct loads {
	enum load_status status;
	const char *why;            /* a static line when not OK */
	double member[LM_COUNT];    /* N, tension +; NaN: no such member */
	vec3 joint[LJ_COUNT];       /* N (see above); NaN: no such joint */
	vec3 upper_moment;          /* N.m about C0: a single upper-arm axis's moment (NaN else) */
	double rack;                /* N: this tie rod's force on the rack along +y */
	double wheel_load;          /* N: the vertical contact load alone that needs the spring's force */
	double wheel_torque;        /* N.m about the spin axis, + as braking: what the brake or shaft holds */
	int shaft;                  /* 1: the drive shaft holds it (drive, or inboard brakes) */
	double jacking;             /* N: the body's vertical force through the links from the
	                             * lateral force alone, + up */
	vec3 pivot_moment;          /* N.m: a swing arm's bearing moment on the body about D
	                             * (the trailing arm's one pivot); NaN else */
	/* The MacPherson strut's rod (NaN for other kinds): */
	vec3 side;                  /* N: the rod's force on the upright, across the strut axis */
	double side_load;           /* N: |side|, which the rod guide and piston carry */
	double bending;             /* N.m: the rod's bending moment at the guide C */
};

/* The upper link of a kind at one pose (kind.h, upper_loads): the two
 * unit forces it can put on the upright and where they act, and the
 * kind's own spring line (a strut's coaxial spring) when S, S0 are not
 * given. */
struct load_upper {
	vec3 dir[2], at[2];
	int has_spring;
	vec3 spring_at, spring_dir; /* a point of the line on the upright; the pull of tension on it */
	int strut;                  /* the upper link is a rod across whose axis the side load runs */
};

/* A wrench about the frame's reference point (A at the pose): force, N;
 * moment, N.mm. */
struct load_wrench {
	vec3 f, m;
};

#define LOAD_N 6
#define LOAD_K 4 /* without the lower arm's legs, which act at A */

/* The linkage at one pose, factored once for every case. */
struct load_frame {
	enum load_status status;
	const char *why;
	const struct rig *r;
	const struct chain *c;        /* the pose's chain; must outlive the frame */
	vec3 vA, w;                   /* velocity state per mm of travel: A's and the upright's */
	vec3 fwd, left, sigma;        /* the tyre's x and y axes; the spin axis of forward rolling */
	double ls;                    /* mm: the moment rows' scale */
	struct load_wrench col[LOAD_N]; /* AD, AE, upper 0, upper 1, tie rod, spring */
	double jm[LOAD_N * LOAD_N];   /* their scaled rows: the check's */
	vec3 na;                      /* unit normal of the lower arm's legs' plane */
	double lu[LOAD_K * LOAD_K];   /* the factored system without the legs */
	int piv[LOAD_K];
	double lam[LOAD_K];           /* its K^-T e_spring: the spring's force is lam . r */
	int full;                     /* the legs act at two points (the five-link's): the whole J */
	double lu6[LOAD_N * LOAD_N];  /* J factored, when full */
	int piv6[LOAD_N];
	double lam6[LOAD_N];          /* J^-T e_spring, when full */
	struct load_upper lower;      /* the lower legs' forces and where they act */
	struct load_upper up;
	vec3 nA;                      /* D-E axis x (A - D): across the lower arm's plane */
	struct load_leg {             /* a point x of the lower arm and its legs x-D, x-E */
		vec3 e1, e2, n;       /* unit x - D, x - E; their cross product */
		double nn, c12, t;    /* |n|^2, e1 . e2, x's place along D-E (0 at D, 1 at E) */
	} leg_a, leg_s, leg_l;        /* at A, S and L */
	int spring_arm, spring_own;   /* S on the lower arm; the kind's own spring line */
	vec3 spring_at, spring_dir;   /* S at the pose and the pull of tension on it */
	double ratio;                 /* mm of spring length per mm of travel */
	double k_spring;              /* N/mm: the spring's rate at the wheel */
	int link, link_arm;           /* the drop link is defined; L on the lower arm */
	vec3 L, L0, link_dir;         /* the link's ends at the pose; the pull of tension on L */
	struct load_wrench link_col;  /* unit tension's wrench on the upright */
	double lever;                 /* mm: the bar torque per N of link tension */
	double dtheta;                /* rad/mm: the bar lever's turn per mm of travel */
	double x_link[LOAD_N];        /* the members' forces per N of link tension */
	double spring_per_n;          /* N of spring force per N of vertical contact load */
	double jack;                  /* N up on the body through the links per N of lateral force (tyre y) */
};

/* The frame of solved pose p of rig r (p and r must outlive it):
 * members, factors and the per-N responses.  Returns f->status. */
enum load_status loads_frame(const struct rig *r, const struct pose *p, struct load_frame *f);

/* The applied load of lw on the upright as a wrench, with the wheel's
 * torque about its spin axis and whether the shaft holds it. */
void loads_wrench(const struct load_frame *f, const struct load_wheel *lw, struct load_wrench *w,
                  double *torque, int *shaft);

/* One wheel under lw with the drop link at tension link_force (N; 0 when
 * the bar carries nothing), into out.  Returns out->status. */
enum load_status loads_wheel(const struct load_frame *f, const struct load_wheel *lw,
                             double link_force, struct loads *out);

/* The force-based anti-dive and anti-lift of frame f, %: the vertical
 * force through the links (the spring held) per N of braking force
 * (rearward at the contact patch, its torque held as the brakes say) and
 * of drive force (forward, through the shaft), against the load
 * transfer (vel_anti_pct's share, wheelbase and CG height).  Anti-lift
 * is NaN when the front axle is not driven. */
void loads_anti(const struct load_frame *f, double *dive, double *lift);

/* The spring's force for lw with the link slack, N: for the bar's share. */
double loads_spring_only(const struct load_frame *f, const struct load_wheel *lw);

/* The shift of the spring's line (mm, across it) that would cancel a
 * strut's side load under lw, into *offset: NULL, or a static reason. */
const char *loads_cancel(const struct load_frame *f, const struct load_wheel *lw, double link_force,
                         vec3 *offset);
/* Or the spring's line turned about its body end (S0, or C0 for the
 * coaxial spring): its unit direction from the upright towards that end,
 * into *dir.  NULL, or a static reason. */
const char *loads_cancel_tilt(const struct load_frame *f, const struct load_wheel *lw,
                              double link_force, vec3 *dir);

/* Both front wheels under one case at one pose (loads-axle.c).  The
 * other wheel is the mirror image of the modelled one at the opposite
 * rack (the rack moves both B0 the same way), so it is solved on the
 * modelled rig, mirrored: its load with fy and mz turned over. */
struct load_axle {
	enum load_status status;
	const char *why;
	struct loads wheel[2];     /* [0] the modelled wheel; [1] the other, as its mirror image */
	vec3 K;                    /* N: the bar on the body at K (NaN without the bar, or K on
	                            * the centre plane) */
	double rack;               /* N: both tie rods' force on the rack along +y */
	double wheel_torque;       /* N.m: the steering-wheel torque that holds it (no assist),
	                            * + turning the pinion the way that moves the rack along +y */
	double jacking;            /* N: both wheels' jacking forces, + lifting the body */
	double frc_height;         /* mm: where the resultant of the lateral and jacking forces
	                            * crosses the centre plane, above the ground line (NaN: no
	                            * lateral force) */
	double lines_height, lines_lateral; /* mm: where the wheels' jacking lines cross */
};

/* The loads of pair lp at the pose of frame mod, with mir the modelled
 * rig's frame at the opposite rack (mir == mod at rack 0); pinion: the
 * pinion radius, mm.  Returns out->status. */
enum load_status loads_axle(const struct load_frame *mod, const struct load_frame *mir,
                            const struct load_pair *lp, double pinion, struct load_axle *out);

/* A pose ready for loads: the modelled wheel at (travel, rack) and at the
 * opposite rack, and their frames.  It holds pointers into itself: keep
 * it where it was filled.  Returns the frames' status (the first bad). */
struct load_pose {
	struct pose p, q;
	struct load_frame fm, fo;
	const struct load_frame *mir; /* &fm at rack 0, else &fo */
};
enum load_status loads_pose(const struct rig *r, double travel, double rack,
                            struct solve_warm *warm, struct load_pose *lp);

/* The loads' metrics of design d at its design pose, on its modelled
 * wheel's rig r (loads-metric.c): the static side load (N) and the shift
 * of the spring's line that cancels it (mm), the largest ball-joint
 * force (A, B, C) and |axial force| over every case (N), and both wheels'
 * jacking force with this wheel outside the turn (corner-outer, N).  NaN
 * where not defined, with a static reason in why. */
struct design;
struct load_metrics {
	double side, offset, joint, member, jacking;
	const char *why;
};
void loads_metrics(const struct design *d, const struct rig *r, struct load_metrics *m);

#endif
