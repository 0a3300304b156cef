/* Several TMDs with a frequency spread (tmd.spread) against Abe & Fujino's
 * formula evaluated here from the beam's closed-form frequency, and the
 * robust design search (vbix_design): its worst case against the nominal
 * design's on the same scenarios, its peaks against separate vbix_run calls,
 * its result under a refined grid and on one thread, and its input errors.
 * Small grids on a 3-mode beam keep it to a few seconds. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "vbix.h"

static void base_case(vbix_params *p)
{
	vbix_params_default(p);
	p->modes = 3;
}

/* omega_1 of the intact simply supported beam, (pi/L)^2 sqrt(EI/(rho A)). */
static double omega1(const vbix_params *p)
{
	return pow(M_PI / p->L, 2) * sqrt(p->E * p->I / (p->rho * p->A));
}

/* Ghosh & Basu's eq. 30, written out here. */
static double nu_ghosh_basu(double mu, double z)
{
	return sqrt((1 - 4 * z * z - mu * (2 * z * z - 1)) / pow(1 + mu, 3));
}

static void test_spread(void)
{
	for (int n = 2; n <= 5; n++) {
		vbix_params p;
		base_case(&p);
		vbix_error err;
		char count[8];
		snprintf(count, sizeof count, "%d", n);
		CHECK(vbix_param_set(&p, "tmd.count", count, &err) == VBIX_OK, "tmd.count=%d", n);
		CHECK(vbix_param_set(&p, "tmd.spread", "0.3", &err) == VBIX_OK, "tmd.spread=0.3");
		vbix_model *m;
		if (vbix_model_new(&p, &m, &err)) {
			CHECK(0, "model with %d TMDs: %s", n, err.msg);
			continue;
		}
		const double wc = nu_ghosh_basu(0.03, 0.03) * omega1(&p);
		for (int j = 1; j <= n; j++) {
			const double want = wc * (1 + (j - (n + 1) / 2.0) * 0.3 / (n - 1));
			CHECK_CLOSE(2 * M_PI * vbix_model_tmd(m, j - 1)->f_hz, want, 1e-11, 0, "omega_%d of %d", j, n);
			CHECK_CLOSE(vbix_model_tmd(m, j - 1)->zeta, sqrt(0.03) / 2, 1e-14, 0, "zeta of TMD %d", j);
		}
		vbix_model_free(m);
	}
	/* spread 0: every TMD's k exactly as before tmd.spread existed */
	vbix_params p;
	base_case(&p);
	p.tmd_count = 3;
	vbix_model *m;
	vbix_error err;
	if (vbix_model_new(&p, &m, &err) == VBIX_OK) {
		const double nu = vbix_tmd_nu(p.tmd_rule, p.tmd_mu, p.zeta);
		for (int i = 0; i < 3; i++) {
			const vbix_tmd_info *t = vbix_model_tmd(m, i);
			CHECK(t->k == t->mass * pow(nu * vbix_model_mode(m, 0)->omega_intact, 2),
			      "spread 0: k of TMD %d bit for bit", i + 1);
		}
		vbix_model_free(m);
	}
	/* tmd.nu replaces the rule */
	base_case(&p);
	CHECK(vbix_param_set(&p, "tmd.nu", "0.9", &err) == VBIX_OK, "tmd.nu=0.9");
	if (vbix_model_new(&p, &m, &err) == VBIX_OK) {
		CHECK_CLOSE(2 * M_PI * vbix_model_tmd(m, 0)->f_hz, 0.9 * omega1(&p), 1e-11, 0, "tmd.nu = 0.9");
		vbix_model_free(m);
	}
	/* errors name the key, the value and the range */
	base_case(&p);
	p.tmd_spread = 0.1;
	CHECK(vbix_model_new(&p, &m, &err) == VBIX_EINPUT && strstr(err.msg, "tmd.spread = 0.1") &&
		      strstr(err.msg, "tmd.count = 1"),
	      "a spread with one TMD: %s", err.msg);
	CHECK(vbix_param_set(&p, "tmd.spread", "1.5", &err) == VBIX_EINPUT && strstr(err.msg, "[0, 1]"),
	      "tmd.spread=1.5: %s", err.msg);
	CHECK(vbix_param_set(&p, "tmd.nu", "0", &err) == VBIX_EINPUT && strstr(err.msg, "(0, 2]"), "tmd.nu=0: %s",
	      err.msg);
}

/* Small design options: 3 depths, a 3 x 3 grid. */
static void small_opts(vbix_design_opts *o)
{
	vbix_design_defaults(o);
	o->ndepth = 3;
	o->nu = (vbix_design_axis){0.6, 1.0, 3};
	o->zeta = (vbix_design_axis){0.05, 0.65, 3};
	o->tol_nu = o->tol_zeta = 2e-3;
}

/* The worst overall peak of response over the depths 0..delta_max (n) of
 * design (nu, zeta), by separate runs. */
static double worst_by_runs(const vbix_params *base, const vbix_design_opts *o, double nu, double zeta)
{
	double worst = 0;
	for (int i = 0; i < o->ndepth; i++) {
		vbix_params p = *base;
		vbix_error err;
		p.crack[0].depth = o->delta_max * i / (o->ndepth - 1);
		vbix_param_set_number(&p, "tmd.nu", nu, &err);
		vbix_param_set_number(&p, "tmd.damping", zeta, &err);
		vbix_model *m;
		vbix_run_result r;
		if (vbix_model_new(&p, &m, &err) || vbix_run(m, &r, NULL, NULL, &err)) {
			CHECK(0, "run at depth %g: %s", p.crack[0].depth, err.msg);
			vbix_model_free(m);
			return NAN;
		}
		worst = fmax(worst, r.tmd.overall.v[o->response]);
		vbix_model_free(m);
	}
	return worst;
}

