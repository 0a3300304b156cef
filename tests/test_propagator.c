/* The exact propagators over a step and half of it from one exponential
 * (propagator_make_pair, propagator_block_make_pair: the half step's
 * exponential squared, and its ramp column rescaled) against each made
 * directly for its own step, and the oscillator's against the closed-form
 * response of an undamped oscillator to a ramp. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "propagator.h"

static void check_pair(double omega, double zeta, double h)
{
	const double M = 1.7e5;
	propagator full, half, f1, h1;
	propagator_make_pair(omega, zeta, M, h, &full, &half);
	propagator_make(omega, zeta, M, h, &f1);
	propagator_make(omega, zeta, M, h / 2, &h1);
	const double *a = &full.a11, *b = &f1.a11, *c = &half.a11, *d = &h1.a11;
	for (int i = 0; i < 8; i++) {
		const double sa = fabs(b[i]) + 1e-300, sc = fabs(d[i]) + 1e-300;
		CHECK(fabs(a[i] - b[i]) <= 1e-12 * sa, "omega h %g zeta %g: coefficient %d over h %.17g vs %.17g",
		      omega * h, zeta, i, a[i], b[i]);
		CHECK(fabs(c[i] - d[i]) <= 1e-12 * sc, "omega h %g zeta %g: coefficient %d over h/2 %.17g vs %.17g",
		      omega * h, zeta, i, c[i], d[i]);
	}
}

/* undamped, at rest, under F = F1 t / h: q(h) = F1 / (M w^2) (1 - sin(w h) / (w h)) */
static void check_ramp(double omega, double h)
{
	const double M = 2.0;
	propagator full, half;
	propagator_make_pair(omega, 0.0, M, h, &full, &half);
	const double th = omega * h, want = 1.0 / (M * omega * omega) * (1 - sin(th) / th);
	CHECK_CLOSE(full.b1, want, 1e-10, 0, "undamped ramp response over omega h = %g", th);
	/* over h / 2 under a ramp from 0 to F1 over that half */
	const double th2 = th / 2, want2 = 1.0 / (M * omega * omega) * (1 - sin(th2) / th2);
	CHECK_CLOSE(half.b1, want2, 1e-10, 0, "undamped ramp response over omega h / 2 = %g", th2);
}

#define NB 3
static void check_block_pair(double h)
{
	const double M[NB * NB] = {900, 50, 0, 50, 400, 0, 0, 0, 700};
	const double K[NB * NB] = {4e5, -1e5, 0, -1e5, 9e5, -3e5, 0, -3e5, 6e5};
	const double C[NB * NB] = {2e3, -5e2, 0, -5e2, 4e3, -1e3, 0, -1e3, 3e3};
	double mem[4][8][NB * NB];
	const propagator_block full = {mem[0][0], mem[0][1], mem[0][2], mem[0][3], mem[0][4], mem[0][5], mem[0][6], mem[0][7]};
	const propagator_block half = {mem[1][0], mem[1][1], mem[1][2], mem[1][3], mem[1][4], mem[1][5], mem[1][6], mem[1][7]};
	const propagator_block f1 = {mem[2][0], mem[2][1], mem[2][2], mem[2][3], mem[2][4], mem[2][5], mem[2][6], mem[2][7]};
	const propagator_block h1 = {mem[3][0], mem[3][1], mem[3][2], mem[3][3], mem[3][4], mem[3][5], mem[3][6], mem[3][7]};
	CHECK(propagator_block_make_pair(NB, NB, M, K, C, h, &full, &half) == 0, "block pair over %g s", h);
	CHECK(propagator_block_make(NB, NB, M, K, C, h, &f1) == 0, "block over %g s", h);
	CHECK(propagator_block_make(NB, NB, M, K, C, h / 2, &h1) == 0, "block over %g s", h / 2);
	double worst = 0, worst_half = 0;
	for (int k = 0; k < 8; k++) {
		double scale = 0, scale_half = 0;
		for (int i = 0; i < NB * NB; i++)
			scale = fmax(scale, fabs(mem[2][k][i])), scale_half = fmax(scale_half, fabs(mem[3][k][i]));
		for (int i = 0; i < NB * NB; i++) {
			worst = fmax(worst, fabs(mem[0][k][i] - mem[2][k][i]) / scale);
			worst_half = fmax(worst_half, fabs(mem[1][k][i] - mem[3][k][i]) / scale_half);
		}
	}
	printf("block pair over %g s: worst %.3g (h), %.3g (h/2), relative to each matrix\n", h, worst, worst_half);
	CHECK(worst < 1e-12, "block over %g s from the pair = made directly (%.3g)", h, worst);
	CHECK(worst_half < 1e-12, "block over %g s from the pair = made directly (%.3g)", h / 2, worst_half);
}

int main(void)
{
	const double omegas[] = {0.3, 8.2, 205.0, 3000.0}, zetas[] = {0.0, 0.03, 0.5};
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 3; j++)
			check_pair(omegas[i], zetas[j], 2.5e-3);
	check_ramp(8.2, 2.5e-3);
	check_ramp(205.0, 2.5e-3);
	check_block_pair(2.5e-3);
	check_block_pair(0.04);
	return check_summary(200);
}
