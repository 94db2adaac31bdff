/* dyn-run.h - run a dynamics request (dyn-run.c). */
#ifndef HP_DYN_RUN_H
#define HP_DYN_RUN_H

struct session;
struct dyn_run;
struct column_model;

#define DYN_MAX_SAMPLES 1000001 /* samples of one time history */

/* The column model of the design's settings with the given assist model
 * (column.c).  Returns 0, or -1 after reporting an error. */
int dyn_model_build(struct session *s, int hydraulic, struct column_model *m);
/* Run r's request (its input, or its Bode range when r->bode) with r's
 * assist model into r's rows.  Returns 0, or -1 after reporting an error. */
int dyn_execute(struct session *s, struct dyn_run *r);
/* Run src's request again into dst (freed first) with the given assist
 * model.  Returns 0, or -1 after reporting an error. */
int dyn_rerun(struct session *s, struct dyn_run *dst, const struct dyn_run *src, int hydraulic);

#endif
