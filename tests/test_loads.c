/* Bending moment and shear (mode-acceleration method, docs/physics.md
 * "Load effects") against independent references:
 * - a constant force P crossing an intact simply supported beam at speed v:
 *   Fryba's modal series (Fryba 1972, "Vibration of solids and structures
 *   under moving loads", ch. 1), each mode a damped oscillator from rest,
 *     q_j'' + 2 zeta w_j q_j' + w_j^2 q_j = (2 P / (m L)) sin(j pi v t / L),
 *   deflection w = sum_j sin(j pi x / L) q_j, hence the moment
 *     M(x, t) = E I sum_j (j pi / L)^2 sin(j pi x / L) q_j(t),
 *   summed here over 20000 modes (tail below 4e-5 of P L / 4);
 * - its quasi-static limit P x (L - x) / L, P L / 4 at midspan, and the
 *   shear P (1 - x_f / L) | -P x_f / L on either side of the force;
 * - 10 against 50 modes; a crack's moment against the moment at that x; a
 *   vehicle that stops on the span against the influence line of its
 *   weight; the envelope of a slow force against the influence lines. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "vbix.h"

/* The default bridge with a moving constant force, no TMD, speed v (m/s). */
static vbix_params force_case(double v)
{
	vbix_params p;
	vbix_params_default(&p);
	p.vehicle_model = VBIX_VEHICLE_FORCE;
	p.tmd_count = 0;
	p.convective = 0;
	p.v0 = v;
	p.t_free = 0.0;
	return p;
}

typedef struct {
	vbix_model *m;
	vbix_case_result res;
	vbix_history h;
	vbix_envelope env;
	int ok;
	int ct, cx, cm, cv; /* history columns t, x_v, moment, shear */
} run;

/* Runs p (one case, with_tmd as vbix_simulate) with its history and envelope. */
static void run_case(const vbix_params *p, int with_tmd, run *r)
{
	memset(r, 0, sizeof *r);
	vbix_error err;
	vbix_history_opts o = {.envelope = &r->env};
	int rc = vbix_model_new(p, &r->m, &err);
	if (!rc)
		rc = vbix_simulate_opts(r->m, with_tmd, &r->res, &r->h, &o, &err);
	CHECK(rc == VBIX_OK, "run: %s", err.msg);
	r->ok = rc == VBIX_OK;
	if (!r->ok)
		return;
	r->ct = vbix_history_col(&r->h, "t");
	r->cx = vbix_history_col(&r->h, "x_v");
	r->cm = vbix_history_col(&r->h, "moment");
	r->cv = vbix_history_col(&r->h, "shear");
	CHECK(r->ct >= 0 && r->cx >= 0 && r->cm >= 0 && r->cv >= 0, "history has t, x_v, moment and shear");
}

static void run_free(run *r)
{
	vbix_history_free(&r->h);
	vbix_model_free(r->m);
}

static double at(const run *r, size_t row, int col)
{
	return r->h.data[row * r->h.ncols + col];
}

/* Fryba's series: the moment M (N m) and shear V = dM/dx (N) at x (m) at
 * time t (s, while the force is on the span) of a force P (N) at speed v
 * (m/s) on the intact beam of p. The shear series converges (as 1/j) only
 * away from the force. */
static void fryba(const vbix_params *p, double P, double v, double x, double t, double *M, double *V)
{
	const double L = p->L, m = p->rho * p->A, EI = p->E * p->I, z = p->zeta;
	*M = *V = 0.0;
	for (int j = 1; j <= 20000; j++) {
		const double k = j * M_PI / L;
		const double w = k * k * sqrt(EI / m), W = k * v, wd = w * sqrt(1.0 - z * z);
		const double F0 = 2.0 * P / (m * L);
		/* particular A sin Wt + B cos Wt, then the free part from rest */
		const double D = (w * w - W * W) * (w * w - W * W) + (2 * z * w * W) * (2 * z * w * W);
		const double A = F0 * (w * w - W * W) / D, B = -F0 * 2 * z * w * W / D;
		const double C1 = -B, C2 = (z * w * C1 - A * W) / wd;
		const double q = A * sin(W * t) + B * cos(W * t) +
				 exp(-z * w * t) * (C1 * cos(wd * t) + C2 * sin(wd * t));
		*M += EI * k * k * sin(k * x) * q;
		*V += EI * k * k * k * cos(k * x) * q;
	}
}

