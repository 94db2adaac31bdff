/* column-gsl.c - GSL's ODE driver, complex LU and eigenvalues for the
 * steering-column models; the only file that includes GSL (column-gsl.h).
 *
 * The linear model x' = A x + b0 u + b1 u' is integrated in z = x - b1 u
 * (column_rhs), so a step of the steering wheel needs no impulse: z is
 * continuous and x(0+) = b1 u(0+) is the jump the column damper gives.
 * GSL's error handler is switched off: every failure comes back as a
 * status and becomes one line for the user, never an abort. */
#include "column-gsl.h"

#include <math.h>

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_odeiv2.h>

struct run {
	const struct column_model *m;
	const struct column_input *in;
};

static int rhs(double t, const double z[], double zdot[], void *p)
{
	const struct run *r = p;
	double u[3];

	column_input_at(r->in, t, u);
	column_rhs(r->m, z, u[0], zdot);
	return GSL_SUCCESS;
}

static void sample_at(const struct run *r, double t, const double z[], struct column_out *o)
{
	double u[3], x[COLUMN_MAX_STATES];

	column_input_at(r->in, t, u);
	column_state(r->m, z, u[0], x);
	column_outputs(r->m, t, x, u, o);
}

long column_simulate(const struct column_model *m, const struct column_input *in, double t_end,
                     double rate, column_sample_fn fn, void *ctx, int *stopped, const char **why)
{
	struct run r = { m, in };
	gsl_odeiv2_system sys = { rhs, NULL, (size_t)m->n, &r };
	gsl_odeiv2_driver *d;
	double z[COLUMN_MAX_STATES] = { 0 }, t = 0;
	long n = (long)floor(t_end * rate + 1e-9) + 1, k;
	struct column_out o;

	gsl_set_error_handler_off();
	*stopped = 0;
	d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-5, 1e-10, 1e-10);
	if (!d) {
		*why = "out of memory for the integrator";
		return -1;
	}
	gsl_odeiv2_driver_set_nmax(d, 10000000);
	for (k = 0; k < n; k++) {
		double tk = (double)k / rate;
		if (k > 0 && gsl_odeiv2_driver_apply(d, &t, tk, z) != GSL_SUCCESS) {
			gsl_odeiv2_driver_free(d);
			*why = "the integrator failed (GSL odeiv2): check the parameters";
			return -1;
		}
		sample_at(&r, tk, z, &o);
		if (fn(ctx, &o)) {
			*stopped = 1;
			k++;
			break;
		}
	}
	gsl_odeiv2_driver_free(d);
	return k;
}

int column_response(const struct column_model *m, double hz, double rack[2], double torque[2])
{
	size_t n = (size_t)m->n;
	double w = 2 * M_PI * hz, mre[16], mim[16], rre[4], rim[4], xre[4], xim[4];
	gsl_matrix_complex *a = gsl_matrix_complex_alloc(n, n);
	gsl_vector_complex *b = gsl_vector_complex_alloc(n), *x = gsl_vector_complex_alloc(n);
	gsl_permutation *p = gsl_permutation_alloc(n);
	int sign, rc = -1;

	gsl_set_error_handler_off();
	column_freq_system(m, w, mre, mim, rre, rim);
	for (size_t i = 0; i < n; i++) {
		for (size_t j = 0; j < n; j++)
			gsl_matrix_complex_set(a, i, j, gsl_complex_rect(mre[i * n + j], mim[i * n + j]));
		gsl_vector_complex_set(b, i, gsl_complex_rect(rre[i], rim[i]));
	}
	if (gsl_linalg_complex_LU_decomp(a, p, &sign) == GSL_SUCCESS &&
	    gsl_linalg_complex_LU_solve(a, p, b, x) == GSL_SUCCESS) {
		for (size_t i = 0; i < n; i++) {
			xre[i] = GSL_REAL(gsl_vector_complex_get(x, i));
			xim[i] = GSL_IMAG(gsl_vector_complex_get(x, i));
		}
		column_freq_outputs(m, w, xre, xim, rack, torque);
		rc = isfinite(rack[0] + rack[1] + torque[0] + torque[1]) ? 0 : -1;
	}
	gsl_permutation_free(p);
	gsl_vector_complex_free(x);
	gsl_vector_complex_free(b);
	gsl_matrix_complex_free(a);
	return rc;
}

int column_modes(const struct column_model *m, double re[], double im[])
{
	size_t n = (size_t)m->n;
	gsl_matrix *a = gsl_matrix_alloc(n, n);
	gsl_vector_complex *e = gsl_vector_complex_alloc(n);
	gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc(n);
	int rc;

	gsl_set_error_handler_off();
	for (size_t i = 0; i < n; i++)
		for (size_t j = 0; j < n; j++)
			gsl_matrix_set(a, i, j, m->a[i][j]);
	rc = gsl_eigen_nonsymm(a, e, w) == GSL_SUCCESS ? 0 : -1;
	for (size_t i = 0; rc == 0 && i < n; i++) {
		re[i] = GSL_REAL(gsl_vector_complex_get(e, i));
		im[i] = GSL_IMAG(gsl_vector_complex_get(e, i));
	}
	gsl_eigen_nonsymm_free(w);
	gsl_vector_complex_free(e);
	gsl_matrix_free(a);
	return rc;
}
