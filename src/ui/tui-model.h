/* tui-model.h - what the full-screen view shows, computed without a
 * terminal: the numbers of every panel, the curve samples, the text plot
 * and the panel layout.
 *
 * Everything here is plain C over the session and the engine; no curses
 * (only tui-screen.c includes it).  The model reads the design and never
 * writes it: edits go through the command layer in tui-keys.c. */
#ifndef HP_TUI_MODEL_H
#define HP_TUI_MODEL_H

#include <stddef.h>

#include "engine.h"
#include "session.h"
#include "strbuf.h"

/* The characteristics the curve panel cycles through, and the x axes. */
int tui_curve_count(void);
int tui_curve_id(int i);             /* enum charac_id of curve i */
enum tui_axis { AXIS_TRAVEL, AXIS_RACK, AXIS_COUNT };
const char *tui_axis_name(int axis);

/* The characteristics the statics panel shows of the design pose, and
 * those whose range over the travel sweep it shows (a narrow screen the
 * first TUI_NRANGES_NARROW): the model computes their groups (charac.h)
 * and no more. */
#define TUI_NSTATICS 8
#define TUI_NRANGES 6
#define TUI_NRANGES_NARROW 3
extern const int tui_statics_ids[TUI_NSTATICS];
extern const int tui_range_ids[TUI_NRANGES];

/* Whether coordinate axis (0 x, 1 y, 2 z) of point pt is free for the
 * optimizer (1) or fixed (0). */
int tui_point_free(const struct session *s, int pt, int axis);

/* The inner road-wheel angle (deg, left turn, travel 0) where the
 * Ackermann percentage is measured. */
#define TUI_ACK_INNER 20.0

struct tui_model {
	unsigned long gen;          /* s->gen this was computed for; 0: never */
	int rig_ok;                 /* 0: the design cannot be solved at all */
	char why[160];              /* ... and why */

	struct charac at_design;    /* travel 0, rack 0 */
	struct table sweep;         /* over s->d.travel at rack 0 */
	double lo[CH_COUNT], hi[CH_COUNT]; /* over the solved rows; NaN if none */
	size_t nfail;               /* rows not solved */
	enum solve_status fail_status; /* the first failed row's status */
	double fail_travel;

	enum solve_status ack_status; /* of the Ackermann measurement */
	const char *ack_why;        /* reason when ack_status is not OK */
	double ack_rack, ack_pct, ack_out, ack_err;

	struct cost_result cost;    /* as `cost` computes it (ok 0: why) */
	struct sanity_warning warn[SANITY_MAX]; /* as `check` lists them */
	size_t nwarn;

	int curve, axis;            /* what the curve samples are of */
	size_t ncurve, curve_cap;
	double *cx, *cy;            /* samples (cy NaN where not solved) */
	size_t curve_fail;          /* samples not solved */
	enum solve_status curve_status; /* the first failed sample's status */

	double compute_ms;          /* time of the last full computation */

	/* The selected coordinate's sensitivities (tui-sens.c). */
	unsigned long sens_gen;     /* s->gen they are for; 0: none */
	int sens_pt, sens_axis;
	double sens_d[MT_COUNT];    /* d metric / d coordinate, per mm; NaN: not evaluated */
};

void tui_model_init(struct tui_model *m);
void tui_model_free(struct tui_model *m);

/* Recompute everything that depends on the design: statics, ranges,
 * Ackermann, cost (by running the cost command: not while another command
 * runs).  Never reports to the session's sink. */
void tui_model_analyse(struct tui_model *m, struct session *s);

/* Sample curve (index into the curve list) over axis at n points. */
void tui_model_curve(struct tui_model *m, struct session *s, int curve, int axis, size_t n);

/* d metric / d (coordinate axis of point pt) for every metric, as the
 * sensitivity command computes them; kept until the design or the
 * coordinate changes. */
void tui_model_sens(struct tui_model *m, struct session *s, int pt, int axis);

/* ---- the built-in text plot ---- */

enum tui_cell { CELL_BLANK, CELL_AXIS, CELL_LABEL, CELL_ZERO, CELL_CURVE, CELL_FAIL };

struct tui_plot {
	int w, h;
	char *ch;                   /* w*h characters, row by row */
	unsigned char *cls;         /* enum tui_cell of each */
};

/* Draw y over x (n samples, x ascending or descending, NaN y = not
 * solved) into a w x h grid with tick labels.  Failed samples are marked
 * on the x axis.  A grid too small for a plot says so in its text. */
void tui_plot_draw(struct tui_plot *p, int w, int h, const double *x, const double *y, size_t n);
void tui_plot_free(struct tui_plot *p);

/* The same picture from gnuplot's dumb terminal, through the session's
 * gnuplot (plot.c).  Returns 0 with w x h text lines in out, or -1 with a
 * one-line reason in why (gnuplot missing, dead, slow, or a panel smaller
 * than TUI_GNUPLOT_MIN_W x TUI_GNUPLOT_MIN_H: 3 rows of curve, the frame,
 * the tic numbers). */
#define TUI_GNUPLOT_MIN_W 40
#define TUI_GNUPLOT_MIN_H 6
int tui_gnuplot_draw(struct session *s, int w, int h, const double *x, const double *y, size_t n,
                     struct strbuf *out, char *why, size_t whysize);

/* ---- the geometry panel (tui-geom.c) ---- */

/* What a cell of the picture draws: a body (its colour), a reference, a
 * point's name (selected, or named by a warning) or the point itself. */
enum tui_geo_cell {
	GEO_BLANK, GEO_LOWER, GEO_UPPER, GEO_STRUT, GEO_UPRIGHT, GEO_TIE, GEO_ARB, GEO_TYRE, GEO_REF,
	GEO_LABEL, GEO_POINT, GEO_SELECTED, GEO_WARN
};

struct tui_geo {
	int w, h;                   /* cells */
	int braille;                /* each cell 2 x 4 dots (UTF-8); else a character */
	unsigned char *dots;        /* w*h braille dot masks (U+2800 + mask) */
	char *ch;                   /* w*h characters: names, and lines without braille */
	unsigned char *cls;         /* w*h enum tui_geo_cell */
	double mm;                  /* mm per cell across */
	char why[160];              /* "" when drawn, else why not */
};

/* The view of the design pose into a w x h grid, as `plot geometry VIEW`
 * draws it, with the point selected (enum geom_pt, or -1) marked.  A
 * design that cannot be solved leaves its reason in g->why. */
void tui_geo_draw(struct tui_geo *g, struct session *s, enum view_kind view, int w, int h, int braille,
                  int selected);
void tui_geo_free(struct tui_geo *g);

/* Commands of the command layer run inside the view without their
 * messages reaching it: what they print is kept in out and err. */
struct tui_capture {
	struct strbuf out, err;
	struct sink sink;
	const char *cmd;
	struct script_loc *loc;
};
void tui_capture_begin(struct session *s, struct tui_capture *c);
void tui_capture_end(struct session *s, struct tui_capture *c);

/* ---- layout ---- */

#define TUI_MIN_W 80
#define TUI_MIN_H 24

struct tui_rect { int y, x, h, w; };

struct tui_layout {
	int w, h, too_small;
	struct tui_rect title, points, info, curve, geom, message, status;
};

/* Panels of a w x h screen; too_small when below TUI_MIN_W x TUI_MIN_H.
 * With geom set, the geometry panel takes the info panel's place and
 * reaches down to the message line, and the curve is under the points;
 * else geom is empty. */
void tui_layout(int w, int h, int geom, struct tui_layout *l);

#endif
