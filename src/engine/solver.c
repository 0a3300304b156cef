#include "solver.h"

#include "dense.h"
#include "solver_free.h"
#include "solver_out.h"
#include "solver_sys.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

_Static_assert(MAXS <= DENSE_MAX, "dense_invert takes the lumped block");

int solver_invert(int n, double a[MAXS][MAXS], double inv[MAXS][MAXS])
{
	return dense_invert(n, MAXS, &a[0][0], &inv[0][0], MAXS);
}

/* dense_solve for a fixed n (a, b destroyed, x into b; 0 on success):
 * Gaussian elimination with partial pivoting, each row scaled by its
 * pivot's reciprocal; with n a constant the loops unroll. */
static inline __attribute__((always_inline)) int solve_n(double a[MAXL][MAXL], double *b, const int n)
{
	double inv[MAXL];
	#pragma GCC unroll 8
	for (int c = 0; c < n; c++) {
		int p = c;
		double big = fabs(a[c][c]);
		#pragma GCC unroll 8
		for (int r = c + 1; r < n; r++)
			if (fabs(a[r][c]) > big)
				big = fabs(a[r][c]), p = r;
		if (!(big > 0))
			return 1;
		if (p != c) {
			#pragma GCC unroll 8
			for (int j = c; j < n; j++) {
				const double t = a[c][j];
				a[c][j] = a[p][j], a[p][j] = t;
			}
			const double t = b[c];
			b[c] = b[p], b[p] = t;
		}
		inv[c] = 1.0 / a[c][c];
		#pragma GCC unroll 8
		for (int r = c + 1; r < n; r++) {
			const double f = a[r][c] * inv[c];
			#pragma GCC unroll 8
			for (int j = c + 1; j < n; j++)
				a[r][j] -= f * a[c][j];
			b[r] -= f * b[c];
		}
	}
	#pragma GCC unroll 8
	for (int r = n - 1; r >= 0; r--) {
		double t = b[r];
		#pragma GCC unroll 8
		for (int j = r + 1; j < n; j++)
			t -= a[r][j] * b[j];
		b[r] = t * inv[r];
	}
	return 0;
}

/* Solves the small dense system a x = b (a, b destroyed); 0 on success. */
static int solve_small(int n, double a[MAXL][MAXL], double *b)
{
	/* the capacitance matrix is I plus a small coupling: closed forms for
	 * the usual one or two active links */
	if (n == 1) {
		if (a[0][0] == 0.0)
			return 1;
		b[0] /= a[0][0];
		return 0;
	}
	if (n == 2) {
		double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
		if (!(fabs(det) > 1e-12 * (fabs(a[0][0] * a[1][1]) + fabs(a[0][1] * a[1][0]))))
			goto general;
		double x0 = (b[0] * a[1][1] - a[0][1] * b[1]) / det;
		b[1] = (a[0][0] * b[1] - a[1][0] * b[0]) / det;
		b[0] = x0;
		return 0;
	}
general:
	switch (n) { /* the truck's five axles, with or without TMDs */
	case 2:
		return solve_n(a, b, 2);
	case 3:
		return solve_n(a, b, 3);
	case 4:
		return solve_n(a, b, 4);
	case 5:
		return solve_n(a, b, 5);
	case 6:
		return solve_n(a, b, 6);
	case 7:
		return solve_n(a, b, 7);
	default:
		return dense_solve(n, MAXL, &a[0][0], b);
	}
}

