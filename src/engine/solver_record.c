/* What the solver hands to the outputs after each step (docs/physics.md
 * §7.6): the sample of the state, the contact forces, the load effects
 * where an axle crosses a section between samples, the axles' minima. */
#include <math.h>
#include <string.h>

#include "hot.h"
#include "solver_out.h"
#include "solver_sys.h"

/* The contact force of axle e on the road or beam, N. One axle: the
 * vehicle's weight less its inertia forces, F_c = P - sum_ij M_ij a_j
 * (equilibrium of the vehicle, exact at every step). Several: the tyre's
 * own force P + k (y - w - r) + c (y' - w' - r'), w the beam under it (0 on
 * the rigid road). P for a bare moving force. With own_fl, the step's
 * link forces fl = k (w + r) + c (w' + r') on the lumped DOFs hold the
 * beam's and road's part already (the exact step's state, where the axle
 * has a DOF of its own: the wheel DOFs follow each other, vehicle.c). */
static inline __attribute__((always_inline)) double axle_force(const sys *S, int e, const int own_fl)
{
	const link *l = &S->lk[e];
	double f = l->load;
	if (l->dof < 0)
		return f;
	if (S->nax == 1) {
		for (int i = 0; i < S->nv; i++)
			if (S->mdiag)
				f -= S->Ms[i] * S->sa[i];
			else
				f -= dot(S->nv, S->Mv[i], S->sa);
		return f;
	}
	const int d = l->dof;
	if (own_fl && d == S->m->veh.wheel_dof + e)
		return f + (l->k * S->s[d] + l->c * S->sd[d] - S->fl[d]);
	return solver_link_force(S, e);
}

/* The moment and shear peak where an axle stands on their section: a
 * kink and a jump of the static part that samples miss by up to v dt / 2
 * of the axle's travel. When an axle crosses a section (sim.x_obs or a
 * crack) between the last sample and this one, the load effects are
 * evaluated at the crossing, with the axle just left and just right of
 * it: the modal coordinates by cubic Hermite interpolation, the forces
 * linearly, the axles where they are then. */
static void cross_sections(sys *S, out_state *o, double t, const double *fa, const double *ftmd)
{
	const loads *ld = &o->ld;
	for (int c = 0; c < ld->nsec; c++) {
		const double xs = ld->xs[c];
		for (int e = 0; e < S->nax; e++) {
			const link *l = &S->lk[e];
			const double x0 = S->prev_x[e], x1 = l->x;
			if (!(x0 < xs && x1 >= xs))
				continue;
			const double th = (xs - x0) / (x1 - x0), h = t - S->prev_t;
			const double th2 = th * th, th3 = th2 * th;
			const double h00 = 2 * th3 - 3 * th2 + 1, h10 = (th3 - 2 * th2 + th) * h;
			const double h01 = -2 * th3 + 3 * th2, h11 = (th3 - th2) * h;
			double q[NP];
			for (int j = 0; j < S->np; j++)
				q[j] = h00 * S->prev_q[j] + h10 * S->prev_qd[j] + h01 * S->q[j] + h11 * S->qd[j];
			double fx[MAXL], ff[MAXL], fs[MAXL], gb[MAXL][NP];
			const double *fg[MAXL];
			int nf = 0, self = -1;
			for (int a = 0; a < S->nax; a++) {
				const double xa = S->prev_x[a] + th * (S->lk[a].x - S->prev_x[a]);
				if (!(xa >= 0.0 && xa <= S->m->p.L) && a != e)
					continue;
				if (a == e)
					self = nf;
				fx[nf] = a == e ? xs : xa;
				ff[nf] = S->prev_fa[a] + th * (fa[a] - S->prev_fa[a]);
				fs[nf] = S->lk[a].load;
				modes_sample(S->m->md, fx[nf], gb[nf], NULL);
				fg[nf] = gb[nf];
				nf++;
			}
			if (c == 0) { /* the static moment's peak: an axle on the section */
				const loads_forces A = {nf, fx, fs, fg};
				out_static_moment(o, &A);
			}
			for (int i = 0; i < S->ntmd; i++) {
				fx[nf] = S->m->tmd[i].x;
				ff[nf] = S->prev_ftmd[i] + th * (ftmd[i] - S->prev_ftmd[i]);
				fg[nf++] = S->lk[S->nax + i].g;
			}
			const loads_forces F = {nf, fx, ff, fg};
			double dq[NP];
			loads_correction(ld, &F, q, dq);
			for (int side = 0; side < 2; side++) {
				/* the axle right of the section (the shear left of it), then left */
				fx[self] = side ? nextafter(xs, -INFINITY) : xs;
				out_section_peak(o, &F, dq, c, S->prev_t + th * h);
			}
		}
	}
}

