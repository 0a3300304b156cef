/* A run: the case without TMD, the case with, and the control percentages. */
#include "vbix.h"

#include <math.h>
#include <string.h>

#include "solver.h"
#include "solver_out.h"

const char *const vbix_peak_names[VBIX_NPEAK] = {"bridge_disp", "bridge_vel", "bridge_acc", "body_disp", "body_vel",
						 "body_acc",    "wheel_disp", "wheel_vel",  "wheel_acc", "moment", "shear"};
const char *const vbix_peak_units[VBIX_NPEAK] = {"m", "m/s", "m/s^2", "m", "m/s", "m/s^2", "m", "m/s", "m/s^2", "N m", "N"};

int vbix_simulate(const vbix_model *m, int with_tmd, vbix_case_result *res, vbix_history *hist, vbix_error *err)
{
	return solver_run(m, with_tmd, res, hist, NULL, err);
}

int vbix_simulate_opts(const vbix_model *m, int with_tmd, vbix_case_result *res, vbix_history *hist,
		       const vbix_history_opts *opts, vbix_error *err)
{
	return solver_run(m, with_tmd, res, hist, opts, err);
}

size_t vbix_history_bytes(const vbix_model *m, int with_tmd, size_t every)
{
	long n_pass, n_total;
	vbix_model_steps(m, &n_pass, &n_total);
	return out_bytes(out_rows(n_total, every),
			 OUT_NCOLS(with_tmd ? vbix_model_ntmd(m) : 0, vbix_model_nmodes(m),
				   vbix_model_axles(m, NULL, NULL)));
}

static void control(const vbix_peaks *without, const vbix_peaks *with, vbix_peaks *out)
{
	for (int i = 0; i < VBIX_NPEAK; i++)
		out->v[i] = without->v[i] > 0 ? 100.0 * (without->v[i] - with->v[i]) / without->v[i] : 0.0;
}

int vbix_run(const vbix_model *m, vbix_run_result *res, vbix_history *hist_no, vbix_history *hist_tmd,
	     vbix_error *err)
{
	return vbix_run_opts(m, res, hist_no, NULL, hist_tmd, NULL, err);
}

int vbix_run_opts(const vbix_model *m, vbix_run_result *res, vbix_history *hist_no,
		  const vbix_history_opts *opts_no, vbix_history *hist_tmd, const vbix_history_opts *opts_tmd,
		  vbix_error *err)
{
	memset(res, 0, sizeof *res);
	if (hist_tmd)
		memset(hist_tmd, 0, sizeof *hist_tmd);
	int rc = solver_run(m, 0, &res->no_tmd, hist_no, opts_no, err);
	if (rc)
		return rc;
	res->has_tmd = vbix_model_ntmd(m) > 0;
	if (!res->has_tmd)
		return VBIX_OK;
	rc = solver_run(m, 1, &res->tmd, hist_tmd, opts_tmd, err);
	if (rc) {
		vbix_history_free(hist_no);
		return rc;
	}
	control(&res->no_tmd.passage, &res->tmd.passage, &res->control_passage);
	control(&res->no_tmd.free, &res->tmd.free, &res->control_free);
	control(&res->no_tmd.overall, &res->tmd.overall, &res->control_overall);
	return VBIX_OK;
}

int vbix_run_intact(const vbix_model *m, vbix_run_result *res, vbix_error *err)
{
	vbix_params p = *vbix_model_params(m);
	int cracked = 0;
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		cracked |= p.crack[k].depth > 0;
	if (!cracked) { /* the intact case is the one vbix_run just computed */
		res->intact = res->no_tmd.overall;
		res->has_intact = 1;
		return VBIX_OK;
	}
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		p.crack[k].depth = 0.0;
	p.dt = NAN; /* the intact beam's own step */
	vbix_model *intact;
	int rc = vbix_model_new(&p, &intact, err);
	if (rc)
		return rc;
	vbix_case_result c;
	rc = solver_run(intact, 0, &c, NULL, NULL, err);
	vbix_model_free(intact);
	if (rc)
		return rc;
	res->intact = c.overall;
	res->has_intact = 1;
	return VBIX_OK;
}