void solver_place_axles(sys *S, double t)
{
	const vbix_model *m = S->m;
	const vbix_params *p = &m->p;
	double x, v;
	vehicle_motion(p->x0, p->v0, p->acc, &m->kin, t, &x, &v);
	S->x_ref = x;
	S->v_ref = v;
	const road_grid *rg = m->road ? road_grid_of(m->road) : NULL;
	for (int e = 0; e < S->nax; e++) {
		link *l = &S->lk[e];
		const double xa = x - l->d;
		int was_on = l->on_beam;
		l->x = xa;
		l->on_beam = xa >= 0.0 && xa <= p->L;
		l->v = p->convective ? v : 0.0;
		if (rg) {
			double drdx;
			if (!road_grid_at(rg, xa, &l->r, &drdx))
				road_at(m->road, xa, &l->r, &drdx);
			l->rd = v * drdx;
		}
		if (l->on_beam) {
			/* Phi' only feeds the convective term (h stays zero without it) */
			modes_sample(m->md, xa, l->g, p->convective ? l->h : NULL);
		} else if (was_on) {
			memset(l->g, 0, sizeof(double) * S->n);
			memset(l->h, 0, sizeof(double) * S->n);
		}
	}
}

/* y = E^-1 x for the lumped DOFs, with the loop length fixed for the usual
 * sizes (a quarter car with up to two TMDs). */
static inline __attribute__((always_inline)) void einv_n(const sys *S, const double *x, double *y, const int ns)
{
	for (int i = 0; i < ns; i++) {
		double s = 0.0;
		for (int j = 0; j < ns; j++)
			s += S->Einv[i][j] * x[j];
		y[i] = s;
	}
}

static inline __attribute__((always_inline)) void apply_einv(const sys *S, const double *x, double *y)
{
	switch (S->ns) {
	case 2:
		einv_n(S, x, y, 2);
		break;
	case 3:
		einv_n(S, x, y, 3);
		break;
	case 4:
		einv_n(S, x, y, 4);
		break;
	default:
		einv_n(S, x, y, S->ns);
		break;
	}
}

/* The bridge response at x_obs and the beam under each TMD (n: padded count). */
static inline __attribute__((always_inline)) void observe(sys *S, const int n)
{
	S->obs[0] = dot(n, S->phi_obs, S->q);
	S->obs[1] = dot(n, S->phi_obs, S->qd);
	S->obs[2] = dot(n, S->phi_obs, S->qa);
	for (int i = 0; i < S->ntmd; i++)
		S->wt[i] = dot(n, S->lk[S->nax + i].g, S->q);
}

/* The inertia part of the lumped right-hand side with the vehicle's full
 * mass matrix: Rs_i = sum_j M_ij (a0 s_j + a2 s'_j + s''_j) over its DOFs. */
static void vehicle_inertia(const sys *S, double *Rs)
{
	double u[VEHICLE_MAX_DOF];
	for (int j = 0; j < S->nv; j++)
		u[j] = S->a0 * S->s[j] + S->a2 * S->sd[j] + S->sa[j];
	for (int i = 0; i < S->nv; i++)
		Rs[i] = dot(S->nv, S->Mv[i], u);
}

/* The exact step's lumped products, four rows at a time in ng groups
 * (rows beyond ns come out zero), column by column over the ns DOFs; the
 * group count is fixed at compile time so that the sums stay in registers.
 * With nv >= 0 (a constant) the vehicle's nv DOFs and each TMD are
 * uncoupled blocks (S->lblock): a vehicle column has rows only in the
 * vehicle's groups, a TMD's only in its own; nv < 0: every column in every
 * group, for any structure.
 * sig = Lss s + Lsv s' + L0s f0, sigv = Lvs s + Lvv s' + L0v f0. */
/* the vehicle's columns [0, nvc) in groups [0, gv), then each TMD's in its own */
#define LUMPED_COLUMNS(j, g, ...)                                                                                     \
	do {                                                                                                           \
		const int nvc_ = nv < 0 ? ns : nv, gv_ = nv < 0 ? ng : (nv + 3) / 4;                                  \
		for (int j = 0; j < nvc_; j++)                                                                         \
			for (int g = 0; g < gv_; g++)                                                                  \
				__VA_ARGS__;                                                                               \
		_Pragma("GCC unroll 16") for (int j = nvc_; j < ns; j++) for (int g = j / 4; g < j / 4 + 1; g++) __VA_ARGS__; \
	} while (0)
