/* serial.c - the design file format: a design as the commands that
 * rebuild it.
 *
 * The one place that knows what a design file holds: the topology, every
 * registered setting (param-registry.c), the hard points, the user's load
 * cases, then the cost and the optimizer's problem.  Writing the bytes to a file is save.c's. */
#include "serial.h"

#include "engine.h"
#include "param.h"

static const char axis_name[3] = { 'x', 'y', 'z' };

void design_write_desired(int k, const struct desired *w, struct strbuf *b)
{
	sb_printf(b, "desired %s ", cost_char_name(k));
	if (w->kind == DESIRED_ZERO) {
		sb_add(b, "zero\n");
		return;
	}
	if (w->kind == DESIRED_GAIN) {
		sb_add(b, "gain ");
		sb_num(b, w->gain);
		sb_add(b, "\n");
		return;
	}
	sb_add(b, "table");
	for (int i = 0; i < w->n; i++) {
		sb_add(b, " ");
		sb_num(b, w->t[i]);
		sb_add(b, " ");
		sb_num(b, w->v[i]);
	}
	sb_add(b, "\n");
}

void design_write_operand(const struct operand *o, struct strbuf *b)
{
	if (o->kind == OPD_NUMBER)
		sb_num(b, o->value);
	else if (o->kind == OPD_STATIC)
		sb_add(b, static_name(o->id));
	else if (o->kind == OPD_METRIC)
		sb_add(b, metric_info(o->metric)->name);
	else
		sb_printf(b, "%s.%c", geom_point_name(o->pt), axis_name[o->axis]);
}

void design_write_constraint(const struct constraint *c, struct strbuf *b)
{
	sb_add(b, "constrain ");
	design_write_operand(&c->lhs, b);
	sb_add(b, c->less ? " < " : " > ");
	design_write_operand(&c->rhs, b);
	if (c->range) {
		sb_add(b, c->less ? " < " : " > ");
		design_write_operand(&c->hi, b);
	}
}

static void write_weights(const struct cost_spec *c, struct strbuf *b)
{
	for (int k = 0; k < CC_COUNT; k++) {
		sb_printf(b, "weight %s ", cost_char_name(k));
		sb_num(b, c->w[k]);
		sb_printf(b, "\nweight %s grid", cost_char_name(k));
		for (int i = 0; i < 9; i++) {
			sb_add(b, " ");
			sb_num(b, c->grid[k][i / 3][i % 3]);
		}
		sb_add(b, "\n");
	}
	sb_add(b, "weight steer ");
	sb_num(b, c->w_steer);
	sb_add(b, "\n");
}

static void write_problem(const struct design *d, struct strbuf *b)
{
	const struct problem *p = &d->prob;

	write_weights(&d->cost, b);
	for (int k = 0; k < CC_COUNT; k++)
		design_write_desired(k, &d->cost.want[k], b);
	for (int i = 0; i < PT_COUNT; i++)
		for (int a = 0; a < 3; a++)
			if (p->free[i][a]) {
				sb_printf(b, "free %s.%c ", geom_point_name(i), axis_name[a]);
				sb_num(b, p->lo[i][a]);
				sb_add(b, " ");
				sb_num(b, p->hi[i][a]);
				sb_add(b, "\n");
			}
	for (int i = 0; i < p->ncons; i++) {
		design_write_constraint(&p->cons[i], b);
		sb_add(b, "\n");
	}
}

void design_write_case(const struct load_case *c, struct strbuf *b)
{
	sb_printf(b, "case %s ", c->name);
	sb_num(b, c->w.fx);
	sb_add(b, " ");
	sb_num(b, c->w.fy);
	sb_add(b, " ");
	sb_num(b, c->w.fz);
	if (c->w.mz != 0) {
		sb_add(b, " mz ");
		sb_num(b, c->w.mz);
	}
	if (c->w.at == LOAD_AT_CENTRE)
		sb_add(b, " at wheel-centre");
}

/* One point line; kind: the topology it is kept for, or NULL (active). */
static void write_point(int i, vec3 v, const char *kind, struct strbuf *b)
{
	sb_printf(b, "point %s ", geom_point_name(i));
	sb_num(b, v.x);
	sb_add(b, " ");
	sb_num(b, v.y);
	sb_add(b, " ");
	sb_num(b, v.z);
	if (kind)
		sb_printf(b, " %s", kind);
	sb_add(b, "\n");
}

/* The own points of the other topologies (topo.h): `type` restores them. */
static void write_kept(const struct topo_store *t, struct strbuf *b)
{
	for (int k = 0; k < GEOM_NKINDS; k++)
		for (int i = 0; i < PT_COUNT; i++)
			if (t->has[k] & (1u << i))
				write_point(i, t->pt[k][i], kind_name((enum geom_kind)k), b);
}

void design_write(const struct design *d, struct strbuf *b)
{
	size_t n = param_count();

	sb_printf(b, "type %s\n", kind_name(d->g.kind));
	for (size_t i = 0; i < n; i++) {
		const struct param *p = param_get(i);
		sb_printf(b, "set %s ", p->name);
		param_format(p, d, b);
		sb_add(b, "\n");
	}
	for (int i = 0; i < PT_COUNT; i++)
		if (geom_has(&d->g, i))
			write_point(i, d->g.pt[i], NULL, b);
	write_kept(&d->topo, b);
	for (int i = 0; i < d->loads.n; i++) {
		design_write_case(&d->loads.user[i], b);
		sb_add(b, "\n");
	}
	write_problem(d, b);
}
