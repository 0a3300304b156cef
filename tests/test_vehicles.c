/* Multi-axle vehicles and the road under the tyres (docs/physics.md §8.2,
 * §10.1), each against a reference of its own: the five-axle truck's static
 * axle loads from a hand-written force and moment balance; a half car
 * collapsed to one point against the quarter car; a symmetric truck on a
 * road that repeats every wheelbase against half of it as a quarter car;
 * a quarter car on a sinusoidal road against its frequency response; two
 * moving forces against Fryba's series; a truck stopped on the span
 * against the beam's influence line. */
#include <complex.h>
#undef I /* vbix_params has a field I */
#define IM _Complex_I
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "model_internal.h"
#include "road.h"
#include "vbix.h"

#define G 9.81

static double at(const vbix_history *h, size_t row, const char *col)
{
	int c = vbix_history_col(h, col);
	return c < 0 ? NAN : h->data[row * h->ncols + c];
}

static vbix_model *model(const vbix_params *p)
{
	vbix_model *m = NULL;
	vbix_error err;
	CHECK(vbix_model_new(p, &m, &err) == VBIX_OK, "model: %s", err.msg);
	return m;
}

/* Solves a 4x4 system by Gauss-Jordan (a, b destroyed, x in b). */
static void solve4(double a[4][4], double b[4])
{
	for (int c = 0; c < 4; c++) {
		int p = c;
		for (int r = c + 1; r < 4; r++)
			if (fabs(a[r][c]) > fabs(a[p][c]))
				p = r;
		for (int j = 0; j < 4; j++) {
			double t = a[c][j];
			a[c][j] = a[p][j], a[p][j] = t;
		}
		double t = b[c];
		b[c] = b[p], b[p] = t;
		for (int r = 0; r < 4; r++) {
			if (r == c)
				continue;
			double f = a[r][c] / a[c][c];
			for (int j = 0; j < 4; j++)
				a[r][j] -= f * a[c][j];
			b[r] -= f * b[c];
		}
	}
	for (int r = 0; r < 4; r++)
		b[r] /= a[r][r];
}

/* truck5 on rigid ground: the tractor and the semi-trailer as rigid bars,
 * each axle's suspension and tyre in series (the axle's weight hangs between
 * them), the trailer resting on the fifth wheel. Unknowns: the fifth wheel's
 * deflection y_h, the tractor's slope th, the trailer's slope ph (a point s
 * behind axle 1 sinks by y_h + (s - x_h) th on the tractor, y_h + (s - x_h)
 * ph on the trailer) and the fifth-wheel force H; four equations: vertical
 * and moment balance of each body. */
