/* The free phase as one affine map (docs/physics.md §7.7). Once every axle
 * is off the span, the bridge, its TMDs and the vehicle are linear and
 * time-invariant: the exact step is a fixed map of the state
 * z = (q, q', s, s') and of the road under the axles (u), z1 = P (z0, u0,
 * u1) + p, and every output of a sample is affine in them,
 * y = C (z, u) + c. Both are read off the solver's own
 * step and sample by stepping unit states, so the physics is written once;
 * a step then costs one small matrix-vector product. Where the outputs
 * refine the free phase's peaks between samples (a smooth road, at the
 * passage's step), the outputs at the middle of a step are read off the
 * same way (solver_mid_state) into a second map, used near peaks only. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "solver_free.h"

/* The map: rows nz + ny of the input's length nxp (padded with zeros to a
 * multiple of 4), out = A x + b: the next state z1 = P x + p, then the
 * outputs there, y = C (z1, u1) + c (outputs' order: the peaks' values,
 * fc, the axles' forces, the strokes, the load effects). On a rough road
 * the vehicle is driven by it: the road under the axles at both ends of
 * the step enters as u0 and u1. */
/* Groups of 4 rows g0 <= g < g0 + ng of a map, all over the nv groups of
 * 4 columns from c0: their coefficients a, 4 nv a row, row after row. */
typedef struct {
	int g0, ng, c0, nv;
	const double *a;
} free_seg;

typedef struct {
	int nz, ny, rows; /* rows: nz + ny padded with zero rows to a multiple of 4 */
	int zv, yb;       /* where the vehicle's block starts in z and the bridge's outputs in y */
	int nu, nx, nxp;  /* the road (r, r') under each axle, nu values (0 on a smooth road), and the
			   * map's input x = (z0, u0, u1) of the step from t0 to t1, nx values, padded to nxp */
	int nax, ntmd, nloads;
	int dense; /* the map taken in full (affine), else run by run (affine_segs) */
	double *A, *b;
	/* each group of 4 rows g only has non-zero coefficients in the groups
	 * of 4 columns lo[g] <= j < hi[g] */
	int *lo, *hi;
	/* for the larger maps (affine_segs), the runs of groups of rows over
	 * the same groups of columns, the state's apart from the outputs', each
	 * with its coefficients packed (NULL for the smaller) */
	free_seg *seg;
	int nseg;
	double *Ap;
	/* the outputs at the middle of the step, y = Am x + bm (rows 4-padded
	 * ny, nxp columns), when the outputs refine the free phase's peaks on
	 * them (out_state.mid_free; smooth road); NULL otherwise */
	double *Am, *bm;
} free_map;

/* the smallest and largest maps (groups of 4 columns) that affine takes in full */
#define AFFINE_DENSE_MIN 6
#define AFFINE_DENSE_MAX 8

/* The outputs y: first the vehicle's (the body's and the wheel's peaks,
 * fc, the axles' forces), then the bridge's (its peaks, the strokes, the
 * load effects), so that the vehicle's rows follow its state's in the map
 * and the bridge's come together. */
enum { Y_NVP = VBIX_WHEEL_ACC - VBIX_BODY_DISP + 1, Y_FC = Y_NVP, Y_FA = Y_FC + 1, Y_NBP = VBIX_NPEAK - Y_NVP };
_Static_assert(VBIX_BRIDGE_DISP == 0 && VBIX_BODY_DISP == 3 && VBIX_MOMENT == VBIX_WHEEL_ACC + 1 &&
		       VBIX_SHEAR == VBIX_NPEAK - 1,
	       "the vehicle's peaks lie between the bridge's");

/* Where the bridge's peaks start in y, after the vehicle's outputs. */
static int y_bridge(const free_map *fm)
{
	return fm->yb;
}

/* The peaks val into y, and back. */
static void peaks_to_y(const free_map *fm, const double *val, double *y)
{
	double *yb = y + y_bridge(fm);
	memcpy(yb, val, sizeof(double) * VBIX_BODY_DISP);
	memcpy(y, val + VBIX_BODY_DISP, sizeof(double) * Y_NVP);
	memcpy(yb + VBIX_BODY_DISP, val + VBIX_MOMENT, sizeof(double) * (VBIX_NPEAK - VBIX_MOMENT));
}

