/* The outputs of one case: peaks, contact force, strokes, history rows
 * (solver_out.h). */
#include "solver_out.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

size_t out_rows(long nsteps, size_t every)
{
	if (every == 0)
		every = 1;
	return nsteps < 0 ? 0 : (size_t)nsteps / every + 1;
}

size_t out_bytes(size_t rows, int ncols)
{
	const size_t per_row = sizeof(double) * (size_t)ncols;
	const size_t labels = (size_t)ncols * (sizeof(char[24]) + sizeof(char[12]));
	if (rows > (SIZE_MAX - labels) / per_row)
		return SIZE_MAX;
	return rows * per_row + labels;
}

static void label(vbix_history *h, int c, const char *unit, const char *fmt, int i)
{
	snprintf(h->names[c], sizeof h->names[c], fmt, i);
	snprintf(h->units[c], sizeof h->units[c], "%s", unit);
}

/* Allocates the names and units (and, for a stored history, rows rows). */
static int history_setup(vbix_history *h, int ntmd, int nmodes, int naxles, size_t rows, int stored, int modal)
{
	memset(h, 0, sizeof *h);
	h->ncols = OUT_NCOLS(ntmd, nmodes, naxles);
	h->names = calloc(h->ncols, sizeof *h->names);
	h->units = calloc(h->ncols, sizeof *h->units);
	if (stored)
		h->data = malloc(sizeof(double) * rows * h->ncols);
	if (!h->names || !h->units || (stored && !h->data)) {
		vbix_history_free(h);
		return VBIX_ENOMEM;
	}
	h->cap = stored ? rows : 0;
	int c = 0;
	label(h, c++, "s", "t", 0);
	label(h, c++, "m", "x_v", 0);
	label(h, c++, "m/s", "v_v", 0);
	for (int i = 0; i < VBIX_NPEAK; i++) {
		snprintf(h->names[c], sizeof h->names[c], "%s", vbix_peak_names[i]);
		snprintf(h->units[c++], sizeof h->units[0], "%s", vbix_peak_units[i]);
	}
	label(h, c++, "N", "contact_force", 0);
	for (int i = 0; i < ntmd; i++) {
		label(h, c++, "m", "tmd%d_disp", i + 1);
		label(h, c++, "m", "tmd%d_stroke", i + 1);
	}
	for (int j = 0; j < nmodes; j++)
		label(h, c++, "m", modal ? "q%d" : "mode%d_disp", j + 1);
	for (int a = 0; a < OUT_AXLE_COLS(naxles); a++)
		label(h, c++, "N", "axle%d_force", a + 1);
	return VBIX_OK;
}

/* Prepares the load effects of model m and the envelope env (may be NULL). */
static void loads_open(out_state *o, const vbix_model *m, vbix_envelope *env)
{
	vbix_case_result *res = o->res;
	loads_init(&o->ld, m, env != NULL);
	o->with_loads = 1;
	res->ncracks = o->ld.nsec - 1;
	for (int c = 0; c < res->ncracks; c++)
		res->crack_moment[c] = -INFINITY;
	res->moment_daf = NAN;
	if (!env)
		return;
	o->env = env;
	memset(env, 0, sizeof *env);
	env->n = o->ld.nenv;
	for (int i = 0; i < env->n; i++) {
		env->x[i] = o->ld.ex[i];
		env->m_max[i] = env->v_max[i] = -INFINITY;
		env->m_min[i] = env->v_min[i] = INFINITY;
	}
}

int out_load_count(const out_state *o)
{
	return 2 * (o->ld.nsec + (o->env ? o->ld.nenv : 0));
}

void out_load_values(const out_state *o, const out_sample *s, double *vals)
{
	const loads_forces F = {s->nforce, s->force_x, s->force, s->force_g};
	loads_values(&o->ld, &F, s->q, o->env ? o->ld.nenv : 0, NULL, 0, vals, NULL);
}

/* out_loads_take without the static moment, which ms (N m, NULL: none)
 * holds already. */