/* Moment at midspan and shear at 0.3 L of a force at 80 km/h against
 * Fryba's series (the shear where the force is over L / 10 away). */
static void test_fryba(void)
{
	const double v = 80 / 3.6;
	vbix_params p = force_case(v);
	p.x_obs = p.L / 2;
	run r, s;
	run_case(&p, 0, &r);
	p.x_obs = 0.3 * p.L;
	run_case(&p, 0, &s);
	if (!r.ok || !s.ok)
		return;
	const double P = vbix_model_weight(r.m), ref = P * p.L / 4;
	double worst = 0.0, worst_v = 0.0, peak_ref = 0.0, dyn_v = 0.0;
	size_t every = r.h.nrows / 150 + 1, n = 0, nv = 0;
	for (size_t i = 1; i < r.h.nrows && i < s.h.nrows; i++) {
		double t = at(&r, i, r.ct), x = at(&r, i, r.cx), M, V;
		if (x > p.L)
			break;
		if (i % every && fabs(x - p.L / 2) > v * vbix_model_dt(r.m) / 2)
			continue; /* ~150 rows, and the one at midspan */
		fryba(&p, P, v, p.L / 2, t, &M, &V);
		worst = fmax(worst, fabs(at(&r, i, r.cm) - M) / ref);
		peak_ref = fmax(peak_ref, fabs(M));
		n++;
		if (fabs(x - 0.3 * p.L) < 0.1 * p.L)
			continue;
		fryba(&p, P, v, 0.3 * p.L, t, &M, &V);
		double Vs = x >= 0.3 * p.L ? P * (p.L - x) / p.L : -P * x / p.L;
		worst_v = fmax(worst_v, fabs(at(&s, i, s.cv) - V) / P);
		dyn_v = fmax(dyn_v, fabs(V - Vs) / P);
		nv++;
	}
	printf("fryba: %zu rows, max |M - M_fryba| / (P L / 4) = %.3g, peak %.6g vs series %.6g\n", n, worst,
	       r.res.passage.v[VBIX_MOMENT], peak_ref);
	printf("fryba: %zu rows, max |V - V_fryba| / P = %.3g (dynamic part of V up to %.3g P)\n", nv, worst_v,
	       dyn_v);
	CHECK(n > 100 && nv > 80, "compared %zu and %zu rows", n, nv);
	/* the series sampled at the rows: the engine's peak may fall between them */
	CHECK_CLOSE(r.res.passage.v[VBIX_MOMENT], peak_ref, 2e-4, 0, "peak midspan moment against Fryba's series");
	CHECK(worst < 1e-3, "midspan moment history within 1e-3 P L / 4 of Fryba's series: %.3g", worst);
	CHECK(worst_v < 1e-3, "shear history at 0.3 L within 1e-3 P of Fryba's series: %.3g", worst_v);
	run_free(&r);
	run_free(&s);
}

/* A slow force: the moment and shear are the static influence lines,
 * P L / 4 at midspan with the force there, and the shear at x_obs jumps by
 * P as the force passes it; the envelope is the influence lines' extremes. */