static void peaks_from_y(const free_map *fm, const double *y, double *val)
{
	const double *yb = y + y_bridge(fm);
	memcpy(val, yb, sizeof(double) * VBIX_BODY_DISP);
	memcpy(val + VBIX_BODY_DISP, y, sizeof(double) * Y_NVP);
	memcpy(val + VBIX_MOMENT, yb + VBIX_BODY_DISP, sizeof(double) * (VBIX_NPEAK - VBIX_MOMENT));
}

/* z = (q, q', the TMDs' s and s', the vehicle's s and s' from fm's zv;
 * nz values): once the axles are off the span the bridge with its TMDs
 * and the vehicle are two uncoupled blocks, each in consecutive columns of
 * the map (zeros between them and after them). */
static void get_z(const sys *S, const free_map *fm, double *z)
{
	const int n = S->n, nv = S->nv, nt = S->ntmd, zv = fm->zv;
	memcpy(z, S->q, sizeof(double) * n);
	memcpy(z + n, S->qd, sizeof(double) * n);
	memcpy(z + 2 * n, S->s + nv, sizeof(double) * nt);
	memcpy(z + 2 * n + nt, S->sd + nv, sizeof(double) * nt);
	for (int i = 2 * (n + nt); i < zv; i++)
		z[i] = 0.0;
	memcpy(z + zv, S->s, sizeof(double) * nv);
	memcpy(z + zv + nv, S->sd, sizeof(double) * nv);
	for (int i = zv + 2 * nv; i < fm->nz; i++)
		z[i] = 0.0;
}

static void put_z(sys *S, int zv, const double *z)
{
	const int n = S->n, nv = S->nv, nt = S->ntmd;
	memcpy(S->q, z, sizeof(double) * n);
	memcpy(S->qd, z + n, sizeof(double) * n);
	memcpy(S->s + nv, z + 2 * n, sizeof(double) * nt);
	memcpy(S->sd + nv, z + 2 * n + nt, sizeof(double) * nt);
	memcpy(S->s, z + zv, sizeof(double) * nv);
	memcpy(S->sd, z + zv + nv, sizeof(double) * nv);
	solver_set_state(S);
}

/* The outputs y of S's state at t (s), in free_map's order. */
static void outputs(sys *S, const out_state *o, const free_map *fm, double t, double *y)
{
	out_sample smp;
	solver_sample_buf b;
	double *stroke = y + y_bridge(fm) + Y_NBP, *lv = stroke + fm->ntmd;
	solver_sample_loads(S, o, t, &smp, &b, lv);
	peaks_to_y(fm, smp.val, y);
	y[Y_FC] = smp.fc;
	memcpy(y + Y_FA, b.fa, sizeof(double) * fm->nax);
	memcpy(stroke, b.stroke, sizeof(double) * fm->ntmd);
}

/* The road under each axle, (r, r') a pair, into u or from it. */
static void get_road(const sys *S, double *u)
{
	for (int a = 0; a < S->nax; a++)
		u[2 * a] = S->lk[a].r, u[2 * a + 1] = S->lk[a].rd;
}

static void set_road(sys *S, const double *u, int nu)
{
	for (int a = 0; 2 * a < nu; a++)
		S->lk[a].r = u[2 * a], S->lk[a].rd = u[2 * a + 1];
}

/* The vehicle's place and speed at t (s) into *x and *v and the road
 * (r, r') under each axle (nu values; none on a smooth road, rg NULL) into
 * u and u_next, as solver_place_axles finds them: all the free phase needs
 * of it, the axles being off the span. */
