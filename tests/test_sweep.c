/* vbix_sweep_run: a subset of grid indices gives the same rows, bit for
 * bit, as the whole grid (so shards merge to the single sweep); the row
 * callback sees each row once with its index, rows not kept when asked;
 * a non-zero return stops the sweep; bad indices are refused. The modes
 * a sweep shares between rows with the same beam (modes_cache.c) give each
 * row what a model of its own would, bit for bit, beyond the cache's size. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "vbix.h"

/* Whether two rows hold the same values, bit for bit. */
static int same_row(const vbix_sweep_row *a, const vbix_sweep_row *b, int naxes)
{
	const vbix_run_result *x = &a->result, *y = &b->result;
	return a->index == b->index && a->status == b->status && !strcmp(a->msg, b->msg) &&
	       !memcmp(a->values, b->values, sizeof a->values[0] * (size_t)naxes) &&
	       !memcmp(&x->no_tmd.passage, &y->no_tmd.passage, sizeof x->no_tmd.passage) &&
	       !memcmp(&x->no_tmd.overall, &y->no_tmd.overall, sizeof x->no_tmd.overall) &&
	       !memcmp(&x->tmd.overall, &y->tmd.overall, sizeof x->tmd.overall) &&
	       !memcmp(x->tmd.max_stroke, y->tmd.max_stroke, sizeof x->tmd.max_stroke) &&
	       !memcmp(&x->control_free, &y->control_free, sizeof x->control_free) && x->has_tmd == y->has_tmd;
}

typedef struct {
	const vbix_sweep_row *full; /* the whole grid, by index */
	int naxes;
	size_t seen[64]; /* times each index was handed over */
	size_t calls, stop_after, bad;
} collect;

static int on_row(void *ctx, const vbix_sweep_row *row)
{
	collect *c = ctx;
	c->calls++;
	if (row->index < 64)
		c->seen[row->index]++;
	if (!same_row(row, &c->full[row->index], c->naxes))
		c->bad++;
	return c->stop_after && c->calls >= c->stop_after;
}

/* Every row of a crack.depth x bridge.E x vehicle.v0 sweep on 2 threads
 * against its own model and run: 40 beams, more than the cache keeps, each
 * visited twice (the speed axis is the slowest). */
static void test_shared_modes(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.modes = 3;
	p.t_free = 0;
	vbix_sweep_axis ax[3];
	vbix_error err;
	int rc = vbix_sweep_axis_parse("vehicle.v0", "20,30", p.L, &ax[0], &err);
	rc = rc ? rc : vbix_sweep_axis_parse("crack.depth", "0:0.38:0.02", p.L, &ax[1], &err);
	rc = rc ? rc : vbix_sweep_axis_parse("bridge.E", "3e10,3.5e10", p.L, &ax[2], &err);
	vbix_sweep_row *rows = NULL;
	size_t n = 0;
	rc = rc ? rc : vbix_sweep(&p, ax, 3, 2, NULL, NULL, &rows, &n, &err);
	CHECK(rc == VBIX_OK && n == 80, "the shared-modes sweep: %s, %zu rows", rc ? err.msg : "ok", n);
	int bad = 0;
	for (size_t i = 0; rows && i < n; i++) {
		vbix_sweep_row own = {.index = i};
		vbix_params q = p;
		vbix_sweep_row_values(ax, 3, i, own.values);
		vbix_model *m = NULL;
		for (int a = 0; a < 3 && !rc; a++)
			rc = vbix_param_set_number(&q, ax[a].key, own.values[a], &err);
		rc = rc ? rc : vbix_model_new(&q, &m, &err);
		rc = rc ? rc : vbix_run(m, &own.result, NULL, NULL, &err);
		vbix_model_free(m);
		own.status = rc;
		snprintf(own.msg, sizeof own.msg, "%s", rc ? err.msg : "");
		const vbix_case_result *x = &rows[i].result.tmd, *y = &own.result.tmd;
		if (!same_row(&rows[i], &own, 3) || memcmp(&x->passage, &y->passage, sizeof x->passage) ||
		    memcmp(x->crack_moment, y->crack_moment, sizeof x->crack_moment))
			bad++;
		rc = VBIX_OK;
	}
	CHECK(bad == 0, "%d of %zu rows differ from their own model's run", bad, n);
	CHECK(rows && rows[2].result.no_tmd.passage.v[VBIX_BRIDGE_DISP] != rows[0].result.no_tmd.passage.v[VBIX_BRIDGE_DISP] &&
		      rows[1].result.no_tmd.passage.v[VBIX_BRIDGE_DISP] != rows[0].result.no_tmd.passage.v[VBIX_BRIDGE_DISP],
	      "the crack depth and E change the response");
	free(rows);
	for (int a = 0; a < 3; a++)
		vbix_sweep_axis_free(&ax[a]);
}

