/* param-view.c - the settings of the geometry views (view.h, `help
 * geometry`): where the 3-D view is seen from and an animation's time
 * per frame.  Registered in param-registry.c. */
#include "param.h"

#define V(f) offsetof(struct design, view.f)

static const struct param view[] = {
	{ "view-azimuth", P_NUMBER, "deg", -360, 360, V(azimuth), "3-D view seen from: 0 ahead of the car, 90 the modelled wheel's outboard side", NULL },
	{ "view-elevation", P_NUMBER, "deg", -90, 90, V(elevation), "3-D view seen from this angle above the ground", NULL },
	{ "frame-delay", P_NUMBER, "ms", 10, 10000, V(frame_ms), "an animated plot's time per frame (term gif FILE animate)", NULL },
};
PARAM_GROUP(view_params, "view", view);
