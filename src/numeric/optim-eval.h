/* optim-eval.h - the optimizer's run state, shared by its NLopt driver
 * (optim.c) and its evaluation of points (optim-eval.c).  One heap value
 * per run: nothing is static, so runs may nest or run side by side. */
#ifndef HP_OPTIM_EVAL_H
#define HP_OPTIM_EVAL_H

#include "engine.h"
#include "optim-opts.h"

#define EPI_MAX 64      /* sweep values of a range or min-max objective */
#define RANGE_CONS_MAX 4 /* range constraints in epigraph form; more stay as written */
#define VAR_MAX (PT_COUNT * 3 + 2 + 2 * RANGE_CONS_MAX)
#define FEAS_TOL 1e-6
/* A constraint that cannot be evaluated at a point (undefined: a sweep
 * that fails there) is broken by this much there: NLopt needs a finite
 * value.  One undefined at the start is an error (optim_run). */
#define CONS_UNDEFINED 1e6
#define CACHE 64
/* constraints of a point: the declared ones (a range as its halves); with the tie rod eliminated
 * its length shortfall and the dependent coordinate's bounds; with an
 * epigraph objective, lo <= y_i <= hi for each sweep value; the same for
 * each range constraint */
#define CONS_MAX (2 * CONSTRAINT_MAX + 3 + 4 * EPI_MAX + 2 * EPI_MAX * RANGE_CONS_MAX)

struct point {
	double *x;               /* n variables */
	double f;                /* the objective (penalties included) */
	double *cons;            /* ncons: each constraint's violation, <= 0 holds */
	double range_viol;       /* the range constraints' own largest violation */
	int ok;                  /* the cost grid could be evaluated, every pose */
	double *res;             /* Gauss-Newton: the cost's residuals (cost.h), or NULL */
};

struct ctx {
	const struct optim_cb *cb;
	const struct optim_opts *o;
	struct design d;             /* work copy: the variables applied */
	int n, pt[VAR_MAX], axis[VAR_MAX];   /* n variables: the coordinates, then the epigraph's */
	int nx;                      /* the free coordinates among them */
	double lo[VAR_MAX], hi[VAR_MAX];
	/* Epigraph: a range or min-max objective over sweep values y (non-smooth)
	 * is minimised as epi_k (hi - lo) under lo <= y_i <= hi, with lo and hi
	 * two more variables, scaled over +-(5 max |y| + 1) at the start. */
	int epi;
	double epi_k;
	int epi_base;                /* the first epigraph constraint */
	/* A declared constraint "range < B" (a range metric on the smaller
	 * side: max - min over the travel sweep, not smooth) is held in the
	 * same form: hi - lo < B, lo <= y_i <= hi, lo and hi two more
	 * variables.  Its own value still decides feasibility. */
	int nrc;
	struct range_con {
		int con, metric, n;      /* its simple constraint (half), metric and sweep values */
		int var, base;           /* its lo variable (hi is next), its first y constraint */
	} rc[RANGE_CONS_MAX];
	int nhalf;                   /* the declared constraints as simple ones (a range's two halves) */
	struct constraint half[2 * CONSTRAINT_MAX];
	double tie0;                 /* tie-rod length at the start */
	int have_dep;                /* keep-tie-rod by elimination (problem.h) */
	struct tie_dep dep;
	double dep_lo, dep_hi;       /* the dependent coordinate's bounds */
	int ncons;                   /* entries of point.cons in use */
	int equality;                /* keep-tie-rod as an NLopt equality */
	long evals;
	long start_evals;            /* evals after the starts: the yardstick of a restart (optim.c) */
	long limit;                  /* evaluations the current run may reach */
	int spent;                   /* a point was refused: the limit is reached */
	struct point refused;        /* what optim_point gives then */
	double best, last_report;
	int have_best, start, stopped, best_start, nstarts;
	struct design best_d;
	int phase1;                  /* the feasibility phase: f is the squared violations */
	int have_least;              /* the least infeasible point so far (optim.h's least) */
	double least_viol, least_sq;
	struct design least_d;
	void *nl;                    /* the running NLopt problem (optim.c's) */
	int watch;                   /* a bound-flip restart's coordinate, or -1 */
	double watch_from;           /* its scaled value before the flip */
	int watch_iters;             /* iterations in a row it has been back there */
	int retreats;                /* bound-flip restarts ended heading back */
	struct point cache[CACHE];   /* recent points */
	int ncache, next;
	/* Gauss-Newton (optim-gn.c): the weighted cost's residuals, nres at
	 * each point; work is cost_eval_res's */
	size_t nres;
	double *work;
	double *store;               /* the points' arrays, sized to the run (optim_store) */
};

