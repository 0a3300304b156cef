/* Drive-by monitoring (docs/physics.md §13.1): one passage of the
 * quarter car, its signals while it is on the span, their spectra, the
 * expected peaks and the bridge frequency identified from a peak. The
 * Monte Carlo over road seeds is in driveby_damage.c. */
#include "vbix.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "driveby_internal.h"

const char *const vbix_driveby_signal_names[] = {"body_acc", "wheel_acc", "contact_disp", "contact_acc", NULL};
const char *const vbix_driveby_signal_units[] = {"m/s^2", "m/s^2", "m", "m/s^2", NULL};

/* An observation point at which no mode kept has a node, as a fraction of
 * the span (irrational, so not j pi x / L = k pi for any j of the intact
 * beam): the history's mode<j>_disp = Phi_j(x_obs) q_j then gives q_j back. */
#define GENERIC_OBS 0.41421356237309505

void vbix_driveby_opts_default(vbix_driveby_opts *o)
{
	memset(o, 0, sizeof *o);
	o->spectrum.window = VBIX_WINDOW_HANN;
	o->spectrum.pad = 8;
	o->signal = VBIX_DB_CONTACT_ACC;
	o->f_lo = o->f_hi = NAN;
	o->with_tmd = 0;
}

void vbix_driveby_free(vbix_driveby *d)
{
	free(d->t);
	d->t = NULL;
	for (int s = 0; s < VBIX_DB_NSIGNAL; s++)
		vbix_spectrum_free(&d->spec[s]);
}

/* The body and wheel-hop frequencies (Hz) of the quarter car on rigid
 * ground: the roots of mb mw w^4 - (kb mw + (kb + kw) mb) w^2 + kb kw = 0. */
static void quarter_car_frequencies(const vbix_params *p, double *f_body, double *f_wheel)
{
	double a = p->mb * p->mw, b = p->kb * p->mw + (p->kb + p->kw) * p->mb, c = p->kb * p->kw;
	double disc = sqrt(fmax(b * b - 4 * a * c, 0.0));
	double hi = (b + disc) / (2 * a);
	*f_wheel = sqrt(hi) / (2 * M_PI);
	*f_body = sqrt(c / (a * hi)) / (2 * M_PI); /* the product of the roots is c / a */
}

int driveby_check(const vbix_model *m, const vbix_driveby_opts *o, vbix_error *err)
{
	const vbix_params *p = vbix_model_params(m);
	if (p->vehicle_model != VBIX_VEHICLE_QUARTER_CAR || p->moving_force)
		return vbix_fail(err, VBIX_EINPUT,
				 "vehicle.model = %s%s: the vehicle as a sensor needs the quarter car "
				 "(vehicle.model = quarter_car, vehicle.moving_force = off)",
				 p->vehicle_model == VBIX_VEHICLE_QUARTER_CAR ? "quarter_car" : "another model",
				 p->moving_force ? " with vehicle.moving_force = on" : "");
	if (o->signal < 0 || o->signal >= VBIX_DB_NSIGNAL)
		return vbix_fail(err, VBIX_EINPUT, "signal %d: allowed body_acc|wheel_acc|contact_disp|"
				 "contact_acc", o->signal);
	if (o->spectrum.window < 0 || o->spectrum.window > VBIX_WINDOW_HAMMING)
		return vbix_fail(err, VBIX_EINPUT, "window %d: allowed hann|rect|hamming",
				 o->spectrum.window);
	if (o->spectrum.pad < 1 || o->spectrum.pad > 64)
		return vbix_fail(err, VBIX_EINPUT, "zero padding %d: allowed 1..64", o->spectrum.pad);
	int lo = !isnan(o->f_lo), hi = !isnan(o->f_hi);
	if ((lo && !(o->f_lo >= 0 && isfinite(o->f_lo))) || (hi && !(o->f_hi > 0 && isfinite(o->f_hi))))
		return vbix_fail(err, VBIX_EINPUT, "band [%g, %g] Hz: each end must be a finite "
				 "frequency >= 0", o->f_lo, o->f_hi);
	if (lo && hi && !(o->f_lo < o->f_hi))
		return vbix_fail(err, VBIX_EINPUT, "band [%g, %g] Hz: need f_lo < f_hi", o->f_lo,
				 o->f_hi);
	return VBIX_OK;
}

int driveby_start(const vbix_model *m, const vbix_driveby_opts **o, vbix_driveby_opts *def, void *out, size_t size,
		  vbix_error *err)
{
	memset(out, 0, size);
	if (!*o) {
		vbix_driveby_opts_default(def);
		*o = def;
	}
	return driveby_check(m, *o, err);
}

