/* Drive-by monitoring: the Yang, Lin & Yau (2004) benchmark peaks, the
 * contact-point response recovered from the vehicle's signals against the
 * beam's deflection under the wheel (computed here from the solver's modal
 * history), the damage indicator on a smooth road, and bad input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "vbix.h"

static void set(vbix_params *p, const char *key, const char *value)
{
	vbix_error err;
	if (vbix_param_set(p, key, value, &err))
		CHECK(0, "%s", err.msg);
}

/* Yang, Lin & Yau (2004): L 25 m, E 27.5 GPa, I 0.12 m^4, m 4800 kg/m,
 * undamped; 1200 kg on 500 kN/m at 10 m/s. Our quarter car needs a wheel:
 * 10 kg on a 1e9 N/m tyre, which moves the body frequency by 0.05 %. */
static void yang_params(vbix_params *p)
{
	vbix_params_default(p);
	const char *kv[][2] = {{"bridge.L", "25"},       {"bridge.E", "27.5e9"}, {"bridge.I", "0.12"},
			       {"bridge.rho", "4800"},   {"bridge.A", "1"},      {"bridge.zeta", "0"},
			       {"vehicle.mb", "1200"},   {"vehicle.kb", "500e3"}, {"vehicle.cb", "0"},
			       {"vehicle.mw", "10"},     {"vehicle.kw", "1e9"},  {"vehicle.cw", "0"},
			       {"vehicle.v0", "10"},     {"tmd.count", "0"},     {"sim.convective", "on"}};
	for (size_t i = 0; i < sizeof kv / sizeof kv[0]; i++)
		set(p, kv[i][0], kv[i][1]);
}

/* Is there a peak of s within tol Hz of f? Prints the nearest. */
static int peak_near(const vbix_spectrum *s, double f, double tol, const char *what)
{
	vbix_peak_found pk[16];
	int np = vbix_spectrum_peaks(s, 0.05, 8, pk, 16);
	double best = INFINITY, fb = NAN;
	for (int i = 0; i < np; i++)
		if (fabs(pk[i].f - f) < best)
			best = fabs(pk[i].f - f), fb = pk[i].f;
	printf("yang %s: expected %.3f Hz, nearest peak %.3f Hz\n", what, f, fb);
	return best <= tol;
}

static void test_yang(void)
{
	vbix_params p;
	yang_params(&p);
	vbix_model *m;
	vbix_error err;
	if (!CHECK(vbix_model_new(&p, &m, &err) == VBIX_OK, "yang model: %s", err.msg))
		return;
	CHECK_CLOSE(vbix_model_mode(m, 0)->f_hz, 2.084, 0, 1e-3, "f_b");
	vbix_driveby_opts o;
	vbix_driveby_opts_default(&o);
	o.spectrum.window = VBIX_WINDOW_RECT;
	vbix_driveby d;
	if (!CHECK(vbix_driveby_run(m, &o, &d, &err) == VBIX_OK, "yang: %s", err.msg)) {
		vbix_model_free(m);
		return;
	}
	const vbix_spectrum *s = &d.spec[VBIX_DB_BODY_ACC];
	double res = s->resolution;
	CHECK_CLOSE(res, 0.4, 1e-3, 0, "resolution 1 / T, T = L / v = 2.5 s");
	CHECK_CLOSE(d.f_vehicle, 3.249, 0, 3e-3, "expected vehicle frequency");
	CHECK_CLOSE(d.f_drive, 0.40, 1e-6, 0, "driving frequency v / L");
	CHECK_CLOSE(d.f_minus, 1.884, 0, 1e-3, "f_b - v / 2L");
	CHECK_CLOSE(d.f_plus, 2.284, 0, 1e-3, "f_b + v / 2L");
	/* the benchmark's peaks, each within the resolution of a peak of the
	 * body acceleration; the driving and vehicle frequencies within half */
	CHECK(peak_near(s, 0.40, res / 2, "driving"), "a peak near 0.40 Hz");
	CHECK(peak_near(s, 1.88, res, "f_b - v/2L"), "a peak near 1.88 Hz");
	CHECK(peak_near(s, 2.28, res, "f_b + v/2L"), "a peak near 2.28 Hz");
	CHECK(peak_near(s, 3.25, res / 2, "vehicle"), "a peak near 3.25 Hz");
	/* the contact point's spectrum has no vehicle peak: the bridge's is the highest */
	CHECK_CLOSE(d.id.f, 2.084, 0, res / 2, "identified bridge frequency from contact_acc");
	vbix_peak_found top;
	vbix_spectrum_peak(&d.spec[VBIX_DB_CONTACT_ACC], 2.9, 3.6, &top);
	CHECK(!(top.amp > 0.2 * d.id.amp), "no vehicle peak in the contact-point response (%g vs %g)", top.amp,
	      d.id.amp);
	vbix_driveby_free(&d);
	vbix_model_free(m);
}

/* The contact-point response u_c recovered from the body and wheel
 * signals against w(x_v, t), summed here from the modal columns of the
 * solver's own history, on a smooth road with tyre damping. */
