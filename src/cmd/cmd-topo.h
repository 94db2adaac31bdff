/* cmd-topo.h - what the topology commands offer compare and the view: the
 * table of two topologies' figures at design and at large travel. */
#ifndef HP_CMD_TOPO_H
#define HP_CMD_TOPO_H

#include "engine.h"
#include "session.h"
#include "strbuf.h"

/* a and g (the same design in two topologies, on the car v) side by side: what the
 * equivalent construction matches at design, and camber and roll-centre
 * height at -80 and +80 mm, which it does not. */
void topo_table(struct strbuf *b, const struct geom *a, const struct geom *g,
                const struct vehicle *v);

/* The design as kind k (its kept points, or built), for the commands
 * that set the topologies side by side: 0, or -1 after one error line. */
int topo_other(struct session *s, enum geom_kind k, struct design *out, enum topo_done *done);
/* The same, quiet: NULL, or why not (a static line). */
const char *topo_other_why(struct session *s, enum geom_kind k, struct design *out,
                           enum topo_done *done);

/* compare topology [KIND]: the live design beside itself as KIND (the
 * next topology by default), then topo_table.  argv[0] is "topology". */
int compare_topology(struct session *s, int argc, char **argv);

/* optimize topologies (cmd-topo-optim.c): the design's problem for each
 * topology from the equivalent start, with options o; reports which
 * reaches the lower cost.  The design is not changed.  0 or -1. */
struct optim_opts;
struct optim_cb;
int optimize_topologies(struct session *s, const struct optim_opts *o, const struct optim_cb *cb);

#endif
