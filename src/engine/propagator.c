/* The exact step of a damped oscillator under a linear load, from the
 * matrix exponential of the oscillator augmented with the load's ramp. */
#include "propagator.h"

#include "dense.h"

#include <math.h>
#include <string.h>

static void matmul4(const double a[4][4], const double b[4][4], double c[4][4])
{
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double s = 0.0;
			for (int k = 0; k < 4; k++)
				s += a[i][k] * b[k][j];
			c[i][j] = s;
		}
}

/* exp(A theta) by scaling, a Taylor series and squaring. In units where
 * time is omega t, displacements are q and loads F / (M omega^2), the
 * augmented state (q, q' / omega, G, dG/dtau) has
 *   A = [0 1 0 0; -1 -2 zeta 1 0; 0 0 0 1; 0 0 0 0],
 * entries of order one whatever the oscillator. */
static void expm_augmented(double zeta, double theta, double e[4][4])
{
	const double a[4][4] = {{0, 1, 0, 0}, {-1, -2 * zeta, 1, 0}, {0, 0, 0, 1}, {0, 0, 0, 0}};
	const double norm = 2.0 + 2.0 * zeta; /* the largest absolute row sum, bounded */
	int s = 0;
	while (theta * norm / ldexp(1.0, s) > 0.25)
		s++;
	const double h = theta / ldexp(1.0, s);
	double term[4][4], next[4][4], ah[4][4];
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			ah[i][j] = a[i][j] * h;
			term[i][j] = e[i][j] = i == j;
		}
	/* 0.5^16 / 16! is far below rounding */
	for (int k = 1; k <= 16; k++) {
		matmul4(term, ah, next);
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++) {
				term[i][j] = next[i][j] / k;
				e[i][j] += term[i][j];
			}
	}
	for (int r = 0; r < s; r++) {
		matmul4(e, e, next);
		memcpy(e, next, sizeof next);
	}
}

/* The propagator over theta / omega s from e = exp(A theta). */
static void from_expm(double omega, double M, double theta, const double e[4][4], propagator *p)
{
	const double g = 1.0 / (M * omega * omega); /* F -> G */
	p->a11 = e[0][0];
	p->a12 = e[0][1] / omega;
	p->b0 = (e[0][2] - e[0][3] / theta) * g;
	p->b1 = e[0][3] / theta * g;
	p->a21 = omega * e[1][0];
	p->a22 = e[1][1];
	p->c0 = omega * (e[1][2] - e[1][3] / theta) * g;
	p->c1 = omega * e[1][3] / theta * g;
}

void propagator_make(double omega, double zeta, double M, double h, propagator *p)
{
	double e[4][4];
	expm_augmented(zeta, omega * h, e);
	from_expm(omega, M, omega * h, e, p);
}

void propagator_make_pair(double omega, double zeta, double M, double h, propagator *p, propagator *half)
{
	double e[4][4], e2[4][4];
	expm_augmented(zeta, 0.5 * omega * h, e);
	from_expm(omega, M, 0.5 * omega * h, e, half);
	matmul4(e, e, e2);
	from_expm(omega, M, omega * h, e2, p);
}

#define NA (4 * PROPAGATOR_MAX_DOF)

/* c = a b for n x n matrices with rows NA apart. */
static void matmul(int n, const double a[NA][NA], const double b[NA][NA], double c[NA][NA])
{
	for (int i = 0; i < n; i++) {
		for (int j = 0; j < n; j++)
			c[i][j] = 0.0;
		for (int k = 0; k < n; k++) {
			const double aik = a[i][k];
			if (aik == 0.0)
				continue;
			for (int j = 0; j < n; j++)
				c[i][j] += aik * b[k][j];
		}
	}
}

/* exp(a) of the n x n matrix a, by scaling, a Taylor series and squaring
 * (a is overwritten). */
