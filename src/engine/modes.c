/* Cracked-beam modes. Each segment between supports and cracks carries
 * Phi = A sin(l s) + B cos(l s) + C exp(-l s) + D exp(-l (len - s)), s local;
 * every entry of the 4S x 4S system is then bounded, so the determinant stays
 * well conditioned up to mode 50 (the sinh/cosh form of the paper does not). */
#include "modes.h"

#include "hot.h"

#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#define NMAX (4 * MODES_MAX_SEG)
#define TABLE_STEP 0.1 /* lambda_max * node spacing */

struct modes {
	atomic_int refs; /* holders: modes_free releases at the last */
	modes_beam beam; /* what was computed, for modes_match */
	int n, np, nseg; /* np: n rounded up to a multiple of 4 */
	double L, EI, m;
	double xs[MODES_MAX_SEG + 1];
	double *lambda, *omega, *K;
	double (*coef)[MODES_MAX_SEG][4]; /* coef[j][s] = A, B, C, D */
	/* table: per segment nint[s] intervals of width hs[s], nodes from first[s] */
	int nint[MODES_MAX_SEG], first[MODES_MAX_SEG];
	double hs[MODES_MAX_SEG];
	int nnodes;
	double *tab; /* tab[(node * 3 + k) * np + j], k = Phi, Phi', Phi'', zeros beyond n */
};

typedef struct {
	int nseg;
	double xs[MODES_MAX_SEG + 1];
	double theta[MODES_MAX_SEG]; /* at xs[k], k = 1..nseg-1 */
	double L;
} layout;

static void make_layout(const modes_beam *b, layout *lo)
{
	lo->nseg = b->ncracks + 1;
	lo->L = b->L;
	lo->xs[0] = 0.0;
	for (int k = 0; k < b->ncracks; k++) {
		lo->xs[k + 1] = b->crack_x[k];
		lo->theta[k + 1] = b->crack_theta[k];
	}
	lo->xs[lo->nseg] = b->L;
}

/* Scaled k-th derivative basis values (Phi^(k) / lambda^k) at local s. */
/* The k-th derivative pattern of (sin, cos, e1, e2) values. */
static void pattern(double sn, double cs, double e1, double e2, int k, double out[4])
{
	switch (k & 3) {
	case 0:
		out[0] = sn, out[1] = cs, out[2] = e1, out[3] = e2;
		break;
	case 1:
		out[0] = cs, out[1] = -sn, out[2] = -e1, out[3] = e2;
		break;
	case 2:
		out[0] = -sn, out[1] = -cs, out[2] = e1, out[3] = e2;
		break;
	default:
		out[0] = -cs, out[1] = sn, out[2] = -e1, out[3] = e2;
		break;
	}
}

static void basis(double lambda, double len, double s, int k, double out[4])
{
	pattern(sin(lambda * s), cos(lambda * s), exp(-lambda * s), exp(-lambda * (len - s)), k, out);
}

/* Basis values at the two ends of each segment: one sin, cos and exp each. */
typedef struct {
	double sn[MODES_MAX_SEG], cs[MODES_MAX_SEG], ex[MODES_MAX_SEG];
} seg_ends;

static void ends(const layout *lo, double lambda, seg_ends *se)
{
	for (int s = 0; s < lo->nseg; s++) {
		double len = lo->xs[s + 1] - lo->xs[s];
		se->sn[s] = sin(lambda * len);
		se->cs[s] = cos(lambda * len);
		se->ex[s] = exp(-lambda * len);
	}
}

static void at_start(const seg_ends *se, int s, int k, double out[4])
{
	pattern(0.0, 1.0, 1.0, se->ex[s], k, out);
}

static void at_end(const seg_ends *se, int s, int k, double out[4])
{
	pattern(se->sn[s], se->cs[s], se->ex[s], 1.0, k, out);
}

