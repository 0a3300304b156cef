/* Road roughness profiles (docs/physics.md §10.1): ISO 8608 realisations by the
 * spectral representation, summed on a grid by an FFT, or measured points;
 * tabulated once, averaged over the tyre patch, interpolated linearly. */
#include "road.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MIN_LINES 1024

struct road_surface {
	road_grid grid; /* a copy of the uniform table's fields below (finish_grid) */
	road_info info;
	size_t n;              /* table points; 0 = smooth */
	double *h;             /* elevations, m, positive up */
	double *x;             /* abscissae when not uniform, else NULL */
	double x0, dx, inv_dx; /* uniform table: x_k = x0 + k dx */
	double *phase;         /* generated: phi_i of the lines */
};

/* ---- ISO 8608 classes ---- */

double road_class_gd(int cls)
{
	if (cls < 0 || cls >= ROAD_CLASSES)
		return NAN;
	return ldexp(16e-6, 2 * cls);
}

int road_class_of(double gd)
{
	if (!(gd >= 8e-6))
		return -1;
	int cls = 0;
	while (cls < ROAD_CLASSES - 1 && gd >= ldexp(32e-6, 2 * cls))
		cls++;
	return cls;
}

const char *road_class_name(int cls)
{
	static const char *const names[ROAD_CLASSES] = {"A", "B", "C", "D", "E", "F", "G", "H"};
	return cls >= 0 && cls < ROAD_CLASSES ? names[cls] : "-";
}

double road_sigma(double gd, double n_min, double n_max)
{
	return sqrt(gd * ROAD_N0 * ROAD_N0 * (1.0 / n_min - 1.0 / n_max));
}

/* ---- seeded generator: splitmix64 to seed xoshiro256** ---- */

typedef struct {
	uint64_t s[4];
} rng;

