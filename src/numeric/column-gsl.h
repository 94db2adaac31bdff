/* column-gsl.h - time and frequency response of the steering-column models
 * (column.h), computed with GSL.
 *
 * column-gsl.c is the only file that includes GSL: the ODE driver
 * (odeiv2, adaptive Runge-Kutta Prince-Dormand 8(9)) for time histories,
 * the complex LU solve for the frequency response, and the eigenvalues of
 * the state matrix for the modes.  The models themselves are the engine's. */
#ifndef HP_COLUMN_GSL_H
#define HP_COLUMN_GSL_H

#include "engine.h"

/* Called at every output sample; a non-zero return stops the run. */
typedef int (*column_sample_fn)(void *ctx, const struct column_out *o);

/* Simulate from rest (x(0-) = 0, u(0-) = 0) for t_end seconds, one sample
 * every 1/rate s starting at t = 0 (t_end * rate + 1 samples).  Returns
 * the number of samples delivered, or -1 with a static reason if the
 * integrator failed; a stop by fn returns the samples so far and sets
 * *stopped. */
long column_simulate(const struct column_model *m, const struct column_input *in, double t_end,
                     double rate, column_sample_fn fn, void *ctx, int *stopped, const char **why);

/* The frequency response at f Hz: rack travel per steering-wheel angle
 * (mm/deg) and driver torque per steering-wheel angle (N m/deg), as real
 * and imaginary parts.  Returns 0, or -1 if the system is singular there. */
int column_response(const struct column_model *m, double hz, double rack[2], double torque[2]);

/* The eigenvalues of the state matrix (n of them, real and imaginary
 * parts).  Returns 0, or -1 if GSL's QR iteration did not converge. */
int column_modes(const struct column_model *m, double re[], double im[]);

#endif
