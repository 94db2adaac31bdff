/* arb.h - the anti-roll bar (thesis section 3.6, eqs. 3-28 and 3-29).
 *
 * The bar's drop link joins L, a point carried by the lower arm or the
 * upright (setting arb-carrier), to L0, the end of a lever that turns with
 * the bar about the bar's axis.  The axis is a line of the body through
 * K along y of the hard-point frame: a straight bar, symmetric about the
 * vehicle centre plane, so both wheels' levers turn about one line.
 *
 * Two models of the lever's rotation when L moves by dz (vertically,
 * relative to the body):
 *   eq. 3-28   asin(dz / l_effective), l_effective the setting arb-lever,
 *              or by default the distance of L0 from the bar's axis;
 *   exact      the lever turns about the axis until |L - L0| is the drop
 *              link's design length again (a cos + b sin = c, on the
 *              design's branch).
 * Either is + when the lever end rises (for a lever that points straight
 * up or down: when it moves forward), the same on both wheels, so the
 * bar's twist is the right lever's rotation minus the left's: + when the
 * body rolls + (right side down).  The thesis prints the sum of the two
 * displacements (docs/case-studies.md).  No I/O. */
#ifndef HP_ARB_H
#define HP_ARB_H

#include "rig.h"

/* l_effective of eq. 3-28 for g, mm: arb-lever, or from L0 and K; NaN if
 * neither is given. */
double arb_lever_length(const struct geom *g);

/* One wheel's bar at a pose: the attachment's vertical movement and its
 * rate (needs L), the twist of eq. 3-28 (L and l_effective) and of the
 * exact lever and link (L, L0, K), each with this wheel alone moving,
 * its rate, and the drop link's lean.  NaN where not defined.  The
 * characteristics (charac.h) arb_dz .. arb_link are these. */
struct arb_wheel {
	double dz, dz_ratio;   /* mm; mm/mm */
	double twist_eq;       /* deg */
	double twist, dtwist;  /* deg; deg/mm */
	double link;           /* deg from the vertical */
};
void arb_wheel(const struct rig *r, const struct chain *c, struct arb_wheel *out);

/* The drop link at chain c by the exact model: its ends L (on its
 * carrier) and L0 (on the lever), and the lever's turn from design.
 * 0 when L, L0 and K do not define it or the link cannot reach the
 * lever there. */
int arb_link_at(const struct rig *r, const struct chain *c, vec3 *L, vec3 *L0, mat3 *lever);

/* The exact lever and link at chain c, for the loads (loads.h): the
 * link's ends L and L0, its carrier's point L moving dL per mm of travel,
 * the lever's turn per mm of travel (rad/mm, + raising its end) and the
 * bar's torque about its axis per N of link tension (N.mm, + raising the
 * lever's end).  Returns 0 when the design has no exact lever and link
 * (L, L0, K), or the link cannot reach the lever here. */
struct arb_link {
	vec3 L, L0, dL;
	double dtheta, lever;
};
int arb_link_rate(const struct rig *r, const struct chain *c, struct arb_link *out);

/* The bar over a body roll (roll.h): the left and the right wheel's
 * bar at roll phi (deg), half the
 * contact-patch distance half_w (mm, eq. 3-27), for the bar of rig r (the
 * modelled wheel's: l_effective, arb-rate).  The roll stiffness is the
 * tangent stiffness k MR^2 of the bar's roll moment k twist MR (virtual
 * work) without the term k twist dMR/dphi: exact at zero roll, where the
 * twist is 0. */
struct arb_roll {
	double twist_eq, ratio_eq; /* eq. 3-28, deg; and its d/d phi (eq. 3-29), deg/deg */
	double twist, ratio;       /* the exact lever and link, deg; deg/deg */
	double roll_k_eq, roll_k;  /* roll stiffness the bar adds, arb-rate x ratio^2, N.m/deg */
};
void arb_roll_terms(const struct rig *r, const struct arb_wheel *left,
                    const struct arb_wheel *right, double phi, double half_w, struct arb_roll *out);

/* The same at the design pose from the modelled wheel alone: w its bar
 * at travel 0, rack 0.  At design the two wheels are
 * mirror images, so each has c's rates, and half the patch distance is
 * the patch's distance from the centre plane. */
void arb_at_design(const struct rig *r, const struct arb_wheel *w, struct arb_roll *out);

#endif