static void take_values(out_state *o, out_sample *s, const double *vals, int in_passage, const double *ms)
{
	const loads *ld = &o->ld;
	vbix_case_result *res = o->res;
	s->val[VBIX_MOMENT] = vals[0], s->val[VBIX_SHEAR] = vals[1];
	for (int c = 1; c < ld->nsec; c++)
		if (vals[2 * c] > res->crack_moment[c - 1])
			res->crack_moment[c - 1] = vals[2 * c];
	if (in_passage && s->naxle_force > 0) {
		/* the axles' static loads where they stand: the moment's DAF */
		double m;
		if (ms)
			m = fabs(*ms);
		else {
			const loads_forces A = {s->naxle_force, s->force_x, s->axle_static, s->force_g};
			m = fabs(loads_static_moment(ld->L, &A, ld->xs[0]));
		}
		if (m > res->static_moment)
			res->static_moment = m;
	}
	vbix_envelope *e = o->env;
	if (!e)
		return;
	vals += 2 * ld->nsec;
	for (int i = 0; i < e->n; i++) {
		const double M = vals[2 * i], V = vals[2 * i + 1];
		if (M > e->m_max[i])
			e->m_max[i] = M;
		if (M < e->m_min[i])
			e->m_min[i] = M;
		if (V > e->v_max[i])
			e->v_max[i] = V;
		if (V < e->v_min[i])
			e->v_min[i] = V;
	}
}

void out_loads_take(out_state *o, out_sample *s, const double *vals, int in_passage)
{
	take_values(o, s, vals, in_passage, NULL);
}

void out_static_moment(out_state *o, const loads_forces *A)
{
	const double ms = fabs(loads_static_moment(o->ld.L, A, o->ld.xs[0]));
	if (ms > o->res->static_moment)
		o->res->static_moment = ms;
}

void out_loads(out_state *o, out_sample *s, int in_passage)
{
	/* the static moment in the same pass over the axles as section 0's */
	double vals[OUT_MAXLOADS], ms;
	const int na = in_passage ? s->naxle_force : 0;
	const loads_forces F = {s->nforce, s->force_x, s->force, s->force_g};
	loads_values(&o->ld, &F, s->q, o->env ? o->ld.nenv : 0, s->axle_static, na, vals, &ms);
	take_values(o, s, vals, in_passage, na ? &ms : NULL);
}

void out_section_peak(out_state *o, const loads_forces *F, const double *dq, int c, double t)
{
	vbix_case_result *res = o->res;
	double M, V;
	loads_section(&o->ld, F, dq, c, &M, &V);
	if (c > 0) {
		if (M > res->crack_moment[c - 1])
			res->crack_moment[c - 1] = M;
		return;
	}
	if (fabs(M) > res->passage.v[VBIX_MOMENT])
		res->passage.v[VBIX_MOMENT] = fabs(M), o->peak_t[0][VBIX_MOMENT] = t;
	if (fabs(V) > res->passage.v[VBIX_SHEAR])
		res->passage.v[VBIX_SHEAR] = fabs(V), o->peak_t[0][VBIX_SHEAR] = t;
}

int out_open(out_state *o, vbix_case_result *res, vbix_history *hist, const vbix_history_opts *opts,
	     const vbix_model *m, int ntmd, int nmodes, long nsteps, vbix_error *err)
{
	memset(o, 0, offsetof(out_state, ld)); /* loads_init fills what it uses of the rest */
	memset(res, 0, sizeof *res);
	res->ntmd = ntmd;
	res->min_contact_force = INFINITY;
	res->moment_daf = NAN;
	o->res = res;
	o->every = opts && opts->every > 1 ? opts->every : 1;
	o->sink = opts ? opts->sink : NULL;
	o->ctx = opts ? opts->ctx : NULL;
	o->modal = opts && opts->modal;
	if (m)
		loads_open(o, m, opts ? opts->envelope : NULL);
	if (!hist)
		return VBIX_OK;
	const size_t rows = out_rows(nsteps, o->every);
	const int naxles = m ? vbix_model_axles(m, NULL, NULL) : 1;
	const int ncols = OUT_NCOLS(ntmd, nmodes, naxles);
	if (!o->sink) {
		const size_t limit = opts && opts->max_bytes ? opts->max_bytes : VBIX_HISTORY_MAX_BYTES;
		const size_t need = out_bytes(rows, ncols);
		if (need > limit) {
			memset(hist, 0, sizeof *hist);
			return vbix_fail(err, VBIX_ENOMEM,
					 "time history of %zu rows x %d columns needs %zu bytes, more than the "
					 "limit of "
					 "%zu bytes",
					 rows, ncols, need, limit);
		}
	}
	if (history_setup(hist, ntmd, nmodes, naxles, rows, !o->sink, o->modal))
		return vbix_fail(err, VBIX_ENOMEM, "out of memory for a time history of %zu rows x %d columns",
				 rows, ncols);
	hist->every = o->every;
	o->hist = hist;
	return VBIX_OK;
}

