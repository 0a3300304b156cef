/* Sweeps in the background: one thread runs vbix_sweep (which itself uses
 * every core) while the UI loop polls the counters; cancelling goes through
 * the sweep's progress callback. */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "tui.h"

static int job_progress(void *ctx, size_t done, size_t total)
{
	tui_job *j = ctx;
	atomic_store(&j->done, done);
	atomic_store(&j->total, total);
	return atomic_load(&j->cancel);
}

static void *job_main(void *arg)
{
	tui_job *j = arg;
	struct timespec t0, t1;
	clock_gettime(CLOCK_MONOTONIC, &t0);
	j->rc = vbix_sweep(&j->base, j->axes, j->naxes, 0, job_progress, j, &j->rows, &j->nrows, &j->err);
	clock_gettime(CLOCK_MONOTONIC, &t1);
	j->ms = (t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) / 1e6;
	atomic_store(&j->finished, 1);
	return NULL;
}

/* Starts the sweep of view over base on a background thread. */
int tui_job_start(tui_job *j, int view, const vbix_params *base, vbix_error *err)
{
	tui_job_cancel(j);
	memset(j, 0, sizeof *j);
	j->view = view;
	j->base = *base;
	j->naxes = plot_sweep_axes(view, base, j->axes, err);
	if (j->naxes < 0) {
		j->naxes = 0;
		return err ? (int)err->code : VBIX_EINPUT;
	}
	atomic_store(&j->total, 1);
	if (pthread_create(&j->thread, NULL, job_main, j) != 0) {
		tui_job_clear(j);
		return vbix_fail(err, VBIX_ENOMEM, "cannot start a thread for the sweep");
	}
	j->started = 1;
	return 0;
}

/* 1 once the job has finished (then joined). */
int tui_job_poll(tui_job *j)
{
	if (!j->started || !atomic_load(&j->finished))
		return 0;
	pthread_join(j->thread, NULL);
	j->started = 0;
	return 1;
}

/* Frees rows and axes. */
void tui_job_clear(tui_job *j)
{
	free(j->rows);
	j->rows = NULL;
	j->nrows = 0;
	for (int i = 0; i < j->naxes; i++)
		vbix_sweep_axis_free(&j->axes[i]);
	j->naxes = 0;
}

/* Cancels a running job and waits for it; frees its rows. */
void tui_job_cancel(tui_job *j)
{
	if (j->started) {
		atomic_store(&j->cancel, 1);
		pthread_join(j->thread, NULL);
		j->started = 0;
	}
	tui_job_clear(j);
}
