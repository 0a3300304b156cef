/* Frequency response: the static limit against the Euler-Bernoulli
 * influence coefficient (intact, closed form) and against the intact one
 * plus the crack spring's virtual work (cracked), peaks at the natural
 * frequencies, a single mode with a TMD against the two-DOF closed form,
 * and Den Hartog's equal peaks on an undamped beam. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "vbix.h"

#include <complex.h>
#undef I /* vbix_params has a field I */

/* Deflection at x of a simply supported beam under a unit load at a. */
static double influence(double L, double EI, double x, double a)
{
	if (x > a)
		return influence(L, EI, a, x);
	double b = L - a;
	return b * x * (L * L - b * b - x * x) / (6 * EI * L);
}

/* Bending moment at c of a simply supported beam under a unit load at a. */
static double moment(double L, double c, double a)
{
	return c <= a ? c * (L - a) / L : a * (L - c) / L;
}

static vbix_model *build(vbix_params *p)
{
	vbix_model *m;
	vbix_error err;
	if (!CHECK(vbix_model_new(p, &m, &err) == VBIX_OK, "model: %s", err.msg))
		return NULL;
	return m;
}

static double mag(const vbix_model *m, int tmd, double xo, double xl, double f)
{
	vbix_receptance h;
	vbix_error err;
	if (!CHECK(vbix_frf_at(m, tmd, xo, xl, f, &h, &err) == VBIX_OK, "frf: %s", err.msg))
		return NAN;
	return hypot(h.re, h.im);
}

static void test_static(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.modes = 50;
	p.tmd_count = 0;
	const double EI = p.E * p.I, xo = 0.3 * p.L, xl = 0.65 * p.L;
	vbix_model *m = build(&p);
	if (!m)
		return;
	double want = influence(p.L, EI, xo, xl);
	CHECK_CLOSE(mag(m, 0, xo, xl, 0), want, 1e-5, 0, "intact static limit = EB influence coefficient");
	vbix_receptance h;
	vbix_error err;
	vbix_frf_at(m, 0, xl, xo, 0, &h, &err);
	CHECK_CLOSE(h.re, want, 1e-5, 0, "reciprocity (Maxwell)");
	vbix_model_free(m);
	/* cracked: the rotational spring K_t = E I / (theta L) at the crack adds
	 * M(c) m(c) / K_t (virtual work) */
	p.crack[0].depth = 0.3;
	m = build(&p);
	if (!m)
		return;
	double c = p.crack[0].x, theta = vbix_crack_theta(p.crack_model, 0.3, p.h, p.L);
	double cracked = want + moment(p.L, c, xl) * moment(p.L, c, xo) * theta * p.L / EI;
	printf("static receptance: intact %.6e m/N, cracked %.6e m/N (closed form %.6e)\n", want,
	       mag(m, 0, xo, xl, 0), cracked);
	CHECK_CLOSE(mag(m, 0, xo, xl, 0), cracked, 2e-4, 0, "cracked static limit = intact + crack spring");
	vbix_model_free(m);
}

static void test_resonances(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.zeta = 0.002;
	p.tmd_count = 0;
	p.crack[0].depth = 0.2;
	vbix_model *m = build(&p);
	if (!m)
		return;
	const double xo = 0.3 * p.L, xl = 0.3 * p.L;
	double f[4001];
	double fmax = 1.1 * vbix_model_mode(m, 2)->f_hz;
	for (int i = 0; i < 4001; i++)
		f[i] = fmax * i / 4000.0;
	vbix_peak_found pk[8];
	vbix_error err;
	int np = vbix_frf_peaks(m, 0, xo, xl, f, 4001, pk, 8, &err);
	CHECK(np == 3, "three peaks below 1.1 f3 (%d)", np);
	for (int j = 0; j < 3 && j < np; j++) {
		const vbix_mode_info *mo = vbix_model_mode(m, j);
		double s[4];
		vbix_model_shape(m, j, xo, s);
		CHECK_CLOSE(pk[j].f, mo->f_hz, 2e-4, 0, "peak %d at the natural frequency", j + 1);
		/* one mode at resonance: Phi^2 / (2 zeta M omega^2), the others a small background */
		double height = s[0] * s[0] / (2 * p.zeta * mo->modal_mass * mo->omega * mo->omega);
		CHECK_CLOSE(pk[j].amp, height, 0.02, 0, "peak %d height", j + 1);
	}
	vbix_model_free(m);
}

/* One mode (modal mass M, frequency w1, undamped) with a TMD at midspan:
 * the two-DOF receptance of the primary, written out. */
