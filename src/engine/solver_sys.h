/* The inside of the time integrator (docs/physics.md §7), shared by
 * solver.c (setup, steps, outputs) and solver_start.c (the state at t = 0):
 * the links between the lumped DOFs and the beam, and the step's state. */
#ifndef VBIX_SOLVER_SYS_H
#define VBIX_SOLVER_SYS_H

#include "hot.h"
#include "model_internal.h"
#include "solver_out.h"

#define MAXS (VEHICLE_MAX_DOF + VBIX_MAX_TMDS)   /* lumped DOFs */
#define MAXL (VEHICLE_MAX_AXLES + VBIX_MAX_TMDS) /* links */
/* per-mode arrays are padded with zeros to a multiple of 4 */
#define NP ((VBIX_MAX_MODES + 3) & ~3)


/* A spring-dashpot between lumped DOF `dof` and the beam point whose
 * modal vector is g (zero when the point is on the rigid road). */
typedef struct {
	int dof; /* lumped DOF index, or -1 for a bare moving force */
	double k, c;
	double *g, *h; /* Phi(x) and Phi'(x) at the contact, n each */
	double v;      /* speed of the contact point along the beam (convective term) */
	double load;   /* static load carried onto the beam, N */
	int on_beam;
	int axle;     /* axle index, -1 for a TMD */
	double d;     /* m, behind axle 1 */
	double x;     /* m, where the axle is this step */
	double r, rd; /* road displacement under the tyre (m, downward) and its rate (m/s) */
} link;

typedef struct {
	const vbix_model *m;
	int n, np, ns, nl, nv, ntmd; /* np: n padded to a multiple of 4 */
	double dt, a0, a1, a2;
	/* beam */
	double Mq[NP], Cq[NP], Kq[NP], Dinv[NP];
	/* Newmark right-hand side M (a0 q + a2 q' + q'') + C (a1 q + q') = ra q + rb q' + Mq q'' */
	double ra[NP], rb[NP];
	/* exact stepping (docs/physics.md §7.6): each mode's propagator over dt,
	 * Dinv = b1 and alpha = c1 / b1, so that q1' = alpha q1 + beta; F the
	 * modal force at the current step, N. Newmark: alpha = a1. */
	int exact;
	/* 1 when Lss..Minv below are zero outside the vehicle's block (rows and
	 * columns 0..nv-1) and each TMD's diagonal entry. Here, in exact's
	 * padding, so that the arrays keep their offsets: an int among them
	 * moved LaT.. by 8 bytes and the quarter car's step ran 6-9 % slower
	 * (bench); forcing every array to 32 bytes was slower still */
	int lblock;
	double pa11[NP], pa12[NP], pb0[NP], pa21[NP], pa22[NP], pc0[NP], alpha[NP], iMq[NP];
	double F[NP];
	/* exact stepping of the lumped DOFs (propagator_block_make): over dt,
	 * s1 = Lss s0 + Lsv s0' + L0s f0 + L1s f1, s1' likewise (Lv*), f the
	 * link forces on them k (w + r) + c (w' + r'); Kt, Ct with the links'
	 * springs and dashpots to the beam or road, Minv; fl the current f */
	double Lss[MAXS][MAXS], Lsv[MAXS][MAXS], L0s[MAXS][MAXS], L1s[MAXS][MAXS];
	double Lvs[MAXS][MAXS], Lvv[MAXS][MAXS], L0v[MAXS][MAXS], L1v[MAXS][MAXS];
	double Kt[MAXS][MAXS], Ct[MAXS][MAXS], Minv[MAXS][MAXS];
	double fl[MAXS];
	/* the exact step's lumped products column by column, each column's rows
	 * padded to a multiple of 4 (zeros beyond ns): LaT[k MAXS + j] is column
	 * j of Lss, Lsv, L0s (k = 0, 1, 2) in rows 0..ns-1 and of Lvs, Lvv, L0v
	 * in rows MAXS.., L1T[j] of L1s and L1v alike, RT[j] of Ct and RT[MAXS +
	 * j] of Kt, MinvT[j] of Minv */
	double LaT[3 * MAXS][2 * MAXS], L1T[MAXS][2 * MAXS], RT[2 * MAXS][MAXS], MinvT[MAXS][MAXS];
	double phi_obs[NP];
	/* lumped: Ms the diagonal of the mass matrix, Mv the vehicle's full one
	 * when it has off-diagonal terms (mdiag = 0: the semi-trailer) */
	double Ms[MAXS], Cs[MAXS][MAXS], Einv[MAXS][MAXS];
	int mdiag;
	double Mv[VEHICLE_MAX_DOF][VEHICLE_MAX_DOF];
	link lk[MAXL];
	double Z[MAXL][MAXL];
	double gbuf[MAXL][NP], hbuf[MAXL][NP];
	/* per link: k^ = k + a1 c, y_j = (k + alpha_j c) g_j + c v h_j,
	 * W = Z Y^T row, DG = D^-1 g;
	 * constant for TMD links (computed once), per step for axles */
	int nax; /* links 0..nax-1 are axles, nax..nl-1 TMDs */
	double khat[MAXL];
	double y[MAXL][NP], W[MAXL][NP], DG[MAXL][NP];
	double cap_tmd[MAXL][MAXL]; /* I + W DG^T among TMD links */
	double x_ref, v_ref;        /* vehicle position and speed at the current step */
	double obs[3];              /* bridge displacement, velocity, acceleration at x_obs */
	double wt[VBIX_MAX_TMDS];   /* beam displacement under each TMD */
	/* the last sample, for the load effects when an axle crosses a section
	 * between samples (solver.c, cross_sections) */
	double prev_q[NP], prev_qd[NP], prev_fa[MAXL], prev_ftmd[MAXL], prev_x[MAXL], prev_t;
	int have_prev;
	/* state */
	double q[NP], qd[NP], qa[NP];
	double s[MAXS], sd[MAXS], sa[MAXS];
	/* the scheme's own trajectory between passage samples (exact stepping,
	 * solver_record.c, mid_sample): each mode's and the lumped blocks'
	 * propagators over dt / 2, and the states at the two samples before
	 * the last (keep[nkeep & 1] the older) */
	double hpa11[NP], hpa12[NP], hpb0[NP], hpb1[NP], hpa21[NP], hpa22[NP], hpc0[NP], hpc1[NP];
	double hLss[MAXS][MAXS], hLsv[MAXS][MAXS], hL0s[MAXS][MAXS], hL1s[MAXS][MAXS];
	double hLvs[MAXS][MAXS], hLvv[MAXS][MAXS], hL0v[MAXS][MAXS], hL1v[MAXS][MAXS];
	struct {
		double t, q[NP], qd[NP], F[NP], s[MAXS], sd[MAXS], fl[MAXS];
	} keep[2];
	long nkeep;
} sys;

