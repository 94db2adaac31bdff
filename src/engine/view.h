/* view.h - the views of the mechanism: front, side, top and 3-D, and how
 * each one projects the hard-point frame.
 *
 * A 2-D view draws two coordinates of the hard-point frame as they are
 * (so every drawn number is a solver's number, and the axes read in the
 * frame the points are typed in), and says which way each one runs on the
 * picture so that the car is seen as a person sees it, whatever the
 * frame: the front view from ahead of the car (its left on the right of
 * the picture), the side view from its left (forward on the left), the
 * top view from above (forward on the left, the car's left at the
 * bottom, under the side view as in a drawing).  The 3-D view is seen
 * from a direction given by an azimuth and an elevation (the settings
 * view-azimuth and view-elevation).  No I/O. */
#ifndef HP_VIEW_H
#define HP_VIEW_H

#include "geom.h"

enum view_kind { VIEW_FRONT, VIEW_SIDE, VIEW_TOP, VIEW_3D, VIEW_COUNT };

/* A 2-D view's projection: the coordinate drawn across (u) and up (v),
 * 0 x, 1 y, 2 z of the hard-point frame, and whether it grows to the left
 * (flip_u) or downwards (flip_v) on the picture. */
struct view_proj {
	int u, v;
	int flip_u, flip_v;
};

/* What the views need of the design beyond its geometry: the settings of
 * the view group (param-view.c), held in struct design. */
struct view_spec {
	double azimuth;    /* deg: 3-D view seen from 0 the front, 90 the modelled wheel's outboard side */
	double elevation;  /* deg above the ground plane */
	double frame_ms;   /* an animation's time per frame, ms */
};

void view_spec_init(struct view_spec *v);

/* The name of a view ("front") and its longer title ("front view, seen
 * from ahead"). */
const char *view_name(enum view_kind k);
const char *view_title(enum view_kind k);

/* The projection of a 2-D view in frame f; for VIEW_3D the front view's. */
void view_proj(enum view_kind k, const struct geom_frame *f, struct view_proj *p);

/* The point x projected: (u, v) as view_proj says, unflipped. */
void view_project(const struct view_proj *p, vec3 x, double *u, double *v);

/* +1 along y of the frame is the car's left (+1) or right (-1). */
int view_left_y(const struct geom_frame *f);

/* The unit vector from the scene towards the eye of the 3-D view, in
 * frame f: azimuth from the car's forward towards the modelled wheel's
 * outboard side, elevation above the ground (deg). */
vec3 view_eye(const struct geom_frame *f, double azimuth, double elevation);

/* Whether the hard-point frame is right-handed in the car (x, y, z drawn
 * as a right-handed set show the car unmirrored): 1, else 0. */
int view_right_handed(const struct geom_frame *f);

#endif
