/* The time integration against independent references: a damped SDOF under
 * a moving force (closed form) and the order of convergence in dt, Fryba's
 * moving-force series, the static limit after braking to a stop, the paper's
 * orientation numbers, a vanishing TMD, the contact force against the tyre
 * law, convergence of the default step, and a non-finite state refused. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "model_internal.h" /* white-box: test_non_finite_is_an_error breaks a built model */
#include "vbix.h"

static vbix_params pakrashi(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.convective = 0; /* the paper's preset */
	return p;
}

/* A model of p, or NULL after a failed CHECK naming what and the engine's
 * message: a test whose setup fails is a failed test, not a skipped one. */
static vbix_model *build(const vbix_params *p, const char *what)
{
	vbix_model *m = NULL;
	vbix_error err;
	vbix_error_clear(&err);
	int rc = vbix_model_new(p, &m, &err);
	if (!CHECK(rc == 0 && m, "%s: vbix_model_new failed: %s", what, err.msg))
		return NULL;
	return m;
}

/* One case of m into r (and h when not NULL); 0 on success, otherwise a
 * failed CHECK and h released. */
static int simulate(const vbix_model *m, int with_tmd, vbix_case_result *r, vbix_history *h, const char *what)
{
	vbix_error err;
	vbix_error_clear(&err);
	if (h)
		memset(h, 0, sizeof *h);
	int rc = vbix_simulate(m, with_tmd, r, h, &err);
	if (!CHECK(rc == 0, "%s: vbix_simulate failed: %s", what, err.msg)) {
		if (h)
			vbix_history_free(h);
		return 1;
	}
	return 0;
}

/* Both cases of m into r; 0 on success, otherwise a failed CHECK. */
static int run(const vbix_model *m, vbix_run_result *r, const char *what)
{
	vbix_error err;
	vbix_error_clear(&err);
	int rc = vbix_run(m, r, NULL, NULL, &err);
	return !CHECK(rc == 0, "%s: vbix_run failed: %s", what, err.msg);
}

/* q'' + 2 z w q' + w^2 q = f0 sin(W t) from rest. */
static double sdof_harmonic(double f0, double w, double z, double W, double t)
{
	double D = pow(w * w - W * W, 2) + pow(2 * z * w * W, 2);
	double A = f0 * (w * w - W * W) / D, B = -f0 * 2 * z * w * W / D;
	double wd = w * sqrt(1 - z * z);
	double C1 = -B, C2 = (z * w * C1 - A * W) / wd;
	return A * sin(W * t) + B * cos(W * t) + exp(-z * w * t) * (C1 * cos(wd * t) + C2 * sin(wd * t));
}

/* Max error of the midspan deflection over the passage, one mode, force model. */
static double sdof_error(int integrator, double dt, double *dt_used)
{
	*dt_used = NAN;
	vbix_params p = pakrashi();
	p.integrator = integrator;
	p.vehicle_model = VBIX_VEHICLE_FORCE;
	p.modes = 1;
	p.zeta = 0.05;
	p.tmd_count = 0;
	p.dt = dt;
	vbix_model *m = build(&p, "SDOF");
	vbix_case_result r;
	vbix_history h;
	if (!m)
		return NAN;
	if (simulate(m, 0, &r, &h, "SDOF")) {
		vbix_model_free(m);
		return NAN;
	}
	*dt_used = vbix_model_dt(m);
	const vbix_mode_info *mi = vbix_model_mode(m, 0);
	double f0 = vbix_model_weight(m) / mi->modal_mass, W = M_PI * p.v0 / p.L;
	int ct = vbix_history_col(&h, "t"), cw = vbix_history_col(&h, "bridge_disp");
	double t_exit = vbix_model_kinematics(m)->t_exit, emax = 0;
	for (size_t i = 0; i < h.nrows; i++) {
		const double *row = h.data + i * h.ncols;
		if (row[ct] > t_exit)
			break;
		double e = fabs(row[cw] - sdof_harmonic(f0, mi->omega, p.zeta, W, row[ct]));
		emax = fmax(emax, e);
	}
	vbix_history_free(&h);
	vbix_model_free(m);
	return emax;
}

/* Both integrators against the closed form: second order in dt, Newmark
 * from its period error, the exact propagator only from the load taken
 * linear over a step, so far smaller at the same step. */
