/* mount.h - a point carried rigidly by the lower arm or the upright: the
 * suspension-side end of an accessory (the anti-roll bar's drop link, the
 * spring/damper).
 *
 * Its place at a solved pose and its velocity per mm of wheel travel, at
 * fixed rack, from the chain's own velocity state (the lower arm turns
 * about D-E by theta; the upright moves with A and turns with omega; both
 * per unit theta, divided by the contact patch's rise dTz): exact, no
 * finite differences.  The lower arm is the arm family's (arm.h), the
 * five-link's when its lower links pair at A, the swing arm's (rigid with
 * the upright).  No I/O. */
#ifndef HP_MOUNT_H
#define HP_MOUNT_H

#include "rig.h"

/* Where the design point x0 (hard-point frame) carried by body `on` is at
 * chain c of rig r (*x), and its velocity per mm of travel (*v).  At the
 * design pose *x is x0 exactly.  Returns 0 (and leaves *x, *v) when the
 * contact patch does not rise with the lower arm there, or `on` is the
 * lower arm of a kind without one (a five-link with split lower links). */
int mount_point(const struct rig *r, const struct chain *c, enum geom_carrier on, vec3 x0,
                vec3 *x, vec3 *v);

/* Where x0 carried by body `on` is at chain c, and the body's turn from
 * design (the lower arm's about D-E, or the upright's). */
vec3 mount_place(const struct rig *r, const struct chain *c, enum geom_carrier on, vec3 x0);
mat3 mount_turn(const struct rig *r, const struct chain *c, enum geom_carrier on);

#endif
