/* Bending moment and shear by the mode-acceleration method (loads.h). */
#include "loads.h"

#include <stddef.h>
#include <string.h>

#include "hot.h"
#include "model_internal.h"

/* -E I Phi_j'' and -E I Phi_j''' of every mode at x, zeros in the padding. */
static void section_shapes(const vbix_model *m, double x, double *b2, double *b3)
{
	const double EI = m->p.E * m->p.I;
	for (int j = 0; j < m->n; j++) {
		double d[4];
		modes_eval(m->md, j, x, d);
		b2[j] = -EI * d[2];
		b3[j] = -EI * d[3];
	}
	for (int j = m->n; j < MODES_PAD(m->n); j++)
		b2[j] = b3[j] = 0.0;
}

void loads_init(loads *ld, const vbix_model *m, int envelope)
{
	memset(ld, 0, offsetof(loads, b2)); /* the shape tables are filled as far as used */
	ld->nenv = 0;
	const vbix_params *p = &m->p;
	ld->n = m->n;
	ld->np = MODES_PAD(m->n);
	ld->L = p->L;
	const double mass = p->rho * p->A;
	for (int j = 0; j < m->n; j++) {
		const double w = m->mode[j].omega;
		ld->inv_kq[j] = 1.0 / (w * w * mass * m->mode[j].K);
	}
	ld->xs[ld->nsec++] = p->x_obs;
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		if (p->crack[k].depth > 0)
			ld->xs[ld->nsec++] = p->crack[k].x;
	for (int s = 0; s < ld->nsec; s++)
		section_shapes(m, ld->xs[s], ld->b2[s], ld->b3[s]);
	if (!envelope)
		return;
	ld->nenv = p->envelope < 2 ? 2 : p->envelope > VBIX_MAX_ENVELOPE ? VBIX_MAX_ENVELOPE : p->envelope;
	for (int i = 0; i < ld->nenv; i++) {
		ld->ex[i] = i == ld->nenv - 1 ? p->L : p->L * i / (ld->nenv - 1);
		section_shapes(m, ld->ex[i], ld->eb2[i], ld->eb3[i]);
	}
}

/* loads_correction for n (padded) modes known at compile time. */
static inline __attribute__((always_inline)) void correction_n(const loads *ld, const loads_forces *F,
							      const double *restrict q, double *restrict dq,
							      const int n)
{
	const int nf = F->n; /* element-wise: the padding too */
	const double *inv = ld->inv_kq;
	if (nf == 0) {
		for (int j = 0; j < n; j++)
			dq[j] = q[j];
		return;
	}
	/* q^static * Kq = sum_f P_f g_f, the forces added in their order; one
	 * pass for the usual one or two (an axle and a TMD), else the last
	 * force in the pass that takes q - q^static */
	const double *g0 = F->g[0], P0 = F->f[0], *gl = F->g[nf - 1], Pl = F->f[nf - 1];
	if (nf == 1) {
		for (int j = 0; j < n; j++)
			dq[j] = q[j] - P0 * g0[j] * inv[j];
		return;
	}
	if (nf == 2) {
		for (int j = 0; j < n; j++)
			dq[j] = q[j] - (P0 * g0[j] + Pl * gl[j]) * inv[j];
		return;
	}
	double qs[LOADS_NP];
	for (int j = 0; j < n; j++)
		qs[j] = P0 * g0[j];
	for (int f = 1; f < nf - 1; f++) {
		const double *g = F->g[f], P = F->f[f];
		for (int j = 0; j < n; j++)
			qs[j] += P * g[j];
	}
	for (int j = 0; j < n; j++)
		dq[j] = q[j] - (qs[j] + Pl * gl[j]) * inv[j];
}

/* Calls body(n) with the padded mode count np as a compile-time constant
 * for the usual sizes. */
#define LOADS_DISPATCH(np, body)                                                                                       \
	switch (np) {                                                                                                  \
	case 4:                                                                                                        \
		body(4);                                                                                               \
		break;                                                                                                 \
	case 8:                                                                                                        \
		body(8);                                                                                               \
		break;                                                                                                 \
	case 12:                                                                                                       \
		body(12);                                                                                              \
		break;                                                                                                 \
	case 16:                                                                                                       \
		body(16);                                                                                              \
		break;                                                                                                 \
	default:                                                                                                       \
		body(np);                                                                                              \
		break;                                                                                                 \
	}

HOT_SAME_BITS void loads_correction(const loads *ld, const loads_forces *F, const double *restrict q, double *restrict dq)
{
#define CORRECTION(n) correction_n(ld, F, q, dq, n)
	LOADS_DISPATCH(ld->np, CORRECTION)
#undef CORRECTION
}

