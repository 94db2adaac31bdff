/* loads-case.c - the load cases (loads.h): the standard ones, built from
 * the vehicle data, and the user's.
 *
 * The static corner load W0 is the car's mass on the front axle (its
 * centre of mass rear-cg ahead of the rear axle), halved.  Longitudinal
 * load transfer is m a h / L over the axle; lateral transfer is the front
 * axle's mass times a h / track (the front axle's share of the roll
 * moment taken as its share of the weight: the roll stiffness split is
 * not modelled).  Lateral forces are in proportion to each wheel's load
 * (one friction coefficient); braking force is the front axle's share
 * (brake-front), half on each wheel; drive force is all on the front
 * axle when it is driven.  No I/O. */
#include "loads.h"

#include <ctype.h>
#include <string.h>
#include <strings.h>

#define FORCE_MAX 1e6   /* N: a user case beyond this is refused */
#define MOMENT_MAX 1e5  /* N.m */

struct ctx {
	const struct load_spec *s;
	const struct vehicle *v;
	double w0, mf, h_l, h_t; /* corner load; front axle mass; h / L; h / track */
	double in;               /* ISO y of the modelled wheel's inward direction (+1 left) */
};

typedef void (*builder)(const struct ctx *x, struct load_pair *p);

static struct load_wheel at_rest(double fz)
{
	struct load_wheel w = { 0, 0, fz > 0 ? fz : 0, 0, LOAD_AT_CONTACT };
	return w;
}

static void both(struct load_pair *p, struct load_wheel w)
{
	p->mod = p->other = w;
}

static void b_static(const struct ctx *x, struct load_pair *p)
{
	both(p, at_rest(x->w0));
}

static void b_bump(const struct ctx *x, struct load_pair *p)
{
	both(p, at_rest(x->s->bump * x->w0));
}

/* Deceleration a (g): the front axle's braking force, half a wheel, and
 * the load that moves forward. */
static struct load_wheel braked(const struct ctx *x, double a)
{
	double m = x->v->mass * LOAD_G * a;
	struct load_wheel w = at_rest(x->w0 + 0.5 * m * x->h_l);
	w.fx = -0.5 * x->v->brake_front * m;
	return w;
}

static void b_braking(const struct ctx *x, struct load_pair *p)
{
	both(p, braked(x, x->s->brake));
}

static void b_drive(const struct ctx *x, struct load_pair *p)
{
	double m = x->v->mass * LOAD_G * x->s->drive;
	struct load_wheel w = at_rest(x->w0 - 0.5 * m * x->h_l);
	w.fx = x->v->front_driven ? 0.5 * m : 0;
	both(p, w);
}

/* Lateral acceleration a (g) towards the side dir (ISO y sign) on wheel
 * w whose load grows by sign times the transfer. */
static void turned(const struct ctx *x, struct load_wheel *w, double a, double sign, double dir)
{
	w->fz += sign * x->mf * LOAD_G * a * x->h_t;
	if (w->fz < 0)
		w->fz = 0;
	w->fy = dir * a * w->fz;
}

/* outer: the modelled wheel is on the outside of the turn, whose centre
 * is then inward of it; braking: deceleration a as well. */
static void cornered(const struct ctx *x, struct load_pair *p, double a, int outer, int braking)
{
	double dir = outer ? x->in : -x->in;
	both(p, braking ? braked(x, a) : at_rest(x->w0));
	turned(x, &p->mod, a, outer ? 1 : -1, dir);
	turned(x, &p->other, a, outer ? -1 : 1, dir);
}

static void b_outer(const struct ctx *x, struct load_pair *p)
{
	cornered(x, p, x->s->corner, 1, 0);
}

static void b_inner(const struct ctx *x, struct load_pair *p)
{
	cornered(x, p, x->s->corner, 0, 0);
}

static void b_turn_outer(const struct ctx *x, struct load_pair *p)
{
	cornered(x, p, x->s->combined, 1, 1);
}

static void b_turn_inner(const struct ctx *x, struct load_pair *p)
{
	cornered(x, p, x->s->combined, 0, 1);
}

/* The modelled wheel strikes: a rearward and an upward force at its
 * centre; the other wheel at rest. */
static void b_pothole(const struct ctx *x, struct load_pair *p)
{
	both(p, at_rest(x->w0));
	p->mod.fx = -x->s->impact_x * x->w0;
	p->mod.fz = x->s->impact_z * x->w0;
	p->mod.at = LOAD_AT_CENTRE;
}

static const struct {
	const char *name, *summary;
	builder build;
} standard[LOAD_STANDARD] = {
	{ "static", "the corner's static load", b_static },
	{ "bump", "bump: load-bump times the static load", b_bump },
	{ "braking", "braking at load-brake g, the load moved forward", b_braking },
	{ "drive", "accelerating at load-drive g (the drive force if front-driven)", b_drive },
	{ "corner-outer", "cornering at load-corner g, this wheel outside the turn", b_outer },
	{ "corner-inner", "cornering at load-corner g, this wheel inside the turn", b_inner },
	{ "brake-turn-outer", "braking and cornering at load-combined g each, this wheel outside", b_turn_outer },
	{ "brake-turn-inner", "braking and cornering at load-combined g each, this wheel inside", b_turn_inner },
	{ "pothole", "a pothole strike: load-impact-x rearward, load-impact-z up at the wheel centre", b_pothole },
};

