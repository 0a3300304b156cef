/* The explorer's state without the terminal: the current case and its
 * undo history, synchronous recompute of the run (a few ms), the plot of
 * the current view, and the background sweeps behind the sweep views. A
 * change that the registry or the model refuses leaves the old case. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "app.h"
#include "format.h"

static const char *const front_keys[TUI_NFRONT] = {"crack.depth", "crack.x", "vehicle.v0", "vehicle.a", "tmd.mu"};

/* The front parameters in display order. */
const vbix_param_info *tui_front_param(int i)
{
	return i >= 0 && i < TUI_NFRONT ? vbix_param_find(front_keys[i]) : NULL;
}

static void swap_in(tui_app *a, vbix_model *m, const vbix_run_result *r, vbix_history *hn, vbix_history *ht,
		    int serial, double ms, double done_at)
{
	vbix_model_free(a->model);
	if (a->hist_lent && !a->lent_replaced) {
		/* a CSV export still reads them: kept until given back */
		a->lent_no = a->hist_no;
		a->lent_tmd = a->hist_tmd;
		a->lent_replaced = 1;
	} else {
		vbix_history_free(&a->hist_no);
		vbix_history_free(&a->hist_tmd);
	}
	a->model = m;
	a->res = *r;
	a->hist_no = *hn;
	a->hist_tmd = *ht;
	a->res_serial = serial;
	a->recompute_ms = ms;
	a->res_done_at = done_at;
}

/* Runs m (both cases with histories); 0 or an error. */
static int run_model(vbix_model *m, vbix_run_result *r, vbix_history *hn, vbix_history *ht, vbix_error *err)
{
	memset(hn, 0, sizeof *hn);
	memset(ht, 0, sizeof *ht);
	if (vbix_run(m, r, hn, ht, err)) {
		vbix_history_free(hn);
		vbix_history_free(ht);
		return err->code;
	}
	return 0;
}

static int run_main(tui_worker *w, void *ctx)
{
	tui_runjob *j = ctx;
	return run_model(j->model, &j->res, &j->hist_no, &j->hist_tmd, &w->err);
}

static int run_start(tui_app *a, vbix_model *m, int serial, vbix_error *err)
{
	tui_runjob *j = &a->run;
	memset(j, 0, sizeof *j);
	j->model = m;
	j->serial = serial;
	if (tui_worker_start(&j->w, run_main, j, "the run", err)) {
		j->model = NULL;
		vbix_model_free(m);
		return err->code;
	}
	return 0;
}

/* Waits for the background run and frees what it computed. */
static void run_discard(tui_runjob *j)
{
	if (!tui_worker_running(&j->w))
		return;
	tui_worker_join(&j->w);
	vbix_model_free(j->model);
	vbix_history_free(&j->hist_no);
	vbix_history_free(&j->hist_tmd);
	j->model = NULL;
}

static void poll_seeds(tui_app *a);

/* Accepts p: the model is built (validating p) at once; a short run is
 * computed at once too, a long one on the worker thread. On any error
 * nothing changes. */
static int recompute(tui_app *a, const vbix_params *p, vbix_error *err)
{
	double t0 = tui_now_ms();
	vbix_model *m = NULL;
	if (vbix_model_new(p, &m, err))
		return err->code;
	a->build_ms = tui_now_ms() - t0;
	long n_passage, n_total;
	vbix_model_steps(m, &n_passage, &n_total);
	double steps = (double)n_total;
	int serial = a->serial + 1;
	if (!tui_worker_running(&a->run.w) && a->model && steps > TUI_SYNC_STEPS) {
		if (run_start(a, m, serial, err))
			return err->code;
	} else if (tui_worker_running(&a->run.w)) {
		/* the running one finishes first; this one waits (replacing an
		 * older waiting change) */
		vbix_model_free(a->next_model);
		a->next_model = m;
		a->next_serial = serial;
	} else {
		vbix_run_result r;
		vbix_history hn, ht;
		if (run_model(m, &r, &hn, &ht, err)) {
			vbix_model_free(m);
			return err->code;
		}
		double t1 = tui_now_ms();
		swap_in(a, m, &r, &hn, &ht, serial, t1 - t0, t1);
	}
	a->params = *p;
	a->serial = serial;
	a->changed_at = t0;
	poll_seeds(a); /* the seed average starts at once, not after the plot */
	return 0;
}

/* 1 while the results lag behind the parameters. */
int tui_app_busy(const tui_app *a)
{
	return a->res_serial != a->serial;
}

