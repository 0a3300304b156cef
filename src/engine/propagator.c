/* The exact step of a damped oscillator under a linear load, from the
 * matrix exponential of the oscillator augmented with the load's ramp. */
#include "propagator.h"

#include <math.h>
#include <string.h>

static void matmul4(const double a[4][4], const double b[4][4], double c[4][4])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double s = 0.0;
			for (int k = 0; k < 4; k++)
				s += a[i][k] * b[k][j];
			c[i][j] = s;
		}
}

/* exp(A theta) by scaling, a Taylor series and squaring. In units where
 * time is omega t, displacements are q and loads F / (M omega^2), the
 * augmented state (q, q' / omega, G, dG/dtau) has
 *   A = [0 1 0 0; -1 -2 zeta 1 0; 0 0 0 1; 0 0 0 0],
 * entries of order one whatever the oscillator. */
static void expm_augmented(double zeta, double theta, double e[4][4])
{
	const double a[4][4] = {{0, 1, 0, 0}, {-1, -2 * zeta, 1, 0}, {0, 0, 0, 1}, {0, 0, 0, 0}};
	const double norm = 2.0 + 2.0 * zeta; /* the largest absolute row sum, bounded */
	int s = 0;
	while (theta * norm / ldexp(1.0, s) > 0.25)
		s++;
	const double h = theta / ldexp(1.0, s);
	double term[4][4], next[4][4], ah[4][4];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			ah[i][j] = a[i][j] * h;
			term[i][j] = e[i][j] = i == j;
		}
	/* 0.5^16 / 16! is far below rounding */
	for (int k = 1; k <= 16; k++) {
		matmul4(term, ah, next);
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++) {
				term[i][j] = next[i][j] / k;
				e[i][j] += term[i][j];
			}
	}
	for (int r = 0; r < s; r++) {
		matmul4(e, e, next);
		memcpy(e, next, sizeof next);
	}
}

void propagator_make(double omega, double zeta, double M, double h, propagator *p)
{
	double e[4][4];
	const double theta = omega * h;
	expm_augmented(zeta, theta, e);
	const double g = 1.0 / (M * omega * omega); /* F -> G */
	p->a11 = e[0][0];
	p->a12 = e[0][1] / omega;
	p->b0 = (e[0][2] - e[0][3] / theta) * g;
	p->b1 = e[0][3] / theta * g;
	p->a21 = omega * e[1][0];
	p->a22 = e[1][1];
	p->c0 = omega * (e[1][2] - e[1][3] / theta) * g;
	p->c1 = omega * e[1][3] / theta * g;
}
