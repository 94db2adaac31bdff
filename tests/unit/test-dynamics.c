/* test-dynamics.c - the steering-column models (column.c) and their GSL
 * integration (column-gsl.c) against hand computations.
 *
 * No assist: the step response against the closed-form damped oscillator
 * I p'' + c p' + k p = k_sc U (plus the column damper's impulse c_sc U at
 * t = 0, which starts the pinion at p'(0+) = c_sc U / I), under- and
 * over-damped, and the driver torque of eq. 4-6 from it.  Hydraulic: the
 * state after a step and after a ramp has settled, against the static
 * balance of eqs. 4-9..4-12 solved by hand.  Frequency response: a point
 * of each model against its transfer function worked from the component
 * equations in complex arithmetic here, and against the amplitude of a
 * simulated sine once it has settled.  Links the command layer (GSL). */
#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "column-gsl.h"
#include "tap.h"

#define DEG (180.0 / M_PI)
#define RAD (M_PI / 180.0)

struct trace {
	size_t n, cap;
	struct column_out *o;
};

static int keep(void *ctx, const struct column_out *o)
{
	struct trace *t = ctx;
	if (t->n == t->cap) {
		t->cap = t->cap ? 2 * t->cap : 1024;
		t->o = realloc(t->o, t->cap * sizeof *t->o);
	}
	t->o[t->n++] = *o;
	return 0;
}

static long simulate(const struct column_spec *c, double r_p, const struct column_input *in,
                     double t_end, double rate, struct trace *t)
{
	struct column_model m;
	const char *why;
	int stopped;

	t->n = 0;
	if (column_model_build(c, r_p, &m, &why) < 0)
		return -1;
	return column_simulate(&m, in, t_end, rate, keep, t, &stopped, &why);
}

/* SI values of a spec's no-assist oscillator. */
static void oscillator(const struct column_spec *c, double r, double *k_sc, double *c_sc,
                       double *k, double *cd)
{
	*k_sc = c->k_sc * DEG;
	*c_sc = c->c_sc * DEG;
	*k = *k_sc + 2 * c->k_t * 1e3 * r * r;
	*cd = *c_sc + 2 * c->c_t * 1e3 * r * r;
}

/* Closed form of J p'' + cd p' + k p = k_sc U, p(0+) = 0, p'(0+) = c_sc U / I. */
static void closed_form(double J, double cd, double k, double k_sc, double c_sc, double U, double t,
                        double *p, double *pd)
{
	double wn = sqrt(k / J), z = cd / (2 * sqrt(k * J)), ss = k_sc * U / k, v0 = c_sc * U / J;

	if (z < 1) {
		double wd = wn * sqrt(1 - z * z), a = -ss, b = (v0 + z * wn * a) / wd, e = exp(-z * wn * t);
		*p = ss + e * (a * cos(wd * t) + b * sin(wd * t));
		*pd = e * ((-z * wn * a + wd * b) * cos(wd * t) + (-z * wn * b - wd * a) * sin(wd * t));
	} else { /* two real roots */
		double q = wn * sqrt(z * z - 1), s1 = -z * wn + q, s2 = -z * wn - q;
		double c2 = (v0 + ss * s1) / (s2 - s1), c1 = -ss - c2;
		*p = ss + c1 * exp(s1 * t) + c2 * exp(s2 * t);
		*pd = c1 * s1 * exp(s1 * t) + c2 * s2 * exp(s2 * t);
	}
}

static void test_step(double c_sc_deg, const char *what)
{
	struct column_spec c;
	struct column_input in = { .kind = INPUT_STEP, .amp = 10 };
	struct trace t = { 0 };
	const double r = 8e-3;
	double k_sc, c_sc, k, cd, ep = 0, et = 0, scale = 0;
	long n;

	column_spec_init(&c);
	c.c_sc = c_sc_deg;
	oscillator(&c, r, &k_sc, &c_sc, &k, &cd);
	n = simulate(&c, 8, &in, 0.1, 20000, &t);
	tap_ok(n == 2001, "%s step: 2001 samples (%ld)", what, n);
	for (size_t i = 0; i < t.n; i++) {
		double p, pd, torque;
		closed_form(c.i_p, cd, k, k_sc, c_sc, 10 * RAD, t.o[i].t, &p, &pd);
		torque = k_sc * (10 * RAD - p) - c_sc * pd; /* eq. 4-6, u' = u'' = 0 for t > 0 */
		ep = fmax(ep, fabs(t.o[i].pinion - p * DEG));
		et = fmax(et, fabs(t.o[i].torque - torque));
		scale = fmax(scale, fabs(torque));
		if (fabs(t.o[i].rack - r * p * 1e3) > 1e-6)
			ep = 1;
	}
	tap_ok(ep < 1e-6, "%s step (zeta %.3f): pinion angle = closed-form damped oscillator to %.1e deg",
	       what, cd / (2 * sqrt(k * c.i_p)), ep);
	tap_ok(et < 1e-6 * scale, "%s step: driver torque (eq. 4-6) = the closed form's to %.1e N m", what, et);
	free(t.o);
}

