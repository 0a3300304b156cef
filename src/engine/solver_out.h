/* The outputs of one case as the solver produces them step by step: the
 * peak reduction over the passage and the free phase, the minimum contact
 * force, the TMD strokes and the rows of the time history (stored,
 * decimated or streamed to a sink). Kept apart from the numerics so the
 * reduction can be tested on its own (tests/test_history.c, test_finite.c). */
#ifndef VBIX_SOLVER_OUT_H
#define VBIX_SOLVER_OUT_H

#include <float.h>
#include <math.h>

#include "loads.h"
#include "vbix.h"

/* history columns: t, x_v, v_v, the peaks, contact_force, two per TMD, one
 * per mode, and one per axle when there are several (their contact forces) */
#define OUT_AXLE_COLS(naxles) ((naxles) > 1 ? (naxles) : 0)
#define OUT_NCOLS(ntmd, nmodes, naxles) (3 + VBIX_NPEAK + 1 + 2 * (ntmd) + (nmodes) + OUT_AXLE_COLS(naxles))
#define OUT_MAXCOLS OUT_NCOLS(VBIX_MAX_TMDS, VBIX_MAX_MODES, VBIX_MAX_AXLES)

/* What the solver hands over after each step. */
typedef struct {
	double t, x, v;         /* s, m, m/s: time, vehicle position and speed */
	double val[VBIX_NPEAK]; /* bridge at x_obs, body, wheel (enum vbix_peak order) */
	double fc;              /* N, contact force */
	int on_beam;            /* the wheel is on the span: fc counts for the minimum */
	int fc_defined;         /* fc is meaningful off the span too (its history column) */
	int ntmd;
	const double *tmd_disp; /* ntmd TMD displacements, m */
	const double *stroke;   /* ntmd strokes z_i - w(x_i), m */
	int nmodes;
	const double *phi_obs, *q; /* mode contributions phi_obs[j] q[j], m (q padded for the load effects) */
	/* the loads on the beam this step, for the load effects: the axles on
	 * the span, then the TMDs */
	int nforce;
	const double *force_x;        /* m, where each acts */
	const double *force;          /* N, downward on the beam */
	const double *const *force_g; /* Phi_j(force_x), nmodes each */
	int naxle_force;              /* the first naxle_force forces are axles on the span */
	int naxles;                   /* every axle, on the span or not ... */
	const double *axle_force;     /* ... and its contact force, N */
	const double *axle_static;    /* N, their static loads (for the moment's DAF) */
	const double *load_vals;      /* the load effects known already (out_load_values), or NULL */
} out_sample;

typedef struct out_state {
	vbix_case_result *res;
	vbix_history *hist; /* NULL: peaks only */
	size_t every;
	int (*sink)(void *ctx, const vbix_history *layout, const double *row);
	void *ctx;
	double peak_t[2][VBIX_NPEAK]; /* when each passage / free-phase peak occurred */
	double row[OUT_MAXCOLS];      /* the row being streamed */
	int with_loads;               /* moment and shear from the loads (out_open had a model) */
	/* the two samples before this one, |value| of each peak quantity, for
	 * the parabola through a local maximum (out_refine): back[nback & 1]
	 * the older */
	double back[2][VBIX_NPEAK];
	double back_t;  /* s, time of the last sample */
	double back_h;  /* s, the step before it */
	int back_phase; /* its in_passage */
	long nback;     /* samples seen */
	/* the solver's samples at the middle of a step (NULL: none): mid(ctx,
	 * o, k, t, v) puts |value| of each peak quantity at the middle t (s)
	 * of the step from sample k - 1 to sample k into v, for k the last
	 * sample or the one before; 0 on success. mid_k[i], mid_v[i]: the last two it
	 * gave (k & 1 = i), 0 none */
	int (*mid)(void *ctx, const struct out_state *o, long k, double t, double *v);
	void *mid_ctx;
	int mid_free; /* and of the free phase's steps too */
	long mid_k[2];
	double mid_v[2][VBIX_NPEAK];
	vbix_envelope *env;           /* the envelope being filled, or NULL */
	int modal;                    /* mode columns hold q_j (vbix_history_opts.modal) */
	loads ld;                     /* kept last: out_open clears only what is before it */
} out_state;

/* Rows of a history of nsteps steps after t = 0 keeping one step in every. */
size_t out_rows(long nsteps, size_t every);

/* Bytes of a stored history of rows x ncols (data, names, units); SIZE_MAX
 * if that does not fit in a size_t. */
size_t out_bytes(size_t rows, int ncols);

/* Starts the outputs of a case of nsteps steps: clears res, checks the
 * memory limit of a stored history and allocates it (or only its names and
 * units for a sink), and with a model m prepares the load effects (moment
 * and shear at sim.x_obs, the cracks' moments, the envelope when
 * opts->envelope asks for it). hist, opts and m may be NULL (m NULL: the
 * sample's own moment and shear are kept). */
