/* study-plot.h - the study plots of `plot sensitivity|tolerance|study`
 * (study-plot.c), which `plot` reaches by their first word. */
#ifndef HP_STUDY_PLOT_H
#define HP_STUDY_PLOT_H

#include "session.h"

/* The names of the study plots ("sensitivity", "tolerance", "study"):
 * name k, NULL past the end; and study plot k of `plot NAME ...`. */
const char *study_plot_name(int k);
int study_plot(struct session *s, int kind, int argc, char **argv);

#endif
