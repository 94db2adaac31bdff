/* preset-load.h - the unit tests read presets through the program's own
 * loader: the embedded preset text (preset.h) run by the command language
 * (script.c) into a session, so they see every setting the program sees.
 * The tests that use it link libcmd.a. */
#ifndef HP_PRESET_LOAD_H
#define HP_PRESET_LOAD_H

#include <stdio.h>

#include "preset.h"
#include "script.h"
#include "session.h"

static inline void preset_quiet(void *ctx, const char *text) { (void)ctx; (void)text; }

/* The design of preset name (exact name); 0, or -1 with a message on
 * stderr and *d left as design_init makes it. */
static inline int preset_load(const char *name, struct design *d)
{
	const struct preset *p = preset_find(name);
	struct session s;
	int rc = -1;

	design_init(d);
	session_init(&s);
	s.sink.out = s.sink.err = preset_quiet;
	if (p && script_run_text(&s, p->text, name) == 0) {
		*d = s.d;
		rc = 0;
	} else {
		fprintf(stderr, "cannot load preset %s\n", name);
	}
	session_free(&s);
	return rc;
}

/* The preset's wheel and car, the rest of the design at its defaults,
 * and the turning circle the steering tests use: 5500 mm at the CG, the
 * CG 1500 mm ahead of the rear axle. */
static inline void preset_load_wheel(struct design *d, const char *name)
{
	struct design p;
	preset_load(name, &p);
	design_init(d);
	d->g = p.g;
	d->veh = p.veh;
	d->veh.turn_radius = 5500;
	d->veh.rear_to_cg = 1500;
}

/* The name of preset i of the program's table, NULL past the end. */
static inline const char *preset_name(size_t i)
{
	size_t n;
	const struct preset *t = preset_table(&n);
	return i < n ? t[i].name : NULL;
}

#endif
