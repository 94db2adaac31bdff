/* geom.c - the design value: point names, defaults, edits, mirror.
 *
 * Knows what a design holds; whether it is complete for its kind is the
 * registry's (kind.c); knows nothing about solving or the language. */
#include "geom.h"

#include <math.h>
#include <string.h>
#include <strings.h>

static const char *const pt_names[PT_COUNT] = {
	[PT_A] = "A", [PT_B] = "B", [PT_C] = "C", [PT_C0] = "C0", [PT_D] = "D",
	[PT_E] = "E", [PT_F] = "F", [PT_G] = "G", [PT_B0] = "B0", [PT_P] = "P",
	[PT_L] = "L", [PT_L0] = "L0", [PT_K] = "K", [PT_S] = "S", [PT_S0] = "S0",
	[PT_A2] = "A2", [PT_C2] = "C2",
};

int geom_point_find(const char *name)
{
	for (int i = 0; i < PT_COUNT; i++)
		if (strcasecmp(name, pt_names[i]) == 0)
			return i;
	return -1;
}

const char *geom_point_name(int pt)
{
	return pt >= 0 && pt < PT_COUNT ? pt_names[pt] : "?";
}

const char *geom_point_list(void)
{
	static char buf[8 * PT_COUNT];
	if (!buf[0])
		for (int i = 0; i < PT_COUNT; i++) {
			strcat(buf, i ? " " : "");
			strcat(buf, pt_names[i]);
		}
	return buf;
}

#define BIT(p) (1u << (p))

void geom_init(struct geom *g)
{
	memset(g, 0, sizeof *g);
	g->kind = GEOM_MACPHERSON;
	g->radius = 300.0;
	g->frame.fwd = -1;
	g->frame.out = +1;
	g->frame.side = SIDE_RIGHT;
	for (int j = 0; j < JT_COUNT; j++)
		g->lim.joint_max[j] = NAN;
	g->lim.strut_min = g->lim.strut_max = g->lim.spring_min = g->lim.spring_max = NAN;
}

void geom_set_point(struct geom *g, int pt, vec3 p)
{
	g->pt[pt] = p;
	g->has |= BIT(pt);
}

void geom_clear_point(struct geom *g, int pt)
{
	g->pt[pt] = v3(0, 0, 0);
	g->has &= ~BIT(pt);
}

vec3 geom_fwd(const struct geom *g) { return v3(g->frame.fwd, 0, 0); }
vec3 geom_out(const struct geom *g) { return v3(0, g->frame.out, 0); }

void geom_mirror(const struct geom *src, double centre_y, struct geom *dst)
{
	*dst = *src;
	for (int i = 0; i < PT_COUNT; i++)
		dst->pt[i].y = 2.0 * centre_y - src->pt[i].y;
	for (int j = 0; j < JT_COUNT; j++) /* directions mirror too */
		dst->lim.stud[j].y = -src->lim.stud[j].y;
	dst->frame.out = -src->frame.out;
	dst->frame.side = src->frame.side == SIDE_LEFT ? SIDE_RIGHT : SIDE_LEFT;
}

int geom_out_of_range(const struct geom *g, double limit, int *pt, int *axis)
{
	for (int i = 0; i < PT_COUNT; i++)
		for (int a = 0; geom_has(g, i) && a < 3; a++)
			if (!(fabs(v3_get(g->pt[i], a)) <= limit)) {
				*pt = i;
				*axis = a;
				return 1;
			}
	return 0;
}