int driveby_model(const vbix_model *m, const vbix_params *p, vbix_model **out, vbix_error *err)
{
	vbix_params q = *p;
	q.t_free = 0.0; /* the vehicle measures while it is on the span */
	q.dt = vbix_model_dt(m);
	q.x_obs = GENERIC_OBS * q.L;
	int rc = vbix_model_new(&q, out, err);
	if (rc)
		return rc;
	for (int j = 0; j < vbix_model_nmodes(*out); j++) {
		double d[4];
		vbix_model_shape(*out, j, q.x_obs, d);
		if (!(fabs(d[0]) > 1e-9)) {
			vbix_model_free(*out);
			*out = NULL;
			return vbix_fail(err, VBIX_ENUMERIC, "mode %d has a node at x = %g m", j + 1,
					 q.x_obs);
		}
	}
	return VBIX_OK;
}

/* Column c of row i of h. */
static double at(const vbix_history *h, size_t i, int c)
{
	return h->data[i * (size_t)h->ncols + (size_t)c];
}

/* u_c = y_w - e at every row of h into uc, where the tyre's compression
 * beyond static e = y_w - u_c obeys c_w e' + k_w e = -g with
 * g = m_b y_b'' + m_w y_w'' (the wheel's equation with the suspension force
 * -m_b y_b''). c_w = 0: e = -g / k_w. Otherwise e is integrated exactly for
 * g linear between rows, from the quasi-static e = -g / k_w at the first
 * row (exact at rest; after a run-up on a rough road the start is
 * forgotten within a few c_w / k_w). */
static void contact_response(const vbix_params *p, const vbix_history *h, double *uc)
{
	int ct = vbix_history_col(h, "t"), cy = vbix_history_col(h, "wheel_disp"),
	    cab = vbix_history_col(h, "body_acc"), caw = vbix_history_col(h, "wheel_acc");
	double e = 0.0, g_prev = 0.0;
	for (size_t i = 0; i < h->nrows; i++) {
		double g = p->mb * at(h, i, cab) + p->mw * at(h, i, caw);
		if (p->cw <= 0 || i == 0) {
			e = -g / p->kw;
		} else if (i > 0) {
			double lam = p->kw / p->cw, step = at(h, i, ct) - at(h, i - 1, ct), x = lam * step;
			double a = exp(-x), i0 = -expm1(-x) / lam;
			/* integral of e^{-lam (h - s)} s / h over [0, h] */
			double i1 = x < 1e-4 ? step * (0.5 - x / 6 + x * x / 24) : (1.0 - i0 / step) / lam;
			e = a * e - (g_prev * (i0 - i1) + g * i1) / p->cw;
		}
		g_prev = g;
		uc[i] = at(h, i, cy) - e;
	}
}

/* The rows of h with the vehicle on the span, [*first, *last]; 0 if fewer than 4. */
static int span_rows(const vbix_history *h, double L, size_t *first, size_t *last)
{
	int cx = vbix_history_col(h, "x_v");
	size_t i = 0;
	while (i < h->nrows && at(h, i, cx) < 0)
		i++;
	size_t j = i;
	while (j + 1 < h->nrows && at(h, j + 1, cx) <= L)
		j++;
	*first = i;
	*last = j;
	return i < h->nrows && j >= i + 3;
}

/* Fills the record of d from the history h of model m: time, position,
 * the four signals, w_c and r_c, over the rows with the vehicle on the span. */
