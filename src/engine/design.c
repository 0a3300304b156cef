/* Damage-tolerant TMD design (docs/physics.md §14): the worst peak of one
 * response over a set of scenarios (crack depths x speeds x road seeds) as a
 * function of the design (nu, zeta_z, beta), minimised by a grid and then a
 * bounded compass search. Each batch of designs is one sweep (sweep.c) over
 * design axes (tmd.nu, tmd.damping, tmd.spread) and scenario axes
 * (crack.depth, vehicle.v0, road.seed), so it runs on every core and its
 * results do not depend on the thread count. */
#include "vbix.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const vbix_phase_names[] = {"passage", "free", "overall", NULL};
const char *const vbix_objective_names[] = {"peak", "control", NULL};

enum { NU, ZETA, BETA, NVAR };
static const char *const var_keys[NVAR] = {"tmd.nu", "tmd.damping", "tmd.spread"};
static const char *const var_opts[NVAR] = {"nu", "zeta", "beta"};

#define DELTA_MAX_LIMIT 0.9
#define MAX_ITER_LIMIT 1000
#define MAX_POLL (2 * NVAR)

typedef struct {
	double x[NVAR];
} design;

/* A design evaluated: its peaks in every scenario and their summary. */
typedef struct {
	design d;
	double *with, *without; /* nscen each, the response peak with and without the TMDs */
	vbix_design_point pt;
} evaluated;

typedef struct {
	const vbix_params *base;
	const vbix_design_opts *o;
	int nvar;       /* NU, ZETA; and BETA with several TMDs */
	int searched[NVAR];
	vbix_sweep_axis scen[3]; /* crack.depth, then vehicle.v0 and road.seed when varied */
	int nscen_axes;
	size_t nscen;
	evaluated *done;
	int ndone, capdone;
	long runs;
} search;

/* What a batch's rows report back to it (row_done runs under the sweep's lock). */
typedef struct {
	search *S;
	evaluated **slot; /* by design cell of the batch's axes, NULL where no design */
	vbix_status status;
	char msg[320];
} batch;

static const vbix_peaks *phase_peaks(const vbix_case_result *c, int phase)
{
	return phase == VBIX_PHASE_PASSAGE ? &c->passage : phase == VBIX_PHASE_FREE ? &c->free : &c->overall;
}

static int row_done(void *ctx, const vbix_sweep_row *row)
{
	batch *B = ctx;
	const search *S = B->S;
	if (row->status != VBIX_OK || !row->result.has_tmd) {
		B->status = row->status != VBIX_OK ? row->status : VBIX_EINPUT;
		snprintf(B->msg, sizeof B->msg, "%s", row->status != VBIX_OK ? row->msg : "the case has no TMD");
		return 1;
	}
	evaluated *e = B->slot[row->index / S->nscen];
	size_t s = row->index % S->nscen;
	e->with[s] = phase_peaks(&row->result.tmd, S->o->phase)->v[S->o->response];
	e->without[s] = phase_peaks(&row->result.no_tmd, S->o->phase)->v[S->o->response];
	return 0;
}

static int progress(void *ctx, size_t done, size_t total)
{
	const batch *B = ctx;
	return B->S->o->progress(B->S->o->ctx, done, total);
}

/* The scenario s as indices on the scenario axes (depth, speed, seed). */
static void scenario_at(const search *S, size_t s, int idx[3])
{
	idx[0] = idx[1] = idx[2] = 0;
	for (int a = S->nscen_axes - 1; a >= 0; a--) {
		idx[a] = (int)(s % (size_t)S->scen[a].n);
		s /= (size_t)S->scen[a].n;
	}
}

static double control_pct(double without, double with)
{
	return without > 0 ? 100.0 * (without - with) / without : 0.0;
}

static double scenario_value(const search *S, const char *key, const int idx[3], double base_value)
{
	for (int a = 0; a < S->nscen_axes; a++)
		if (!strcmp(S->scen[a].key, key))
			return S->scen[a].values[idx[a]];
	return base_value;
}

