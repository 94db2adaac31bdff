/* cost.h - the weighted cost (thesis eqs. 5-1..5-8), evaluated over a
 * prepared steering rig (steer.h: the axle, its vehicle and target).
 *
 * The cost integrates, with the trapezoid rule over a grid of wheel travel
 * x rack travel from right to left full lock, the weighted squared errors of toe, camber, track, caster and KPI
 * against their desired curves, each cell weighted by its interval of the
 * weight grid (Tables 3, 6, 7), plus the weighted squared steering error
 * against the target (eq. 5-7).  The optimizer's problem (free
 * coordinates, bounds, constraints) is problem.h's; the cost of a design
 * value, which prepares the rig itself, is evaluate.h's.  No I/O. */
#ifndef HP_COST_H
#define HP_COST_H

#include <stddef.h>

#include "steer.h"
#include "sweep.h"

/* The characteristics the cost weighs.  The roll-centre height (issue
 * 11) weighs its change with travel at each rack node, like toe; its
 * weight is 0 by default, so the thesis's case studies are unchanged. */
enum cost_char { CC_TOE, CC_CAMBER, CC_TRACK, CC_CASTER, CC_KPI, CC_RC, CC_COUNT };
enum cost_form { FORM_SQUARES, FORM_LITERAL };
enum desired_kind { DESIRED_ZERO, DESIRED_GAIN, DESIRED_TABLE };

#define DESIRED_MAX 32

struct desired {
	enum desired_kind kind;
	double gain;                 /* per mm of travel */
	int n;                       /* table points, travel ascending */
	double t[DESIRED_MAX], v[DESIRED_MAX];
};

/* The most travel or rack nodes of one cost grid (the cost-nodes setting's
 * upper bound is tied to it). */
#define COST_GRID_MAX 256

struct cost_spec {
	double w[CC_COUNT];          /* characteristic weights (Tables 2, 5) */
	double grid[CC_COUNT][3][3]; /* [char][travel interval, bump first][steer interval, inner first] */
	double w_steer;              /* steering-target weight */
	double bounds[4];            /* travel interval bounds, mm: -80 -40 40 80 */
	double split;                /* steer interval split, fraction of lock (1/3) */
	double step;                 /* travel grid step, mm */
	int nodes;                   /* rack nodes from right to left full lock, at most COST_GRID_MAX */
	enum cost_form form;
	struct desired want[CC_COUNT];
};

/* The design statics: the cost evaluation gives them alongside, and
 * constraints compare them (problem.h).  The first four are the design
 * pose's characteristics, named by the characteristic table. */
enum static_id { ST_CASTER, ST_KPI, ST_SCRUB, ST_TRAIL, ST_TIE_ROD, ST_LOCK_RACK, ST_COUNT };

struct cost_result {
	double total;                /* travel + steering + penalty */
	double travel_part, steer_part;
	double by_char[CC_COUNT];    /* squares form; literal: each alone */
	double by_cell[3][3];        /* travel interval x steer interval */
	size_t poses, failed;        /* grid poses solved, and those that failed */
	double lock;                 /* rack travel of full left lock, mm */
	double statics[ST_COUNT];    /* the design statics, as cost_statics gives */
	int have_statics;            /* statics[] is filled (odd cost-nodes) */
	double penalty;
	int ok;                      /* 0: the design itself cannot be solved */
	const char *why;
};

void cost_spec_init(struct cost_spec *c);  /* the thesis's family-car weights */

/* The characteristic groups (charac.h) the cost's poses need under spec
 * c: those of the characteristics it weighs, and the steering angles. */
charac_mask cost_mask(const struct cost_spec *c);

/* The cost under spec c of the design sr was prepared from (steer_setup).
 * Failed grid poses add COST_FAIL_PENALTY each. */
#define COST_FAIL_PENALTY 1e6
void cost_eval_rig(const struct cost_spec *c, const struct steer_rig *sr, struct cost_result *out);

/* The squares form is a sum of squares: its residuals, whose squares sum
 * to travel_part + steer_part when no pose failed (a failed node's cells
 * are left out of the cost, its residuals are not).  One per
 * characteristic and grid node (travel node i, rack node j at (j nt + i)
 * CC_COUNT + k: the node's error times the root of its share of the
 * weighted cells around it), then one per rack node (its steering error
 * times the root of its share of the steering integral).  The count for
 * spec c (0 for the literal form: its squares are of sums), and the
 * evaluation that fills res (that many) and uses work (as many) for the
 * errors. */
size_t cost_residual_count(const struct cost_spec *c);
void cost_eval_res(const struct cost_spec *c, const struct steer_rig *sr, struct cost_result *out, double *res,
                   double *work);

/* The deviations of characteristic cc over the travel sweep at rack 0:
 * its change from travel 0 minus its desired change (track: from design),
 * in the characteristic's unit (deg, or mm for track), into e.  Returns
 * their number, or -1 (cc unknown, more than max poses, a pose cannot be
 * solved).  A min-max objective minimises the largest |e|. */
int cost_sweep_errors(const struct cost_spec *c, const struct steer_rig *sr,
                      const struct range *travel, int cc, double *e, int max);

/* Every design static of the design sr was prepared from (NaN where it
 * cannot be computed). */
void cost_statics_rig(const struct steer_rig *sr, double out[ST_COUNT]);

/* Desired change of a characteristic at travel t (mm). */
double desired_at(const struct desired *w, double t);

const char *cost_char_name(int c);
int cost_char_find(const char *name);
const char *static_name(enum static_id id);
int static_find(const char *name);

#endif
