/* plot-subject.h - the designs a plot draws (private to the plot
 * commands): the live design, then one per 'with' (as loaded, the other
 * topology, a preset, a file), each built as data in a session of its
 * own and named for titles and legends. */
#ifndef HP_PLOT_SUBJECT_H
#define HP_PLOT_SUBJECT_H

#include "cmd.h"
#include "cmd-plot-req.h"
#include "engine.h"
#include "session.h"

struct subject {
	struct design d;
	char name[160];
};

/* sj[0] is the live design, then one per with[0..nwith).  0, or -1
 * after one error line (an unknown preset, a file that fails to build
 * as data: its file:line). */
int plot_load_subjects(struct session *s, const struct with *with, int nwith, struct subject *sj);

#endif
