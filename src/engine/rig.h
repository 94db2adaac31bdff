/* rig.h - the solver's value types: the status of a pose, the design
 * prepared for solving (rig), the solved chain and pose, the warm start.
 * Types only, shared by the solver's entry points (solve.h), the topology
 * registry (kind.h) and the kinds' solvers (arm.h). */
#ifndef HP_RIG_H
#define HP_RIG_H

#include "geom.h"
#include "vehicle.h"

struct kind;

enum solve_status {
	SOLVE_OK,
	SOLVE_BAD_INPUT,   /* NaN, inf or absurd travel/rack */
	SOLVE_BAD_GEOM,    /* the design itself cannot be prepared */
	SOLVE_TIE_ROD,     /* the tie rod cannot close */
	SOLVE_STRUT,       /* the strut cannot assemble */
	SOLVE_UPPER_ARM,   /* the upper arm cannot reach the upright */
	SOLVE_LOCKUP,      /* travel beyond the lock-up of the branch */
	SOLVE_SINGULAR,    /* the mechanism is at a singular (dead) position */
	SOLVE_NO_CONVERGE, /* the root-find did not converge */
	SOLVE_CHECK,       /* the solved pose failed its own constraint check */
	SOLVE_STROKE,      /* solved, but a strut or spring/damper is past a length limit */
	SOLVE_JOINT,       /* solved, but a ball joint is past its working-angle limit */
	SOLVE_NO_RACK,     /* rack travel asked of an axle without a rack */
	SOLVE_NSTATUS
};

struct rig;

/* The kinematic chain at one pose: every moving point, the upright
 * rotation from design, and the derivatives along the mechanism's path
 * with respect to its parameter: the lower-arm angle theta for the arm
 * family (arm.h) and the swing arms (swing.h), the wheel travel itself
 * for the five-link (dTz = 1).  theta is the lower arm's angle about D-E
 * where the kind has that arm (rig.arm), else NaN. */
struct chain {
	double theta, ct, st; /* and its cosine and sine */
	double dtheta;   /* d theta / d parameter: 1 where theta is the parameter (arm family, swing arms) */
	vec3 A, dA;      /* the upright's reference point (rig.a0 at design) and d/dparameter */
	vec3 Q;          /* upper steering-axis point: C0 (strut), C (wishbone), the axis's nearest C2 (five-link) */
	vec3 ax;         /* a point of the steering axis: A, or the five-link's virtual lower joint's */
	vec3 k;          /* unit steering axis, ax towards Q; NaN for an axle that cannot steer at all */
	mat3 Mc;         /* upright rotation before the tie-rod closure */
	mat3 M;          /* upright rotation from design */
	vec3 B0;         /* tie-rod inner point, moved with the rack */
	vec3 B, C, P, spin, T;
	vec3 omega;      /* upright angular velocity per unit parameter */
	vec3 dT;         /* d(contact patch)/dparameter */
	double dTz;      /* its z component */
	double strut, dstrut; /* strut length C->C0 and d/dtheta (strut only) */
	vec3 n;          /* unit, wheel centre towards the contact patch */
	double mlen;     /* the length n was scaled from (arm.c, place_patch) */
};

struct rig_mac { vec3 u, e1; double d, sig_s, sig_c; };
/* The five-link (kind-fivelink.c): link i joins body point body[i] to the
 * upright point up[i] (from A at design); link 4 is the tie rod (its body
 * end B0 moves with the rack) or the fixed toe link.  The lower links are
 * 0 and 1, the upper 2 and 3; a pair that shares its upright joint is
 * paired (A2 or C2 not given). */
#define ML_LINKS 5
struct rig_ml {
	vec3 body[ML_LINKS], up[ML_LINKS];
	double len[ML_LINKS], len2[ML_LINKS], ilen[ML_LINKS]; /* each length, its square, 1 / it */
	int at[ML_LINKS];                      /* the upright joint's point: PT_A, PT_C, PT_B, else PT_COUNT */
	int paired_lower, paired_upper;
	double scale;                          /* mm: the rotation unknowns' scale */
	mat3 frame0;                           /* the upright's frame of A, C, P at design */
	vec3 tA, wt, tA_r, wr;                 /* the velocity state at design: per mm of travel, of rack */
};
/* The swing arms (swing.h): the upright is the arm, turning about the
 * axis through o along unit a. */