/* The static balance of eqs. 4-9..4-12 at a held steering-wheel angle u:
 * k_sc (u - v) = k_v (v - p) = T_p and T_p / r + G (v - p) = 2 K r p. */
static void static_balance(const struct column_spec *c, double r, double u, double *p, double *v,
                           double *torque, double *assist)
{
	double k_sc = c->k_sc * DEG, k_v = c->k_v * DEG, K = c->k_t * 1e3;
	double G = (c->area * 1e-6) * (c->k1 * DEG) / (c->k2 * 1e-6);
	double d_per_p = 2 * K * r * r / (k_v + G * r); /* (v - p) / p from the rack balance */

	*p = u / (1 + d_per_p * (1 + k_v / k_sc));
	*v = *p * (1 + d_per_p);
	*torque = k_sc * (u - *v);
	*assist = G * (*v - *p);
}

static void test_hydraulic_static(enum column_input_kind kind)
{
	struct column_spec c;
	struct column_input in = { .kind = kind, .amp = 90, .param = 0.5 };
	struct trace t = { 0 };
	const double r = 8e-3;
	double p, v, torque, assist;
	const struct column_out *e;

	column_spec_init(&c);
	c.hydraulic = 1;
	if (simulate(&c, 8, &in, 3, 1000, &t) < 1) {
		tap_ok(0, "hydraulic run");
		return;
	}
	e = &t.o[t.n - 1];
	static_balance(&c, r, 90 * RAD, &p, &v, &torque, &assist);
	tap_near(e->pinion, p * DEG, 1e-8, kind == INPUT_STEP ? "hydraulic, settled after a step: pinion = static balance (deg)"
	                                                  : "hydraulic, settled after a ramp: pinion = static balance (deg)");
	tap_near(e->valve, v * DEG, 1e-8, "  valve angle = static balance (deg)");
	tap_near(e->torque, torque, 1e-8, "  driver torque k_sc (u - v) = static balance (N m)");
	tap_near(e->assist, assist, 1e-6, "  assist force G (v - p) = static balance (N)");
	tap_near(e->assist + c.k_v * DEG * (v - p) / r, e->tyre, 1e-6,
	         "  rack: T_p / r_p + F_H = tyre force 2 K s (eq. 4-11 at rest, N)");
	free(t.o);
}

/* Transfer functions from the component equations, per rad of input. */
static void hand_manual(const struct column_spec *c, double r, double w, double complex *rack,
                        double complex *torque)
{
	double k_sc, c_sc, k, cd;
	double complex s = I * w, P;

	oscillator(c, r, &k_sc, &c_sc, &k, &cd);
	P = (k_sc + c_sc * s) / (c->i_p * s * s + cd * s + k);
	*rack = r * P;
	*torque = c->i_sw * s * s + (k_sc + c_sc * s) * (1 - P);
}

static void hand_hydraulic(const struct column_spec *c, double r, double w, double complex *rack,
                           double complex *torque)
{
	double k_sc = c->k_sc * DEG, c_sc = c->c_sc * DEG, k_v = c->k_v * DEG, c_v = c->c_v * DEG;
	double K = c->k_t * 1e3, C = c->c_t * 1e3, A = c->area * 1e-6, k1 = c->k1 * DEG, k2 = c->k2 * 1e-6;
	double complex s = I * w;
	/* valve (4-9):  (I_v s^2 + (c_sc + c_v) s + k_sc + k_v) V - (c_v s + k_v) P = (k_sc + c_sc s) U
	 * pinion (4-10) with T_p from (4-12), F_H from (4-8):
	 *   I_p s^2 P = (k_v + c_v s)(V - P) - r [2 r (K + C s) P + m_r r s^2 P - (A/k2)(k1 (V - P) - A rho r s P)] */
	double complex a11 = c->i_v * s * s + (c_sc + c_v) * s + k_sc + k_v, a12 = -(c_v * s + k_v);
	double complex fv = r * A / k2 * k1;
	double complex a22 = c->i_p * s * s + (k_v + c_v * s) + 2 * r * r * (K + C * s) + c->m_r * r * r * s * s
	                     + fv + r * r * A * A * c->rho / k2 * s;
	double complex a21 = -(k_v + c_v * s) - fv;
	double complex b1 = k_sc + c_sc * s, det = a11 * a22 - a12 * a21;
	double complex V = b1 * a22 / det, P = -a21 * b1 / det;

	*rack = r * P;
	*torque = c->i_sw * s * s + (k_sc + c_sc * s) * (1 - V);
}

