/* Plot exports in the background: PNG, SVG and PDF go through a gnuplot of
 * their own on a worker thread (cairo's start-up alone takes a few tenths
 * of a second), over a private copy of the plot's data, so the explorer
 * keeps answering keys meanwhile. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "gnuplot.h"
#include "tui.h"

#define EXPORT_TIMEOUT_MS 20000

static void *export_main(void *arg)
{
	tui_export *e = arg;
	struct timespec t0, t1;
	clock_gettime(CLOCK_MONOTONIC, &t0);
	gp_session *g = gp_open(&e->err);
	if (!g)
		e->rc = e->err.code ? (int)e->err.code : VBIX_EINPUT;
	else {
		gp_set_timeout(g, EXPORT_TIMEOUT_MS);
		e->rc = gp_render_file(g, &e->spec, e->path, 1000, 600, &e->err);
		gp_close(g);
	}
	if (e->rc)
		remove(e->path);
	clock_gettime(CLOCK_MONOTONIC, &t1);
	e->ms = (t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) / 1e6;
	atomic_store(&e->finished, 1);
	return NULL;
}

/* Copies spec (with its data) and writes it to path on a worker thread. */
int tui_export_start(tui_export *e, const plot_spec *spec, const char *path, vbix_error *err)
{
	if (tui_export_running(e))
		return vbix_fail(err, VBIX_EINPUT, "an export is still running");
	tui_export_free(e);
	size_t total = 0;
	for (int k = 0; k < spec->nseries; k++)
		total += spec->series[k].n;
	e->data = malloc((2 * total + 1) * sizeof *e->data);
	if (!e->data)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	e->spec = *spec;
	double *p = e->data;
	for (int k = 0; k < spec->nseries; k++) {
		const plot_series *s = &spec->series[k];
		size_t st = s->stride ? s->stride : 1;
		plot_series *d = &e->spec.series[k];
		d->x = p;
		for (size_t i = 0; i < s->n; i++)
			*p++ = s->x[i * st];
		d->y = p;
		for (size_t i = 0; i < s->n; i++)
			*p++ = s->y[i * st];
		d->stride = 1;
	}
	snprintf(e->path, sizeof e->path, "%s", path);
	atomic_store(&e->finished, 0);
	e->rc = 0;
	vbix_error_clear(&e->err);
	if (pthread_create(&e->thread, NULL, export_main, e) != 0) {
		tui_export_free(e);
		return vbix_fail(err, VBIX_ENOMEM, "cannot start a thread for the export");
	}
	e->started = 1;
	e->joined = 0;
	return 0;
}

/* 1 while an export runs. */
int tui_export_running(const tui_export *e)
{
	return e->started && !e->joined;
}

/* 1 when the export has just finished (then joined; rc, err, path set). */
int tui_export_poll(tui_export *e)
{
	if (!tui_export_running(e) || !atomic_load(&e->finished))
		return 0;
	pthread_join(e->thread, NULL);
	e->joined = 1;
	return 1;
}

/* Waits for a running export and frees the copy. */
void tui_export_free(tui_export *e)
{
	if (tui_export_running(e)) {
		pthread_join(e->thread, NULL);
		e->joined = 1;
	}
	free(e->data);
	e->data = NULL;
	e->started = 0;
}
