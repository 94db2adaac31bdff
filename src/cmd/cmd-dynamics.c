/* cmd-dynamics.c - dynamics: the steering column and rack of thesis 4.2.1
 * over time and frequency.
 *
 * Parses the request (model, step, ramp, sine, csv, bode; plot is
 * dyn-plot.c's), runs it (dyn-run.c), keeps the run in the session for
 * export and plot, and prints a table of at most DYN_PRINT_ROWS samples
 * with a summary. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cmd.h"
#include "column-gsl.h"
#include "dyn-plot.h"
#include "dyn-run.h"
#include "dyn-state.h"
#include "handlers.h"
#include "reader.h"
#include "report.h"
#include "engine.h"

#define DYN_MAX_TABLE 1000000
#define DYN_PRINT_ROWS 40

enum { SUB_MODEL, SUB_STEP, SUB_RAMP, SUB_SINE, SUB_CSV, SUB_BODE, SUB_PLOT };

static const struct choice subs[] = {
	{ "model", SUB_MODEL }, { "step", SUB_STEP }, { "ramp", SUB_RAMP }, { "sine", SUB_SINE },
	{ "csv", SUB_CSV }, { "bode", SUB_BODE }, { "plot", SUB_PLOT }, { NULL, 0 },
};

static struct dyn_state *state(struct session *s)
{
	if (!s->dyn)
		s->dyn = xcalloc(1, sizeof *s->dyn);
	return s->dyn;
}

static const char *model_name(int hydraulic)
{
	return hydraulic ? "hydraulic assist" : "no assist";
}

/* ---- the request ---- */

static int parse_amp(struct session *s, const char *text, double *amp)
{
	if (arg_number(s, "DEG", text, amp) < 0)
		return -1;
	if (!(fabs(*amp) <= 3600))
		return session_err(s, "DEG must be within +-3600 (steering-wheel angle, deg)");
	return 0;
}

static int parse_positive(struct session *s, const char *what, const char *text, double hi, double *v)
{
	if (arg_number(s, what, text, v) < 0)
		return -1;
	if (!(*v > 0 && *v <= hi))
		return session_err(s, "%s must be > 0 and at most %g", what, hi);
	return 0;
}

/* One "TIME,DEG" line of a time series: 1 parsed, 0 blank/comment/header, -1 bad. */
static int csv_line(char *line, double *t, double *v)
{
	char *p = line, *end;

	line[strcspn(line, "\r\n")] = '\0';
	p += strspn(p, " \t");
	if (!*p || *p == '#')
		return 0;
	*t = strtod(p, &end);
	if (end == p)
		return isalpha((unsigned char)*p) ? 0 : -1;
	p = end + strspn(end, " \t");
	if (*p != ',' && *p != ';' && *p != ' ' && *p != '\t')
		return -1;
	p += strspn(p, ",; \t");
	*v = strtod(p, &end);
	if (end == p || !isfinite(*t) || !isfinite(*v))
		return -1;
	return *(end + strspn(end, " \t,")) ? -1 : 1;
}

static int csv_add(struct session *s, struct dyn_run *r, size_t *cap, double t, double v)
{
	if (r->in.n >= DYN_MAX_TABLE)
		return session_err(s, "more than %d samples", DYN_MAX_TABLE);
	if (t < 0 || (r->in.n && !(t > r->tab_t[r->in.n - 1])))
		return session_err(s, "times must start at 0 or later and increase");
	if (fabs(v) > 3600)
		return session_err(s, "angle %g is beyond +-3600 deg", v);
	if (r->in.n == *cap) {
		*cap = *cap ? 2 * *cap : 256;
		r->tab_t = xrealloc(r->tab_t, *cap * sizeof *r->tab_t);
		r->tab_v = xrealloc(r->tab_v, *cap * sizeof *r->tab_v);
	}
	r->tab_t[r->in.n] = t;
	r->tab_v[r->in.n++] = v;
	return 0;
}

/* A time series: lines "TIME,DEG" (s, deg), a header line and '#'
 * comments allowed; read by the checked reader, whose location puts
 * FILE:LINE: before each error. */
