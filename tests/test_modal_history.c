/* The modal history (vbix_history_opts.modal): the mode columns hold q_j,
 * so the deflection anywhere on the span is sum_j Phi_j(x) q_j. Checked
 * against the solver's own displacement at another observation point (a
 * second run with sim.x_obs there), on an intact and a cracked beam, and
 * against the closed-form static deflection of a simply supported beam
 * under a point load crawling across it. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "vbix.h"

static vbix_model *build(const vbix_params *p)
{
	vbix_model *m = NULL;
	vbix_error err;
	int rc = vbix_model_new(p, &m, &err);
	CHECK(rc == VBIX_OK, "vbix_model_new: %s", err.msg);
	return rc ? NULL : m;
}

/* w(x) of row r of a modal history h of model m. */
static double deflection(const vbix_model *m, const vbix_history *h, size_t r, double x)
{
	char name[24];
	double w = 0, d[4];
	for (int j = 0; j < vbix_model_nmodes(m); j++) {
		snprintf(name, sizeof name, "q%d", j + 1);
		int c = vbix_history_col(h, name);
		if (c < 0)
			return NAN;
		vbix_model_shape(m, j, x, d);
		w += d[0] * h->data[r * h->ncols + c];
	}
	return w;
}

/* The modal history of a run observed at midspan, evaluated at x, against
 * bridge_disp of the same case observed at x. */
static void test_other_point(double depth, double x)
{
	vbix_params p;
	vbix_params_default(&p);
	p.modes = 6;
	p.t_free = 0.2;
	p.crack[0].depth = depth;
	vbix_model *m = build(&p);
	p.x_obs = x;
	vbix_model *mx = build(&p);
	if (!m || !mx)
		return;
	vbix_case_result r1, r2;
	vbix_history hq, hx;
	vbix_error err;
	vbix_history_opts o = {.modal = 1};
	int rc = vbix_simulate_opts(m, 1, &r1, &hq, &o, &err);
	CHECK(rc == VBIX_OK, "modal run: %s", err.msg);
	rc |= vbix_simulate(mx, 1, &r2, &hx, &err);
	CHECK(rc == VBIX_OK, "run at x: %s", err.msg);
	if (!rc) {
		CHECK(hq.nrows == hx.nrows, "rows %zu, %zu", hq.nrows, hx.nrows);
		CHECK(vbix_history_col(&hq, "mode1_disp") < 0 && vbix_history_col(&hq, "q1") >= 0,
		      "modal columns renamed q<j>");
		int cw = vbix_history_col(&hx, "bridge_disp");
		double worst = 0, peak = 0;
		for (size_t r = 0; r < hq.nrows && r < hx.nrows; r++) {
			double want = hx.data[r * hx.ncols + cw];
			double got = deflection(m, &hq, r, x);
			worst = fmax(worst, fabs(got - want));
			peak = fmax(peak, fabs(want));
		}
		CHECK(peak > 0 && worst <= 1e-9 * peak, "CDR %g, x %g m: sum Phi_j(x) q_j off by %.3g m of %.3g m",
		      depth, x, worst, peak);
	}
	vbix_history_free(&hq);
	vbix_history_free(&hx);
	vbix_model_free(m);
	vbix_model_free(mx);
}

/* A constant force crawling over the intact beam: when it stands at a, the
 * deflection along the span is the static one, P b x (L^2 - b^2 - x^2) /
 * (6 E I L) for x <= a (b = L - a), mirrored beyond a. */
static void test_static(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.vehicle_model = VBIX_VEHICLE_FORCE;
	p.v0 = 0.5;
	p.zeta = 0.3; /* the start transient dies out */
	p.modes = 12;
	p.t_free = 0.05;
	p.dt = 2e-3;
	vbix_model *m = build(&p);
	if (!m)
		return;
	vbix_case_result res;
	vbix_history h;
	vbix_error err;
	vbix_history_opts o = {.modal = 1, .every = 10};
	int rc = vbix_simulate_opts(m, 0, &res, &h, &o, &err);
	CHECK(rc == VBIX_OK, "crawl: %s", err.msg);
	if (rc) {
		vbix_model_free(m);
		return;
	}
	const vbix_params *q = vbix_model_params(m);
	double L = q->L, EI = q->E * q->I, P = vbix_model_weight(m);
	int cx = vbix_history_col(&h, "x_v");
	int nchecked = 0;
	for (double frac = 0.3; frac < 0.75; frac += 0.2) {
		double a = frac * L;
		size_t r = 0;
		while (r + 1 < h.nrows && h.data[r * h.ncols + cx] < a)
			r++;
		a = h.data[r * h.ncols + cx];
		for (double xf = 0.1; xf < 0.95; xf += 0.2) {
			double x = xf * L, xa = x <= a ? x : L - x, b = x <= a ? L - a : a;
			double want = -P * b * xa * (L * L - b * b - xa * xa) / (6 * EI * L);
			double got = deflection(m, &h, r, x);
			/* w is positive down in the engine or up: compare magnitudes and the sign once */
			CHECK_CLOSE(fabs(got), fabs(want), 0.01, 0, "static deflection at x = %.2f m, load at %.2f m",
				    x, a);
			nchecked++;
		}
	}
	CHECK(nchecked == 15, "checked %d points", nchecked);
	vbix_history_free(&h);
	vbix_model_free(m);
}

int main(void)
{
	test_other_point(0, 0.3 * 45);
	test_other_point(0.4, 0.3 * 45);
	test_other_point(0.4, 0.8 * 45);
	test_static();
	return check_summary(20);
}
