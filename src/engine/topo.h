/* topo.h - every topology in one design: the active one's points in the
 * geometry, each other topology's own points kept aside.
 *
 * The points a kind names as its own (kind.h, .own: C and C0 for the
 * strut; C, C0, F and G for the wishbone) mean different things in each
 * topology; the rest (A, B, D, E, B0, P, and any point no kind owns) are
 * shared.  Switching topology keeps the old topology's own points, then
 * restores the new one's if it has kept points, or builds them as the
 * equivalent design (equiv.h).  So there and back restores every point
 * exactly.  No I/O. */
#ifndef HP_TOPO_H
#define HP_TOPO_H

#include "equiv.h"

/* The own points of the topologies that are not active; has[k] is a bit
 * mask over enum geom_pt, 0 for the active kind.  shared[k] is where the
 * shared points kind k needs were when a switch kept its points
 * (shared_has[k] says which; 0 when the kept points came from a file or
 * were typed), so that a restore can tell they have moved since. */
struct topo_store {
	vec3 pt[GEOM_NKINDS][PT_COUNT];
	unsigned has[GEOM_NKINDS];
	vec3 shared[GEOM_NKINDS][PT_COUNT];
	unsigned shared_has[GEOM_NKINDS];
};

void topo_store_init(struct topo_store *t);

enum topo_how {
	TOPO_AUTO,   /* restore kept points, else build the equivalent */
	TOPO_BUILD,  /* build the equivalent, dropping kept points */
	TOPO_KEEP,   /* read the current points as the new kind's (no build) */
};

/* What a switch did. */
enum topo_done { TOPO_SAME, TOPO_RESTORED, TOPO_BUILT, TOPO_LITERAL };

/* Switch g to kind `to`.  TOPO_AUTO on a design that has none of its own
 * points yet (a file being read) switches literally: there is nothing to
 * build from.  Returns NULL (and *done) or a static reason; g and t are
 * then unchanged. */
const char *topo_switch(struct geom *g, struct topo_store *t, const struct equiv_spec *sp,
                        enum geom_kind to, enum topo_how how, enum topo_done *done);

/* The design's geometry as kind `to` (kept or built), leaving g and t as
 * they are: for comparing and optimizing the topologies. */
const char *topo_view(const struct geom *g, const struct topo_store *t,
                      const struct equiv_spec *sp, enum geom_kind to, struct geom *out,
                      enum topo_done *done);

/* The shared points that have moved (or gone) since a switch kept kind
 * k's points: a bit mask over enum geom_pt, 0 when none has or nothing
 * is known.  Kept points restored then are no longer the equivalent of
 * the design's other topology. */
unsigned topo_moved_since_kept(const struct geom *g, const struct topo_store *t, enum geom_kind k);

/* Is pt one of kind k's own points? */
int topo_owns(enum geom_kind k, int pt);

/* Set or clear a kept point of the inactive kind k (pt must be its own). */
void topo_keep_point(struct topo_store *t, enum geom_kind k, int pt, vec3 v);
void topo_clear_point(struct topo_store *t, enum geom_kind k, int pt);

#endif