struct rig_sw { vec3 o, a; };
/* Per kind; the lengths and unit vectors that every pose needs are kept
 * here, computed once, not per pose. */
struct rig_dw {
	vec3 n, Cc, r1, r2;
	vec3 ubC;                 /* unit A->C at design */
	double lac2, lac;         /* |A C| squared, and itself */
	double r1sq, r1len;       /* |r1| squared, and itself */
	int sig;
};

/* The joints and limits a rig checks at every pose (joint.c): the stud
 * axes and their angles from the links at design, the lower arm's foot
 * of A on D-E, and whether any limit is set at all. */
struct rig_joints {
	unsigned defined;          /* bit per joint_id the design has */
	vec3 s0[JT_COUNT];         /* unit stud axis at design */
	double beta0[JT_COUNT];    /* its angle from the link at design, rad */
	vec3 footA;                /* A's foot on the axis D-E */
	int limited;               /* some limit is set: check every pose */
};

struct rig {
	struct geom g;
	struct vehicle veh;         /* the car: centre plane, CG, brakes (vehicle.h) */
	const struct kind *kind;    /* the registry entry (kind.h) */
	vec3 uDE, A0, rA1, rA2;     /* A(theta) = A0 + cos rA1 + sin rA2 (where rig.arm) */
	vec3 a0;                    /* the chain's reference point A at design */
	int arm;                    /* 1: a lower arm turns about D-E by the chain's theta */
	int steers;                 /* 1: the rack moves B0; 0: rack travel is refused */
	vec3 bB, bC, bP, spin0;     /* body vectors from A at design; spin axis */
	vec3 T0;                    /* design contact patch */
	double l_tie2, l_tie;       /* tie-rod length squared, and itself */
	int sig_tie;
	double k0;                  /* dTz/dtheta at design */
	double dAD, dAE;            /* lower-arm link lengths */
	vec3 fwd, out;              /* vehicle directions in the hard-point frame */
	double camber_s0, toe_s0;   /* geom_camber_of and geom_toe_of spin0 */
	double reach;               /* farthest the upright's points and patch are from A */
	struct rig_joints jt;       /* joint angles and limits (joint.h) */
	unsigned charac_also;       /* characteristic groups (charac.h) every pose computes
	                             * besides those asked: 0, but CM_ALL where a test
	                             * checks that asking less changes no value */
	union { struct rig_mac mac; struct rig_dw dw; struct rig_ml ml; struct rig_sw sw; } u;
};

/* Which limit a pose is past (joint.h, enum limit_id), for SOLVE_STROKE
 * and SOLVE_JOINT: its id, the value and the limit. */
struct limit_hit { int id; double value, limit; };

struct pose {
	enum solve_status status;
	struct limit_hit hit;      /* SOLVE_STROKE, SOLVE_JOINT: which limit */
	double travel, rack;
	struct chain c;
};

/* The five-link's warm start (kind-fivelink.c): three upright points
 * (A, C, P) and their velocities per mm of travel at the last three
 * solutions at one rack, and per mm of rack at the last; and the same
 * at the first solution at the last rack, where a grid's next row
 * starts. */
#define ML_WARM 3
struct ml_warm {
	int valid;                   /* solutions at this rack: 0 to ML_WARM */
	double travel[ML_WARM], rack; /* [0] the last, [1] the one before, ... */
	vec3 x[ML_WARM][3], v[ML_WARM][3], vr[3];
	int row;                     /* the row start is set */
	double row_travel, row_rack;
	vec3 row_x[3], row_v[3], row_vr[3];
};

/* Carries the last solutions along a sweep; zero it to start cold. */
struct solve_warm {
	int valid;         /* 1: the last solution; 2: and the one before; 3: and one more */
	double theta, travel, rack, slope; /* slope: dtheta/dtravel there */
	double theta2, travel2, slope2;    /* the solution before it */
	double travel3;                    /* and the one before that */
	vec3 omega, omega2, omega3;        /* the upright's angular velocity at the three */
	struct ml_warm ml;                 /* the five-link's */
};

#endif