void loads_spec_init(struct load_spec *s)
{
	memset(s, 0, sizeof *s);
	s->bump = 3;
	s->brake = 1;
	s->drive = 0.5;
	s->corner = 1;
	s->combined = 0.7;
	s->impact_x = 2;
	s->impact_z = 3;
}

int loads_case_count(const struct load_spec *s)
{
	return LOAD_STANDARD + s->n;
}

const char *loads_case_name(const struct load_spec *s, int id)
{
	if (id >= 0 && id < LOAD_STANDARD)
		return standard[id].name;
	return id >= LOAD_STANDARD && id < loads_case_count(s) ? s->user[id - LOAD_STANDARD].name : NULL;
}

const char *loads_case_summary(const struct load_spec *s, int id)
{
	if (id >= 0 && id < LOAD_STANDARD)
		return standard[id].summary;
	return id >= LOAD_STANDARD && id < loads_case_count(s) ? "the user's case, on both wheels" : NULL;
}

int loads_case_find(const struct load_spec *s, const char *name)
{
	for (int i = 0; i < loads_case_count(s); i++)
		if (strcasecmp(name, loads_case_name(s, i)) == 0)
			return i;
	return -1;
}

double loads_corner_static(const struct vehicle *v)
{
	return 0.5 * v->mass * LOAD_G * v->rear_to_cg / v->wheelbase;
}

const char *loads_case_pair(const struct load_spec *s, const struct vehicle *v,
                            const struct geom *g, int id, struct load_pair *out)
{
	struct ctx x = { s, v, loads_corner_static(v), 0, v->cg_height / v->wheelbase,
	                 v->cg_height / vehicle_track(v, g), g->frame.side == SIDE_LEFT ? -1 : 1 };

	if (id < 0 || id >= loads_case_count(s))
		return "no such load case";
	if (id >= LOAD_STANDARD) {
		both(out, s->user[id - LOAD_STANDARD].w);
		return NULL;
	}
	if (!(v->rear_to_cg <= v->wheelbase))
		return "the centre of mass is behind the rear axle's distance (rear-cg > wheelbase)";
	if (!(x.h_t > 0) || !isfinite(x.h_t))
		return "the track is not known (set track)";
	x.mf = v->mass * v->rear_to_cg / v->wheelbase;
	standard[id].build(&x, out);
	return NULL;
}

static int name_ok(const char *name)
{
	size_t n = strlen(name);

	if (n == 0 || n >= LOAD_NAME_MAX || !isalpha((unsigned char)name[0]))
		return 0;
	for (size_t i = 0; i < n; i++)
		if (!isalnum((unsigned char)name[i]) && name[i] != '-' && name[i] != '_')
			return 0;
	return 1;
}

const char *loads_case_check(const char *name, const struct load_wheel *w)
{
	if (!name_ok(name))
		return "a case name is a letter, then up to 22 letters, digits, '-' or '_'";
	for (int i = 0; i < LOAD_STANDARD; i++)
		if (strcasecmp(name, standard[i].name) == 0)
			return "that is the name of a standard case";
	if (!isfinite(w->fx) || !isfinite(w->fy) || !isfinite(w->fz) || !isfinite(w->mz))
		return "a force or moment is not a finite number";
	if (fabs(w->fx) > FORCE_MAX || fabs(w->fy) > FORCE_MAX || fabs(w->fz) > FORCE_MAX)
		return "a force beyond 1e6 N (100 t) is not a load case";
	if (fabs(w->mz) > MOMENT_MAX)
		return "an aligning moment beyond 1e5 N.m is not a load case";
	return NULL;
}

int loads_case_set(struct load_spec *s, const char *name, const struct load_wheel *w)
{
	int id = loads_case_find(s, name), k;

	if (id >= LOAD_STANDARD)
		k = id - LOAD_STANDARD;
	else if (s->n < LOAD_USER_MAX)
		k = s->n++;
	else
		return -1;
	memset(&s->user[k], 0, sizeof s->user[k]);
	memcpy(s->user[k].name, name, strnlen(name, LOAD_NAME_MAX - 1));
	s->user[k].w.fx = w->fx; /* field by field: the design is compared byte by byte */
	s->user[k].w.fy = w->fy;
	s->user[k].w.fz = w->fz;
	s->user[k].w.mz = w->mz;
	s->user[k].w.at = w->at;
	return 0;
}

int loads_case_delete(struct load_spec *s, const char *name)
{
	int id = loads_case_find(s, name) - LOAD_STANDARD;

	if (id < 0)
		return -1;
	memmove(&s->user[id], &s->user[id + 1], (size_t)(s->n - id - 1) * sizeof s->user[0]);
	s->n--;
	memset(&s->user[s->n], 0, sizeof s->user[s->n]);
	return 0;
}