static const vbix_design_axis *var_axis(const vbix_design_opts *o, int v)
{
	return v == NU ? &o->nu : v == ZETA ? &o->zeta : &o->beta;
}

/* Fills e->pt from its peaks. */
static void summarise(const search *S, evaluated *e)
{
	vbix_design_point *p = &e->pt;
	memset(p, 0, sizeof *p);
	p->nu = e->d.x[NU];
	p->zeta = e->d.x[ZETA];
	p->beta = e->d.x[BETA];
	p->worst = p->intact = -INFINITY;
	p->control_min = p->control_intact = INFINITY;
	size_t worst = 0;
	for (size_t s = 0; s < S->nscen; s++) {
		int idx[3];
		scenario_at(S, s, idx);
		double c = control_pct(e->without[s], e->with[s]);
		if (e->with[s] > p->worst) {
			p->worst = e->with[s];
			worst = s;
		}
		p->control_min = fmin(p->control_min, c);
		if (idx[0] == 0) {
			p->intact = fmax(p->intact, e->with[s]);
			p->control_intact = fmin(p->control_intact, c);
		}
	}
	int idx[3];
	scenario_at(S, worst, idx);
	p->worst_depth = S->scen[0].values[idx[0]];
	p->worst_speed = scenario_value(S, "vehicle.v0", idx, S->base->v0);
	p->worst_seed = (int)scenario_value(S, "road.seed", idx, S->base->road_seed);
	p->control_at_worst = control_pct(e->without[worst], e->with[worst]);
	p->objective = S->o->objective == VBIX_OBJECTIVE_CONTROL ? 1 - p->control_min / 100 : p->worst;
	for (int v = 0; v < NVAR; v++) {
		const vbix_design_axis *ax = var_axis(S->o, v);
		if (S->searched[v] && (e->d.x[v] <= ax->lo || e->d.x[v] >= ax->hi))
			p->on_bound = 1;
	}
}

static evaluated *find_done(const search *S, const design *d)
{
	for (int i = 0; i < S->ndone; i++)
		if (!memcmp(S->done[i].d.x, d->x, sizeof d->x))
			return &S->done[i];
	return NULL;
}

static int sort_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static int value_index(const vbix_sweep_axis *a, double x)
{
	for (int i = 0; i < a->n; i++)
		if (a->values[i] == x)
			return i;
	return -1;
}

/* Runs the designs d[0 .. nd) (none evaluated yet, no two equal) in one
 * sweep; their entries are S->done[first .. first + nd). */