static void test_bode(int hydraulic, double hz)
{
	struct column_spec c;
	struct column_model m;
	const char *why;
	double rack[2], torque[2], w = 2 * M_PI * hz;
	double complex hr, ht;

	column_spec_init(&c);
	c.hydraulic = hydraulic;
	column_model_build(&c, 8, &m, &why);
	tap_ok(column_response(&m, hz, rack, torque) == 0, "%s: response at %g Hz", hydraulic ? "hydraulic" : "no assist", hz);
	(hydraulic ? hand_hydraulic : hand_manual)(&c, 8e-3, w, &hr, &ht);
	hr *= 1e3 * RAD; /* mm per deg */
	ht *= RAD;       /* N m per deg */
	tap_near(hypot(rack[0], rack[1]), cabs(hr), 1e-9 * cabs(hr), "  |rack / wheel angle| = hand transfer function (mm/deg)");
	tap_near(atan2(rack[1], rack[0]), carg(hr), 1e-9, "  its phase (rad)");
	tap_near(hypot(torque[0], torque[1]), cabs(ht), 1e-9 * cabs(ht), "  |driver torque / wheel angle| = hand (N m/deg)");
	tap_near(atan2(torque[1], torque[0]), carg(ht), 1e-9, "  its phase (rad)");
}

/* A settled sine's rack amplitude against the Bode magnitude. */
static void test_sine(int hydraulic, double hz)
{
	struct column_spec c;
	struct column_model m;
	struct column_input in = { .kind = INPUT_SINE, .amp = 5, .param = hz };
	struct trace t = { 0 };
	const char *why;
	double rack[2], torque[2], peak = 0;

	column_spec_init(&c);
	c.hydraulic = hydraulic;
	column_model_build(&c, 8, &m, &why);
	column_response(&m, hz, rack, torque);
	simulate(&c, 8, &in, 1.0, 20000, &t);
	for (size_t i = t.n / 2; i < t.n; i++) /* the transient has died after 0.5 s */
		peak = fmax(peak, fabs(t.o[i].rack));
	tap_near(peak, 5 * hypot(rack[0], rack[1]), 2e-4 * peak,
	         "settled sine: rack amplitude = 5 deg x the Bode magnitude (sampling at 20 kHz)");
	free(t.o);
}

static int stop_at(void *ctx, const struct column_out *o)
{
	(void)o;
	return --*(int *)ctx <= 0;
}

static void test_stop(void)
{
	struct column_spec c;
	struct column_model m;
	struct column_input in = { .kind = INPUT_STEP, .amp = 1 };
	const char *why;
	int left = 5, stopped;
	long n;

	column_spec_init(&c);
	column_model_build(&c, 8, &m, &why);
	n = column_simulate(&m, &in, 10, 1000, stop_at, &left, &stopped, &why);
	tap_ok(n == 5 && stopped, "a sample callback that asks to stop ends the run (%ld samples)", n);
	c.i_p = 0;
	why = NULL;
	n = column_model_build(&c, 8, &m, &why);
	tap_ok(n < 0 && why, "a zero pinion inertia is refused: %s", why ? why : "-");
}

int main(void)
{
	test_step(0.005, "under-damped");
	test_step(0.2, "over-damped");
	test_hydraulic_static(INPUT_STEP);
	test_hydraulic_static(INPUT_RAMP);
	test_bode(0, 10);
	test_bode(0, 150);
	test_bode(1, 3);
	test_bode(1, 120);
	test_sine(0, 40);
	test_sine(1, 40);
	test_stop();
	return tap_done();
}
