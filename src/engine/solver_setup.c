/* The step matrices of the time integrator (docs/physics.md §7): each
 * mode's and the lumped blocks' propagators over the step and half of it,
 * the links, the condensation's constant parts; and their rebuilding for
 * the free phase's own step. */
#include "propagator.h"
#include "solver_sys.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The lumped DOFs' exact step over dt: the vehicle and each TMD are
 * blocks of their own (their DOFs meet only through the beam); 0 on
 * success. */
static int lumped_exact(sys *S, double dt)
{
	const vehicle_desc *v = &S->m->veh;
	double Mt[MAXS][MAXS] = {{0}};
	for (int i = 0; i < S->nv; i++)
		for (int j = 0; j < S->nv; j++) {
			Mt[i][j] = v->M[i][j];
			S->Kt[i][j] = v->K[i][j];
			S->Ct[i][j] = v->C[i][j];
		}
	for (int i = 0; i < S->ntmd; i++)
		Mt[S->nv + i][S->nv + i] = S->Ms[S->nv + i];
	for (int e = 0; e < S->nl; e++) {
		const link *l = &S->lk[e];
		if (l->dof >= 0)
			S->Kt[l->dof][l->dof] += l->k, S->Ct[l->dof][l->dof] += l->c;
	}
	if (S->ns && solver_invert(S->ns, Mt, S->Minv))
		return 1;
	for (int b = 0, nb; b < S->ns; b += nb) {
		nb = b == 0 && S->nv ? S->nv : 1;
		const propagator_block out = {&S->Lss[b][b], &S->Lsv[b][b], &S->Lvs[b][b], &S->Lvv[b][b],
					      &S->L0s[b][b], &S->L1s[b][b], &S->L0v[b][b], &S->L1v[b][b]};
		const propagator_block half = {&S->hLss[b][b], &S->hLsv[b][b], &S->hLvs[b][b], &S->hLvv[b][b],
					       &S->hL0s[b][b], &S->hL1s[b][b], &S->hL0v[b][b], &S->hL1v[b][b]};
		if (propagator_block_make_pair(nb, MAXS, &Mt[b][b], &S->Kt[b][b], &S->Ct[b][b], dt, &out, &half))
			return 1;
	}
	const double(*const mats[])[MAXS] = {S->Lss, S->Lsv, S->L0s, S->L1s, S->Lvs,  S->Lvv,
					       S->L0v, S->L1v, S->Kt,  S->Ct,  S->Minv};
	S->lblock = 1;
	for (size_t k = 0; k < sizeof mats / sizeof *mats; k++)
		for (int i = 0; i < S->ns; i++)
			for (int j = 0; j < S->ns; j++)
				if (mats[k][i][j] != 0.0 && i != j && (i >= S->nv || j >= S->nv))
					S->lblock = 0;
	for (int j = 0; j < S->ns; j++)
		for (int i = 0; i < S->ns; i++) {
			S->LaT[j][i] = S->Lss[i][j], S->LaT[MAXS + j][i] = S->Lsv[i][j];
			S->LaT[2 * MAXS + j][i] = S->L0s[i][j];
			S->LaT[j][MAXS + i] = S->Lvs[i][j], S->LaT[MAXS + j][MAXS + i] = S->Lvv[i][j];
			S->LaT[2 * MAXS + j][MAXS + i] = S->L0v[i][j];
			S->L1T[j][i] = S->L1s[i][j], S->L1T[j][MAXS + i] = S->L1v[i][j];
			S->RT[j][i] = S->Ct[i][j], S->RT[MAXS + j][i] = S->Kt[i][j];
			S->MinvT[j][i] = S->Minv[i][j];
		}
	return 0;
}

