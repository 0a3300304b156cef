/* The explorer's state without the terminal (app.c): the current case and
 * its undo history, the run (at once or on a worker), the plot of the
 * current view and the sweeps behind the sweep views. */
#ifndef VBIX_TUI_APP_H
#define VBIX_TUI_APP_H

#include "job.h"
#include "layout.h" /* TUI_NFRONT */
#include "plot.h"
#include "vbix.h"
#include "worker.h"
#include "envjob.h"
#include "seeds.h"

#define TUI_UNDO_MAX 64
/* the explorer's own views after plot.h's: the moment and shear envelopes */
enum {
	TUI_VIEW_MOMENT_ENV = PLOT_NVIEWS,
	TUI_VIEW_SHEAR_ENV,
	TUI_VIEW_CROSSING, /* the crossing, animated (crossing.h) */
	TUI_VIEW_MODES,    /* mode shapes, intact against cracked (views.h) */
	TUI_VIEW_ROAD,     /* the road profile */
	TUI_VIEW_VEHICLE,  /* the vehicle and the vehicle presets */
	TUI_VIEW_DRIVEBY,  /* the drive-by spectra (engviews.h) */
	TUI_VIEW_FRF,      /* the receptance, intact / cracked / TMD */
	TUI_VIEW_DESIGN,   /* the robust TMD design, on Enter */
	TUI_NVIEWS
};
#define TUI_SEED_LAT 1024
/* Runs of up to this many time steps are computed at once on the key press
 * (about 10 ms for the pakrashi case); longer ones go to a worker thread. */
#define TUI_SYNC_STEPS 40000

/* One run (both cases with histories) on a worker thread. */
typedef struct {
	tui_worker w;      /* rc, err, ms: the run's */
	vbix_model *model; /* owned until handed over */
	vbix_run_result res;
	vbix_history hist_no, hist_tmd;
	int serial; /* the app serial of its parameters */
} tui_runjob;

/* What undo restores: the case and the preset it belongs to. */
typedef struct {
	vbix_params params;
	vbix_params preset_params;
	char preset[128];
} tui_undo;

typedef struct {
	vbix_params params;        /* current case (what the panes show) */
	vbix_params preset_params; /* for reset */
	char preset[128];
	tui_undo undo[TUI_UNDO_MAX];
	int nundo;
	int serial; /* bumps on each accepted change of params */
	/* results: for the parameters of res_serial (== serial unless a long
	 * run is still computing in the background) */
	vbix_model *model; /* NULL only before the first success */
	vbix_run_result res;
	vbix_history hist_no, hist_tmd;
	int res_serial;
	double recompute_ms;
	double res_done_at; /* tui_now_ms when res was computed (a worker's end) */
	double build_ms;    /* vbix_model_new's time in the last accepted change */
	tui_runjob run; /* the background run, if any */
	/* histories lent to a CSV export: a new run does not free them but
	 * keeps them here until they are given back */
	int hist_lent;
	vbix_history lent_no, lent_tmd;
	int lent_replaced;
	vbix_model *next_model; /* a change waiting for the running one */
	int next_serial;
	/* plot */
	int view, quant;
	/* sweep views: results cached per view for serial */
	tui_job job;
	int job_view;   /* view the job (running or done) is for, -1 none */
	int job_serial; /* serial of the params it used */
	plot_sweep_data sweep_data[PLOT_NVIEWS];
	plot_spec sweep_spec[PLOT_NVIEWS];
	int sweep_serial[PLOT_NVIEWS]; /* serial the cached data is for, -1 none */
	int sweep_failed[PLOT_NVIEWS];
	char sweep_err[PLOT_NVIEWS][200];
	/* the seed average (a rough generated road): N, its job and result */
	int seeds; /* N seeds (road.seed 1..N); 0 = off */
	tui_seedjob seedjob;
	int seed_serial; /* serial the result below is for, -1 none */
	vbix_run_result seed_mean, seed_p95;
	int seed_nseeds; /* the N of that result */
	size_t seed_n, seed_nfailed;
	int seed_failed;
	char seed_err[200];
	double seed_ms;                 /* the worker's time of the seed average taken */
	double changed_at;              /* tui_now_ms of the last accepted change */
	double seed_lat[TUI_SEED_LAT];  /* ms from a change to its seed average taken */
	double seed_work[TUI_SEED_LAT]; /* ms the worker computed it */
	int nseed_lat;
	/* the envelope views: computed on a worker for env_serial */
	tui_envjob envjob;
	int env_serial; /* -1 none */
	vbix_envelope env_no, env_tmd;
	int env_has_tmd, env_failed;
	char env_err[200];
	tui_env_plot env_plot;
} tui_app;

/* 1 while the results lag behind the parameters (a long run computing). */
int tui_app_busy(const tui_app *a);

/* Starts the app on p (already loaded from preset); computes the case. */
int tui_app_init(tui_app *a, const vbix_params *p, const char *preset, vbix_error *err);

/* Releases everything (cancels a running sweep). */
void tui_app_free(tui_app *a);

/* Sets key to text (units accepted); on any error the old case is kept and
 * err says why. On success the change can be undone. */
int tui_app_set(tui_app *a, const char *key, const char *text, vbix_error *err);

/* Steps key by steps (big = coarse steps); as tui_app_set. */
int tui_app_step(tui_app *a, const char *key, int steps, int big, vbix_error *err);

/* Replaces the whole case (preset load, reset); as tui_app_set. */
int tui_app_replace(tui_app *a, const vbix_params *p, vbix_error *err);

/* Loads preset name's values p as the case (as tui_app_replace) and makes
 * it the preset that reset goes back to; undo restores the old name too. */
int tui_app_load_preset(tui_app *a, const char *name, const vbix_params *p, vbix_error *err);

/* Undoes the last change (the case and, after a preset load, the preset's
 * name and values); returns 0, or -1 with nothing to undo. */
int tui_app_undo(tui_app *a, vbix_error *err);

/* The front parameters in display order (TUI_NFRONT of them). */
const vbix_param_info *tui_front_param(int i);

/* Builds the plot of the current view into spec (and sweep data); returns
 * 1 if there is something to draw, 0 if a sweep is still computing (then
 * *progress is its fraction done), -1 if nothing can be drawn (reason in
 * why). Starts or restarts the background sweep as needed. */
int tui_app_plot(tui_app *a, plot_spec *spec, double *progress, char *why, size_t why_size);

/* Sets the N of the seed average (0 = off; at most TUI_SEEDS_MAX): a
 * result or a job for another N is dropped. */
void tui_app_set_seeds(tui_app *a, int n);

/* 1 while the seed average of a rough road is computing. */
int tui_app_seeds_busy(const tui_app *a);

/* 1 when the results pane has a seed average for the case it shows (res). */
int tui_app_seeds_ready(const tui_app *a);

/* Lends the current histories (to a CSV export on a worker): they stay
 * allocated, even when a new run replaces them, until tui_app_give_back. */
void tui_app_lend_history(tui_app *a, vbix_history *no_tmd, vbix_history *tmd);

/* Ends a loan: frees the lent histories if a new run has replaced them. */
void tui_app_give_back(tui_app *a);

/* Polls the background run and sweep; returns 1 when new results or sweep
 * data arrived (err set and *failed = 1 if a background run failed). */
int tui_app_poll(tui_app *a, int *failed, vbix_error *err);

#endif
