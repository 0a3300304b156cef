/* The state of the coupled system at t = 0 (docs/physics.md §7.4): at rest
 * on the approach (on a rough road as the run-up left the vehicle, §10.1,
 * runup.c), or the static
 * equilibrium of a vehicle that starts on the span. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dense.h"
#include "solver_sys.h"

/* The static equilibrium of the coupled system with the axles where they
 * stand at t = 0 (docs/physics.md §7.4): modal stiffness, the vehicle's
 * springs, every tyre and TMD spring, the axle loads on the beam and the
 * road under the tyres, solved once as one dense system. */
static int coupled_static(sys *S, vbix_error *err)
{
	const int n = S->n, nt = S->n + S->ns;
	double *a = calloc((size_t)nt * nt, sizeof *a), *b = calloc((size_t)nt, sizeof *b);
	if (!a || !b) {
		free(a), free(b);
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	}
	const vehicle_desc *v = &S->m->veh;
	for (int j = 0; j < n; j++)
		a[j * nt + j] = S->Kq[j];
	for (int i = 0; i < S->nv; i++)
		for (int k = 0; k < S->nv; k++)
			a[(n + i) * nt + n + k] = v->K[i][k];
	for (int e = 0; e < S->nl; e++) {
		const link *l = &S->lk[e];
		if (l->on_beam && l->axle >= 0)
			for (int j = 0; j < n; j++)
				b[j] += l->load * l->g[j];
		if (l->dof < 0)
			continue;
		const int d = n + l->dof;
		a[d * nt + d] += l->k;
		b[d] += l->k * l->r;
		if (!l->on_beam)
			continue;
		for (int i = 0; i < n; i++) {
			b[i] -= l->k * l->r * l->g[i];
			a[i * nt + d] -= l->k * l->g[i];
			a[d * nt + i] -= l->k * l->g[i];
			for (int j = 0; j < n; j++)
				a[i * nt + j] += l->k * l->g[i] * l->g[j];
		}
	}
	int rc = dense_solve(nt, nt, a, b);
	if (!rc) {
		memcpy(S->q, b, sizeof(double) * n);
		memcpy(S->s, b + n, sizeof(double) * S->ns);
	}
	free(a), free(b);
	return rc ? vbix_fail(err, VBIX_ENUMERIC, "solver: the coupled static system is singular") : VBIX_OK;
}

/* The state at t = 0. A vehicle on the rigid approach (or sim.start = rest)
 * starts at rest on the undeflected beam (on a rough road after its
 * run-up): the initial accelerations then come from its load applied at
 * once. A vehicle on the span starts from the static equilibrium
 * (docs/physics.md §7.4). One axle on a smooth road in closed form: the
 * beam deflected by the axle load, q_j = P Phi_j(x) / K_j, the vehicle
 * resting on it (every DOF follows the beam under the axle), each TMD in
 * equilibrium on the deflected beam; otherwise coupled_static. Velocities
 * and accelerations zero. */
int solver_initial_state(sys *S, vbix_error *err)
{
	const vbix_params *p = &S->m->p;
	solver_place_axles(S, 0.0);
	const int statik = p->start == VBIX_START_STATIC && p->x0 > 0 && p->x0 < p->L;
	if (statik && (S->nax > 1 || S->m->road))
		return coupled_static(S, err);
	if (!statik && S->m->road) { /* the vehicle's arrival (runup.c) */
		memcpy(S->s, S->m->arrival[0], sizeof(double) * S->nv);
		memcpy(S->sd, S->m->arrival[1], sizeof(double) * S->nv);
		memcpy(S->sa, S->m->arrival[2], sizeof(double) * S->nv);
	}
	for (int e = 0; e < S->nl; e++) {
		const link *l = &S->lk[e];
		if (l->axle >= 0 && l->on_beam)
			for (int j = 0; j < S->n; j++) {
				if (statik)
					S->q[j] += l->g[j] * l->load / S->Kq[j];
				else
					S->qa[j] += l->g[j] * l->load / S->Mq[j];
			}
	}
	if (!statik)
		return VBIX_OK;
	const double wc = dot(S->n, S->lk[0].g, S->q);
	for (int i = 0; i < S->nv; i++)
		S->s[i] = wc;
	for (int i = 0; i < S->ntmd; i++)
		S->s[S->nv + i] = dot(S->n, S->lk[S->nax + i].g, S->q);
	return VBIX_OK;
}

