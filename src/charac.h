/* charac.h - the characteristics of a solved pose, and their descriptors.
 *
 * One table names every characteristic with its unit and definition; the
 * CSV header, `show pose`, plots and the cost all read it.  Signs follow
 * ISO 8855 / DIN 70000 (DESIGN.md section 5).  No I/O. */
#ifndef HP_CHARAC_H
#define HP_CHARAC_H

#include "solve.h"

enum charac_id {
	CH_TRAVEL, CH_RACK, CH_CAMBER, CH_TOE, CH_STEER, CH_TRACK, CH_CASTER,
	CH_KPI, CH_SCRUB, CH_TRAIL, CH_WC_X, CH_WC_Y, CH_WC_Z, CH_STRUT,
	CH_STRUT_RATIO, CH_WHEELBASE, CH_THETA, CH_COUNT
};

struct charac {
	double v[CH_COUNT];       /* NaN where not applicable or not solved */
	enum solve_status status;
};

struct charac_info {
	const char *name;   /* short name: "camber" */
	const char *unit;   /* "deg", "mm", "" */
	const char *column; /* CSV column: "camber_deg" */
	const char *summary;
};

const struct charac_info *charac_info(int id);
/* Find by short name or CSV column name, ignoring case; -1 if unknown. */
int charac_find(const char *name);

/* Characteristics of pose p of rig r.  A failed pose gives its status and
 * NaN for everything but travel and rack. */
void charac_compute(const struct rig *r, const struct pose *p, struct charac *out);

#endif
