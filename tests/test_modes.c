/* Modal analysis against closed forms: intact frequencies and shapes, the
 * midspan-crack characteristic equation, first-order perturbation, symmetry,
 * the paper's Table 3, orthogonality, root counting with many cracks, and
 * the crack models against fracture mechanics and the midspan closed form. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "vbix.h"
#include "modes.h"

static const double L = 45, EI = 35e9 * 1.5, MASS = 2000 * 9.22;

static modes *compute(int ncr, const double *x, const double *theta, int n)
{
	modes_beam b = {.L = L, .EI = EI, .m = MASS, .ncracks = ncr};
	for (int k = 0; k < ncr; k++) {
		b.crack_x[k] = x[k];
		b.crack_theta[k] = theta[k];
	}
	modes *md = NULL;
	vbix_error err;
	vbix_error_clear(&err);
	int rc = modes_compute(&b, n, &md, &err);
	/* a failed setup is a failed test: the callers then skip their checks */
	if (!CHECK(rc == 0 && md, "modes_compute (%d cracks, %d modes): %s", ncr, n, err.msg))
		return NULL;
	return md;
}

static void test_intact(void)
{
	modes *md = compute(0, NULL, NULL, 50);
	if (!md)
		return;
	for (int j = 0; j < 50; j++) {
		double w = pow((j + 1) * M_PI / L, 2) * sqrt(EI / MASS);
		CHECK_CLOSE(modes_omega(md, j), w, 1e-11, 0, "intact omega_%d", j + 1);
		CHECK_CLOSE(modes_K(md, j), L / 2, 1e-10, 0, "intact K_%d = L/2", j + 1);
		for (double x = 0.7; x < L; x += 6.1) {
			double d[4], phi[MODES_PAD(50)], dphi[MODES_PAD(50)];
			modes_eval(md, j, x, d);
			double k = (j + 1) * M_PI / L;
			CHECK_CLOSE(d[0], sin(k * x), 0, 1e-9, "intact Phi_%d(%g)", j + 1, x);
			CHECK_CLOSE(d[1], k * cos(k * x), 0, 1e-9 * k, "intact Phi'_%d(%g)", j + 1, x);
			CHECK_CLOSE(d[2], -k * k * sin(k * x), 0, 1e-9 * k * k, "intact Phi''_%d", j + 1);
			CHECK_CLOSE(d[3], -k * k * k * cos(k * x), 0, 1e-9 * k * k * k, "intact Phi'''_%d", j + 1);
			modes_sample(md, x, phi, dphi);
			CHECK_CLOSE(phi[j], sin(k * x), 0, 1e-6, "tabulated Phi_%d(%g)", j + 1, x);
			CHECK_CLOSE(dphi[j], k * cos(k * x), 0, 1e-6 * k, "tabulated Phi'_%d(%g)", j + 1, x);
		}
	}
	modes_free(md);
}

/* Crack at midspan, mode 1: theta = 2 cos b / (b (sin b - cos b tanh b)), b = lambda L / 2. */
static void test_midspan_closed_form(void)
{
	for (double theta = 0.001; theta < 2; theta *= 3) {
		double x = L / 2;
		modes *md = compute(1, &x, &theta, 3);
		if (!md)
			continue;
		double b = modes_lambda(md, 0) * L / 2;
		double th = 2 * cos(b) / (b * (sin(b) - cos(b) * tanh(b)));
		CHECK_CLOSE(th, theta, 1e-8, 0, "midspan closed form reproduces theta = %g", theta);
		/* mode 2 has a node at midspan: unchanged */
		double w2 = pow(2 * M_PI / L, 2) * sqrt(EI / MASS);
		CHECK_CLOSE(modes_omega(md, 1), w2, 1e-10, 0, "mode 2 untouched by a midspan crack (theta %g)",
			    theta);
		modes_free(md);
	}
}

static void test_first_order(void)
{
	double theta = 1e-5, a = 0.37 * L;
	modes *md = compute(1, &a, &theta, 8);
	if (!md)
		return;
	for (int j = 0; j < 8; j++) {
		double w = pow((j + 1) * M_PI / L, 2) * sqrt(EI / MASS);
		double s = sin((j + 1) * M_PI * a / L);
		double want = 1 - theta * s * s;
		CHECK_CLOSE(modes_omega(md, j) / w, want, 0, 5 * theta * theta * (j + 1) * (j + 1) + 1e-12,
			    "first-order frequency ratio, mode %d", j + 1);
	}
	modes_free(md);
}

