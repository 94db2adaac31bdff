/* metric.h - the named scalar metrics of a design, and their evaluation.
 *
 * One table names every metric a study reports, a constraint compares or
 * an optimizer objective minimises: its name (as typed: "toe-range"), its
 * CSV column, its unit and its definition.  metric_eval computes any set
 * of them for a design, solving only what that set needs (the travel
 * sweep, the design pose, full lock, the cost grid).  Signs follow the
 * characteristics (charac.h).  No I/O. */
#ifndef HP_METRIC_H
#define HP_METRIC_H

struct design;
struct steer_rig;

enum metric_id {
	MT_TOE_BUMP, MT_TOE_REBOUND, MT_TOE_RANGE,
	MT_CAMBER_CHANGE, MT_CAMBER_GAIN, MT_TRACK_RANGE,
	MT_CASTER, MT_KPI, MT_SCRUB, MT_TRAIL,
	MT_RC_HEIGHT, MT_RC_MIGRATION, MT_ANTI_DIVE, MT_ANTI_LIFT, MT_ROLL_CAMBER, MT_ROLL_STEER,
	MT_ACKERMANN, MT_STEER_ERROR, MT_COST,
	MT_ARB_DZ_RATIO, MT_ARB_DTWIST, MT_ARB_RATIO_EQ, MT_ARB_RATIO, MT_ARB_ROLL_K_EQ, MT_ARB_ROLL_K,
	MT_SPRING_RATIO, MT_WHEEL_RATE,
	MT_SIDE_LOAD, MT_SIDE_OFFSET, MT_MAX_JOINT, MT_MAX_MEMBER, MT_JACKING,
	MT_COUNT
};

/* What a metric needs solved (metric_info's needs, bits). */
enum {
	MN_DESIGN = 1 << 0,  /* the design pose (travel 0, rack 0) */
	MN_SWEEP = 1 << 1,   /* the design's travel sweep at rack 0 */
	MN_LOCK = 1 << 2,    /* both wheels at full left lock */
	MN_COST = 1 << 3,    /* the cost grid */
};

/* How a metric is made of its characteristic (metric_info's how). */
enum metric_how {
	MH_CODE,   /* computed by metric.c from its poses */
	MH_DESIGN, /* the characteristic's value at the design pose */
	MH_RANGE,  /* its largest minus smallest value over the travel sweep */
};

struct metric_info {
	const char *name;    /* "toe-range" */
	const char *unit;    /* "deg", "mm", "deg/mm", "%", "" */
	const char *column;  /* CSV column: "toe_range_deg" */
	const char *summary; /* the definition, one line */
	unsigned needs;      /* MN_*: the poses solved */
	int ch;              /* the characteristic (charac.h) it is made of: its
	                      * group is what those poses compute; 0 (travel) for
	                      * none */
	enum metric_how how;
};

/* A set of metrics: bit i is metric i. */
typedef unsigned long metric_set;
#define METRIC_BIT(id) (1ul << (id))
/* The accessories' metrics (anti-roll bar, spring/damper) and the
 * loads': defined only for a design with their points (a wishbone's loads
 * need its spring), so asked for by name, and not in METRIC_ALL, the set
 * every design has (`metrics`, `all`, the studies' default). */
#define METRIC_LOADS (((1ul << MT_COUNT) - 1) & ~((1ul << MT_SIDE_LOAD) - 1))
#define METRIC_ACCESSORY (((1ul << MT_SIDE_LOAD) - 1) & ~((1ul << MT_ARB_DZ_RATIO) - 1))
#define METRIC_ALL (((1ul << MT_COUNT) - 1) & ~METRIC_ACCESSORY & ~METRIC_LOADS)

const struct metric_info *metric_info(int id); /* NULL if out of range */
/* By name, CSV column or alias, ignoring case; -1 if unknown. */
int metric_find(const char *name);
/* Alias i (from 0) and its metric, or NULL past the last. */
const char *metric_alias(int i, int *id);

/* The metrics of want for design d into out[MT_COUNT]; the others are
 * left alone.  A metric that cannot be computed (the design, a sweep pose
 * or full lock cannot be solved) is NaN.  Returns the number of wanted
 * metrics that are NaN; *why (if not NULL) gets a static reason for the
 * first of them. */
int metric_eval(const struct design *d, metric_set want, double out[MT_COUNT],
                const char **why);
/* A range metric (toe-range, track-range, rc-migration: the largest minus
 * the smallest of a characteristic over the travel sweep) is non-smooth;
 * an optimizer minimises it through the values themselves.  metric_is_range
 * says whether id is one; metric_range_values puts the values over the
 * design's travel sweep into y and returns their number, or -1 (id is no
 * range metric, more than max poses, a pose cannot be solved). */
int metric_is_range(int id);
int metric_range_values(const struct design *d, const struct steer_rig *sr, int id, double *y, int max);

/* The same over the rig sr prepared from d (steer_setup). */
int metric_eval_rig(const struct design *d, const struct steer_rig *sr, metric_set want,
                    double out[MT_COUNT], const char **why);

#endif
