/* cmd-cost.c - the cost function and the optimizer's problem: weight,
 * desired, free, fix, constrain, unconstrain, cost; and how they are saved. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "engine.h"
#include "cmd.h"
#include "cost-cmd.h"
#include "handlers.h"
#include "serial.h"

static const char axis_name[3] = { 'x', 'y', 'z' };

/* "A.x" -> point, axis; "A" -> point, axis -1.  -1 after an error. */
int coord_parse(struct session *s, const char *text, int *pt, int *axis)
{
	char name[8];
	const char *dot = strchr(text, '.');
	size_t n = dot ? (size_t)(dot - text) : strlen(text);

	*axis = -1;
	if (n == 0 || n >= sizeof name)
		return session_err(s, "expected POINT or POINT.x|y|z, got '%.40s'", text);
	memcpy(name, text, n);
	name[n] = '\0';
	if ((*pt = geom_point_find(name)) < 0) {
		char dym[80];
		return session_err(s, "unknown point '%.20s'; expected one of %s%s", name, geom_point_list(),
		                   did_you_mean_of(name, geom_point_name, PT_COUNT, dym, sizeof dym));
	}
	if (dot) {
		const char *a = dot + 1;
		if (strlen(a) != 1 || !strchr("xyzXYZ", *a))
			return session_err(s, "expected .x, .y or .z after %s, got '%.20s'", name, dot);
		*axis = (*a | 32) - 'x';
	}
	return 0;
}

int cmd_weight_list(struct session *s)
{
	const struct cost_spec *c = &s->d.cost;
	int w = (int)strlen("char"); /* the name column: the longest of the cost's names */
	for (int k = 0; k < CC_COUNT; k++)
		if ((int)strlen(cost_char_name(k)) > w)
			w = (int)strlen(cost_char_name(k));
	session_out(s, "cost form: %s; steering-target weight %g\n",
	            c->form == FORM_LITERAL ? "literal (eq. 5-2, errors summed before squaring)"
	                                    : "squares (each characteristic squared on its own)", c->w_steer);
	session_out(s, "%-*s %8s   grid: travel %g..%g | %g..%g | %g..%g mm (rows) x steer inner | middle | outer\n",
	            w, "char", "weight", c->bounds[2], c->bounds[3], c->bounds[1], c->bounds[2], c->bounds[0], c->bounds[1]);
	for (int k = 0; k < CC_COUNT; k++) {
		session_out(s, "%-*s %8g  ", w, cost_char_name(k), c->w[k]);
		for (int i = 0; i < 3; i++)
			session_out(s, " %s%g %g %g", i ? "| " : "", c->grid[k][i][0], c->grid[k][i][1], c->grid[k][i][2]);
		session_out(s, "\n");
	}
	return 0;
}

static int set_grid(struct session *s, int k, char **argv)
{
	double g[9];
	_Static_assert(sizeof g == sizeof s->d.cost.grid[0], "W1 ... W9 fill one characteristic's grid");
	for (int i = 0; i < 9; i++) {
		if (arg_number(s, "grid weight", argv[i], &g[i]))
			return -1;
		if (g[i] < 0)
			return session_err(s, "grid weights must be >= 0, got %s", argv[i]);
	}
	for (int c = k < 0 ? 0 : k; c < (k < 0 ? CC_COUNT : k + 1); c++)
		memcpy(s->d.cost.grid[c], g, sizeof g);
	return 0;
}

/* A cost characteristic by exact name or unique prefix (the cost's list,
 * cost_char_name); with extra, also "steer" (CC_COUNT) and "all"
 * (CC_COUNT + 1).  -2 after reporting. */
static int cost_word(struct session *s, const char *what, const char *word, int extra)
{
	char expected[160] = "";
	struct lookup l;
	int rc;

	lookup_init(&l, word);
	for (int i = 0; i < CC_COUNT; i++) {
		lookup_name(&l, cost_char_name(i), i);
		snprintf(expected + strlen(expected), sizeof expected - strlen(expected), "%s%s",
		         i ? ", " : "", cost_char_name(i));
	}
	if (extra) {
		lookup_name(&l, "steer", CC_COUNT);
		lookup_name(&l, "all", CC_COUNT + 1);
		snprintf(expected + strlen(expected), sizeof expected - strlen(expected), ", steer or all");
	}
	rc = lookup_result(&l);
	if (rc == LOOKUP_NONE || rc == LOOKUP_AMBIGUOUS) {
		lookup_error(s, what, rc, &l, word, expected);
		return -2;
	}
	return rc == CC_COUNT + 1 ? -1 : rc;
}