static inline __attribute__((always_inline)) void lumped_known_g(const sys *S, double *sig, double *sigv,
								  const int ns, const int ng, const int nv)
{
	v4 a[4] = {{0.0}}, b[4] = {{0.0}};
	LUMPED_COLUMNS(j, g, {
		const double *c0 = S->LaT[j], *c1 = S->LaT[MAXS + j], *c2 = S->LaT[2 * MAXS + j];
		const v4 sj = (v4){0.0} + S->s[j], vj = (v4){0.0} + S->sd[j], fj = (v4){0.0} + S->fl[j];
		const int o = 4 * g, p = MAXS + 4 * g;
		a[g] += *(const v4u *)(c0 + o) * sj + *(const v4u *)(c1 + o) * vj + *(const v4u *)(c2 + o) * fj;
		b[g] += *(const v4u *)(c0 + p) * sj + *(const v4u *)(c1 + p) * vj + *(const v4u *)(c2 + p) * fj;
	});
	for (int g = 0; g < ng; g++)
		*(v4u *)(sig + 4 * g) = a[g], *(v4u *)(sigv + 4 * g) = b[g];
}

/* s1 = sig + L1s f, s1' = sigv + L1v f */
static inline __attribute__((always_inline)) void lumped_l1_g(const sys *S, const double *f, const double *sig,
							       const double *sigv, double *s1, double *v1, const int ns,
							       const int ng, const int nv)
{
	v4 a[4], b[4];
	for (int g = 0; g < ng; g++)
		a[g] = *(const v4u *)(sig + 4 * g), b[g] = *(const v4u *)(sigv + 4 * g);
	LUMPED_COLUMNS(j, g, {
		const v4 fj = (v4){0.0} + f[j];
		a[g] += *(const v4u *)(S->L1T[j] + 4 * g) * fj, b[g] += *(const v4u *)(S->L1T[j] + MAXS + 4 * g) * fj;
	});
	for (int g = 0; g < ng; g++)
		*(v4u *)(s1 + 4 * g) = a[g], *(v4u *)(v1 + 4 * g) = b[g];
}

/* S's s'' = M^-1 r with r = f - Ct s' - Kt s */
static inline __attribute__((always_inline)) void lumped_accel_g(sys *S, const double *f, const int ns, const int ng,
								  const int nv)
{
	v4 a[4], r[MAXS / 4];
	for (int g = 0; g < ng; g++)
		a[g] = *(const v4u *)(f + 4 * g);
	LUMPED_COLUMNS(j, g, {
		const v4 vj = (v4){0.0} + S->sd[j], sj = (v4){0.0} + S->s[j];
		a[g] -= *(const v4u *)(S->RT[j] + 4 * g) * vj + *(const v4u *)(S->RT[MAXS + j] + 4 * g) * sj;
	});
	for (int g = 0; g < ng; g++)
		r[g] = a[g], a[g] = (v4){0.0};
	LUMPED_COLUMNS(j, g, {
		const v4 rj = (v4){0.0} + r[j / 4][j % 4];
		a[g] += *(const v4u *)(S->MinvT[j] + 4 * g) * rj;
	});
	for (int g = 0; g < ng; g++)
		*(v4u *)(S->sa + 4 * g) = a[g];
}
#undef LUMPED_COLUMNS

enum { LUMPED_KNOWN, LUMPED_L1, LUMPED_ACCEL };

/* One of the three (ph) with the group count as a constant: ns <= MAXS
 * DOFs make 1..4 groups; nv as in lumped_known_g. */
static inline __attribute__((always_inline)) void lumped(sys *S, const int ph, const double *f, const double *sig,
							 const double *sigv, double *o1, double *o2, const int ns,
							 const int nv)
{
#define LUMPED_G(ng)                                                                                                   \
	(ph == LUMPED_KNOWN ? lumped_known_g(S, o1, o2, ns, ng, nv)                                                    \
	 : ph == LUMPED_L1  ? lumped_l1_g(S, f, sig, sigv, o1, o2, ns, ng, nv)                                         \
			    : lumped_accel_g(S, f, ns, ng, nv))
	switch ((ns + 3) / 4) {
	case 0:
	case 1:
		LUMPED_G(1);
		break;
	case 2:
		LUMPED_G(2);
		break;
	case 3:
		LUMPED_G(3);
		break;
	default:
		LUMPED_G(4);
		break;
	}
#undef LUMPED_G
}

