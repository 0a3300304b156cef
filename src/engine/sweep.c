/* Parametric sweeps on a pool of threads; each row is independent and
 * written to its own slot, so the order never depends on scheduling. */
#include "vbix.h"
#include "model_internal.h"

#include <ctype.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>


#define MAX_VALUES VBIX_SWEEP_MAX_ROWS

/* Splits "12.5km/h" into its number part and unit part. */
static const char *unit_suffix(const char *text)
{
	const char *s = text;
	while (*s && (isdigit((unsigned char)*s) || strchr("+-.eE", *s)))
		s++;
	return s;
}

static int parse_part(const vbix_param_info *e, const char *part, const char *unit, double span, double *out,
		      vbix_error *err)
{
	char buf[1100];
	if (*unit && !*unit_suffix(part))
		snprintf(buf, sizeof buf, "%s%s", part, unit);
	else
		snprintf(buf, sizeof buf, "%s", part);
	return vbix_parse_quantity(buf, e->unit, span, out, err);
}

/* Splits text in place at every sep into at most max fields (empty ones
 * included); the number of fields, or max + 1 if there are more. */
static int split(char *text, char sep, char **fields, int max)
{
	int n = 0;
	for (char *c = text;; c++) {
		if (n == max)
			return max + 1;
		fields[n++] = c;
		c = strchr(c, sep);
		if (!c)
			return n;
		*c = '\0';
	}
}

int vbix_sweep_axis_parse(const char *key, const char *text, double span, vbix_sweep_axis *axis, vbix_error *err)
{
	memset(axis, 0, sizeof *axis);
	const vbix_param_info *e = vbix_param_find(key);
	if (!e)
		return vbix_fail(err, VBIX_EINPUT, "%s: unknown parameter (did you mean %s?)", key,
				 vbix_param_suggest(key));
	snprintf(axis->key, sizeof axis->key, "%s", key);
	char work[1024];
	if (strlen(text) >= sizeof work)
		return vbix_fail(err, VBIX_EINPUT, "%s: value list too long", key);
	snprintf(work, sizeof work, "%s", text);

	if (strchr(work, ':')) {
		char *parts[3];
		if (split(work, ':', parts, 3) != 3)
			return vbix_fail(err, VBIX_EINPUT, "%s = %s: a range is START:STOP:STEP", key, text);
		if (e->type != VBIX_PT_REAL && e->type != VBIX_PT_INT)
			return vbix_fail(err, VBIX_EINPUT, "%s: a range needs a numeric parameter; list the values",
					 key);
		const char *unit = unit_suffix(parts[2]);
		double v[3];
		for (int i = 0; i < 3; i++) {
			vbix_error perr;
			if (parse_part(e, parts[i], unit, span, &v[i], &perr))
				return vbix_fail(err, VBIX_EINPUT, "%s: %s", key, perr.msg);
		}
		if (v[2] == 0 || (v[1] - v[0]) * v[2] < 0)
			return vbix_fail(err, VBIX_EINPUT,
					 "%s = %s: STEP must be non-zero and go from START to STOP", key, text);
		double count = floor((v[1] - v[0]) / v[2] + 1e-9) + 1;
		if (!(count <= MAX_VALUES))
			return vbix_fail(err, VBIX_EINPUT, "%s = %s: %.3g values, more than the limit of %d", key,
					 text, count, MAX_VALUES);
		axis->n = (int)count;
		axis->values = malloc(sizeof(double) * axis->n);
		if (!axis->values)
			return vbix_fail(err, VBIX_ENOMEM, "out of memory");
		for (int i = 0; i < axis->n; i++)
			axis->values[i] = v[0] + i * v[2];
		return VBIX_OK;
	}
	/* a list: each value through the registry (units, enum names, on/off) */
	int cap = 1;
	for (const char *c = work; *c; c++)
		cap += *c == ',';
	axis->values = malloc(sizeof(double) * cap);
	char **tok = malloc(sizeof(char *) * cap);
	if (!axis->values || !tok) {
		free(tok);
		vbix_sweep_axis_free(axis);
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	}
	const char *last = strrchr(work, ',');
	const char *unit = e->type == VBIX_PT_REAL ? unit_suffix(last ? last + 1 : work) : "";
	vbix_params scratch;
	vbix_params_default(&scratch);
	scratch.L = span;
	int ntok = split(work, ',', tok, cap);
	for (int i = 0; i < ntok; i++) {
		if (!*tok[i]) {
			free(tok);
			vbix_sweep_axis_free(axis);
			return vbix_fail(err, VBIX_EINPUT, "%s = %s: value %d of the list is empty", key, text,
					 i + 1);
		}
		char buf[sizeof work + 16];
		if (*unit && !*unit_suffix(tok[i]))
			snprintf(buf, sizeof buf, "%s%s", tok[i], unit);
		else
			snprintf(buf, sizeof buf, "%s", tok[i]);
		int rc = vbix_param_set(&scratch, key, buf, err);
		if (!rc)
			rc = vbix_param_get(&scratch, key, &axis->values[axis->n++], err);
		if (rc) {
			free(tok);
			vbix_sweep_axis_free(axis);
			return rc;
		}
	}
	free(tok);
	return VBIX_OK;
}

