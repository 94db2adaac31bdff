/* dense.h - a small dense linear solve: LU with partial pivoting.
 *
 * For the loads' per-body equilibrium (loads.h): six unknowns, a few
 * right-hand sides per factorization.  Row-major n x n.  Inline, so that
 * a caller's constant n unrolls the loops (the loads solve one system
 * per wheel and case).  No I/O, no allocation. */
#ifndef HP_DENSE_H
#define HP_DENSE_H

#include <math.h>

/* Factor a (n x n, row-major) in place, its row order in piv.  A pivot
 * smaller than tiny in magnitude (after the rows before it) makes the
 * matrix singular: returns the column (0 .. n-1) where that happened, or
 * -1 when a is factored. */
static inline int dense_lu(double *a, int n, int *piv, double tiny)
{
	for (int k = 0; k < n; k++) {
		int p = k;
		for (int i = k + 1; i < n; i++)
			if (fabs(a[i * n + k]) > fabs(a[p * n + k]))
				p = i;
		piv[k] = p;
		if (!(fabs(a[p * n + k]) > tiny))
			return k;
		for (int j = 0; p != k && j < n; j++) {
			double t = a[p * n + j];
			a[p * n + j] = a[k * n + j];
			a[k * n + j] = t;
		}
		for (int i = k + 1; i < n; i++) {
			double l = a[i * n + k] / a[k * n + k];
			a[i * n + k] = l;
			for (int j = k + 1; j < n; j++)
				a[i * n + j] -= l * a[k * n + j];
		}
	}
	return -1;
}

/* Solve (LU) x = b in place of b, for a factored by dense_lu. */
static inline void dense_solve(const double *lu, int n, const int *piv, double *b)
{
	for (int k = 0; k < n; k++) { /* the rows in the order the factors hold them */
		double t = b[piv[k]];
		b[piv[k]] = b[k];
		b[k] = t;
	}
	for (int k = 0; k < n; k++)
		for (int i = k + 1; i < n; i++)
			b[i] -= lu[i * n + k] * b[k];
	for (int k = n - 1; k >= 0; k--) {
		for (int j = k + 1; j < n; j++)
			b[k] -= lu[k * n + j] * b[j];
		b[k] /= lu[k * n + k];
	}
}

/* Solve A^T x = b in place of b, for A factored by dense_lu (P A = L U:
 * U^T y = b, L^T z = y, x = P^T z). */
static inline void dense_solve_t(const double *lu, int n, const int *piv, double *b)
{
	for (int k = 0; k < n; k++) {
		for (int j = 0; j < k; j++)
			b[k] -= lu[j * n + k] * b[j];
		b[k] /= lu[k * n + k];
	}
	for (int k = n - 1; k >= 0; k--)
		for (int i = k + 1; i < n; i++)
			b[k] -= lu[i * n + k] * b[i];
	for (int k = n - 1; k >= 0; k--) {
		double t = b[piv[k]];
		b[piv[k]] = b[k];
		b[k] = t;
	}
}

#endif