/* One Newmark step to t (the coupling evaluated at t). The hot kernel: one
 * function on purpose (longer than the rest of the code allows) so that,
 * inlined into step() for each padded mode count, the compiler sees fixed
 * loop bounds and keeps the state in registers. Its phases are marked
 * below. */
static inline __attribute__((always_inline)) int step_body(sys *S, double t, const int n, const int exact,
							   const int ns, const int nv)
{
	const int nl = S->nl;
	solver_place_axles(S, t);

	/* the beam: Newmark, D q1 = Rq with q1' = a1 q1 - pq; exact, q1 = p + b1 F1
	 * (Rq holds the modal force F1 known so far) with q1' = alpha q1 - pq */
	double pq[NP], pp[NP], ps[MAXS], Rq[NP], Rs[MAXS];
	if (exact)
		for (int j = 0; j < n; j += 4) {
			/* four at a time: as a plain loop, GCC would clear Rq with a
			 * slower rep stos */
			const v4 q = *(const v4u *)(S->q + j), qd = *(const v4u *)(S->qd + j), F = *(const v4u *)(S->F + j);
			const v4 p = *(const v4u *)(S->pa11 + j) * q + *(const v4u *)(S->pa12 + j) * qd +
				     *(const v4u *)(S->pb0 + j) * F;
			*(v4u *)(pp + j) = p;
			*(v4u *)(pq + j) = *(const v4u *)(S->alpha + j) * p - *(const v4u *)(S->pa21 + j) * q -
					   *(const v4u *)(S->pa22 + j) * qd - *(const v4u *)(S->pc0 + j) * F;
			*(v4u *)(Rq + j) = (v4){0.0};
		}
	else
		for (int j = 0; j < n; j++) {
			pq[j] = S->a1 * S->q[j] + S->qd[j];
			Rq[j] = S->ra[j] * S->q[j] + S->rb[j] * S->qd[j] + S->Mq[j] * S->qa[j];
		}
	/* the lumped DOFs. Newmark: E s1 = Rs with s1' = a1 s1 - ps. Exact:
	 * s1 = sig + L1s f1, s1' = sigv + L1v f1, f1 = fk + sum_e e_d y_e . q1 */
	double sig[MAXS] = {0.0}, sigv[MAXS] = {0.0}, fk[MAXS];
	if (exact) {
		lumped(S, LUMPED_KNOWN, NULL, NULL, NULL, sig, sigv, ns, nv);
		memset(fk, 0, sizeof(double) * ((ns + 3) & ~3)); /* as far as the lumped products read */
	} else {
		for (int i = 0; i < ns; i++) {
			ps[i] = S->a1 * S->s[i] + S->sd[i];
			Rs[i] = S->Ms[i] * (S->a0 * S->s[i] + S->a2 * S->sd[i] + S->sa[i]);
		}
		if (!S->mdiag)
			vehicle_inertia(S, Rs);
		for (int i = 0; i < S->nv; i++)
			for (int j = 0; j < S->nv; j++)
				Rs[i] += S->Cs[i][j] * ps[j];
	}

	/* links: damping part of C p and static loads; act[] lists
	 * the links that touch the beam this step, beam_f[] their force on it
	 * apart from the stiffness terms kept on the left */
	int act[MAXL], na = 0;
	double beam_f[MAXL];
	for (int e = 0; e < nl; e++) {
		const link *l = &S->lk[e];
		if (l->dof < 0) /* bare moving force */
			continue;
		/* the road under the tyre: k r + c r' (0 on a smooth road, r = 0 for TMDs) */
		double road = l->k * l->r + l->c * l->rd;
		if (exact) {
			/* the known part of k (w1 + r1) + c (w1' + r1') */
			double kappa = road - (l->on_beam ? l->c * dot(n, l->g, pq) : 0.0);
			fk[l->dof] += kappa;
			if (!l->on_beam)
				continue;
			beam_f[na] = l->load - kappa;
			act[na++] = e;
			continue;
		}
		double rel = ps[l->dof] - (l->on_beam ? dot(n, l->g, pq) : 0.0);
		Rs[l->dof] += l->c * rel + road;
		if (!l->on_beam)
			continue;
		beam_f[na] = -l->c * rel + l->load - road;
		act[na++] = e;
	}
	/* condense the lumped DOFs: Rq~ = Rq + sum_e (beam_f + k^_e (E^-1 Rs)_d) g_e,
	 * exact: + k s1_d + c s1'_d of the known part */
	double EinvRs[MAXS], s1k[MAXS], v1k[MAXS];
	if (exact)
		lumped(S, LUMPED_L1, fk, sig, sigv, s1k, v1k, ns, nv);
	else
		apply_einv(S, Rs, EinvRs);
	for (int e = 0; e < nl; e++) {
		const link *l = &S->lk[e];
		if (l->dof < 0 && l->on_beam)
			for (int j = 0; j < n; j++)
				Rq[j] += l->load * l->g[j];
	}
	for (int a = 0; a < na; a++) {
		int e = act[a];
		const link *l = &S->lk[e];
		double f = beam_f[a] + (exact ? l->k * s1k[l->dof] + l->c * v1k[l->dof] : S->khat[e] * EinvRs[l->dof]);
		for (int j = 0; j < n; j++)
			Rq[j] += f * l->g[j];
	}
	/* the moving links' y = k^ g + c v h, D^-1 g and W = Z Y^T rows */
	int nmov = 0;
	while (nmov < na && act[nmov] < S->nax)
		nmov++;
	for (int a = 0; a < nmov; a++) {
		int e = act[a];
		const link *l = &S->lk[e];
		/* four modes at a time (n is padded): the compiler cannot tell
		 * that the rows written do not alias g and h */
		const double k = l->k, c = l->c, cv = l->c * l->v;
		for (int j = 0; j < n; j += 4) {
			const v4 g = *(const v4u *)(l->g + j), h = *(const v4u *)(l->h + j);
			*(v4u *)(S->y[e] + j) = (k + *(const v4u *)(S->alpha + j) * c) * g + cv * h;
			*(v4u *)(S->DG[e] + j) = *(const v4u *)(S->Dinv + j) * g;
		}
	}
	if (nmov == 1) {
		int e = act[0];
		double z = S->Z[e][e];
		for (int j = 0; j < n; j++)
			S->W[e][j] = z * S->y[e][j];
	} else {
		/* row by row of y, the row's sums held in registers (n / 4
		 * vectors) until it is complete */
		for (int a = 0; a < nmov; a++) {
			int e = act[a];
			v4 w[NP / 4];
			const double z0 = S->Z[e][act[0]], *y0 = S->y[act[0]];
			for (int g = 0; g < n / 4; g++)
				w[g] = z0 * *(const v4u *)(y0 + 4 * g);
			for (int b = 1; b < nmov; b++) {
				const double z = S->Z[e][act[b]], *yb = S->y[act[b]];
				for (int g = 0; g < n / 4; g++)
					w[g] += z * *(const v4u *)(yb + 4 * g);
			}
			for (int g = 0; g < n / 4; g++)
				*(v4u *)(S->W[e] + 4 * g) = w[g];
		}
	}

	/* Woodbury: (D + G W) q = Rq~ with W = Z Y^T over the active links */
	double cap[MAXL][MAXL], rhs[MAXL], u[NP];
	if (exact)
		for (int j = 0; j < n; j++)
			u[j] = pp[j] + S->Dinv[j] * Rq[j];
	else
		for (int j = 0; j < n; j++)
			u[j] = S->Dinv[j] * Rq[j];
	for (int a = 0; a < na; a++) {
		int e = act[a];
		for (int b = 0; b < na; b++) {
			int f = act[b];
			cap[a][b] = e >= S->nax && f >= S->nax ? S->cap_tmd[e][f]
							       : (a == b) + dot(n, S->W[e], S->DG[f]);
		}
		rhs[a] = dot(n, S->W[e], u);
	}
	if (na && solve_small(na, cap, rhs))
		return VBIX_ENUMERIC;
	double *qn = u; /* q1 = u - sum_a DG_a rhs_a, in place */
	for (int a = 0; a < na; a++) {
		const double *dg = S->DG[act[a]];
		for (int j = 0; j < n; j++)
			qn[j] -= dg[j] * rhs[a];
	}
	/* back-substitute the lumped DOFs: E s = Rs + sum_e e_d (y_e . q) */
	double sn[MAXS];
	if (exact) {
		for (int a = 0; a < na; a++)
			fk[S->lk[act[a]].dof] += dot(n, S->y[act[a]], qn);
		lumped(S, LUMPED_L1, fk, sig, sigv, S->s, S->sd, ns, nv);
		lumped(S, LUMPED_ACCEL, fk, NULL, NULL, NULL, NULL, ns, nv);
		memcpy(S->fl, fk, sizeof(double) * ns);
	} else {
		for (int a = 0; a < na; a++)
			Rs[S->lk[act[a]].dof] += dot(n, S->y[act[a]], qn);
		apply_einv(S, Rs, sn);
	}
	const double hdt = 0.5 * S->dt;
	if (exact) {
		/* F1 = the known force less the links' stiffness part G W q1 */
		for (int a = 0; a < na; a++) {
			const double *g = S->lk[act[a]].g;
			for (int j = 0; j < n; j++)
				Rq[j] -= g[j] * rhs[a];
		}
		for (int j = 0; j < n; j++) {
			double vn = S->alpha[j] * qn[j] - pq[j];
			S->F[j] = Rq[j];
			S->qa[j] = (Rq[j] - S->Cq[j] * vn - S->Kq[j] * qn[j]) * S->iMq[j];
			S->qd[j] = vn;
			S->q[j] = qn[j];
		}
	} else {
		/* Newmark updates */
		for (int j = 0; j < n; j++) {
			double an = S->a0 * (qn[j] - S->q[j]) - S->a2 * S->qd[j] - S->qa[j];
			S->qd[j] += hdt * (S->qa[j] + an);
			S->qa[j] = an;
			S->q[j] = qn[j];
		}
	}
	if (!exact)
		for (int i = 0; i < ns; i++) {
			double an = S->a0 * (sn[i] - S->s[i]) - S->a2 * S->sd[i] - S->sa[i];
			S->sd[i] += hdt * (S->sa[i] + an);
			S->sa[i] = an;
			S->s[i] = sn[i];
		}
	observe(S, n);
	return VBIX_OK;
}

