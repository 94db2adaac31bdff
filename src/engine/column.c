/* column.c - the steering-column models of thesis 4.2.1, derived from the
 * component equations (see column.h and docs/case-studies.md).
 *
 * No assist.  Column (4-1): I_p p'' = k_sc (u - p) + c_sc (u' - p') - T_p;
 * gear (4-3): s = r_p p, T_p = r_p F_R; tyres (4-4): F_R = 2 (K s + C s').
 * So I_p p'' = -(k_sc + 2 K r_p^2) p - (c_sc + 2 C r_p^2) p' + k_sc u + c_sc u'.
 *
 * Hydraulic.  Valve (4-8): F_H = G (v - p) - H r_p p' with G = A k1 / k2,
 * H = A^2 rho / k2; column to valve (4-9): I_v v'' = k_sc (u - v) +
 * c_sc (u' - v') - k_v (v - p) - c_v (v' - p'); torsion bar to pinion
 * (4-10): I_p p'' = k_v (v - p) + c_v (v' - p') - T_p; rack (4-12):
 * T_p = r_p (2 r_p (K p + C p') + m_r r_p p'' - F_H).  With J = I_p + m_r r_p^2:
 * J p'' = -(k_v + 2 K r_p^2 + r_p G) p - (c_v + 2 C r_p^2 + r_p^2 H) p'
 *         + (k_v + r_p G) v + c_v v'. */
#include "column.h"

#include <math.h>
#include <string.h>

#define DEG (180.0 / M_PI)
#define RAD (M_PI / 180.0)

void column_spec_init(struct column_spec *c)
{
	*c = (struct column_spec){
		.hydraulic = 0, .k_sc = 5, .c_sc = 0.005, .i_sw = 0.04, .i_p = 1e-3,
		.k_t = 50, .c_t = 0.5, .m_r = 3, .k_v = 2, .c_v = 0.001, .i_v = 5e-4,
		.area = 800, .rho = 870, .k1 = 0.12, .k2 = 0.05, .time = 0, .rate = 1000,
	};
}

static void build_manual(struct column_model *m, const struct column_spec *c)
{
	double r2 = m->r_p * m->r_p;

	m->n = 2;
	m->top = 0;
	m->a[0][1] = 1;
	m->a[1][0] = -(m->k_sc + 2 * m->k_t * r2) / c->i_p;
	m->a[1][1] = -(m->c_sc + 2 * m->c_t * r2) / c->i_p;
	m->b0[1] = m->k_sc / c->i_p;
	m->b1[1] = m->c_sc / c->i_p;
}

static void build_hydraulic(struct column_model *m, const struct column_spec *c)
{
	double r = m->r_p, j = c->i_p + c->m_r * r * r;
	double k_v = c->k_v * DEG, c_v = c->c_v * DEG;

	m->n = 4;
	m->top = 2;
	m->gain_h = c->area * 1e-6 * c->k1 * DEG / (c->k2 * 1e-6);
	m->damp_h = c->area * 1e-6 * c->area * 1e-6 * c->rho / (c->k2 * 1e-6);
	m->a[0][1] = 1;
	m->a[1][0] = -(k_v + 2 * m->k_t * r * r + r * m->gain_h) / j;
	m->a[1][1] = -(c_v + 2 * m->c_t * r * r + r * r * m->damp_h) / j;
	m->a[1][2] = (k_v + r * m->gain_h) / j;
	m->a[1][3] = c_v / j;
	m->a[2][3] = 1;
	m->a[3][0] = k_v / c->i_v;
	m->a[3][1] = c_v / c->i_v;
	m->a[3][2] = -(m->k_sc + k_v) / c->i_v;
	m->a[3][3] = -(m->c_sc + c_v) / c->i_v;
	m->b0[3] = m->k_sc / c->i_v;
	m->b1[3] = m->c_sc / c->i_v;
}

int column_model_build(const struct column_spec *c, double pinion_radius, struct column_model *m,
                       const char **why)
{
	memset(m, 0, sizeof *m);
	if (!(c->i_p > 0) || (c->hydraulic && !(c->i_v > 0))) {
		*why = "the pinion and valve inertias must be > 0";
		return -1;
	}
	if (!(pinion_radius > 0) || (c->hydraulic && !(c->k2 > 0))) {
		*why = "pinion-radius and dyn-k2 must be > 0";
		return -1;
	}
	m->hydraulic = c->hydraulic;
	m->r_p = pinion_radius * 1e-3;
	m->k_sc = c->k_sc * DEG;
	m->c_sc = c->c_sc * DEG;
	m->i_sw = c->i_sw;
	m->k_t = c->k_t * 1e3;
	m->c_t = c->c_t * 1e3;
	if (c->hydraulic)
		build_hydraulic(m, c);
	else
		build_manual(m, c);
	return 0;
}