static int fill_record(const vbix_model *m, const vbix_history *h, vbix_driveby *d, vbix_error *err)
{
	const vbix_params *p = vbix_model_params(m);
	size_t first, last;
	if (!span_rows(h, p->L, &first, &last))
		return vbix_fail(err, VBIX_EINPUT, "fewer than 4 samples with the vehicle on the span "
				 "(sim.dt = %g s)", vbix_model_dt(m));
	size_t n = last - first + 1, nall = h->nrows;
	/* t, x_v, 4 signals, w_c, r_c; and u_c over the whole history */
	d->t = malloc((8 * n + nall) * sizeof *d->t);
	if (!d->t)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory for %zu samples", n);
	d->x_v = d->t + n;
	for (int s = 0; s < VBIX_DB_NSIGNAL; s++)
		d->sig[s] = d->t + (2 + (size_t)s) * n;
	d->w_c = d->t + 6 * n;
	d->r_c = d->t + 7 * n;
	double *uc = d->t + 8 * n;
	contact_response(p, h, uc);
	int ct = vbix_history_col(h, "t"), cx = vbix_history_col(h, "x_v"), cab = vbix_history_col(h, "body_acc"),
	    caw = vbix_history_col(h, "wheel_acc"), cm = vbix_history_col(h, "mode1_disp");
	int nm = vbix_model_nmodes(m);
	double obs[VBIX_MAX_MODES];
	for (int j = 0; j < nm; j++) {
		double s4[4];
		vbix_model_shape(m, j, p->x_obs, s4);
		obs[j] = s4[0];
	}
	d->contact_error = d->contact_peak = 0.0;
	for (size_t k = 0; k < n; k++) {
		size_t i = first + k;
		d->t[k] = at(h, i, ct);
		d->x_v[k] = at(h, i, cx);
		d->sig[VBIX_DB_BODY_ACC][k] = at(h, i, cab);
		d->sig[VBIX_DB_WHEEL_ACC][k] = at(h, i, caw);
		d->sig[VBIX_DB_CONTACT_DISP][k] = uc[i];
		/* central second difference (the rows are dt apart) */
		size_t a = i > 0 ? i - 1 : i, b = i + 1 < nall ? i + 1 : i;
		double dta = at(h, i, ct) - at(h, a, ct), dtb = at(h, b, ct) - at(h, i, ct);
		d->sig[VBIX_DB_CONTACT_ACC][k] =
			dta > 0 && dtb > 0 ? 2 * ((uc[b] - uc[i]) / dtb - (uc[i] - uc[a]) / dta) / (dta + dtb) : 0.0;
		double w = 0.0, s4[4];
		for (int j = 0; j < nm; j++) {
			vbix_model_shape(m, j, d->x_v[k], s4);
			w += s4[0] * at(h, i, cm + j) / obs[j];
		}
		double elev;
		int rc = vbix_model_road(m, d->x_v[k], 1.0, 1, NULL, &elev, err);
		if (rc)
			return rc;
		d->w_c[k] = w;
		d->r_c[k] = -elev;
		if (d->t[k] - at(h, 0, ct) >= 5 * p->cw / p->kw) /* the filter's start forgotten */
			d->contact_error = fmax(d->contact_error, fabs(uc[i] - w + elev));
		d->contact_peak = fmax(d->contact_peak, fabs(w - elev));
	}
	d->n = n;
	d->dt = vbix_model_dt(m);
	d->t_start = d->t[0];
	d->t_end = d->t[n - 1];
	d->speed = (d->x_v[n - 1] - d->x_v[0]) / (d->t_end - d->t_start);
	return VBIX_OK;
}

/* The spectra, the expected peaks and the identified frequency of d. */
static int analyse(const vbix_model *m, const vbix_driveby_opts *o, vbix_driveby *d, vbix_error *err)
{
	const vbix_params *p = vbix_model_params(m);
	for (int s = 0; s < VBIX_DB_NSIGNAL; s++) {
		int rc = vbix_spectrum_compute(d->sig[s], d->n, d->dt, &o->spectrum, &d->spec[s], err);
		if (rc)
			return rc;
	}
	quarter_car_frequencies(p, &d->f_vehicle, &d->f_wheel);
	d->f_bridge = vbix_model_mode(m, 0)->f_hz;
	d->f_intact = vbix_model_mode(m, 0)->omega_intact / (2 * M_PI);
	d->f_drive = d->speed / p->L;
	d->f_minus = d->f_bridge - 0.5 * d->f_drive;
	d->f_plus = d->f_bridge + 0.5 * d->f_drive;
	d->signal = o->signal;
	d->f_lo = isnan(o->f_lo) ? 0.6 * d->f_intact : o->f_lo;
	d->f_hi = isnan(o->f_hi) ? 1.4 * d->f_intact : o->f_hi;
	if (!(d->f_lo < d->f_hi))
		return vbix_fail(err, VBIX_EINPUT, "band [%g, %g] Hz: need f_lo < f_hi", d->f_lo, d->f_hi);
	vbix_spectrum_peak(&d->spec[o->signal], d->f_lo, d->f_hi, &d->id);
	return VBIX_OK;
}

int driveby_passage(const vbix_model *dm, const vbix_driveby_opts *o, vbix_driveby *d, vbix_error *err)
{
	memset(d, 0, sizeof *d);
	vbix_history h;
	memset(&h, 0, sizeof h);
	vbix_case_result res;
	int rc = vbix_simulate(dm, o->with_tmd, &res, &h, err);
	if (!rc)
		rc = fill_record(dm, &h, d, err);
	vbix_history_free(&h);
	if (!rc)
		rc = analyse(dm, o, d, err);
	if (rc)
		vbix_driveby_free(d);
	return rc;
}

int vbix_driveby_run(const vbix_model *m, const vbix_driveby_opts *o, vbix_driveby *d, vbix_error *err)
{
	vbix_driveby_opts def;
	int rc = driveby_start(m, &o, &def, d, sizeof *d, err);
	if (rc)
		return rc;
	vbix_model *dm;
	if ((rc = driveby_model(m, vbix_model_params(m), &dm, err)))
		return rc;
	rc = driveby_passage(dm, o, d, err);
	vbix_model_free(dm);
	return rc;
}