static void free_road(const sys *S, const road_grid *rg, double t, double *x, double *v, double *u, double *u_next,
		      int nu)
{
	const vbix_model *m = S->m;
	vehicle_motion(m->p.x0, m->p.v0, m->p.acc, &m->kin, t, x, v);
	for (int a = 0; 2 * a < nu; a++) {
		const double xa = *x - S->lk[a].d;
		double r, drdx;
		if (!road_grid_at(rg, xa, &r, &drdx))
			road_at(m->road, xa, &r, &drdx);
		u[2 * a] = u_next[2 * a] = r;
		u[2 * a + 1] = u_next[2 * a + 1] = *v * drdx;
	}
}

/* The groups of 4 columns of each group of 4 rows of fm->A with a
 * non-zero coefficient, from the first (lo) to one past the last (hi);
 * lo = hi = 0 for zero rows. */
static int map_ranges(free_map *fm)
{
	const int nxp = fm->nxp, ng = fm->rows / 4;
	fm->lo = malloc(sizeof(int) * (size_t)ng);
	fm->hi = malloc(sizeof(int) * (size_t)ng);
	if (!fm->lo || !fm->hi)
		return VBIX_ENOMEM;
	for (int g = 0; g < ng; g++) {
		int lo = nxp, hi = 0;
		for (int r = 4 * g; r < 4 * g + 4; r++)
			for (int i = 0; i < nxp; i++)
				if (fm->A[(size_t)r * (size_t)nxp + (size_t)i] != 0.0) {
					lo = i < lo ? i : lo;
					hi = i + 1 > hi ? i + 1 : hi;
				}
		fm->lo[g] = hi ? lo / 4 : 0;
		fm->hi[g] = (hi + 3) / 4;
	}
	return VBIX_OK;
}

/* For a map that affine does not take in full, its runs of groups of rows
 * (map_ranges) with their coefficients packed, for affine_segs: a run
 * ends where the groups of columns change and where the state's rows end. */
static int map_segs(free_map *fm)
{
	const int nxp = fm->nxp, ng = fm->rows / 4;
	if (fm->dense)
		return VBIX_OK;
	size_t na = 0;
	for (int g = 0; g < ng; g++)
		na += 16 * (size_t)(fm->hi[g] - fm->lo[g]);
	fm->seg = malloc(sizeof *fm->seg * (size_t)ng);
	fm->Ap = malloc(sizeof(double) * (na ? na : 1));
	if (!fm->seg || !fm->Ap)
		return VBIX_ENOMEM;
	double *a = fm->Ap;
	for (int g = 0; g < ng; g++) {
		const int c0 = fm->lo[g], nv = fm->hi[g] - c0;
		if (!g || 4 * g == fm->nz || c0 != fm->seg[fm->nseg - 1].c0 || nv != fm->seg[fm->nseg - 1].nv)
			fm->seg[fm->nseg++] = (free_seg){g, 0, c0, nv, a};
		fm->seg[fm->nseg - 1].ng++;
		for (int r = 4 * g; r < 4 * g + 4; r++, a += 4 * nv)
			memcpy(a, fm->A + (size_t)r * (size_t)nxp + 4 * (size_t)c0, sizeof(double) * 4 * (size_t)nv);
	}
	return VBIX_OK;
}

/* Column i of a state's map Z (rows ldz apart) from w's state after
 * probe i, less the constant part z0 that probe -1 (the zero input) gave
 * (x: room for the state). */
static void probe_column(const sys *w, const free_map *fm, int i, double *x, double *Z, int ldz, double *z0)
{
	get_z(w, fm, x);
	for (int r = 0; r < fm->nz; r++) {
		if (i < 0)
			z0[r] = x[r];
		else
			Z[r * ldz + i] = x[r] - z0[r];
	}
}

/* The rows (nxp apart) and constants b of the outputs y = C (z, u) + c
 * of a state z = Z x + z0 over fm's input x (Z: nz rows ldz apart): the
 * outputs' part through z; the road u's own part is the caller's. */