int cmd_weight(struct session *s, int argc, char **argv)
{
	int k;
	double v;

	if (argc == 1)
		return cmd_weight_list(s);
	if ((k = cost_word(s, "characteristic", argv[1], 1)) == -2)
		return -1;
	if (argc == 12 && strcasecmp(argv[2], "grid") == 0 && k != CC_COUNT)
		return set_grid(s, k, argv + 3);
	if (argc != 3 || k == -1)
		return session_err(s, "usage: weight NAME VALUE | weight NAME|all grid W1 ... W9");
	if (arg_number(s, "weight", argv[2], &v))
		return -1;
	if (v < 0)
		return session_err(s, "a weight must be >= 0, got %s", argv[2]);
	if (k == CC_COUNT)
		s->d.cost.w_steer = v;
	else
		s->d.cost.w[k] = v;
	return 0;
}

static int desired_table(struct session *s, struct desired *w, int argc, char **argv)
{
	if (argc < 4 || argc % 2 || argc / 2 > DESIRED_MAX)
		return session_err(s, "a table takes 2 to %d pairs TRAVEL VALUE", DESIRED_MAX);
	w->n = 0;
	for (int i = 0; i < argc; i += 2) {
		if (arg_number(s, "travel", argv[i], &w->t[w->n]) || arg_number(s, "value", argv[i + 1], &w->v[w->n]))
			return -1;
		if (w->n > 0 && !(w->t[w->n] > w->t[w->n - 1]))
			return session_err(s, "table travels must increase (%s after %g)", argv[i], w->t[w->n - 1]);
		w->n++;
	}
	w->kind = DESIRED_TABLE;
	return 0;
}

/* The desired curves of characteristics from..to, as saved. */
static int list_desired(struct session *s, int from, int to)
{
	struct strbuf b;
	sb_init(&b);
	for (int k = from; k <= to; k++)
		design_write_desired(k, &s->d.cost.want[k], &b);
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
	return 0;
}

int cmd_desired(struct session *s, int argc, char **argv)
{
	int k = argc > 1 ? cost_word(s, "characteristic", argv[1], 0) : 0;
	struct desired w = { 0 };

	if (argc == 1)
		return list_desired(s, 0, CC_COUNT - 1);
	if (k < 0)
		return -1;
	if (argc == 2)
		return list_desired(s, k, k);
	if (strcasecmp(argv[2], "zero") == 0 && argc == 3)
		w.kind = DESIRED_ZERO;
	else if (strcasecmp(argv[2], "gain") == 0 && argc == 4) {
		if (arg_number(s, "gain", argv[3], &w.gain))
			return -1;
		w.kind = DESIRED_GAIN;
	} else if (strcasecmp(argv[2], "table") == 0) {
		if (desired_table(s, &w, argc - 3, argv + 3) < 0)
			return -1;
	} else
		return session_err(s, "usage: desired NAME zero | gain G | table T1 V1 T2 V2 ...");
	s->d.cost.want[k] = w;
	return 0;
}

static void list_free(struct session *s)
{
	const struct problem *p = &s->d.prob;
	int any = 0;
	for (int i = 0; i < PT_COUNT; i++)
		for (int a = 0; a < 3; a++)
			if (p->free[i][a]) {
				session_out(s, "  %s.%c  %10.3f  in [%g, %g]\n", geom_point_name(i), axis_name[a],
				            v3_get(s->d.g.pt[i], a), p->lo[i][a], p->hi[i][a]);
				any = 1;
			}
	if (!any)
		session_out(s, "no free coordinates (every point is fixed)\n");
}