/* The step with the padded mode count known at compile time for the usual
 * sizes: loops of fixed length unroll and vectorise without tails. */
/* The exact step for a padded mode count n and ns lumped DOFs fixed at
 * compile time where they are usual (a quarter car with or without a TMD,
 * truck5 with one). */
static inline __attribute__((always_inline)) int step_exact_n(sys *S, double t, const int n)
{
	switch (S->ns) {
	case 2:
		return step_body(S, t, n, 1, 2, -1);
	case 3:
		return step_body(S, t, n, 1, 3, -1);
	default:
		return step_body(S, t, n, 1, S->ns, -1);
	}
}

/* The same for truck5 with a TMD (8 + 1 lumped DOFs in uncoupled blocks),
 * on its own so that the quarter car's code stays as it was. */
SOLVER_HOT static __attribute__((noinline)) int step_exact_truck(sys *S, double t)
{
	switch (S->np) {
	case 8:
		return step_body(S, t, 8, 1, 9, 8);
	case 12:
		return step_body(S, t, 12, 1, 9, 8);
	case 16:
		return step_body(S, t, 16, 1, 9, 8);
	default:
		return step_body(S, t, S->np, 1, 9, 8);
	}
}

SOLVER_HOT static int step_exact(sys *S, double t)
{
	if (S->ns == 9 && S->nv == 8 && S->lblock)
		return step_exact_truck(S, t);
	switch (S->np) {
	case 4:
		return step_exact_n(S, t, 4);
	case 8:
		return step_exact_n(S, t, 8);
	case 12:
		return step_exact_n(S, t, 12);
	case 16:
		return step_exact_n(S, t, 16);
	case 20:
		return step_exact_n(S, t, 20);
	default:
		return step_body(S, t, S->np, 1, S->ns, -1);
	}
}