/* Builds the boundary and crack conditions as an N x N matrix, N = 4 nseg. */
static int build_matrix(const layout *lo, double lambda, double *a)
{
	const int N = 4 * lo->nseg;
	double v[4], w[4];
	int row = 0;
	seg_ends se;

	ends(lo, lambda, &se);
	memset(a, 0, sizeof(double) * N * N);
	/* left support: Phi = Phi'' = 0 */
	for (int k = 0; k <= 2; k += 2, row++) {
		at_start(&se, 0, k, v);
		memcpy(a + row * N, v, sizeof v);
	}
	for (int c = 1; c < lo->nseg; c++) {
		int colL = 4 * (c - 1), colR = 4 * c;
		/* Phi, Phi'' and Phi''' continuous */
		static const int ks[3] = {0, 2, 3};
		for (int i = 0; i < 3; i++, row++) {
			at_end(&se, c - 1, ks[i], v);
			at_start(&se, c, ks[i], w);
			for (int q = 0; q < 4; q++) {
				a[row * N + colL + q] = -v[q];
				a[row * N + colR + q] = w[q];
			}
		}
		/* slope jump: Phi_R' - Phi_L' = theta L Phi_L'', scaled by 1/(1 + theta L lambda) */
		double tl = lo->theta[c] * lo->L * lambda, sc = 1.0 / (1.0 + tl);
		double d2[4];
		at_end(&se, c - 1, 1, v);
		at_end(&se, c - 1, 2, d2);
		at_start(&se, c, 1, w);
		for (int q = 0; q < 4; q++) {
			a[row * N + colL + q] = sc * (-v[q] - tl * d2[q]);
			a[row * N + colR + q] = sc * w[q];
		}
		row++;
	}
	/* right support */
	for (int k = 0; k <= 2; k += 2, row++) {
		at_end(&se, lo->nseg - 1, k, v);
		memcpy(a + row * N + 4 * (lo->nseg - 1), v, sizeof v);
	}
	return N;
}

/* Determinant by LU with partial pivoting (a is destroyed). */
static double determinant(double *a, int N)
{
	double det = 1.0;
	for (int c = 0; c < N; c++) {
		int p = c;
		for (int r = c + 1; r < N; r++)
			if (fabs(a[r * N + c]) > fabs(a[p * N + c]))
				p = r;
		if (a[p * N + c] == 0.0)
			return 0.0;
		if (p != c) {
			for (int q = 0; q < N; q++) {
				double t = a[c * N + q];
				a[c * N + q] = a[p * N + q];
				a[p * N + q] = t;
			}
			det = -det;
		}
		double piv = a[c * N + c];
		det *= piv;
		for (int r = c + 1; r < N; r++) {
			double f = a[r * N + c] / piv;
			if (f == 0.0)
				continue;
			for (int q = c + 1; q < N; q++)
				a[r * N + q] -= f * a[c * N + q];
		}
	}
	return det;
}

static double char_fn(const layout *lo, double lambda)
{
	double a[NMAX * NMAX];
	int N = build_matrix(lo, lambda, a);
	return determinant(a, N);
}

/* Brent's method on [a, b] with f(a) f(b) < 0. */
static double brent(const layout *lo, double a, double b, double fa, double fb)
{
	double c = a, fc = fa, d = b - a, e = d;
	for (int it = 0; it < 200; it++) {
		if ((fb > 0) == (fc > 0)) {
			c = a, fc = fa;
			d = e = b - a;
		}
		if (fabs(fc) < fabs(fb)) {
			a = b, b = c, c = a;
			fa = fb, fb = fc, fc = fa;
		}
		double tol = 2.0 * 1e-16 * fabs(b) + 1e-300;
		double m = 0.5 * (c - b);
		if (fabs(m) <= tol || fb == 0.0)
			return b;
		if (fabs(e) >= tol && fabs(fa) > fabs(fb)) {
			double s = fb / fa, p, q;
			if (a == c) {
				p = 2.0 * m * s;
				q = 1.0 - s;
			} else {
				double r = fb / fc, t = fa / fc;
				p = s * (2.0 * m * t * (t - r) - (b - a) * (r - 1.0));
				q = (t - 1.0) * (r - 1.0) * (s - 1.0);
			}
			if (p > 0)
				q = -q;
			else
				p = -p;
			if (2.0 * p < fmin(3.0 * m * q - fabs(tol * q), fabs(e * q))) {
				e = d;
				d = p / q;
			} else {
				d = m;
				e = m;
			}
		} else {
			d = m;
			e = m;
		}
		a = b, fa = fb;
		b += fabs(d) > tol ? d : (m > 0 ? tol : -tol);
		fb = char_fn(lo, b);
	}
	return b;
}

