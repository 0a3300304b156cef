/* The road as the product builds it (road.* parameters -> vbix_model_new ->
 * vbix_model_road and the road summary), against independent references:
 * the PSD measured here by Welch's method (Hann segments, 50 % overlap, an
 * FFT written here, not road.c's) averaged over seeds, per octave, against
 * Gd(n) = Gd(n0) (n/n0)^-2 integrated by hand; the RMS of classes A-E
 * against the figures of MODEL.md §9 (4, 8, 16, 32, 64 mm over 0.01-4
 * cycles/m); road.file errors with their line numbers; registry ranges;
 * roughness 0 against the smooth road, bit for bit. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "vbix.h"

static int has(const vbix_error *err, const char *s)
{
	return strstr(err->msg, s) != NULL;
}

/* The default case with overrides "k=v" ..., NULL-terminated. */
static int model_with(vbix_model **m, vbix_error *err, ...)
{
	vbix_params p;
	vbix_params_default(&p);
	p.modes = 2;
	va_list ap;
	va_start(ap, err);
	for (const char *kv; (kv = va_arg(ap, const char *));) {
		char key[64];
		const char *eq = strchr(kv, '=');
		snprintf(key, sizeof key, "%.*s", (int)(eq - kv), kv);
		int rc = vbix_param_set(&p, key, eq + 1, err);
		if (rc) {
			va_end(ap);
			*m = NULL;
			return rc;
		}
	}
	va_end(ap);
	return vbix_model_new(&p, m, err);
}

/* In-place iterative radix-2 DFT, X_k = sum_j x_j exp(-2 pi i j k / n). */
static void fft_iter(double *re, double *im, size_t n)
{
	for (size_t i = 1, j = 0; i < n; i++) {
		size_t bit = n >> 1;
		for (; j & bit; bit >>= 1)
			j ^= bit;
		j ^= bit;
		if (i < j) {
			double t = re[i];
			re[i] = re[j];
			re[j] = t;
			t = im[i];
			im[i] = im[j];
			im[j] = t;
		}
	}
	for (size_t len = 2; len <= n; len <<= 1) {
		double a = -2.0 * M_PI / (double)len;
		for (size_t i = 0; i < n; i += len)
			for (size_t k = 0; k < len / 2; k++) {
				double c = cos(a * (double)k), s = sin(a * (double)k);
				size_t u = i + k, v = i + k + len / 2;
				double vr = re[v] * c - im[v] * s, vi = re[v] * s + im[v] * c;
				re[v] = re[u] - vr;
				im[v] = im[u] - vi;
				re[u] += vr;
				im[u] += vi;
			}
	}
}

/* Octaves [0.01 2^k, 0.01 2^(k+1)) for k = 0..7, and [2.56, 4): the band. */
#define NOCT 9
static double oct_lo(int b)
{
	return 0.01 * pow(2.0, b);
}
static double oct_hi(int b)
{
	return b == NOCT - 1 ? 4.0 : 0.01 * pow(2.0, b + 1);
}

/* Welch PSD of class C roads (road.patch = 0, band 0.01-4 cycles/m) over
 * 6144 m sampled at 1/16 m: segments of 2048 m, Hann window, 50 % overlap,
 * one-sided G(n) = 2 ds |X|^2 / sum w^2, summed per octave, averaged over
 * SEEDS seeds; against the octave integral of Gd(n0) (n/n0)^-2. */