SOLVER_HOT static int step_newmark(sys *S, double t)
{
	switch (S->np) {
	case 4:
		return step_body(S, t, 4, 0, S->ns, -1);
	case 8:
		return step_body(S, t, 8, 0, S->ns, -1);
	case 12:
		return step_body(S, t, 12, 0, S->ns, -1);
	case 16:
		return step_body(S, t, 16, 0, S->ns, -1);
	case 20:
		return step_body(S, t, 20, 0, S->ns, -1);
	default:
		return step_body(S, t, S->np, 0, S->ns, -1);
	}
}

int solver_step(sys *S, double t)
{
	return S->exact ? step_exact(S, t) : step_newmark(S, t);
}

/* The modal force of the state, from the equations of motion (N): what
 * the exact step takes as the load at the start of the next step. */
static void modal_force(sys *S)
{
	for (int j = 0; j < S->n; j++)
		S->F[j] = S->Mq[j] * S->qa[j] + S->Cq[j] * S->qd[j] + S->Kq[j] * S->q[j];
	if (!S->exact)
		return;
	/* and the link forces on the lumped DOFs, M s'' + Ct s' + Kt s */
	for (int i = 0; i < S->ns; i++) {
		double f = 0.0;
		for (int j = 0; j < S->ns; j++) {
			const double mij = i < S->nv && j < S->nv ? S->m->veh.M[i][j] : (i == j) * S->Ms[i];
			f += mij * S->sa[j] + S->Ct[i][j] * S->sd[j] + S->Kt[i][j] * S->s[j];
		}
		S->fl[i] = f;
	}
}