/* The static moment and shear at x of the loads F on a span L, one pass;
 * with na > 0, *ms the static moment at x of the first na forces' static
 * loads fs (as loads_static_moment). */
static inline __attribute__((always_inline)) void static_effects_with(double L, const loads_forces *F, double x,
								     const double *fs, int na, double *M,
								     double *V, double *ms)
{
	double m = 0.0, v = 0.0, st = 0.0;
	const double Lx = L - x;
	for (int f = 0; f < na; f++) {
		const double xf = F->x[f], P = F->f[f];
		if (xf >= x) {
			const double Lf = L - xf;
			m += P * x * Lf;
			v += P * Lf;
			st += fs[f] * (x * Lf);
		} else {
			m += P * xf * Lx;
			v -= P * xf;
			st += fs[f] * (xf * Lx);
		}
	}
	if (na > 0)
		*ms = st / L;
	for (int f = na; f < F->n; f++) {
		const double xf = F->x[f], P = F->f[f];
		if (xf >= x) { /* the load right of the section */
			m += P * x * (L - xf);
			v += P * (L - xf);
		} else {
			m += P * xf * (L - x);
			v -= P * xf;
		}
	}
	*M = m / L;
	*V = v / L;
}

static void static_effects(double L, const loads_forces *F, double x, double *M, double *V)
{
	static_effects_with(L, F, x, NULL, 0, M, V, NULL);
}

double loads_static_moment(double L, const loads_forces *F, double x)
{
	/* influence line of a unit load at xf: x (L - xf) / L left of it,
	 * xf (L - x) / L right of it */
	double s = 0.0;
	for (int f = 0; f < F->n; f++) {
		const double xf = F->x[f];
		s += F->f[f] * (xf >= x ? x * (L - xf) : xf * (L - x));
	}
	return s / L;
}

double loads_static_shear(double L, const loads_forces *F, double x)
{
	/* left of the load the left reaction (L - xf) / L, right of it
	 * minus the right reaction xf / L; a load at x counts as right of it */
	double s = 0.0;
	for (int f = 0; f < F->n; f++) {
		const double xf = F->x[f];
		s += F->f[f] * (xf >= x ? L - xf : -xf);
	}
	return s / L;
}

void loads_section(const loads *ld, const loads_forces *F, const double *dq, int k, double *M, double *V)
{
	double ms, vs, d[2];
	static_effects(ld->L, F, ld->xs[k], &ms, &vs);
	dot_pair(ld->np, dq, ld->b2[k], ld->b3[k], d); /* the modal part */
	*M = ms + d[0];
	*V = vs + d[1];
}

void loads_envelope_point(const loads *ld, const loads_forces *F, const double *dq, int i, double *M, double *V)
{
	double ms, vs, d[2];
	static_effects(ld->L, F, ld->ex[i], &ms, &vs);
	dot_pair(ld->np, dq, ld->eb2[i], ld->eb3[i], d);
	*M = ms + d[0];
	*V = vs + d[1];
}

/* loads_values for n (padded) modes known at compile time. */
static inline __attribute__((always_inline)) void values_n(const loads *ld, const loads_forces *F,
							  const double *restrict q, int nenv, const double *fs, int na,
							  double *restrict vals, double *ms, const int n)
{
	double dq[LOADS_NP], ss = 0.0, d[2];
	correction_n(ld, F, q, dq, n);
	for (int c = 0; c < ld->nsec; c++) {
		double *v = vals + 2 * c;
		static_effects_with(ld->L, F, ld->xs[c], fs, c ? 0 : na, &v[0], &v[1], &ss);
		dot_pair(n, dq, ld->b2[c], ld->b3[c], d);
		v[0] += d[0], v[1] += d[1];
	}
	if (na > 0)
		*ms = ss;
	vals += 2 * ld->nsec;
	for (int i = 0; i < nenv; i++) {
		double *v = vals + 2 * i;
		static_effects(ld->L, F, ld->ex[i], &v[0], &v[1]);
		dot_pair(n, dq, ld->eb2[i], ld->eb3[i], d);
		v[0] += d[0], v[1] += d[1];
	}
}

HOT_SAME_BITS void loads_values(const loads *ld, const loads_forces *F, const double *restrict q, int nenv,
				const double *fs, int na, double *restrict vals, double *ms)
{
#define VALUES(n) values_n(ld, F, q, nenv, fs, na, vals, ms, n)
	LOADS_DISPATCH(ld->np, VALUES)
#undef VALUES
}