static void test_psd(void)
{
	enum { SEEDS = 12, SEG = 32768, NSEG = 5 };
	const double ds = 1.0 / 16, seg_len = SEG * ds, len = (NSEG + 1) * seg_len / 2, gd = 256e-6;
	const size_t n = (size_t)(len / ds);
	double *z = malloc(sizeof *z * n), *re = malloc(sizeof *re * SEG), *im = malloc(sizeof *im * SEG);
	double band[NOCT] = {0}, wss = 0;
	if (!CHECK(z && re && im, "PSD: memory"))
		return;
	for (size_t j = 0; j < SEG; j++) {
		double w = 0.5 - 0.5 * cos(2 * M_PI * (double)j / SEG);
		wss += w * w;
	}
	for (int s = 1; s <= SEEDS; s++) {
		char seed[32], runup[32];
		snprintf(seed, sizeof seed, "road.seed=%d", 1000 + s);
		snprintf(runup, sizeof runup, "road.runup=%.0f", len);
		vbix_model *m;
		vbix_error err;
		if (!CHECK(model_with(&m, &err, "road.class=C", "road.patch=0", seed, runup, NULL) == VBIX_OK,
			   "PSD: model built (%s)", err.msg))
			break;
		double lo, hi;
		vbix_model_road_range(m, &lo, &hi);
		int rc = vbix_model_road(m, lo, ds, n, NULL, z, &err);
		vbix_model_free(m);
		if (!CHECK(rc == VBIX_OK, "PSD: sampled (%s)", err.msg))
			break;
		for (int g = 0; g < NSEG; g++) {
			for (size_t j = 0; j < SEG; j++) {
				double w = 0.5 - 0.5 * cos(2 * M_PI * (double)j / SEG);
				re[j] = w * z[(size_t)g * SEG / 2 + j];
				im[j] = 0;
			}
			fft_iter(re, im, SEG);
			for (size_t k = 1; k < SEG / 2; k++) {
				double f = (double)k / seg_len, G = 2 * ds * (re[k] * re[k] + im[k] * im[k]) / wss;
				for (int b = 0; b < NOCT; b++)
					if (f >= oct_lo(b) && f < oct_hi(b))
						band[b] += G / seg_len / (SEEDS * NSEG);
			}
		}
	}
	printf("PSD of class C through vbix_model_road, Welch (%d x %.0f m Hann segments, 50 %% overlap), %d "
	       "seeds:\n",
	       NSEG, seg_len, SEEDS);
	for (int b = 0; b < NOCT; b++) {
		double a = oct_lo(b), c = oct_hi(b), want = gd * 0.01 * (1 / a - 1 / c); /* n0^2 = 0.01 */
		printf("  [%5.2f, %5.2f) cycles/m: measured / Gd integral = %.4f\n", a, c, band[b] / want);
		CHECK_CLOSE(band[b], want, 0.10, 0, "PSD octave [%g, %g) cycles/m", a, c);
	}
	free(z);
	free(re);
	free(im);
}

/* The road summary of classes A-E: sigma against MODEL.md §9, and the RMS of
 * the realisations (default patch 0.24 m, over the road built: 100 m run-up
 * + the 45 m span + margins, lengthened to 1 km by road.runup) averaged in
 * the mean square over seeds. */
static void test_rms(void)
{
	enum { SEEDS = 24 };
	const double want_mm[5] = {4.0, 8.0, 16.0, 32.0, 64.0};
	const char *cls[5] = {"road.class=A", "road.class=B", "road.class=C", "road.class=D", "road.class=E"};
	printf("RMS of classes A-E (road summary, %d seeds over 1 km each; MODEL.md §9 sigma):\n", SEEDS);
	for (int c = 0; c < 5; c++) {
		double ms = 0, sigma = NAN;
		char letter[4] = "?";
		for (int s = 1; s <= SEEDS; s++) {
			char seed[32];
			snprintf(seed, sizeof seed, "road.seed=%d", 50 * c + s);
			vbix_model *m;
			vbix_error err;
			if (!CHECK(model_with(&m, &err, cls[c], seed, "road.runup=1000", NULL) == VBIX_OK,
				   "RMS: model built (%s)", err.msg))
				return;
			vbix_summary sum;
			vbix_summarise(m, NULL, &sum);
			ms += sum.road.rms * sum.road.rms / SEEDS;
			sigma = sum.road.sigma;
			snprintf(letter, sizeof letter, "%s", sum.road.cls);
			vbix_model_free(m);
		}
		printf("  class %s: RMS %.3f mm, sigma %.3f mm (MODEL.md %.1f mm)\n", letter, 1e3 * sqrt(ms),
		       1e3 * sigma, want_mm[c]);
		CHECK(!strcmp(letter, cls[c] + strlen("road.class=")), "class letter %s", letter);
		CHECK_CLOSE(1e3 * sigma, want_mm[c], 0.005, 0, "sigma of class %s", letter);
		CHECK_CLOSE(1e3 * sqrt(ms), want_mm[c], 0.05, 0, "RMS of class %s", letter);
	}
}