static void test_truck5_axle_loads(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.vehicle_model = VBIX_VEHICLE_TRUCK5;
	vbix_model *m = model(&p);
	if (!m)
		return;
	double load[VBIX_MAX_AXLES], d[VBIX_MAX_AXLES];
	int n = vbix_model_axles(m, load, d);
	CHECK(n == 5, "five axles (%d)", n);
	/* suspension force of axle i = k_i (body point deflection - m_a g / k_t) */
	double ks[5], off[5], s[5], total = 0.0;
	for (int i = 0; i < 5; i++) {
		ks[i] = 1 / (1 / p.axle[i].ks + 1 / p.axle[i].kt);
		off[i] = p.axle[i].m * G / p.axle[i].kt;
		s[i] = p.axle[i].d;
		total += p.axle[i].m;
	}
	total += p.body[0].m + p.body[1].m;
	const double xh = p.hitch_x, xc = p.body[0].x, xt = p.body[1].x;
	double a[4][4] = {{0}}, b[4] = {0};
	/* rows: trailer vertical, trailer moment about the hitch, tractor
	 * vertical, tractor moment about the hitch; H pushes the trailer up */
	for (int i = 0; i < 5; i++) {
		int trailer = i >= 2, rv = trailer ? 0 : 2, rm = trailer ? 1 : 3;
		double arm = s[i] - xh;
		/* F_i = ks (y_h + arm * slope - off) */
		a[rv][0] += ks[i], a[rv][trailer ? 2 : 1] += ks[i] * arm, b[rv] += ks[i] * off[i];
		a[rm][0] += ks[i] * arm, a[rm][trailer ? 2 : 1] += ks[i] * arm * arm, b[rm] += ks[i] * off[i] * arm;
	}
	a[0][3] = 1.0, b[0] += p.body[1].m * G;                /* sum F + H = m_T g */
	b[1] += p.body[1].m * G * (xt - xh);                    /* sum F arm = m_T g (x_T - x_h) */
	a[2][3] = -1.0, b[2] += p.body[0].m * G;                /* sum F - H = m_B g */
	b[3] += p.body[0].m * G * (xc - xh);                    /* about the hitch: H has no arm */
	solve4(a, b);
	double sum = 0.0;
	for (int i = 0; i < 5; i++) {
		double slope = i >= 2 ? b[2] : b[1];
		double f = ks[i] * (b[0] + (s[i] - xh) * slope - off[i]) + p.axle[i].m * G;
		CHECK_CLOSE(load[i], f, 1e-9, 0, "truck5 axle %d static load %.6g N vs the balance %.6g N", i + 1,
			    load[i], f);
		CHECK_CLOSE(d[i], s[i], 0, 1e-12, "axle %d at %g m", i + 1, s[i]);
		sum += load[i];
	}
	CHECK_CLOSE(sum, total * G, 1e-12, 0, "axle loads add up to the weight (%.6g N)", total * G);
	CHECK_CLOSE(vbix_model_weight(m), total * G, 1e-12, 0, "weight = 40 t g");
	CHECK(fabs(load[2] - load[3]) > 100.0, "the trailer axles do not share evenly (%.1f vs %.1f N)", load[2],
	      load[3]);
	vbix_model_free(m);
}

/* Peaks of both cases and the run. */
static int run(const vbix_params *p, vbix_run_result *r)
{
	vbix_model *m = model(p);
	vbix_error err;
	int rc = m ? vbix_run(m, r, NULL, NULL, &err) : VBIX_EINPUT;
	if (m)
		CHECK(rc == VBIX_OK, "run: %s", err.msg);
	vbix_model_free(m);
	return rc;
}

/* A half car whose two axles sit 1 mm apart under its centre of mass, with
 * a pitch inertia of 1e9 kg m^2, against the quarter car of the same body,
 * the two axles' masses, springs and dashpots added. */
static void test_half_car_as_quarter_car(void)
{
	vbix_params h, q;
	vbix_params_default(&h);
	h.vehicle_model = VBIX_VEHICLE_HALF_CAR;
	h.tmd_count = 1;
	h.body[0].m = 30000, h.body[0].I = 1e9, h.body[0].x = 0.0005;
	for (int i = 0; i < 2; i++) {
		h.axle[i].d = i * 0.001;
		h.axle[i].m = 2500, h.axle[i].ks = 2.5e6, h.axle[i].cs = 3e4, h.axle[i].kt = 4.5e6,
		h.axle[i].ct = 2e4;
	}
	q = h;
	q.vehicle_model = VBIX_VEHICLE_QUARTER_CAR;
	q.mb = 30000, q.mw = 5000, q.kb = 5e6, q.cb = 6e4, q.kw = 9e6, q.cw = 4e4;
	vbix_run_result rh, rq;
	if (run(&h, &rh) || run(&q, &rq))
		return;
	for (int k = 0; k < VBIX_NPEAK; k++) {
		if (k == VBIX_WHEEL_DISP || k == VBIX_WHEEL_VEL || k == VBIX_WHEEL_ACC)
			continue; /* one axle of the two against the one wheel: compared below */
		CHECK_CLOSE(rh.no_tmd.overall.v[k], rq.no_tmd.overall.v[k], 2e-3, 1e-12,
			    "half car as a quarter car: %s %.6g vs %.6g", vbix_peak_names[k], rh.no_tmd.overall.v[k],
			    rq.no_tmd.overall.v[k]);
		CHECK_CLOSE(rh.tmd.overall.v[k], rq.tmd.overall.v[k], 2e-3, 1e-12, "with TMD: %s",
			    vbix_peak_names[k]);
	}
	CHECK_CLOSE(rh.no_tmd.overall.v[VBIX_WHEEL_ACC], rq.no_tmd.overall.v[VBIX_WHEEL_ACC], 2e-3, 0,
		    "axle 1 moves as the wheel");
	CHECK_CLOSE(rh.no_tmd.min_contact_force, rq.no_tmd.min_contact_force / 2, 2e-3, 0,
		    "each axle carries half the wheel's contact force (%.6g vs %.6g N)", rh.no_tmd.min_contact_force,
		    rq.no_tmd.min_contact_force / 2);
}

