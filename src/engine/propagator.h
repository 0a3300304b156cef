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

#endif
