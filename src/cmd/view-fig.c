/* view-fig.c - the layers of a picture of the mechanism (view-fig.h). */
#include "view-fig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void vfig_init(struct vfig *f)
{
	memset(f, 0, sizeof *f);
	f->nframes = 1;
}

void vfig_free(struct vfig *f)
{
	for (size_t i = 0; i < f->nl; i++)
		free(f->l[i].it);
	free(f->l);
	memset(f, 0, sizeof *f);
}

struct vf_layer *vfig_layer(struct vfig *f, enum vf_kind kind, enum vf_look look, int subject,
                            int frame, const char *title)
{
	struct vf_layer *l;

	if (f->nl == f->cap) {
		f->cap = f->cap ? 2 * f->cap : 16;
		f->l = xrealloc(f->l, f->cap * sizeof *f->l);
	}
	l = &f->l[f->nl++];
	memset(l, 0, sizeof *l);
	l->kind = kind;
	l->look = look;
	l->subject = subject;
	l->frame = frame;
	snprintf(l->title, sizeof l->title, "%s", title ? title : "");
	return l;
}

static struct vf_item *item(struct vf_layer *l, vec3 a, vec3 b, unsigned rgb, int part,
                            const char *ta, const char *tb)
{
	struct vf_item *it;

	if (l->n == l->cap) {
		l->cap = l->cap ? 2 * l->cap : 32;
		l->it = xrealloc(l->it, l->cap * sizeof *l->it);
	}
	it = &l->it[l->n++];
	memset(it, 0, sizeof *it);
	it->a = a;
	it->b = b;
	it->rgb = rgb;
	it->part = part;
	it->pt = -1;
	snprintf(it->tag[0], sizeof it->tag[0], "%s", ta && *ta ? ta : "-");
	snprintf(it->tag[1], sizeof it->tag[1], "%s", tb && *tb ? tb : "-");
	return it;
}

struct vf_item *vfig_seg(struct vf_layer *l, vec3 a, vec3 b, unsigned rgb, int part, const char *ta,
                         const char *tb)
{
	return item(l, a, b, rgb, part, ta, tb);
}

struct vf_item *vfig_point(struct vf_layer *l, vec3 a, unsigned rgb, int part, int pt, const char *tag)
{
	struct vf_item *it = item(l, a, a, rgb, part, tag, tag);
	it->pt = pt;
	return it;
}

struct vf_item *vfig_label(struct vf_layer *l, vec3 a, unsigned rgb, int pt, const char *text,
                           const char *tag)
{
	struct vf_item *it = item(l, a, a, rgb, VF_PART_NONE, tag, tag);
	it->pt = pt;
	snprintf(it->text, sizeof it->text, "%s", text);
	return it;
}

void vfig_key(struct vfig *f, const char *title, unsigned rgb, enum vf_look look)
{
	for (size_t i = 0; i < f->nkey; i++)
		if (strcmp(f->key[i].title, title) == 0)
			return;
	if (f->nkey == VF_MAX_KEYS)
		return;
	snprintf(f->key[f->nkey].title, sizeof f->key[f->nkey].title, "%s", title);
	f->key[f->nkey].rgb = rgb;
	f->key[f->nkey++].look = look;
}

size_t vfig_items(const struct vfig *f)
{
	size_t n = 0;
	for (size_t i = 0; i < f->nl; i++)
		n += f->l[i].n;
	return n;
}

static void grow(vec3 *lo, vec3 *hi, vec3 x)
{
	*lo = v3(fmin(lo->x, x.x), fmin(lo->y, x.y), fmin(lo->z, x.z));
	*hi = v3(fmax(hi->x, x.x), fmax(hi->y, x.y), fmax(hi->z, x.z));
}

int vfig_box(const struct vfig *f, vec3 *lo, vec3 *hi)
{
	int any = 0;

	*lo = v3(INFINITY, INFINITY, INFINITY);
	*hi = v3(-INFINITY, -INFINITY, -INFINITY);
	for (size_t i = 0; i < f->nl; i++)
		for (size_t j = 0; j < f->l[i].n; j++) {
			grow(lo, hi, f->l[i].it[j].a);
			grow(lo, hi, f->l[i].it[j].b);
			any = 1;
		}
	return any;
}

/* Okabe-Ito (as plot-figure.c's curves): one per body, grey for the
 * references, black for constructions. */
unsigned vfig_part_rgb(int part)
{
	static const unsigned rgb[] = {
		[SK_LOWER_ARM] = 0x0072B2, [SK_UPPER_ARM] = 0x56B4E9, [SK_STRUT] = 0xD55E00,
		[SK_UPRIGHT] = 0x000000, [SK_TIE_ROD] = 0x009E73, [SK_RACK] = 0x009E73,
		[SK_SPRING] = 0xCC79A7, [SK_ARB] = 0xE69F00, [SK_TYRE] = 0x555555, [SK_ARM] = 0x0072B2,
		[VF_PART_GROUND] = 0x999999, [VF_PART_CENTRE] = 0x999999, [VF_PART_CONSTRUCT] = 0x882255,
	};
	_Static_assert(sizeof rgb / sizeof rgb[0] == VF_PART_CONSTRUCT + 1, "a colour per part");
	return part >= 0 && part <= VF_PART_CONSTRUCT ? rgb[part] : 0x000000;
}

unsigned vfig_lighter(unsigned rgb, double w)
{
	unsigned out = 0;
	for (int sh = 0; sh <= 16; sh += 8) {
		double c = (double)((rgb >> sh) & 0xff);
		out |= (unsigned)lround(c + (255 - c) * w) << sh;
	}
	return out;
}