static void test_sdof_convergence(void)
{
	double dts[4] = {0.02, 0.01, 0.005, 0.0025}, err[2][4], used[4];
	static const char *const name[2] = {"exact", "Newmark"};
	for (int g = 0; g < 2; g++) {
		const int integrator = g ? VBIX_INTEGRATOR_NEWMARK : VBIX_INTEGRATOR_EXACT;
		for (int i = 0; i < 4; i++)
			err[g][i] = sdof_error(integrator, dts[i], &used[i]);
		printf("SDOF %s: errors %.3g %.3g %.3g %.3g m\n", name[g], err[g][0], err[g][1], err[g][2], err[g][3]);
		for (int i = 1; i < 4; i++) {
			double order = log(err[g][i - 1] / err[g][i]) / log(used[i - 1] / used[i]);
			CHECK_CLOSE(order, 2.0, 0, 0.15, "%s order in dt between %g and %g s (errors %.3g, %.3g m)",
				    name[g], used[i - 1], used[i], err[g][i - 1], err[g][i]);
		}
		CHECK(err[g][3] < 1e-4 * 0.0142, "SDOF %s error at dt %g s: %.3g m", name[g], used[3], err[g][3]);
	}
	CHECK(err[0][0] < 0.1 * err[1][0], "exact step 10x closer than Newmark's at dt %g s: %.3g vs %.3g m",
	      used[0], err[0][0], err[1][0]);
}

static void test_fryba(void)
{
	static const double alphas[] = {0.05, 0.2, 0.5, 0.8, 1.2};
	for (size_t a = 0; a < sizeof alphas / sizeof alphas[0]; a++) {
		vbix_params p = pakrashi();
		p.vehicle_model = VBIX_VEHICLE_FORCE;
		p.zeta = 0;
		p.tmd_count = 0;
		p.modes = 10;
		double w1 = pow(M_PI / p.L, 2) * sqrt(p.E * p.I / (p.rho * p.A));
		double alpha = alphas[a];
		p.v0 = alpha * p.L * w1 / M_PI;
		vbix_model *m = build(&p, "Fryba");
		vbix_case_result r;
		vbix_history h;
		if (!m)
			continue;
		if (simulate(m, 0, &r, &h, "Fryba")) {
			vbix_model_free(m);
			continue;
		}
		double P = vbix_model_weight(m), W = M_PI * p.v0 / p.L, t_exit = vbix_model_kinematics(m)->t_exit;
		int ct = vbix_history_col(&h, "t"), cw = vbix_history_col(&h, "bridge_disp");
		double emax = 0, peak = 0;
		for (size_t i = 0; i < h.nrows; i++) {
			const double *row = h.data + i * h.ncols;
			double t = row[ct];
			if (t > t_exit)
				break;
			double w = 0;
			for (int j = 1; j <= 10; j++) {
				double wj = j * j * w1;
				w += 2 * P * pow(p.L, 3) / (pow(M_PI, 4) * p.E * p.I) /
				     (j * j * (j * j - alpha * alpha)) * sin(j * M_PI / 2) *
				     (sin(j * W * t) - alpha / j * sin(wj * t));
			}
			emax = fmax(emax, fabs(row[cw] - w));
			peak = fmax(peak, fabs(w));
		}
		CHECK_CLOSE(emax / peak, 0, 0, 1e-3, "Fryba series, speed parameter %.2f (v = %.1f m/s)", alpha,
			    p.v0);
		CHECK_CLOSE(r.passage.v[VBIX_BRIDGE_DISP], peak, 1e-3, 0, "Fryba peak, speed parameter %.2f",
			    alpha);
		vbix_history_free(&h);
		vbix_model_free(m);
	}
}

static void test_paper_orientation(void)
{
	vbix_params p = pakrashi();
	vbix_model *m = build(&p, "paper orientation");
	vbix_run_result r;
	if (!m)
		return;
	if (run(m, &r, "paper orientation")) {
		vbix_model_free(m);
		return;
	}
	CHECK_CLOSE(vbix_model_static_deflection(m), 14.19e-3, 0, 0.006e-3, "static midspan deflection");
	CHECK_CLOSE(r.no_tmd.passage.v[VBIX_BRIDGE_DISP], 14.06e-3, 1.5e-3, 0, "peak midspan deflection, passage");
	CHECK_CLOSE(r.no_tmd.overall.v[VBIX_BODY_ACC], 0.420, 1.5e-3, 0, "peak body acceleration");
	CHECK_CLOSE(r.no_tmd.overall.v[VBIX_WHEEL_ACC], 0.237, 1.5e-3, 0, "peak wheel acceleration");
	CHECK_CLOSE(vbix_model_mode(m, 0)->f_hz, 1.3089, 0, 5e-5, "intact f1");
	CHECK(r.has_tmd && r.control_overall.v[VBIX_BODY_ACC] > 0, "the TMD reduces the body acceleration");
	vbix_model_free(m);
}

