/* topo.c - switching topology with every topology's points kept (topo.h). */
#include "topo.h"

#include <stddef.h>
#include <string.h>

#include "kind.h"

#define BIT(p) (1u << (p))

void topo_store_init(struct topo_store *t)
{
	memset(t, 0, sizeof *t);
}

int topo_owns(enum geom_kind k, int pt)
{
	return pt >= 0 && pt < PT_COUNT && (kind_get(k)->own & BIT(pt)) != 0;
}

static void set_kept(struct topo_store *t, enum geom_kind k, int pt, vec3 v)
{
	t->pt[k][pt] = v;
	t->has[k] |= BIT(pt);
}

/* A point typed or read for kind k: where the shared ones were is not
 * known any more. */
void topo_keep_point(struct topo_store *t, enum geom_kind k, int pt, vec3 v)
{
	set_kept(t, k, pt, v);
	t->shared_has[k] = 0;
}

void topo_clear_point(struct topo_store *t, enum geom_kind k, int pt)
{
	t->pt[k][pt] = v3(0, 0, 0);
	t->has[k] &= ~BIT(pt);
	t->shared_has[k] = 0;
}

/* Keep g's own points of its kind in t, and where the shared points its
 * kind needs are. */
static void keep_active(const struct geom *g, struct topo_store *t)
{
	const struct kind *k = kind_get(g->kind);

	t->shared_has[g->kind] = 0;
	for (int i = 0; i < PT_COUNT; i++)
		if (topo_owns(g->kind, i) && geom_has(g, i))
			set_kept(t, g->kind, i, g->pt[i]);
		else if ((k->required & BIT(i)) && geom_has(g, i)) {
			t->shared[g->kind][i] = g->pt[i];
			t->shared_has[g->kind] |= BIT(i);
		}
}

unsigned topo_moved_since_kept(const struct geom *g, const struct topo_store *t, enum geom_kind k)
{
	unsigned moved = 0;

	if (k == g->kind || !t->has[k])
		return 0;
	for (int i = 0; i < PT_COUNT; i++)
		if ((t->shared_has[k] & BIT(i)) &&
		    (!geom_has(g, i) || g->pt[i].x != t->shared[k][i].x || g->pt[i].y != t->shared[k][i].y ||
		     g->pt[i].z != t->shared[k][i].z))
			moved |= BIT(i);
	return moved;
}

/* g as kind `to` from t's kept points of it; t's set for `to` emptied. */
static void restore(struct geom *g, struct topo_store *t, enum geom_kind to)
{
	for (int i = 0; i < PT_COUNT; i++)
		if (topo_owns(g->kind, i) || topo_owns(to, i))
			geom_clear_point(g, i);
	for (int i = 0; i < PT_COUNT; i++)
		if (t->has[to] & BIT(i)) {
			geom_set_point(g, i, t->pt[to][i]);
			topo_clear_point(t, to, i);
		}
	g->kind = to;
}

static int has_own(const struct geom *g)
{
	return (g->has & kind_get(g->kind)->own) != 0;
}

const char *topo_switch(struct geom *g, struct topo_store *t, const struct equiv_spec *sp,
                        enum geom_kind to, enum topo_how how, enum topo_done *done)
{
	struct geom built;
	struct equiv_check chk;
	const char *why;

	if (to == g->kind) {
		*done = TOPO_SAME;
		return how == TOPO_BUILD ? "the design is that topology already" : NULL;
	}
	if (how == TOPO_KEEP || (how == TOPO_AUTO && !t->has[to] && !has_own(g))) {
		g->kind = to;
		memset(t->pt[to], 0, sizeof t->pt[to]);
		t->has[to] = t->shared_has[to] = 0;
		*done = TOPO_LITERAL;
		return NULL;
	}
	if (how == TOPO_AUTO && t->has[to]) {
		keep_active(g, t);
		restore(g, t, to);
		*done = TOPO_RESTORED;
		return NULL;
	}
	if ((why = equiv_build(g, to, sp, &built, &chk)) != NULL)
		return why;
	keep_active(g, t);
	memset(t->pt[to], 0, sizeof t->pt[to]);
	t->has[to] = t->shared_has[to] = 0;
	*g = built;
	*done = TOPO_BUILT;
	return NULL;
}

const char *topo_view(const struct geom *g, const struct topo_store *t,
                      const struct equiv_spec *sp, enum geom_kind to, struct geom *out,
                      enum topo_done *done)
{
	struct topo_store copy = *t;

	*out = *g;
	return topo_switch(out, &copy, sp, to, TOPO_AUTO, done);
}