static void test_contact_point(double cw)
{
	vbix_params p;
	vbix_params_default(&p);
	p.convective = 1;
	p.cw = cw;
	p.t_free = 0;
	p.x_obs = 0.3 * p.L; /* no mode of the intact beam kept has a node there... */
	vbix_model *m;
	vbix_error err;
	if (!CHECK(vbix_model_new(&p, &m, &err) == VBIX_OK, "model: %s", err.msg))
		return;
	vbix_driveby d;
	if (!CHECK(vbix_driveby_run(m, NULL, &d, &err) == VBIX_OK, "driveby: %s", err.msg)) {
		vbix_model_free(m);
		return;
	}
	vbix_history h = {0};
	vbix_case_result res;
	CHECK(vbix_simulate(m, 0, &res, &h, &err) == VBIX_OK, "simulate: %s", err.msg);
	int cx = vbix_history_col(&h, "x_v"), ct = vbix_history_col(&h, "t"), cm = vbix_history_col(&h, "mode1_disp");
	int n = vbix_model_nmodes(m);
	double worst = 0, peak = 0;
	size_t k = 0, compared = 0;
	for (size_t i = 0; i < h.nrows && k < d.n; i++) {
		const double *row = h.data + i * (size_t)h.ncols;
		if (fabs(row[ct] - d.t[k]) > 1e-9)
			continue;
		double w = 0, s[4];
		for (int j = 0; j < n; j++) {
			double so[4];
			vbix_model_shape(m, j, p.x_obs, so);
			vbix_model_shape(m, j, row[cx], s);
			if (fabs(so[0]) > 1e-3) /* ...but a cracked one may: skip it (its q_j is then unknown) */
				w += s[0] * row[cm + j] / so[0];
		}
		worst = fmax(worst, fabs(d.sig[VBIX_DB_CONTACT_DISP][k] - w));
		peak = fmax(peak, fabs(w));
		k++;
		compared++;
	}
	CHECK(compared == d.n && d.n > 100, "compared %zu of %zu samples", compared, d.n);
	printf("contact point, c_w = %g N s/m: max |u_c - w_c| = %.3g m of a peak %.4g m\n", cw, worst, peak);
	CHECK(worst < 1e-3 * peak, "u_c = w_c within 0.1 %% of the peak (c_w = %g): %g m of %g m", cw, worst, peak);
	CHECK(d.contact_error < 1e-3 * d.contact_peak, "the engine's own recovery error is small too");
	vbix_history_free(&h);
	vbix_driveby_free(&d);
	vbix_model_free(m);
}

/* On a smooth road the crack lowers the identified frequency, by the order
 * of the modal shift. */
static void test_damage_smooth(void)
{
	vbix_params p;
	vbix_params_default(&p);
	set(&p, "vehicle.v0", "5");
	set(&p, "crack.depth", "0.35");
	vbix_model *m;
	vbix_error err;
	if (!CHECK(vbix_model_new(&p, &m, &err) == VBIX_OK, "model: %s", err.msg))
		return;
	vbix_driveby_damage dd;
	if (CHECK(vbix_driveby_damage_run(m, NULL, 1, 5, 2, &dd, &err) == VBIX_OK, "damage: %s", err.msg)) {
		CHECK(dd.nseeds == 1, "a smooth road is one road (%d seeds run)", dd.nseeds);
		double truth = dd.f_cracked - dd.f_intact;
		printf("damage, smooth road, v 5 m/s: identified shift %.4f Hz, modal shift %.4f Hz\n", dd.shift[0],
		       truth);
		CHECK(dd.shift[0] < 0 && dd.detectable, "the crack lowers the identified frequency");
		/* the peak of a 9 s record carries the vehicle's and the driving
		 * frequency's tails: the indicator sees about half the shift */
		CHECK(dd.shift[0] < 0.3 * truth && dd.shift[0] > 1.5 * truth, "of the order of the modal shift");
		vbix_driveby_damage_free(&dd);
	}
	vbix_model_free(m);
}

static void test_bad_input(void)
{
	vbix_params p;
	vbix_params_default(&p);
	set(&p, "vehicle.model", "truck5");
	vbix_model *m;
	vbix_error err;
	vbix_driveby d;
	if (CHECK(vbix_model_new(&p, &m, &err) == VBIX_OK, "truck5: %s", err.msg)) {
		CHECK(vbix_driveby_run(m, NULL, &d, &err) == VBIX_EINPUT, "truck5 refused");
		vbix_model_free(m);
	}
	vbix_params_default(&p);
	CHECK(vbix_model_new(&p, &m, &err) == VBIX_OK, "default model");
	vbix_driveby_opts o;
	vbix_driveby_opts_default(&o);
	o.f_lo = 3, o.f_hi = 1;
	CHECK(vbix_driveby_run(m, &o, &d, &err) == VBIX_EINPUT, "band 3..1 Hz refused: %s", err.msg);
	vbix_driveby_opts_default(&o);
	o.spectrum.pad = 0;
	CHECK(vbix_driveby_run(m, &o, &d, &err) == VBIX_EINPUT, "pad 0 refused: %s", err.msg);
	vbix_driveby_damage dd;
	CHECK(vbix_driveby_damage_run(m, NULL, 1, 0, 1, &dd, &err) == VBIX_EINPUT, "0 seeds refused: %s", err.msg);
	vbix_model_free(m);
}

int main(void)
{
	test_yang();
	test_contact_point(6e4);
	test_contact_point(0);
	test_damage_smooth();
	test_bad_input();
	return check_summary(25);
}