static uint64_t splitmix64(uint64_t *state)
{
	uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

static void rng_seed(rng *g, uint64_t seed)
{
	for (int i = 0; i < 4; i++)
		g->s[i] = splitmix64(&seed);
}

static uint64_t rotl(uint64_t x, int k)
{
	return (x << k) | (x >> (64 - k));
}

static uint64_t rng_next(rng *g)
{
	uint64_t *s = g->s;
	uint64_t out = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = rotl(s[3], 45);
	return out;
}

/* Uniform in [0, 1) with 53 random bits. */
static double rng_uniform(rng *g)
{
	return (double)(rng_next(g) >> 11) * 0x1.0p-53;
}

uint64_t road_case_seed(uint64_t base, uint64_t index)
{
	uint64_t a = base, h = splitmix64(&a);
	uint64_t b = h ^ index;
	return splitmix64(&b);
}

void road_iso_default(road_iso_spec *s)
{
	s->gd = 0.0;
	s->n_min = ROAD_N_MIN_DEFAULT;
	s->n_max = ROAD_N_MAX_DEFAULT;
	s->patch = ROAD_PATCH_DEFAULT;
	s->dx = ROAD_DX_DEFAULT;
	s->seed = 1;
}

/* ---- table lookup and integral ---- */

/* Cell of x in the table: k with x in [x_k, x_k+1] and the fraction t;
 * returns -1 below the table, +1 above (or NaN), 0 inside. */
static int locate(const road_surface *r, double x, size_t *k, double *t)
{
	size_t n = r->n;
	if (!r->x) {
		double u = (x - r->x0) * r->inv_dx;
		if (u >= 0.0 && u <= (double)(n - 1)) {
			size_t i = (size_t)u;
			if (i > n - 2)
				i = n - 2;
			*k = i;
			*t = u - (double)i;
			return 0;
		}
		return u < 0.0 ? -1 : 1;
	}
	if (!(x >= r->x[0] && x <= r->x[n - 1]))
		return x < r->x[0] ? -1 : 1;
	size_t lo = 0, hi = n - 1; /* x[lo] <= x <= x[hi] */
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (r->x[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	*k = lo;
	*t = (x - r->x[lo]) / (r->x[hi] - r->x[lo]);
	return 0;
}

static double node_x(const road_surface *r, size_t k)
{
	return r->x ? r->x[k] : r->x0 + (double)k * r->dx;
}

double road_elevation(const road_surface *road, double x)
{
	if (!road || road->n == 0)
		return 0.0;
	if (isnan(x))
		return NAN;
	size_t k;
	double t;
	int where = locate(road, x, &k, &t);
	if (where)
		return where < 0 ? road->h[0] : road->h[road->n - 1];
	return road->h[k] + t * (road->h[k + 1] - road->h[k]);
}

const road_grid *road_grid_of(const road_surface *road)
{
	return road ? &road->grid : NULL;
}

/* Sets r's grid from its table once it is built. */
static void finish_grid(road_surface *r)
{
	r->grid = (road_grid){0};
	if (r->x || r->n < 2)
		return;
	r->grid = (road_grid){.h = r->h, .x0 = r->x0, .dx = r->dx, .inv_dx = r->inv_dx, .u_end = (double)(r->n - 1)};
}

void road_at(const road_surface *road, double x, double *r, double *dr_dx)
{
	if (road && road_grid_at(&road->grid, x, r, dr_dx))
		return;
	*r = 0.0;
	*dr_dx = 0.0;
	if (!road || road->n == 0)
		return;
	size_t k;
	double t;
	if (isnan(x)) {
		*r = *dr_dx = NAN;
		return;
	}
	int where = locate(road, x, &k, &t);
	if (where) {
		*r = -(where < 0 ? road->h[0] : road->h[road->n - 1]);
		return;
	}
	double dh = road->h[k + 1] - road->h[k];
	double w = road->x ? road->x[k + 1] - road->x[k] : road->dx;
	*r = -(road->h[k] + t * dh);
	*dr_dx = -dh / w;
}

/* Cumulative integral of the interpolant at the nodes, C[0] = 0. */
static void cumulate(const road_surface *r, double *C)
{
	C[0] = 0.0;
	for (size_t k = 0; k + 1 < r->n; k++)
		C[k + 1] = C[k] + 0.5 * (r->h[k] + r->h[k + 1]) * (node_x(r, k + 1) - node_x(r, k));
}

/* Integral of the interpolant (held constant beyond the ends) from x_0 to x. */
static double integral(const road_surface *r, const double *C, double x)
{
	size_t k, n = r->n;
	double t;
	int where = locate(r, x, &k, &t);
	if (where < 0)
		return r->h[0] * (x - node_x(r, 0));
	if (where > 0)
		return C[n - 1] + r->h[n - 1] * (x - node_x(r, n - 1));
	double w = node_x(r, k + 1) - node_x(r, k);
	return C[k] + w * t * (r->h[k] + 0.5 * t * (r->h[k + 1] - r->h[k]));
}

/* Moving average of src over [x - patch/2, x + patch/2] at x_j = x0 + j dx,
 * j < n, exact for the piecewise linear interpolant, into out. */
static int average_onto(const road_surface *src, double patch, double x0, double dx, size_t n, double *out)
{
	double *C = malloc(sizeof *C * src->n);
	if (!C)
		return -1;
	cumulate(src, C);
	for (size_t j = 0; j < n; j++) {
		double x = x0 + (double)j * dx;
		out[j] = (integral(src, C, x + 0.5 * patch) - integral(src, C, x - 0.5 * patch)) / patch;
	}
	free(C);
	return 0;
}

/* ---- FFT ---- */

/* In-place inverse DFT without normalisation, S_k = sum_i c_i e^{+2 pi i ik/m},
 * m a power of two; re/im hold c on entry and S on return. */
static int fft_inverse(double *re, double *im, size_t m)
{
	double *wr = malloc(sizeof *wr * (m / 2 + 1)), *wi = malloc(sizeof *wi * (m / 2 + 1));
	if (!wr || !wi) {
		free(wr);
		free(wi);
		return -1;
	}
	for (size_t j = 0; j < m / 2; j++) {
		wr[j] = cos(2.0 * M_PI * (double)j / (double)m);
		wi[j] = sin(2.0 * M_PI * (double)j / (double)m);
	}
	for (size_t i = 1, j = 0; i < m; i++) { /* bit reversal */
		size_t bit = m >> 1;
		for (; j & bit; bit >>= 1)
			j ^= bit;
		j |= bit;
		if (i < j) {
			double t = re[i];
			re[i] = re[j];
			re[j] = t;
			t = im[i];
			im[i] = im[j];
			im[j] = t;
		}
	}
	for (size_t len = 2; len <= m; len <<= 1) {
		size_t half = len / 2, step = m / len;
		for (size_t s = 0; s < m; s += len)
			for (size_t j = 0; j < half; j++) {
				double cr = wr[j * step], ci = wi[j * step];
				size_t a = s + j, b = a + half;
				double tr = re[b] * cr - im[b] * ci, ti = re[b] * ci + im[b] * cr;
				re[b] = re[a] - tr;
				im[b] = im[a] - ti;
				re[a] += tr;
				im[a] += ti;
			}
	}
	free(wr);
	free(wi);
	return 0;
}

/* ---- ISO 8608 realisation ---- */

static int check_spec(const road_iso_spec *s, double x_lo, double x_hi, vbix_error *err)
{
	if (!(s->gd >= 0.0 && s->gd <= ROAD_GD_LIMIT))
		return vbix_fail(err, VBIX_EINPUT, "road.gd = %.6g m^3: allowed [0, %g]", s->gd, ROAD_GD_LIMIT);
	if (!(s->n_max > 0.0 && s->n_max <= ROAD_N_MAX_LIMIT))
		return vbix_fail(err, VBIX_EINPUT, "road.n_max = %.6g cycles/m: allowed (0, %g]", s->n_max,
				 ROAD_N_MAX_LIMIT);
	if (!(s->n_min >= ROAD_N_MIN_LIMIT && s->n_min < s->n_max))
		return vbix_fail(err, VBIX_EINPUT, "road.n_min = %.6g cycles/m: allowed [%g, road.n_max = %.6g)",
				 s->n_min, ROAD_N_MIN_LIMIT, s->n_max);
	if (!(s->patch >= 0.0 && s->patch <= ROAD_PATCH_LIMIT))
		return vbix_fail(err, VBIX_EINPUT, "road.patch = %.6g m: allowed [0, %g]", s->patch,
				 ROAD_PATCH_LIMIT);
	if (!(s->dx > 0.0 && s->dx <= 0.1))
		return vbix_fail(err, VBIX_EINPUT, "road.dx = %.6g m: allowed (0, 0.1]", s->dx);
	if (!(isfinite(x_lo) && isfinite(x_hi) && x_hi > x_lo))
		return vbix_fail(err, VBIX_EINPUT,
				 "road range [%.6g, %.6g] m: needs finite ends, the second above the first", x_lo,
				 x_hi);
	return VBIX_OK;
}

static road_surface *road_alloc(void)
{
	return calloc(1, sizeof(road_surface));
}

static int no_memory(road_surface *r, vbix_error *err, const char *what)
{
	road_free(r);
	return vbix_fail(err, VBIX_ENOMEM, "road: out of memory for %s", what);
}

/* Amplitude of line i: sqrt(2 * integral of Gd over its cell). */
static double line_amp(const road_info *in, size_t i)
{
	double a = in->n_min + (double)i * in->dn, b = a + in->dn;
	return sqrt(2.0 * in->gd * ROAD_N0 * ROAD_N0 * (1.0 / a - 1.0 / b));
}

static double frac(double v)
{
	return v - floor(v);
}

/* The spectral sum on x_k = g0 + k dx, k < count, by one FFT of size m. */
static int spectral_sum(const road_surface *r, double g0, size_t m, size_t count, double *h)
{
	const road_info *in = &r->info;
	double *re = calloc(m, sizeof *re), *im = calloc(m, sizeof *im);
	if (!re || !im) {
		free(re);
		free(im);
		return -1;
	}
	/* n_i = n_a + i dn and i dn (x_k - g0) = i k / m */
	for (size_t i = 0; i < in->lines; i++) {
		double ph = r->phase[i] + 2.0 * M_PI * frac((double)i * in->dn * g0);
		double A = line_amp(in, i);
		re[i] = A * cos(ph);
		im[i] = A * sin(ph);
	}
	if (fft_inverse(re, im, m)) {
		free(re);
		free(im);
		return -1;
	}
	double n_a = in->n_min + 0.5 * in->dn;
	for (size_t k = 0; k < count; k++) {
		double xk = g0 + (double)k * r->dx, a = 2.0 * M_PI * frac(n_a * xk);
		size_t q = k % m;
		h[k] = re[q] * cos(a) - im[q] * sin(a);
	}
	free(re);
	free(im);
	return 0;
}

static size_t next_pow2(double v)
{
	size_t m = 1;
	while ((double)m < v)
		m <<= 1;
	return m;
}

/* Chooses lines, spacing, FFT size and step for a range of length span. */
static int plan(road_surface *r, const road_iso_spec *s, double span, size_t *m, vbix_error *err)
{
	road_info *in = &r->info;
	double dx_max = fmin(s->dx, 0.1 / s->n_max), lines = ceil((s->n_max - s->n_min) * span);
	if (lines < MIN_LINES)
		lines = MIN_LINES;
	double dn = (s->n_max - s->n_min) / lines, period = 1.0 / dn;
	if (!(period / dx_max <= (double)ROAD_MAX_POINTS))
		return vbix_fail(err, VBIX_EINPUT,
				 "road range of %.6g m at step %.3g m: needs %.3g points, allowed at most %zu",
				 span, dx_max, period / dx_max, ROAD_MAX_POINTS);
	*m = next_pow2(period / dx_max);
	in->lines = (size_t)lines;
	in->dn = dn;
	in->period = period;
	r->dx = period / (double)*m;
	r->inv_dx = 1.0 / r->dx;
	return VBIX_OK;
}

static int draw_phases(road_surface *r)
{
	r->phase = malloc(sizeof *r->phase * r->info.lines);
	if (!r->phase)
		return -1;
	rng g;
	rng_seed(&g, r->info.seed);
	for (size_t i = 0; i < r->info.lines; i++)
		r->phase[i] = 2.0 * M_PI * rng_uniform(&g);
	return 0;
}

int road_new_iso(const road_iso_spec *s, double x_lo, double x_hi, road_surface **out, vbix_error *err)
{
	*out = NULL;
	int rc = check_spec(s, x_lo, x_hi, err);
	if (rc)
		return rc;
	road_surface *r = road_alloc();
	if (!r)
		return no_memory(r, err, "the profile");
	road_info *in = &r->info;
	in->generated = 1;
	in->gd = s->gd;
	in->n_min = s->n_min;
	in->n_max = s->n_max;
	in->seed = s->seed;
	in->patch = s->patch;
	in->x_lo = x_lo;
	in->x_hi = x_hi;
	if (s->gd == 0.0) { /* the smooth road: exactly zero, no table */
		*out = r;
		return VBIX_OK;
	}
	size_t m = 0;
	double dx_max = fmin(s->dx, 0.1 / s->n_max);
	double span = x_hi - x_lo + s->patch + 6.0 * dx_max;
	rc = plan(r, s, span, &m, err);
	if (rc) {
		road_free(r);
		return rc;
	}
	/* raw grid from g0 with margins for the patch; table = [ja, jb] of it */
	double dx = r->dx, margin = 0.5 * s->patch + 2.0 * dx, g0 = x_lo - margin;
	size_t count = (size_t)ceil((x_hi + margin - g0) / dx) + 1;
	size_t ja = (size_t)floor((x_lo - g0) / dx), jb = (size_t)ceil((x_hi - g0) / dx);
	if (jb <= ja) /* a range shorter than one step still gets one cell */
		jb = ja + 1;
	if (jb >= count)
		jb = count - 1;
	road_surface raw = {.n = count, .x0 = g0, .dx = dx, .inv_dx = 1.0 / dx};
	raw.h = malloc(sizeof *raw.h * count);
	r->n = jb - ja + 1;
	r->h = malloc(sizeof *r->h * r->n);
	if (!raw.h || !r->h || draw_phases(r) || spectral_sum(r, g0, m, count, raw.h)) {
		free(raw.h);
		return no_memory(r, err, "the profile table");
	}
	r->x0 = g0 + (double)ja * dx;
	if (s->patch > 0.0) {
		if (average_onto(&raw, s->patch, r->x0, dx, r->n, r->h)) {
			free(raw.h);
			return no_memory(r, err, "the tyre-patch average");
		}
	} else {
		memcpy(r->h, raw.h + ja, sizeof *r->h * r->n);
	}
	free(raw.h);
	in->x_lo = r->x0;
	in->x_hi = r->x0 + (double)(r->n - 1) * dx;
	in->dx = dx;
	in->points = r->n;
	finish_grid(r);
	*out = r;
	return VBIX_OK;
}

/* ---- measured points ---- */

static int check_points(const double *x, const double *e, size_t n, double patch, vbix_error *err)
{
	if (!x || !e)
		return vbix_fail(err, VBIX_EINPUT, "road profile: no points given");
	if (n < 2)
		return vbix_fail(err, VBIX_EINPUT, "road profile: %zu point%s, needs at least 2", n,
				 n == 1 ? "" : "s");
	if (n > ROAD_MAX_POINTS)
		return vbix_fail(err, VBIX_EINPUT, "road profile: %zu points, allowed at most %zu", n,
				 ROAD_MAX_POINTS);
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(x[i]))
			return vbix_fail(err, VBIX_EINPUT, "road profile x[%zu] = %g: must be finite", i, x[i]);
		if (!isfinite(e[i]))
			return vbix_fail(err, VBIX_EINPUT, "road profile elevation[%zu] = %g: must be finite", i,
					 e[i]);
		if (i > 0 && !(x[i] > x[i - 1]))
			return vbix_fail(err, VBIX_EINPUT,
					 "road profile x[%zu] = %.9g m: must be above x[%zu] = %.9g m (x strictly "
					 "increasing)",
					 i, x[i], i - 1, x[i - 1]);
	}
	if (!(patch >= 0.0 && patch <= ROAD_PATCH_LIMIT))
		return vbix_fail(err, VBIX_EINPUT, "road.patch = %.6g m: allowed [0, %g]", patch, ROAD_PATCH_LIMIT);
	return VBIX_OK;
}

int road_new_points(const double *x, const double *elevation, size_t n, double patch, road_surface **out,
		    vbix_error *err)
{
	*out = NULL;
	int rc = check_points(x, elevation, n, patch, err);
	if (rc)
		return rc;
	road_surface *r = road_alloc();
	if (!r)
		return no_memory(r, err, "the profile");
	r->n = n;
	r->x = malloc(sizeof *r->x * n);
	r->h = malloc(sizeof *r->h * n);
	if (!r->x || !r->h)
		return no_memory(r, err, "the profile points");
	memcpy(r->x, x, sizeof *r->x * n);
	memcpy(r->h, elevation, sizeof *r->h * n);
	road_info *in = &r->info;
	in->patch = patch;
	in->x_lo = x[0];
	in->x_hi = x[n - 1];
	in->points = n;
	if (patch > 0.0) {
		double span = x[n - 1] - x[0], step = fmin(ROAD_POINTS_DX, patch / 8.0);
		double cells = ceil(span / step);
		if (!(cells < (double)ROAD_MAX_POINTS)) {
			road_free(r);
			return vbix_fail(err, VBIX_EINPUT,
					 "road profile over %.6g m averaged at step %.3g m: needs %.3g points, "
					 "allowed at most %zu",
					 span, step, cells + 1, ROAD_MAX_POINTS);
		}
		size_t count = (size_t)cells + 1;
		double *h = malloc(sizeof *h * count), dx = span / cells;
		if (!h || average_onto(r, patch, x[0], dx, count, h)) {
			free(h);
			return no_memory(r, err, "the tyre-patch average");
		}
		free(r->x);
		free(r->h);
		r->x = NULL;
		r->h = h;
		r->n = count;
		r->x0 = x[0];
		r->dx = dx;
		r->inv_dx = 1.0 / dx;
		in->dx = dx;
		in->points = count;
	}
	finish_grid(r);
	*out = r;
	return VBIX_OK;
}

void road_free(road_surface *road)
{
	if (!road)
		return;
	free(road->h);
	free(road->x);
	free(road->phase);
	free(road);
}

void road_describe(const road_surface *road, road_info *info)
{
	if (!road) {
		memset(info, 0, sizeof *info);
		return;
	}
	*info = road->info;
}

int road_line(const road_surface *road, size_t i, double *n, double *amp, double *phi, vbix_error *err)
{
	if (!road || !road->phase || i >= road->info.lines)
		return vbix_fail(err, VBIX_EINPUT, "road line %zu: allowed [0, %zu) of a generated road", i,
				 road && road->phase ? road->info.lines : (size_t)0);
	*n = road->info.n_min + ((double)i + 0.5) * road->info.dn;
	*amp = line_amp(&road->info, i);
	*phi = road->phase[i];
	return VBIX_OK;
}

int road_check_covers(const road_surface *road, double x_from, double x_to, vbix_error *err)
{
	if (!road || road->n == 0)
		return VBIX_OK;
	const road_info *in = &road->info;
	if (x_from >= in->x_lo && x_to <= in->x_hi)
		return VBIX_OK;
	return vbix_fail(err, VBIX_EINPUT,
			 "road profile covers x in [%.6g, %.6g] m; the axles travel over [%.6g, %.6g] m", in->x_lo,
			 in->x_hi, x_from, x_to);
}
