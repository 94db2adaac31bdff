/* dyn-plot.h - dynamics plot (dyn-plot.c). */
#ifndef HP_DYN_PLOT_H
#define HP_DYN_PLOT_H

struct session;

/* dynamics plot Y [compare]; argv[0] is "plot".  0, or -1 after an error. */
int dyn_plot(struct session *s, int argc, char **argv);

#endif
