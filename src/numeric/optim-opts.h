/* optim-opts.h - the optimizer's options, objective and callbacks: the
 * types optim.h's API takes, apart so that the optimizer's own modules
 * (optim-eval.h) need not include the API.  Types only. */
#ifndef HP_OPTIM_OPTS_H
#define HP_OPTIM_OPTS_H

/* What the optimizer minimises: the weighted cost (default); a named
 * metric (metric.h); or the largest deviation of a cost characteristic
 * from its desired curve over the design's travel sweep at rack 0 (a
 * min-max).  The cost grid is evaluated at every point either way, and a
 * pose that cannot be solved is penalised as in the cost. */
enum objective_kind { OBJ_COST, OBJ_METRIC, OBJ_MINIMAX };
/* maximize: a metric's largest value instead (its negative minimised;
 * no epigraph), as an infeasible run's explanation asks of an operand */
struct objective { enum objective_kind kind; int metric; int charac; int maximize; };

struct optim_opts {
	int global;        /* multi-start */
	int starts;        /* global: number of local runs */
	long maxeval;      /* cost evaluations, over every start and restart */
	double xtol;       /* mm: stop when every coordinate moves less */
	double ftol;       /* relative cost change to stop at */
	const char *algo;  /* "slsqp", "cobyla", "bobyqa", "sbplx" */
	int tie_elim;      /* keep-tie-rod by eliminating a coordinate (problem.h) */
	int polish;        /* restart from the result while that gains */
	int explore;       /* restart with a coordinate on a bound moved to the other */
	int gn;            /* slsqp on the weighted cost: Gauss-Newton steps first */
	struct objective obj;
};

struct optim_progress { long evals; double cost, best, viol; int start; };

struct optim_cb {
	void (*progress)(void *ctx, const struct optim_progress *p);
	int (*stop)(void *ctx);  /* nonzero: stop now, keep the best */
	void *ctx;
};

#endif