static void test_symmetry(void)
{
	double th[2] = {0.05, 0.12};
	double xa[2] = {7.3, 18}, xb[2] = {L - 18, L - 7.3};
	double thb[2] = {0.12, 0.05};
	modes *a = compute(2, xa, th, 30), *b = compute(2, xb, thb, 30);
	double x1 = 18, x2 = L - 18;
	modes *c = compute(1, &x1, &th[1], 30), *d = compute(1, &x2, &th[1], 30);
	if (a && b && c && d)
		for (int j = 0; j < 30; j++) {
			CHECK_CLOSE(modes_omega(a, j), modes_omega(b, j), 1e-11, 0, "mirrored crack pair, mode %d",
				    j + 1);
			CHECK_CLOSE(modes_omega(c, j), modes_omega(d, j), 1e-11, 0, "crack at a and L-a, mode %d",
				    j + 1);
		}
	modes_free(a), modes_free(b), modes_free(c), modes_free(d);
}

static void test_orthogonality_and_count(void)
{
	/* five cracks of different depths: 50 distinct increasing roots that
	 * interlace with the intact ones, and orthogonal shapes */
	double x[5] = {3.1, 11.0, 19.7, 30.2, 41.9}, th[5] = {0.02, 0.08, 0.15, 0.05, 0.11};
	modes *md = compute(5, x, th, 50);
	if (!md)
		return;
	for (int j = 0; j < 50; j++) {
		double hi = (j + 1) * M_PI / L, lo = (j + 1 - 5) * M_PI / L;
		CHECK(modes_lambda(md, j) < hi && modes_lambda(md, j) > lo, "mode %d within its bracket", j + 1);
		if (j)
			CHECK(modes_lambda(md, j) > modes_lambda(md, j - 1) * (1 + 1e-6), "mode %d above mode %d",
			      j + 1, j);
	}
	/* midpoint rule on a fine grid (exact shapes) */
	const int N = 200000;
	int pairs[][2] = {{0, 1}, {0, 2}, {1, 4}, {3, 9}, {10, 11}, {20, 27}, {48, 49}};
	for (size_t p = 0; p < sizeof pairs / sizeof pairs[0]; p++) {
		int i = pairs[p][0], j = pairs[p][1];
		double s = 0, si = 0, sj = 0;
		for (int k = 0; k < N; k++) {
			double xx = (k + 0.5) * L / N, a[4], b[4];
			modes_eval(md, i, xx, a);
			modes_eval(md, j, xx, b);
			s += a[0] * b[0], si += a[0] * a[0], sj += b[0] * b[0];
		}
		s *= L / N, si *= L / N, sj *= L / N;
		CHECK_CLOSE(s / sqrt(si * sj), 0, 0, 1e-6, "modes %d and %d orthogonal", i + 1, j + 1);
		CHECK_CLOSE(si, modes_K(md, i), 1e-6, 0, "K_%d by quadrature", i + 1);
	}
	modes_free(md);
}

/* The paper's Table 3 through the public API (crack at 0.4 L, re-tuned TMD). */
static void test_table3(void)
{
	static const double cdr[7] = {0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35};
	static const double paper[2][7] = {{0.9632, 0.9579, 0.9527, 0.9471, 0.9406, 0.9327, 0.9226},
					   {0.9517, 0.9365, 0.9221, 0.9071, 0.8902, 0.8703, 0.8462}};
	static const double spans[2] = {45, 15};
	for (int s = 0; s < 2; s++)
		for (int i = 0; i < 7; i++) {
			vbix_params p;
			vbix_error err;
			vbix_error_clear(&err);
			vbix_params_default(&p);
			p.L = spans[s];
			p.crack[0].x = 0.4 * spans[s];
			p.crack[0].depth = cdr[i];
			p.tmd_tune_to = VBIX_TUNE_TO_DAMAGED;
			vbix_model *m;
			if (!CHECK(vbix_model_new(&p, &m, &err) == 0, "model L %g CDR %g: %s", spans[s], cdr[i],
				   err.msg))
				continue;
			double nu = vbix_tmd_nu(VBIX_TUNE_GHOSH_BASU, 0.03, 0.03);
			CHECK_CLOSE(nu * vbix_model_mode(m, 0)->ratio, paper[s][i], 0, 1e-4,
				    "Table 3 L = %g m CDR %.2f", spans[s], cdr[i]);
			CHECK_CLOSE(vbix_model_tmd(m, 0)->nu, paper[s][i], 0, 1e-4,
				    "re-tuned TMD nu_m, L = %g CDR %.2f", spans[s], cdr[i]);
			vbix_model_free(m);
		}
}

/* Tada's geometry factor of an edge crack of depth ratio s in pure bending
 * (Tada, Paris & Irwin, The Stress Analysis of Cracks Handbook; 0.2 % for
 * s <= 0.6). */
static double tada_F(double s)
{
	return 1.12 - 1.40 * s + 7.33 * s * s - 13.1 * pow(s, 3) + 14.0 * pow(s, 4);
}

/* theta of an edge crack from fracture mechanics, the definition behind the
 * Ostachowicz-Krawczuk polynomial: 6 pi (h/L) integral_0^delta s F(s)^2 ds,
 * by composite Simpson (the integrand is a polynomial of degree 9). */
