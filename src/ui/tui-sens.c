/* tui-sens.c - the selected coordinate's sensitivities for the view:
 * the derivative of every metric (metric.h) per mm, by the central
 * differences of the sensitivity command (study.c). */
#include "tui-model.h"

#include "engine.h"

void tui_model_sens(struct tui_model *m, struct session *s, int pt, int axis)
{
	struct coord c = { pt, axis };
	double base[MT_COUNT];

	if (m->sens_gen == s->gen && m->sens_pt == pt && m->sens_axis == axis)
		return;
	sens_eval(&s->d, &c, 1, METRIC_ALL, SENS_STEP, m->sens_d, base);
	m->sens_gen = s->gen;
	m->sens_pt = pt;
	m->sens_axis = axis;
}