static int free_bounds(struct session *s, int argc, char **argv, int *absolute, double *lo, double *hi)
{
	const char *t = argc > 2 ? argv[2] : "100";
	*absolute = 0;
	if (argc == 4) {
		*absolute = 1;
		if (arg_number(s, "LO", argv[2], lo) || arg_number(s, "HI", argv[3], hi))
			return -1;
		if (!(*lo < *hi))
			return session_err(s, "LO must be less than HI");
		return 0;
	}
	if (!strncmp(t, "+-", 2) || !strncmp(t, "\xc2\xb1", 2))
		t += 2;
	else if (*t == '+' || *t == '-')
		t++;
	if (arg_number(s, "RANGE", t, hi))
		return -1;
	if (!(*hi > 0))
		return session_err(s, "RANGE must be > 0");
	*lo = -*hi;
	return 0;
}

int cmd_free(struct session *s, int argc, char **argv)
{
	int pt, axis, absolute;
	double lo, hi;

	if (argc == 1) {
		list_free(s);
		return 0;
	}
	if (argc > 4 || coord_parse(s, argv[1], &pt, &axis) < 0 || free_bounds(s, argc, argv, &absolute, &lo, &hi) < 0)
		return argc > 4 ? session_err(s, "usage: free POINT[.x|.y|.z] [+-RANGE | LO HI]") : -1;
	if (pt == PT_P)
		return session_err(s, "P stays fixed: the wheel centre comes from earlier design stages (thesis eq. 5-15)");
	if (!geom_has(&s->d.g, pt))
		return session_err(s, "point %s is not defined", geom_point_name(pt));
	if (absolute && axis < 0)
		return session_err(s, "LO HI bounds need one coordinate (POINT.x, .y or .z)");
	for (int a = axis < 0 ? 0 : axis; a <= (axis < 0 ? 2 : axis); a++) {
		double v = v3_get(s->d.g.pt[pt], a);
		double l = absolute ? lo : v + lo, h = absolute ? hi : v + hi;
		l = fmax(l, -ARG_NUMBER_MAX);  /* bounds stay numbers a file can hold */
		h = fmin(h, ARG_NUMBER_MAX);
		if (!(l < h))
			return session_err(s, "the bounds of %s.%c would be empty: [%.17g, %.17g]",
			                   geom_point_name(pt), axis_name[a], l, h);
		if (v < l || v > h)
			return session_err(s, "bounds [%g, %g] do not contain the current %s.%c = %g", l, h,
			                   geom_point_name(pt), axis_name[a], v);
		s->d.prob.free[pt][a] = 1;
		s->d.prob.lo[pt][a] = l;
		s->d.prob.hi[pt][a] = h;
	}
	return 0;
}

int cmd_fix(struct session *s, int argc, char **argv)
{
	int pt, axis;

	(void)argc;
	if (strcasecmp(argv[1], "all") == 0) {
		memset(s->d.prob.free, 0, sizeof s->d.prob.free);
		return 0;
	}
	if (coord_parse(s, argv[1], &pt, &axis) < 0)
		return -1;
	for (int a = axis < 0 ? 0 : axis; a <= (axis < 0 ? 2 : axis); a++)
		s->d.prob.free[pt][a] = 0;
	return 0;
}

/* The statics' names, joined by sep (from the statics' own table). */
static const char *static_list(char *buf, size_t size, const char *sep)
{
	size_t n = 0;
	buf[0] = '\0';
	for (int i = 0; i < ST_COUNT && n < size; i++)
		n += (size_t)snprintf(buf + n, size - n, "%s%s", i ? sep : "", static_name((enum static_id)i));
	return buf;
}

static const char *static_name_at(int i)
{
	return static_name((enum static_id)i);
}