/* Scans for the first n roots with grid step pi/(L*sub); returns how many. */
static int find_roots(const layout *lo, int n, int sub, double *roots)
{
	const double step = M_PI / (lo->L * sub);
	int found = 0;
	double x0 = 0.37 * step, f0 = char_fn(lo, x0);
	for (long i = 1; found < n && i <= (long)(n + 2) * sub; i++) {
		double x1 = (i + 0.37) * step, f1 = char_fn(lo, x1);
		if (f0 == 0.0)
			roots[found++] = x0;
		else if ((f0 > 0) != (f1 > 0) && f1 != 0.0)
			roots[found++] = brent(lo, x0, x1, f0, f1);
		x0 = x1, f0 = f1;
	}
	return found;
}

/* Interlacing: cracks only soften, and each crack lowers a root by less than
 * one intact spacing: (j - ncracks) pi/L <= lambda_j <= j pi/L. */
static int roots_plausible(const layout *lo, int n, const double *roots)
{
	int nc = lo->nseg - 1;
	for (int j = 0; j < n; j++) {
		double hi = (j + 1) * M_PI / lo->L * (1 + 1e-9);
		double lo_b = (j + 1 - nc) * M_PI / lo->L * (1 - 1e-9);
		if (roots[j] > hi || roots[j] < lo_b || (j && roots[j] <= roots[j - 1]))
			return 0;
	}
	return 1;
}

/* Null vector of the (singular) system at a root by elimination with
 * complete pivoting; the last pivot is the free unknown. */
static void null_vector(const layout *lo, double lambda, double *x)
{
	double a[NMAX * NMAX];
	int N = build_matrix(lo, lambda, a);
	int perm[NMAX];
	for (int i = 0; i < N; i++)
		perm[i] = i;
	for (int c = 0; c < N - 1; c++) {
		int pr = c, pc = c;
		for (int r = c; r < N; r++)
			for (int q = c; q < N; q++)
				if (fabs(a[r * N + q]) > fabs(a[pr * N + pc]))
					pr = r, pc = q;
		for (int q = 0; q < N; q++) {
			double t = a[c * N + q];
			a[c * N + q] = a[pr * N + q];
			a[pr * N + q] = t;
		}
		for (int r = 0; r < N; r++) {
			double t = a[r * N + c];
			a[r * N + c] = a[r * N + pc];
			a[r * N + pc] = t;
		}
		int t = perm[c];
		perm[c] = perm[pc];
		perm[pc] = t;
		double piv = a[c * N + c];
		if (piv == 0.0)
			continue;
		for (int r = c + 1; r < N; r++) {
			double f = a[r * N + c] / piv;
			for (int q = c; q < N; q++)
				a[r * N + q] -= f * a[c * N + q];
		}
	}
	double y[NMAX];
	y[N - 1] = 1.0;
	for (int r = N - 2; r >= 0; r--) {
		double s = 0.0;
		for (int q = r + 1; q < N; q++)
			s += a[r * N + q] * y[q];
		y[r] = a[r * N + r] != 0.0 ? -s / a[r * N + r] : 0.0;
	}
	for (int i = 0; i < N; i++)
		x[perm[i]] = y[i];
}

static int segment_of(const modes *md, double x)
{
	int s = 0;
	while (s < md->nseg - 1 && x > md->xs[s + 1])
		s++;
	return s;
}

void modes_eval(const modes *md, int j, double x, double d[4])
{
	int s = segment_of(md, x);
	double len = md->xs[s + 1] - md->xs[s], loc = x - md->xs[s];
	double l = md->lambda[j], scale = 1.0;
	const double *c = md->coef[j][s];
	for (int k = 0; k < 4; k++) {
		double v[4];
		basis(l, len, loc, k, v);
		d[k] = scale * (c[0] * v[0] + c[1] * v[1] + c[2] * v[2] + c[3] * v[3]);
		scale *= l;
	}
}

/* K_j by Gauss-Legendre (8 points) on pieces no longer than a quarter wave. */
static double integrate_square(const modes *md, int j)
{
	static const double gx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
				     0.9602898564975363};
	static const double gw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
				     0.1012285362903763};
	double sum = 0.0;
	for (int s = 0; s < md->nseg; s++) {
		double a = md->xs[s], b = md->xs[s + 1];
		int pieces = (int)ceil((b - a) * md->lambda[j] / (M_PI / 2)) + 1;
		double h = (b - a) / pieces;
		for (int p = 0; p < pieces; p++) {
			double mid = a + (p + 0.5) * h;
			for (int g = 0; g < 4; g++) {
				for (int sg = -1; sg <= 1; sg += 2) {
					double x = mid + sg * gx[g] * h / 2, v[4];
					const double *c = md->coef[j][s];
					basis(md->lambda[j], b - a, x - a, 0, v);
					double phi = c[0] * v[0] + c[1] * v[1] + c[2] * v[2] + c[3] * v[3];
					sum += gw[g] * h / 2 * phi * phi;
				}
			}
		}
	}
	return sum;
}

