/* charac.h - the characteristics of a solved pose, and their descriptors.
 *
 * One table names every characteristic with its unit, definition and
 * group; the CSV header, `show pose`, plots and the cost all read it.  A
 * pose computes the groups its consumer asks for (a charac_mask), and
 * leaves every other value NaN.  Signs follow ISO 8855 / DIN 70000
 * (DESIGN.md section 5).  No I/O. */
#ifndef HP_CHARAC_H
#define HP_CHARAC_H

#include <stddef.h>

#include "arb.h"
#include "solve.h"
#include "velocity.h"

enum charac_id {
	CH_TRAVEL, CH_RACK, CH_CAMBER, CH_TOE, CH_STEER, CH_TRACK, CH_CASTER,
	CH_KPI, CH_SCRUB, CH_TRAIL, CH_HUB_TRAIL, CH_SPINDLE_OFFSET, CH_NORMAL_TRAIL, CH_WC_X, CH_WC_Y, CH_WC_Z, CH_STRUT,
	CH_STRUT_RATIO, CH_WHEELBASE, CH_THETA,
	CH_FVIC_Y, CH_FVIC_Z, CH_FVSA, CH_SVIC_X, CH_SVIC_Z, CH_SVSA,
	CH_RC_HEIGHT, CH_RC_LATERAL, CH_ANTI_DIVE, CH_ANTI_LIFT,
	CH_ARM_FVIC_Y, CH_ARM_FVIC_Z, CH_ARM_RC_HEIGHT,
	CH_ARB_DZ, CH_ARB_DZ_RATIO, CH_ARB_TWIST_EQ, CH_ARB_TWIST, CH_ARB_TWIST_RATE, CH_ARB_LINK,
	CH_SPRING, CH_SPRING_RATIO, CH_WHEEL_RATE, CH_COUNT
};

/* The groups of characteristics, computed together and on request: each
 * characteristic belongs to one (charac_info's group), and each group is
 * a row of the group table (charac_group) with what it needs and its
 * compute function.  DESIGN.md, "Adding a group of characteristics". */
enum charac_group {
	CG_POSE,      /* travel and rack: every pose has them */
	CG_WHEEL,     /* camber, toe, steer, track, wheel centre, arm, strut */
	CG_AXIS,      /* the steering axis: caster, kpi, scrub, trail */
	CG_OFFSETS,   /* its offsets at the wheel centre, trail normal to it */
	CG_VELOCITY,  /* instant centres, swing arms, anti-dive, anti-lift */
	CG_PAIR,      /* the roll centre: this wheel's line with the other's */
	CG_ACCESSORY, /* the anti-roll bar and the spring/damper */
	CG_COUNT
};

/* A set of groups: bit g is group g. */
typedef unsigned charac_mask;
#define CM(g) ((charac_mask)1 << (g))
#define CM_ALL ((charac_mask)((1u << CG_COUNT) - 1))
_Static_assert(CG_COUNT <= 16, "a charac_mask holds every group");

struct charac {
	double v[CH_COUNT];       /* NaN where not applicable, not solved or not asked */
	enum solve_status status;
	struct limit_hit hit;     /* SOLVE_STROKE, SOLVE_JOINT: the limit (joint.h) */
	charac_mask mask;         /* the groups computed (asked, with what they need) */
	/* front-view roll-centre lines of this wheel (velocity.h): from the
	 * velocity state, and by the arm planes (wishbone; du = dv = 0 else);
	 * set only with CG_VELOCITY in mask */
	struct vline rc, rc_arm;
};

/* Where a characteristic appears besides the CSV (which has them all)
 * and `solve` / `show pose`: charac_info's flags.  Every such list is
 * made from the table by charac_list, never written out. */
enum {
	CF_TABLE = 1 << 0,     /* a column of the printed sweep table */
	CF_TUI = 1 << 1,       /* a curve the TUI's plot panel cycles through */
	CF_PLOT = 1 << 2,      /* plot Y [vs X] takes it (and completes it) */
	CF_COST = 1 << 3,      /* can carry a weight in the cost (weight, desired) */
	CF_CONSTRAIN = 1 << 4, /* its value at design is a constraint operand (a metric) */
	/* rows of `compare` (compare.c): */
	CF_CMP_DESIGN = 1 << 5, /* its value at design */
	CF_CMP_TRAVEL = 1 << 6, /* its min and max over wheel travel at rack 0 */
	CF_CMP_RACK = 1 << 7,   /* its min and max over rack travel at travel 0 */
	CF_CMP_ALL = CF_CMP_DESIGN | CF_CMP_TRAVEL | CF_CMP_RACK,
	/* the equivalent topology (equiv.h) has the same value at design:
	 * a row of `compare topology`, checked by tests/test-equiv */
	CF_EQUIV = 1 << 8,
};

