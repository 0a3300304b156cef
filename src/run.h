/* The coupled time response of a model: peaks over the passage, the free
 * phase and overall, with and without the TMDs, control percentages, and
 * optionally the full time histories. */
#ifndef VBIX_RUN_H
#define VBIX_RUN_H

#include <stddef.h>

#include "model.h"

/* Peak quantities, each the maximum absolute value (bridge at sim.x_obs). */
enum vbix_peak {
	VBIX_BRIDGE_DISP, /* m */
	VBIX_BRIDGE_VEL,  /* m/s */
	VBIX_BRIDGE_ACC,  /* m/s^2 */
	VBIX_BODY_DISP,
	VBIX_BODY_VEL,
	VBIX_BODY_ACC,
	VBIX_WHEEL_DISP,
	VBIX_WHEEL_VEL,
	VBIX_WHEEL_ACC,
	VBIX_NPEAK
};

/* Names ("bridge_disp", ...) and units ("m", "m/s", "m/s^2") of the peaks. */
extern const char *const vbix_peak_names[VBIX_NPEAK];
extern const char *const vbix_peak_units[VBIX_NPEAK];

typedef struct {
	double v[VBIX_NPEAK];
} vbix_peaks;

typedef struct {
	vbix_peaks passage, free, overall;
	double min_contact_force;        /* N, over the time the vehicle is on the span */
	double max_stroke[VBIX_MAX_TMDS]; /* m, max |z_i - w(x_i)| over the run */
	int ntmd;                          /* TMDs in this case (0 for no_tmd) */
	double peak_time[VBIX_NPEAK];      /* s, when the overall peak occurs */
} vbix_case_result;

typedef struct {
	vbix_case_result no_tmd;
	vbix_case_result tmd;   /* valid when has_tmd */
	int has_tmd;
	/* 100 (peak_without - peak_with) / peak_without; 0 when the peak without is 0 */
	vbix_peaks control_passage, control_free, control_overall;
	/* overall peaks of the intact beam without TMD, same vehicle (the
	 * paper's normalisation); valid when has_intact (vbix_run_intact) */
	vbix_peaks intact;
	int has_intact;
} vbix_run_result;

/* Time histories: one row per step, columns named with units. Columns are
 * t, x_v, v_v, bridge_disp/vel/acc, body_*, wheel_*, contact_force,
 * then tmd<i>_disp and tmd<i>_stroke per TMD, then mode<j>_disp per mode
 * (the contribution Phi_j(x_obs) q_j of mode j to the bridge displacement). */
typedef struct {
	size_t nrows;
	int ncols;
	double *data;       /* row-major, nrows * ncols */
	char (*names)[24];  /* ncols names */
	char (*units)[12];  /* ncols units */
	size_t cap;
} vbix_history;

/* Column index of name in h, or -1. */
int vbix_history_col(const vbix_history *h, const char *name);

/* Releases the arrays of h (h itself is the caller's). */
void vbix_history_free(vbix_history *h);

/* Integrates one case. with_tmd = 0 ignores the model's TMDs. hist may be
 * NULL (peaks only, fastest). */
int vbix_simulate(const vbix_model *m, int with_tmd, vbix_case_result *res, vbix_history *hist,
		  vbix_error *err);

/* Runs the case without TMD and, when the model has TMDs, with them, and
 * computes the control percentages. hist_no/hist_tmd may be NULL. */
int vbix_run(const vbix_model *m, vbix_run_result *res, vbix_history *hist_no, vbix_history *hist_tmd,
	     vbix_error *err);

/* Fills res->intact with the overall peaks of the same case on the intact
 * beam without TMD (every crack depth set to 0); res comes from vbix_run,
 * whose no-TMD case already is that when the beam has no crack. */
int vbix_run_intact(const vbix_model *m, vbix_run_result *res, vbix_error *err);

#endif
