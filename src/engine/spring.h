/* spring.h - the spring/damper between S (on the lower arm or the
 * upright, setting spring-carrier) and S0 (on the body): its length and
 * motion ratio at a pose.
 *
 * The motion ratio is d(length)/d(wheel travel) at fixed rack, exact
 * (mount.h): negative when the spring shortens in bump, as the strut's
 * own ratio (charac.h, strut_ratio).  No I/O. */
#ifndef HP_SPRING_H
#define HP_SPRING_H

#include "rig.h"

/* 1 if the design defines both ends of the spring/damper. */
int spring_defined(const struct geom *g);

/* The spring's length (mm) and motion ratio at chain c, and the wheel
 * rate (N/mm): the vehicle's spring-rate times the ratio squared, the
 * rate at the contact patch, preload and the change of the ratio aside.
 * Returns 0 (and leaves them) when the spring is not defined. */
int spring_at(const struct rig *r, const struct chain *c, double *len, double *ratio,
              double *wheel_rate);

#endif