double optim_now(void);
/* Set up the variables of start (scaled to [0, 1] over their bounds). */
int optim_collect(struct ctx *c, const struct design *start);
void optim_apply(struct ctx *c, const double *x);
void optim_scaled_of(const struct ctx *c, const struct design *d, double *x);
/* The points' storage, once the variables, the constraints and nres
 * are known (before the first optim_point); freed with store. */
void optim_store(struct ctx *c);
/* Everything at x, cached; a new point counts one evaluation, keeps the
 * best feasible design and asks the stop callback.  Once c->limit
 * evaluations are made a new point is not evaluated: it is refused (not
 * ok, objective NaN, every constraint broken) and c->spent set. */
const struct point *optim_point(struct ctx *c, const double *x);
/* Largest violation at x, the tie-rod equality included. */
double optim_violation(struct ctx *c, const double *x);
double optim_tie_error(struct ctx *c, const double *x);
void optim_report(struct ctx *c, double f, double viol, int force);
/* Set up the epigraph for a range or min-max objective (nothing for the
 * others): two more variables and their constraints.  -1 if the sweep
 * values cannot be computed at d. */
int optim_epi_setup(struct ctx *c, const struct design *d, const struct steer_rig *sr);
/* Set up the range constraints' epigraphs (after optim_epi_setup): two
 * variables and 2 n constraints each.  One whose sweep cannot be solved
 * at d stays as written. */
void optim_range_setup(struct ctx *c, const struct design *d, const struct steer_rig *sr);
/* Widen the epigraphs' variables' bounds to hold d's sweep values (the
 * feasibility phase's point, far from the start); the cache is the
 * caller's to clear. */
void optim_epi_widen(struct ctx *c, const struct design *d);
/* The epigraph's sweep values at design d (n or -1). */
int optim_epi_values(const struct ctx *c, const struct design *d, const struct steer_rig *sr, double *y);
/* The objective's value for design d, and its cost evaluation. */
double optim_objective(const struct ctx *c, const struct design *d, const struct steer_rig *sr,
                       struct cost_result *r);
/* A bound-flip restart heading back (optim.c's explore): its watched
 * coordinate has stayed near the bound it left; iteration: x is a new
 * iterate, not a trial or gradient point. */
int optim_retreating(struct ctx *c, const double *x, int iteration);

/* Gauss-Newton on the weighted cost (optim-gn.c): whether it applies to
 * the run (set up its residual storage if so), and a run of it from x
 * (overwritten with its end point), which returns nonzero when the local
 * run is to end there (stopped, budget spent, a restart retreating). */
int optim_gn_setup(struct ctx *c, const struct design *start);
int optim_gn(struct ctx *c, double *x);

/* The first-order optimality (KKT) measure at x (optim-kkt.c): the norm
 * of the objective's gradient left when the active constraints and bounds
 * balance it with their best nonnegative multipliers, objective per bound
 * width; the gradient's own norm, and how many constraints and bounds
 * were active. */
struct kkt { double residual, gradient; int constraints, bounds; };
double optim_kkt(struct ctx *c, const double *x, struct kkt *out);

/* Nonnegative least squares (optim.c, NLopt): l minimising |g + A' l|
 * with l_j >= lmin_j (0, or -HUGE_VAL for a free one); A is k x n
 * row-major.  Returns the residual's norm. */
double optim_nnls(int n, int k, const double *g, const double *A, const double *lmin, double *l);

#endif