static int read_series(struct session *s, const char *path, struct dyn_run *r)
{
	struct reader rd;
	size_t cap = 0;
	char *line;
	int rc = 0, got;

	if (reader_open(&rd, s, path, 0) < 0)
		return -1;
	while (rc == 0 && (got = reader_line(&rd, &line)) != 0) {
		double t, v;
		int k;
		if (got < 0)
			rc = -1;
		else if ((k = csv_line(line, &t, &v)) < 0)
			rc = session_err(s, "expected TIME,DEG (two numbers)");
		else if (k > 0)
			rc = csv_add(s, r, &cap, t, v);
	}
	if (reader_close(&rd) < 0)
		rc = -1;
	if (rc == 0 && r->in.n < 2)
		rc = session_err(s, "'%s': a time series needs at least two samples", path);
	r->in.t = r->tab_t;
	r->in.v = r->tab_v;
	return rc;
}

static int parse_input(struct session *s, int sub, int argc, char **argv, struct dyn_run *r)
{
	static const int want[] = { [SUB_STEP] = 3, [SUB_RAMP] = 4, [SUB_SINE] = 4, [SUB_CSV] = 3 };
	static const char *const use[] = { [SUB_STEP] = "dynamics step DEG",
		[SUB_RAMP] = "dynamics ramp DEG SECONDS", [SUB_SINE] = "dynamics sine DEG HZ",
		[SUB_CSV] = "dynamics csv FILE" };

	if (argc != want[sub])
		return session_err(s, "usage: %s", use[sub]);
	if (sub == SUB_CSV) {
		r->in.kind = INPUT_TABLE;
		snprintf(r->label, sizeof r->label, "time series %.80s", argv[2]);
		return read_series(s, argv[2], r);
	}
	if (parse_amp(s, argv[2], &r->in.amp) < 0)
		return -1;
	r->in.kind = sub == SUB_STEP ? INPUT_STEP : sub == SUB_RAMP ? INPUT_RAMP : INPUT_SINE;
	if (sub == SUB_RAMP && parse_positive(s, "SECONDS", argv[3], 3600, &r->in.param) < 0)
		return -1;
	if (sub == SUB_RAMP && r->in.param < 1 / s->d.column.rate) /* faster is a step the samples miss */
		return session_err(s, "a ramp of %g s is shorter than one sample interval, 1/dyn-rate = %g s "
		                   "(use a step, or raise dyn-rate)", r->in.param, 1 / s->d.column.rate);
	if (sub == SUB_SINE && parse_positive(s, "HZ", argv[3], 1000, &r->in.param) < 0)
		return -1;
	if (sub == SUB_STEP)
		snprintf(r->label, sizeof r->label, "step of %g deg", r->in.amp);
	else
		snprintf(r->label, sizeof r->label, sub == SUB_RAMP ? "ramp to %g deg in %g s" : "sine %g deg at %g Hz",
		         r->in.amp, r->in.param);
	return 0;
}

static int parse_bode(struct session *s, int argc, char **argv, struct dyn_run *r)
{
	long n = 31;

	r->bode = 1;
	r->from = 0.1;
	r->to = 100;
	if (argc != 2 && argc != 4 && argc != 5)
		return session_err(s, "usage: dynamics bode [FROM TO [N]]");
	if (argc >= 4 && (parse_positive(s, "FROM", argv[2], 1e4, &r->from) < 0 ||
	                  parse_positive(s, "TO", argv[3], 1e4, &r->to) < 0))
		return -1;
	if (!(r->to > r->from))
		return session_err(s, "TO must be above FROM (Hz)");
	if (argc == 5 && arg_count(s, "N", argv[4], 2, 10000, &n) < 0)
		return -1;
	r->nfreq = n;
	snprintf(r->label, sizeof r->label, "frequency response %g to %g Hz", r->from, r->to);
	return 0;
}

/* ---- reports ---- */

