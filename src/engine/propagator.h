/* The exact discrete propagator of a damped oscillator under a load that
 * varies linearly over the step (docs/physics.md §7.6). */
#ifndef VBIX_PROPAGATOR_H
#define VBIX_PROPAGATOR_H

/* Over a step h, M q'' + 2 zeta omega M q' + omega^2 M q = F(t) with F linear
 * from F0 to F1 gives exactly
 *   q1 = a11 q0 + a12 v0 + b0 F0 + b1 F1
 *   v1 = a21 q0 + a22 v0 + c0 F0 + c1 F1. */
typedef struct {
	double a11, a12, a21, a22; /* -, s, 1/s, - */
	double b0, b1;             /* m/N (per unit modal force) */
	double c0, c1;             /* m/(N s) */
} propagator;

/* The propagator of the oscillator (omega rad/s, zeta >= 0, modal mass M kg)
 * over h s, to rounding, for any omega h and any damping. */
void propagator_make(double omega, double zeta, double M, double h, propagator *p);

/* The same over h and over h / 2 (half), from one exponential. */
void propagator_make_pair(double omega, double zeta, double M, double h, propagator *p, propagator *half);

/* The largest block of lumped DOFs stepped together (the vehicle's). */
#define PROPAGATOR_MAX_DOF 8

/* The exact step of nb lumped DOFs M s'' + C s' + K s = f(t) over h s with
 * f linear from f0 to f1: s1 = Pss s0 + Psv v0 + G0s f0 + G1s f1 and
 * v1 = Pvs s0 + Pvv v0 + G0v f0 + G1v f1. M, K, C and the results are
 * row-major nb x nb with rows `stride` doubles apart. 0 on success, 1 if
 * M is singular. */
typedef struct {
	double *ss, *sv, *vs, *vv, *g0s, *g1s, *g0v, *g1v;
} propagator_block;

int propagator_block_make(int nb, int stride, const double *M, const double *K, const double *C, double h,
			  const propagator_block *out);

/* The same over h into out and over h / 2 into half, from one exponential. */
int propagator_block_make_pair(int nb, int stride, const double *M, const double *K, const double *C, double h,
			       const propagator_block *out, const propagator_block *half);

#endif