void vbix_sweep_axis_free(vbix_sweep_axis *axis)
{
	free(axis->values);
	axis->values = NULL;
	axis->n = 0;
}

typedef struct {
	const vbix_params *base;
	const vbix_sweep_axis *axes;
	int naxes;
	const size_t *index;  /* grid indices to run, NULL = 0 .. nrun - 1 */
	size_t nrun;          /* rows to run */
	vbix_sweep_row *rows; /* nrun slots, or NULL when nothing is kept */
	atomic_size_t next, done;
	atomic_int cancel;
	const vbix_sweep_opts *opts;
	pthread_mutex_t lock;
	modes_cache *modes; /* the modes of each distinct beam, computed once */
} sweep_job;

void vbix_sweep_row_values(const vbix_sweep_axis *axes, int naxes, size_t index, double *values)
{
	size_t rest = index;
	for (int a = naxes - 1; a >= 0; a--) {
		values[a] = axes[a].values[rest % (size_t)axes[a].n];
		rest /= (size_t)axes[a].n;
	}
}

/* Runs grid row index into *row (every field set). */
static void run_row(const sweep_job *J, size_t index, vbix_sweep_row *row)
{
	vbix_params p = *J->base;
	vbix_error err;
	vbix_error_clear(&err);
	memset(row, 0, sizeof *row);
	row->index = index;
	vbix_sweep_row_values(J->axes, J->naxes, index, row->values);
	int rc = VBIX_OK;
	for (int a = 0; a < J->naxes && !rc; a++)
		rc = vbix_param_set_number(&p, J->axes[a].key, row->values[a], &err);
	vbix_model *m = NULL;
	if (!rc)
		rc = model_new_cached(&p, J->modes, &m, &err);
	if (!rc)
		rc = vbix_run(m, &row->result, NULL, NULL, &err);
	vbix_model_free(m);
	row->status = rc;
	snprintf(row->msg, sizeof row->msg, "%s", rc ? err.msg : "");
}

static void *worker(void *arg)
{
	sweep_job *J = arg;
	const vbix_sweep_opts *o = J->opts;
	vbix_sweep_row scratch; /* when the rows are not kept */
	for (;;) {
		if (atomic_load(&J->cancel))
			break;
		size_t r = atomic_fetch_add(&J->next, 1);
		if (r >= J->nrun)
			break;
		vbix_sweep_row *row = J->rows ? &J->rows[r] : &scratch;
		run_row(J, J->index ? J->index[r] : r, row);
		size_t done = atomic_fetch_add(&J->done, 1) + 1;
		if (o->row_done || o->progress) {
			pthread_mutex_lock(&J->lock);
			if (!atomic_load(&J->cancel)) {
				int stop = o->row_done && o->row_done(o->ctx, row);
				if (!stop && o->progress)
					stop = o->progress(o->ctx, done, J->nrun);
				if (stop)
					atomic_store(&J->cancel, 1);
			}
			pthread_mutex_unlock(&J->lock);
		}
	}
	return NULL;
}