/* The road under every tyre: a profile through points, elevation e(x). */
static road_surface *sine_road(double amp, double wavelength, double x_lo, double x_hi)
{
	size_t n = (size_t)((x_hi - x_lo) / 0.01) + 1;
	double *x = malloc(n * sizeof *x), *e = malloc(n * sizeof *e);
	for (size_t i = 0; i < n; i++) {
		x[i] = x_lo + 0.01 * (double)i;
		e[i] = amp * sin(2 * M_PI * x[i] / wavelength);
	}
	road_surface *r = NULL;
	vbix_error err;
	CHECK(road_new_points(x, e, n, 0.0, &r, &err) == VBIX_OK, "road: %s", err.msg);
	free(x), free(e);
	return r;
}

/* Integrates case with_tmd = 0 of p on road (which the model then owns)
 * with a run-up of runup m; the history in h. */
static vbix_model *on_road(const vbix_params *p, road_surface *road, double runup, vbix_history *h)
{
	vbix_model *m = model(p);
	if (!m) {
		road_free(road);
		return NULL;
	}
	m->road = road;
	m->runup = runup;
	vbix_case_result res;
	vbix_error err;
	if (!CHECK(model_runup(m, &err) == VBIX_OK, "run-up: %s", err.msg)) {
		vbix_model_free(m);
		return NULL;
	}
	if (!CHECK(vbix_simulate(m, 0, &res, h, &err) == VBIX_OK, "simulate: %s", err.msg)) {
		vbix_model_free(m);
		return NULL;
	}
	return m;
}

/* A symmetric two-axle truck on a road that repeats every wheelbase: both
 * axles always feel the same road, so the body does not pitch and bounces
 * as the quarter car of half of it (body, both axles' masses and springs
 * together), on the rigid approach where the bridge plays no part. Its
 * static loads come from the body's moment balance. */
static void test_symmetric_truck(void)
{
	vbix_params t, q;
	vbix_params_default(&t);
	t.vehicle_model = VBIX_VEHICLE_TRUCK2;
	t.tmd_count = 0;
	t.x0 = -150.0;
	t.v0 = 20.0;
	t.dt = 1e-4; /* whole steps in both passages (9.95 s and 9.75 s): the same steps */
	t.t_free = 0.1;
	t.body[0].m = 10000, t.body[0].I = 20000, t.body[0].x = 2.0;
	for (int i = 0; i < 2; i++)
		t.axle[i].d = 4.0 * i, t.axle[i].m = 1000, t.axle[i].ks = 1e6, t.axle[i].cs = 1e4,
		t.axle[i].kt = 1e6, t.axle[i].ct = 0.0;
	/* no tyre damping: the road's slope under the two axles comes from
	 * different table segments whenever rounding puts x and x - 4 on either
	 * side of a node; its height does not */
	q = t;
	q.vehicle_model = VBIX_VEHICLE_QUARTER_CAR;
	q.mb = 10000, q.mw = 2000, q.kb = 2e6, q.cb = 2e4, q.kw = 2e6, q.cw = 0.0;
	vbix_history ht = {0}, hq = {0};
	/* no run-up: its own step follows each vehicle's highest frequency */
	vbix_model *mt = on_road(&t, sine_road(0.005, 4.0, -300, 100), 0.0, &ht);
	vbix_model *mq = on_road(&q, sine_road(0.005, 4.0, -300, 100), 0.0, &hq);
	if (mt && mq) {
		double worst = 0.0, big = 0.0, wheel = 0.0;
		size_t rows = 0;
		for (size_t i = 0; i < ht.nrows && i < hq.nrows; i++) {
			if (at(&ht, i, "t") > 7.0) /* the front axle reaches the bridge at 7.5 s */
				break;
			CHECK_CLOSE(at(&ht, i, "t"), at(&hq, i, "t"), 1e-12, 1e-12, "same steps");
			worst = fmax(worst, fabs(at(&ht, i, "body_disp") - at(&hq, i, "body_disp")));
			big = fmax(big, fabs(at(&hq, i, "body_disp")));
			wheel = fmax(wheel, fabs(at(&ht, i, "wheel_disp") - at(&hq, i, "wheel_disp")));
			rows++;
		}
		CHECK(rows > 1000 && big > 1e-4, "the approach was integrated (%zu rows, body %.3g m)", rows, big);
		CHECK(worst <= 1e-6 * big, "no pitch: body bounce as the quarter car's, worst %.3g m of %.3g m",
		      worst, big);
		CHECK(wheel <= 1e-6 * big, "axle 1 as the quarter car's wheel (%.3g m)", wheel);
	}
	vbix_history_free(&ht), vbix_history_free(&hq);
	vbix_model_free(mt), vbix_model_free(mq);
	/* centre of mass 1 m behind axle 1 of a 4 m wheelbase: 3/4 of the body on axle 1 */
	t.body[0].x = 1.0;
	vbix_model *m = model(&t);
	double load[VBIX_MAX_AXLES];
	if (m && vbix_model_axles(m, load, NULL) == 2) {
		CHECK_CLOSE(load[0], 10000 * G * 0.75 + 1000 * G, 1e-12, 0, "front axle: moment balance (%.6g N)",
			    load[0]);
		CHECK_CLOSE(load[1], 10000 * G * 0.25 + 1000 * G, 1e-12, 0, "rear axle: moment balance (%.6g N)",
			    load[1]);
	}
	vbix_model_free(m);
}

