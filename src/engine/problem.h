/* problem.h - the optimizer's problem statement: the free coordinates,
 * their bounds, the constraints and the keep-tie-rod condition.
 *
 * A plain value held by the design (design.h).  Evaluating an operand or
 * a constraint needs the design and is evaluate.h's.  No I/O. */
#ifndef HP_PROBLEM_H
#define HP_PROBLEM_H

#include "cost.h"
#include "geom.h"

#define CONSTRAINT_MAX 32

/* An operand of a constraint: a coordinate, a number, a design static
 * (cost.h), or a metric (metric.h). */
enum operand_kind { OPD_COORD, OPD_NUMBER, OPD_STATIC, OPD_METRIC };

struct operand {
	enum operand_kind kind;
	int pt, axis;                /* OPD_COORD */
	double value;                /* OPD_NUMBER */
	enum static_id id;           /* OPD_STATIC */
	int metric;                  /* OPD_METRIC: an enum metric_id */
};

/* lhs < rhs, or lhs > rhs; a range (range set) goes on: rhs < hi, or
 * rhs > hi, as in `constrain 40 < rc-height < 120`: one constraint of
 * two halves (constraint_halves). */
struct constraint { struct operand lhs, rhs; int less; int range; struct operand hi; };

/* The simple constraints c is, into h: 1, or 2 for a range. */
int constraint_halves(const struct constraint *c, struct constraint h[2]);

struct problem {
	unsigned char free[PT_COUNT][3];
	double lo[PT_COUNT][3], hi[PT_COUNT][3];
	int ncons;
	struct constraint cons[CONSTRAINT_MAX];
	int keep_tie_rod;            /* eq. 5-14: |B B0| stays at its length at the start */
};

void problem_init(struct problem *p);

/* What no design can satisfy, found before an optimization runs: two
 * constraint halves that bound one operand (not a number) by numbers from
 * both sides with nothing between (A.z > 500 and A.z < 100), else one
 * that bounds a free coordinate by a number out of reach of its bounds.
 * The constraints' indices are a and b (b = -1: against the free bounds
 * lo..hi). */
struct contradiction { int a, b; double lo, hi; };
/* 1 with *c filled if p holds one, else 0. */
int problem_contradiction(const struct problem *p, const struct geom *g, struct contradiction *c);

/* One free coordinate whose bounds problem_fit widened to hold v. */
struct problem_widened { int pt, axis; double lo, hi, v; };

/* Keep p true to g after a change of the design: a free coordinate of a
 * point g no longer defines is fixed, and bounds that no longer hold
 * their coordinate widen to hold it.  The widened ones go to w (room for
 * 3 * PT_COUNT); returns how many. */
int problem_fit(struct problem *p, const struct geom *g, struct problem_widened *w);

/* keep-tie-rod by elimination: the coordinate of B or B0 along which the
 * tie rod mostly runs is solved from the others, so that |B B0| stays
 * len.  The equality leaves the problem, and with it the curved
 * constraint surface a local method crawls along. */
struct tie_dep {
	int pt, axis;      /* the dependent coordinate (PT_B0 or PT_B) */
	double sign;       /* its side of the other end along axis */
	double len;        /* the tie-rod length kept */
};

/* The dependent coordinate for geometry g: the rod's largest component,
 * taken at B0 if that coordinate is free there, else at B.  Returns 0, or
 * -1 if keep-tie-rod is off or neither end is free along that axis. */
int tie_dep_choose(const struct problem *p, const struct geom *g, double len, struct tie_dep *t);

/* Set the dependent coordinate of g.  Returns how far the other
 * coordinates hold the ends apart beyond len (mm, > 0: the length cannot
 * be kept; the coordinate is then level with the other end), else 0. */
double tie_dep_apply(const struct tie_dep *t, struct geom *g);

/* A smooth margin of the same condition for a constraint: (the squared
 * distance of the ends across axis - len^2) / (2 len), mm; <= 0 when the
 * length can be kept.  (The shortfall is 0 wherever it can, a constraint
 * active everywhere with no gradient, which stalls SLSQP.) */
double tie_dep_margin(const struct tie_dep *t, const struct geom *g);

#endif
