/* The free phase by one affine map of the state (src/engine/solver_free.c)
 * against the same free phase step by step (model->free_stepwise): every
 * output of the run, the peaks, their times, the strokes, the cracks'
 * moments, the envelope and every history row, for the paper's cracked
 * bridge with a TMD, a five-axle truck with two TMDs, a half car and a
 * bare moving force, with and without TMDs, and the paper's case and the
 * truck on rough roads (the vehicle driven by the road in the free phase). The two differ in rounding
 * only. The references of the free phase itself are elsewhere: the
 * undamped 20 s free phase against DOP853 (test_free_phase), fine Newmark
 * (test_solver), the braking stop's statics (test_solver). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "model_internal.h"
#include "vbix.h"

#define TOL 1e-9

typedef struct {
	vbix_case_result r;
	vbix_history h;
	vbix_envelope env;
} outcome;

static int simulate(vbix_model *m, int with_tmd, int stepwise, outcome *o, const char *what)
{
	vbix_history_opts opts = {0};
	opts.envelope = &o->env;
	vbix_error err;
	m->free_stepwise = stepwise;
	int rc = vbix_simulate_opts(m, with_tmd, &o->r, &o->h, &opts, &err);
	CHECK(rc == VBIX_OK, "%s (%s): %s", what, stepwise ? "step by step" : "map", rc ? err.msg : "");
	return rc;
}

/* the largest |a - b| / (scale) over n values */
static double worst(const double *a, const double *b, int n, double scale)
{
	double w = 0.0;
	for (int i = 0; i < n; i++) {
		double d = fabs(a[i] - b[i]) / scale;
		if (!(d <= w))
			w = d;
	}
	return w;
}

static void compare(vbix_params *p, const char *what)
{
	vbix_model *m = NULL;
	vbix_error err;
	int rc = vbix_model_new(p, &m, &err);
	CHECK(rc == VBIX_OK, "%s: %s", what, rc ? err.msg : "");
	if (rc)
		return;
	for (int with = 0; with < 2; with++) {
		outcome a, b;
		if (simulate(m, with, 0, &a, what))
			break;
		if (simulate(m, with, 1, &b, what)) {
			vbix_history_free(&a.h);
			break;
		}
		const char *c = with ? "TMD" : "no TMD";
		double wp = 0.0;
		for (int i = 0; i < VBIX_NPEAK; i++)
			wp = fmax(wp, fabs(a.r.free.v[i] - b.r.free.v[i]) / fmax(b.r.free.v[i], 1e-300));
		CHECK(wp < TOL, "%s, %s: free-phase peaks map = step by step (worst relative %.3g)", what, c, wp);
		CHECK(b.r.free.v[VBIX_BRIDGE_ACC] > 0, "%s, %s: the free phase moves the bridge", what, c);
		CHECK(worst(a.r.peak_time, b.r.peak_time, VBIX_NPEAK, 1.0) < 1e-9, "%s, %s: peak times", what, c);
		CHECK(worst(a.r.max_stroke, b.r.max_stroke, a.r.ntmd, fmax(b.r.max_stroke[0], 1e-300)) < TOL,
		      "%s, %s: strokes", what, c);
		CHECK(worst(a.r.crack_moment, b.r.crack_moment, a.r.ncracks, fmax(fabs(b.r.crack_moment[0]), 1.0)) <
			      TOL,
		      "%s, %s: cracks' moments", what, c);
		CHECK(a.r.min_contact_force == b.r.min_contact_force, "%s, %s: minimum contact force", what, c);
		double me = fmax(fabs(b.env.m_max[b.env.n / 2]), 1.0), ve = fmax(fabs(b.env.v_max[0]), 1.0);
		double we = fmax(fmax(worst(a.env.m_max, b.env.m_max, b.env.n, me), worst(a.env.m_min, b.env.m_min, b.env.n, me)),
				 fmax(worst(a.env.v_max, b.env.v_max, b.env.n, ve), worst(a.env.v_min, b.env.v_min, b.env.n, ve)));
		CHECK(a.env.n == b.env.n && a.env.n > 0 && we < TOL, "%s, %s: envelope (worst %.3g)", what, c, we);
		int same = a.h.nrows == b.h.nrows && a.h.ncols == b.h.ncols && a.h.nrows > 0;
		double wh = 0.0;
		for (int j = 0; same && j < a.h.ncols; j++) {
			double scale = 0.0;
			for (size_t k = 0; k < b.h.nrows; k++)
				scale = fmax(scale, fabs(b.h.data[k * b.h.ncols + j]));
			for (size_t k = 0; k < b.h.nrows && scale > 0; k++)
				wh = fmax(wh, fabs(a.h.data[k * a.h.ncols + j] - b.h.data[k * b.h.ncols + j]) / scale);
		}
		CHECK(same && wh < TOL, "%s, %s: every history row (worst %.3g of each column's largest)", what, c, wh);
		vbix_history_free(&a.h);
		vbix_history_free(&b.h);
	}
	vbix_model_free(m);
}

static void set(vbix_params *p, const char *key, const char *value)
{
	vbix_error err;
	CHECK(vbix_param_set(p, key, value, &err) == VBIX_OK, "%s = %s: %s", key, value, err.msg);
}

/* the cases: a name and up to four parameter settings */
static const struct {
	const char *what;
	const char *set[4][2];
} cases[] = {
	{"the paper's case, CDR 0.4", {{"crack.depth", "0.4"}}},
	{"truck5, two TMDs", {{"vehicle.model", "truck5"}, {"tmd.count", "2"}, {"crack.depth", "0.3"}}},
	{"half car, accelerating", {{"vehicle.model", "half_car"}, {"vehicle.a", "1.5"}}},
	{"the paper's case on a class-C road", {{"road.class", "C"}, {"crack.depth", "0.3"}}},
	{"truck5 on a class-D road", {{"vehicle.model", "truck5"}, {"road.class", "D"}, {"road.seed", "7"}}},
	{"moving force, undamped beam, 20 s free phase",
	 {{"vehicle.model", "force"}, {"bridge.zeta", "0"}, {"sim.t_free", "20"}}},
};

int main(void)
{
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		vbix_params p;
		vbix_params_default(&p);
		for (int k = 0; k < 4 && cases[i].set[k][0]; k++)
			set(&p, cases[i].set[k][0], cases[i].set[k][1]);
		compare(&p, cases[i].what);
	}
	return check_summary(140);
}