int main(void)
{
	test_shared_modes();
	vbix_params p;
	vbix_params_default(&p);
	p.modes = 3;
	vbix_sweep_axis axes[3];
	vbix_error err;
	int rc = vbix_sweep_axis_parse("crack.depth", "0,0.2", p.L, &axes[0], &err);
	rc = rc ? rc : vbix_sweep_axis_parse("vehicle.v0", "20:30:5", p.L, &axes[1], &err);
	/* crack.x = 50 is off the span: the rows with a crack there fail */
	rc = rc ? rc : vbix_sweep_axis_parse("crack.x", "18,50", p.L, &axes[2], &err);
	CHECK(rc == VBIX_OK, "axes: %s", rc ? err.msg : "ok");
	size_t grid = 0;
	CHECK(vbix_sweep_size(axes, 3, &grid, &err) == VBIX_OK && grid == 12, "grid size %zu, want 12", grid);

	vbix_sweep_row *full = NULL;
	size_t nfull = 0;
	rc = vbix_sweep(&p, axes, 3, 1, NULL, NULL, &full, &nfull, &err);
	CHECK(rc == VBIX_OK && nfull == 12, "the whole grid: %s", rc ? err.msg : "ok");
	if (rc || nfull != 12)
		return check_summary();
	int nfailed = 0;
	for (size_t i = 0; i < nfull; i++) {
		double v[3];
		vbix_sweep_row_values(axes, 3, i, v);
		CHECK(full[i].index == i && !memcmp(v, full[i].values, sizeof v), "row %zu: its index and values", i);
		nfailed += full[i].status != VBIX_OK;
	}
	CHECK(nfailed == 3, "3 rows with the crack off the span fail (%d)", nfailed);
	CHECK(full[7].values[0] == 0.2 && full[7].values[1] == 20 && full[7].values[2] == 50,
	      "row-major, first axis slowest: row 7 = (0.2, 20, 50)");

	/* shard 1/3, backwards, on two threads, kept and handed over */
	size_t idx[] = {10, 7, 4, 1};
	collect c = {.full = full, .naxes = 3};
	vbix_sweep_opts o = {.jobs = 2, .index = idx, .nindex = 4, .row_done = on_row, .ctx = &c};
	vbix_sweep_row *rows = NULL;
	size_t nrows = 0;
	rc = vbix_sweep_run(&p, axes, 3, &o, &rows, &nrows, &err);
	CHECK(rc == VBIX_OK && nrows == 4, "a subset: %s, %zu rows", rc ? err.msg : "ok", nrows);
	for (size_t i = 0; rows && i < nrows; i++)
		CHECK(same_row(&rows[i], &full[idx[i]], 3), "subset row %zu = grid row %zu, bit for bit", i, idx[i]);
	CHECK(c.calls == 4 && c.bad == 0, "the callback saw %zu rows, %zu different from the grid's", c.calls, c.bad);
	for (size_t i = 0; i < 12; i++)
		CHECK(c.seen[i] == (i % 3 == 1), "index %zu handed over %zu times", i, c.seen[i]);
	free(rows);

	/* nothing kept: every row reaches the callback only */
	memset(&c, 0, sizeof c);
	c.full = full;
	c.naxes = 3;
	o = (vbix_sweep_opts){.jobs = 2, .row_done = on_row, .ctx = &c};
	rc = vbix_sweep_run(&p, axes, 3, &o, NULL, &nrows, &err);
	CHECK(rc == VBIX_OK && nrows == 12 && c.calls == 12 && c.bad == 0, "rows not kept: %zu calls, %zu bad",
	      c.calls, c.bad);

	/* the callback stops the sweep */
	memset(&c, 0, sizeof c);
	c.full = full;
	c.naxes = 3;
	c.stop_after = 2;
	o = (vbix_sweep_opts){.jobs = 1, .row_done = on_row, .ctx = &c};
	rows = NULL;
	rc = vbix_sweep_run(&p, axes, 3, &o, &rows, &nrows, &err);
	CHECK(rc == VBIX_ECANCEL && c.calls == 2 && !rows && nrows == 0, "stopped after 2 rows: rc %d, %zu calls", rc,
	      c.calls);

	/* an empty subset, and indices outside the grid */
	o = (vbix_sweep_opts){.index = idx, .nindex = 0};
	rc = vbix_sweep_run(&p, axes, 3, &o, &rows, &nrows, &err);
	CHECK(rc == VBIX_OK && nrows == 0 && !rows, "an empty subset runs nothing");
	size_t out[] = {3, 12};
	o = (vbix_sweep_opts){.index = out, .nindex = 2};
	rc = vbix_sweep_run(&p, axes, 3, &o, &rows, &nrows, &err);
	CHECK(rc == VBIX_EINPUT && strstr(err.msg, "grid index 12") && strstr(err.msg, "0 to 11"),
	      "index 12 of 12 refused: %s", err.msg);

	free(full);
	for (int a = 0; a < 3; a++)
		vbix_sweep_axis_free(&axes[a]);
	return check_summary(30);
}
