/* study.h - design studies over the hard points: sensitivity (derivatives
 * of the metrics), tolerance (Monte-Carlo) and parametric studies.
 *
 * Every study evaluates metric_eval on copies of the design with hard-
 * point coordinates moved; the design itself is never changed.  Long
 * studies poll a stop callback and report progress through the caller's
 * callback.  No I/O. */
#ifndef HP_STUDY_H
#define HP_STUDY_H

#include <stddef.h>
#include <stdint.h>

#include "metric.h"
#include "sweep.h"

struct design;

/* One coordinate of a hard point. */
struct coord { int pt, axis; };
#define STUDY_MAX_COORDS (3 * PT_COUNT) /* every coordinate of every hard point */

/* The coordinates of every point the design defines, in point order, x y z. */
size_t study_all_coords(const struct design *d, struct coord *c);
/* The free coordinates of the design's problem. */
size_t study_free_coords(const struct design *d, struct coord *c);

struct study_cb {
	int (*stop)(void *ctx);                              /* non-zero: stop now */
	void (*progress)(void *ctx, size_t done, size_t n);  /* may be NULL */
	void *ctx;
};

/* ---- sensitivity ---- */

/* The central-difference step (mm): the truncation error is
 * h^2/6 f''' (about 1e-9 of the derivative on these mechanisms at this
 * step) and the rounding error about 1e-12/h; tests compare with twice it. */
#define SENS_STEP 0.01
/* The resolution of the differences: the metrics carry rounding noise of
 * about 1e-13 of their units, so a difference below SENS_NOISE (per mm)
 * is that noise, and is reported as 0. */
#define SENS_NOISE 1e-10

/* d metric / d coordinate, per mm, for each of the n coordinates c and
 * each metric of want: out[i * MT_COUNT + k], by central differences of
 * step h (0 below SENS_NOISE); NaN where either side cannot be evaluated.  base[MT_COUNT] gets
 * the metrics of d itself.  Returns the number of coordinates with a NaN
 * derivative. */
size_t sens_eval(const struct design *d, const struct coord *c, size_t n, metric_set want,
                 double h, double *out, double base[MT_COUNT]);

/* ---- tolerance ---- */

enum tol_dist { TOL_NORMAL, TOL_UNIFORM };
#define TOL_MAX_SAMPLES 100000

struct tol_spec {
	size_t n;                        /* samples */
	size_t nc;                       /* perturbed coordinates */
	struct coord c[STUDY_MAX_COORDS];
	double tol[STUDY_MAX_COORDS];    /* +- mm: uniform half-width; normal 3 sigma */
	enum tol_dist dist;
	uint64_t seed;
	metric_set want;
};

enum { TOL_OK, TOL_FAILED }; /* a sample's status: FAILED cannot be assembled */

struct tol_result {
	size_t n;            /* samples drawn (fewer than asked when stopped) */
	size_t failed;       /* of them, not assembled (a wanted metric NaN) */
	size_t breaking;     /* of the assembled, breaking a constraint */
	int stopped;
	size_t nc;
	double *dx;          /* n x nc perturbations, mm */
	double *m;           /* n x MT_COUNT metrics (NaN rows when failed) */
	unsigned char *status, *breaks;
};

struct tol_stat {
	size_t n;                        /* assembled samples */
	double mean, sd, min, max, p5, p95;
};

/* Run the study: sample i perturbs coordinate j by tol[j] times a deviate
 * of rng_stream(seed, i) (uniform in [-1, 1], or normal / 3), in order.
 * Returns 0, or -1 with a static reason if the spec is not valid. */
int tol_run(const struct design *d, const struct tol_spec *sp, const struct study_cb *cb,
            struct tol_result *r, const char **why);
/* Statistics of metric k over the assembled samples: sd with n - 1, the
 * percentiles linearly interpolated between order statistics. */
void tol_stats(const struct tol_result *r, int k, struct tol_stat *st);
void tol_free(struct tol_result *r);

/* ---- parametric ---- */

struct param_spec {
	int ndim;                 /* 1 or 2 */
	struct coord c[2];
	struct range r[2];        /* absolute coordinate values, mm */
	metric_set want;
};
#define PARAM_MAX_ROWS 100000

struct param_result {
	size_t n[2];              /* points along each coordinate (n[1] = 1 in 1-D) */
	size_t rows, failed;      /* rows = n[0] n[1]; the second coordinate outer */
	double *x;                /* rows x 2 coordinate values */
	double *m;                /* rows x MT_COUNT */
	int stopped;
};

int param_run(const struct design *d, const struct param_spec *sp, const struct study_cb *cb,
              struct param_result *r, const char **why);
void param_free(struct param_result *r);

#endif