/* Keeps what cross_sections needs of this sample. */
INLINE_COPIES static void keep_sample(sys *S, double t, const double *fa, const double *ftmd)
{
	for (int j = 0; j < S->np; j += 4)
		*(v4u *)(S->prev_q + j) = *(const v4u *)(S->q + j), *(v4u *)(S->prev_qd + j) = *(const v4u *)(S->qd + j);
	for (int e = 0; e < S->nax; e++)
		S->prev_fa[e] = fa[e], S->prev_x[e] = S->lk[e].x;
	for (int i = 0; i < S->ntmd; i++)
		S->prev_ftmd[i] = ftmd[i];
	S->prev_t = t;
	S->have_prev = 1;
}

/* solver_sample; own_fl: S->fl is the exact step's (axle_force). */
static inline __attribute__((always_inline)) void sample(sys *S, double t, out_sample *smp, solver_sample_buf *b,
							 double *amin, const int own_fl)
{
	const vehicle_desc *veh = &S->m->veh;
	/* every field set below: no zero-fill of the whole struct on each step */
	smp->t = t, smp->x = S->x_ref, smp->v = S->v_ref;
	smp->val[VBIX_BRIDGE_DISP] = S->obs[0], smp->val[VBIX_BRIDGE_VEL] = S->obs[1],
	smp->val[VBIX_BRIDGE_ACC] = S->obs[2];
	const int bd = veh->body_dof, wd = veh->wheel_dof;
	smp->val[VBIX_BODY_DISP] = bd >= 0 ? S->s[bd] : 0.0, smp->val[VBIX_BODY_VEL] = bd >= 0 ? S->sd[bd] : 0.0,
	smp->val[VBIX_BODY_ACC] = bd >= 0 ? S->sa[bd] : 0.0;
	smp->val[VBIX_WHEEL_DISP] = wd >= 0 ? S->s[wd] : 0.0, smp->val[VBIX_WHEEL_VEL] = wd >= 0 ? S->sd[wd] : 0.0,
	smp->val[VBIX_WHEEL_ACC] = wd >= 0 ? S->sa[wd] : 0.0;
	smp->val[VBIX_MOMENT] = smp->val[VBIX_SHEAR] = 0.0; /* filled by the load effects */
	/* the loads on the beam: axles on the span, then the TMDs */
	int nf = 0, on = 0;
	double total = 0.0;
	for (int e = 0; e < S->nax; e++) {
		const link *l = &S->lk[e];
		const double f = b->fa[e] = axle_force(S, e, own_fl);
		total += f;
		if (!l->on_beam)
			continue;
		on = 1;
		if (f < amin[e] || !isfinite(f))
			amin[e] = f;
		b->fx[nf] = l->x, b->ff[nf] = f, b->fs[nf] = l->load, b->fg[nf++] = l->g;
	}
	smp->fc = total;
	/* one axle: out_record keeps the minimum; several: the per-axle minima */
	smp->on_beam = S->nax == 1 && on;
	smp->fc_defined = S->lk[0].dof >= 0;
	smp->naxle_force = nf;
	smp->naxles = S->nax;
	smp->axle_force = b->fa;
	for (int i = 0; i < S->ntmd; i++) {
		const link *l = &S->lk[S->nax + i];
		b->stroke[i] = S->s[S->nv + i] - S->wt[i];
		double wdot = dot_lanes(S->np, l->g, S->qd);
		b->fx[nf] = S->m->tmd[i].x;
		b->ff[nf] = l->k * b->stroke[i] + l->c * (S->sd[S->nv + i] - wdot);
		b->fg[nf++] = l->g;
	}
	smp->ntmd = S->ntmd;
	smp->tmd_disp = S->s + S->nv;
	smp->stroke = b->stroke;
	smp->nmodes = S->n;
	smp->phi_obs = S->phi_obs;
	smp->q = S->q;
	smp->nforce = nf;
	smp->force_x = b->fx, smp->force = b->ff, smp->force_g = b->fg, smp->axle_static = b->fs;
	smp->load_vals = NULL;
}