int out_open(out_state *o, vbix_case_result *res, vbix_history *hist, const vbix_history_opts *opts,
	     const vbix_model *m, int ntmd, int nmodes, long nsteps, vbix_error *err);

/* The load effects of sample s (loads.h): fills s->val[VBIX_MOMENT] and
 * s->val[VBIX_SHEAR] and updates the cracks' moments, the static moment of
 * the passage and the envelope. Cost O(nforce x modes) per section. */
void out_loads(out_state *o, out_sample *s, int in_passage);

/* The load effects of s as out_loads computes them, without taking them:
 * vals[2 c] the moment (N m) and vals[2 c + 1] the shear (N) at section c
 * (0: sim.x_obs, then the cracks), then at each envelope point when there
 * is an envelope; out_load_count(o) values (at most OUT_MAXLOADS). */
#define OUT_MAXLOADS (2 * (1 + VBIX_MAX_CRACKS + VBIX_MAX_ENVELOPE))
int out_load_count(const out_state *o);
void out_load_values(const out_state *o, const out_sample *s, double *vals);

/* Takes the load effects vals (out_load_values' layout) of s: out_loads
 * after its computation. */
void out_loads_take(out_state *o, out_sample *s, const double *vals, int in_passage);

/* Takes the static moment at sim.x_obs of the axles' static loads A (the
 * moment's DAF, N m). */
void out_static_moment(out_state *o, const loads_forces *A);

/* The load effects at section c (0: sim.x_obs, then the cracks) of the
 * loads F with dq (loads_correction) at time t (s) between samples: the
 * passage's moment and shear peaks, or the crack's moment. */
void out_section_peak(out_state *o, const loads_forces *F, const double *dq, int c, double t);

/* The VBIX_ENUMERIC failure of sample s of step k, naming its first
 * quantity that is not finite, t and k. */
int out_nonfinite(const out_sample *s, long k, vbix_error *err);

/* Keeps or streams the history row of s. */
int out_history_row(out_state *o, const out_sample *s, vbix_error *err);

/* The top (vertex) of the parabola through (-h1, a), (0, b), (h2, c) with
 * b >= a, c and b > a or c: *top and its time *dt from the middle point. */
static inline void out_vertex(double a, double b, double c, double h1, double h2, double *top, double *dt)
{
	const double g = ((a - b) / h1 + (c - b) / h2) / (h1 + h2), be = (c - b) / h2 - g * h2;
	*dt = -be / (2 * g);
	*top = b - be * be / (4 * g);
}

/* |values| at the middle of step k from the solver (o->mid), kept so that
 * the two candidates around one step ask once; NULL if it has none. */
static inline const double *out_mid(out_state *o, long k, double t)
{
	double *v = o->mid_v[k & 1];
	if (o->mid_k[k & 1] == k)
		return v;
	if (o->mid(o->mid_ctx, o, k, t, v))
		return NULL;
	o->mid_k[k & 1] = k;
	return v;
}

/* Between samples the peak of a smooth quantity is higher than the samples
 * around it: when the last sample is a local maximum of |value| near its
 * phase's peak, the vertex of a parabola through it and its neighbours
 * updates that peak. Where the solver gives the middle of the steps
 * (o->mid: the passage, and the free phase with o->mid_free), the
 * neighbours are those middles, or the parabola
 * moves to whichever of them is higher (five points at half the step);
 * elsewhere they are the samples before and after. Not the moment and
 * shear of the passage, whose peaks are kinks and jumps under a moving
 * load (the solver evaluates them where an axle crosses the section). */