static double theta_fracture(double delta, double h, double l)
{
	const int n = 400;
	double dx = delta / n, sum = 0;
	for (int i = 0; i <= n; i++) {
		double s = i * dx, f = s * tada_F(s) * tada_F(s);
		sum += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * f;
	}
	return 6 * M_PI * h / l * sum * dx / 3;
}

static void test_crack_models(void)
{
	double h = 0.6986, l = 45;
	/* every model: theta is zero without a crack, grows with depth, and
	 * scales as h / L (theta = E I / (K_t L) with K_t ~ E I / h) */
	for (int model = 0; vbix_crack_model_names[model]; model++) {
		const char *name = vbix_crack_model_names[model];
		CHECK(vbix_crack_theta(model, 0, h, l) == 0, "model %s: theta(0) = 0", name);
		double prev = 0;
		for (double d = 0.05; d < 0.95; d += 0.05) {
			double t = vbix_crack_theta(model, d, h, l);
			CHECK(t > prev, "model %s: theta increases at %g", name, d);
			prev = t;
		}
		double t = vbix_crack_theta(model, 0.3, h, l);
		CHECK_CLOSE(vbix_crack_theta(model, 0.3, 2 * h, l), 2 * t, 1e-12, 0, "model %s: theta ~ h", name);
		CHECK_CLOSE(vbix_crack_theta(model, 0.3, h, 3 * l), t / 3, 1e-12, 0, "model %s: theta ~ 1/L", name);
	}
	/* Ostachowicz-Krawczuk is the fracture-mechanics integral with Tada's F
	 * expanded (its coefficients rounded to ~1e-5) */
	for (double d = 0.1; d < 0.65; d += 0.1)
		CHECK_CLOSE(vbix_crack_theta(VBIX_CRACK_OSTACHOWICZ_KRAWCZUK, d, h, l), theta_fracture(d, h, l),
			    2e-5, 0, "ostachowicz_krawczuk at %.1f against 6 pi (h/L) int s F(s)^2 ds", d);
	/* narkis_delta2 is the fracture-mechanics (delta^2) form of the same
	 * P(delta) as narkis_seed (pinned by the paper's Table 3, test_table3) */
	for (double d = 0.1; d < 0.95; d += 0.2)
		CHECK_CLOSE(vbix_crack_theta(VBIX_CRACK_NARKIS_DELTA2, d, h, l),
			    d * vbix_crack_theta(VBIX_CRACK_NARKIS_SEED, d, h, l), 1e-12, 0,
			    "narkis_delta2 = delta narkis_seed at %.1f", d);
}

/* The crack model through the public API: a crack at midspan gives the
 * first frequency whose closed form theta = 2 cos b / (b (sin b - cos b tanh b)),
 * b = lambda L / 2, lambda^4 = m omega^2 / (E I), is the model's theta. */
static void test_crack_model_frequency(void)
{
	static const int models[] = {VBIX_CRACK_NARKIS_SEED, VBIX_CRACK_NARKIS_DELTA2,
				     VBIX_CRACK_OSTACHOWICZ_KRAWCZUK};
	for (size_t k = 0; k < sizeof models / sizeof models[0]; k++)
		for (double d = 0.1; d < 0.65; d += 0.25) {
			vbix_params p;
			vbix_error err;
			vbix_error_clear(&err);
			vbix_params_default(&p);
			p.crack_model = models[k];
			p.crack[0].depth = d;
			p.crack[0].x = p.L / 2;
			vbix_model *m = NULL;
			const char *name = vbix_crack_model_names[models[k]];
			if (!CHECK(vbix_model_new(&p, &m, &err) == 0, "model %s depth %.2f: %s", name, d, err.msg))
				continue;
			double w = vbix_model_mode(m, 0)->omega;
			double b = pow(p.rho * p.A * w * w / (p.E * p.I), 0.25) * p.L / 2;
			double th = 2 * cos(b) / (b * (sin(b) - cos(b) * tanh(b)));
			CHECK_CLOSE(th, vbix_crack_theta(models[k], d, p.h, p.L), 1e-7, 0,
				    "%s depth %.2f at midspan: the first frequency's theta", name, d);
			CHECK(vbix_model_mode(m, 0)->ratio < 1 - 1e-4, "%s depth %.2f lowers f1", name, d);
			vbix_model_free(m);
		}
}

int main(void)
{
	test_intact();
	test_midspan_closed_form();
	test_first_order();
	test_symmetry();
	test_orthogonality_and_count();
	test_table3();
	test_crack_models();
	test_crack_model_frequency();
	/* the checks a complete run makes (a failed setup is a failed check of
	 * its own): fewer means some were skipped without a word */
	return check_summary(2873);
}
