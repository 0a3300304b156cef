/* The drive-by damage indicator (docs/physics.md §13.1): for each road
 * seed the bridge frequency identified from a passage over the healthy beam
 * and over the model's (cracked) beam on the same road, their change, and
 * its statistics over the seeds (vbix_stat_compute, as vbix stats).
 * Seeds run on a pool of threads, each into its own slot. */
#include "vbix.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "driveby_internal.h"

#define MAX_SEEDS 10000
#define MAX_JOBS 256

typedef struct {
	const vbix_model *m;
	const vbix_driveby_opts *o;
	vbix_params healthy, damaged; /* the seed is set per task */
	vbix_driveby_damage *out;
	atomic_int next;
	pthread_mutex_t lock;
	int failed; /* under lock */
	vbix_error err;
} damage_job;

/* The identified frequency of one passage with parameters p (NaN when no
 * peak lies in the band). */
static int identify(damage_job *j, const vbix_params *p, double *f, vbix_error *err)
{
	vbix_model *dm;
	int rc = driveby_model(j->m, p, &dm, err);
	if (rc)
		return rc;
	vbix_driveby d;
	rc = driveby_passage(dm, j->o, &d, err);
	vbix_model_free(dm);
	if (rc)
		return rc;
	*f = d.id.f;
	vbix_driveby_free(&d);
	return VBIX_OK;
}

static void *worker(void *arg)
{
	damage_job *j = arg;
	for (;;) {
		int k = atomic_fetch_add(&j->next, 1);
		if (k >= j->out->nseeds)
			return NULL;
		pthread_mutex_lock(&j->lock);
		int stop = j->failed;
		pthread_mutex_unlock(&j->lock);
		if (stop)
			return NULL;
		vbix_params h = j->healthy, d = j->damaged;
		h.road_seed = d.road_seed = j->out->seed[k];
		vbix_error err;
		double fh = NAN, fd = NAN;
		int rc = identify(j, &h, &fh, &err);
		if (!rc)
			rc = identify(j, &d, &fd, &err);
		if (rc) {
			pthread_mutex_lock(&j->lock);
			if (!j->failed) {
				j->failed = 1;
				vbix_fail(&j->err, err.code, "road.seed = %d: %s", j->out->seed[k], err.msg);
			}
			pthread_mutex_unlock(&j->lock);
			return NULL;
		}
		j->out->f_healthy[k] = fh;
		j->out->f_damaged[k] = fd;
		j->out->shift[k] = fd - fh;
	}
}

/* Statistics of the finite values of x[0..n) into st. */
static int stat_of(const double *x, int n, vbix_stat *st, vbix_error *err)
{
	double *v = malloc((size_t)n * sizeof *v);
	if (!v)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	size_t k = 0;
	for (int i = 0; i < n; i++)
		if (isfinite(x[i]))
			v[k++] = x[i];
	vbix_stat_compute(v, k, st);
	free(v);
	return VBIX_OK;
}

static int run_pool(damage_job *j, int jobs)
{
	int n = jobs;
	if (n <= 0) {
		long cores = sysconf(_SC_NPROCESSORS_ONLN);
		n = cores > 0 ? (int)cores : 1;
	}
	if (n > j->out->nseeds)
		n = j->out->nseeds;
	if (n > MAX_JOBS)
		n = MAX_JOBS;
	pthread_t th[MAX_JOBS];
	int started = 0;
	for (; started < n; started++)
		if (pthread_create(&th[started], NULL, worker, j))
			break;
	if (started == 0)
		worker(j);
	for (int i = 0; i < started; i++)
		pthread_join(th[i], NULL);
	return j->failed;
}

int vbix_driveby_damage_run(const vbix_model *m, const vbix_driveby_opts *o, int seed0, int nseeds, int jobs,
			    vbix_driveby_damage *out, vbix_error *err)
{
	vbix_driveby_opts def;
	int rc = driveby_start(m, &o, &def, out, sizeof *out, err);
	if (rc)
		return rc;
	if (nseeds < 1 || nseeds > MAX_SEEDS)
		return vbix_fail(err, VBIX_EINPUT, "%d road seeds: allowed 1..%d", nseeds, MAX_SEEDS);
	vbix_road_summary road;
	vbix_model_road_summary(m, &road);
	if (!road.rough || road.from_file)
		nseeds = 1; /* one road only: the seed changes nothing */
	damage_job j = {.m = m, .o = o, .out = out};
	j.damaged = *vbix_model_params(m);
	j.healthy = j.damaged;
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		j.healthy.crack[k].depth = 0.0;
	out->nseeds = nseeds;
	out->seed = malloc((size_t)nseeds * sizeof *out->seed);
	out->f_healthy = malloc(3 * (size_t)nseeds * sizeof *out->f_healthy);
	if (!out->seed || !out->f_healthy) {
		vbix_driveby_damage_free(out);
		return vbix_fail(err, VBIX_ENOMEM, "out of memory for %d seeds", nseeds);
	}
	out->f_damaged = out->f_healthy + nseeds;
	out->shift = out->f_damaged + nseeds;
	for (int k = 0; k < nseeds; k++)
		out->seed[k] = seed0 + k;
	atomic_init(&j.next, 0);
	pthread_mutex_init(&j.lock, NULL);
	int failed = run_pool(&j, jobs);
	pthread_mutex_destroy(&j.lock);
	if (failed) {
		if (err)
			*err = j.err;
		vbix_driveby_damage_free(out);
		return j.err.code;
	}
	if ((rc = stat_of(out->f_healthy, nseeds, &out->healthy, err)) ||
	    (rc = stat_of(out->f_damaged, nseeds, &out->damaged, err)) ||
	    (rc = stat_of(out->shift, nseeds, &out->shift_stat, err))) {
		vbix_driveby_damage_free(out);
		return rc;
	}
	out->f_cracked = vbix_model_mode(m, 0)->f_hz;
	out->f_intact = vbix_model_mode(m, 0)->omega_intact / (2 * M_PI);
	out->rel_shift = out->shift_stat.mean / out->healthy.mean;
	const vbix_stat *s = &out->shift_stat;
	out->z = s->n > 1 && s->sd > 0 ? fabs(s->mean) / s->sd : NAN;
	out->detectable = s->n == 0 ? 0 : s->n == 1 ? s->mean < 0 : s->mean < 0 && fabs(s->mean) > 2 * s->sd;
	return VBIX_OK;
}

void vbix_driveby_damage_free(vbix_driveby_damage *d)
{
	free(d->seed);
	free(d->f_healthy);
	d->seed = NULL;
	d->f_healthy = d->f_damaged = d->shift = NULL;
}