static double table_at(const struct column_input *in, double t, double *slope)
{
	size_t lo = 0, hi = in->n - 1;

	*slope = 0;
	if (in->n == 1 || t <= in->t[0])
		return in->v[0];
	if (t >= in->t[hi])
		return in->v[hi];
	while (hi - lo > 1) { /* bisection: the samples increase */
		size_t mid = lo + (hi - lo) / 2;
		if (in->t[mid] <= t)
			lo = mid;
		else
			hi = mid;
	}
	*slope = (in->v[hi] - in->v[lo]) / (in->t[hi] - in->t[lo]);
	return in->v[lo] + *slope * (t - in->t[lo]);
}

double column_slowest_tau(const double re[], int n)
{
	double slow = INFINITY;
	for (int i = 0; i < n; i++)
		if (re[i] < 0)
			slow = fmin(slow, -re[i]);
	return isfinite(slow) ? 1 / slow : NAN;
}

double column_window(const struct column_input *in, double tau)
{
	double own = 0;

	if (in->kind == INPUT_RAMP)
		own = in->param;
	else if (in->kind == INPUT_SINE)
		own = in->param > 0 ? COLUMN_SINE_PERIODS / in->param : 0;
	else if (in->kind == INPUT_TABLE && in->n > 0)
		own = in->t[in->n - 1];
	return own + tau * log(1 / COLUMN_SETTLE);
}

void column_input_at(const struct column_input *in, double t, double u[3])
{
	double a = in->amp * RAD, w = 2 * M_PI * in->param;

	u[0] = u[1] = u[2] = 0;
	switch (in->kind) {
	case INPUT_STEP:
		u[0] = a;
		break;
	case INPUT_RAMP:
		u[0] = t < in->param ? a * t / in->param : a;
		u[1] = t < in->param ? a / in->param : 0;
		break;
	case INPUT_SINE:
		u[0] = a * sin(w * t);
		u[1] = a * w * cos(w * t);
		u[2] = -a * w * w * sin(w * t);
		break;
	case INPUT_TABLE:
		u[0] = table_at(in, t, &u[1]) * RAD;
		u[1] *= RAD;
		break;
	}
}

void column_rhs(const struct column_model *m, const double z[], double u, double zdot[])
{
	for (int i = 0; i < m->n; i++) {
		double v = m->b0[i] * u;
		for (int j = 0; j < m->n; j++)
			v += m->a[i][j] * (z[j] + m->b1[j] * u);
		zdot[i] = v;
	}
}

void column_state(const struct column_model *m, const double z[], double u, double x[])
{
	for (int i = 0; i < m->n; i++)
		x[i] = z[i] + m->b1[i] * u;
}

void column_outputs(const struct column_model *m, double t, const double x[], const double u[3],
                    struct column_out *o)
{
	double top = x[m->top], top_rate = x[m->top + 1], s = m->r_p * x[0], sdot = m->r_p * x[1];

	o->t = t;
	o->sw = u[0] * DEG;
	o->pinion = x[0] * DEG;
	o->valve = m->hydraulic ? x[2] * DEG : NAN;
	o->rack = s * 1e3;
	o->torque = m->i_sw * u[2] + m->k_sc * (u[0] - top) + m->c_sc * (u[1] - top_rate);
	o->assist = m->hydraulic ? m->gain_h * (x[2] - x[0]) - m->damp_h * sdot : 0;
	o->tyre = 2 * (m->k_t * s + m->c_t * sdot);
}

void column_freq_system(const struct column_model *m, double w, double mre[], double mim[],
                        double rre[], double rim[])
{
	int n = m->n;

	for (int i = 0; i < n; i++) {
		for (int j = 0; j < n; j++) {
			mre[i * n + j] = -m->a[i][j];
			mim[i * n + j] = i == j ? w : 0;
		}
		rre[i] = m->b0[i];
		rim[i] = w * m->b1[i];
	}
}

void column_freq_outputs(const struct column_model *m, double w, const double xre[],
                         const double xim[], double rack[2], double torque[2])
{
	/* per rad of input: rack r_p X0 (m); torque -I_sw w^2 + (k_sc + j w c_sc)(1 - Xtop) */
	double ar = 1 - xre[m->top], ai = -xim[m->top];

	rack[0] = m->r_p * xre[0] * 1e3 * RAD;
	rack[1] = m->r_p * xim[0] * 1e3 * RAD;
	torque[0] = (-m->i_sw * w * w + m->k_sc * ar - w * m->c_sc * ai) * RAD;
	torque[1] = (m->k_sc * ai + w * m->c_sc * ar) * RAD;
}