static int build_table(modes *md)
{
	const int n = md->n;
	double lmax = md->lambda[n - 1];
	int nodes = 0;
	for (int s = 0; s < md->nseg; s++) {
		double len = md->xs[s + 1] - md->xs[s];
		int ni = (int)ceil(len * lmax / TABLE_STEP);
		if (ni < 1)
			ni = 1;
		md->nint[s] = ni;
		md->hs[s] = len / ni;
		md->first[s] = nodes;
		nodes += ni + 1;
	}
	md->nnodes = nodes;
	const int np = md->np;
	md->tab = calloc((size_t)nodes * 3 * np, sizeof(double));
	if (!md->tab)
		return VBIX_ENOMEM;
	for (int s = 0; s < md->nseg; s++) {
		double len = md->xs[s + 1] - md->xs[s], h = md->hs[s];
		for (int j = 0; j < n; j++) {
			/* march along the nodes by rotation and scaling: no
			 * transcendental per node (drift ~ nodes x 1e-16) */
			const double *c = md->coef[j][s];
			double l = md->lambda[j];
			double cr = cos(l * h), sr = sin(l * h), f1 = exp(-l * h);
			double sn = 0.0, cs = 1.0, e1 = 1.0, e2 = exp(-l * len);
			for (int i = 0; i <= md->nint[s]; i++) {
				if (i == md->nint[s]) { /* land exactly on the far end */
					sn = sin(l * len), cs = cos(l * len), e1 = exp(-l * len), e2 = 1.0;
				}
				double *row = md->tab + (size_t)(md->first[s] + i) * 3 * np;
				double as = c[0] * sn, ac = c[0] * cs, bs = c[1] * sn, bc = c[1] * cs;
				double ce = c[2] * e1, de = c[3] * e2;
				row[j] = as + bc + ce + de;
				row[np + j] = l * (ac - bs - ce + de);
				row[2 * np + j] = l * l * (-as - bc + ce + de);
				double sn2 = sn * cr + cs * sr;
				cs = cs * cr - sn * sr;
				sn = sn2;
				e1 *= f1;
				e2 = f1 > 0 ? e2 / f1 : 1.0;
			}
		}
	}
	return VBIX_OK;
}

/* out[0..np) = h[0] a + h[1] a' + h[2] b + h[3] b', four modes at a time
 * over the table's padded rows (a' = a + np, b' = b + np). */
static inline __attribute__((always_inline)) void hermite(int np, const double *a, const double *b, const double h[4],
							   double *restrict out)
{
	const v4 h00 = {h[0], h[0], h[0], h[0]}, h10 = {h[1], h[1], h[1], h[1]};
	const v4 h01 = {h[2], h[2], h[2], h[2]}, h11 = {h[3], h[3], h[3], h[3]};
	for (int j = 0; j < np; j += 4)
		*(v4u *)(out + j) = h00 * *(const v4u *)(a + j) + h10 * *(const v4u *)(a + np + j) +
				    h01 * *(const v4u *)(b + j) + h11 * *(const v4u *)(b + np + j);
}

HOT_SAME_BITS void modes_sample(const modes *md, double x, double *restrict phi, double *restrict dphi)
{
	const int np = md->np;
	int s = segment_of(md, x);
	double h = md->hs[s], u = (x - md->xs[s]) / h;
	int i = (int)u;
	if (i < 0)
		i = 0;
	if (i >= md->nint[s])
		i = md->nint[s] - 1;
	double t = u - i, t2 = t * t, t3 = t2 * t;
	const double hc[4] = {2 * t3 - 3 * t2 + 1, (t3 - 2 * t2 + t) * h, -2 * t3 + 3 * t2, (t3 - t2) * h};
	const double *a = md->tab + (size_t)(md->first[s] + i) * 3 * np;
	const double *b = a + 3 * np;
	hermite(np, a, b, hc, phi);
	if (dphi) /* Hermite on (Phi', Phi'') */
		hermite(np, a + np, b + np, hc, dphi);
}

