/* cmd-plot-req.h - the plot command's request (private to cmd-plot*.c):
 * which characteristic against which input, at which fixed values,
 * against which other designs, as the words of a `plot` line give it. */
#ifndef HP_CMD_PLOT_REQ_H
#define HP_CMD_PLOT_REQ_H

#include "engine.h"
#include "session.h"

#define MAX_AT 16       /* fixed values per plot (at rack ...) */
#define MAX_WITH (CMD_MAX_ARGS / 2) /* designs overlaid: as many as a line holds */
#define MAX_Y 2         /* quantities per plot: the left and the right y axis */
#define MAX_POINTS 100000   /* per curve */
#define MAX_TOTAL 200000    /* per figure: what gnuplot draws in well under its timeout */
#define DEFAULT_INTERVALS 80 /* a default range is drawn with 81 points or more */

enum { Y_STEERING = CH_COUNT, Y_ERROR, Y_GEOMETRY, Y_STUDY /* + study_plot_name's index */ };
enum xaxis { X_TRAVEL, X_RACK, X_STEER, X_INNER, X_ROLL };
enum with_kind { WITH_LOADED, WITH_PRESET, WITH_FILE, WITH_TOPOLOGY };
enum keyword { K_VS, K_AT, K_WITH, K_TITLE, K_POINTS, K_RELATIVE };

struct with { enum with_kind kind; const char *arg; };

struct request {
	int y;                    /* a charac id, Y_STEERING or Y_ERROR */
	int y2;                   /* a second charac id on the right axis, or -1 */
	enum xaxis x;
	struct range range;
	int have_range;
	int at_travel;            /* the fixed values are wheel travel (else rack) */
	double at[MAX_AT];
	int nat;
	struct with with[MAX_WITH];
	int nwith;
	const char *title;        /* NULL: made from the request */
	int points;
	int relative;             /* each curve less its value at x = 0 */
};

/* What a Y word of plot names: a plottable characteristic id, and for the
 * first word also Y_STEERING, Y_ERROR, Y_GEOMETRY (the mechanism itself,
 * plot-geom.h) or a study plot (Y_STUDY + k).  -1
 * after one error line (unknown or ambiguous). */
int plot_quantity(struct session *s, const char *w, int first);

/* The fixed values of a plot against x are rack travel (travel, roll)
 * or wheel travel (rack, steer). */
int plot_at_travel(enum xaxis x);

/* Steering and error: curves of the inner road-wheel angle. */
int plot_steering_y(int y);

/* The designs after a 'with' at argv[*i] (the word after it) into
 * with[*nwith], counted; *i is the word after them.  0, or -1 after one
 * error line. */
int plot_parse_with(struct session *s, int argc, char **argv, int *i, struct with *with, int *nwith);

/* The words of `plot` (argv[0] is "plot") into *q, checked as a whole.
 * 0, or -1 after one error line. */
int plot_parse_request(struct session *s, int argc, char **argv, struct request *q);

/* The swept range: given, or the design's setting drawn finely. */
struct range plot_sweep_range(const struct session *s, const struct request *q);

#endif