static void outputs_of(const free_map *fm, const double *restrict C, const double *restrict c,
		       const double *restrict Z, int ldz, const double *restrict z0, double *restrict rows,
		       double *restrict b)
{
	const int nz = fm->nz, nc = nz + fm->nu, nx = fm->nx;
	for (int r = 0; r < fm->ny; r++) {
		double *restrict row = rows + (size_t)r * (size_t)fm->nxp;
		double sb = c[r];
		for (int k = 0; k < nz; k++) {
			const double crk = C[r * nc + k], *restrict zk = Z + (size_t)k * (size_t)ldz;
			sb += crk * z0[k];
			for (int i = 0; i < nx; i++)
				row[i] += crk * zk[i];
		}
		b[r] = sb;
	}
}

/* The map's layout for S and the outputs o: where its blocks lie in its
 * input and its rows. Where the map is taken group by group
 * (affine_segs), the bridge's block of z, the vehicle's and the vehicle's
 * outputs are padded with zeros to a multiple of 4, so that no group of 4
 * rows or columns mixes the bridge and the vehicle or the state and the
 * outputs. */
static void map_layout(const sys *S, const out_state *o, free_map *fm)
{
	const int nb = 2 * (S->n + S->ntmd), nu = S->m->road ? 2 * S->nax : 0;
	const int nx = (nb + 2 * S->nv + 2 * nu + 3) / 4;
	fm->dense = nx >= AFFINE_DENSE_MIN && nx <= AFFINE_DENSE_MAX;
	const int pad = !fm->dense;
	fm->nu = nu, fm->nax = S->nax, fm->ntmd = S->ntmd;
	fm->zv = pad ? (nb + 3) & ~3 : nb;
	fm->nz = pad ? (fm->zv + 2 * S->nv + 3) & ~3 : fm->zv + 2 * S->nv;
	fm->nx = fm->nz + 2 * nu, fm->nxp = (fm->nx + 3) & ~3;
	fm->yb = pad ? ((fm->nz + Y_FA + S->nax + 3) & ~3) - fm->nz : Y_FA + S->nax;
	fm->nloads = o->with_loads ? out_load_count(o) : 0;
	fm->ny = fm->yb + Y_NBP + fm->ntmd + fm->nloads;
	fm->rows = (fm->nz + fm->ny + 3) & ~3;
}

/* Reads the map (laid out by map_layout) off S's step to t1 (s) and its sample. On a rough road
 * the probes run on a copy of S whose model has no road, so that they set
 * the road under the axles themselves (each probe sets the whole state, so
 * one copy serves them all); on a smooth one on S itself, whose state they
 * leave undefined. */