void modes_free(modes *md)
{
	if (!md || atomic_fetch_sub(&md->refs, 1) > 1)
		return;
	free(md->lambda);
	free(md->omega);
	free(md->K);
	free(md->coef);
	free(md->tab);
	free(md);
}

int modes_compute(const modes_beam *beam, int n, modes **out, vbix_error *err)
{
	layout lo;
	*out = NULL;
	if (n < 1 || n > VBIX_MAX_MODES)
		return vbix_fail(err, VBIX_EINPUT, "sim.modes = %d: allowed 1..%d", n, VBIX_MAX_MODES);
	if (beam->ncracks < 0 || beam->ncracks > VBIX_MAX_CRACKS)
		return vbix_fail(err, VBIX_EINPUT, "%d cracks: at most %d", beam->ncracks, VBIX_MAX_CRACKS);
	make_layout(beam, &lo);

	modes *md = calloc(1, sizeof *md);
	if (!md)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	atomic_init(&md->refs, 1);
	md->beam = *beam;
	md->n = n;
	md->np = MODES_PAD(n);
	md->nseg = lo.nseg;
	md->L = beam->L;
	md->EI = beam->EI;
	md->m = beam->m;
	memcpy(md->xs, lo.xs, sizeof lo.xs);
	md->lambda = calloc(n, sizeof(double));
	md->omega = calloc(n, sizeof(double));
	md->K = calloc(n, sizeof(double));
	md->coef = calloc(n, sizeof *md->coef);
	if (!md->lambda || !md->omega || !md->K || !md->coef) {
		modes_free(md);
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	}

	int ok = 0;
	/* a coarse grid first: any skipped pair of roots breaks the interlacing
	 * check, and the grid is refined */
	for (int sub = 4 * (1 + beam->ncracks); sub <= 2048 && !ok; sub *= 2)
		ok = find_roots(&lo, n, sub, md->lambda) == n && roots_plausible(&lo, n, md->lambda);
	if (!ok) {
		modes_free(md);
		return vbix_fail(err, VBIX_ENUMERIC, "modal analysis: could not bracket %d distinct roots", n);
	}

	const double c = sqrt(beam->EI / beam->m);
	for (int j = 0; j < n; j++) {
		double x[NMAX];
		double l = md->lambda[j];
		md->omega[j] = l * l * c;
		null_vector(&lo, l, x);
		double norm = x[0];
		double big = 0.0;
		for (int i = 0; i < 4 * lo.nseg; i++)
			big = fmax(big, fabs(x[i]));
		if (fabs(norm) < 1e-9 * big) {
			/* no sin term on the left: scale to unit slope at the left support */
			norm = x[0] - x[2] + x[3] * exp(-l * (lo.xs[1] - lo.xs[0]));
		}
		if (!(fabs(norm) > 0) || !isfinite(norm)) {
			modes_free(md);
			return vbix_fail(err, VBIX_ENUMERIC, "modal analysis: mode %d shape is degenerate", j + 1);
		}
		for (int s = 0; s < lo.nseg; s++)
			for (int q = 0; q < 4; q++)
				md->coef[j][s][q] = x[4 * s + q] / norm;
		md->K[j] = integrate_square(md, j);
	}
	if (build_table(md)) {
		modes_free(md);
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	}
	*out = md;
	return VBIX_OK;
}

modes *modes_ref(modes *md)
{
	atomic_fetch_add(&md->refs, 1);
	return md;
}

/* Field by field: the padding of modes_beam is not compared. */
int modes_match(const modes *md, const modes_beam *beam, int n)
{
	const modes_beam *b = &md->beam;
	if (md->n != n || b->L != beam->L || b->EI != beam->EI || b->m != beam->m || b->ncracks != beam->ncracks)
		return 0;
	for (int i = 0; i < b->ncracks; i++)
		if (b->crack_x[i] != beam->crack_x[i] || b->crack_theta[i] != beam->crack_theta[i])
			return 0;
	return 1;
}

double modes_lambda(const modes *md, int j)
{
	return md->lambda[j];
}

double modes_omega(const modes *md, int j)
{
	return md->omega[j];
}

double modes_K(const modes *md, int j)
{
	return md->K[j];
}
