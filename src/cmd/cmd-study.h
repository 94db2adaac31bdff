/* cmd-study.h - what the study commands (metrics, sensitivity, tolerance,
 * study) share in the command layer. */
#ifndef HP_CMD_STUDY_H
#define HP_CMD_STUDY_H

#include <stddef.h>

#include "engine.h"
#include "session.h"
#include "strbuf.h"

/* The last study, for export csv and plot (struct session's study). */
enum { STUDY_NONE, STUDY_SENS, STUDY_TOL, STUDY_PARAM };
struct study_state {
	int kind;
	struct strbuf csv;          /* what export csv writes */
	struct tol_spec tspec;      /* STUDY_TOL */
	struct tol_result tol;
	struct param_spec pspec;    /* STUDY_PARAM */
	struct param_result par;
};

struct study_state *study_state(struct session *s);
void study_state_free(struct study_state *st); /* NULL is fine */

/* A sensitivity table: d[i * MT_COUNT + k] = d metric k / d c[i], per mm. */
struct sens_data {
	size_t n, bad;
	struct coord c[STUDY_MAX_COORDS];
	double value[STUDY_MAX_COORDS];
	double d[STUDY_MAX_COORDS * MT_COUNT];
	double base[MT_COUNT];
	metric_set want;
	int key;                    /* ranked by this metric: the first named, else toe-range */
};
/* Parse "[free | POINT[.c]...] [METRIC...]" from argv[1..argc) and
 * compute the table.  -1 after an error. */
int study_sensitivity(struct session *s, int argc, char **argv, struct sens_data *sd);

/* "A.x" */
void coord_text(struct coord c, char *buf, size_t size);

/* Metric names (or "all") from argv[0..argc) into *set; none: every
 * metric.  -1 after an error. */
int arg_metrics(struct session *s, int argc, char **argv, metric_set *set);

/* "toe-range [deg]" */
void metric_label(int id, char *buf, size_t size);

#endif
