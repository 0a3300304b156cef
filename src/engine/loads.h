/* Bending moment and shear force by the mode-acceleration method
 * (docs/physics.md, load effects): the exact static moment (shear) of the
 * instantaneous loads on the simply supported beam, from its influence
 * lines, plus the modal dynamic correction
 *   M(x) = M_static(x) - E I sum_j Phi_j''(x) (q_j - q_j^static),
 *   V(x) = V_static(x) - E I sum_j Phi_j'''(x) (q_j - q_j^static),
 *   q_j^static = sum_f F_f Phi_j(x_f) / Kq_j,  Kq_j = omega_j^2 rho A K_j.
 * Sagging moment positive, loads downward positive, V = dM/dx; at a point
 * where a load acts the shear is the one just to its left (the load counts
 * as being to the right of the section). */
#ifndef VBIX_LOADS_H
#define VBIX_LOADS_H

#include "modes.h"
#include "vbix.h"

/* per-mode arrays hold the modes padded with zeros to a multiple of 4 */
#define LOADS_NP MODES_PAD(VBIX_MAX_MODES)

/* The sections where the load effects are wanted, with the mode shapes'
 * curvature and its derivative there, scaled by -E I. */
typedef struct {
	int n, np;                     /* modes, and padded to a multiple of 4 */
	double L;                      /* m */
	double inv_kq[LOADS_NP]; /* 1 / Kq_j, 1/(N/m) */
	/* section 0 is sim.x_obs, then one per crack (p.crack[] order) */
	int nsec;
	double xs[1 + VBIX_MAX_CRACKS];
	double b2[1 + VBIX_MAX_CRACKS][LOADS_NP]; /* -E I Phi_j'', N m per unit q */
	double b3[1 + VBIX_MAX_CRACKS][LOADS_NP]; /* -E I Phi_j''', N per unit q */
	/* the envelope's sections, x = i L / (nenv - 1); nenv = 0: none */
	int nenv;
	double ex[VBIX_MAX_ENVELOPE];
	double eb2[VBIX_MAX_ENVELOPE][LOADS_NP];
	double eb3[VBIX_MAX_ENVELOPE][LOADS_NP];
} loads;

/* The loads acting on the beam at one instant. */
typedef struct {
	int n;                  /* forces */
	const double *x;        /* m, where each acts (on the span) */
	const double *f;        /* N, downward */
	const double *const *g; /* Phi_j(x), one vector of modes per force (padded) */
} loads_forces;

/* Precomputes the sections of model m: sim.x_obs, its cracks and, when
 * envelope is non-zero, sim.envelope points along the span. */
void loads_init(loads *ld, const vbix_model *m, int envelope);

/* dq[j] = q_j - q_j^static for the modal coordinates q under the loads F:
 * the part of the response that the static moment does not hold; q, dq
 * and the forces' vectors padded (zeros beyond n, LOADS_NP at most). */
void loads_correction(const loads *ld, const loads_forces *F, const double *restrict q, double *restrict dq);

/* Static bending moment (N m, sagging positive) at x (m) of the loads F on
 * a simply supported span L (m), from the influence lines. */
double loads_static_moment(double L, const loads_forces *F, double x);

/* Static shear force (N) just to the left of x (m), as loads_static_moment. */
double loads_static_shear(double L, const loads_forces *F, double x);

/* Moment (N m) and shear (N) at section k from the static parts and dq
 * (the shear comes almost free with the moment: both are always given). */
void loads_section(const loads *ld, const loads_forces *F, const double *dq, int k, double *M, double *V);

/* The load effects of the loads F with the modal coordinates q (padded):
 * vals[2 c] the moment (N m) and vals[2 c + 1] the shear (N) at section c
 * as loads_section, then at the first nenv envelope points as
 * loads_envelope_point; with na > 0, *ms the static moment at section 0
 * of the first na forces' static loads fs (as loads_static_moment). */
void loads_values(const loads *ld, const loads_forces *F, const double *restrict q, int nenv, const double *fs, int na,
		  double *restrict vals, double *ms);

/* Moment and shear at envelope point i. */
void loads_envelope_point(const loads *ld, const loads_forces *F, const double *dq, int i, double *M, double *V);

#endif