/* The name of the first quantity of s that is not finite, into buf; 0 if
 * every one is finite. */
static int nonfinite_name(const out_sample *s, char *buf, size_t size)
{
	for (int i = 0; i < VBIX_NPEAK; i++)
		if (!isfinite(s->val[i]))
			return snprintf(buf, size, "%s", vbix_peak_names[i]), 1;
	if (!isfinite(s->fc))
		return snprintf(buf, size, "contact_force"), 1;
	for (int i = 0; i < s->ntmd; i++) {
		if (!isfinite(s->tmd_disp[i]))
			return snprintf(buf, size, "tmd%d_disp", i + 1), 1;
		if (!isfinite(s->stroke[i]))
			return snprintf(buf, size, "tmd%d_stroke", i + 1), 1;
	}
	return 0;
}

/* Fills row with the history columns of s (modal: q_j in the mode columns). */
static void fill_row(const out_sample *s, int modal, double *row)
{
	int c = 0;
	row[c++] = s->t, row[c++] = s->x, row[c++] = s->v;
	for (int i = 0; i < VBIX_NPEAK; i++)
		row[c++] = s->val[i];
	row[c++] = s->on_beam || s->fc_defined ? s->fc : 0.0;
	for (int i = 0; i < s->ntmd; i++) {
		row[c++] = s->tmd_disp[i];
		row[c++] = s->stroke[i];
	}
	for (int j = 0; j < s->nmodes; j++)
		row[c++] = modal ? s->q[j] : s->phi_obs[j] * s->q[j];
	for (int a = 0; a < OUT_AXLE_COLS(s->naxles); a++)
		row[c++] = s->axle_force[a];
}

int out_nonfinite(const out_sample *s, long k, vbix_error *err)
{
	char name[24];
	if (!nonfinite_name(s, name, sizeof name))
		snprintf(name, sizeof name, "the state");
	return vbix_fail(err, VBIX_ENUMERIC, "solver: %s is not finite at t = %.6g s (step %ld)", name, s->t, k);
}

int out_history_row(out_state *o, const out_sample *s, vbix_error *err)
{
	vbix_history *h = o->hist;
	if (!o->sink) {
		if (h->nrows >= h->cap)
			return VBIX_OK;
		fill_row(s, o->modal, h->data + h->nrows++ * h->ncols);
		return VBIX_OK;
	}
	fill_row(s, o->modal, o->row);
	int rc = o->sink(o->ctx, h, o->row);
	if (rc) {
		vbix_fail(err, (vbix_status)rc, "the history sink stopped the run at t = %.6g s (row %zu)", s->t,
			  h->nrows);
		return rc;
	}
	h->nrows++;
	return VBIX_OK;
}

int out_close(out_state *o, double weight, vbix_error *err)
{
	vbix_case_result *res = o->res;
	for (int i = 0; i < VBIX_NPEAK; i++) {
		int f = res->free.v[i] > res->passage.v[i];
		res->overall.v[i] = f ? res->free.v[i] : res->passage.v[i];
		res->peak_time[i] = o->peak_t[f][i];
		if (!isfinite(res->passage.v[i]) || !isfinite(res->free.v[i]))
			return vbix_fail(err, VBIX_ENUMERIC, "solver: %s is not finite", vbix_peak_names[i]);
	}
	if (isnan(res->min_contact_force))
		return vbix_fail(err, VBIX_ENUMERIC, "solver: contact_force is not finite");
	if (isinf(res->min_contact_force))
		res->min_contact_force = weight; /* never on the span */
	if (res->static_moment > 0)
		res->moment_daf = res->passage.v[VBIX_MOMENT] / res->static_moment;
	return VBIX_OK;
}
