/* lin.h - a small dense linear system: LU with partial pivoting.
 *
 * For the kinds whose pose is a Newton iteration on a handful of
 * unknowns (the five-link's six), where the Jacobian is factored once a
 * step and solved for several right-hand sides (the step, and the
 * velocity state per mm of travel and of rack).  The caller fills the
 * matrix in place (lin_row) and factors it there; rows are exchanged by
 * their pointers, not copied.  Header-only, so the solver's inner loop
 * inlines it; the size is the caller's, at most LIN_MAX.  No I/O. */
#ifndef HP_LIN_H
#define HP_LIN_H

#include <math.h>

#define LIN_MAX 6

/* The loops run at most LIN_MAX times: unrolled whole, the inner loops'
 * bounds are constants too (gcc and clang both read the pragma). */
#define LIN_UNROLL _Pragma("GCC unroll 6")

struct lin_lu {
	int n;
	double a[LIN_MAX][LIN_MAX]; /* the matrix, rows in their first order */
	double *row[LIN_MAX];       /* the rows in pivot order: L below the diagonal (unit), U on and above */
	int perm[LIN_MAX];          /* row i of the pivot order is row perm[i] of the matrix */
	double inv[LIN_MAX];        /* 1 / U's diagonal */
};

/* Row i of the matrix, to fill before lin_factor. */
static inline double *lin_row(struct lin_lu *lu, int i) { return lu->a[i]; }

/* Factor the n x n matrix of lu in place.  0 when a pivot is below tiny
 * (the matrix is singular at the scale of its entries). */
static inline int lin_factor(struct lin_lu *lu, int n, double tiny)
{
	lu->n = n;
	LIN_UNROLL
	for (int i = 0; i < n; i++) {
		lu->row[i] = lu->a[i];
		lu->perm[i] = i;
	}
	LIN_UNROLL
	for (int c = 0; c < n; c++) {
		int p = c;
		double best = fabs(lu->row[c][c]), *t, inv;
		LIN_UNROLL
		for (int i = c + 1; i < n; i++)
			if (fabs(lu->row[i][c]) > best) {
				best = fabs(lu->row[i][c]);
				p = i;
			}
		if (!(best > tiny))
			return 0;
		if (p != c) {
			int k = lu->perm[c];
			t = lu->row[c];
			lu->row[c] = lu->row[p];
			lu->row[p] = t;
			lu->perm[c] = lu->perm[p];
			lu->perm[p] = k;
		}
		t = lu->row[c];
		inv = lu->inv[c] = 1.0 / t[c];
		LIN_UNROLL
		for (int i = c + 1; i < n; i++) {
			double *ri = lu->row[i], q = ri[c] * inv;
			ri[c] = q;
			LIN_UNROLL
			for (int j = c + 1; j < n; j++)
				ri[j] -= q * t[j];
		}
	}
	return 1;
}

/* Solve for k right-hand sides: b[r] (n entries each) becomes the x of
 * m x = b[r], with lu from lin_factor. */
static inline void lin_solve_k(const struct lin_lu *lu, double (*b)[LIN_MAX], int k)
{
	int n = lu->n;
	LIN_UNROLL
	for (int r = 0; r < k; r++) {
		double x[LIN_MAX];
		LIN_UNROLL
		for (int i = 0; i < n; i++) { /* the exchanges, then L */
			const double *ri = lu->row[i];
			double v = b[r][lu->perm[i]];
			LIN_UNROLL
			for (int j = 0; j < i; j++)
				v -= ri[j] * x[j];
			x[i] = v;
		}
		LIN_UNROLL
		for (int i = n - 1; i >= 0; i--) { /* U */
			const double *ri = lu->row[i];
			double v = x[i];
			LIN_UNROLL
			for (int j = i + 1; j < n; j++)
				v -= ri[j] * x[j];
			x[i] = v * lu->inv[i];
		}
		LIN_UNROLL
		for (int i = 0; i < n; i++)
			b[r][i] = x[i];
	}
}

/* One right-hand side, b of at least n entries. */
static inline void lin_solve(const struct lin_lu *lu, double *b)
{
	double x[1][LIN_MAX];
	LIN_UNROLL
	for (int i = 0; i < lu->n; i++)
		x[0][i] = b[i];
	lin_solve_k(lu, x, 1);
	LIN_UNROLL
	for (int i = 0; i < lu->n; i++)
		b[i] = x[0][i];
}

#endif