static void print_row(struct strbuf *b, const struct dyn_row *w)
{
	report_num(b, w->o.t, 8, 3);
	report_num(b, w->o.sw, 9, 2);
	report_num(b, w->o.pinion, 9, 2);
	report_num(b, w->o.valve, 9, 2);
	report_num(b, w->o.rack, 9, 3);
	report_num(b, w->o.torque, 9, 3);
	report_num(b, w->o.assist, 9, 1);
	report_num(b, w->o.tyre, 9, 1);
	report_num(b, w->left, 8, 3);
	report_num(b, w->right, 8, 3);
	sb_printf(b, "  %s\n", solve_code((enum solve_status)w->status));
}

/* A road-wheel angle, or '-' where the wheels cannot reach the rack travel. */
static const char *angle(double v, char buf[32])
{
	if (isfinite(v))
		snprintf(buf, 32, "%.3f", v);
	else
		snprintf(buf, 32, "-");
	return buf;
}

static void summary(struct session *s, const struct dyn_run *r)
{
	char in[32], out[32];
	size_t peak_t = 0, peak_f = 0, bad = 0;
	const struct dyn_row *e = &r->rows[r->n - 1];

	for (size_t i = 0; i < r->n; i++) {
		if (fabs(r->rows[i].o.torque) > fabs(r->rows[peak_t].o.torque))
			peak_t = i;
		if (fabs(r->rows[i].o.assist) > fabs(r->rows[peak_f].o.assist))
			peak_f = i;
		bad += r->rows[i].status != SOLVE_OK;
	}
	session_out(s, "peak driver torque %.3f N m at t = %.3f s; peak assist force %.1f N at t = %.3f s\n",
	            r->rows[peak_t].o.torque, r->rows[peak_t].o.t, r->rows[peak_f].o.assist, r->rows[peak_f].o.t);
	session_out(s, "at t = %.3f s: rack %.3f mm, driver torque %.3f N m, assist %.1f N, tyres %.1f N,"
	            " inner %s, outer %s deg\n", e->o.t, e->o.rack, e->o.torque, e->o.assist, e->o.tyre,
	            angle(e->d_in, in), angle(e->d_out, out));
	if (bad)
		session_out(s, "%zu of %zu samples: the road wheels cannot reach that rack travel (status column)\n",
		            bad, r->n);
}

static void print_time(struct session *s, const struct dyn_run *r)
{
	struct strbuf b;
	size_t stride = r->n > DYN_PRINT_ROWS ? (r->n + DYN_PRINT_ROWS - 2) / (DYN_PRINT_ROWS - 1) : 1;

	sb_init(&b);
	sb_printf(&b, "dynamics, %s: %s; %zu samples (every %zu shown; export csv for all)\n",
	          model_name(r->hydraulic), r->label, r->n, stride);
	if (!isnan(r->tau))
		sb_printf(&b, "window %.4g s (dyn-time auto): the input's own time, then %.3g times the slowest "
		          "mode's time constant %.4g s, its decay to %g %%\n", r->t_end, log(1 / COLUMN_SETTLE), r->tau,
		          100 * COLUMN_SETTLE);
	sb_printf(&b, "%8s %8s %8s %8s %8s %8s %8s %8s %7s %7s  status\n", "t", "wheel", "pinion", "valve",
	          "rack", "torque", "assist", "tyres", "left", "right");
	sb_printf(&b, "%8s %8s %8s %8s %8s %8s %8s %8s %7s %7s\n", "s", "deg", "deg", "deg", "mm", "N m",
	          "N", "N", "deg", "deg");
	for (size_t i = 0; i < r->n; i += stride)
		print_row(&b, &r->rows[i]);
	if ((r->n - 1) % stride)
		print_row(&b, &r->rows[r->n - 1]);
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
	summary(s, r);
}

static void print_bode(struct session *s, const struct dyn_run *r)
{
	struct strbuf b;

	sb_init(&b);
	sb_printf(&b, "dynamics, %s: %s, from the steering-wheel angle\n", model_name(r->hydraulic), r->label);
	sb_printf(&b, "%10s %10s %9s %10s %9s\n", "frequency", "rack", "phase", "torque", "phase");
	sb_printf(&b, "%10s %10s %9s %10s %9s\n", "Hz", "mm/deg", "deg", "N m/deg", "deg");
	for (size_t i = 0; i < r->nf; i++) {
		const struct dyn_freq *f = &r->freq[i];
		sb_printf(&b, "%10.4g", f->hz);
		report_num(&b, f->rack_mag, 11, 5);
		report_num(&b, f->rack_phase, 10, 2);
		report_num(&b, f->torque_mag, 11, 5);
		report_num(&b, f->torque_phase, 10, 2);
		sb_add(&b, "\n");
	}
	session_out(s, "%s", sb_str(&b));
	sb_free(&b);
}

