/* optim-nnls.c - nonnegative least squares, by Lawson and Hanson's
 * active-set method (Solving Least Squares Problems, 1974, ch. 23).
 *
 * The optimizer needs it twice, on small dense problems (tens of
 * unknowns): the multipliers of its optimality measure (optim-kkt.c), and
 * the dual of the least-distance problem each Gauss-Newton step solves
 * (optim-gn.c).  It must be exact there: the step is read off its
 * residual.  Neither GSL nor NLopt has it (NLopt's bounded L-BFGS gets
 * near the solution, not onto it), so it is written here, with the
 * passive set's least squares solved by Householder QR.  No I/O. */
#include "optim-eval.h"

#include <stdlib.h>
#include <string.h>

#include "engine.h"

#define NNLS_ITERS 300

/* Least squares over the columns in set (cols of n rows, column j at
 * a + j n): z minimising |sum z_j a_j - b|, by Householder QR of the
 * chosen columns; z for the others left alone.  -1 if they have no rank. */
static int passive_ls(int n, const double *a, const int *set, int np, const double *b, double *z, double *work)
{
	double *q = work, *rhs = work + (size_t)n * (size_t)np;

	for (int c = 0; c < np; c++)
		memcpy(q + c * n, a + set[c] * n, (size_t)n * sizeof *q);
	memcpy(rhs, b, (size_t)n * sizeof *rhs);
	for (int c = 0; c < np; c++) { /* Householder on column c, rows c.. */
		double norm = 0, *v = q + c * n, s;
		for (int i = c; i < n; i++)
			norm += v[i] * v[i];
		norm = sqrt(norm);
		if (c >= n || norm < 1e-300)
			return -1;
		s = v[c] > 0 ? -norm : norm; /* the new diagonal */
		v[c] -= s;                   /* v = x - s e_c */
		{
			double vv = 0;
			for (int i = c; i < n; i++)
				vv += v[i] * v[i];
			for (int d = c + 1; d <= np; d++) { /* reflect the later columns and rhs */
				double *w = d < np ? q + d * n : rhs, dot = 0;
				for (int i = c; i < n; i++)
					dot += v[i] * w[i];
				for (int i = c; i < n; i++)
					w[i] -= 2 * dot / vv * v[i];
			}
		}
		v[c] = s; /* R's diagonal (the rest of v is no longer needed) */
	}
	for (int c = np - 1; c >= 0; c--) {
		double s = rhs[c];
		for (int d = c + 1; d < np; d++)
			s -= q[d * n + c] * z[set[d]];
		if (fabs(q[c * n + c]) < 1e-14 * fabs(q[0]))
			return -1;
		z[set[c]] = s / q[c * n + c];
	}
	return 0;
}

/* w = a'(b - a x), the residual's pull on each column. */
static void pull(int n, int k, const double *a, const double *b, const double *x, double *w, double *r)
{
	memcpy(r, b, (size_t)n * sizeof *r);
	for (int j = 0; j < k; j++)
		for (int i = 0; i < n; i++)
			r[i] -= a[j * n + i] * x[j];
	for (int j = 0; j < k; j++) {
		w[j] = 0;
		for (int i = 0; i < n; i++)
			w[j] += a[j * n + i] * r[i];
	}
}

/* x >= 0 minimising |sum x_j a_j - b| over k columns a_j of n. */
static void nnls(int n, int k, const double *a, const double *b, double *x)
{
	int *set = xmalloc((size_t)k * sizeof *set), *in = xcalloc((size_t)k, sizeof *in), np = 0;
	double *z = xmalloc((size_t)k * sizeof *z), *w = xmalloc((size_t)k * sizeof *w);
	double *r = xmalloc((size_t)n * sizeof *r), *work = xmalloc(((size_t)n * (size_t)k + (size_t)n) * sizeof *work);
	double scale = 0;

	for (int j = 0; j < k * n; j++)
		scale = fmax(scale, fabs(a[j]));
	memset(x, 0, (size_t)k * sizeof *x);
	for (int it = 0; it < NNLS_ITERS; it++) {
		int t = -1;
		double best = 0, bn = 0;
		pull(n, k, a, b, x, w, r);
		for (int i = 0; i < n; i++)
			bn = fmax(bn, fabs(b[i]));
		for (int j = 0; j < k; j++)
			if (in[j] == 0 && w[j] > best && w[j] > 1e-13 * scale * (bn + 1e-300)) {
				best = w[j];
				t = j;
			}
		if (t < 0)
			break;
		in[t] = 1;
		set[np++] = t;
		for (int inner = 0; inner < 3 * k + 3; inner++) {
			double alpha = 1;
			int neg = 0;
			memcpy(z, x, (size_t)k * sizeof *z);
			if (passive_ls(n, a, set, np, b, z, work) < 0) { /* dependent: leave t out */
				in[t] = 0;
				np--;
				break;
			}
			for (int c = 0; c < np; c++)
				if (z[set[c]] <= 0) {
					int j = set[c];
					neg = 1;
					alpha = fmin(alpha, x[j] / (x[j] - z[j]));
				}
			if (!neg) {
				for (int c = 0; c < np; c++)
					x[set[c]] = z[set[c]];
				break;
			}
			for (int c = 0; c < np; c++)
				x[set[c]] += alpha * (z[set[c]] - x[set[c]]);
			for (int c = np - 1; c >= 0; c--) /* drop those that reached zero */
				if (x[set[c]] <= 1e-15 * (1 + fabs(z[set[c]]))) {
					x[set[c]] = 0;
					in[set[c]] = 0;
					set[c] = set[--np];
				}
		}
		if (!in[t])
			in[t] = -1; /* it cannot enter: not again */
	}
	free(set);
	free(in);
	free(z);
	free(w);
	free(r);
	free(work);
}

double optim_nnls(int n, int k, const double *g, const double *A, const double *lmin, double *l)
{
	int cols = 0;
	double *a = xmalloc((size_t)(2 * k + 1) * (size_t)n * sizeof *a), *x = xmalloc((size_t)(2 * k + 1) * sizeof *x);
	double b[VAR_MAX + 1], r = 0;

	for (int i = 0; i < n; i++)
		b[i] = -g[i];
	for (int j = 0; j < k; j++) { /* a free multiplier is the difference of two */
		memcpy(a + cols * n, A + j * n, (size_t)n * sizeof *a);
		cols++;
		if (lmin[j] < 0) {
			for (int i = 0; i < n; i++)
				a[cols * n + i] = -A[j * n + i];
			cols++;
		}
	}
	nnls(n, cols, a, b, x);
	for (int j = 0, c = 0; j < k; j++) {
		l[j] = x[c++];
		if (lmin[j] < 0)
			l[j] -= x[c++];
	}
	for (int i = 0; i < n; i++) {
		double s = g[i];
		for (int j = 0; j < k; j++)
			s += A[j * n + i] * l[j];
		r += s * s;
	}
	free(a);
	free(x);
	return sqrt(r);
}