static int map_make(sys *S, const out_state *o, free_map *fm, double t1)
{
	const int nz = fm->nz, nu = fm->nu, nx = fm->nx, nxp = fm->nxp, nc = nz + nu, ny = fm->ny;
	fm->A = calloc((size_t)nxp * (size_t)fm->rows, sizeof(double));
	fm->b = calloc((size_t)fm->rows, sizeof(double));
	/* the middle's state Zm x + zm (solver_mid_state), when wanted */
	const int mids = o->mid_free && !nu, nyp = (ny + 3) & ~3;
	if (mids) {
		fm->Am = calloc((size_t)nxp * (size_t)nyp, sizeof(double));
		fm->bm = calloc((size_t)nyp, sizeof(double));
	}
	double *Zm = mids ? malloc(sizeof(double) * (size_t)nz * (size_t)nx) : NULL, *zm = calloc((size_t)nz, sizeof(double));
	double *P = fm->A, *p = fm->b, *C = malloc(sizeof(double) * (size_t)ny * (size_t)nc),
	       *c = malloc(sizeof(double) * (size_t)ny);
	sys *copy = nu ? malloc(sizeof *copy) : NULL, *w = nu ? copy : S;
	vbix_model *smooth = nu ? malloc(sizeof *smooth) : NULL;
	double *x = calloc((size_t)nxp, sizeof(double)), *y = calloc((size_t)ny, sizeof(double));
	int rc = !fm->A || !fm->b || !C || !c || !w || (nu && !smooth) || !x || !y || !zm ||
			 (mids && (!fm->Am || !fm->bm || !Zm))
		     ? VBIX_ENOMEM
		     : VBIX_OK;
	if (!rc && nu) {
		memcpy(copy, S, sizeof *S);
		*smooth = *S->m;
		smooth->road = NULL;
		copy->m = smooth;
	}
	/* column i of P over x = (z0, u0, u1) from the unit vector e_i, and of
	 * C over (z, u), less the constant parts p and c from zero (i = -1) */
	for (int i = -1; i < nx && !rc; i++) {
		memset(x, 0, sizeof(double) * (size_t)nxp);
		if (i >= 0)
			x[i] = 1.0;
		set_road(w, x + nz, nu);
		put_z(w, fm->zv, x);
		if (i < nc) { /* the sample reads the state only */
			outputs(w, o, fm, t1, y);
			for (int r = 0; r < ny; r++) {
				if (i < 0)
					c[r] = y[r];
				else
					C[r * nc + i] = y[r] - c[r];
			}
		}
		set_road(w, x + nz + nu, nu);
		if (mids)
			solver_keep_state(w, 0, t1 - w->dt);
		if ((rc = solver_step(w, t1)) != 0)
			break;
		probe_column(w, fm, i, x, P, nxp, p);
		if (mids) {
			solver_mid_state(w, 1);
			probe_column(w, fm, i, x, Zm, nx, zm);
		}
	}
	if (!rc) {
		/* the outputs' rows: y1 = C (z1, u1) + c with z1 = P x + p */
		outputs_of(fm, C, c, P, nxp, p, fm->A + (size_t)nz * (size_t)nxp, fm->b + nz);
		for (int r = 0; r < ny; r++)
			for (int k = 0; k < nu; k++)
				fm->A[(size_t)(nz + r) * (size_t)nxp + (size_t)(nz + nu + k)] += C[r * nc + nz + k];
		/* and at the middle: C zm' + c with zm' = Zm x + zm (u = 0) */
		if (mids)
			outputs_of(fm, C, c, Zm, nx, zm, fm->Am, fm->bm);
	}
	if (!rc)
		rc = map_ranges(fm);
	if (!rc)
		rc = map_segs(fm);
	free(copy), free(smooth), free(x), free(y), free(C), free(c), free(Zm), free(zm);
	return rc;
}

static void map_free(free_map *fm)
{
	free(fm->A), free(fm->b), free(fm->lo), free(fm->hi), free(fm->Am), free(fm->bm), free(fm->seg), free(fm->Ap);
}

typedef long long v4i __attribute__((vector_size(4 * sizeof(long long))));

/* out[i] = the sum of s[i]'s four lanes + b[i], i < 4 */
static inline __attribute__((always_inline)) void sums4(const v4 *s, const double *b, double *out)
{
	const v4 h01 = __builtin_shuffle(s[0], s[1], (v4i){0, 4, 2, 6}) + __builtin_shuffle(s[0], s[1], (v4i){1, 5, 3, 7});
	const v4 h23 = __builtin_shuffle(s[2], s[3], (v4i){0, 4, 2, 6}) + __builtin_shuffle(s[2], s[3], (v4i){1, 5, 3, 7});
	*(v4u *)out = __builtin_shuffle(h01, h23, (v4i){0, 1, 4, 5}) + __builtin_shuffle(h01, h23, (v4i){2, 3, 6, 7}) +
		      *(const v4u *)b;
}

/* out = A x + b over rows (a multiple of 4) rows of nv <= 8 groups of 4
 * (x padded with zeros): four rows at a time, x held in registers (nv
 * fixed at compile time). */
static inline __attribute__((always_inline)) void affine_n(int rows, const double *A, const double *b, const double *x,
							  double *out, const int nv)
{
	v4 xv[8];
	for (int j = 0; j < nv; j++)
		memcpy(&xv[j], x + 4 * j, sizeof xv[j]);
	for (int r = 0; r < rows; r += 4) {
		const double *a = A + (size_t)r * 4 * (size_t)nv;
		v4 s[4] = {{0.0}};
		for (int j = 0; j < nv; j++)
			for (int i = 0; i < 4; i++) {
				v4 aij;
				memcpy(&aij, a + (size_t)(i * nv + j) * 4, sizeof aij);
				s[i] += aij * xv[j];
			}
		sums4(s, b + r, out + r);
	}
}