void solver_sample(sys *S, double t, out_sample *smp, solver_sample_buf *b, double *amin)
{
	sample(S, t, smp, b, amin, 0);
}

void solver_sample_loads(sys *S, const out_state *o, double t, out_sample *smp, solver_sample_buf *b, double *lv)
{
	double amin[VEHICLE_MAX_AXLES];
	for (int a = 0; a < VEHICLE_MAX_AXLES; a++)
		amin[a] = INFINITY;
	solver_sample(S, t, smp, b, amin);
	if (!o->with_loads)
		return;
	out_load_values(o, smp, lv);
	smp->val[VBIX_MOMENT] = lv[0], smp->val[VBIX_SHEAR] = lv[1];
}

HOT_SAME_BITS INLINE_COPIES void solver_keep_state(sys *S, long k, double t)
{
	const int np = S->np, ns = S->ns;
	S->nkeep = k;
	typeof(S->keep[0]) *z = &S->keep[k & 1];
	z->t = t;
	for (int j = 0; j < np; j += 4) {
		*(v4u *)(z->q + j) = *(const v4u *)(S->q + j), *(v4u *)(z->qd + j) = *(const v4u *)(S->qd + j);
		*(v4u *)(z->F + j) = *(const v4u *)(S->F + j);
	}
	for (int i = 0; i < ns; i++)
		z->s[i] = S->s[i], z->sd[i] = S->sd[i], z->fl[i] = S->fl[i];
}

int solver_mid_state(sys *S, long k)
{
	const int n = S->n, ns = S->ns;
	const long last = S->nkeep + 1;
	if (k < 1 || (k != last && k != last - 1))
		return 1;
	typeof(S->keep[0]) *z0 = &S->keep[(k - 1) & 1], *z1 = k == last ? NULL : &S->keep[k & 1];
	const double *F1 = z1 ? z1->F : S->F, *fl1 = z1 ? z1->fl : S->fl;
	for (int j = 0; j < n; j++) {
		const double Fm = 0.5 * (z0->F[j] + F1[j]);
		S->q[j] = S->hpa11[j] * z0->q[j] + S->hpa12[j] * z0->qd[j] + S->hpb0[j] * z0->F[j] + S->hpb1[j] * Fm;
		S->qd[j] = S->hpa21[j] * z0->q[j] + S->hpa22[j] * z0->qd[j] + S->hpc0[j] * z0->F[j] + S->hpc1[j] * Fm;
	}
	for (int i = 0; i < ns; i++) {
		double a = 0.0, b = 0.0;
		for (int j = 0; j < ns; j++) {
			const double fm = 0.5 * (z0->fl[j] + fl1[j]);
			a += S->hLss[i][j] * z0->s[j] + S->hLsv[i][j] * z0->sd[j] + S->hL0s[i][j] * z0->fl[j] +
			     S->hL1s[i][j] * fm;
			b += S->hLvs[i][j] * z0->s[j] + S->hLvv[i][j] * z0->sd[j] + S->hL0v[i][j] * z0->fl[j] +
			     S->hL1v[i][j] * fm;
		}
		S->s[i] = a, S->sd[i] = b;
	}
	return 0;
}

/* dst = src over the np (padded) modes, four at a time in place of a
 * call to memcpy. */
static inline __attribute__((always_inline)) void copy_modes(double *dst, const double *src, int np)
{
	for (int j = 0; j < np; j += 4)
		*(v4u *)(dst + j) = *(const v4u *)(src + j);
}

/* |value| of each peak quantity into v at the middle t (s) of the step
 * from sample k - 1 to sample k (solver_mid_state), sampled as at a step
 * (the links' forces and the accelerations from the state, the axles
 * where they are then); S is left as it was. */