static int run_batch(search *S, const design *d, int nd, int first, vbix_error *err)
{
	vbix_sweep_axis axes[NVAR + 3];
	double *vals = malloc(sizeof(double) * (size_t)nd * NVAR);
	size_t *index = NULL;
	evaluated **slot = NULL;
	int rc = VBIX_OK;
	if (!vals)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	/* one design axis per variable, holding the distinct values of the batch */
	size_t cells = 1;
	for (int v = 0; v < S->nvar; v++) {
		double *col = vals + (size_t)v * nd;
		int n = 0;
		for (int i = 0; i < nd; i++)
			col[n++] = d[i].x[v];
		qsort(col, (size_t)n, sizeof *col, sort_double);
		int u = 0;
		for (int i = 0; i < n; i++)
			if (u == 0 || col[i] != col[u - 1])
				col[u++] = col[i];
		snprintf(axes[v].key, sizeof axes[v].key, "%s", var_keys[v]);
		axes[v].n = u;
		axes[v].values = col;
		cells *= (size_t)u;
	}
	for (int a = 0; a < S->nscen_axes; a++)
		axes[S->nvar + a] = S->scen[a];
	if (cells * S->nscen > VBIX_SWEEP_MAX_ROWS && nd > 1) {
		/* too many cells for one sweep: halve the batch */
		free(vals);
		int half = nd / 2;
		rc = run_batch(S, d, half, first, err);
		return rc ? rc : run_batch(S, d + half, nd - half, first + half, err);
	}
	index = malloc(sizeof *index * (size_t)nd * S->nscen);
	slot = calloc(cells, sizeof *slot);
	if (!index || !slot) {
		rc = vbix_fail(err, VBIX_ENOMEM, "out of memory");
		goto done;
	}
	for (int i = 0; i < nd; i++) {
		size_t cell = 0;
		for (int v = 0; v < S->nvar; v++)
			cell = cell * (size_t)axes[v].n + (size_t)value_index(&axes[v], d[i].x[v]);
		slot[cell] = &S->done[first + i];
		for (size_t s = 0; s < S->nscen; s++)
			index[(size_t)i * S->nscen + s] = cell * S->nscen + s;
	}
	batch B = {.S = S, .slot = slot};
	vbix_sweep_opts so = {.jobs = S->o->jobs,
			      .index = index,
			      .nindex = (size_t)nd * S->nscen,
			      .row_done = row_done,
			      .progress = S->o->progress ? progress : NULL,
			      .ctx = &B};
	rc = vbix_sweep_run(S->base, axes, S->nvar + S->nscen_axes, &so, NULL, NULL, err);
	S->runs += (long)so.nindex;
	if (B.status != VBIX_OK)
		rc = vbix_fail(err, B.status, "%s", B.msg);
	for (int i = 0; !rc && i < nd; i++)
		summarise(S, &S->done[first + i]);
done:
	free(slot);
	free(index);
	free(vals);
	return rc;
}

/* Evaluates the designs d[0 .. nd) not evaluated before; out[i] is design
 * i's entry (valid until the next call). */
static int evaluate(search *S, const design *d, int nd, evaluated **out, vbix_error *err)
{
	design *todo = malloc(sizeof *todo * (size_t)(nd > 0 ? nd : 1));
	if (!todo)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	int ntodo = 0;
	for (int i = 0; i < nd; i++) {
		int dup = find_done(S, &d[i]) != NULL;
		for (int j = 0; j < ntodo && !dup; j++)
			dup = !memcmp(todo[j].x, d[i].x, sizeof d[i].x);
		if (!dup)
			todo[ntodo++] = d[i];
	}
	int rc = VBIX_OK;
	if (S->ndone + ntodo > S->capdone) {
		int cap = 2 * (S->ndone + ntodo);
		evaluated *grown = realloc(S->done, sizeof *grown * (size_t)cap);
		if (!grown)
			rc = vbix_fail(err, VBIX_ENOMEM, "out of memory");
		else {
			S->done = grown;
			S->capdone = cap;
		}
	}
	const int first = S->ndone;
	for (int i = 0; !rc && i < ntodo; i++) {
		evaluated *e = &S->done[first + i];
		memset(e, 0, sizeof *e);
		e->d = todo[i];
		e->with = malloc(sizeof(double) * 2 * S->nscen);
		if (!e->with) {
			rc = vbix_fail(err, VBIX_ENOMEM, "out of memory");
			break;
		}
		e->without = e->with + S->nscen;
		S->ndone++;
	}
	if (!rc && ntodo)
		rc = run_batch(S, todo, ntodo, first, err);
	free(todo);
	for (int i = 0; !rc && i < nd; i++)
		out[i] = find_done(S, &d[i]);
	return rc;
}

static double axis_value(const vbix_design_axis *a, int i)
{
	return a->n > 1 ? a->lo + (a->hi - a->lo) * i / (a->n - 1) : a->lo;
}

/* The grid over the searched variables; *best its lowest worst peak (the
 * first of equals in grid order). */
