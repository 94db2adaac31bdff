/* plot-subject.c - the designs a plot draws (plot-subject.h).  A file or
 * a preset builds in a child session, where only the commands that set
 * data run (design_build): a design file is data. */
#include "plot-subject.h"

#include <stdio.h>

#include "cmd-topo.h"
#include "design-name.h"
#include "preset.h"

static int load_with(struct session *s, const struct with *w, const char *base, struct subject *sj)
{
	const struct preset *p = NULL;

	if (w->kind == WITH_LOADED) {
		sj->d = s->base;
		snprintf(sj->name, sizeof sj->name, "%s (as loaded)", base);
		return 0;
	}
	if (w->kind == WITH_TOPOLOGY) { /* the other topology: kept or built (cmd-topo.h) */
		enum geom_kind k = kind_other(s->d.g.kind);
		enum topo_done done;
		if (topo_other(s, k, &sj->d, &done) < 0)
			return -1;
		snprintf(sj->name, sizeof sj->name, "%s as %s", base, kind_name(k));
		return 0;
	}
	if (w->kind == WITH_PRESET && !(p = preset_find(w->arg)))
		return preset_unknown(s, w->arg);
	if (design_build(s, p, w->arg, &sj->d) != 0)
		return -1; /* build_design's script reported why, with file:line */
	snprintf(sj->name, sizeof sj->name, "%s", p ? p->name : design_file_base(w->arg));
	return 0;
}

int plot_load_subjects(struct session *s, const struct with *with, int nwith, struct subject *sj)
{
	char base[120];

	design_base_name(s, 0, base, sizeof base);
	sj[0].d = s->d;
	design_base_name(s, 1, sj[0].name, sizeof sj[0].name);
	for (int i = 0; i < nwith; i++)
		if (load_with(s, &with[i], base, &sj[i + 1]) < 0)
			return -1;
	return 0;
}
