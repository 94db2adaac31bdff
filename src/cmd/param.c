/* param.c - the walk over the settings tables, and the generic set and
 * format.  The tables are in their modules (param-base.c, ...); the list
 * of them is param-registry.c. */
#include "param.h"
#include "number.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

size_t param_count(void)
{
	size_t ng, n = 0;
	const struct param_group *const *g = param_groups(&ng);

	for (size_t i = 0; i < ng; i++)
		n += g[i]->n;
	return n;
}

const struct param *param_get(size_t i)
{
	size_t ng;
	const struct param_group *const *g = param_groups(&ng);

	for (size_t k = 0; k < ng; k++) {
		if (i < g[k]->n)
			return &g[k]->rows[i];
		i -= g[k]->n;
	}
	return NULL;
}

const struct param *param_find(const char *name, struct lookup *l)
{
	struct lookup mine;
	size_t ng;
	const struct param_group *const *g = param_groups(&ng);
	int id;

	if (!l)
		l = &mine;
	lookup_init(l, name);
	for (size_t k = 0, i = 0; k < ng; k++) /* by group: param_get(i) walks the groups */
		for (size_t j = 0; j < g[k]->n; j++, i++)
			lookup_name(l, g[k]->rows[j].name, (int)i);
	id = lookup_result(l);
	return id >= 0 ? param_get((size_t)id) : NULL;
}

static void *field(const struct param *p, struct design *d)
{
	return (char *)d + p->offset;
}

static const void *cfield(const struct param *p, const struct design *d)
{
	return (const char *)d + p->offset;
}

static const char *number(const char *text, double lo, double hi, double *out)
{
	static char why[120];
	double x = 0;

	switch (number_parse(text, &x)) {
	case NUMBER_SYNTAX:
		snprintf(why, sizeof why, "expected a number, got '%.40s'", text);
		return why;
	case NUMBER_HEX:
		snprintf(why, sizeof why, "'%.40s' is hexadecimal; only decimal numbers are read", text);
		return why;
	case NUMBER_INFINITE:
		snprintf(why, sizeof why, "'%.40s' is not a finite number", text);
		return why;
	case NUMBER_OK:
		break;
	}
	if (x < lo || x > hi) {
		snprintf(why, sizeof why, "%.40s is out of range (%g to %g)", text, lo, hi);
		return why;
	}
	*out = x;
	return NULL;
}

static const char *set_range(const struct param *p, struct range *r, char **argv)
{
	struct range v;
	const char *why;

	if ((why = number(argv[0], p->lo, p->hi, &v.from)) ||
	    (why = number(argv[1], p->lo, p->hi, &v.to)) ||
	    (why = number(argv[2], 1e-3, p->hi - p->lo, &v.step)))
		return why;
	if (sweep_count(&v) == 0 || sweep_count(&v) > 10001)
		return "the range has too many points (at most 10001)";
	*r = v;
	return NULL;
}

static const char *set_bounds(const struct param *p, double *out, char **argv)
{
	double v[4];
	const char *why;

	for (int i = 0; i < 4; i++) {
		if ((why = number(argv[i], p->lo, p->hi, &v[i])))
			return why;
		if (i && !(v[i] > v[i - 1]))
			return "the four bounds must increase";
	}
	memcpy(out, v, sizeof v);
	return NULL;
}

static const char *set_int(const struct param *p, int *out, const char *text)
{
	double v;
	const char *why = number(text, p->lo, p->hi, &v);

	if (why)
		return why;
	if (v != floor(v))
		return "expected a whole number";
	*out = (int)v;
	return NULL;
}

static const char *set_choice(const struct param *p, int *out, const char *text)
{
	static char why[sizeof ((struct lookup *)0)->could + 100];
	char list[300];
	struct lookup l;
	int v, rc = choice_lookup(p->words, text, &v, &l);

	if (rc == 0) {
		*out = v;
		return NULL;
	}
	if (rc == LOOKUP_AMBIGUOUS) {
		snprintf(why, sizeof why, "ambiguous value: %.40s, could be: %s", text, l.could);
		return why;
	}
	choice_join(p->words, ", ", " or ", list, sizeof list);
	snprintf(why, sizeof why, "expected %s", list);
	return why;
}