/* The quarter car's steady body and wheel amplitudes yb, yw (m) on a road
 * wave of amplitude amp (m) passed at om (rad/s): the 2-DOF frequency
 * response [K - w^2 M + i w C] Y = [0, (k_w + i w c_w) R]. */
static void quarter_car_response(const vbix_params *p, double om, double amp, double *yb, double *yw)
{
	double complex a11 = -om * om * p->mb + IM * om * p->cb + p->kb, a12 = -(IM * om * p->cb + p->kb);
	double complex a22 = -om * om * p->mw + IM * om * (p->cb + p->cw) + p->kb + p->kw;
	double complex f2 = (p->kw + IM * om * p->cw) * amp;
	double complex det = a11 * a22 - a12 * a12;
	*yb = cabs(-a12 * f2 / det), *yw = cabs(a11 * f2 / det);
}

/* The default quarter car without TMD starting at x0 (m) at 20 m/s. */
static vbix_params quarter_car_from(double x0)
{
	vbix_params p;
	vbix_params_default(&p);
	p.tmd_count = 0;
	p.x0 = x0;
	p.v0 = 20.0;
	return p;
}

/* A quarter car on a sinusoidal road on the rigid approach: its steady
 * body and wheel amplitudes against the 2-DOF frequency response
 * (quarter_car_response), and the sign: a long
 * wave lifts the body with the road (body displacement = -elevation). */
static void test_quarter_car_on_sine(void)
{
	const vbix_params p = quarter_car_from(-250.0);
	const double amp = 0.005;
	const double waves[] = {12.0, 30.0, 400.0};
	for (int w = 0; w < 3; w++) {
		vbix_history h = {0};
		vbix_model *m = on_road(&p, sine_road(amp, waves[w], -400, 100), 100.0, &h);
		if (!m)
			continue;
		double yb, yw;
		quarter_car_response(&p, 2 * M_PI * p.v0 / waves[w], amp, &yb, &yw);
		/* the last two periods before the bridge (t = 12.5 s): steady by then */
		const double t_to = 12.5, t_from = t_to - 2 * waves[w] / p.v0;
		double peak_b = 0.0, peak_w = 0.0, corr = 0.0;
		for (size_t i = 0; i < h.nrows; i++) {
			double t = at(&h, i, "t"), x = at(&h, i, "x_v");
			if (t > t_to)
				break;
			corr += at(&h, i, "body_disp") * sin(2 * M_PI * x / waves[w]);
			if (t < t_from)
				continue;
			peak_b = fmax(peak_b, fabs(at(&h, i, "body_disp")));
			peak_w = fmax(peak_w, fabs(at(&h, i, "wheel_disp")));
		}
		printf("quarter car on a %g m wave: body %.6g m (response %.6g), wheel %.6g m (%.6g)\n", waves[w],
		       peak_b, yb, peak_w, yw);
		if (w < 2) {
			CHECK_CLOSE(peak_b, yb, 5e-3, 0,
				    "wave %g m: body amplitude %.6g m vs the frequency response %.6g m", waves[w],
				    peak_b, yb);
			CHECK_CLOSE(peak_w, yw, 5e-3, 0, "wave %g m: wheel amplitude %.6g m vs %.6g m", waves[w],
				    peak_w, yw);
		} else {
			CHECK(corr < 0, "a long wave lifts the body with the road (correlation %.3g)", corr);
		}
		vbix_history_free(&h);
		vbix_model_free(m);
	}
}

