/* Modal analysis of a simply supported Euler-Bernoulli beam with open
 * cracks modelled as rotational springs (docs/physics.md §2). */
#ifndef VBIX_MODES_H
#define VBIX_MODES_H

#include "vbix.h"

#define MODES_MAX_SEG (VBIX_MAX_CRACKS + 1)

/* The beam as the modal analysis needs it. */
typedef struct {
	double L;  /* m */
	double EI; /* N m^2 */
	double m;  /* kg/m */
	int ncracks;
	double crack_x[VBIX_MAX_CRACKS];     /* m, strictly increasing, inside (0, L) */
	double crack_theta[VBIX_MAX_CRACKS]; /* non-dimensional flexibility E I / (K_t L) */
} modes_beam;

typedef struct modes modes;

/* Finds the first n natural frequencies (bracketed roots of the
 * characteristic determinant: none skipped, none twice), their mode shapes
 * and K_j = integral of Phi_j^2 (m), and tabulates the shapes for fast
 * sampling. */
int modes_compute(const modes_beam *beam, int n, modes **out, vbix_error *err);

/* Releases a holder's reference (NULL is fine); the last frees the result.
 * A result is read-only once computed, so holders may share it across
 * threads. */
void modes_free(modes *md);

/* Takes another reference to md and returns it. */
modes *modes_ref(modes *md);

/* 1 if md holds the first n modes of exactly this beam, else 0. */
int modes_match(const modes *md, const modes_beam *beam, int n);

/* lambda_j (1/m) of mode j (0-based). */
double modes_lambda(const modes *md, int j);

/* omega_j (rad/s) of mode j. */
double modes_omega(const modes *md, int j);

/* K_j (m) of mode j. */
double modes_K(const modes *md, int j);

/* Exact Phi_j and its first three derivatives at x (left limit at a crack). */
void modes_eval(const modes *md, int j, double x, double d[4]);

/* Phi_j(x) and Phi_j'(x) for every mode from the table (cubic Hermite,
 * relative error below 1e-6); dphi may be NULL. Both hold MODES_PAD(n)
 * values, zeros beyond n (four modes at a time). */
#define MODES_PAD(n) (((n) + 3) & ~3)
void modes_sample(const modes *md, double x, double *restrict phi, double *restrict dphi);

#endif