/* Writes text to a temporary file; its name into path. */
static void write_file(char *path, size_t size, const char *text)
{
	snprintf(path, size, "/tmp/vbix_road_XXXXXX");
	int fd = mkstemp(path);
	FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
	if (f) {
		fputs(text, f);
		fclose(f);
	}
}

/* road.file: bad files name the file and the line. */
static void test_file_errors(void)
{
	static const struct {
		const char *text, *want;
	} bad[] = {
		{"x (m),elevation (m)\n-200,0\n0,0.01\nabc,0\n", "line 4: expected two numbers"},
		{"# comment\n-200 0\n-100\n", "line 3: expected two numbers, x (m) and elevation (m), separated by "
					      "spaces or a comma (only one found)"},
		{"-200 0\n0 1\n0 2\n100 0\n", "line 3: x = 0 m does not increase"},
		{"-200 0\n-100 nan\n100 0\n", "line 2: x and elevation must be finite"},
		{"-200 0\n-100 1e999\n100 0\n", "line 2: x and elevation must be finite"},
		{"# only\n-200 0\n", "1 point of x (m), elevation (m); needs at least 2"},
		{"header one\nheader two\n", "line 2: expected two numbers"},
		{"-200 0 x\n100 0\n", "line 1: a column after the second is not a number"},
		{"-50 0\n100 0\n", "covers x in [-50, 100] m; the vehicle drives over"},
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		char path[64], set[128];
		write_file(path, sizeof path, bad[i].text);
		snprintf(set, sizeof set, "road.file=%s", path);
		vbix_model *m;
		vbix_error err;
		int rc = model_with(&m, &err, set, NULL);
		CHECK(rc == VBIX_EINPUT && has(&err, bad[i].want) && has(&err, path),
		      "bad file %zu: '%s' (want '%s')", i, rc ? err.msg : "accepted", bad[i].want);
		vbix_model_free(m);
		unlink(path);
	}
	vbix_model *m;
	vbix_error err;
	int rc = model_with(&m, &err, "road.file=/nonexistent/road.csv", NULL);
	CHECK(rc == VBIX_EINPUT && has(&err, "road.file /nonexistent/road.csv: cannot open"), "missing file: %s",
	      err.msg);
	/* a good file: header, comments, commas or spaces, extra columns; linear between points */
	char path[64], set[128];
	write_file(path, sizeof path,
		   "# a measured road\nx (m), elevation (m), note\n-120 0 # start\n0,0.01,7\n\n65 0.01\n");
	snprintf(set, sizeof set, "road.file=%s", path);
	rc = model_with(&m, &err, set, "road.patch=0", NULL);
	if (CHECK(rc == VBIX_OK, "good file accepted (%s)", err.msg)) {
		double x[3], e[3];
		vbix_model_road(m, -60, 60, 3, x, e, &err);
		CHECK_CLOSE(e[0], 0.005, 1e-12, 1e-15, "file: halfway up the ramp");
		CHECK_CLOSE(e[1], 0.01, 1e-12, 1e-15, "file: at a point");
		CHECK_CLOSE(e[2], 0.01, 1e-12, 1e-15, "file: flat part");
		vbix_summary sum;
		vbix_summarise(m, NULL, &sum);
		CHECK(sum.road.rough && sum.road.from_file && !strcmp(sum.road.cls, "-") && isnan(sum.road.sigma),
		      "file summary: rough %d from_file %d class %s", sum.road.rough, sum.road.from_file,
		      sum.road.cls);
		CHECK_CLOSE(sum.road.runup, 100.0, 0, 0, "a file gets the 100 m run-up");
		rc = vbix_model_road(m, -130, 1, 5, NULL, e, &err);
		CHECK(rc == VBIX_EINPUT && has(&err, "covers [-120, 65] m"), "sampling outside: %s", err.msg);
		vbix_model_free(m);
	}
	unlink(path);
}

