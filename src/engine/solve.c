/* solve.c - one pose of the mechanism from wheel travel and rack travel:
 * the common entry points, which check the input and hand the rest to the
 * kind's own solver (its registry entry, kind.h).  No I/O. */
#include "solve.h"

#include "joint.h"
#include "kind.h"

#include <string.h>

#define MAX_INPUT  1e4     /* mm: travel and rack beyond this are refused */

static const struct { const char *code, *reason; } status_text[SOLVE_NSTATUS] = {
	[SOLVE_OK] = { "ok", "solved" },
	[SOLVE_BAD_INPUT] = { "bad-input", "travel or rack is not a finite number within +-10000 mm" },
	[SOLVE_BAD_GEOM] = { "bad-geometry", "the design cannot be assembled" },
	[SOLVE_TIE_ROD] = { "tie-rod", "the tie rod cannot close (B0 out of its reach)" },
	[SOLVE_STRUT] = { "strut", "the strut cannot assemble (C0 too near A for the strut axis offset)" },
	[SOLVE_UPPER_ARM] = { "upper-arm", "the upper arm cannot reach the upright" },
	[SOLVE_LOCKUP] = { "lock-up", "travel beyond the lock-up of the mechanism" },
	[SOLVE_SINGULAR] = { "singular", "the mechanism is at a dead (singular) position" },
	[SOLVE_NO_CONVERGE] = { "no-converge", "the travel root-find did not converge" },
	[SOLVE_CHECK] = { "check", "the solved pose failed its own constraint check" },
	[SOLVE_STROKE] = { "stroke", "the strut or the spring/damper is past its length limit (a bump or rebound stop)" },
	[SOLVE_JOINT] = { "joint-angle", "a ball joint is past its working-angle limit" },
	[SOLVE_NO_RACK] = { "no-rack", "this axle has no rack: rack travel must be 0" },
};

const char *solve_reason(enum solve_status s)
{
	return s < SOLVE_NSTATUS ? status_text[s].reason : "unknown status";
}

const char *solve_code(enum solve_status s)
{
	return s < SOLVE_NSTATUS ? status_text[s].code : "?";
}

enum solve_status solve_setup(struct rig *r, const struct geom *g, const struct vehicle *v,
                              const char **why)
{
	const char *dummy;
	enum solve_status s;

	if (!why)
		why = &dummy;
	memset(r, 0, sizeof *r);
	r->g = *g;
	r->veh = *v;
	r->kind = kind_get(g->kind);
	r->fwd = geom_fwd(g);
	r->out = geom_out(g);
	r->steers = r->kind->steers;
	if ((*why = kind_check(g)) != NULL)
		return SOLVE_BAD_GEOM;
	if ((s = r->kind->prepare(r, why)) != SOLVE_OK) {
		if (!*why)
			*why = solve_reason(s);
		return SOLVE_BAD_GEOM;
	}
	r->camber_s0 = geom_camber_of(r->spin0);
	r->toe_s0 = geom_toe_of(r->fwd, r->out, r->spin0);
	if ((*why = joint_prepare(r)) != NULL)
		return SOLVE_BAD_GEOM;
	return SOLVE_OK;
}

enum solve_status solve_pose(const struct rig *r, double travel, double rack,
                             struct solve_warm *warm, struct pose *out)
{
	out->travel = travel;
	out->rack = rack;
	if (!isfinite(travel) || !isfinite(rack) || fabs(travel) > MAX_INPUT ||
	    fabs(rack) > MAX_INPUT)
		return out->status = SOLVE_BAD_INPUT;
	if (rack != 0 && !r->steers)
		return out->status = SOLVE_NO_RACK;
	out->status = r->kind->solve(r, travel, rack, warm, out);
	if (out->status == SOLVE_OK && r->jt.limited)
		out->status = limit_check(r, &out->c, &out->hit);
	return out->status;
}
