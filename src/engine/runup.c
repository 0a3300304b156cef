/* The vehicle's arrival on a rough road (docs/physics.md §10.1): its state
 * at x0 after the run-up, a property of the model (the vehicle, the road
 * and v0) that both cases, with and without TMDs, start from. Computed
 * once in vbix_model_new. */
#include <math.h>
#include <string.h>

#include "dense.h"
#include "hot.h"
#include "model_internal.h"

/* steps per period of the vehicle and the road in the run-up */
#define STEPS_PER_PERIOD_RUNUP 32.0

/* The run-up's Newmark step as one update of the vehicle's state: the
 * increment of its displacements over a step,
 * ds = Ps s + Pd s' + Pa s'' + sum over the axles of Pf_i (k_i r_i + c_i r_i'),
 * Ps = -E^-1 Kt, Pd = E^-1 (a2 M + Ct), Pa = E^-1 M, Pf_i = E^-1's column
 * of the axle's DOF (Kt, Ct with the tyres' springs and dashpots, the road
 * r_i under axle i at the step's end), then s'' and s' from ds as Newmark
 * has them. Column by column (each nv rows padded with zeros to the ng
 * groups of 4), for the four-rows-at-a-time products. */
typedef struct {
	int nv, ng, na;
	int axle[VEHICLE_MAX_AXLES]; /* the axles with a tyre (index into the vehicle's) */
	double P[3 * VEHICLE_MAX_DOF + VEHICLE_MAX_AXLES][VEHICLE_MAX_DOF];
} runup_map;

/* The state s, s', s'' (the vehicle's DOFs, rows padded to 4 with zeros). */
typedef struct {
	double s[VEHICLE_MAX_DOF], sd[VEHICLE_MAX_DOF], sa[VEHICLE_MAX_DOF];
} runup_state;

_Static_assert(VEHICLE_MAX_DOF % 4 == 0 && VEHICLE_MAX_DOF <= 8, "the run-up's rows are at most two groups of 4");

/* The update of a run-up step dt (s) for vehicle v; 0 on success. */
static int runup_map_make(const vehicle_desc *v, int nv, double dt, runup_map *rm)
{
	const double a0 = 4 / (dt * dt), a1 = 2 / dt, a2 = 4 / dt;
	double E[VEHICLE_MAX_DOF][VEHICLE_MAX_DOF] = {{0}}, Ei[VEHICLE_MAX_DOF][VEHICLE_MAX_DOF], Kt[VEHICLE_MAX_DOF][VEHICLE_MAX_DOF],
	       Ct[VEHICLE_MAX_DOF][VEHICLE_MAX_DOF];
	memset(rm, 0, sizeof *rm);
	rm->nv = nv, rm->ng = (nv + 3) / 4;
	memcpy(Kt, v->K, sizeof Kt);
	memcpy(Ct, v->C, sizeof Ct);
	for (int i = 0; i < v->naxles; i++) {
		const vehicle_axle *ax = &v->axle[i];
		if (ax->dof < 0)
			continue;
		Kt[ax->dof][ax->dof] += ax->k, Ct[ax->dof][ax->dof] += ax->c;
		rm->axle[rm->na++] = i;
	}
	for (int i = 0; i < nv; i++)
		for (int j = 0; j < nv; j++)
			E[i][j] = Kt[i][j] + a1 * Ct[i][j] + a0 * v->M[i][j];
	if (dense_invert(nv, VEHICLE_MAX_DOF, &E[0][0], &Ei[0][0], VEHICLE_MAX_DOF))
		return 1;
	for (int i = 0; i < nv; i++)
		for (int j = 0; j < nv; j++) {
			double ps = 0.0, pd = 0.0, pa = 0.0;
			for (int k = 0; k < nv; k++) {
				ps -= Ei[i][k] * Kt[k][j];
				pd += Ei[i][k] * (a2 * v->M[k][j] + Ct[k][j]);
				pa += Ei[i][k] * v->M[k][j];
			}
			rm->P[j][i] = ps, rm->P[nv + j][i] = pd, rm->P[2 * nv + j][i] = pa;
		}
	for (int a = 0; a < rm->na; a++)
		for (int i = 0; i < nv; i++)
			rm->P[3 * nv + a][i] = Ei[i][v->axle[rm->axle[a]].dof];
	return 0;
}

/* Steps 1..steps of the run-up from x_start (m) at v0 (m/s), dt (s) apart,
 * on st; ng groups of 4 rows, fixed at compile time. */