/* Polls the background run; 1 when results were swapped in. */
static int poll_run(tui_app *a, int *failed, vbix_error *err)
{
	tui_runjob *j = &a->run;
	if (!tui_worker_poll(&j->w))
		return 0;
	int swapped = 0;
	if (j->w.rc) {
		*failed = 1;
		*err = j->w.err;
		vbix_model_free(j->model);
	} else {
		swap_in(a, j->model, &j->res, &j->hist_no, &j->hist_tmd, j->serial, j->w.ms, j->w.t_end);
		swapped = 1;
	}
	j->model = NULL;
	if (a->next_model) {
		vbix_model *m = a->next_model;
		a->next_model = NULL;
		vbix_error e2;
		if (run_start(a, m, a->next_serial, &e2)) {
			*failed = 1;
			*err = e2;
		}
	}
	return swapped;
}

/* Starts the app on p (see app.h). */
int tui_app_init(tui_app *a, const vbix_params *p, const char *preset, vbix_error *err)
{
	memset(a, 0, sizeof *a);
	a->job_view = -1;
	for (int v = 0; v < PLOT_NVIEWS; v++)
		a->sweep_serial[v] = -1;
	snprintf(a->preset, sizeof a->preset, "%s", preset ? preset : "");
	a->preset_params = *p;
	a->quant = 0;
	a->view = PLOT_VIEW_TIME;
	a->seeds = TUI_SEEDS_DEFAULT;
	a->seed_serial = -1;
	a->env_serial = -1;
	int rc = recompute(a, p, err);
	a->res_serial = a->serial;
	return rc;
}

/* Lends the current histories (see app.h). */
void tui_app_lend_history(tui_app *a, vbix_history *no_tmd, vbix_history *tmd)
{
	*no_tmd = a->hist_no;
	*tmd = a->hist_tmd;
	a->hist_lent = 1;
	a->lent_replaced = 0;
}

/* Ends a loan (see app.h). */
void tui_app_give_back(tui_app *a)
{
	if (a->hist_lent && a->lent_replaced) {
		vbix_history_free(&a->lent_no);
		vbix_history_free(&a->lent_tmd);
	}
	a->hist_lent = 0;
	a->lent_replaced = 0;
}

/* Releases everything (a CSV export must have given its loan back). */
void tui_app_free(tui_app *a)
{
	tui_app_give_back(a);
	run_discard(&a->run);
	vbix_model_free(a->next_model);
	a->next_model = NULL;
	tui_job_cancel(&a->job);
	tui_worker_cancel(&a->seedjob.w);
	tui_worker_join(&a->envjob.w);
	for (int v = 0; v < PLOT_NVIEWS; v++)
		plot_sweep_data_free(&a->sweep_data[v]);
	vbix_history_free(&a->hist_no);
	vbix_history_free(&a->hist_tmd);
	vbix_model_free(a->model);
	a->model = NULL;
}

/* Pushes the case old with the current preset (name and values). */
static void push_undo(tui_app *a, const vbix_params *old)
{
	if (a->nundo == TUI_UNDO_MAX) {
		memmove(a->undo, a->undo + 1, (TUI_UNDO_MAX - 1) * sizeof a->undo[0]);
		a->nundo--;
	}
	tui_undo *u = &a->undo[a->nundo++];
	u->params = *old;
	u->preset_params = a->preset_params;
	snprintf(u->preset, sizeof u->preset, "%s", a->preset);
}

/* Replaces the whole case (see app.h). */
int tui_app_replace(tui_app *a, const vbix_params *p, vbix_error *err)
{
	vbix_params old = a->params;
	if (recompute(a, p, err))
		return err->code;
	push_undo(a, &old);
	return 0;
}

/* Loads a preset's values as the case (see app.h). */
int tui_app_load_preset(tui_app *a, const char *name, const vbix_params *p, vbix_error *err)
{
	if (tui_app_replace(a, p, err))
		return err->code;
	a->preset_params = *p;
	snprintf(a->preset, sizeof a->preset, "%s", name);
	return 0;
}

/* Sets key to text (see app.h). */
int tui_app_set(tui_app *a, const char *key, const char *text, vbix_error *err)
{
	const vbix_param_info *e = vbix_param_find(key);
	if (!e)
		return vbix_fail(err, VBIX_EINPUT, "unknown parameter %s", key);
	vbix_params p = a->params;
	/* a speed typed without a unit is in the unit it is shown in (km/h) */
	char buf[128];
	double scale;
	const char *unit = tui_display_unit(e, &scale);
	if (scale != 1.0) {
		char *end;
		strtod(text, &end);
		while (*end == ' ')
			end++;
		if (end != text && *end == '\0') {
			snprintf(buf, sizeof buf, "%s%s", text, unit);
			text = buf;
		}
	}
	if (e->type == VBIX_PT_STRING && !strcmp(text, "\"\""))
		text = ""; /* an empty entry means "unchanged", so "" typed clears */
	if (vbix_param_set(&p, key, text, err))
		return err->code;
	return tui_app_replace(a, &p, err);
}