static int parse_operand(struct session *s, const char *text, struct operand *o)
{
	char names[128];
	char *end;
	int id;

	memset(o, 0, sizeof *o);
	o->value = strtod(text, &end);
	if (end != text && *end == '\0') {
		o->kind = OPD_NUMBER;
		return arg_number(s, "number", text, &o->value);
	}
	if ((id = static_find(text)) >= 0) {
		o->kind = OPD_STATIC;
		o->id = (enum static_id)id;
		return 0;
	}
	if ((id = metric_find(text)) >= 0) {
		o->kind = OPD_METRIC;
		o->metric = id;
		return 0;
	}
	o->kind = OPD_COORD;
	if (!strchr(text, '.') && geom_point_find(text) < 0) {
		char dym[80];
		if (!*did_you_mean_metric(text, dym, sizeof dym))
			did_you_mean_of(text, static_name_at, ST_COUNT, dym, sizeof dym);
		return session_err(s, "unknown operand '%.40s': expected POINT.x|y|z, a number, a static "
		                   "(%s) or a metric (help metrics)%s", text, static_list(names, sizeof names, " "), dym);
	}
	if (coord_parse(s, text, &o->pt, &o->axis) < 0)
		return -1;
	if (o->axis < 0)
		return session_err(s, "a constraint compares one coordinate: %s.x, .y or .z", text);
	return 0;
}

/* Which operand of c this design cannot evaluate (a metric whose points
 * it lacks), or NULL. */
static const char *undefined_operand(const struct design *d, const struct constraint *c)
{
	if (isnan(operand_value(d, &c->lhs)))
		return "the left-hand side";
	if (isnan(operand_value(d, &c->rhs)))
		return c->range ? "the middle" : "the right-hand side";
	if (c->range && isnan(operand_value(d, &c->hi)))
		return "the right-hand side";
	return NULL;
}

static void list_constraints(struct session *s)
{
	const struct problem *p = &s->d.prob;
	if (p->ncons == 0)
		session_out(s, "no constraints\n");
	for (int i = 0; i < p->ncons; i++) {
		struct strbuf b;
		double v = constraint_violation(&s->d, &p->cons[i]);
		const char *undef = undefined_operand(&s->d, &p->cons[i]);
		sb_init(&b);
		design_write_constraint(&p->cons[i], &b);
		if (undef)
			session_out(s, "  %2d  %-28s NOT DEFINED: %s cannot be evaluated on this design\n",
			            i + 1, sb_str(&b) + strlen("constrain "), undef);
		else
			session_out(s, "  %2d  %-28s %s (%+.4g)\n", i + 1, sb_str(&b) + strlen("constrain "),
			            v <= 0 ? "holds" : "VIOLATED", -v);
		sb_free(&b);
	}
}

/* "<" or "<=" 1, ">" or ">=" 0, else -1 after an error. */
static int comparison(struct session *s, const char *op)
{
	if (!strcmp(op, "<") || !strcmp(op, "<="))
		return 1;
	if (!strcmp(op, ">") || !strcmp(op, ">="))
		return 0;
	return session_err(s, "expected < or > between the operands, got '%.10s'", op);
}

/* The operands of LHS < RHS [< HI], of LHS > RHS [> HI] and of X between
 * LO HI (the range LO < X < HI), into c. */
static int parse_constraint(struct session *s, int argc, char **argv, struct constraint *c)
{
	char names[128];
	int less2;

	if (argc == 5 && strcasecmp(argv[2], "between") == 0) {
		c->less = c->range = 1;
		if (parse_operand(s, argv[3], &c->lhs) < 0 || parse_operand(s, argv[1], &c->rhs) < 0 ||
		    parse_operand(s, argv[4], &c->hi) < 0)
			return -1;
	} else if (argc == 4 || argc == 6) {
		if ((c->less = comparison(s, argv[2])) < 0 || parse_operand(s, argv[1], &c->lhs) < 0 ||
		    parse_operand(s, argv[3], &c->rhs) < 0)
			return -1;
		if (argc == 6) {
			if ((less2 = comparison(s, argv[4])) < 0)
				return -1;
			if (less2 != c->less)
				return session_err(s, "a range goes one way: LO < X < HI or HI > X > LO, got '%s' then '%s'",
				                   argv[2], argv[4]);
			c->range = 1;
			if (parse_operand(s, argv[5], &c->hi) < 0)
				return -1;
		}
	} else
		return session_err(s, "usage: constrain LHS < RHS | LHS > RHS | LO < X < HI | X between LO HI "
		                   "(a coordinate A.y, a number, a static %s, or a metric: help metrics)",
		                   static_list(names, sizeof names, "|"));
	if (c->range && c->lhs.kind == OPD_NUMBER && c->hi.kind == OPD_NUMBER &&
	    !(c->less ? c->lhs.value < c->hi.value : c->lhs.value > c->hi.value))
		return session_err(s, "the range is empty: %g to %g", c->lhs.value, c->hi.value);
	return 0;
}

