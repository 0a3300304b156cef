/* Amplitude spectra of sampled signals: a window, zero padding to a power
 * of two, a radix-2 FFT, and peaks located between bins by interpolation
 * (docs/physics.md, drive-by monitoring). */
#include "vbix.h"

#include <complex.h>
#undef I /* vbix_params has a field I; write _Complex_I */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SPECTRUM_MAX_FFT ((size_t)1 << 24)

const char *const vbix_window_names[] = {"hann", "rect", "hamming", NULL};

static double window_value(int window, size_t i, size_t n)
{
	if (n < 2)
		return 1.0;
	double c = cos(2 * M_PI * (double)i / (double)(n - 1));
	switch (window) {
	case VBIX_WINDOW_HANN:
		return 0.5 - 0.5 * c;
	case VBIX_WINDOW_HAMMING:
		return 0.54 - 0.46 * c;
	default:
		return 1.0;
	}
}

/* In-place iterative radix-2 FFT of n (a power of two) points, e^{-i...}. */
static void fft(double complex *a, size_t n)
{
	for (size_t i = 1, j = 0; i < n; i++) {
		size_t bit = n >> 1;
		for (; j & bit; bit >>= 1)
			j ^= bit;
		j ^= bit;
		if (i < j) {
			double complex t = a[i];
			a[i] = a[j];
			a[j] = t;
		}
	}
	for (size_t len = 2; len <= n; len <<= 1) {
		double ang = -2 * M_PI / (double)len;
		for (size_t k = 0; k < len / 2; k++) {
			double complex w = cexp(_Complex_I * ang * (double)k); /* direct: no drift of a recurrence */
			for (size_t i = k; i < n; i += len) {
				double complex u = a[i], v = a[i + len / 2] * w;
				a[i] = u + v;
				a[i + len / 2] = u - v;
			}
		}
	}
}

int vbix_spectrum_compute(const double *x, size_t n, double dt, const vbix_spectrum_opts *o, vbix_spectrum *s,
			  vbix_error *err)
{
	memset(s, 0, sizeof *s);
	int window = o ? o->window : VBIX_WINDOW_HANN, pad = o ? o->pad : 8;
	if (n < 4)
		return vbix_fail(err, VBIX_EINPUT, "spectrum: %zu samples, need at least 4", n);
	if (!(dt > 0) || !isfinite(dt))
		return vbix_fail(err, VBIX_EINPUT, "spectrum: sample step %g s, must be > 0", dt);
	if (window < 0 || window > VBIX_WINDOW_HAMMING)
		return vbix_fail(err, VBIX_EINPUT, "spectrum: window %d: allowed hann|rect|hamming", window);
	if (pad < 1 || pad > 64)
		return vbix_fail(err, VBIX_EINPUT, "spectrum: zero padding factor %d: allowed 1..64", pad);
	size_t nfft = 1;
	while (nfft < n * (size_t)pad)
		nfft <<= 1;
	if (nfft > SPECTRUM_MAX_FFT)
		return vbix_fail(err, VBIX_EINPUT, "spectrum: %zu samples padded %d times need an FFT of %zu points, "
				 "more than %zu", n, pad, nfft, SPECTRUM_MAX_FFT);
	double complex *a = calloc(nfft, sizeof *a);
	s->nbins = nfft / 2 + 1;
	s->f = malloc(s->nbins * sizeof *s->f);
	s->amp = malloc(s->nbins * sizeof *s->amp);
	if (!a || !s->f || !s->amp) {
		free(a);
		vbix_spectrum_free(s);
		return vbix_fail(err, VBIX_ENOMEM, "spectrum: out of memory for an FFT of %zu points", nfft);
	}
	double mean = 0, gain = 0;
	for (size_t i = 0; i < n; i++)
		mean += x[i];
	mean /= (double)n;
	for (size_t i = 0; i < n; i++) {
		double w = window_value(window, i, n);
		gain += w;
		a[i] = w * (x[i] - mean);
	}
	fft(a, nfft);
	/* single-sided, divided by the window's coherent gain: a sinusoid of
	 * amplitude A shows a peak of height A */
	for (size_t k = 0; k < s->nbins; k++) {
		s->f[k] = (double)k / ((double)nfft * dt);
		s->amp[k] = (k == 0 || k == nfft / 2 ? 1.0 : 2.0) * cabs(a[k]) / gain;
	}
	free(a);
	s->n = n;
	s->dt = dt;
	s->duration = (double)n * dt;
	s->nfft = nfft;
	s->window = window;
	s->pad = pad;
	s->df = 1.0 / ((double)nfft * dt);
	s->resolution = 1.0 / s->duration;
	s->mean = mean;
	return VBIX_OK;
}

void vbix_spectrum_free(vbix_spectrum *s)
{
	free(s->f);
	free(s->amp);
	s->f = s->amp = NULL;
	s->nbins = 0;
}

/* The vertex of the parabola through (-1, a), (0, b), (1, c): offset in bins
 * and height. */
static void parabola(double a, double b, double c, double *off, double *h)
{
	double d = a - 2 * b + c;
	*off = d < 0 ? 0.5 * (a - c) / d : 0.0;
	*h = b - 0.25 * (a - c) * *off;
}

int vbix_spectrum_peaks(const vbix_spectrum *s, double f_lo, double f_hi, vbix_peak_found *peaks, int max)
{
	int np = 0;
	for (size_t k = 1; k + 1 < s->nbins; k++) {
		if (s->f[k] < f_lo || s->f[k] > f_hi || !(s->amp[k] > s->amp[k - 1]) || s->amp[k] < s->amp[k + 1])
			continue;
		double off, h;
		parabola(s->amp[k - 1], s->amp[k], s->amp[k + 1], &off, &h);
		vbix_peak_found p = {s->f[k] + off * s->df, h};
		/* keep the max highest, highest first */
		int at = np < max ? np++ : max;
		while (at > 0 && peaks[at - 1].amp < p.amp) {
			if (at < max)
				peaks[at] = peaks[at - 1];
			at--;
		}
		if (at < max)
			peaks[at] = p;
	}
	return np;
}

int vbix_spectrum_peak(const vbix_spectrum *s, double f_lo, double f_hi, vbix_peak_found *peak)
{
	peak->f = peak->amp = NAN;
	return vbix_spectrum_peaks(s, f_lo, f_hi, peak, 1) ? VBIX_OK : VBIX_ENUMERIC;
}
