/* Background jobs: one thread per job, polled by the UI loop (worker.h). */
#include <string.h>
#include <time.h>

#include "worker.h"

/* Monotonic milliseconds. */
double tui_now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static void *worker_main(void *arg)
{
	tui_worker *w = arg;
	double t0 = tui_now_ms();
	w->rc = w->fn(w, w->ctx);
	w->t_end = tui_now_ms();
	w->ms = w->t_end - t0;
	atomic_store(&w->finished, 1);
	return NULL;
}

/* Starts fn on a new thread. */
int tui_worker_start(tui_worker *w, tui_worker_fn fn, void *ctx, const char *what, vbix_error *err)
{
	if (w->started)
		return vbix_fail(err, VBIX_EINPUT, "%s is still running", what);
	w->fn = fn;
	w->ctx = ctx;
	w->rc = 0;
	w->ms = 0;
	w->t_end = 0;
	vbix_error_clear(&w->err);
	atomic_store(&w->finished, 0);
	atomic_store(&w->cancel, 0);
	if (pthread_create(&w->thread, NULL, worker_main, w) != 0)
		return vbix_fail(err, VBIX_ENOMEM, "cannot start a thread for %s", what);
	w->started = 1;
	return 0;
}

/* 1 until joined. */
int tui_worker_running(const tui_worker *w)
{
	return w->started;
}

/* Joins a finished job. */
int tui_worker_poll(tui_worker *w)
{
	if (!w->started || !atomic_load(&w->finished))
		return 0;
	pthread_join(w->thread, NULL);
	w->started = 0;
	return 1;
}

/* Waits for the job. */
void tui_worker_join(tui_worker *w)
{
	if (!w->started)
		return;
	pthread_join(w->thread, NULL);
	w->started = 0;
}

/* Asks the job to stop, then waits. */
void tui_worker_cancel(tui_worker *w)
{
	if (!w->started)
		return;
	atomic_store(&w->cancel, 1);
	tui_worker_join(w);
}