int cmd_constrain(struct session *s, int argc, char **argv)
{
	struct constraint c;
	struct problem *p = &s->d.prob;

	memset(&c, 0, sizeof c); /* its padding too: designs are compared bytewise */
	if (argc == 1) {
		list_constraints(s);
		return 0;
	}
	if (parse_constraint(s, argc, argv, &c) < 0)
		return -1;
	if (p->ncons == CONSTRAINT_MAX)
		return session_err(s, "at most %d constraints", CONSTRAINT_MAX);
	p->cons[p->ncons++] = c;
	if (undefined_operand(&s->d, &c))
		session_warn(s, "%s is not defined on this design (its points are missing: help metrics); "
		             "until it is, the constraint counts as violated",
		             isnan(operand_value(&s->d, &c.lhs)) ? argv[argc == 5 ? 3 : 1]
		             : isnan(operand_value(&s->d, &c.rhs)) ? argv[argc == 5 ? 1 : 3] : argv[argc == 5 ? 4 : 5]);
	return 0;
}

int cmd_unconstrain(struct session *s, int argc, char **argv)
{
	struct problem *p = &s->d.prob;
	long n;

	(void)argc;
	if (strcasecmp(argv[1], "all") == 0) {
		p->ncons = 0;
		return 0;
	}
	if (arg_count(s, "N", argv[1], 1, p->ncons > 0 ? p->ncons : 1, &n) < 0)
		return -1;
	if (n > p->ncons)
		return session_err(s, "there are no constraints");
	memmove(&p->cons[n - 1], &p->cons[n], (size_t)(p->ncons - n) * sizeof p->cons[0]);
	p->ncons--;
	return 0;
}

static void print_cells(struct session *s, const struct cost_result *r, const struct cost_spec *c)
{
	static const char *const rows[3] = { "bump", "middle", "rebound" };
	session_out(s, "  by interval (travel x steer: inner | middle | outer):\n");
	for (int i = 0; i < 3; i++)
		session_out(s, "    %-8s %5g..%-5g %14.6g %14.6g %14.6g\n", rows[i], c->bounds[2 - i], c->bounds[3 - i],
		            r->by_cell[i][0], r->by_cell[i][1], r->by_cell[i][2]);
}

int cmd_cost(struct session *s, int argc, char **argv)
{
	struct cost_result r;
	const struct cost_spec *c = &s->d.cost;

	(void)argc; (void)argv;
	cost_eval(&s->d, &r);
	if (!r.ok)
		return session_err(s, "%s", r.why ? r.why : "the cost cannot be computed");
	session_out(s, "cost %.6g = wheel travel %.6g + steering %.6g", r.total, r.travel_part, r.steer_part);
	if (r.failed)
		session_out(s, " + penalty %.6g (%zu of %zu grid poses cannot be solved)", r.penalty, r.failed, r.poses);
	session_out(s, "\n  form %s; %zu poses over travel %g..%g step %g mm", c->form == FORM_LITERAL ? "literal" : "squares",
	            r.poses, c->bounds[0], c->bounds[3], c->step);
	if (isnan(r.lock))
		session_out(s, " at rack 0 (the axle has no rack: no steering part)\n");
	else
		session_out(s, " x %d rack nodes from right to left full lock (%+.3f..%+.3f mm)\n", c->nodes,
		            -r.lock, r.lock);
	session_out(s, "  by characteristic%s:", c->form == FORM_LITERAL ? " (each alone)" : "");
	for (int k = 0; k < CC_COUNT; k++)
		session_out(s, " %s %.6g", cost_char_name(k), r.by_char[k]);
	session_out(s, "\n");
	print_cells(s, &r, c);
	session_out(s, "  steering target %s, weight %g: %.6g\n", steer_target_name(s->d.steer.target),
	            c->w_steer, r.steer_part);
	cost_print_shares(s, &r, c, 1);
	return 0;
}
