/* One background job of the explorer (worker.c): a function run on its own
 * thread, with what every job shares: started/finished, a cancel request,
 * the function's status and error, and its wall time. The run, the sweeps,
 * the scenarios and the exports each embed one. The UI thread starts,
 * polls, joins and cancels; the job's function only reads `cancel`. */
#ifndef VBIX_TUI_WORKER_H
#define VBIX_TUI_WORKER_H

#include <pthread.h>
#include <stdatomic.h>

#include "vbix.h"

typedef struct tui_worker tui_worker;

/* The job: runs on the worker thread; returns 0 or an error code with
 * w->err set. ctx is the job's own data. */
typedef int (*tui_worker_fn)(tui_worker *w, void *ctx);

struct tui_worker {
	pthread_t thread;
	int started;         /* the thread exists and is not yet joined */
	atomic_int finished; /* fn has returned (rc, err, ms are set) */
	atomic_int cancel;   /* asked to stop: fn polls it */
	tui_worker_fn fn;
	void *ctx;
	int rc;         /* fn's return */
	vbix_error err; /* why, when rc != 0 */
	double ms;      /* wall time of fn, ms */
	double t_end;   /* tui_now_ms when fn returned */
};

/* Monotonic time in milliseconds (for durations only). */
double tui_now_ms(void);

/* Runs fn(w, ctx) on a new thread (what names the job in the error when
 * no thread can be started). w must not be running. */
int tui_worker_start(tui_worker *w, tui_worker_fn fn, void *ctx, const char *what, vbix_error *err);

/* 1 from the start until the worker has been joined. */
int tui_worker_running(const tui_worker *w);

/* 1 when the job has just finished (it is joined now: rc, err, ms are
 * final); 0 while it runs or when there is nothing to join. */
int tui_worker_poll(tui_worker *w);

/* Waits for a running job (no cancel request). */
void tui_worker_join(tui_worker *w);

/* Asks a running job to stop and waits for it. */
void tui_worker_cancel(tui_worker *w);

#endif
