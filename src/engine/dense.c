/* Small dense linear systems (the vehicle's statics, the coupled static
 * start, the solver's capacitance matrix, the frequency response). */
#include "dense.h"

#include <complex.h>
#include <math.h>

int dense_solve(int n, int stride, double *a, double *b)
{
	for (int c = 0; c < n; c++) {
		int p = c;
		for (int r = c + 1; r < n; r++)
			if (fabs(a[r * stride + c]) > fabs(a[p * stride + c]))
				p = r;
		if (!(fabs(a[p * stride + c]) > 0))
			return 1;
		if (p != c) {
			for (int j = 0; j < n; j++) {
				double t = a[c * stride + j];
				a[c * stride + j] = a[p * stride + j], a[p * stride + j] = t;
			}
			double t = b[c];
			b[c] = b[p], b[p] = t;
		}
		for (int r = c + 1; r < n; r++) {
			double f = a[r * stride + c] / a[c * stride + c];
			if (f == 0.0)
				continue;
			for (int j = c; j < n; j++)
				a[r * stride + j] -= f * a[c * stride + j];
			b[r] -= f * b[c];
		}
	}
	for (int r = n - 1; r >= 0; r--) {
		double t = b[r];
		for (int j = r + 1; j < n; j++)
			t -= a[r * stride + j] * b[j];
		b[r] = t / a[r * stride + r];
	}
	return 0;
}


int dense_invert(int n, int stride, const double *a, double *inv, int istride)
{
	if (n < 1 || n > DENSE_MAX)
		return 1;
	double w[DENSE_MAX][2 * DENSE_MAX];
	for (int i = 0; i < n; i++)
		for (int j = 0; j < 2 * n; j++)
			w[i][j] = j < n ? a[i * stride + j] : (j - n == i);
	for (int c = 0; c < n; c++) {
		int p = c;
		for (int r = c + 1; r < n; r++)
			if (fabs(w[r][c]) > fabs(w[p][c]))
				p = r;
		if (w[p][c] == 0.0)
			return 1;
		if (p != c)
			for (int j = 0; j < 2 * n; j++) {
				double t = w[c][j];
				w[c][j] = w[p][j];
				w[p][j] = t;
			}
		double piv = w[c][c];
		for (int j = 0; j < 2 * n; j++)
			w[c][j] /= piv;
		for (int r = 0; r < n; r++) {
			if (r == c || w[r][c] == 0.0)
				continue;
			double f = w[r][c];
			for (int j = 0; j < 2 * n; j++)
				w[r][j] -= f * w[c][j];
		}
	}
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			inv[i * istride + j] = w[i][n + j];
	return 0;
}

int dense_solve_complex(int n, double complex *a, double complex *b)
{
	for (int c = 0; c < n; c++) {
		int piv = c;
		for (int r = c + 1; r < n; r++)
			if (cabs(a[r * n + c]) > cabs(a[piv * n + c]))
				piv = r;
		if (!(cabs(a[piv * n + c]) > 0))
			return 1;
		if (piv != c) {
			for (int k = 0; k < n; k++) {
				double complex t = a[c * n + k];
				a[c * n + k] = a[piv * n + k];
				a[piv * n + k] = t;
			}
			double complex t = b[c];
			b[c] = b[piv];
			b[piv] = t;
		}
		for (int r = c + 1; r < n; r++) {
			double complex f = a[r * n + c] / a[c * n + c];
			if (f == 0)
				continue;
			for (int k = c; k < n; k++)
				a[r * n + k] -= f * a[c * n + k];
			b[r] -= f * b[c];
		}
	}
	for (int r = n - 1; r >= 0; r--) {
		double complex s = b[r];
		for (int k = r + 1; k < n; k++)
			s -= a[r * n + k] * b[k];
		b[r] = s / a[r * n + r];
	}
	return 0;
}