static int mid_sample(void *ctx, const out_state *o, long k, double t, double *v)
{
	sys *S = ctx;
	const int np = S->np, ns = S->ns, nax = S->nax;
	/* what the sample changes in S */
	double q[NP], qd[NP], qa[NP], F[NP], s[MAXS], sd[MAXS], sa[MAXS], fl[MAXS], obs[3], wt[VBIX_MAX_TMDS];
	double g[VEHICLE_MAX_AXLES][NP], h[VEHICLE_MAX_AXLES][NP];
	link lk[VEHICLE_MAX_AXLES];
	const double x_ref = S->x_ref, v_ref = S->v_ref;
	copy_modes(q, S->q, np), copy_modes(qd, S->qd, np), copy_modes(qa, S->qa, np), copy_modes(F, S->F, np);
	memcpy(s, S->s, sizeof(double) * ns), memcpy(sd, S->sd, sizeof(double) * ns);
	memcpy(sa, S->sa, sizeof(double) * ns), memcpy(fl, S->fl, sizeof(double) * ns);
	memcpy(obs, S->obs, sizeof obs), memcpy(wt, S->wt, sizeof(double) * S->ntmd);
	memcpy(lk, S->lk, sizeof(link) * nax);
	for (int e = 0; e < nax; e++)
		copy_modes(g[e], S->lk[e].g, np), copy_modes(h[e], S->lk[e].h, np);

	if (solver_mid_state(S, k))
		return 1;
	solver_place_axles(S, t);
	solver_set_state(S);
	out_sample smp;
	solver_sample_buf b;
	double lv[OUT_MAXLOADS];
	solver_sample_loads(S, o, t, &smp, &b, lv);
	for (int i = 0; i < VBIX_NPEAK; i++)
		v[i] = fabs(smp.val[i]);

	copy_modes(S->q, q, np), copy_modes(S->qd, qd, np), copy_modes(S->qa, qa, np), copy_modes(S->F, F, np);
	memcpy(S->s, s, sizeof(double) * ns), memcpy(S->sd, sd, sizeof(double) * ns);
	memcpy(S->sa, sa, sizeof(double) * ns), memcpy(S->fl, fl, sizeof(double) * ns);
	memcpy(S->obs, obs, sizeof obs), memcpy(S->wt, wt, sizeof(double) * S->ntmd);
	memcpy(S->lk, lk, sizeof(link) * nax);
	for (int e = 0; e < nax; e++)
		copy_modes(S->lk[e].g, g[e], np), copy_modes(S->lk[e].h, h[e], np);
	S->x_ref = x_ref, S->v_ref = v_ref;
	return 0;
}

void solver_record_mids(sys *S, out_state *o)
{
	if (!S->m->mid_refine)
		return;
	o->mid = mid_sample;
	o->mid_ctx = S;
	o->mid_free = S->m->mid_free;
}

int solver_record(sys *S, out_state *o, double t, long k, int in_passage, double *amin, vbix_error *err)
{
	out_sample smp;
	solver_sample_buf b;
	if (S->exact)
		sample(S, t, &smp, &b, amin, 1);
	else
		solver_sample(S, t, &smp, &b, amin);
	const double *ftmd = b.ff + smp.nforce - S->ntmd;
	if (in_passage && S->have_prev && o->with_loads)
		cross_sections(S, o, t, b.fa, ftmd);
	keep_sample(S, t, b.fa, ftmd);
	const int rc = out_record(o, &smp, k, in_passage, err);
	if (o->mid && (in_passage == 1 || in_passage == 2 || o->mid_free))
		solver_keep_state(S, k, t);
	return rc;
}

/* Each axle's minimum contact force over the run (its static load if it
 * never was on the span), the overall minimum and the axle that would lift
 * off first. */
void solver_axle_minima(const vbix_model *m, const double *amin, vbix_case_result *res)
{
	const vehicle_desc *v = &m->veh;
	res->naxles = v->naxles;
	res->liftoff_axle = 0;
	double lowest = INFINITY;
	for (int a = 0; a < v->naxles; a++) {
		double f = amin[a] < INFINITY ? amin[a] : v->axle[a].static_load;
		res->axle_min_force[a] = f;
		if (f < lowest)
			lowest = f;
		if (f < 0 && (!res->liftoff_axle || f < res->axle_min_force[res->liftoff_axle - 1]))
			res->liftoff_axle = a + 1;
	}
	if (v->naxles > 1)
		res->min_contact_force = lowest;
	else
		res->axle_min_force[0] = res->min_contact_force;
	if (res->min_contact_force < 0 && !res->liftoff_axle)
		res->liftoff_axle = 1;
}

