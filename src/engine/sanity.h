/* sanity.h - plausibility checks of a design: warnings, not errors.
 *
 * A design can be complete and solvable and still be nonsense: a ball
 * joint above the strut top mount gives a steering axis that points down
 * (caster 135 deg, scrub 3.5 m).  One table of checks, each with its
 * threshold; every warning names the hard points involved.  The design
 * pose (travel 0, rack 0) is solved once for the checks that need it; a
 * design that cannot be solved gets only the checks on its points.
 * No I/O: the command layer prints the warnings, the TUI shows them. */
#ifndef HP_SANITY_H
#define HP_SANITY_H

#include <stddef.h>

#include "geom.h"

enum sanity_id {
	SAN_JOINT_ORDER,     /* lower ball joint at or above the axis's upper point */
	SAN_JOINT_GROUND,    /* lower ball joint below the ground */
	SAN_CASTER,          /* caster outside its plausible range */
	SAN_KPI,             /* kingpin inclination outside its plausible range */
	SAN_SCRUB,           /* |scrub radius| larger than the wheel radius */
	SAN_WHEEL_INBOARD,   /* wheel centre not outboard of every chassis pivot */
	SAN_TIE_ROD_AXIS,    /* tie rod (nearly) through the steering axis */
	SAN_COUNT
};

struct sanity_info {
	const char *name;    /* "caster" */
	const char *what;    /* what it flags, with its threshold, for help */
	double lo, hi;       /* thresholds (deg or mm) where the check has them */
};

struct sanity_warning {
	enum sanity_id id;
	unsigned points;     /* the hard points involved: bit (1 << pt) per enum geom_pt */
	double value;        /* the offending quantity (deg or mm) */
	char text[200];      /* one line, no newline, naming the points */
};

/* Each check gives at most one warning. */
#define SANITY_MAX SAN_COUNT

const struct sanity_info *sanity_info(int id);

/* The hard point at the upper end of kind's steering axis (with A):
 * PT_C0 for the strut, PT_C for the wishbone; -1 for no kind. */
int sanity_axis_top(enum geom_kind kind);

/* Run every check on g into out (room for SANITY_MAX).  Returns the
 * number of warnings; 0 also for a design that is not complete (the
 * points its kind needs), which kind_check reports instead. */
size_t sanity_run(const struct geom *g, struct sanity_warning *out);

/* Bit (1 << id) per warning of w[0..n). */
unsigned sanity_mask(const struct sanity_warning *w, size_t n);

#endif