static void test_quasi_static(void)
{
	const double v = 1.0;
	vbix_params p = force_case(v);
	p.x_obs = 0.3 * p.L;
	run r;
	run_case(&p, 0, &r);
	if (!r.ok)
		return;
	const double P = vbix_model_weight(r.m), L = p.L, xo = p.x_obs;
	/* the force's entry leaves a free vibration of relative size
	 * alpha = v / (2 f_1 L) (0.85 % here) that decays as
	 * exp(-zeta omega_1 t): below 1e-3 of P L / 4 after t = 10 s */
	const double f1 = vbix_model_mode(r.m, 0)->f_hz, alpha = v / (2 * f1 * L);
	double worst_m = 0.0, worst_v = 0.0;
	size_t cross = 0;
	for (size_t i = 0; i < r.h.nrows; i++) {
		double x = at(&r, i, r.cx);
		if (x > L)
			break;
		if (x < xo) /* a force on the section counts as right of it */
			cross = i;
		if (at(&r, i, r.ct) < 10.0)
			continue;
		double Ms = x >= xo ? P * xo * (L - x) / L : P * x * (L - xo) / L;
		double Vs = x >= xo ? P * (L - x) / L : -P * x / L;
		worst_m = fmax(worst_m, fabs(at(&r, i, r.cm) - Ms) / (P * L / 4));
		worst_v = fmax(worst_v, fabs(at(&r, i, r.cv) - Vs) / P);
	}
	printf("quasi-static: max |M - M_il| / (P L / 4) = %.3g, max |V - V_il| / P = %.3g\n", worst_m, worst_v);
	CHECK(worst_m < 1e-3, "slow force: moment at x_obs on its influence line within 1e-3 P L / 4: %.3g",
	      worst_m);
	CHECK(worst_v < 1e-3, "slow force: shear at x_obs on its influence line within 1e-3 P: %.3g", worst_v);
	/* left of the section the force gives -P x / L, right of it P (L - x) / L */
	double jump = at(&r, cross + 1, r.cv) - at(&r, cross, r.cv);
	CHECK_CLOSE(jump, P, 1e-4, 0, "the shear rises by P as the force passes x_obs (%.6g m -> %.6g m)",
		    at(&r, cross, r.cx), at(&r, cross + 1, r.cx));
	run_free(&r);

	/* the same force observed at midspan: P L / 4 as it passes */
	p.x_obs = L / 2;
	run_case(&p, 0, &r);
	if (!r.ok)
		return;
	CHECK_CLOSE(r.res.passage.v[VBIX_MOMENT], P * L / 4, 1e-3, 0, "slow force: peak midspan moment P L / 4");
	/* the steps straddle midspan: the tent-shaped influence line is off
	 * by at most v dt / L */
	CHECK_CLOSE(r.res.static_moment, P * L / 4, v * vbix_model_dt(r.m) / L, 0,
		    "static moment of the passage: P L / 4");
	CHECK_CLOSE(r.res.moment_daf, 1.0, 1e-3, 0, "slow force: moment DAF 1");
	/* envelope: max P x (L - x) / L, min 0; shear max P (1 - x / L), min -P x / L */
	const vbix_envelope *e = &r.env;
	CHECK(e->n == 41, "41 envelope points by default: %d", e->n);
	double wm = 0.0, wv = 0.0;
	for (int i = 0; i < e->n; i++) {
		double x = e->x[i];
		wm = fmax(wm, fabs(e->m_max[i] - P * x * (L - x) / L) / (P * L / 4));
		wm = fmax(wm, fabs(e->m_min[i]) / (P * L / 4));
		wv = fmax(wv, fabs(e->v_max[i] - P * (L - x) / L) / P);
		if (i > 0) /* at x = 0 the force is never to the left */
			wv = fmax(wv, fabs(e->v_min[i] + P * x / L) / P);
	}
	CHECK_CLOSE(e->x[e->n - 1], L, 0, 0, "the envelope ends at x = L");
	/* the envelope spans the whole run, entry transient included: within
	 * alpha (its relative size) */
	printf("envelope: max dM / (P L / 4) = %.3g, max dV / P = %.3g, alpha = %.3g\n", wm, wv, alpha);
	CHECK(wm < alpha, "slow force: moment envelope on the influence lines within alpha P L / 4: %.3g", wm);
	CHECK(wv < alpha, "slow force: shear envelope on the influence lines within alpha P: %.3g", wv);
	run_free(&r);
}

/* The dynamic correction converges with the modes: 10 and 50 modes give the
 * same moment and shear at x_obs (the plain modal sums would not). */
