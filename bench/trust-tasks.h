/* trust-tasks.h - the tasks of the trust benchmark (issue 15), shared by
 * `make bench` (bench/trust.c) and the slow test (tests/test-trust.c).
 *
 * A task is a preset and the commands that pose its problem.  A start is
 * a seeded point drawn uniformly inside the free bounds (with
 * keep-tie-rod, at the task's tie-rod length: one coordinate solved from
 * the others, problem.h), redrawn until the design assembles over the
 * whole cost grid.  "Best" is the lowest
 * cost any method found; a local run succeeds when it ends within 1 % of
 * it. */
#ifndef HP_TRUST_TASKS_H
#define HP_TRUST_TASKS_H

#include <stdint.h>

#include "engine.h"

struct trust_task {
	const char *name;
	const char *preset;
	const char *commands;  /* after the preset; NULL: none */
};

extern const struct trust_task trust_tasks[];
extern const int trust_ntasks;

#define TRUST_TOL 0.01  /* a run within 1 % of the best succeeds */

/* The task's design.  Returns 0, or -1 if the preset or a command fails. */
int trust_load(const struct trust_task *t, struct design *d);

/* Start k of seed: d with every free coordinate drawn uniformly inside its
 * bounds, redrawn until the cost grid assembles.  Returns the number of
 * draws, or -1 after 1000 that do not. */
int trust_start(const struct design *d, uint64_t seed, uint64_t k, struct design *out);

/* The best cost of a global run of maxeval evaluations from d, and of the
 * local runs already made (best_local, or INFINITY). */
double trust_best(const struct design *d, long maxeval, double best_local);

int trust_success(double cost, double best);

#endif