/* The run-up alone (docs/physics.md §10.1): a quarter car that starts 20 m
 * before the bridge after 1 km of a sinusoidal road is steady at once,
 * its body and wheel amplitudes over the first two periods on the
 * approach those of the frequency response; without the run-up (at rest
 * on the road at x0) they are not. */
static void test_runup_steady(void)
{
	const vbix_params p = quarter_car_from(-20.0);
	const double amp = 0.005, wave = 12.0, t_to = 2 * wave / p.v0;
	double yb, yw;
	quarter_car_response(&p, 2 * M_PI * p.v0 / wave, amp, &yb, &yw);
	for (int with = 1; with >= 0; with--) {
		vbix_history h = {0};
		vbix_model *m = on_road(&p, sine_road(amp, wave, -1200, 100), with ? 1000.0 : 0.0, &h);
		if (!m)
			continue;
		double peak_b = 0.0, peak_w = 0.0;
		for (size_t i = 0; i < h.nrows && at(&h, i, "t") <= t_to; i++) {
			peak_b = fmax(peak_b, fabs(at(&h, i, "body_disp")));
			peak_w = fmax(peak_w, fabs(at(&h, i, "wheel_disp")));
		}
		printf("quarter car %s a run-up, first %.2f s: body %.6g m (response %.6g), wheel %.6g m (%.6g)\n",
		       with ? "after" : "without", t_to, peak_b, yb, peak_w, yw);
		const int steady = fabs(peak_b - yb) <= 5e-3 * yb && fabs(peak_w - yw) <= 5e-3 * yw;
		CHECK(steady == with, "%s the run-up: body %.6g m vs %.6g m, wheel %.6g m vs %.6g m (5e-3)",
		      with ? "after" : "without", peak_b, yb, peak_w, yw);
		vbix_history_free(&h);
		vbix_model_free(m);
	}
}

/* Midspan deflection of an undamped intact simply supported beam under a
 * constant force P entering at t0 with speed v (Fryba's series, nterms
 * modes): while on the span q_j = 2P/(m L) / (w_j^2 - W_j^2) (sin W_j tau -
 * W_j/w_j sin w_j tau), W_j = j pi v / L; free vibration after it leaves. */
static double fryba_midspan(double P, double t0, double t, double v, double L, double EI, double mass, int nterms)
{
	double tau = t - t0, w = 0.0, T = L / v;
	if (tau <= 0)
		return 0.0;
	for (int j = 1; j <= nterms; j++) {
		double om = pow(j * M_PI / L, 2) * sqrt(EI / mass), W = j * M_PI * v / L;
		double c = 2 * P / (mass * L) / (om * om - W * W);
		double q;
		if (tau <= T) {
			q = c * (sin(W * tau) - W / om * sin(om * tau));
		} else {
			double qe = c * (sin(W * T) - W / om * sin(om * T));
			double qde = c * (W * cos(W * T) - W * cos(om * T));
			q = qe * cos(om * (tau - T)) + qde / om * sin(om * (tau - T));
		}
		w += q * sin(j * M_PI / 2);
	}
	return w;
}

/* Two moving forces (truck2 as its static axle loads) on the intact,
 * undamped beam: the midspan deflection against Fryba's series for each
 * force, superposed, within 0.3 % of its peak at every step. */