int solver_setup(sys *S, const vbix_model *m, int with_tmd, double dt, vbix_error *err)
{
	memset(S, 0, sizeof *S);
	S->m = m;
	S->n = m->n;
	S->np = (m->n + 3) & ~3;
	S->dt = dt;
	S->a0 = 4.0 / (S->dt * S->dt);
	S->a1 = 2.0 / S->dt;
	S->a2 = 4.0 / S->dt;
	const double mass = m->p.rho * m->p.A;
	for (int j = 0; j < S->n; j++) {
		const vbix_mode_info *mi = &m->mode[j];
		S->Mq[j] = mass * mi->K;
		S->Cq[j] = 2.0 * m->p.zeta * mi->omega * S->Mq[j];
		S->Kq[j] = mi->omega * mi->omega * S->Mq[j];
		S->Dinv[j] = 1.0 / (S->Kq[j] + S->a1 * S->Cq[j] + S->a0 * S->Mq[j]);
		S->ra[j] = S->a0 * S->Mq[j] + S->a1 * S->Cq[j];
		S->rb[j] = S->a2 * S->Mq[j] + S->Cq[j];
		S->alpha[j] = S->a1;
		S->iMq[j] = 1.0 / S->Mq[j];
	}
	S->exact = m->p.integrator == VBIX_INTEGRATOR_EXACT;
	if (S->exact)
		for (int j = 0; j < S->n; j++) {
			propagator pr, ph;
			propagator_make_pair(m->mode[j].omega, m->p.zeta, S->Mq[j], dt, &pr, &ph);
			S->pa11[j] = pr.a11, S->pa12[j] = pr.a12, S->pb0[j] = pr.b0;
			S->pa21[j] = pr.a21, S->pa22[j] = pr.a22, S->pc0[j] = pr.c0;
			S->Dinv[j] = pr.b1;
			S->alpha[j] = pr.c1 / pr.b1;
			S->hpa11[j] = ph.a11, S->hpa12[j] = ph.a12, S->hpb0[j] = ph.b0, S->hpb1[j] = ph.b1;
			S->hpa21[j] = ph.a21, S->hpa22[j] = ph.a22, S->hpc0[j] = ph.c0, S->hpc1[j] = ph.c1;
		}
	modes_sample(m->md, m->p.x_obs, S->phi_obs, NULL);

	const vehicle_desc *v = &m->veh;
	S->nv = v->ndof;
	S->ntmd = with_tmd ? m->ntmd : 0;
	S->ns = S->nv + S->ntmd;
	double E[MAXS][MAXS] = {{0}};
	S->mdiag = v->mass_diagonal;
	for (int i = 0; i < S->nv; i++) {
		S->Ms[i] = v->M[i][i];
		for (int j = 0; j < S->nv; j++) {
			S->Cs[i][j] = v->C[i][j];
			S->Mv[i][j] = v->M[i][j];
			E[i][j] = v->K[i][j] + S->a1 * v->C[i][j];
			if (i != j)
				E[i][j] += S->a0 * v->M[i][j];
		}
		E[i][i] += S->a0 * v->M[i][i];
	}
	for (int a = 0; a < v->naxles; a++) {
		link *l = &S->lk[S->nl];
		l->dof = v->axle[a].dof;
		l->k = v->axle[a].k;
		l->c = v->axle[a].c;
		l->load = v->axle[a].static_load;
		l->axle = a;
		l->d = v->axle[a].d;
		l->g = S->gbuf[S->nl];
		l->h = S->hbuf[S->nl];
		S->nl++;
	}
	S->nax = S->nl;
	for (int i = 0; i < S->ntmd; i++) {
		int d = S->nv + i;
		S->Ms[d] = m->tmd[i].mass;
		E[d][d] = S->a0 * m->tmd[i].mass;
		link *l = &S->lk[S->nl];
		l->dof = d;
		l->k = m->tmd[i].k;
		l->c = m->tmd[i].c;
		l->axle = -1;
		l->on_beam = 1;
		l->g = S->gbuf[S->nl];
		l->h = S->hbuf[S->nl];
		modes_sample(m->md, m->tmd[i].x, l->g, NULL);
		memset(l->h, 0, sizeof(double) * S->n);
		S->nl++;
	}
	for (int e = 0; e < S->nl; e++)
		if (S->lk[e].dof >= 0)
			E[S->lk[e].dof][S->lk[e].dof] += S->lk[e].k + S->a1 * S->lk[e].c;
	if (S->ns && solver_invert(S->ns, E, S->Einv))
		return vbix_fail(err, VBIX_ENUMERIC, "solver: singular vehicle/TMD block");
	if (S->exact && lumped_exact(S, dt))
		return vbix_fail(err, VBIX_ENUMERIC, "solver: singular vehicle/TMD mass matrix");
	/* Z = I - diag(k^) E^-1 restricted to the links' DOFs (bare forces: identity) */
	for (int e = 0; e < S->nl; e++)
		for (int f = 0; f < S->nl; f++) {
			double z = e == f ? 1.0 : 0.0;
			const link *le = &S->lk[e], *lf = &S->lk[f];
			if (le->dof >= 0 && lf->dof >= 0)
				z -= S->exact ? le->k * S->L1s[le->dof][lf->dof] + le->c * S->L1v[le->dof][lf->dof]
					      : (le->k + S->a1 * le->c) * S->Einv[le->dof][lf->dof];
			S->Z[e][f] = z;
		}
	/* the vehicle and TMD blocks of E are uncoupled, so Z is block diagonal
	 * and everything about the TMD links is constant */
	for (int e = 0; e < S->nl; e++) {
		link *l = &S->lk[e];
		S->khat[e] = l->dof >= 0 ? l->k + S->a1 * l->c : 0.0;
		if (e < S->nax)
			continue;
		for (int j = 0; j < S->n; j++) {
			S->y[e][j] = (l->k + S->alpha[j] * l->c) * l->g[j];
			S->DG[e][j] = S->Dinv[j] * l->g[j];
		}
	}
	for (int e = S->nax; e < S->nl; e++)
		for (int j = 0; j < S->n; j++) {
			double w = 0.0;
			for (int f = S->nax; f < S->nl; f++)
				w += S->Z[e][f] * S->y[f][j];
			S->W[e][j] = w;
		}
	for (int e = S->nax; e < S->nl; e++)
		for (int f = S->nax; f < S->nl; f++)
			S->cap_tmd[e][f] = (e == f) + dot(S->n, S->W[e], S->DG[f]);
	return VBIX_OK;
}

int solver_restep(sys *S, const vbix_model *m, int with_tmd, double dt, vbix_error *err)
{
	sys *old = malloc(sizeof *old);
	if (!old)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	memcpy(old, S, sizeof *S);
	int rc = solver_setup(S, m, with_tmd, dt, err);
	if (!rc) {
		memcpy(S->q, old->q, sizeof S->q), memcpy(S->qd, old->qd, sizeof S->qd),
			memcpy(S->qa, old->qa, sizeof S->qa);
		memcpy(S->s, old->s, sizeof S->s), memcpy(S->sd, old->sd, sizeof S->sd),
			memcpy(S->sa, old->sa, sizeof S->sa);
		memcpy(S->F, old->F, sizeof S->F), memcpy(S->fl, old->fl, sizeof S->fl);
		/* the axles' contact state: place_axles updates it from here on */
		for (int e = 0; e < S->nax; e++) {
			S->lk[e].on_beam = old->lk[e].on_beam;
			memcpy(S->lk[e].g, old->lk[e].g, sizeof(double) * S->n);
			memcpy(S->lk[e].h, old->lk[e].h, sizeof(double) * S->n);
		}
	}
	free(old);
	return rc;
}