/* The links' forces on the lumped DOFs, f = k (w + r) + c (w' + r') with
 * w the beam under the link (0 on the road), into f (N), and the lumped
 * DOFs' accelerations from them, sa = M^-1 (f - Ct s' - Kt s). */
static void lumped_forces(sys *S, double *f)
{
	for (int i = 0; i < S->ns; i++)
		f[i] = 0.0;
	for (int e = 0; e < S->nl; e++) {
		const link *l = &S->lk[e];
		if (l->dof < 0)
			continue;
		double u = l->r, ud = l->rd;
		if (l->on_beam)
			u += dot(S->n, l->g, S->q), ud += dot(S->n, l->g, S->qd) + l->v * dot(S->n, l->h, S->q);
		f[l->dof] += l->k * u + l->c * ud;
	}
	double r[MAXS];
	for (int i = 0; i < S->ns; i++) {
		double a = f[i];
		for (int j = 0; j < S->ns; j++)
			a -= S->Ct[i][j] * S->sd[j] + S->Kt[i][j] * S->s[j];
		r[i] = a;
	}
	for (int i = 0; i < S->ns; i++) {
		double a = 0.0;
		for (int j = 0; j < S->ns; j++)
			a += S->Minv[i][j] * r[j];
		S->sa[i] = a;
	}
}

/* The vehicle leaves the span at the passage's last sample: its axles
 * still on the span there go onto the road. Their contact's rate jumps
 * with the convective term (the beam's end slope times v), and with it the
 * lumped DOFs' accelerations: those just after are the free phase's first.
 * 1 if any axle left. */
static int leave_span(sys *S)
{
	if (S->m->kin.stopped) /* it stays where it stopped */
		return 0;
	int left = 0;
	for (int e = 0; e < S->nax; e++) {
		link *l = &S->lk[e];
		if (l->on_beam && l->dof >= 0) {
			l->on_beam = 0;
			memset(l->g, 0, sizeof(double) * S->n);
			memset(l->h, 0, sizeof(double) * S->n);
			left = 1;
		}
	}
	if (!left)
		return 0;
	double f[MAXS];
	lumped_forces(S, f);
	modal_force(S);
	return 1;
}