static void test_modes_converge(void)
{
	vbix_params p = force_case(100 / 3.6);
	p.x_obs = 0.4 * p.L;
	p.dt = 1e-4; /* one step for both, so only the modal truncation differs */
	run a, b;
	p.modes = 10;
	run_case(&p, 0, &a);
	p.modes = 50;
	run_case(&p, 0, &b);
	if (!a.ok || !b.ok)
		return;
	const double P = vbix_model_weight(a.m), EI = p.E * p.I;
	const int c1 = vbix_history_col(&a.h, "mode1_disp");
	double dm = 0.0, dv = 0.0, dplain = 0.0;
	for (size_t i = 0; i < a.h.nrows && i < b.h.nrows; i++) {
		dm = fmax(dm, fabs(at(&a, i, a.cm) - at(&b, i, b.cm)) / (P * p.L / 4));
		dv = fmax(dv, fabs(at(&a, i, a.cv) - at(&b, i, b.cv)) / P);
		/* the plain modal sum of 10 modes, E I sum (j pi / L)^2 Phi_j q_j */
		double plain = 0.0;
		for (int j = 0; j < 10; j++)
			plain += EI * pow((j + 1) * M_PI / p.L, 2) * at(&a, i, c1 + j);
		dplain = fmax(dplain, fabs(plain - at(&b, i, b.cm)) / (P * p.L / 4));
	}
	printf("10 vs 50 modes: max |dM| / (P L / 4) = %.3g, max |dV| / P = %.3g; plain 10-mode sum: %.3g\n", dm,
	       dv, dplain);
	CHECK(c1 >= 0 && dplain > 10 * 2e-3, "the plain 10-mode sum misses by more than 10 tolerances: %.3g",
	      dplain);
	CHECK(a.h.nrows == b.h.nrows, "same rows");
	CHECK(dm < 2e-3, "moment: 10 and 50 modes agree within 2e-3 P L / 4: %.3g", dm);
	CHECK(dv < 1e-2, "shear: 10 and 50 modes agree within 1e-2 P: %.3g", dv);
	run_free(&a);
	run_free(&b);
}

/* The moment at each crack is the moment at that x (a run observing it). */
static void test_crack_moment(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.crack[0].depth = 0.3, p.crack[0].x = 30.0;
	p.crack[1].depth = 0.2, p.crack[1].x = 12.0;
	p.x_obs = 20.0;
	run r;
	run_case(&p, 1, &r);
	if (!r.ok)
		return;
	CHECK(r.res.ncracks == 2, "two cracks: %d", r.res.ncracks);
	const double cm[2] = {r.res.crack_moment[0], r.res.crack_moment[1]};
	run_free(&r);
	for (int k = 0; k < 2; k++) {
		p.x_obs = p.crack[k].x;
		run_case(&p, 1, &r);
		if (!r.ok)
			return;
		double mx = -INFINITY;
		for (size_t i = 0; i < r.h.nrows; i++)
			mx = fmax(mx, at(&r, i, r.cm));
		/* the samples miss the kink where the axle stands on the crack; the
		 * solver evaluates it there, so the crack's moment is at or just
		 * above the sampled peak */
		CHECK(cm[k] >= mx * (1 - 1e-12) && cm[k] <= mx * (1 + 1e-3),
		      "crack %d moment %.10g = largest moment observed at x = %g m (%.10g), or its kink up to 0.1 %% "
		      "above",
		      k + 1, cm[k], p.crack[k].x, mx);
		run_free(&r);
	}
}

/* A vehicle that brakes to a stop on a cracked span, then a long damped
 * free phase: the moment and shear at x_obs end on the static influence
 * lines of its weight. */
static void test_stopped(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.crack[0].depth = 0.3, p.crack[0].x = 15.0;
	p.v0 = 10.0, p.acc = -2.0; /* stops 25 m in */
	p.t_free = 200.0;
	p.x_obs = 0.7 * p.L;
	run r;
	run_case(&p, 1, &r);
	if (!r.ok)
		return;
	const vbix_kinematics *k = vbix_model_kinematics(r.m);
	CHECK(k->stopped, "the vehicle stops on the span");
	const double P = vbix_model_weight(r.m), L = p.L, xs = k->x_end, xo = p.x_obs;
	const double Ms = xs >= xo ? P * xo * (L - xs) / L : P * xs * (L - xo) / L;
	const double Vs = xs >= xo ? P * (L - xs) / L : -P * xs / L;
	size_t last = r.h.nrows - 1;
	printf("stopped at %.4g m: M %.10g vs %.10g, V %.10g vs %.10g\n", xs, at(&r, last, r.cm), Ms,
	       at(&r, last, r.cv), Vs);
	CHECK_CLOSE(at(&r, last, r.cm), Ms, 1e-6, 0, "stopped vehicle: moment = P x_s (L - x_obs) / L");
	CHECK_CLOSE(at(&r, last, r.cv), Vs, 1e-6, 0, "stopped vehicle: shear = -P x_s / L");
	CHECK(r.res.crack_moment[0] >= P * 15.0 * (L - xs) / L * (1 - 1e-6),
	      "the crack's largest moment is at least its final static moment");
	run_free(&r);
}

int main(void)
{
	test_fryba();
	test_quasi_static();
	test_modes_converge();
	test_crack_moment();
	test_stopped();
	return check_summary(25);
}
