/* view.c - the views' projections (view.h). */
#include "view.h"

#include <math.h>

#define RAD (M_PI / 180.0)

static const struct { const char *name, *title; } views[VIEW_COUNT] = {
	[VIEW_FRONT] = { "front", "front view, seen from ahead" },
	[VIEW_SIDE] = { "side", "side view, seen from the left" },
	[VIEW_TOP] = { "top", "top view, seen from above" },
	[VIEW_3D] = { "3d", "3-D view" },
};

void view_spec_init(struct view_spec *v)
{
	v->azimuth = 35;
	v->elevation = 20;
	v->frame_ms = 200;
}

const char *view_name(enum view_kind k)
{
	return views[k < VIEW_COUNT ? k : VIEW_FRONT].name;
}

const char *view_title(enum view_kind k)
{
	return views[k < VIEW_COUNT ? k : VIEW_FRONT].title;
}

int view_left_y(const struct geom_frame *f)
{
	return f->side == SIDE_LEFT ? f->out : -f->out;
}

int view_right_handed(const struct geom_frame *f)
{
	return f->fwd * view_left_y(f) > 0;
}

void view_proj(enum view_kind k, const struct geom_frame *f, struct view_proj *p)
{
	int left = view_left_y(f);

	switch (k) {
	case VIEW_SIDE: /* from the left: forward on the left, z up */
		*p = (struct view_proj){ .u = 0, .v = 2, .flip_u = f->fwd > 0, .flip_v = 0 };
		return;
	case VIEW_TOP: /* from above: forward on the left, the car's left at the bottom */
		*p = (struct view_proj){ .u = 0, .v = 1, .flip_u = f->fwd > 0, .flip_v = left > 0 };
		return;
	default: /* from ahead: the car's left on the right, z up */
		*p = (struct view_proj){ .u = 1, .v = 2, .flip_u = left < 0, .flip_v = 0 };
		return;
	}
}

void view_project(const struct view_proj *p, vec3 x, double *u, double *v)
{
	*u = v3_get(x, p->u);
	*v = v3_get(x, p->v);
}

vec3 view_eye(const struct geom_frame *f, double azimuth, double elevation)
{
	double a = azimuth * RAD, e = elevation * RAD, h = cos(e);
	return v3(h * cos(a) * f->fwd, h * sin(a) * f->out, sin(e));
}
