/* dyn-state.c - the dynamics runs a session keeps, and their CSV. */
#include "dyn-state.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine.h"

void dyn_run_free(struct dyn_run *r)
{
	free(r->rows);
	free(r->freq);
	free(r->tab_t);
	free(r->tab_v);
	memset(r, 0, sizeof *r);
}

void dyn_state_free(struct dyn_state *d)
{
	if (!d)
		return;
	dyn_run_free(&d->last);
	dyn_run_free(&d->other);
	free(d);
}

static void num(struct strbuf *b, double v, const char *sep)
{
	if (isfinite(v))
		sb_num(b, v);
	sb_add(b, sep);
}

static void freq_csv(const struct dyn_run *r, struct strbuf *b)
{
	sb_add(b, "frequency_hz,rack_mm_per_deg,rack_phase_deg,torque_nm_per_deg,torque_phase_deg\n");
	for (size_t i = 0; i < r->nf; i++) {
		const struct dyn_freq *f = &r->freq[i];
		num(b, f->hz, ",");
		num(b, f->rack_mag, ",");
		num(b, f->rack_phase, ",");
		num(b, f->torque_mag, ",");
		num(b, f->torque_phase, "\n");
	}
}

void dyn_csv(const struct dyn_run *r, struct strbuf *b)
{
	if (r->bode) {
		freq_csv(r, b);
		return;
	}
	sb_add(b, "time_s,steering_wheel_deg,pinion_deg,valve_deg,rack_mm,driver_torque_nm,"
	          "assist_force_n,tyre_force_n,left_steer_deg,right_steer_deg,inner_deg,outer_deg,status\n");
	for (size_t i = 0; i < r->n; i++) {
		const struct dyn_row *w = &r->rows[i];
		num(b, w->o.t, ",");
		num(b, w->o.sw, ",");
		num(b, w->o.pinion, ",");
		num(b, w->o.valve, ",");
		num(b, w->o.rack, ",");
		num(b, w->o.torque, ",");
		num(b, w->o.assist, ",");
		num(b, w->o.tyre, ",");
		num(b, w->left, ",");
		num(b, w->right, ",");
		num(b, w->d_in, ",");
		num(b, w->d_out, ",");
		sb_printf(b, "%s\n", solve_code((enum solve_status)w->status));
	}
}