static void test_two_moving_forces(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.vehicle_model = VBIX_VEHICLE_TRUCK2;
	p.moving_force = 1;
	p.tmd_count = 0;
	p.zeta = 0.0;
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		p.crack[k].depth = 0.0;
	p.v0 = 25.0;
	p.t_free = 1.0;
	vbix_model *m = model(&p);
	if (!m)
		return;
	double load[VBIX_MAX_AXLES], d[VBIX_MAX_AXLES];
	vbix_model_axles(m, load, d);
	vbix_history h = {0};
	vbix_case_result res;
	vbix_error err;
	if (CHECK(vbix_simulate(m, 0, &res, &h, &err) == VBIX_OK, "simulate: %s", err.msg)) {
		const vbix_params *rp = vbix_model_params(m);
		double worst = 0.0, peak = 0.0;
		for (size_t i = 0; i < h.nrows; i++) {
			double t = at(&h, i, "t"), ref = 0.0;
			for (int a = 0; a < 2; a++)
				ref += fryba_midspan(load[a], d[a] / p.v0, t, p.v0, rp->L, rp->E * rp->I, rp->rho * rp->A, 60);
			worst = fmax(worst, fabs(at(&h, i, "bridge_disp") - ref));
			peak = fmax(peak, fabs(ref));
		}
		CHECK(h.nrows > 1000 && peak > 1e-4, "the passage was integrated (%zu rows)", h.nrows);
		printf("two moving forces vs Fryba: worst %.3g m of a %.4g m peak (%.4f %%)\n", worst, peak,
		       100 * worst / peak);
		CHECK(worst <= 3e-3 * peak, "two forces as Fryba's series superposed: worst %.3g m of %.4g m (%.3f %%)",
		      worst, peak, 100 * worst / peak);
		CHECK(load[0] > 0 && load[1] > 0 && fabs(load[0] + load[1] - vbix_model_weight(m)) < 1e-6,
		      "the forces are the static axle loads");
	}
	vbix_history_free(&h);
	vbix_model_free(m);
}

/* Deflection at x of a simply supported beam under P at a. */
static double beam_static(double P, double a, double x, double L, double EI)
{
	if (x > a)
		return beam_static(P, L - a, L - x, L, EI);
	double b = L - a;
	return P * b * x * (L * L - b * b - x * x) / (6 * L * EI);
}

/* A two-axle truck braking to a stop with both axles on the intact span,
 * then a long damped free phase: the beam comes to rest in the static
 * deflection of its axle loads, the influence-line sum (50 modes: the
 * series' tail beyond mode 50 falls as 1/j^4 and leaves 1.5e-7 of it here,
 * inside the 1e-6 the issue asks for; 20 modes left 4.8e-6). */
static void test_stopped_truck(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.vehicle_model = VBIX_VEHICLE_TRUCK2;
	p.tmd_count = 0;
	p.modes = 50;
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		p.crack[k].depth = 0.0;
	p.v0 = 10.0;
	p.acc = -2.5; /* stops after 20 m: axle 1 at 20 m, axle 2 at 17 m */
	p.t_free = 40.0;
	p.zeta = 0.1; /* the first mode decays by e^-33 over the free phase */
	vbix_model *m = model(&p);
	if (!m)
		return;
	double load[VBIX_MAX_AXLES], d[VBIX_MAX_AXLES];
	vbix_model_axles(m, load, d);
	const vbix_params *rp = vbix_model_params(m);
	const vbix_kinematics *k = vbix_model_kinematics(m);
	vbix_history_opts o = {.every = 1000};
	vbix_history h = {0};
	vbix_case_result res;
	vbix_error err;
	if (CHECK(k->stopped, "the truck stops on the span") &&
	    CHECK(vbix_simulate_opts(m, 0, &res, &h, &o, &err) == VBIX_OK, "simulate: %s", err.msg)) {
		double want = 0.0;
		for (int a = 0; a < 2; a++)
			want += beam_static(load[a], k->x_end - d[a], rp->x_obs, rp->L, rp->E * rp->I);
		double got = at(&h, h.nrows - 1, "bridge_disp");
		printf("stopped truck: deflection %.9g m, influence lines %.9g m (%.2e relative)\n", got, want,
		       fabs(got - want) / want);
		CHECK_CLOSE(got, want, 1e-6, 0, "stopped truck: deflection %.8g m vs the influence lines %.8g m", got,
			    want);
		CHECK(res.liftoff_axle == 0 && res.naxles == 2, "no lift-off, two axles");
		for (int ax = 0; ax < 2; ax++) {
			char col[16];
			snprintf(col, sizeof col, "axle%d_force", ax + 1);
			CHECK_CLOSE(at(&h, h.nrows - 1, col), load[ax], 1e-6, 0,
				    "at rest, %s carries its static load (%.6g N)", col, load[ax]);
		}
		CHECK_CLOSE(at(&h, h.nrows - 1, "contact_force"), load[0] + load[1], 1e-6, 0,
			    "contact_force is the sum over the axles");
		/* the moment of a simply supported beam at x under P at a */
		double mw = 0.0;
		for (int ax = 0; ax < 2; ax++) {
			double xa = k->x_end - d[ax], x = rp->x_obs;
			mw += x <= xa ? load[ax] * x * (rp->L - xa) / rp->L : load[ax] * xa * (rp->L - x) / rp->L;
		}
		double mg = at(&h, h.nrows - 1, "moment");
		printf("stopped truck: moment %.9g N m, influence lines %.9g N m (%.2e relative)\n", mg, mw,
		       fabs(mg - mw) / mw);
		CHECK_CLOSE(mg, mw, 1e-6, 0, "stopped truck: moment vs the influence lines");
	}
	vbix_history_free(&h);
	vbix_model_free(m);
}