/* the largest run (groups of 4 columns) that affine_run holds in registers */
#define AFFINE_RUN_MAX 12

/* out = A x + b over the ng groups of 4 rows of a run (free_seg: its
 * packed coefficients a; b and out from its first row, x from its first
 * column), four rows at a time: x held in registers (held, nv fixed at
 * compile time) or read again for each group. */
static inline __attribute__((always_inline)) void affine_run(int ng, const double *restrict a, const double *restrict b,
							    const double *restrict x, double *restrict out, const int nv,
							    const int held)
{
	v4 xv[AFFINE_RUN_MAX];
	for (int j = 0; held && j < nv; j++)
		xv[j] = *(const v4u *)(x + 4 * j);
	for (int g = 0; g < ng; g++, a += 16 * nv, b += 4, out += 4) {
		v4 s[4] = {{0.0}};
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < nv; j++) {
				const v4 aij = *(const v4u *)(a + 4 * (i * nv + j)), xj = held ? xv[j] : (v4) * (const v4u *)(x + 4 * j);
				s[i] = j ? s[i] + aij * xj : aij * xj;
			}
		sums4(s, b, out);
	}
}

/* z1 and y from fm's A x + b, run by run (map_segs; x padded with zeros):
 * for the larger maps, where about half the coefficients are zero (the
 * bridge's and the vehicle's blocks). */
SOLVER_HOT static void affine_segs(const free_map *fm, const double *restrict x, double *restrict z1, double *restrict y)
{
	for (const free_seg *s = fm->seg, *e = s + fm->nseg; s < e; s++) {
		const double *b = fm->b + 4 * s->g0, *xs = x + 4 * s->c0;
		double *out = 4 * s->g0 < fm->nz ? z1 + 4 * s->g0 : y + 4 * s->g0 - fm->nz;
#define AFFINE_RUN(n)                                          \
	case n:                                                \
		affine_run(s->ng, s->a, b, xs, out, n, 1); \
		break
		switch (s->nv) {
			AFFINE_RUN(0); AFFINE_RUN(1); AFFINE_RUN(2); AFFINE_RUN(3); AFFINE_RUN(4);
			AFFINE_RUN(5); AFFINE_RUN(6); AFFINE_RUN(7); AFFINE_RUN(8); AFFINE_RUN(9);
			AFFINE_RUN(10); AFFINE_RUN(11); AFFINE_RUN(12);
		default:
			affine_run(s->ng, s->a, b, xs, out, s->nv, 0);
			break;
		}
#undef AFFINE_RUN
	}
}

/* out = fm's A x + b for the maps of up to AFFINE_DENSE_MAX groups of 4
 * columns, in full (x padded with zeros). */
SOLVER_HOT static void affine(const free_map *fm, const double *x, double *out)
{
	switch (fm->nxp / 4) {
	case 6:
		affine_n(fm->rows, fm->A, fm->b, x, out, 6);
		break;
	case 7:
		affine_n(fm->rows, fm->A, fm->b, x, out, 7);
		break;
	default:
		affine_n(fm->rows, fm->A, fm->b, x, out, 8);
		break;
	}
}

int solver_free_applies(const sys *S, long n_free)
{
	if (!S->exact)
		return 0;
	for (int e = 0; e < S->nax; e++)
		if (S->lk[e].on_beam)
			return 0;
	/* building the map costs about two steps per state variable */
	return n_free > 4 * (2 * (S->n + S->ns) + 1);
}

/* The map's inputs of the last steps, for their middles: x[k % 3] that of
 * step k (from sample k - 1 to k), for k_first <= k <= k_last. */
typedef struct {
	const free_map *fm;
	double *x[3];
	long k_first, k_last;
} free_mids;

/* out_state.mid over the map: |value| of each peak at the middle of step
 * k, the last sample's or the one before. */