/* Steps key by steps (see app.h). */
int tui_app_step(tui_app *a, const char *key, int steps, int big, vbix_error *err)
{
	const vbix_param_info *e = vbix_param_find(key);
	if (!e)
		return vbix_fail(err, VBIX_EINPUT, "unknown parameter %s", key);
	if (e->type == VBIX_PT_STRING)
		return vbix_fail(err, VBIX_EINPUT, "%s is text: press Enter to type it (\"\" clears it)", key);
	double cur;
	if (vbix_param_get(&a->params, key, &cur, err))
		return err->code;
	if (isnan(cur) && a->model && vbix_param_get(vbix_model_params(a->model), key, &cur, err))
		return err->code;
	double v;
	if (tui_step_value(e, &a->params, cur, steps, big, &v))
		return vbix_fail(err, VBIX_EINPUT, "%s cannot be stepped: press Enter to type a value", key);
	if (v == cur && e->type != VBIX_PT_BOOL) {
		char range[96];
		vbix_param_format_range(e, range, sizeof range);
		return vbix_fail(err, VBIX_EINPUT, "%s is at its limit (allowed %s)", key, range);
	}
	vbix_params p = a->params;
	if (e->type == VBIX_PT_ENUM_OR_REAL) {
		/* a rule name, not the number form */
		if (vbix_param_set(&p, key, vbix_tmd_damping_names[(int)v], err))
			return err->code;
	} else if (vbix_param_set_number(&p, key, v, err))
		return err->code;
	return tui_app_replace(a, &p, err);
}

/* Undoes the last change (see app.h). */
int tui_app_undo(tui_app *a, vbix_error *err)
{
	if (a->nundo == 0) {
		vbix_fail(err, VBIX_EINPUT, "nothing to undo");
		return -1;
	}
	const tui_undo *u = &a->undo[a->nundo - 1];
	vbix_params p = u->params;
	if (recompute(a, &p, err))
		return -1;
	a->preset_params = u->preset_params;
	snprintf(a->preset, sizeof a->preset, "%s", u->preset);
	a->nundo--;
	return 0;
}

/* Sets the N of the seed average (see app.h). */
void tui_app_set_seeds(tui_app *a, int n)
{
	a->seeds = n < 0 ? 0 : n > TUI_SEEDS_MAX ? TUI_SEEDS_MAX : n;
	if (a->seed_nseeds != a->seeds)
		a->seed_serial = -1;
	poll_seeds(a);
}

/* 1 while the seed average computes (see app.h). */
int tui_app_seeds_busy(const tui_app *a)
{
	return tui_worker_running(&a->seedjob.w);
}

/* 1 when the seed average is for the results shown (see app.h). */
int tui_app_seeds_ready(const tui_app *a)
{
	return a->model && a->seeds > 0 && tui_seeds_rough(vbix_model_params(a->model)) &&
	       a->seed_serial == a->res_serial && a->seed_nseeds == a->seeds;
}

/* The seed average: takes a finished one that is still current, cancels
 * one that a change has made stale, starts one for a rough road's case. */
static void take_status(const tui_worker *w, int *failed, char *msg, size_t size)
{
	*failed = w->rc != 0;
	if (*failed)
		snprintf(msg, size, "%.190s", w->err.msg);
}

static void poll_seeds(tui_app *a)
{
	tui_seedjob *j = &a->seedjob;
	if (tui_worker_poll(&j->w) && j->serial == a->serial && j->nseeds == a->seeds &&
	    !atomic_load(&j->w.cancel)) {
		a->seed_serial = j->serial;
		take_status(&j->w, &a->seed_failed, a->seed_err, sizeof a->seed_err);
		a->seed_nseeds = j->nseeds;
		a->seed_mean = j->mean;
		a->seed_p95 = j->p95;
		a->seed_n = j->n;
		a->seed_nfailed = j->nfailed;
		a->seed_ms = j->w.ms;
		if (a->nseed_lat < TUI_SEED_LAT) {
			a->seed_work[a->nseed_lat] = j->w.ms;
			a->seed_lat[a->nseed_lat++] = tui_now_ms() - j->started;
		}
	}
	if (tui_worker_running(&j->w)) {
		if (j->serial != a->serial || j->nseeds != a->seeds)
			atomic_store(&j->w.cancel, 1); /* stops at its next row; joined above later */
		return;
	}
	if (a->seeds <= 0 || a->seed_serial == a->serial || !tui_seeds_rough(&a->params))
		return;
	vbix_error e;
	if (tui_seeds_start(j, &a->params, a->seeds, a->serial, a->changed_at, &e)) {
		a->seed_serial = a->serial;
		a->seed_nseeds = a->seeds;
		a->seed_failed = 1;
		snprintf(a->seed_err, sizeof a->seed_err, "%.190s", e.msg);
	}
}