#define OUT_NEAR_SAMPLES 0.99 /* of the phase's peak, the samples' parabola */
#define OUT_NEAR_MIDS 0.9     /* and with the middles: half of a step may lose more */
static inline void out_refine(out_state *o, const out_sample *s, int in_passage)
{
	vbix_case_result *res = o->res;
	double *back0 = o->back[o->nback & 1], *back1 = o->back[!(o->nback & 1)];
	const double h2 = s->t - o->back_t;
	if (o->nback >= 2) {
		const int ph = o->back_phase;
		/* within one phase: the candidate at the passage's last sample keeps the samples' parabola */
		int mids = o->mid && (ph ? in_passage : o->mid_free && !in_passage) &&
			   fabs(h2 - o->back_h) <= 1e-9 * h2;
		const double near = mids ? OUT_NEAR_MIDS : OUT_NEAR_SAMPLES;
		const double *pk = ph ? res->passage.v : res->free.v;
		const double *m0 = NULL, *m1 = NULL;
		for (int i = 0; i < VBIX_NPEAK; i++) {
			const double b = back1[i];
			if (!(b >= near * pk[i]))
				continue;
			const double a = back0[i], c = fabs(s->val[i]);
			if (!(b >= a && b >= c) || (ph == 1 && (i == VBIX_MOMENT || i == VBIX_SHEAR)))
				continue;
			double top, when;
			if (mids && !m0) {
				m0 = out_mid(o, o->nback - 1, o->back_t - 0.5 * h2);
				m1 = m0 ? out_mid(o, o->nback, o->back_t + 0.5 * h2) : NULL;
				if (!m1)
					mids = 0;
			}
			if (mids) {
				/* a, m0, b, m1, c at half steps: the parabola at the highest middle one */
				const double hh = 0.5 * h2, u = m0[i], w = m1[i];
				double at;
				if (u > b && u >= w)
					out_vertex(a, u, b, hh, hh, &top, &at), at -= hh;
				else if (w > b)
					out_vertex(b, w, c, hh, hh, &top, &at), at += hh;
				else if (b > u || b > w)
					out_vertex(u, b, w, hh, hh, &top, &at);
				else
					continue;
				when = o->back_t + at;
			} else {
				if (!(b > a || b > c))
					continue;
				double at;
				out_vertex(a, b, c, o->back_h, h2, &top, &at);
				when = o->back_t + at;
			}
			if (ph && top > res->passage.v[i])
				res->passage.v[i] = top, o->peak_t[0][i] = when;
			if (ph != 1 && top > res->free.v[i])
				res->free.v[i] = top, o->peak_t[1][i] = when;
		}
	}
	/* the oldest row becomes the newest */
	for (int i = 0; i < VBIX_NPEAK; i++)
		back0[i] = fabs(s->val[i]);
	o->back_h = h2;
	o->back_t = s->t;
	o->back_phase = in_passage;
	o->nback++;
}

/* Takes the sample of step k (0 = the initial state): fills its moment and
 * shear (out_loads); a quantity that is not finite fails with VBIX_ENUMERIC
 * naming it, t and k; otherwise updates the peaks of the passage
 * (in_passage 1) or the free phase (0), or both (2: the passage's last
 * sample is where the free vibration starts; 3: that instant again just
 * after the vehicle left, free phase only, no row), the minimum contact
 * force, the strokes,
 * and keeps or streams the row. Inline: it runs once per step and the
 * solver's sample is mostly registers. */
static inline int out_record(out_state *o, out_sample *s, long k, int in_passage, vbix_error *err)
{
	if (o->with_loads) {
		if (s->load_vals)
			out_loads_take(o, s, s->load_vals, in_passage);
		else
			out_loads(o, s, in_passage);
	}
	/* No test on the fast path: a value that is not finite (NaN, +-inf)
	 * always takes the "new extreme" branch of its reduction below (NaN
	 * fails every comparison, +inf is above any maximum and DBL_MAX), where
	 * it ends the run. */
	vbix_case_result *res = o->res;
	const int again = in_passage == 3; /* the same instant again, for the free phase only */
	if (again)
		in_passage = 0;
	else
		out_refine(o, s, in_passage);
	/* the overall peaks are the larger phase peaks (out_close) */
	vbix_peaks *pk = in_passage ? &res->passage : &res->free;
	double *when = o->peak_t[!in_passage];
	for (int i = 0; i < VBIX_NPEAK; i++) {
		double a = fabs(s->val[i]);
		if (!(a <= pk->v[i])) {
			if (!isfinite(a))
				return out_nonfinite(s, k, err);
			pk->v[i] = a;
			when[i] = s->t;
		}
	}
	if (in_passage == 2)
		for (int i = 0; i < VBIX_NPEAK; i++)
			if (fabs(s->val[i]) > res->free.v[i]) {
				res->free.v[i] = fabs(s->val[i]);
				o->peak_t[1][i] = s->t;
			}
	if (!(s->fc >= res->min_contact_force && s->fc <= DBL_MAX)) {
		if (!isfinite(s->fc))
			return out_nonfinite(s, k, err);
		if (s->on_beam && s->fc < res->min_contact_force)
			res->min_contact_force = s->fc;
	}
	for (int i = 0; i < s->ntmd; i++) {
		double a = fabs(s->stroke[i]);
		if (!(a <= res->max_stroke[i])) {
			if (!isfinite(a) || !isfinite(s->tmd_disp[i]))
				return out_nonfinite(s, k, err);
			res->max_stroke[i] = a;
		}
	}
	if (!o->hist || again || (size_t)k % o->every)
		return VBIX_OK;
	return out_history_row(o, s, err);
}

/* Ends a case: the overall peaks and their times; weight (N) is the minimum
 * contact force when the vehicle never was on the span. */
int out_close(out_state *o, double weight, vbix_error *err);

#endif