static void test_tiny_tmd(void)
{
	vbix_params p = pakrashi();
	p.tmd_mu = 1e-9;
	p.crack[0].depth = 0.2;
	vbix_model *m = build(&p, "tiny TMD");
	vbix_run_result r;
	if (!m)
		return;
	if (run(m, &r, "tiny TMD")) {
		vbix_model_free(m);
		return;
	}
	CHECK(r.has_tmd, "a tiny TMD is still a TMD");
	for (int i = 0; i < VBIX_NPEAK; i++)
		CHECK_CLOSE(r.tmd.overall.v[i], r.no_tmd.overall.v[i], 1e-6, 0, "tiny TMD leaves %s unchanged",
			    vbix_peak_names[i]);
	vbix_model_free(m);
}

/* Brake to a stop at 25 m; after a long free phase the beam rests in its
 * static shape under the vehicle weight at 25 m. */
static void test_braking_stop(void)
{
	vbix_params p = pakrashi();
	double x_stop = 25;
	p.acc = -p.v0 * p.v0 / (2 * x_stop);
	p.t_free = 40;
	p.tmd_count = 0;
	vbix_model *m = build(&p, "braking stop");
	vbix_case_result r;
	vbix_history h;
	if (!m)
		return;
	if (simulate(m, 0, &r, &h, "braking stop")) {
		vbix_model_free(m);
		return;
	}
	const vbix_kinematics *k = vbix_model_kinematics(m);
	CHECK(k->stopped && isnan(k->t_exit), "the vehicle stops on the span");
	CHECK_CLOSE(k->x_end, x_stop, 1e-12, 0, "stop position");
	CHECK_CLOSE(k->t_stop, p.v0 / -p.acc, 1e-12, 0, "stop time");
	double P = vbix_model_weight(m), EI = p.E * p.I, Lb = p.L, b = Lb - x_stop, x = Lb / 2;
	double w_mid = P * b * x * (Lb * Lb - b * b - x * x) / (6 * EI * Lb);
	double w_load = P * x_stop * x_stop * b * b / (3 * EI * Lb);
	const double *last = h.data + (h.nrows - 1) * h.ncols;
	CHECK_CLOSE(last[vbix_history_col(&h, "bridge_disp")], w_mid, 2e-3, 0,
		    "static midspan deflection after stop");
	CHECK_CLOSE(last[vbix_history_col(&h, "body_disp")], w_load, 2e-3, 0, "body settles on the deflected beam");
	CHECK_CLOSE(last[vbix_history_col(&h, "x_v")], x_stop, 1e-12, 0, "the vehicle stays where it stopped");
	CHECK_CLOSE(last[vbix_history_col(&h, "contact_force")], P, 1e-4, 0, "contact force back to the weight");
	vbix_history_free(&h);
	vbix_model_free(m);
}

/* The contact force against the tyre law of docs/physics.md §4.5, rebuilt
 * from the history's own columns: F_c = P + k_w (y_w - w_c) + c_w (y_w' -
 * dw_c/dt). The engine computes a single axle's force from the vehicle's
 * inertia instead (P - m_b y_b'' - m_w y_w''), so a tyre that is wrong in
 * the equations of motion shows up here. The beam under the wheel is
 * w_c = sum_j Phi_j(x_v) q_j with q_j = mode<j>_disp / Phi_j(x_obs)
 * (x_obs = 0.09 L keeps |Phi_j(x_obs)| > 0.27 for the first ten modes), and
 * its rate comes from central differences in time: of w_c itself (the total
 * derivative along the moving contact, convective term on) or of the q_j
 * at the frozen contact point (the paper's partial derivative, off).
 * Returns max |F_c - tyre law| / max |F_c - P| over the passage and the
 * dynamic part max |F_c - P| / P in *dyn; NaN if the setup failed. */