double solver_link_force(const sys *S, int e)
{
	const link *l = &S->lk[e];
	if (l->dof < 0)
		return l->load;
	double w = 0.0, wd = 0.0;
	if (l->on_beam) {
		double d[2];
		dot_pair(S->np, l->g, S->q, S->qd, d);
		w = d[0], wd = d[1];
		if (l->v != 0.0) /* the convective term */
			wd += l->v * dot(S->n, l->h, S->q);
	}
	return l->load + l->k * (S->s[l->dof] - w - l->r) + l->c * (S->sd[l->dof] - wd - l->rd);
}

void solver_set_state(sys *S)
{
	lumped_forces(S, S->fl);
	for (int j = 0; j < S->np; j++)
		S->F[j] = 0.0;
	for (int e = 0; e < S->nl; e++) {
		const link *l = &S->lk[e];
		if (!l->on_beam)
			continue;
		const double f = solver_link_force(S, e);
		for (int j = 0; j < S->n; j++)
			S->F[j] += f * l->g[j];
	}
	for (int j = 0; j < S->n; j++)
		S->qa[j] = (S->F[j] - S->Cq[j] * S->qd[j] - S->Kq[j] * S->q[j]) * S->iMq[j];
	observe(S, S->np);
}

int solver_run(const vbix_model *m, int with_tmd, vbix_case_result *res, vbix_history *hist,
	       const vbix_history_opts *opts, vbix_error *err)
{
	long n_pass, n_total;
	vbix_model_steps(m, &n_pass, &n_total);
	if (hist)
		memset(hist, 0, sizeof *hist); /* so that it can be released on any failure */
	out_state *o = malloc(sizeof *o);
	sys *S = malloc(sizeof *S);
	int rc = !o || !S ? vbix_fail(err, VBIX_ENOMEM, "out of memory") : VBIX_OK;
	if (!rc)
		rc = out_open(o, res, hist, opts, m, with_tmd ? m->ntmd : 0, m->n, n_total, err);
	if (!rc)
		rc = solver_setup(S, m, with_tmd, m->dt, err);
	if (!rc)
		solver_record_mids(S, o);
	double amin[VEHICLE_MAX_AXLES];
	for (int a = 0; a < VEHICLE_MAX_AXLES; a++)
		amin[a] = INFINITY;
	if (!rc)
		rc = solver_initial_state(S, err);
	if (!rc) {
		modal_force(S);
		observe(S, S->np);
		rc = solver_record(S, o, 0.0, 0, 1, amin, err);
		for (long k = 1; k <= n_total && !rc; k++) {
			double t = k <= n_pass ? k * m->dt : m->kin.t_end + (k - n_pass) * m->dt_free;
			if (k == n_pass + 1 && m->dt_free != m->dt)
				rc = solver_restep(S, m, with_tmd, m->dt_free, err);
			if (rc)
				break;
			if (k == n_pass + 1 && !m->free_stepwise && solver_free_applies(S, n_total - n_pass)) {
				rc = solver_free_run(S, o, k, n_total, m->kin.t_end, m->dt_free, err);
				break;
			}
			if (solver_step(S, t))
				rc = vbix_fail(err, VBIX_ENUMERIC, "solver: singular system at t = %g s (step %ld)",
					       t, k);
			else
				rc = solver_record(S, o, t, k, k < n_pass ? 1 : k > n_pass ? 0 : n_total > n_pass ? 2 : 1, amin, err);
			if (!rc && k == n_pass && n_total > n_pass && S->exact && leave_span(S))
				rc = solver_record(S, o, t, k, 3, amin, err);
		}
	}
	if (!rc)
		rc = out_close(o, m->veh.weight, err);
	if (!rc)
		solver_axle_minima(m, amin, res);
	if (rc && hist)
		vbix_history_free(hist);
	free(S);
	free(o);
	return rc;
}
