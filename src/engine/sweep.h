/* sweep.h - sweeps over wheel travel, rack travel, or the grid of both.
 *
 * A sweep fills a table: one row of characteristics per pose, in order,
 * failed poses marked by their status.  Warm-started along the sweep.
 * The engine allocates the rows; the caller frees them.  No I/O. */
#ifndef HP_SWEEP_H
#define HP_SWEEP_H

#include <stddef.h>

#include "charac.h"

enum sweep_kind { SWEEP_TRAVEL, SWEEP_RACK, SWEEP_GRID };

struct range { double from, to, step; };

struct sweep_spec {
	enum sweep_kind kind;
	struct range travel; /* SWEEP_RACK uses travel.from as the fixed travel */
	struct range rack;   /* SWEEP_TRAVEL uses rack.from as the fixed rack */
};

struct table {
	size_t n, cap;
	struct charac *row;
	size_t nrack, ntravel; /* grid shape: nrack blocks of ntravel rows */
	charac_mask mask;      /* the groups its rows hold (charac.h) */
};

#define SWEEP_MAX_ROWS 1000000

/* Number of points FROM..TO by STEP (> 0), including both ends; 0 if the
 * range is not valid (non-finite, step <= 0, or too many points). */
size_t sweep_count(const struct range *r);
double sweep_at(const struct range *r, size_t i);

/* Run spec on rig r into t (replacing its rows), each row with the
 * characteristic groups of want.  Returns 0, or -1 with a static reason
 * in *why if the spec is not valid. */
int sweep_run(const struct rig *r, const struct sweep_spec *spec, charac_mask want, struct table *t,
              const char **why);

void table_init(struct table *t);
void table_free(struct table *t);

/* Count of rows whose status is not SOLVE_OK. */
size_t table_failures(const struct table *t);

#endif
