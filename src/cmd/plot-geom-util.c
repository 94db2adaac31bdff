/* plot-geom-util.c - what the builders of plot geometry's picture share
 * (plot-geom-util.h). */
#include "plot-geom-util.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

const struct rig *vb_rig(const struct vbuild *b, int u, int w)
{
	const struct axle *a = &b->sub[u].ax;
	return &a->wheel[w == 0 ? a->mod : 1 - a->mod];
}

int vb_both(const struct vbuild *b)
{
	return b->q->both || b->q->over == OVER_ROLL;
}

void vb_tag(char *buf, size_t size, int u, int w, size_t k, const char *name)
{
	snprintf(buf, size, "s%dw%dp%zu:%s", u, w, k, name);
}

void vb_note(struct vbuild *b, const char *fmt, ...)
{
	size_t n = strlen(b->note);
	va_list ap;

	if (n)
		n += (size_t)snprintf(b->note + n, sizeof b->note - n, "; ");
	if (n >= sizeof b->note)
		return;
	va_start(ap, fmt);
	vsnprintf(b->note + n, sizeof b->note - n, fmt, ap);
	va_end(ap);
}

int vb_inside(vec3 x, vec3 lo, vec3 hi)
{
	for (int i = 0; i < 3; i++)
		if (!(v3_get(x, i) >= v3_get(lo, i) - 1e-9 && v3_get(x, i) <= v3_get(hi, i) + 1e-9))
			return 0;
	return 1;
}

/* Liang-Barsky, in three coordinates. */
int vb_clip(vec3 p0, vec3 p1, vec3 lo, vec3 hi, vec3 *a, vec3 *b)
{
	double t0 = 0, t1 = 1;
	vec3 d = v3_sub(p1, p0);

	for (int i = 0; i < 3; i++) {
		double o = v3_get(p0, i), di = v3_get(d, i), l = v3_get(lo, i), h = v3_get(hi, i);
		if (fabs(di) < 1e-300) {
			if (o < l - 1e-9 || o > h + 1e-9)
				return 0;
			continue;
		}
		double ta = (l - o) / di, tb = (h - o) / di;
		t0 = fmax(t0, fmin(ta, tb));
		t1 = fmin(t1, fmax(ta, tb));
	}
	if (!(t0 < t1))
		return 0;
	*a = v3_axpy(p0, t0, d);
	*b = v3_axpy(p0, t1, d);
	return 1;
}