/* Registry: ranges, cross-checks, the string type, auto values. */
static void test_registry(void)
{
	vbix_params p;
	vbix_params_default(&p);
	vbix_error err;
	CHECK(vbix_param_set(&p, "road.n_min", "0", &err) == VBIX_EINPUT &&
		      has(&err, "road.n_min = 0 cycles/m: allowed [0.0001, 10) cycles/m"),
	      "n_min = 0: %s", err.msg);
	CHECK(vbix_param_set(&p, "road.n_max", "11", &err) == VBIX_EINPUT && has(&err, "(0.0001, 10] cycles/m"),
	      "n_max = 11: %s", err.msg);
	CHECK(vbix_param_set(&p, "road.gd", "2", &err) == VBIX_EINPUT &&
		      has(&err, "road.gd = 2 m^3: allowed [0, 1]"),
	      "gd = 2: %s", err.msg);
	CHECK(vbix_param_set(&p, "road.patch", "3", &err) == VBIX_EINPUT && has(&err, "[0, 2] m"), "patch = 3: %s",
	      err.msg);
	CHECK(vbix_param_set(&p, "road.seed", "-1", &err) == VBIX_EINPUT && has(&err, "0..2147483647"),
	      "seed = -1: %s", err.msg);
	CHECK(vbix_param_set(&p, "road.class", "I", &err) == VBIX_EINPUT && has(&err, "none|A|B|C|D|E|F|G|H"),
	      "class I: %s", err.msg);
	vbix_params q = p;
	vbix_param_set(&q, "road.n_min", "5", &err);
	CHECK(vbix_params_validate(&q, &err) == VBIX_EINPUT &&
		      has(&err, "road.n_min = 5 cycles/m, road.n_max = 4 cycles/m: the band needs n_min < n_max"),
	      "n_min > n_max: %s", err.msg);
	q = p;
	vbix_param_set(&q, "road.class", "B", &err);
	vbix_param_set(&q, "road.file", "a.csv", &err);
	CHECK(vbix_params_validate(&q, &err) == VBIX_EINPUT && has(&err, "road.file = 'a.csv' with road.class = B"),
	      "file and class: %s", err.msg);
	/* the string type */
	char buf[VBIX_PARAM_STRING_MAX], longname[400];
	CHECK(vbix_param_set(&p, "road.file", "my road.csv", &err) == VBIX_OK, "road.file set");
	vbix_param_format(&p, "road.file", buf, sizeof buf);
	CHECK(!strcmp(buf, "my road.csv") && !strcmp(p.road_file, "my road.csv"), "road.file reads back '%s'", buf);
	double v;
	CHECK(vbix_param_get(&p, "road.file", &v, &err) == VBIX_EINPUT && isnan(v) && has(&err, "is text"),
	      "road.file has no number: %s", err.msg);
	CHECK(vbix_param_set_number(&p, "road.file", 1, &err) == VBIX_EINPUT, "road.file refuses a number");
	memset(longname, 'a', sizeof longname - 1);
	longname[sizeof longname - 1] = '\0';
	CHECK(vbix_param_set(&p, "road.file", longname, &err) == VBIX_EINPUT &&
		      has(&err, "allowed fewer than 256") && !strcmp(p.road_file, "my road.csv"),
	      "a long road.file is refused and the old value kept: %s", err.msg);
	vbix_param_set(&p, "road.file", "", &err);
	/* auto values resolved: the default is smooth with no run-up; a class gives its Gd and 100 m */
	vbix_model *m;
	CHECK(model_with(&m, &err, NULL) == VBIX_OK, "default model");
	const vbix_params *r = vbix_model_params(m);
	CHECK(r->road_gd == 0 && r->road_runup == 0, "default: smooth, no run-up (gd %g, runup %g)", r->road_gd,
	      r->road_runup);
	vbix_model_free(m);
	CHECK(model_with(&m, &err, "road.class=D", NULL) == VBIX_OK, "class D model");
	r = vbix_model_params(m);
	CHECK_CLOSE(r->road_gd, 1024e-6, 1e-12, 0, "class D Gd(n0)");
	CHECK_CLOSE(r->road_runup, 100, 0, 0, "class D run-up");
	vbix_model_free(m);
	CHECK(model_with(&m, &err, "road.class=D", "road.gd=0", NULL) == VBIX_OK, "gd = 0 overrides the class");
	CHECK(vbix_model_params(m)->road_gd == 0, "road.gd = 0 wins over road.class = D");
	vbix_model_free(m);
}