static void test_design(void)
{
	vbix_params p;
	base_case(&p);
	vbix_design_opts o;
	small_opts(&o);
	vbix_design_result r, fine, one;
	vbix_error err;
	if (vbix_design(&p, &o, &r, &err)) {
		CHECK(0, "design: %s", err.msg);
		return;
	}
	CHECK(r.robust.worst <= r.nominal.worst, "robust worst %.6g <= nominal worst %.6g", r.robust.worst,
	      r.nominal.worst);
	CHECK(r.robust.worst <= r.grid_best.worst, "the compass search does not lose the grid's best");
	CHECK(r.nominal.nu == vbix_tmd_nu(VBIX_TUNE_GHOSH_BASU, 0.03, 0.03) && r.nominal.zeta == sqrt(0.03) / 2,
	      "the nominal design is Ghosh-Basu with sqrt(mu)/2");
	/* the bookkeeping against separate runs */
	CHECK_CLOSE(r.robust.worst, worst_by_runs(&p, &o, r.robust.nu, r.robust.zeta), 1e-12, 0,
		    "robust worst by separate runs");
	CHECK_CLOSE(r.nominal.worst, worst_by_runs(&p, &o, r.nominal.nu, r.nominal.zeta), 1e-12, 0,
		    "nominal worst by separate runs");
	CHECK(r.ndepth == 3 && r.depth[2].depth == 0.35 && r.depth[2].robust <= r.robust.worst &&
		      r.depth[0].robust == r.robust.intact,
	      "the table over depth");
	CHECK_CLOSE(r.depth[1].control_robust,
		    100 * (r.depth[1].no_tmd - r.depth[1].robust) / r.depth[1].no_tmd, 1e-12, 0,
		    "control %% as vbix_run defines it");
	/* a grid twice as fine: the same optimum within 0.5 % of the worst peak */
	o.nu.n = o.zeta.n = 5;
	if (vbix_design(&p, &o, &fine, &err) == VBIX_OK)
		CHECK_CLOSE(fine.robust.worst, r.robust.worst, 5e-3, 0, "grid refinement: worst %.6g vs %.6g",
			    fine.robust.worst, r.robust.worst);
	else
		CHECK(0, "fine design: %s", err.msg);
	/* one thread: the same result bit for bit */
	small_opts(&o);
	o.jobs = 1;
	if (vbix_design(&p, &o, &one, &err) == VBIX_OK)
		CHECK(!memcmp(&one.robust, &r.robust, sizeof r.robust) && one.runs == r.runs, "jobs = 1 gives the same design");
	/* several TMDs: beta is searched, and robust is no worse than nominal */
	p.tmd_count = 2;
	small_opts(&o);
	o.beta = (vbix_design_axis){0, 0.2, 2};
	o.max_iter = 4;
	if (vbix_design(&p, &o, &r, &err) == VBIX_OK)
		CHECK(r.searched_beta && r.robust.worst <= r.nominal.worst && r.robust.beta >= 0 && r.robust.beta <= 0.2,
		      "two TMDs: beta %.4g searched, worst %.6g <= %.6g", r.robust.beta, r.robust.worst,
		      r.nominal.worst);
	else
		CHECK(0, "two-TMD design: %s", err.msg);
}

/* Each bad input: VBIX_EINPUT with a message holding want. */
static void expect_error(const vbix_params *p, const vbix_design_opts *o, const char *want)
{
	vbix_design_result r;
	vbix_error err;
	vbix_error_clear(&err);
	int rc = vbix_design(p, o, &r, &err);
	CHECK(rc == VBIX_EINPUT && strstr(err.msg, want), "error with '%s': got %d '%s'", want, rc, err.msg);
}

static void test_errors(void)
{
	vbix_params p;
	vbix_design_opts o;
	base_case(&p);
	small_opts(&o);
	o.delta_max = 0.95;
	expect_error(&p, &o, "delta_max = 0.95: allowed (0, 0.9]");
	o.delta_max = 0;
	expect_error(&p, &o, "delta_max = 0: allowed");
	small_opts(&o);
	o.ndepth = 1;
	expect_error(&p, &o, "depths = 1: allowed 2..101");
	small_opts(&o);
	o.nu.hi = 2.5;
	expect_error(&p, &o, "nu = 0.6..2.5: allowed (0, 2]");
	small_opts(&o);
	o.zeta = (vbix_design_axis){0.1, 0.1, 3};
	expect_error(&p, &o, "zeta: 3 grid values over 0.1..0.1");
	small_opts(&o);
	o.nseed = 3;
	expect_error(&p, &o, "seeds = 3: road seeds need a generated rough road");
	small_opts(&o);
	o.speed[0] = -1;
	o.nspeed = 1;
	expect_error(&p, &o, "speed 1 = -1 m/s");
	small_opts(&o);
	p.tmd_tune_to = VBIX_TUNE_TO_DAMAGED;
	expect_error(&p, &o, "tmd.tune_to = damaged");
	base_case(&p);
	p.tmd[0].k = 1e5;
	expect_error(&p, &o, "tmd.k is given");
	base_case(&p);
	p.tmd_mu = 0;
	expect_error(&p, &o, "no TMD to design");
	base_case(&p);
	p.crack[0].x = 50;
	expect_error(&p, &o, "crack.x = 50 m");
}

int main(void)
{
	test_spread();
	test_design();
	test_errors();
	return check_summary(40);
}
