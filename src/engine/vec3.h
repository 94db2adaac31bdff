/* vec3.h - three-vectors and 3x3 rotations, passed by value.
 *
 * The arithmetic the kinematic chain is built from.  Header-only so the
 * solver's inner loop inlines it.  No I/O, no allocation, no libm beyond
 * sqrt. */
#ifndef HP_VEC3_H
#define HP_VEC3_H

#include <math.h>

typedef struct { double x, y, z; } vec3;
typedef struct { vec3 c0, c1, c2; } mat3; /* columns: m*v = c0 vx + c1 vy + c2 vz */

static inline vec3 v3(double x, double y, double z) { vec3 r = { x, y, z }; return r; }
static inline vec3 v3_add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline vec3 v3_sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline vec3 v3_scale(vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline vec3 v3_axpy(vec3 y, double a, vec3 x) /* y + a x */
{ return v3(y.x + a * x.x, y.y + a * x.y, y.z + a * x.z); }
static inline double v3_dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline vec3 v3_cross(vec3 a, vec3 b)
{ return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static inline double v3_norm2(vec3 a) { return v3_dot(a, a); }
static inline double v3_norm(vec3 a) { return sqrt(v3_dot(a, a)); }
static inline double v3_dist(vec3 a, vec3 b) { return v3_norm(v3_sub(a, b)); }
static inline vec3 v3_unit(vec3 a) { return v3_scale(a, 1.0 / v3_norm(a)); }
/* max and min without a libm call; a NaN in either argument wins, so a
 * check built on dmax cannot lose one */
static inline double dmax(double a, double b) { return a > b || a != a ? a : b; }
static inline double dmin(double a, double b) { return a < b || a != a ? a : b; }
static inline int v3_finite(vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }

/* Component 0, 1, 2 (x, y, z) of a vector, by value or by address. */
static inline double v3_get(vec3 a, int axis) { return axis == 0 ? a.x : axis == 1 ? a.y : a.z; }
static inline double *v3_at(vec3 *a, int axis) { return axis == 0 ? &a->x : axis == 1 ? &a->y : &a->z; }

static inline vec3 m3_apply(mat3 m, vec3 v)
{
	return v3(m.c0.x * v.x + m.c1.x * v.y + m.c2.x * v.z,
	          m.c0.y * v.x + m.c1.y * v.y + m.c2.y * v.z,
	          m.c0.z * v.x + m.c1.z * v.y + m.c2.z * v.z);
}

static inline mat3 m3_mul(mat3 a, mat3 b)
{
	mat3 r = { m3_apply(a, b.c0), m3_apply(a, b.c1), m3_apply(a, b.c2) };
	return r;
}

static inline mat3 m3_identity(void)
{
	mat3 r = { v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1) };
	return r;
}

/* Rotation about unit axis k by the angle whose cosine and sine are c, s. */
static inline mat3 m3_rot_cs(vec3 k, double c, double s)
{
	double t = 1.0 - c;
	mat3 r = {
		v3(c + t * k.x * k.x, t * k.x * k.y + s * k.z, t * k.x * k.z - s * k.y),
		v3(t * k.x * k.y - s * k.z, c + t * k.y * k.y, t * k.y * k.z + s * k.x),
		v3(t * k.x * k.z + s * k.y, t * k.y * k.z - s * k.x, c + t * k.z * k.z),
	};
	return r;
}

/* The smallest rotation taking unit a onto unit b (undefined for b = -a). */
static inline mat3 m3_rot_between(vec3 a, vec3 b)
{
	vec3 v = v3_cross(a, b);
	double c = v3_dot(a, b), f = 1.0 / (1.0 + c);
	mat3 r = {
		v3(c + f * v.x * v.x, f * v.x * v.y + v.z, f * v.x * v.z - v.y),
		v3(f * v.x * v.y - v.z, c + f * v.y * v.y, f * v.y * v.z + v.x),
		v3(f * v.x * v.z + v.y, f * v.y * v.z - v.x, c + f * v.z * v.z),
	};
	return r;
}

#endif
