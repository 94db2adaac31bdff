/* dyn-state.h - what the dynamics command keeps in a session: the last run
 * (a time history or a frequency response) and, for `dynamics plot ...
 * compare`, the same request run with the other assist model.
 *
 * Filled by cmd-dynamics.c, written as CSV by `export csv`, drawn by
 * `dynamics plot` (dyn-plot.c). */
#ifndef HP_DYN_STATE_H
#define HP_DYN_STATE_H

#include <stddef.h>

#include "engine.h"
#include "strbuf.h"

/* One time sample: the model's outputs and the road wheels at its rack. */
struct dyn_row {
	struct column_out o;
	double left, right;   /* road-wheel steer angles, deg, + turning left */
	double d_in, d_out;   /* inner and outer road-wheel angles, deg */
	int status;           /* enum solve_status of the kinematic solve */
};

struct dyn_freq {
	double hz;
	double rack_mag, rack_phase;      /* mm/deg, deg */
	double torque_mag, torque_phase;  /* N m/deg, deg */
};

struct dyn_run {
	int have, bode, hydraulic;
	struct column_input in;   /* the request; a table input's samples are owned here */
	double *tab_t, *tab_v;
	double from, to;          /* bode: Hz */
	long nfreq;
	char label[120];          /* "step 90 deg" ..., for titles */
	double t_end;             /* the simulated window, s (set: a rerun's, kept) */
	double tau;               /* dyn-time auto: the slowest mode's time constant; else NaN */
	struct dyn_row *rows;
	size_t n, cap;
	struct dyn_freq *freq;
	size_t nf;
};

struct dyn_state {
	struct dyn_run last, other;
};

void dyn_run_free(struct dyn_run *r);
void dyn_state_free(struct dyn_state *d); /* NULL is fine */

/* The run as CSV (header, then one line per sample or frequency). */
void dyn_csv(const struct dyn_run *r, struct strbuf *b);

#endif