static int map_mid(void *ctx, const out_state *o, long k, double t, double *v)
{
	(void)o, (void)t;
	const free_mids *fd = ctx;
	const free_map *fm = fd->fm;
	if (k < fd->k_first || k > fd->k_last || k < fd->k_last - 1)
		return 1;
	const double *x = fd->x[k % 3];
	double y[VBIX_NPEAK + 1 + VEHICLE_MAX_AXLES + 3 + VBIX_MAX_TMDS + OUT_MAXLOADS], val[VBIX_NPEAK];
	for (int r = 0; r < fm->ny; r++)
		y[r] = fm->bm[r] + dot(fm->nxp, fm->Am + (size_t)r * (size_t)fm->nxp, x);
	peaks_from_y(fm, y, val);
	for (int i = 0; i < VBIX_NPEAK; i++)
		v[i] = fabs(val[i]);
	return 0;
}

INLINE_COPIES int solver_free_run(sys *S, out_state *o, long k_first, long k_last, double t0, double dt, vbix_error *err)
{
	free_map fm = {0};
	/* the state the free phase starts from: the probes may take S's */
	double z0[2 * (NP + MAXS) + 3], u0[2 * VEHICLE_MAX_AXLES];
	map_layout(S, o, &fm);
	get_z(S, &fm, z0);
	get_road(S, u0);
	int rc = map_make(S, o, &fm, t0 + dt);
	const int nz = fm.nz, nu = fm.nu;
	/* the inputs of the last three steps (each z0, u0, u1), for the middles */
	double *xb = calloc(3 * (size_t)fm.nxp, sizeof(double)), *out = calloc((size_t)fm.rows + 1, sizeof(double));
	if (rc || !xb || !out) {
		free(xb), free(out), map_free(&fm);
		return rc == VBIX_ENOMEM || !rc ? vbix_fail(err, VBIX_ENOMEM, "out of memory")
						: vbix_fail(err, VBIX_ENUMERIC, "solver: singular system in the free phase");
	}
	free_mids fd = {&fm, {xb, xb + fm.nxp, xb + 2 * fm.nxp}, k_first, k_first - 1};
	double *x = fd.x[k_first % 3];
	memcpy(x, z0, sizeof(double) * (size_t)nz);
	memcpy(x + nz, u0, sizeof(double) * (size_t)nu);
	int (*mid)(void *, const struct out_state *, long, double, double *) = o->mid;
	void *mid_ctx = o->mid_ctx;
	if (fm.Am)
		o->mid = map_mid, o->mid_ctx = &fd;
	const double *y = out + nz, *fa = y + Y_FA, *stroke = y + y_bridge(&fm) + Y_NBP;
	out_sample smp = {0};
	smp.fc_defined = S->lk[0].dof >= 0;
	smp.naxles = S->nax;
	smp.axle_force = fa;
	smp.ntmd = S->ntmd;
	smp.stroke = stroke;
	smp.nmodes = S->n;
	smp.phi_obs = S->phi_obs;
	smp.load_vals = stroke + fm.ntmd;
	const road_grid *rg = nu ? road_grid_of(S->m->road) : NULL;
	for (long k = k_first; k <= k_last && !rc; k++) {
		const double t = t0 + (double)(k - k_first + 1) * dt;
		double *restrict xn = fd.x[(k + 1) % 3];
		x = fd.x[k % 3];
		free_road(S, rg, t, &smp.x, &smp.v, x + nz + nu, xn + nz, nu);
		if (fm.dense) {
			affine(&fm, x, out);
			for (int i = 0; i < nz; i++)
				xn[i] = out[i];
		} else
			affine_segs(&fm, x, xn, out + nz);
		fd.k_last = k;
		smp.t = t;
		smp.tmd_disp = xn + 2 * S->n;
		smp.q = xn;
		peaks_from_y(&fm, y, smp.val);
		smp.fc = y[Y_FC];
		rc = out_record(o, &smp, k, 0, err);
	}
	if (!rc) {
		solver_place_axles(S, t0 + (double)(k_last - k_first + 1) * dt);
		put_z(S, fm.zv, fd.x[(k_last + 1) % 3]);
	}
	o->mid = mid, o->mid_ctx = mid_ctx;
	free(xb), free(out);
	map_free(&fm);
	return rc;
}