/* A direction: three numbers, not all 0, or auto. */
#define AXIS_MAX 1e6
static const char *set_axis(vec3 *out, int argc, char **argv)
{
	double v[3];
	const char *why;

	if (argc == 1 && strcasecmp(argv[0], "auto") == 0) {
		*out = v3(0, 0, 0);
		return NULL;
	}
	if (argc != 3)
		return "expected a direction DX DY DZ, or auto";
	for (int i = 0; i < 3; i++)
		if ((why = number(argv[i], -AXIS_MAX, AXIS_MAX, &v[i])))
			return why;
	if (v[0] == 0 && v[1] == 0 && v[2] == 0)
		return "the direction 0 0 0 has no direction (auto: along the link)";
	*out = v3(v[0], v[1], v[2]);
	return NULL;
}

const char *param_set(const struct param *p, struct design *d, int argc, char **argv)
{
	void *f = field(p, d);
	int want = p->kind == P_RANGE ? 3 : p->kind == P_BOUNDS ? 4 : 1;

	if (p->kind == P_AXIS)
		return set_axis(f, argc, argv);
	if (argc != want)
		return p->kind == P_RANGE ? "expected three numbers: FROM TO STEP"
		     : p->kind == P_BOUNDS ? "expected four increasing numbers" : "expected one value";
	switch (p->kind) {
	case P_NUMBER:
		return number(argv[0], p->lo, p->hi, f);
	case P_TRACK:
		if (strcasecmp(argv[0], "auto") == 0) {
			*(double *)f = 0;
			return NULL;
		}
		return number(argv[0], p->lo, p->hi, f);
	case P_LIMIT:
		if (strcasecmp(argv[0], "none") == 0) {
			*(double *)f = NAN;
			return NULL;
		}
		return number(argv[0], p->lo, p->hi, f);
	case P_AXIS:
		break;
	case P_RANGE:
		return set_range(p, f, argv);
	case P_BOUNDS:
		return set_bounds(p, f, argv);
	case P_INT:
		return set_int(p, f, argv[0]);
	case P_CHOICE:
		return set_choice(p, f, argv[0]);
	}
	return "unknown setting kind";
}

static void format_numbers(const double *v, int n, struct strbuf *b)
{
	for (int i = 0; i < n; i++) {
		if (i)
			sb_add(b, " ");
		sb_num(b, v[i]);
	}
}

void param_format(const struct param *p, const struct design *d, struct strbuf *b)
{
	const void *f = cfield(p, d);
	const struct range *r = f;
	const char *name;

	switch (p->kind) {
	case P_NUMBER: sb_num(b, *(const double *)f); break;
	case P_TRACK:
		if (*(const double *)f > 0)
			sb_num(b, *(const double *)f);
		else
			sb_add(b, "auto");
		break;
	case P_CHOICE:
		name = choice_name(p->words, *(const int *)f);
		sb_add(b, name ? name : "?");
		break;
	case P_LIMIT:
		if (isnan(*(const double *)f))
			sb_add(b, "none");
		else
			sb_num(b, *(const double *)f);
		break;
	case P_AXIS: {
		const vec3 *v = f;
		if (v->x == 0 && v->y == 0 && v->z == 0)
			sb_add(b, "auto");
		else
			format_numbers((const double[]){ v->x, v->y, v->z }, 3, b);
		break;
	}
	case P_INT: sb_printf(b, "%d", *(const int *)f); break;
	case P_BOUNDS: format_numbers(f, 4, b); break;
	case P_RANGE: format_numbers((const double[]){ r->from, r->to, r->step }, 3, b); break;
	}
}