/* The envelope: takes a finished run if it is still current; 1 if so. */
static int poll_env(tui_app *a)
{
	tui_envjob *j = &a->envjob;
	if (!tui_worker_poll(&j->w) || j->serial != a->serial)
		return 0;
	a->env_serial = j->serial;
	take_status(&j->w, &a->env_failed, a->env_err, sizeof a->env_err);
	a->env_no = j->no_tmd;
	a->env_tmd = j->tmd;
	a->env_has_tmd = j->has_tmd;
	return 1;
}

/* The plot of an envelope view: 1 drawn, 0 computing, -1 failed. */
static int env_plot(tui_app *a, plot_spec *spec, char *why, size_t why_size)
{
	if (a->env_serial == a->serial) {
		if (a->env_failed) {
			snprintf(why, why_size, "the envelope failed: %s", a->env_err);
			return -1;
		}
		tui_env_spec(&a->env_no, a->env_has_tmd ? &a->env_tmd : NULL, a->view == TUI_VIEW_SHEAR_ENV,
			     &a->env_plot, spec);
		return 1;
	}
	if (!tui_worker_running(&a->envjob.w)) {
		vbix_error err;
		if (tui_env_start(&a->envjob, &a->params, a->serial, &err)) {
			snprintf(why, why_size, "%s", err.msg);
			return -1;
		}
	}
	return 0; /* a stale run finishes first (it cannot be stopped), then this one starts */
}

/* Polls the background run and sweep (see app.h). */
int tui_app_poll(tui_app *a, int *failed, vbix_error *err)
{
	*failed = 0;
	int got = poll_run(a, failed, err);
	poll_seeds(a);
	got |= poll_env(a);
	if (a->job_view < 0 || !tui_job_poll(&a->job))
		return got;
	int v = a->job_view;
	plot_sweep_data_free(&a->sweep_data[v]);
	a->sweep_failed[v] = 0;
	if (a->job.w.rc == 0 && a->job.nrows > 0)
		plot_sweep_spec(v, &a->job.base, a->job.rows, a->job.nrows, &a->sweep_data[v], &a->sweep_spec[v]);
	else {
		a->sweep_failed[v] = 1;
		snprintf(a->sweep_err[v], sizeof a->sweep_err[v], "%.190s",
			 a->job.w.rc ? a->job.w.err.msg : "no points");
	}
	a->sweep_serial[v] = a->job_serial;
	tui_job_clear(&a->job);
	a->job_view = -1;
	return 1;
}

/* Builds the plot of the current view (see app.h). */
int tui_app_plot(tui_app *a, plot_spec *spec, double *progress, char *why, size_t why_size)
{
	*progress = 0;
	why[0] = '\0';
	if (a->view == PLOT_VIEW_TIME) {
		if (plot_history_spec(spec, a->quant, &a->hist_no, a->res.has_tmd ? &a->hist_tmd : NULL) == 0) {
			snprintf(why, why_size, "no %s in this case (no TMD: tmd.mu = 0)",
				 plot_quantity_label(a->quant));
			return -1;
		}
		return 1;
	}
	if (a->view == TUI_VIEW_MOMENT_ENV || a->view == TUI_VIEW_SHEAR_ENV) {
		*progress = -1; /* not known */
		return env_plot(a, spec, why, why_size);
	}
	int v = a->view;
	if (v < 0 || v >= PLOT_NVIEWS)
		return snprintf(why, why_size, "no such view"), -1;
	if (a->sweep_serial[v] == a->serial) {
		if (a->sweep_failed[v]) {
			snprintf(why, why_size, "the sweep failed: %s", a->sweep_err[v]);
			return -1;
		}
		if (a->sweep_data[v].n == 0) {
			snprintf(why, why_size, "the sweep gave no points");
			return -1;
		}
		*spec = a->sweep_spec[v]; /* its series point into sweep_data[v] */
		return 1;
	}
	/* start (or restart) the sweep for the current case */
	if (a->job_view != v || a->job_serial != a->serial) {
		tui_job_cancel(&a->job);
		a->job_view = -1;
		vbix_error err;
		if (tui_job_start(&a->job, v, &a->params, &err)) {
			snprintf(why, why_size, "%s", err.msg);
			return -1;
		}
		a->job_view = v;
		a->job_serial = a->serial;
	}
	size_t total = atomic_load(&a->job.total), done = atomic_load(&a->job.done);
	*progress = total ? (double)done / (double)total : 0;
	return 0;
}