static void expm(int n, double a[NA][NA], double e[NA][NA])
{
	double norm = 0.0;
	for (int j = 0; j < n; j++) {
		double col = 0.0;
		for (int i = 0; i < n; i++)
			col += fabs(a[i][j]);
		norm = fmax(norm, col);
	}
	int s = 0;
	while (norm / ldexp(1.0, s) > 0.25)
		s++;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			a[i][j] = ldexp(a[i][j], -s);
	static const int terms = 16;
	double term[NA][NA], next[NA][NA];
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			term[i][j] = e[i][j] = i == j;
	for (int k = 1; k <= terms; k++) {
		matmul(n, term, a, next);
		for (int i = 0; i < n; i++)
			for (int j = 0; j < n; j++) {
				term[i][j] = next[i][j] / k;
				e[i][j] += term[i][j];
			}
	}
	for (int r = 0; r < s; r++) {
		matmul(n, e, e, next);
		memcpy(e, next, sizeof next);
	}
}

/* The blocks of out from e, the exponential over the step of the
 * augmented state (s, s', f, f1 - f0) with the last ramp_scale times f1 -
 * f0 (below). */
static void block_from_expm(int nb, int stride, const double e[NA][NA], double ramp_scale,
			    const propagator_block *out)
{
	for (int i = 0; i < nb; i++)
		for (int j = 0; j < nb; j++) {
			const int o = i * stride + j;
			const double rs = ramp_scale * e[i][3 * nb + j], rv = ramp_scale * e[nb + i][3 * nb + j];
			out->ss[o] = e[i][j];
			out->sv[o] = e[i][nb + j];
			out->vs[o] = e[nb + i][j];
			out->vv[o] = e[nb + i][nb + j];
			/* f(t) = f0 + (f1 - f0) t / h: the columns of f and of f1 - f0 */
			out->g1s[o] = rs;
			out->g0s[o] = e[i][2 * nb + j] - rs;
			out->g1v[o] = rv;
			out->g0v[o] = e[nb + i][2 * nb + j] - rv;
		}
}

static int block_make(int nb, int stride, const double *M, const double *K, const double *C, double h,
		      const propagator_block *out, const propagator_block *half)
{
	double mi[PROPAGATOR_MAX_DOF][PROPAGATOR_MAX_DOF];
	if (nb < 1 || nb > PROPAGATOR_MAX_DOF || dense_invert(nb, stride, M, &mi[0][0], PROPAGATOR_MAX_DOF))
		return 1;
	/* the state (s, s', f, f' h) over one step: the load's slope is scaled
	 * by h so that f1 - f0 enters as a load, not a rate */
	const int n = 4 * nb;
	double a[NA][NA] = {{0}}, e[NA][NA];
	for (int i = 0; i < nb; i++) {
		a[i][nb + i] = h;
		for (int j = 0; j < nb; j++) {
			double mk = 0.0, mc = 0.0;
			for (int k = 0; k < nb; k++) {
				mk += mi[i][k] * K[k * stride + j];
				mc += mi[i][k] * C[k * stride + j];
			}
			a[nb + i][j] = -mk * h;
			a[nb + i][nb + j] = -mc * h;
			a[nb + i][2 * nb + j] = mi[i][j] * h;
		}
		a[2 * nb + i][3 * nb + i] = 1.0; /* d f / d(t/h) = f1 - f0 */
	}
	if (!half) {
		expm(n, a, e);
		block_from_expm(nb, stride, e, 1.0, out);
		return 0;
	}
	/* half a step: exp(a / 2) is the half step's own exponential with its
	 * ramp column scaled by 1/2 (in units of t / (h / 2) the ramp's
	 * coefficient is 1, not 1/2: a diagonal similarity), and its square
	 * the whole step's */
	double e2[NA][NA];
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			a[i][j] *= 0.5;
	expm(n, a, e);
	block_from_expm(nb, stride, e, 2.0, half);
	matmul(n, e, e, e2);
	block_from_expm(nb, stride, e2, 1.0, out);
	return 0;
}

int propagator_block_make(int nb, int stride, const double *M, const double *K, const double *C, double h,
			  const propagator_block *out)
{
	return block_make(nb, stride, M, K, C, h, out, NULL);
}

int propagator_block_make_pair(int nb, int stride, const double *M, const double *K, const double *C, double h,
			       const propagator_block *out, const propagator_block *half)
{
	return block_make(nb, stride, M, K, C, h, out, half);
}