static void print_matrix(struct session *s, const struct column_model *m)
{
	static const char *const names[2][4] = { { "theta_p", "theta_p'" },
		{ "theta_p", "theta_p'", "theta_v", "theta_v'" } };

	session_out(s, "x' = A x + b0 u + b1 u' (SI: rad, s), u = steering-wheel angle\n");
	for (int i = 0; i < m->n; i++) {
		session_out(s, "  %-9s", names[m->hydraulic][i]);
		for (int j = 0; j < m->n; j++)
			session_out(s, " %13.6g", m->a[i][j]);
		session_out(s, "   | %13.6g %13.6g\n", m->b0[i], m->b1[i]);
	}
}

static void print_modes(struct session *s, const struct column_model *m)
{
	double re[COLUMN_MAX_STATES], im[COLUMN_MAX_STATES], rack[2], torque[2];

	if (column_modes(m, re, im) == 0)
		for (int i = 0; i < m->n; i++) {
			double w = hypot(re[i], im[i]);
			if (im[i] < 0)
				continue;
			session_out(s, "  mode: eigenvalue %.6g %+.6gi 1/s: %s %.4g Hz, damping ratio %.4g\n", re[i],
			            im[i], im[i] > 0 ? "natural frequency" : "real, corner", w / (2 * M_PI),
			            w > 0 ? -re[i] / w : 0);
		}
	if (column_response(m, 0, rack, torque) == 0)
		session_out(s, "  static: rack %.6g mm and driver torque %.6g N m per deg of steering wheel\n",
		            rack[0], torque[0]);
}

static int print_model(struct session *s)
{
	struct column_model m;

	if (dyn_model_build(s, s->d.column.hydraulic, &m) < 0)
		return -1;
	session_out(s, "dynamics model: %s (thesis eqs. %s, derived from the component equations;"
	            " docs/case-studies.md)\n", model_name(m.hydraulic), m.hydraulic ? "4-7..4-14" : "4-1..4-6");
	print_matrix(s, &m);
	if (m.hydraulic)
		session_out(s, "  assist gain A k1/k2 = %.6g N/deg of valve twist; hydraulic damping A^2 rho/k2 ="
		            " %.6g N s/mm; boost r_p G / k_v = %.4g\n", m.gain_h * M_PI / 180, m.damp_h * 1e-3,
		            m.r_p * m.gain_h / (s->d.column.k_v * 180 / M_PI));
	print_modes(s, &m);
	return 0;
}

int cmd_dynamics(struct session *s, int argc, char **argv)
{
	struct dyn_state *d;
	struct dyn_run r;
	int sub = SUB_MODEL, rc;

	if (argc > 1 && arg_choice(s, "dynamics", subs, argv[1], &sub) < 0)
		return -1;
	if (sub == SUB_MODEL)
		return argc <= 2 ? print_model(s) : session_err(s, "usage: dynamics [model]");
	if (sub == SUB_PLOT)
		return dyn_plot(s, argc - 1, argv + 1);
	if (session_need_rack(s, "dynamics") < 0)
		return -1;
	memset(&r, 0, sizeof r);
	r.hydraulic = s->d.column.hydraulic;
	rc = sub == SUB_BODE ? parse_bode(s, argc, argv, &r) : parse_input(s, sub, argc, argv, &r);
	if (rc == 0)
		rc = dyn_execute(s, &r);
	if (!r.have || (rc < 0 && (r.bode || r.n == 0))) {
		dyn_run_free(&r);
		return rc;
	}
	d = state(s);
	dyn_run_free(&d->other);
	dyn_run_free(&d->last);
	d->last = r;
	s->last = LAST_DYN;
	if (rc == 0)
		r.bode ? print_bode(s, &d->last) : print_time(s, &d->last);
	return rc;
}