/* For functions that copy a few doubles every step: GCC would turn the
 * loops into memcpy calls that cost more than the copies (callgrind:
 * 150 000 instructions a passage). */
#if defined(__GNUC__) && !defined(__clang__)
#define INLINE_COPIES __attribute__((optimize("no-tree-loop-distribute-patterns")))
#else
#define INLINE_COPIES
#endif


/* A reduction the compiler may vectorise (-fopenmp-simd): strict IEEE
 * order would otherwise forbid it. */
static inline __attribute__((always_inline)) double dot(int n, const double *restrict a, const double *restrict b)
{
	double s = 0.0;
#pragma omp simd reduction(+ : s)
	for (int i = 0; i < n; i++)
		s += a[i] * b[i];
	return s;
}

/* In-place inverse of the n x n matrix a by Gauss-Jordan into inv; 0 on
 * success. */
int solver_invert(int n, double a[MAXS][MAXS], double inv[MAXS][MAXS]);

/* The step matrices of S for model m (with or without its TMDs) and a
 * step dt (s); clears the state (solver_setup.c). */
int solver_setup(sys *S, const vbix_model *m, int with_tmd, double dt, vbix_error *err);

/* The same for a new step dt (s), carrying S's state over. */
int solver_restep(sys *S, const vbix_model *m, int with_tmd, double dt, vbix_error *err);

/* Places the vehicle and its axles at time t (s): positions, modal vectors
 * where they touch the beam (zero on the rigid road), the road under them. */
void solver_place_axles(sys *S, double t);

/* One step of S to t (s), exact or Newmark as S was set up; 0 on success. */
int solver_step(sys *S, double t);

/* The force of link e on the beam or road under it, N (downward): its
 * static load plus its spring and dashpot, P + k (s - w - r) + c (s' - w'
 * - r') with w the beam under it (0 off the span); P for a bare force. */
double solver_link_force(const sys *S, int e);

/* Completes the state from q, q', s, s' (the links' forces F and fl, the
 * accelerations qa and sa, the bridge at x_obs): what a step leaves. */
void solver_set_state(sys *S);

/* Where solver_sample puts what the sample points to. */
typedef struct {
	double fx[MAXL], ff[MAXL], fs[MAXL], fa[VEHICLE_MAX_AXLES], stroke[VBIX_MAX_TMDS];
	const double *fg[MAXL];
} solver_sample_buf;

/* The sample of the current state at t (s) into smp (pointing into b):
 * the bridge at x_obs, the vehicle, the contact forces, the loads on the
 * beam, the strokes; amin[] takes the axles' contact forces on the span. */
void solver_sample(sys *S, double t, out_sample *smp, solver_sample_buf *b, double *amin);

/* The same, away from the run's reductions (the axles' minima untouched),
 * with the load effects of o into lv (out_load_values' layout) and the
 * moment and shear at sim.x_obs into smp's values when o has them. */
void solver_sample_loads(sys *S, const out_state *o, double t, out_sample *smp, solver_sample_buf *b, double *lv);

/* Hands the state after step k at t (s) to the outputs o (in_passage as
 * out_record); amin[] tracks each axle's smallest contact force (N). */
int solver_record(sys *S, out_state *o, double t, long k, int in_passage, double *amin, vbix_error *err);

/* Lets the outputs o refine the passage's peaks on the exact scheme's
 * trajectory between samples (out_refine): the middle of a step from the
 * states S keeps at the samples, where the passage's step samples the
 * bridge's modes coarser than 20 a period (model.c; nothing for Newmark),
 * and the free phase's too where it keeps that step (model.c, mid_free). */
void solver_record_mids(sys *S, out_state *o);

/* Keeps the state of sample k at t (s), for the middle of the steps after
 * it (solver_mid_state). */
void solver_keep_state(sys *S, long k, double t);

/* The middle of the step from sample k - 1 to sample k on the exact
 * scheme's own trajectory (docs/physics.md §7.6) into S's q, q', s, s'
 * (nothing else of S is updated): over half a step from the state kept at
 * k - 1 under the step's load, linear from its value at k - 1 to the mean
 * of both ends, with no solve. k is the last sample (S's state, kept as
 * S->nkeep + 1) or the one before; 1 (S untouched) for any other. */
int solver_mid_state(sys *S, long k);

/* Each axle's minimum contact force into res from amin (N). */
void solver_axle_minima(const vbix_model *m, const double *amin, vbix_case_result *res);

/* The state at t = 0 (docs/physics.md §7.4, §10.1). */
int solver_initial_state(sys *S, vbix_error *err);

#endif