static double tyre_law_error(int convective, double *dyn)
{
	*dyn = NAN;
	vbix_params p = pakrashi();
	p.crack[0].depth = 0.3;
	p.convective = convective;
	p.acc = 1.5;
	p.x_obs = 0.09 * p.L;
	vbix_model *m = build(&p, "tyre law");
	vbix_case_result r;
	vbix_history h;
	if (!m)
		return NAN;
	if (simulate(m, 1, &r, &h, "tyre law")) {
		vbix_model_free(m);
		return NAN;
	}
	const int n = vbix_model_nmodes(m);
	double phi_obs[VBIX_MAX_MODES];
	int cq[VBIX_MAX_MODES];
	for (int j = 0; j < n; j++) {
		double d[4];
		char name[24];
		vbix_model_shape(m, j, p.x_obs, d);
		phi_obs[j] = d[0];
		snprintf(name, sizeof name, "mode%d_disp", j + 1);
		cq[j] = vbix_history_col(&h, name);
	}
	int ct = vbix_history_col(&h, "t"), cx = vbix_history_col(&h, "x_v"),
	    cy = vbix_history_col(&h, "wheel_disp"), cv = vbix_history_col(&h, "wheel_vel"),
	    cf = vbix_history_col(&h, "contact_force");
	const double P = (p.mb + p.mw) * 9.81;
	double emax = 0, fmax_dyn = 0;
	for (size_t i = 2; i + 2 < h.nrows; i++) {
		const double *prev = h.data + (i - 1) * h.ncols, *row = prev + h.ncols, *next = row + h.ncols;
		/* three rows with the wheel on the span, not across the crack (the
		 * slope jump there makes w_c(t) kink) */
		if (!(prev[cx] > 0 && next[cx] < p.L) || (prev[cx] <= p.crack[0].x && next[cx] >= p.crack[0].x))
			continue;
		double phi_now[VBIX_MAX_MODES], wc_at[3] = {0, 0, 0}, wc_partial = 0;
		const double *rows[3] = {prev, row, next};
		for (int j = 0; j < n; j++) {
			double d[4];
			vbix_model_shape(m, j, row[cx], d);
			phi_now[j] = d[0];
		}
		for (int k = 0; k < 3; k++)
			for (int j = 0; j < n; j++) {
				double d[4];
				vbix_model_shape(m, j, rows[k][cx], d);
				wc_at[k] += d[0] * rows[k][cq[j]] / phi_obs[j];
			}
		double two_dt = next[ct] - prev[ct];
		for (int j = 0; j < n; j++)
			wc_partial += phi_now[j] * (next[cq[j]] - prev[cq[j]]) / phi_obs[j] / two_dt;
		double wc_rate = convective ? (wc_at[2] - wc_at[0]) / two_dt : wc_partial;
		double tyre = P + p.kw * (row[cy] - wc_at[1]) + p.cw * (row[cv] - wc_rate);
		emax = fmax(emax, fabs(row[cf] - tyre));
		fmax_dyn = fmax(fmax_dyn, fabs(row[cf] - P));
	}
	vbix_history_free(&h);
	vbix_model_free(m);
	*dyn = fmax_dyn / P;
	return emax / fmax_dyn;
}

static void test_contact_force_tyre_law(void)
{
	for (int convective = 0; convective <= 1; convective++) {
		double dyn, e = tyre_law_error(convective, &dyn);
		/* the dynamic part must be large enough for the check to mean something */
		CHECK(dyn > 0.01, "contact force varies by more than 1 %% of P (%.3g, convective %d)", dyn,
		      convective);
		CHECK_CLOSE(e, 0, 0, 1e-4, "contact force = tyre law, in units of its dynamic part (convective %d)",
			    convective);
	}
}

