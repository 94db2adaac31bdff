/* equiv.h - the other topology built as an equivalent design.
 *
 * Given a design of one kind, equiv_build places the own points of
 * another kind (its registry entry's .own, built by its .equiv hook) so
 * that at design the steering axis is the same line and the upright's
 * whole velocity state per mm of wheel travel (angular velocity and the
 * velocity of every upright point) is the same.  The shared points (the
 * lower arm, the tie rod, the wheel) are not touched.
 *
 * Why it is exact: both kinds share the lower arm and the tie rod and
 * differ only in the two velocity-constraint rows of the upper link
 * (kind.h, rows).  The velocity state of the source satisfies the
 * shared rows; the hook places the new upper link so that the source's
 * velocity state satisfies its two rows too; the constraints have one
 * solution per unit of travel, so the new design has the same one.
 *
 *   strut -> wishbone: the upper ball joint C goes on the steering axis;
 *     the upper arm pivot axis F-G lies in the plane through C normal to
 *     C's velocity (so C's velocity is that of a point turning about it).
 *   wishbone -> strut: the top mount C0 goes on the steering axis; the
 *     strut axis is the direction of the velocity at C0 of the upright
 *     point there (so that point slides along the strut).
 *
 * What is left free does not change the velocity state, only the second
 * order and beyond (the curvature of the camber and roll-centre curves):
 * struct equiv_spec, the equiv-* settings, with defaults.  No I/O. */
#ifndef HP_EQUIV_H
#define HP_EQUIV_H

#include "velocity.h"

/* The free choices; 0 in a length means its default. */
struct equiv_spec {
	double upper;  /* built wishbone: C above the wheel centre, mm; 0 = the source's C height */
	double arm;    /* built wishbone: upper arm length (C to its pivot axis), mm; 0 = 70 % of the lower arm */
	double sweep;  /* built wishbone: pivot axis turned from D-E's direction in its plane, deg */
	double mount;  /* built strut: top mount C0 above the wheel centre, mm; 0 = 2 wheel radii */
};

/* The default upper-arm length as a share of the lower arm's (the
 * distance of A from the D-E axis): the short-long-arm proportion of the
 * thesis's SUV (290 mm to 400 mm). */
#define EQUIV_ARM_SHARE 0.7

void equiv_spec_init(struct equiv_spec *sp);

/* What a kind's .equiv hook is given: the source design, its steering
 * axis at design (through A along unit k, upward) and its velocity state
 * there. */
struct equiv_ctx {
	const struct geom *src;
	const struct equiv_spec *spec;
	vec3 A, k;
	struct vstate vs;
	double lower;   /* the lower arm's length: A from the D-E axis, mm */
};

/* The point of the steering axis at height z and the unit direction of
 * the velocity there of the upright point at it: NULL, or why there is
 * none (the axis too flat, z not above A, the point at rest). */
const char *equiv_axis_at(const struct equiv_ctx *x, double z, vec3 *at, vec3 *dir);

/* The double wishbone's upper arm built on the source's axis: the upper
 * ball joint C on the steering axis, spec->upper above the wheel centre
 * (default: the height of the source's C, the top of its upright); the
 * pivot axis F-G in the plane through C normal to C's velocity, spec->arm
 * inboard of C (default 70 % of the lower arm), as long as D-E, centred
 * on C0.  For the kinds with an upper arm or links paired at C.  NULL,
 * or why it cannot be placed. */
const char *equiv_upper_arm(const struct equiv_ctx *x, vec3 *C, vec3 *C0, vec3 *F, vec3 *G);

/* How well the built design reproduces the source at design. */
struct equiv_check {
	double w_rel;     /* |w' - w| / |w|: angular velocity per mm of travel */
	double v_rel;     /* |vP' - vP| / |vP|: wheel-centre velocity */
	double axis_mm;   /* largest distance of the built axis from the source's, at A and the top */
};

/* Which own points (kind.h, .own) a design of kind `to` gets from src:
 * dst is src with kind `to`, src's own points cleared and `to`'s built.
 * NULL on success (*chk says how well it matches); else a static reason
 * (dst is then undefined).  The build checks itself: a result off by
 * more than EQUIV_TOL is refused. */
#define EQUIV_TOL 1e-9
const char *equiv_build(const struct geom *src, enum geom_kind to, const struct equiv_spec *sp,
                        struct geom *dst, struct equiv_check *chk);

/* Compare two designs at design (travel 0, rack 0): *chk as above.  NULL,
 * or why one of them cannot be solved there. */
const char *equiv_compare(const struct geom *a, const struct geom *b, struct equiv_check *chk);

#endif