static int grid_stage(search *S, const design *fixed, evaluated **best, vbix_error *err)
{
	int n[NVAR];
	size_t total = 1;
	for (int v = 0; v < NVAR; v++) {
		n[v] = S->searched[v] ? var_axis(S->o, v)->n : 1;
		total *= (size_t)n[v];
	}
	design *d = malloc(sizeof *d * total);
	evaluated **out = malloc(sizeof *out * total);
	int rc = !d || !out ? vbix_fail(err, VBIX_ENOMEM, "out of memory") : VBIX_OK;
	for (size_t k = 0; !rc && k < total; k++) {
		size_t rest = k;
		d[k] = *fixed;
		for (int v = NVAR - 1; v >= 0; v--) {
			if (S->searched[v])
				d[k].x[v] = axis_value(var_axis(S->o, v), (int)(rest % (size_t)n[v]));
			rest /= (size_t)n[v];
		}
	}
	if (!rc)
		rc = evaluate(S, d, (int)total, out, err);
	if (!rc) {
		*best = out[0];
		for (size_t k = 1; k < total; k++)
			if (out[k]->pt.objective < (*best)->pt.objective)
				*best = out[k];
	}
	free(out);
	free(d);
	return rc;
}

/* Compass search from x: poll x +/- step along each searched variable
 * (clamped to its grid's range), move to the best poll that lowers the worst
 * peak, else halve the steps; stop when every step is below its tolerance. */
static int compass(search *S, design x, vbix_design_result *res, vbix_error *err)
{
	const double tol[NVAR] = {S->o->tol_nu, S->o->tol_zeta, S->o->tol_beta};
	double step[NVAR] = {0};
	design here = x;
	for (int v = 0; v < NVAR; v++)
		if (S->searched[v]) {
			const vbix_design_axis *a = var_axis(S->o, v);
			step[v] = 0.5 * (a->hi - a->lo) / (a->n - 1);
		}
	res->iterations = 0;
	while (res->iterations < S->o->max_iter) {
		int small = 1;
		for (int v = 0; v < NVAR; v++)
			small &= !S->searched[v] || step[v] < tol[v];
		if (small)
			break;
		design poll[MAX_POLL];
		evaluated *got[MAX_POLL];
		int np = 0;
		for (int v = 0; v < NVAR; v++) {
			if (!S->searched[v])
				continue;
			const vbix_design_axis *a = var_axis(S->o, v);
			for (int sgn = -1; sgn <= 1; sgn += 2) {
				design y = here;
				y.x[v] = fmin(a->hi, fmax(a->lo, here.x[v] + sgn * step[v]));
				if (y.x[v] != here.x[v])
					poll[np++] = y;
			}
		}
		int rc = evaluate(S, poll, np, got, err);
		if (rc)
			return rc;
		const evaluated *cur = find_done(S, &here);
		int best = -1;
		for (int i = 0; i < np; i++)
			if (got[i]->pt.objective < (best < 0 ? cur->pt.objective : got[best]->pt.objective))
				best = i;
		res->iterations++;
		if (best >= 0)
			here = poll[best];
		else
			for (int v = 0; v < NVAR; v++)
				step[v] *= 0.5;
	}
	res->robust = find_done(S, &here)->pt;
	return VBIX_OK;
}

/* The nominal design of base: its rule's nu (or tmd.nu), its damping rule's
 * zeta (or the number) and its spread. */
static design nominal_design(const vbix_params *p)
{
	design d;
	d.x[NU] = isnan(p->tmd_nu) ? vbix_tmd_nu(p->tmd_rule, p->tmd_mu, p->zeta) : p->tmd_nu;
	d.x[ZETA] = p->tmd_damping == VBIX_TMDDAMP_VALUE ? p->tmd_zeta_value : vbix_tmd_zeta(p->tmd_damping, p->tmd_mu);
	d.x[BETA] = p->tmd_spread;
	return d;
}

