/* Spectra: known sinusoids give their amplitude and frequency back (peak
 * interpolation between bins), the resolution and padding are as stated,
 * two tones 3/T apart are resolved, and bad input is refused. */
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "vbix.h"

static void test_sinusoid(int window, double tol_f, double tol_a)
{
	const double dt = 0.01, f0 = 3.37, a0 = 0.7;
	const size_t n = 1000;
	double *x = malloc(n * sizeof *x);
	for (size_t i = 0; i < n; i++)
		x[i] = 5.0 + a0 * sin(2 * M_PI * f0 * (double)i * dt + 0.3);
	vbix_spectrum s;
	vbix_spectrum_opts o = {window, 8};
	vbix_error err;
	CHECK(vbix_spectrum_compute(x, n, dt, &o, &s, &err) == VBIX_OK, "spectrum: %s", err.msg);
	CHECK(s.nfft == 8192, "nfft %zu = the power of two >= 8 n", s.nfft);
	CHECK_CLOSE(s.df, 1.0 / (8192 * dt), 1e-12, 0, "bin spacing");
	CHECK_CLOSE(s.resolution, 0.1, 1e-12, 0, "resolution 1 / T");
	CHECK_CLOSE(s.mean, 5.0, 0, 5e-3, "the mean is removed and reported");
	vbix_peak_found p;
	CHECK(vbix_spectrum_peak(&s, 1, 10, &p) == VBIX_OK, "a peak");
	CHECK_CLOSE(p.f, f0, 0, tol_f, "%s: peak frequency", vbix_window_names[window]);
	CHECK_CLOSE(p.amp, a0, tol_a, 0, "%s: peak amplitude", vbix_window_names[window]);
	vbix_spectrum_free(&s);
	free(x);
}

static void test_two_tones(void)
{
	/* 2.0 and 2.375 Hz over T = 8 s: 3 / T apart, resolved by a Hann window
	 * (its main lobe is 4 / T wide) */
	const double dt = 0.02;
	const size_t n = 400;
	double x[400];
	for (size_t i = 0; i < n; i++)
		x[i] = sin(2 * M_PI * 2.0 * (double)i * dt) + 0.5 * sin(2 * M_PI * 2.375 * (double)i * dt);
	vbix_spectrum s;
	vbix_error err;
	CHECK(vbix_spectrum_compute(x, n, dt, NULL, &s, &err) == VBIX_OK, "spectrum: %s", err.msg);
	vbix_peak_found p[4];
	int np = vbix_spectrum_peaks(&s, 1.5, 2.8, p, 4);
	CHECK(np >= 2, "two peaks (%d)", np);
	CHECK_CLOSE(p[0].f, 2.0, 0, 0.02, "the larger tone first");
	CHECK_CLOSE(p[1].f, 2.375, 0, 0.02, "the smaller second");
	CHECK(p[0].amp > p[1].amp, "ordered by height");
	vbix_spectrum_free(&s);
}

static void test_bad_input(void)
{
	double x[8] = {0};
	vbix_spectrum s;
	vbix_error err;
	vbix_spectrum_opts bad_pad = {VBIX_WINDOW_HANN, 0}, bad_win = {7, 8};
	CHECK(vbix_spectrum_compute(x, 3, 0.1, NULL, &s, &err) == VBIX_EINPUT, "3 samples refused");
	CHECK(vbix_spectrum_compute(x, 8, 0, NULL, &s, &err) == VBIX_EINPUT, "dt 0 refused");
	CHECK(vbix_spectrum_compute(x, 8, 0.1, &bad_pad, &s, &err) == VBIX_EINPUT, "pad 0 refused: %s", err.msg);
	CHECK(vbix_spectrum_compute(x, 8, 0.1, &bad_win, &s, &err) == VBIX_EINPUT, "window 7 refused: %s",
	      err.msg);
}

int main(void)
{
	test_sinusoid(VBIX_WINDOW_HANN, 2e-4, 2e-3);
	test_sinusoid(VBIX_WINDOW_HAMMING, 2e-4, 3e-3);
	test_sinusoid(VBIX_WINDOW_RECT, 1e-3, 1e-2);
	test_two_tones();
	test_bad_input();
	return check_summary(25);
}
