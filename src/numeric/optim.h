/* optim.h - minimise the cost over the free coordinates (NLopt).
 *
 * The only file that includes NLopt is optim.c.  Local: SLSQP with
 * forward-difference gradients (default), COBYLA, BOBYQA or Sbplx (bounds
 * only).
 * Global: multi-start of the local method from the start design and
 * pseudo-random points around it, spreading wider with each start, within
 * the bounds.  Every declared constraint is an
 * NLopt inequality; keep-tie-rod is an equality.  Grid poses that cannot be
 * solved are penalised in the cost, so the result assembles over the whole
 * travel x rack grid.  No I/O: progress and stop go through callbacks. */
#ifndef HP_OPTIM_H
#define HP_OPTIM_H

#include "engine.h"
#include "optim-opts.h"

struct optim_result {
	int nvar;
	double cost0, cost;     /* the objective at the start, and of the result */
	double viol;            /* largest constraint violation of the result */
	long evals;             /* cost evaluations: the method's, then the final checks' */
	int exhausted;          /* the method used up maxeval */
	double seconds;
	int feasible;           /* the result holds every constraint */
	int interrupted;
	const char *reason;     /* why the local run that found the result stopped */
	double optimality;      /* relative gain of the last polish restart; NaN: none made */
	int polishes;           /* polish restarts made */
	int floor;              /* the restarts ended with the cost or min-max under
	                         * 1e-5 of its start value: nothing left to gain */
	int explored;           /* bound-flip restarts made */
	/* First-order optimality (KKT) at the result, in the scaled variables
	 * the method moved (each coordinate over its bounds' width): what is
	 * left of the objective's gradient when the active constraints and
	 * bounds balance it with their best nonnegative multipliers (objective
	 * per bound width), the gradient's norm, the objective there (its
	 * epigraph form for a range or min-max), and what was active.  NaN when
	 * not measured (no feasible result, stopped). */
	double kkt, kkt_grad, kkt_f;
	int kkt_cons, kkt_bounds;
	int starts, best_start; /* local runs made, and which found the result (1-based) */
	struct design best;     /* the result (the start if nothing better) */
	/* With no feasible design: the least infeasible one evaluated (the
	 * smallest largest violation, within the bounds), the start's and its
	 * largest violations, and the evaluations of the feasibility phase
	 * (the sum of the squared violations minimised, bounds only), which
	 * hands a feasible point it finds back to the method. */
	struct design least;
	double viol0, least_viol;
	long phase1_evals;
};

void optim_opts_init(struct optim_opts *o);

/* r's KKT residual relative to the larger of its objective and the
 * objective's gradient (both per bound width), and whether that is small:
 * at most KKT_SMALL, the gradient balanced to 1 %.  Measured on the trust
 * benchmark's tasks: 3e-7 to 1e-3 at their optima (what is left is the
 * stopping tolerance's, 1e-4 mm, and the differences'), 0.1 and more at
 * a run stopped by its budget before the optimum (help optimize). */
#define KKT_SMALL 1e-2
double optim_kkt_rel(const struct optim_result *r);
int optim_kkt_small(const struct optim_result *r);

/* Run.  Returns 0, or -1 with a static reason in *why (no free coordinate,
 * unknown algorithm, the start cannot be evaluated). */
int optim_run(const struct design *start, const struct optim_opts *o,
              const struct optim_cb *cb, struct optim_result *out, const char **why);

#endif