/* A quarter car on a sinusoidal road over the intact span: the first
 * modal equation rebuilt from the history alone, M_1 (q'' + 2 zeta w_1 q' +
 * w_1^2 q) by central differences against F_c sin(pi x_v / L), F_c the
 * contact force from the vehicle's own equilibrium. The road's force on the
 * vehicle and on the beam must be one and the same. */
static void test_road_on_the_beam(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.tmd_count = 0;
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		p.crack[k].depth = 0.0;
	p.x0 = -60.0;
	p.v0 = 15.0;
	p.t_free = 0.2;
	vbix_history h = {0};
	vbix_model *m = on_road(&p, sine_road(0.005, 6.0, -300, 200), 0.0, &h);
	if (!m)
		return;
	const vbix_params *rp = vbix_model_params(m);
	const double mass = rp->rho * rp->A, L = rp->L;
	const double w1 = pow(M_PI / L, 2) * sqrt(rp->E * rp->I / mass), M1 = mass * L / 2;
	const double P = vbix_model_weight(m), dt = vbix_model_dt(m);
	double worst = 0.0, swing = 0.0;
	size_t rows = 0;
	for (size_t i = 1; i + 1 < h.nrows; i++) {
		double x = at(&h, i, "x_v");
		if (x < 1.0 || x > L - 1.0)
			continue;
		double q0 = at(&h, i - 1, "mode1_disp"), q1 = at(&h, i, "mode1_disp"), q2 = at(&h, i + 1, "mode1_disp");
		double qd = (q2 - q0) / (2 * dt), qa = (q2 - 2 * q1 + q0) / (dt * dt);
		double lhs = M1 * (qa + 2 * rp->zeta * w1 * qd + w1 * w1 * q1);
		double fc = at(&h, i, "contact_force");
		worst = fmax(worst, fabs(lhs - fc * sin(M_PI * x / L)));
		swing = fmax(swing, fabs(fc - P));
		rows++;
	}
	printf("road on the beam: modal equation residual %.3g N (contact force swings %.3g N about %.4g N)\n", worst,
	       swing, P);
	CHECK(rows > 1000 && swing > 0.02 * P, "the road shakes the contact force (%zu rows, %.3g N)", rows, swing);
	CHECK(worst < 2e-3 * P, "beam mode 1 driven by the vehicle's own contact force: residual %.3g N of P = %.4g N",
	      worst, P);
	vbix_history_free(&h);
	vbix_model_free(m);
}

int main(void)
{
	test_road_on_the_beam();
	test_truck5_axle_loads();
	test_half_car_as_quarter_car();
	test_symmetric_truck();
	test_quarter_car_on_sine();
	test_runup_steady();
	test_two_moving_forces();
	test_stopped_truck();
	return check_summary(40);
}
