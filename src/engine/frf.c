/* Frequency response of the beam with its TMDs (docs/physics.md,
 * frequency response): the receptance from the modes kept and the TMD
 * equations, one small complex solve per frequency. */
#include "vbix.h"

#include <complex.h>
#undef I /* vbix_params has a field I; write _Complex_I */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dense.h"

#define GOLDEN_ITERATIONS 80

static double shape(const vbix_model *m, int j, double x)
{
	double d[4];
	vbix_model_shape(m, j, x, d);
	return d[0];
}

static int check_point(const vbix_model *m, const char *what, double x, vbix_error *err)
{
	double L = vbix_model_params(m)->L;
	if (!(x >= 0 && x <= L))
		return vbix_fail(err, VBIX_EINPUT, "%s = %g m: must be on the span [0, %g] m", what, x, L);
	return VBIX_OK;
}

/* The receptance between two points at any frequency: the mode shapes at
 * the load, the observation point and the TMDs, sampled once. */
typedef struct {
	const vbix_model *m;
	int n, nt;
	double load[VBIX_MAX_MODES], obs[VBIX_MAX_MODES];
	double tmd[VBIX_MAX_TMDS][VBIX_MAX_MODES];
} frf_points;

static int points_init(const vbix_model *m, int with_tmd, double x_obs, double x_load, frf_points *P,
		       vbix_error *err)
{
	int rc;
	if ((rc = check_point(m, "x_obs", x_obs, err)) || (rc = check_point(m, "x_load", x_load, err)))
		return rc;
	P->m = m;
	P->n = vbix_model_nmodes(m);
	P->nt = with_tmd ? vbix_model_ntmd(m) : 0;
	for (int j = 0; j < P->n; j++) {
		P->load[j] = shape(m, j, x_load);
		P->obs[j] = shape(m, j, x_obs);
		for (int i = 0; i < P->nt; i++)
			P->tmd[i][j] = shape(m, j, vbix_model_tmd(m, i)->x);
	}
	return VBIX_OK;
}

static int receptance(const frf_points *P, double f, vbix_receptance *h, vbix_error *err)
{
	if (!(f >= 0 && isfinite(f)))
		return vbix_fail(err, VBIX_EINPUT, "frequency %g Hz: must be finite and >= 0", f);
	const vbix_model *m = P->m;
	const int n = P->n;
	const double zeta = vbix_model_params(m)->zeta, w = 2 * M_PI * f;
	double complex a[VBIX_MAX_MODES * VBIX_MAX_MODES], b[VBIX_MAX_MODES];
	memset(a, 0, sizeof *a * (size_t)n * (size_t)n);
	for (int j = 0; j < n; j++) {
		const vbix_mode_info *mo = vbix_model_mode(m, j);
		a[j * n + j] = mo->modal_mass * (mo->omega * mo->omega - w * w + 2 * _Complex_I * zeta * mo->omega * w);
		b[j] = P->load[j];
	}
	for (int i = 0; i < P->nt; i++) {
		const vbix_tmd_info *t = vbix_model_tmd(m, i);
		double complex s = t->k + _Complex_I * w * t->c, den = s - w * w * t->mass;
		if (!(cabs(den) > 0))
			return vbix_fail(err, VBIX_ENUMERIC, "TMD %d is undamped and resonant at f = %g Hz", i + 1,
					 f);
		double complex dyn = w * w * t->mass * s / den; /* the TMD's force per unit beam deflection */
		const double *phi = P->tmd[i];
		for (int r = 0; r < n; r++)
			for (int c = 0; c < n; c++)
				a[r * n + c] -= dyn * phi[r] * phi[c];
	}
	if (dense_solve_complex(n, a, b))
		return vbix_fail(err, VBIX_ENUMERIC, "singular at f = %g Hz (an undamped resonance: give "
				 "bridge.zeta > 0 or another frequency)", f);
	double complex hw = 0;
	for (int j = 0; j < n; j++)
		hw += P->obs[j] * b[j];
	h->re = creal(hw);
	h->im = cimag(hw);
	return VBIX_OK;
}

int vbix_frf_at(const vbix_model *m, int with_tmd, double x_obs, double x_load, double f, vbix_receptance *h,
		vbix_error *err)
{
	frf_points P;
	int rc = points_init(m, with_tmd, x_obs, x_load, &P, err);
	return rc ? rc : receptance(&P, f, h, err);
}

int vbix_frf(const vbix_model *m, int with_tmd, double x_obs, double x_load, const double *f, size_t n,
	     vbix_receptance *h, vbix_error *err)
{
	frf_points P;
	int rc = n ? points_init(m, with_tmd, x_obs, x_load, &P, err) : VBIX_OK;
	for (size_t i = 0; i < n && !rc; i++)
		rc = receptance(&P, f[i], &h[i], err);
	return rc;
}

/* |H| at f, or -1 on an error (err set). */
static double magnitude(const frf_points *P, double f, int *rc, vbix_error *err)
{
	vbix_receptance h;
	*rc = receptance(P, f, &h, err);
	if (*rc == VBIX_ENUMERIC) { /* exactly at an undamped resonance */
		*rc = VBIX_OK;
		return INFINITY;
	}
	return *rc ? -1.0 : hypot(h.re, h.im);
}

/* vbix_frf_peaks on the points P; |H| on the grid f from h when given (the
 * receptance there, computed already). */