static inline __attribute__((always_inline)) void runup_steps_g(const runup_map *restrict rm, const vbix_model *m,
							       double x_start, double dt, long steps,
							       runup_state *restrict st, const int ng)
{
	const vehicle_desc *v = &m->veh;
	const double v0 = m->p.v0, dx = v0 * dt, a0 = 4 / (dt * dt), a2 = 4 / dt, h = 0.5 * dt;
	const int nv = rm->nv, na = rm->na;
	const double(*P)[VEHICLE_MAX_DOF] = rm->P;
	const road_grid *rg = road_grid_of(m->road);
	for (long k = 1; k <= steps; k++) {
		const double x = x_start + dx * (double)k;
		v4 ds[2] = {{0.0}, {0.0}};
		for (int a = 0; a < na; a++) {
			const vehicle_axle *ax = &v->axle[rm->axle[a]];
			double r, drdx;
			if (!road_grid_at(rg, x - ax->d, &r, &drdx))
				road_at(m->road, x - ax->d, &r, &drdx);
			const v4 f = (v4){0.0} + (ax->k * r + ax->c * (v0 * drdx));
			for (int g = 0; g < ng; g++)
				ds[g] += *(const v4u *)(P[3 * nv + a] + 4 * g) * f;
		}
		for (int j = 0; j < nv; j++) {
			const v4 sj = (v4){0.0} + st->s[j], vj = (v4){0.0} + st->sd[j], aj = (v4){0.0} + st->sa[j];
			for (int g = 0; g < ng; g++)
				ds[g] += *(const v4u *)(P[j] + 4 * g) * sj + *(const v4u *)(P[nv + j] + 4 * g) * vj +
					 *(const v4u *)(P[2 * nv + j] + 4 * g) * aj;
		}
		for (int g = 0; g < ng; g++) {
			v4u *s = (v4u *)(st->s + 4 * g), *sd = (v4u *)(st->sd + 4 * g), *sa = (v4u *)(st->sa + 4 * g);
			const v4 an = a0 * ds[g] - a2 * *sd - *sa;
			*sd += h * (*sa + an);
			*sa = an;
			*s += ds[g];
		}
	}
}

SOLVER_HOT static void runup_steps(const runup_map *rm, const vbix_model *m, double x_start, double dt, long steps,
				   runup_state *st)
{
	if (rm->ng == 1)
		runup_steps_g(rm, m, x_start, dt, steps, st, 1);
	else
		runup_steps_g(rm, m, x_start, dt, steps, st, 2);
}

/* The vehicle before t = 0 on a rough road (docs/physics.md §10.1): at
 * rest in static equilibrium on the road where the run-up starts, then
 * driven at v0 over the run-up on rigid ground with a step of its own (32
 * per period of the vehicle's highest frequency and of the road's n_max v),
 * so that it arrives at x0 in a steady state; without a run-up (or for a
 * vehicle that starts on the span), at rest on the road at x0. Only the
 * vehicle's DOFs move: m->arrival gets s, s' and s'' (m, m/s, m/s^2; rad
 * for pitch). */
int model_runup(vbix_model *m, vbix_error *err)
{
	const vbix_params *p = &m->p;
	const vehicle_desc *v = &m->veh;
	const int nv = v->ndof;
	memset(m->arrival, 0, sizeof m->arrival);
	if (!m->road || nv <= 0 || nv > VEHICLE_MAX_DOF)
		return VBIX_OK;
	const size_t bytes = sizeof(double) * (size_t)nv;
	const double len = p->v0 > 0 && p->x0 <= 0 ? m->runup : 0.0, x_start = p->x0 - len;
	double r[VEHICLE_MAX_AXLES], drdx;
	for (int i = 0; i < v->naxles; i++)
		road_at(m->road, x_start - v->axle[i].d, &r[i], &drdx);
	if (vehicle_static(v, r, m->arrival[0]))
		return vbix_fail(err, VBIX_ENUMERIC, "solver: singular vehicle statics");
	if (!(len > 0))
		return VBIX_OK;
	double f_lo, f_hi;
	vehicle_frequencies(v, &f_lo, &f_hi);
	const double T = len / p->v0, f = fmax(f_hi, p->road_n_max * p->v0);
	const long steps = (long)ceil(T * STEPS_PER_PERIOD_RUNUP * f);
	const double dt = T / (double)steps;
	runup_map rm;
	if (runup_map_make(v, nv, dt, &rm))
		return vbix_fail(err, VBIX_ENUMERIC, "solver: singular vehicle block in the run-up");
	runup_state st;
	memset(&st, 0, sizeof st);
	memcpy(st.s, m->arrival[0], bytes);
	runup_steps(&rm, m, x_start, dt, steps, &st);
	memcpy(m->arrival[0], st.s, bytes);
	memcpy(m->arrival[1], st.sd, bytes);
	memcpy(m->arrival[2], st.sa, bytes);
	for (int k = 0; k < 3; k++)
		for (int i = 0; i < nv; i++)
			if (!isfinite(m->arrival[k][i]))
				return vbix_fail(err, VBIX_ENUMERIC, "solver: the run-up (%g m) is not finite", len);
	return VBIX_OK;
}