static void test_two_dof(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.modes = 1;
	p.zeta = 0;
	vbix_model *m = build(&p);
	if (!m)
		return;
	const vbix_mode_info *mo = vbix_model_mode(m, 0);
	const vbix_tmd_info *t = vbix_model_tmd(m, 0);
	double M = mo->modal_mass, K = M * mo->omega * mo->omega, x = p.L / 2;
	for (double r = 0.5; r < 1.6; r += 0.1) {
		double w = r * mo->omega;
		double complex kz = t->k + _Complex_I * w * t->c;
		double complex h = (kz - w * w * t->mass) / ((K - w * w * M) * (kz - w * w * t->mass) - w * w * t->mass * kz);
		CHECK_CLOSE(mag(m, 1, x, x, w / (2 * M_PI)), cabs(h), 1e-9, 0, "2-DOF receptance at %.1f f1", r);
	}
	vbix_model_free(m);
	/* the TMD off midspan, at 0.3 L, the load at 0.6 L and the response at
	 * 0.45 L: each point enters through sin(pi x / L) (the mode is 1 at
	 * midspan), the TMD's coupling through its own point squared */
	vbix_error err;
	if (!CHECK(vbix_param_set(&p, "tmd.x", "13.5", &err) == VBIX_OK, "tmd.x: %s", err.msg) || !(m = build(&p)))
		return;
	mo = vbix_model_mode(m, 0);
	t = vbix_model_tmd(m, 0);
	M = mo->modal_mass, K = M * mo->omega * mo->omega;
	const double xt = 0.3 * p.L, xl = 0.6 * p.L, xo = 0.45 * p.L;
	CHECK_CLOSE(t->x, xt, 1e-12, 0, "the TMD at 0.3 L");
	const double pt = sin(M_PI * xt / p.L), pl = sin(M_PI * xl / p.L), po = sin(M_PI * xo / p.L);
	for (double r = 0.5; r < 1.6; r += 0.1) {
		double w = r * mo->omega;
		double complex kz = t->k + _Complex_I * w * t->c;
		double complex h = po * pl / ((K - w * w * M) - pt * pt * w * w * t->mass * kz / (kz - w * w * t->mass));
		CHECK_CLOSE(mag(m, 1, xo, xl, w / (2 * M_PI)), cabs(h), 1e-9, 0,
			    "2-DOF receptance, TMD at 0.3 L, load 0.6 L, response 0.45 L, at %.1f f1", r);
	}
	vbix_model_free(m);
}

static void test_den_hartog(void)
{
	vbix_params p;
	vbix_params_default(&p);
	vbix_error err;
	if (!CHECK(vbix_param_set(&p, "bridge.zeta", "0", &err) == VBIX_OK &&
			   vbix_param_set(&p, "tmd.rule", "den_hartog", &err) == VBIX_OK &&
			   vbix_param_set(&p, "tmd.damping", "den_hartog", &err) == VBIX_OK,
		   "params: %s", err.msg))
		return;
	vbix_model *m = build(&p);
	if (!m)
		return;
	double f1 = vbix_model_mode(m, 0)->f_hz, f[2001];
	for (int i = 0; i < 2001; i++)
		f[i] = f1 * (0.7 + 0.6 * i / 2000.0);
	vbix_peak_found pk[4];
	int np = vbix_frf_peaks(m, 1, p.L / 2, p.L / 2, f, 2001, pk, 4, &err);
	if (CHECK(np == 2, "two peaks around f1 (%d)", np)) {
		double ratio = pk[1].amp / pk[0].amp;
		printf("den hartog: peaks %.5f Hz %.5e m/N and %.5f Hz %.5e m/N, ratio %.5f\n", pk[0].f, pk[0].amp,
		       pk[1].f, pk[1].amp, ratio);
		CHECK_CLOSE(ratio, 1.0, 0.01, 0, "equal peaks within 1 %%");
		CHECK(pk[0].f < f1 && pk[1].f > f1, "one below f1, one above");
	}
	vbix_model_free(m);
}

static void test_bad_input(void)
{
	vbix_params p;
	vbix_params_default(&p);
	vbix_model *m = build(&p);
	if (!m)
		return;
	vbix_receptance h;
	vbix_error err;
	CHECK(vbix_frf_at(m, 1, 50, 10, 1, &h, &err) == VBIX_EINPUT, "x_obs off the span: %s", err.msg);
	CHECK(vbix_frf_at(m, 1, 10, -1, 1, &h, &err) == VBIX_EINPUT, "x_load off the span: %s", err.msg);
	CHECK(vbix_frf_at(m, 1, 10, 10, -1, &h, &err) == VBIX_EINPUT, "f < 0: %s", err.msg);
	CHECK(vbix_frf_at(m, 1, 10, 10, NAN, &h, &err) == VBIX_EINPUT, "f NaN: %s", err.msg);
	double f[3] = {1, 0.5, 2};
	vbix_peak_found pk[2];
	CHECK(vbix_frf_peaks(m, 1, 10, 10, f, 3, pk, 2, &err) < 0, "descending grid: %s", err.msg);
	vbix_model_free(m);
}

int main(void)
{
	test_static();
	test_resonances();
	test_two_dof();
	test_den_hartog();
	test_bad_input();
	return check_summary(75);
}