struct charac_info {
	const char *name;   /* short name: "camber" */
	const char *unit;   /* "deg", "mm", "" */
	const char *column; /* CSV column: "camber_deg" */
	const char *summary;
	enum charac_group group;
	unsigned flags;     /* CF_* */
	const char *needs;  /* what it needs besides a solved pose, for "not
	                     * defined" messages: "a MacPherson strut"; NULL:
	                     * every solved pose has it */
};

const struct charac_info *charac_info(int id);

/* A row of the group table: its name, what it holds, the groups it reads
 * (computed before it: needs has only lower bits), and how it computes
 * its characteristics of a solved pose into out->v (NULL for CG_POSE,
 * which charac_compute fills itself). */
struct charac_group_info {
	const char *name;
	const char *summary;
	charac_mask needs;
	void (*compute)(const struct rig *r, const struct pose *p, struct charac *out);
};
const struct charac_group_info *charac_group(int g); /* NULL if out of range */

/* m with every group its groups need (and CG_POSE). */
charac_mask charac_mask_close(charac_mask m);
/* The groups characteristic id needs; those of every characteristic whose
 * flags include every bit of flag; those of the n ids. */
charac_mask charac_mask_of(int id);
charac_mask charac_mask_flag(unsigned flag);
charac_mask charac_mask_ids(const int *ids, int n);
/* 1 if c's groups hold characteristic id. */
int charac_has(const struct charac *c, int id);
/* The ids whose flags include every bit of flag, in table order, into
 * ids[CH_COUNT].  Returns how many. */
int charac_list(unsigned flag, int ids[CH_COUNT]);
/* The characteristic in words, for axis labels: "roll-centre height". */
const char *charac_label(int id);
/* Find by short name or CSV column name, ignoring case; -1 if unknown. */
int charac_find(const char *name);

/* Offer the characteristics with every bit of flag to a lookup in
 * progress (lookup.h): each name, and its CSV column as an alias, so that
 * a caller can mix them with words of its own.  Start the lookup on
 * charac_key(word) so that '-' is typed for '_' (rc-height). */
struct lookup;
void charac_offer(struct lookup *l, unsigned flag);
const char *charac_key(const char *word, char *buf, size_t size);

/* The characteristics of the groups in want (with what they need) of
 * pose p of rig r; every other value is NaN.  A failed pose gives its
 * status and NaN for everything but travel and rack.  The roll centre
 * (CG_PAIR) needs the other wheel too: at rack 0 that is this pose's
 * mirror image, and charac_compute fills it; elsewhere it is left NaN for
 * charac_pair. */
void charac_compute(const struct rig *r, const struct pose *p, charac_mask want, struct charac *out);

/* The roll centre (and arm-line roll centre) of c from the other wheel:
 * other is that wheel's own characteristics (solved on the mirrored rig,
 * at its own travel), or mirror_of is this wheel's at the same travel and
 * the opposite rack, whose mirror image the other wheel is.  Give one of
 * the two; it needs CG_VELOCITY.  NaN if either pose failed; nothing if
 * c was not asked for CG_PAIR. */
void charac_pair(const struct rig *r, struct charac *c, const struct charac *other,
                 const struct charac *mirror_of);

/* The anti-roll bar of c's wheel (arb_dz .. arb_link), for arb.h. */
void charac_arb(const struct charac *c, struct arb_wheel *w);

/* Why pose c failed, one line: for a limit (SOLVE_STROKE, SOLVE_JOINT)
 * the limit and the value past it (joint.h, limit_text) in buf, else the
 * status's reason (solve_reason).  "solved" for a solved pose. */
const char *charac_reason(const struct charac *c, char *buf, size_t size);

/* Solve one pose with the groups of want: charac_compute, and for rack
 * not 0 with CG_PAIR asked, the pose at the opposite rack for the roll
 * centre.  warm may be NULL.  Returns the pose's status. */
enum solve_status charac_solve(const struct rig *r, double travel, double rack, charac_mask want,
                               struct solve_warm *warm, struct pose *p, struct charac *out);

#endif
