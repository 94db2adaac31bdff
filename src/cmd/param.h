/* param.h - settings: every parameter of a design as data, in per-module
 * tables registered in one place.
 *
 * A module describes its settings as a table of rows (name, kind, unit,
 * range, where the value lives in struct design, help) and registers the
 * table once, in param-registry.c's list.  The generic `set` and `show`,
 * `show params`, `save`, completion and the help tests all walk that list
 * (tmux's options table), so a module adds its settings without touching
 * any of them (HACKING: "Adding a setting").  Names are unique over all
 * tables, and the order of the list is the order of `show params` and of
 * a saved file. */
#ifndef HP_PARAM_H
#define HP_PARAM_H

#include <stddef.h>

#include "engine.h"
#include "strbuf.h"

enum param_kind {
	P_NUMBER,   /* a double within lo..hi */
	P_TRACK,    /* a double within lo..hi, or "auto" (stored as 0) */
	P_RANGE,    /* struct range: FROM TO STEP within lo..hi */
	P_BOUNDS,   /* double[4], increasing, within lo..hi */
	P_INT,      /* an int within lo..hi */
	P_CHOICE,   /* an int-sized field holding a value of words[] */
	P_LIMIT,    /* a double within lo..hi, or "none" (stored as NaN) */
	P_AXIS,     /* a vec3 direction DX DY DZ (each within +-1e6), or "auto" (stored as 0 0 0) */
};

struct param {
	const char *name;
	enum param_kind kind;
	const char *unit;
	double lo, hi;       /* P_NUMBER, P_TRACK, P_RANGE, P_BOUNDS, P_INT */
	size_t offset;       /* into struct design */
	const char *help;
	const struct choice *words; /* P_CHOICE: the words and their values */
};

/* One module's settings. */
struct param_group {
	const char *name;    /* the module: "geometry", "cost", ... */
	const struct param *rows;
	size_t n;
};
#define PARAM_GROUP(ident, gname, table) \
	const struct param_group ident = { gname, table, sizeof table / sizeof table[0] }

/* The registered tables, in order (param-registry.c). */
const struct param_group *const *param_groups(size_t *n);

/* Every setting of every table, in order: i = 0 .. param_count() - 1. */
size_t param_count(void);
const struct param *param_get(size_t i);

/* Exact name, then unique prefix over all tables.  NULL if none; l (may be
 * NULL) keeps the lookup, for "ambiguous" and its candidates. */
const struct param *param_find(const char *name, struct lookup *l);

/* Set from words (1; 3 for a range or an axis given as numbers; 4 for bounds).  Returns NULL, or a static
 * one-line reason why the value is not accepted (the design is then
 * unchanged). */
const char *param_set(const struct param *p, struct design *d, int argc, char **argv);

/* The value as it is typed back (for show and save). */
void param_format(const struct param *p, const struct design *d, struct strbuf *b);

#endif
