/* Parametric sweeps: the full grid of several parameters varied together,
 * each point a vbix_run, computed on several threads, rows in a fixed
 * (row-major, first axis slowest) order whatever the thread count. */
#ifndef VBIX_SWEEP_H
#define VBIX_SWEEP_H

#include <stddef.h>

#include "run.h"

#define VBIX_SWEEP_MAX_AXES 8
#define VBIX_SWEEP_MAX_ROWS 100000 /* larger grids are refused */

typedef struct {
	char key[48];     /* registry key */
	int n;            /* number of values */
	double *values;   /* SI (enum index for ENUM) */
} vbix_sweep_axis;

typedef struct {
	double values[VBIX_SWEEP_MAX_AXES]; /* this row's value on each axis */
	vbix_run_result result;
	vbix_status status;  /* VBIX_OK, or why this point failed */
	char msg[320];
} vbix_sweep_row;

/* Parses "START:STOP:STEP" or "V1,V2,..." (units allowed, as --set) for key
 * into axis; span is the current bridge.L for the "L" suffix. */
int vbix_sweep_axis_parse(const char *key, const char *text, double span, vbix_sweep_axis *axis,
			  vbix_error *err);

/* Releases axis->values. */
void vbix_sweep_axis_free(vbix_sweep_axis *axis);

/* Progress callback: called from worker threads with the rows done so far;
 * return non-zero to cancel. May be NULL. */
typedef int (*vbix_sweep_progress)(void *ctx, size_t done, size_t total);

/* Runs the grid over base. jobs <= 0 means one per core. *rows (nrows of
 * them, caller frees with free()) are filled in grid order. A point that
 * fails (e.g. a crack outside the span) keeps its status and message and
 * does not stop the sweep; invalid axes or a grid above
 * VBIX_SWEEP_MAX_ROWS fail the whole call. */
int vbix_sweep(const vbix_params *base, const vbix_sweep_axis *axes, int naxes, int jobs,
	       vbix_sweep_progress progress, void *ctx, vbix_sweep_row **rows, size_t *nrows,
	       vbix_error *err);

#endif