int vbix_sweep_size(const vbix_sweep_axis *axes, int naxes, size_t *nrows, vbix_error *err)
{
	*nrows = 0;
	if (naxes < 1 || naxes > VBIX_SWEEP_MAX_AXES)
		return vbix_fail(err, VBIX_EINPUT, "sweep: 1 to %d --vary axes, not %d", VBIX_SWEEP_MAX_AXES,
				 naxes);
	double total = 1;
	for (int a = 0; a < naxes; a++) {
		if (!vbix_param_find(axes[a].key))
			return vbix_fail(err, VBIX_EINPUT, "sweep: unknown parameter '%s'", axes[a].key);
		for (int b = 0; b < a; b++)
			if (!strcmp(axes[a].key, axes[b].key))
				return vbix_fail(err, VBIX_EINPUT, "sweep: %s varied twice", axes[a].key);
		if (axes[a].n < 1 || !axes[a].values)
			return vbix_fail(err, VBIX_EINPUT, "sweep: %s has no values", axes[a].key);
		total *= axes[a].n;
	}
	if (total > VBIX_SWEEP_MAX_ROWS)
		return vbix_fail(err, VBIX_EINPUT, "sweep: %.0f runs, more than the limit of %d; use fewer values",
				 total, VBIX_SWEEP_MAX_ROWS);
	*nrows = (size_t)total;
	return VBIX_OK;
}

int vbix_sweep_run(const vbix_params *base, const vbix_sweep_axis *axes, int naxes, const vbix_sweep_opts *opts,
		   vbix_sweep_row **rows_out, size_t *nrows_out, vbix_error *err)
{
	static const vbix_sweep_opts defaults;
	if (rows_out)
		*rows_out = NULL;
	if (nrows_out)
		*nrows_out = 0;
	if (!opts)
		opts = &defaults;
	size_t grid;
	int rc = vbix_sweep_size(axes, naxes, &grid, err);
	if (rc)
		return rc;
	size_t nrun = opts->index ? opts->nindex : grid;
	for (size_t i = 0; opts->index && i < nrun; i++)
		if (opts->index[i] >= grid)
			return vbix_fail(err, VBIX_EINPUT,
					 "sweep: grid index %zu, the grid has %zu rows (0 to %zu)", opts->index[i],
					 grid, grid - 1);
	sweep_job J =
		{.base = base, .axes = axes, .naxes = naxes, .index = opts->index, .nrun = nrun, .opts = opts};
	atomic_init(&J.next, 0);
	atomic_init(&J.done, 0);
	atomic_init(&J.cancel, 0);
	if (rows_out && nrun) {
		J.rows = calloc(nrun, sizeof *J.rows);
		if (!J.rows)
			return vbix_fail(err, VBIX_ENOMEM, "out of memory for %zu sweep rows", nrun);
	}
	pthread_mutex_init(&J.lock, NULL);
	modes_cache cache;
	modes_cache_init(&cache);
	J.modes = &cache;
	int jobs = opts->jobs;
	if (jobs <= 0) {
		long nc = sysconf(_SC_NPROCESSORS_ONLN);
		jobs = nc > 0 ? (int)nc : 1;
	}
	if ((size_t)jobs > nrun)
		jobs = nrun ? (int)nrun : 1;
	if (jobs > 256)
		jobs = 256;
	pthread_t th[256];
	int started = 0;
	for (int i = 1; i < jobs; i++)
		if (!pthread_create(&th[started], NULL, worker, &J))
			started++;
	worker(&J);
	for (int i = 0; i < started; i++)
		pthread_join(th[i], NULL);
	pthread_mutex_destroy(&J.lock);
	modes_cache_clear(&cache);
	if (atomic_load(&J.cancel)) {
		free(J.rows);
		return vbix_fail(err, VBIX_ECANCEL, "sweep cancelled");
	}
	if (rows_out)
		*rows_out = J.rows;
	if (nrows_out)
		*nrows_out = nrun;
	return VBIX_OK;
}

int vbix_sweep(const vbix_params *base, const vbix_sweep_axis *axes, int naxes, int jobs,
	       vbix_sweep_progress progress, void *ctx, vbix_sweep_row **rows_out, size_t *nrows_out,
	       vbix_error *err)
{
	vbix_sweep_opts o = {.jobs = jobs, .progress = progress, .ctx = ctx};
	return vbix_sweep_run(base, axes, naxes, &o, rows_out, nrows_out, err);
}
