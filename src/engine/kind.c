/* kind.c - the topology registry and what is derived from it: names,
 * point sets, the checks every design goes through, the mobility count. */
#include "kind.h"

#include <stdio.h>
#include <string.h>
#include <strings.h>

static const struct kind *const registry[GEOM_NKINDS] = {
#define KIND(e, v) [e] = &v,
#include "kind-list.h"
#undef KIND
};

const struct kind *kind_get(enum geom_kind k)
{
	return (unsigned)k < GEOM_NKINDS ? registry[k] : registry[0];
}

const char *kind_name(enum geom_kind k) { return kind_get(k)->name; }

int kind_find(const char *name)
{
	for (int i = 0; i < GEOM_NKINDS; i++) {
		const char *const *a = registry[i]->aliases;
		if (strcasecmp(name, registry[i]->name) == 0)
			return i;
		for (; a && *a; a++)
			if (strcasecmp(name, *a) == 0)
				return i;
	}
	return -1;
}

/* Names joined by ", " with " and " (or " or ") before the last. */
static void join(char *buf, size_t size, const char *const *names, int n, const char *last)
{
	buf[0] = '\0';
	for (int i = 0; i < n; i++) {
		const char *sep = i == 0 ? "" : i == n - 1 ? last : ", ";
		size_t len = strlen(buf);
		snprintf(buf + len, size - len, "%s%s", sep, names[i]);
	}
}

const char *kind_list(void)
{
	static char buf[256];
	const char *names[GEOM_NKINDS];
	for (int i = 0; i < GEOM_NKINDS; i++)
		names[i] = registry[i]->name;
	join(buf, sizeof buf, names, GEOM_NKINDS, " or ");
	return buf;
}

#define BIT(p) (1u << (p))

int kind_uses(enum geom_kind k, int pt)
{
	return pt >= 0 && pt < PT_COUNT && (kind_get(k)->used & BIT(pt)) != 0;
}

int kind_requires(enum geom_kind k, int pt)
{
	return pt >= 0 && pt < PT_COUNT && (kind_get(k)->required & BIT(pt)) != 0;
}

int kind_accessory(int pt)
{
	return pt >= 0 && pt < PT_COUNT && (KIND_ACCESSORY_POINTS & BIT(pt)) != 0;
}

static const char *const accessory_summary[PT_COUNT] = {
	[PT_L] = "anti-roll bar drop-link attachment (optional; arb-carrier)",
	[PT_L0] = "anti-roll bar lever end, the drop link's top (optional)",
	[PT_K] = "point on the anti-roll bar's axis, on the body (optional)",
	[PT_S] = "spring/damper end on the suspension (optional; spring-carrier)",
	[PT_S0] = "spring/damper end on the body (optional)",
};

const char *kind_point_summary(enum geom_kind k, int pt)
{
	const char *s = NULL;
	if (pt >= 0 && pt < PT_COUNT) {
		s = kind_get(k)->point_summary[pt];
		if (!s)
			s = accessory_summary[pt];
	}
	return s ? s : "";
}

const char *kind_optional_list(enum geom_kind k)
{
	static char buf[256];
	const char *names[PT_COUNT];
	int n = 0;
	for (int i = 0; i < PT_COUNT; i++)
		if (kind_uses(k, i) && !kind_requires(k, i))
			names[n++] = geom_point_name(i);
	join(buf, sizeof buf, names, n, " and ");
	return buf;
}

static const char *check_points(const struct geom *g)
{
	static char msg[96];
	for (int i = 0; i < PT_COUNT; i++) {
		if (kind_requires(g->kind, i) && !geom_has(g, i)) {
			snprintf(msg, sizeof msg, "point %s is not defined", geom_point_name(i));
			return msg;
		}
		if (geom_has(g, i) && !v3_finite(g->pt[i]))
			return "a point has a non-finite coordinate";
	}
	return NULL;
}

const char *kind_check(const struct geom *g)
{
	const struct kind *k = kind_get(g->kind);
	const char *why = check_points(g);
	if (why)
		return why;
	if (!(g->radius > 0) || !isfinite(g->radius))
		return "wheel radius must be positive";
	return k->check ? k->check(g) : NULL;
}

int kind_fits(enum geom_kind k, enum geom_kind of)
{
	return !kind_get(of)->steers || kind_get(k)->steers;
}

/* The first kind from k + from on, cyclically, that fits k's axle and
 * can be built. */
static enum geom_kind buildable_from(enum geom_kind k, int from)
{
	for (int n = 0; n < GEOM_NKINDS - 1; n++) {
		int i = ((int)k + from + n) % GEOM_NKINDS;
		if (i != (int)k && kind_fits((enum geom_kind)i, k) && registry[i]->equiv)
			return (enum geom_kind)i;
	}
	return k;
}

enum geom_kind kind_other(enum geom_kind k)
{
	return buildable_from(k, GEOM_NKINDS - (int)k);
}

enum geom_kind kind_next(enum geom_kind k)
{
	return buildable_from(k, 1);
}

double kind_link_length(const struct geom *g, const struct kind_link *l)
{
	int a = (int)l->a, b = geom_has(g, (int)l->b) ? (int)l->b : (int)l->alt;

	if (!geom_has(g, a) || !geom_has(g, b))
		return NAN;
	return v3_dist(g->pt[a], g->pt[b]);
}

int kind_dof(const struct kind *k)
{
	return 6 * k->bodies - (5 * (k->revolute + k->prismatic) + 4 * k->universal +
	                        3 * k->spherical);
}