static int peaks_of(const frf_points *P, const double *f, const vbix_receptance *h, size_t n,
		    vbix_peak_found *peaks, int max, vbix_error *err)
{
	const double g = 0.5 * (sqrt(5.0) - 1.0);
	int np = 0, rc = 0;
	double prev = -1, cur = -1, next;
	for (size_t k = 0; k < n && np < max; k++) {
		if (k > 0 && !(f[k] > f[k - 1]))
			return vbix_fail(err, VBIX_EINPUT, "the frequencies must ascend (f[%zu] = %g Hz after %g Hz)",
					 k, f[k], f[k - 1]), -1;
		next = h ? hypot(h[k].re, h[k].im) : magnitude(P, f[k], &rc, err);
		if (rc)
			return -1;
		if (k >= 2 && cur > prev && cur >= next) {
			double lo = f[k - 2], hi = f[k];
			double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
			double m1 = magnitude(P, x1, &rc, err), m2 = -1;
			if (!rc)
				m2 = magnitude(P, x2, &rc, err);
			for (int it = 0; !rc && it < GOLDEN_ITERATIONS; it++) {
				if (m1 > m2) {
					hi = x2, x2 = x1, m2 = m1, x1 = hi - g * (hi - lo);
					m1 = magnitude(P, x1, &rc, err);
				} else {
					lo = x1, x1 = x2, m1 = m2, x2 = lo + g * (hi - lo);
					m2 = magnitude(P, x2, &rc, err);
				}
			}
			if (rc)
				return -1;
			peaks[np].f = m1 > m2 ? x1 : x2;
			peaks[np++].amp = fmax(m1, m2);
		}
		prev = cur;
		cur = next;
	}
	return np;
}

int vbix_frf_peaks(const vbix_model *m, int with_tmd, double x_obs, double x_load, const double *f, size_t n,
		   vbix_peak_found *peaks, int max, vbix_error *err)
{
	frf_points P;
	if (n && max > 0 && points_init(m, with_tmd, x_obs, x_load, &P, err))
		return -1;
	return peaks_of(&P, f, NULL, n, peaks, max, err);
}

const char *const vbix_frf_case_names[] = {"intact", "intact_tmd", "damaged", "damaged_tmd", NULL};

void vbix_frf_set_free(vbix_frf_set *s)
{
	free(s->f);
	for (int c = 0; c < VBIX_FRF_NCASES; c++)
		s->h[c] = NULL;
	s->f = NULL;
}

/* One case of s on model m into the slots of case c. */
static int frf_case(const vbix_model *m, int with_tmd, int c, vbix_frf_set *s, vbix_error *err)
{
	vbix_receptance h0;
	frf_points P;
	int rc = points_init(m, with_tmd, s->x_obs, s->x_load, &P, err);
	/* an undamped beam's exact resonance on the grid: infinite, not an error */
	for (size_t i = 0; i < s->n && !rc; i++)
		if ((rc = receptance(&P, s->f[i], &s->h[c][i], err)) == VBIX_ENUMERIC) {
			s->h[c][i].re = INFINITY;
			s->h[c][i].im = 0.0;
			rc = VBIX_OK;
		}
	if (!rc)
		rc = receptance(&P, 0.0, &h0, err);
	if (rc)
		return rc;
	s->static_h[c] = h0.re;
	s->npeaks[c] = peaks_of(&P, s->f, s->h[c], s->n, s->peaks[c], VBIX_FRF_MAX_PEAKS, err);
	s->has[c] = 1;
	return s->npeaks[c] < 0 ? err->code : VBIX_OK;
}

int vbix_frf_set_run(const vbix_model *m, double x_obs, double x_load, double f_from, double f_to, size_t n,
		     vbix_frf_set *s, vbix_error *err)
{
	memset(s, 0, sizeof *s);
	if (!(f_from >= 0 && isfinite(f_from)) || !(f_to > f_from && isfinite(f_to)))
		return vbix_fail(err, VBIX_EINPUT, "frequency range %g .. %g Hz: need 0 <= from < to, finite",
				 f_from, f_to);
	if (n < 2 || n > VBIX_FRF_MAX_POINTS)
		return vbix_fail(err, VBIX_EINPUT, "%zu frequencies: allowed 2..%d", n, VBIX_FRF_MAX_POINTS);
	int rc;
	if ((rc = check_point(m, "x_obs", x_obs, err)) || (rc = check_point(m, "x_load", x_load, err)))
		return rc;
	s->x_obs = x_obs;
	s->x_load = x_load;
	s->n = n;
	s->f = malloc(n * (sizeof *s->f + VBIX_FRF_NCASES * sizeof(vbix_receptance)));
	if (!s->f)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory for %zu frequencies", n);
	for (size_t i = 0; i < n; i++)
		s->f[i] = f_from + (f_to - f_from) * (double)i / (double)(n - 1);
	for (int c = 0; c < VBIX_FRF_NCASES; c++)
		s->h[c] = (vbix_receptance *)(void *)(s->f + n) + (size_t)c * n;
	vbix_params p = *vbix_model_params(m);
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		p.crack[k].depth = 0.0;
	vbix_model *intact = NULL;
	int tmd = vbix_model_ntmd(m) > 0;
	rc = vbix_model_new(&p, &intact, err);
	if (!rc)
		rc = frf_case(intact, 0, VBIX_FRF_INTACT, s, err);
	if (!rc && tmd)
		rc = frf_case(intact, 1, VBIX_FRF_INTACT_TMD, s, err);
	if (!rc)
		rc = frf_case(m, 0, VBIX_FRF_DAMAGED, s, err);
	if (!rc && tmd)
		rc = frf_case(m, 1, VBIX_FRF_DAMAGED_TMD, s, err);
	vbix_model_free(intact);
	for (int c = 0; c < VBIX_FRF_NCASES; c++)
		if (!s->has[c])
			s->h[c] = NULL;
	if (rc)
		vbix_frf_set_free(s);
	return rc;
}
