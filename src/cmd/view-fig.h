/* view-fig.h - a picture of the mechanism for one view: layers of
 * segments, points and labels in the hard-point frame, each layer with its
 * look, and the legend.
 *
 * Pure data.  view-build.c fills it from the engine's poses and sketches
 * (sketch.h); plot-view.c writes it for gnuplot, projecting it as the
 * view says (view.h); the full-screen view's geometry panel (tui-geom.c)
 * draws the same layers in the terminal.  So a layer added to the figure
 * (view-build.c's layer table) shows in every view, in every terminal and
 * in the TUI.  Every item carries a tag naming what it is ("s0w1p2:A":
 * subject 0, wheel 1, pose 2, point A), which gnuplot ignores and the
 * tests read. */
#ifndef HP_VIEW_FIG_H
#define HP_VIEW_FIG_H

#include <stddef.h>

#include "engine.h"

enum vf_kind { VF_LINES, VF_POINTS, VF_LABELS };

/* How a layer is drawn: width, dash and point style (plot-view.c's table). */
enum vf_look {
	VL_BODY,      /* a body of the design: solid, full width */
	VL_GHOST,     /* a body at another pose of a sweep: thin, light */
	VL_OVERLAY,   /* a body of another design: dashed */
	VL_REFERENCE, /* the ground and the centre plane: thin grey */
	VL_CONSTRUCT, /* construction lines: thin dashed */
	VL_MARK,      /* points named by a warning: open circles */
	VL_POINT,     /* construction points (roll centre, instant centres) */
	VL_LABEL,     /* a point's name, at the point */
	VL_NOTE,      /* text alone (a construction's figure) */
	VL_NLOOKS
};

/* part: the enum sketch_part an item draws, or one of these. */
enum { VF_PART_NONE = -1, VF_PART_GROUND = SK_NPARTS, VF_PART_CENTRE, VF_PART_CONSTRUCT };

struct vf_item {
	vec3 a, b;            /* a segment a-b (VF_LINES), else the point a */
	unsigned rgb;         /* colour, 0xRRGGBB */
	int part;             /* enum sketch_part or VF_PART_* */
	int pt;               /* the hard point at a (labels, marks), or -1 */
	char tag[2][24];      /* what a and b are, for the tests: no spaces */
	char text[48];        /* VF_LABELS: the text */
};

struct vf_layer {
	char title[120];      /* its legend entry; "" for none */
	enum vf_kind kind;
	enum vf_look look;
	int subject;          /* 0 the live design; 1.. the designs after 'with' */
	int frame;            /* -1 in every frame, else the animation frame it is in */
	size_t n, cap;
	struct vf_item *it;
};

#define VF_MAX_KEYS 24

/* A legend entry of its own (the colour of a part). */
struct vf_key {
	char title[80];
	unsigned rgb;
	enum vf_look look;
};

struct vfig {
	enum view_kind view;
	struct view_proj proj;        /* 2-D views */
	struct geom_frame frame;      /* the live design's, for the 3-D view */
	double azimuth, elevation;    /* the 3-D view's eye (view.h) */
	char title[320], subtitle[400];
	struct vf_layer *l;
	size_t nl, cap;
	struct vf_key key[VF_MAX_KEYS];
	size_t nkey;
	int nframes;                  /* 1 a still; more: the frames of an animation */
	double frame_ms;              /* an animation's time per frame */
};

void vfig_init(struct vfig *f);
void vfig_free(struct vfig *f);

/* A new, empty layer at the end of f. */
struct vf_layer *vfig_layer(struct vfig *f, enum vf_kind kind, enum vf_look look, int subject,
                            int frame, const char *title);
/* Items: a segment (its ends tagged ta, tb), a point, a label (text at
 * a).  Tags are copied; NULL or "" is "-". */
struct vf_item *vfig_seg(struct vf_layer *l, vec3 a, vec3 b, unsigned rgb, int part, const char *ta,
                         const char *tb);
struct vf_item *vfig_point(struct vf_layer *l, vec3 a, unsigned rgb, int part, int pt, const char *tag);
struct vf_item *vfig_label(struct vf_layer *l, vec3 a, unsigned rgb, int pt, const char *text,
                           const char *tag);
/* A legend entry (ignored past VF_MAX_KEYS or when one of that title is there). */
void vfig_key(struct vfig *f, const char *title, unsigned rgb, enum vf_look look);

/* Items of every layer, in all. */
size_t vfig_items(const struct vfig *f);

/* The box around every item of f (hard-point frame); 0 if there is none. */
int vfig_box(const struct vfig *f, vec3 *lo, vec3 *hi);

/* The colour of a part (Okabe-Ito, as the curves'), and a lighter one. */
unsigned vfig_part_rgb(int part);
unsigned vfig_lighter(unsigned rgb, double towards_white);

#endif