void vbix_design_defaults(vbix_design_opts *o)
{
	memset(o, 0, sizeof *o);
	o->response = VBIX_BRIDGE_ACC;
	o->phase = VBIX_PHASE_OVERALL;
	o->delta_max = 0.35;
	o->ndepth = 8;
	o->nu = (vbix_design_axis){0.5, 1.1, 13};
	o->zeta = (vbix_design_axis){0.02, 0.98, 9};
	o->beta = (vbix_design_axis){0.0, 0.3, 4};
	o->tol_nu = o->tol_zeta = o->tol_beta = 1e-3;
	o->max_iter = 40;
}

static int check_axis(const vbix_design_axis *a, const char *name, double lo, double hi, int lo_open, int hi_open,
		      vbix_error *err)
{
	int ok_lo = lo_open ? a->lo > lo : a->lo >= lo, ok_hi = hi_open ? a->hi < hi : a->hi <= hi;
	if (!(isfinite(a->lo) && isfinite(a->hi) && ok_lo && ok_hi && a->lo <= a->hi))
		return vbix_fail(err, VBIX_EINPUT, "%s = %g..%g: allowed %s%g, %g%s with low <= high", name,
				 a->lo, a->hi, lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
	if (a->n < 1 || a->n > VBIX_DESIGN_MAX_GRID || (a->n == 1) != (a->lo == a->hi))
		return vbix_fail(err, VBIX_EINPUT,
				 "%s: %d grid values over %g..%g: allowed 2..%d over a range, or 1 when "
				 "low = high",
				 name, a->n, a->lo, a->hi, VBIX_DESIGN_MAX_GRID);
	return VBIX_OK;
}

static int check_opts(const vbix_design_opts *o, int several, vbix_error *err)
{
	if (o->response < 0 || o->response >= VBIX_NPEAK)
		return vbix_fail(err, VBIX_EINPUT, "response %d: allowed 0..%d (bridge_disp .. shear)",
				 o->response, VBIX_NPEAK - 1);
	if (o->phase < 0 || o->phase > VBIX_PHASE_OVERALL)
		return vbix_fail(err, VBIX_EINPUT, "phase %d: allowed passage, free or overall", o->phase);
	if (o->objective != VBIX_OBJECTIVE_PEAK && o->objective != VBIX_OBJECTIVE_CONTROL)
		return vbix_fail(err, VBIX_EINPUT, "objective %d: allowed peak or control", o->objective);
	if (!(o->delta_max > 0 && o->delta_max <= DELTA_MAX_LIMIT))
		return vbix_fail(err, VBIX_EINPUT, "delta_max = %g: allowed (0, %g] (crack depth ratio c/h)",
				 o->delta_max, DELTA_MAX_LIMIT);
	if (o->ndepth < 2 || o->ndepth > VBIX_DESIGN_MAX_DEPTHS)
		return vbix_fail(err, VBIX_EINPUT, "depths = %d: allowed 2..%d (0 to delta_max evenly)",
				 o->ndepth, VBIX_DESIGN_MAX_DEPTHS);
	if (o->nspeed < 0 || o->nspeed > VBIX_DESIGN_MAX_SPEEDS)
		return vbix_fail(err, VBIX_EINPUT, "speeds: %d given, allowed 0..%d", o->nspeed,
				 VBIX_DESIGN_MAX_SPEEDS);
	for (int i = 0; i < o->nspeed; i++)
		if (!(o->speed[i] > 0 && isfinite(o->speed[i])))
			return vbix_fail(err, VBIX_EINPUT, "speed %d = %g m/s: allowed a finite speed > 0 m/s",
					 i + 1, o->speed[i]);
	if (o->nseed < 0 || o->nseed > VBIX_DESIGN_MAX_SEEDS)
		return vbix_fail(err, VBIX_EINPUT, "seeds = %d: allowed 0..%d", o->nseed,
				 VBIX_DESIGN_MAX_SEEDS);
	int rc = check_axis(&o->nu, "nu", 0, 2, 1, 0, err);
	if (!rc)
		rc = check_axis(&o->zeta, "zeta", 0, 1, 0, 1, err);
	if (!rc && several)
		rc = check_axis(&o->beta, "beta", 0, 1, 0, 0, err);
	if (rc)
		return rc;
	const double tol[NVAR] = {o->tol_nu, o->tol_zeta, o->tol_beta};
	for (int v = 0; v < NVAR; v++)
		if (!(tol[v] > 0 && tol[v] < 1))
			return vbix_fail(err, VBIX_EINPUT, "tolerance of %s = %g: allowed (0, 1)", var_opts[v],
					 tol[v]);
	if (o->max_iter < 0 || o->max_iter > MAX_ITER_LIMIT)
		return vbix_fail(err, VBIX_EINPUT, "max_iter = %d: allowed 0..%d", o->max_iter,
				 MAX_ITER_LIMIT);
	return VBIX_OK;
}

/* What the base case must be for a design: valid with the deepest crack,
 * TMDs whose k and c come from the design, tuned to the intact beam. */
static int check_base(const vbix_params *base, const vbix_design_opts *o, vbix_error *err)
{
	vbix_params p = *base;
	p.crack[0].depth = o->delta_max;
	int rc = vbix_params_validate(&p, err);
	if (rc)
		return rc;
	if (p.tmd_count < 1 || !(p.tmd_mu > 0 || !isnan(p.tmd[0].mass)))
		return vbix_fail(err, VBIX_EINPUT, "no TMD to design (tmd.count = %d, tmd.mu = %g)",
				 p.tmd_count, p.tmd_mu);
	for (int i = 0; i < p.tmd_count; i++)
		if (!isnan(p.tmd[i].k) || !isnan(p.tmd[i].c)) {
			char key[24];
			if (i)
				snprintf(key, sizeof key, "tmd%d.%c", i + 1, isnan(p.tmd[i].k) ? 'c' : 'k');
			else
				snprintf(key, sizeof key, "tmd.%c", isnan(p.tmd[i].k) ? 'c' : 'k');
			return vbix_fail(err, VBIX_EINPUT,
					 "%s is given (%g); the design chooses every TMD's k and c (set it "
					 "to auto)",
					 key, isnan(p.tmd[i].k) ? p.tmd[i].c : p.tmd[i].k);
		}
	if (p.tmd_tune_to == VBIX_TUNE_TO_DAMAGED)
		return vbix_fail(err, VBIX_EINPUT,
				 "tmd.tune_to = damaged re-tunes the TMD at every crack depth; a robust "
				 "design is one TMD for all of them (set tmd.tune_to = intact)");
	const int rough = p.road_class != 0 || p.road_gd > 0;
	if (o->nseed > 1 && (!rough || p.road_file[0]))
		return vbix_fail(err, VBIX_EINPUT,
				 "seeds = %d: road seeds need a generated rough road (road.class or "
				 "road.gd; no road.file)",
				 o->nseed);
	return VBIX_OK;
}

/* The scenario axes: crack depths, and speeds and seeds when varied. */
static int scenario_axes(search *S, vbix_error *err)
{
	const vbix_design_opts *o = S->o;
	int counts[3] = {o->ndepth, o->nspeed, o->nseed > 1 ? o->nseed : 0};
	const char *keys[3] = {"crack.depth", "vehicle.v0", "road.seed"};
	S->nscen = 1;
	for (int a = 0; a < 3; a++) {
		if (!counts[a])
			continue;
		vbix_sweep_axis *ax = &S->scen[S->nscen_axes++];
		snprintf(ax->key, sizeof ax->key, "%s", keys[a]);
		ax->n = counts[a];
		ax->values = malloc(sizeof(double) * (size_t)ax->n);
		if (!ax->values)
			return vbix_fail(err, VBIX_ENOMEM, "out of memory");
		for (int i = 0; i < ax->n; i++)
			ax->values[i] = a == 0 ? o->delta_max * i / (o->ndepth - 1)
				      : a == 1 ? o->speed[i]
					       : (double)S->base->road_seed + i;
		S->nscen *= (size_t)ax->n;
	}
	if (S->nscen > VBIX_SWEEP_MAX_ROWS)
		return vbix_fail(err, VBIX_EINPUT, "%zu scenarios (depths x speeds x seeds), more than %d",
				 S->nscen, VBIX_SWEEP_MAX_ROWS);
	if (S->scen[S->nscen_axes - 1].key[0] == 'r' && S->base->road_seed + o->nseed - 1.0 > 2147483647.0)
		return vbix_fail(err, VBIX_EINPUT, "seeds = %d from road.seed = %d pass the largest seed",
				 o->nseed, S->base->road_seed);
	return VBIX_OK;
}

/* The table over crack depth of the nominal and the robust design. */
static void depth_table(const search *S, const evaluated *nom, const evaluated *rob, vbix_design_result *res)
{
	res->ndepth = S->o->ndepth;
	for (int i = 0; i < res->ndepth; i++) {
		vbix_design_row *r = &res->depth[i];
		r->depth = S->scen[0].values[i];
		r->no_tmd = r->nominal = r->robust = -INFINITY;
		r->control_nominal = r->control_robust = INFINITY;
	}
	for (size_t s = 0; s < S->nscen; s++) {
		int idx[3];
		scenario_at(S, s, idx);
		vbix_design_row *r = &res->depth[idx[0]];
		r->no_tmd = fmax(r->no_tmd, nom->without[s]);
		r->nominal = fmax(r->nominal, nom->with[s]);
		r->robust = fmax(r->robust, rob->with[s]);
		r->control_nominal = fmin(r->control_nominal, control_pct(nom->without[s], nom->with[s]));
		r->control_robust = fmin(r->control_robust, control_pct(rob->without[s], rob->with[s]));
	}
}

int vbix_design(const vbix_params *base, const vbix_design_opts *opts, vbix_design_result *res, vbix_error *err)
{
	vbix_design_opts defaults;
	vbix_design_defaults(&defaults);
	const vbix_design_opts *o = opts ? opts : &defaults;
	memset(res, 0, sizeof *res);
	const int several = base->tmd_count > 1;
	int rc = check_opts(o, several, err);
	if (!rc)
		rc = check_base(base, o, err);
	if (rc)
		return rc;
	search S = {.base = base, .o = o, .nvar = several ? 3 : 2};
	S.searched[NU] = o->nu.n > 1;
	S.searched[ZETA] = o->zeta.n > 1;
	S.searched[BETA] = several && o->beta.n > 1;
	res->searched_beta = S.searched[BETA];
	rc = scenario_axes(&S, err);
	size_t grid = 1;
	for (int v = 0; v < NVAR; v++)
		grid *= S.searched[v] ? (size_t)var_axis(o, v)->n : 1;
	if (!rc && grid * S.nscen > VBIX_SWEEP_MAX_ROWS)
		rc = vbix_fail(err, VBIX_EINPUT,
			       "the grid's %zu designs x %zu scenarios are %zu runs, more than %d; use "
			       "fewer grid values, depths, speeds or seeds",
			       grid, S.nscen, grid * S.nscen, VBIX_SWEEP_MAX_ROWS);
	/* the fixed variables: the grid's single value, beta without a spread */
	design fixed = nominal_design(base), nominal = fixed;
	fixed.x[NU] = o->nu.lo;
	fixed.x[ZETA] = o->zeta.lo;
	fixed.x[BETA] = several ? o->beta.lo : 0.0;
	evaluated *e = NULL;
	if (!rc)
		rc = evaluate(&S, &nominal, 1, &e, err);
	if (!rc) {
		res->nominal = e->pt;
		rc = grid_stage(&S, &fixed, &e, err);
	}
	if (!rc) {
		/* the search starts from the better of the grid's best and the
		 * nominal design (when inside the grid's box: the fixed variables equal), so the robust design
		 * is never worse than the nominal one */
		res->grid_best = e->pt;
		const evaluated *nom = find_done(&S, &nominal);
		int inside = 1;
		for (int v = 0; v < NVAR; v++)
			inside &= S.searched[v] ? nominal.x[v] >= var_axis(o, v)->lo && nominal.x[v] <= var_axis(o, v)->hi
					       : nominal.x[v] == fixed.x[v];
		rc = compass(&S, inside && nom->pt.objective < e->pt.objective ? nominal : e->d, res, err);
	}
	if (!rc) {
		design r = {{res->robust.nu, res->robust.zeta, res->robust.beta}};
		depth_table(&S, find_done(&S, &nominal), find_done(&S, &r), res);
		res->designs = S.ndone;
		res->runs = S.runs;
	}
	for (int i = 0; i < S.ndone; i++)
		free(S.done[i].with);
	free(S.done);
	for (int a = 0; a < S.nscen_axes; a++)
		vbix_sweep_axis_free(&S.scen[a]);
	return rc;
}

#define PT(n, u, l, d, t)                                         \
	{                                                         \
		#n, u, l, d, t, offsetof(vbix_design_point, n), 0 \
	}
static const vbix_field point_fields[] = {
	PT(nu, "", "tuning ratio", "omega_z / omega_1 of the intact beam (the centre one with a spread)",
	   VBIX_FIELD_REAL),
	PT(zeta, "", "TMD damping ratio", "damping ratio of each TMD", VBIX_FIELD_REAL),
	PT(beta, "", "frequency spread", "tmd.spread beta of several TMDs", VBIX_FIELD_REAL),
	PT(objective, NULL, "objective",
	   "what the search minimised: the worst peak, or 1 - lowest control / 100 (objective control)",
	   VBIX_FIELD_REAL),
	PT(worst, NULL, "worst peak", "the largest peak with the TMDs over the scenarios", VBIX_FIELD_REAL),
	PT(worst_depth, "", "worst depth", "crack depth ratio of the worst scenario", VBIX_FIELD_REAL),
	PT(worst_speed, "m/s", "worst speed", "vehicle speed of the worst scenario", VBIX_FIELD_REAL),
	PT(worst_seed, "", "worst seed", "road seed of the worst scenario", VBIX_FIELD_INT),
	PT(control_at_worst, "%", "control at worst", "control of the peak in the worst scenario",
	   VBIX_FIELD_REAL),
	PT(control_min, "%", "lowest control", "the lowest control of the peak over the scenarios",
	   VBIX_FIELD_REAL),
	PT(intact, NULL, "intact peak", "the largest peak with the TMDs on the intact beam", VBIX_FIELD_REAL),
	PT(control_intact, "%", "intact control", "the lowest control of the peak on the intact beam",
	   VBIX_FIELD_REAL),
	PT(on_bound, "", "on bound", "a searched variable ends on the edge of its grid (widen it)",
	   VBIX_FIELD_BOOL),
};

#define ROW(n, u, l, d)                                                     \
	{                                                                   \
		#n, u, l, d, VBIX_FIELD_REAL, offsetof(vbix_design_row, n), 0 \
	}
static const vbix_field row_fields[] = {
	ROW(depth, "", "crack depth", "crack depth ratio c/h"),
	ROW(no_tmd, NULL, "no TMD", "the largest peak without TMD over the speeds and seeds"),
	ROW(nominal, NULL, "nominal", "the largest peak with the nominal design"),
	ROW(robust, NULL, "robust", "the largest peak with the robust design"),
	ROW(control_nominal, "%", "nominal control", "the lowest control of the nominal design"),
	ROW(control_robust, "%", "robust control", "the lowest control of the robust design"),
};

const vbix_schema vbix_schema_design_point = {"design", "vbix_design_point", point_fields,
					      (int)(sizeof point_fields / sizeof point_fields[0])};
const vbix_schema vbix_schema_design_row = {"depths", "vbix_design_row", row_fields,
					    (int)(sizeof row_fields / sizeof row_fields[0])};