/* Peaks at the automatic step agree with half that step to 0.1 %. */
static void test_default_dt_converged(void)
{
	struct {
		double depth, acc, v0;
		int convective, modes;
	} cases[] = {{0, 0, 80 / 3.6, 0, 10}, {0.3, 2, 60 / 3.6, 1, 10}, {0.2, -1, 100 / 3.6, 1, 20}};
	for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
		vbix_params p = pakrashi();
		p.crack[0].depth = cases[c].depth;
		p.acc = cases[c].acc;
		p.v0 = cases[c].v0;
		p.convective = cases[c].convective;
		p.modes = cases[c].modes;
		vbix_model *m = build(&p, "default dt"), *m2;
		if (!m)
			continue;
		p.dt = vbix_model_dt(m) / 2;
		m2 = build(&p, "half the default dt");
		vbix_run_result a, b;
		if (m2 && !run(m, &a, "default dt") && !run(m2, &b, "half the default dt"))
			for (int i = 0; i < VBIX_NPEAK; i++) {
				CHECK_CLOSE(a.no_tmd.overall.v[i], b.no_tmd.overall.v[i], 1e-3, 0,
					    "case %zu: %s converged at the default dt (no TMD)", c,
					    vbix_peak_names[i]);
				CHECK_CLOSE(a.tmd.overall.v[i], b.tmd.overall.v[i], 1e-3, 0,
					    "case %zu: %s converged at the default dt (TMD)", c,
					    vbix_peak_names[i]);
			}
		vbix_model_free(m);
		vbix_model_free(m2);
	}
}

/* Fault injection: a built model whose moving force is made infinite (no
 * parameter allows that) gives an infinite beam acceleration at once; the
 * run must fail as a numerical error, never return a "successful" result
 * with infinite peaks. One mode, the load on the span from the start, so
 * the first recorded state is +inf and not inf - inf. */
static void test_non_finite_is_an_error(void)
{
	vbix_params p = pakrashi();
	p.vehicle_model = VBIX_VEHICLE_FORCE;
	p.tmd_count = 0;
	p.modes = 1;
	p.x0 = 10;
	vbix_model *m = build(&p, "non-finite");
	if (!m)
		return;
	m->veh.axle[0].static_load = INFINITY;
	vbix_case_result r;
	vbix_error err;
	vbix_error_clear(&err);
	int rc = vbix_simulate(m, 0, &r, NULL, &err);
	CHECK(rc == VBIX_ENUMERIC, "an infinite state is a numerical error (rc %d: %s)", rc, err.msg);
	CHECK(err.msg[0] != '\0', "with a message");
	vbix_model_free(m);
}

/* Newmark at a fine step (12 microseconds, its period error 1e-5 on mode
 * 10) against the exact default: every peak of the paper's case, cracked
 * and accelerating, within 0.1 %; and of the free phase of a vehicle that
 * brakes to a stop on the span (the free vibration with it standing there,
 * which the exact stepping once took as if it had left the span: wheel
 * acceleration 180 times too high). */
static void newmark_against_exact(double acc, int free_no_tmd, const char *what)
{
	vbix_params p = pakrashi();
	p.crack[0].depth = 0.3;
	p.acc = acc;
	vbix_model *m = build(&p, what), *mn;
	p.integrator = VBIX_INTEGRATOR_NEWMARK;
	p.dt = 1.2e-5;
	mn = build(&p, what);
	vbix_run_result a, b;
	if (m && mn && !run(m, &a, what) && !run(mn, &b, what))
		for (int i = 0; i < VBIX_NPEAK; i++) {
			const vbix_peaks *an = free_no_tmd ? &a.no_tmd.free : &a.no_tmd.passage;
			const vbix_peaks *bn = free_no_tmd ? &b.no_tmd.free : &b.no_tmd.passage;
			CHECK_CLOSE(an->v[i], bn->v[i], 1e-3, 0, "%s: %s of the %s: exact default step = fine Newmark (no TMD)",
				    what, vbix_peak_names[i], free_no_tmd ? "free phase" : "passage");
			CHECK_CLOSE(a.tmd.free.v[i], b.tmd.free.v[i], 1e-3, 0,
				    "%s: %s of the free phase: exact default step = fine Newmark (TMD)", what,
				    vbix_peak_names[i]);
		}
	vbix_model_free(m);
	vbix_model_free(mn);
}

static void test_newmark_against_exact(void)
{
	newmark_against_exact(1.0, 0, "accelerating");
	const double v0 = pakrashi().v0;
	newmark_against_exact(-v0 * v0 / (2 * 30.0), 1, "stopping at 30 m");
}

int main(void)
{
	test_sdof_convergence();
	test_fryba();
	test_paper_orientation();
	test_tiny_tmd();
	test_braking_stop();
	test_contact_force_tyre_law();
	test_default_dt_converged();
	test_newmark_against_exact();
	test_non_finite_is_an_error();
	/* the checks a complete run makes (a failed setup is a failed check of
	 * its own): fewer means some were skipped without a word */
	return check_summary(217);
}