/* Whether the doubles a[0..n) and b[0..n) are the same bits. */
static int same_bits(const double *a, const double *b, size_t n)
{
	return memcmp(a, b, n * sizeof *a) == 0;
}

static int same_case(const vbix_case_result *a, const vbix_case_result *b)
{
	return same_bits(a->passage.v, b->passage.v, VBIX_NPEAK) && same_bits(a->free.v, b->free.v, VBIX_NPEAK) &&
	       same_bits(a->overall.v, b->overall.v, VBIX_NPEAK) && same_bits(a->peak_time, b->peak_time, VBIX_NPEAK) &&
	       same_bits(&a->min_contact_force, &b->min_contact_force, 1) &&
	       same_bits(a->max_stroke, b->max_stroke, VBIX_MAX_TMDS) &&
	       same_bits(a->axle_min_force, b->axle_min_force, VBIX_MAX_AXLES) &&
	       same_bits(a->crack_moment, b->crack_moment, VBIX_MAX_CRACKS) &&
	       same_bits(&a->static_moment, &b->static_moment, 1) && same_bits(&a->moment_daf, &b->moment_daf, 1) &&
	       a->liftoff_axle == b->liftoff_axle;
}

/* Roughness 0 is the smooth road, bit for bit: road.gd = 0 over a class,
 * with every other road.* parameter changed, gives the smooth case's peaks,
 * control % and every history row (with and without the TMD) to the last
 * bit, both built by model_with (two modes); a class C road does not (the
 * comparison can fail). */
static void test_zero_roughness(void)
{
	vbix_run_result res[3];
	vbix_history hn[3] = {{0}}, ht[3] = {{0}};
	vbix_model *m[3];
	vbix_error err;
	int ok = CHECK(model_with(&m[0], &err, NULL) == VBIX_OK, "smooth: %s", err.msg);
	ok &= CHECK(model_with(&m[1], &err, "road.class=C", "road.gd=0", "road.seed=7", "road.patch=0.5",
			       "road.n_max=2", NULL) == VBIX_OK,
		    "roughness 0: %s", err.msg);
	ok &= CHECK(model_with(&m[2], &err, "road.class=C", "road.seed=7", NULL) == VBIX_OK, "class C: %s", err.msg);
	for (int c = 0; c < 3; c++) {
		ok &= m[c] && CHECK(vbix_run(m[c], &res[c], &hn[c], &ht[c], &err) == VBIX_OK, "run %d: %s", c, err.msg);
		vbix_model_free(m[c]);
	}
	if (ok) {
		int same = same_case(&res[0].no_tmd, &res[1].no_tmd) && same_case(&res[0].tmd, &res[1].tmd) &&
			   same_bits(res[0].control_overall.v, res[1].control_overall.v, VBIX_NPEAK) &&
			   same_bits(res[0].control_free.v, res[1].control_free.v, VBIX_NPEAK);
		CHECK(same, "road.gd = 0: the smooth road's peaks and control %%, bit for bit");
		for (int k = 0; k < 2; k++) {
			const vbix_history *a = k ? &ht[0] : &hn[0], *b = k ? &ht[1] : &hn[1];
			CHECK(a->nrows > 100 && a->nrows == b->nrows && a->ncols == b->ncols &&
				      same_bits(a->data, b->data, a->nrows * (size_t)a->ncols),
			      "road.gd = 0: the %s history, %zu rows, bit for bit", k ? "TMD" : "no-TMD", a->nrows);
		}
		CHECK(!same_case(&res[0].tmd, &res[2].tmd), "class C differs from the smooth road (the check can fail)");
	}
	for (int c = 0; c < 3; c++)
		vbix_history_free(&hn[c]), vbix_history_free(&ht[c]);
}

int main(void)
{
	test_zero_roughness();
	test_registry();
	test_file_errors();
	test_rms();
	test_psd();
	return check_summary(60);
}
