/* param.h - the settings table: every parameter of a design as data.
 *
 * One row per setting with its kind, unit, range, default and help; the
 * generic `set` and `show`, `save`, completion and help all read it (tmux's
 * options table).  Values live in struct design. */
#ifndef HP_PARAM_H
#define HP_PARAM_H

#include <stddef.h>

#include "design.h"
#include "strbuf.h"

enum param_kind { P_NUMBER, P_TRACK, P_XSIGN, P_YSIGN, P_SIDE, P_RANGE, P_TARGET, P_FORM, P_BOUNDS, P_BOOL, P_INT };

struct param {
	const char *name;
	enum param_kind kind;
	const char *unit;
	double lo, hi;       /* P_NUMBER, P_TRACK, P_RANGE: allowed values */
	size_t offset;       /* into struct design */
	const char *help;
};

const struct param *param_table(size_t *n);
const struct param *param_find(const char *name); /* exact or unique prefix */

/* Set from words (1; 3 for a range; 4 for cost-bounds).  Returns NULL, or a static
 * one-line reason why the value is not accepted (the design is then
 * unchanged). */
const char *param_set(const struct param *p, struct design *d, int argc, char **argv);

/* The value as it is typed back (for show and save). */
void param_format(const struct param *p, const struct design *d, struct strbuf *b);

#endif
