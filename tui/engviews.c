/* The drive-by spectra, the FRF and the robust TMD design views (engviews.h). */
#include "engviews.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "grid.h"

/* ---- the worker ---- */

static int design_progress(void *ctx, size_t done, size_t total)
{
	(void)done, (void)total;
	return atomic_load(&((tui_worker *)ctx)->cancel);
}

void tui_design_opts(vbix_design_opts *o)
{
	vbix_design_defaults(o);
	o->ndepth = 4;
	o->delta_max = 0.35;
	o->nu.n = 7;
	o->zeta.n = 5;
	o->beta.n = 2;
	o->max_iter = 12;
	o->jobs = 1; /* leaves a core to the UI */
}

static int engjob_fn(tui_worker *w, void *ctx)
{
	tui_engjob *job = ctx;
	if (job->kind == TUI_ENGJOB_DESIGN) {
		vbix_design_opts o;
		tui_design_opts(&o);
		o.progress = design_progress;
		o.ctx = w;
		return vbix_design(&job->p, &o, &job->des, &w->err);
	}
	vbix_model *m = NULL;
	int rc = vbix_model_new(&job->p, &m, &w->err);
	if (!rc)
		rc = vbix_driveby_run(m, NULL, &job->db, &w->err);
	vbix_model_free(m);
	return rc;
}

int tui_engjob_start(tui_engjob *job, int kind, const vbix_params *p, int serial, vbix_error *err)
{
	tui_engjob_free(job);
	job->kind = kind;
	job->p = *p;
	job->serial = serial;
	return tui_worker_start(&job->w, engjob_fn, job, kind == TUI_ENGJOB_DESIGN ? "the TMD design" : "the drive-by",
				err);
}

void tui_engjob_free(tui_engjob *job)
{
	vbix_driveby_free(&job->db);
	memset(&job->db, 0, sizeof job->db);
	memset(&job->des, 0, sizeof job->des);
}

/* ---- a plot frame on the grid ---- */

typedef struct {
	int top, rows, x0, x1; /* the plot's cells: rows from top, columns x0..x1 */
	double xmin, xmax, ymin, ymax;
	int logy;
} frame;

static int frame_col(const frame *fr, double x)
{
	return fr->x0 + (int)lround((x - fr->xmin) / (fr->xmax - fr->xmin) * (fr->x1 - fr->x0));
}

static int frame_row(const frame *fr, double y)
{
	double lo = fr->logy ? log10(fr->ymin) : fr->ymin, hi = fr->logy ? log10(fr->ymax) : fr->ymax;
	double v = fr->logy ? log10(fmax(y, fr->ymin)) : y;
	double s = hi > lo ? (v - lo) / (hi - lo) : 0;
	s = s < 0 ? 0 : s > 1 ? 1 : s;
	return fr->top + fr->rows - 1 - (int)lround(s * (fr->rows - 1));
}

/* The axes: '|' left of the plot, '-' under it, the x range at its ends. */
static void frame_axes(tui_grid *g, const frame *fr, const char *unit)
{
	char s[48];
	for (int r = fr->top; r < fr->top + fr->rows; r++)
		tui_grid_put(g, r, fr->x0 - 1, '|');
	for (int c = fr->x0 - 1; c <= fr->x1; c++)
		tui_grid_put(g, fr->top + fr->rows, c, '-');
	snprintf(s, sizeof s, "%.3g", fr->xmin);
	tui_grid_text(g, fr->top + fr->rows + 1, fr->x0 - 1, s);
	int n = snprintf(s, sizeof s, "%.3g %s", fr->xmax, unit);
	tui_grid_text(g, fr->top + fr->rows + 1, fr->x1 + 1 - n, s);
}

/* The points (x[i], y[i] scaled by k) inside the frame's x range, the
 * largest in each column, as glyph. */
static void frame_series(tui_grid *g, const frame *fr, const double *x, const double *y, size_t n, double k,
			 char glyph)
{
	int ncol = fr->x1 - fr->x0 + 1;
	double *best = malloc(sizeof *best * (size_t)ncol);
	if (!best)
		return;
	for (int c = 0; c < ncol; c++)
		best[c] = NAN;
	for (size_t i = 0; i < n; i++) {
		if (!(x[i] >= fr->xmin && x[i] <= fr->xmax) || !isfinite(y[i]))
			continue;
		int c = frame_col(fr, x[i]) - fr->x0;
		if (c >= 0 && c < ncol && !(best[c] >= k * y[i]))
			best[c] = k * y[i];
	}
	for (int c = 0; c < ncol; c++)
		if (isfinite(best[c]))
			tui_grid_put(g, frame_row(fr, best[c]), fr->x0 + c, glyph);
	free(best);
}

/* The largest value of y where x is in [lo, hi] (0 when none). */
static double max_in(const double *x, const double *y, size_t n, double lo, double hi)
{
	double m = 0;
	for (size_t i = 0; i < n; i++)
		if (x[i] >= lo && x[i] <= hi && isfinite(y[i]))
			m = fmax(m, y[i]);
	return m;
}

/* ---- drive-by ---- */

static void mark(tui_grid *g, const frame *fr, int row, double f, char ch)
{
	if (isfinite(f) && f >= fr->xmin && f <= fr->xmax)
		tui_grid_put(g, row, frame_col(fr, f), ch);
}

char *tui_driveby_render(const vbix_driveby *d, int w, int h)
{
	tui_grid g;
	if (w < 30 || h < 8 || tui_grid_new(&g, w, h))
		return strdup("\n  (too small for the drive-by spectra)\n");
	char line[240];
	if (isfinite(d->id.f))
		snprintf(line, sizeof line, "identified %.4f Hz, f1 %.4f Hz", d->id.f, d->f_bridge);
	else
		snprintf(line, sizeof line, "identified no peak in %.3g..%.3g Hz", d->f_lo, d->f_hi);
	tui_grid_text(&g, 0, 0, line);
	snprintf(line, sizeof line, "b body c contact acc, v %.3g m/s", d->speed);
	tui_grid_text(&g, 1, 0, line);
	frame fr = {.top = 2, .rows = h - 6, .x0 = 1, .x1 = w - 2, .xmin = 0, .xmax = 2 * d->f_bridge, .ymin = 0,
		    .ymax = 1};
	if (fr.rows < 2 || !(fr.xmax > 0))
		return g.cell;
	frame_axes(&g, &fr, "Hz");
	static const int shown[] = {VBIX_DB_BODY_ACC, VBIX_DB_CONTACT_ACC};
	static const char glyph[] = {'b', 'c'};
	for (int i = 0; i < 2; i++) {
		const vbix_spectrum *s = &d->spec[shown[i]];
		/* above 0.05 f1: the first bins carry what the window leaves of the mean */
		double big = max_in(s->f, s->amp, s->nbins, 0.05 * d->f_bridge, fr.xmax);
		if (big > 0)
			frame_series(&g, &fr, s->f, s->amp, s->nbins, 1 / big, glyph[i]);
	}
	int mr = fr.top + fr.rows + 1;
	mark(&g, &fr, mr, d->f_vehicle, 'V');
	mark(&g, &fr, mr, d->f_drive, 'D');
	mark(&g, &fr, mr, d->f_minus, '-');
	mark(&g, &fr, mr, d->f_bridge, 'F');
	mark(&g, &fr, mr, d->f_plus, '+');
	mark(&g, &fr, fr.top + fr.rows, d->id.f, '^');
	snprintf(line, sizeof line, "V %.3g D %.3g -/+ %.3g %.3g F f1 ^ id", d->f_vehicle, d->f_drive, d->f_minus,
		 d->f_plus);
	tui_grid_text(&g, mr + 1, 0, line);
	return g.cell;
}

/* ---- FRF ---- */

#define FRF_PTS 400

char *tui_frf_render(const vbix_model *m, int w, int h, vbix_error *err)
{
	const vbix_params *p = vbix_model_params(m);
	const double f1 = vbix_model_mode(m, 0)->f_hz;
	vbix_frf_set s;
	if (vbix_frf_set_run(m, p->x_obs, p->x_obs, 0.5 * f1, 1.5 * f1, FRF_PTS, &s, err))
		return NULL;
	tui_grid g;
	if (w < 30 || h < 8 || tui_grid_new(&g, w, h)) {
		vbix_frf_set_free(&s);
		return strdup("\n  (too small for the FRF)\n");
	}
	char line[240];
	int t = VBIX_FRF_DAMAGED_TMD;
	if (s.has[t] && s.npeaks[t] > 0) {
		/* the two highest peaks, in ascending frequency */
		int a = 0, b = -1;
		for (int i = 1; i < s.npeaks[t]; i++)
			if (s.peaks[t][i].amp > s.peaks[t][a].amp)
				a = i;
		for (int i = 0; i < s.npeaks[t]; i++)
			if (i != a && (b < 0 || s.peaks[t][i].amp > s.peaks[t][b].amp))
				b = i;
		if (b >= 0 && b < a)
			a ^= b, b ^= a, a ^= b;
		snprintf(line, sizeof line, "TMD peaks %.4f Hz %.2e m/N", s.peaks[t][a].f, s.peaks[t][a].amp);
		tui_grid_text(&g, 0, 0, line);
		if (b >= 0) {
			snprintf(line, sizeof line, "      and %.4f Hz %.2e m/N", s.peaks[t][b].f, s.peaks[t][b].amp);
			tui_grid_text(&g, 1, 0, line);
		}
	} else
		tui_grid_text(&g, 0, 0, "no TMD peaks (tmd.count 0)");
	snprintf(line, sizeof line, ". intact o cracked # +TMD, log |H|");
	tui_grid_text(&g, 2, 0, line);
	double *mag = malloc(sizeof *mag * s.n);
	frame fr = {.top = 3, .rows = h - 5, .x0 = 9, .x1 = w - 2, .xmin = s.f[0], .xmax = s.f[s.n - 1], .logy = 1};
	if (mag && fr.rows >= 2) {
		static const int shown[] = {VBIX_FRF_INTACT, VBIX_FRF_DAMAGED, VBIX_FRF_DAMAGED_TMD};
		static const char glyph[] = {'.', 'o', '#'};
		double lo = INFINITY, hi = 0;
		for (int c = 0; c < 3; c++)
			for (size_t i = 0; s.has[shown[c]] && i < s.n; i++) {
				double v = hypot(s.h[shown[c]][i].re, s.h[shown[c]][i].im);
				if (isfinite(v) && v > 0)
					lo = fmin(lo, v), hi = fmax(hi, v);
			}
		fr.ymax = hi > 0 ? hi : 1;
		fr.ymin = fmax(lo, fr.ymax * 1e-4);
		if (!(fr.ymin < fr.ymax))
			fr.ymin = fr.ymax / 10;
		frame_axes(&g, &fr, "Hz");
		snprintf(line, sizeof line, "%.1e", fr.ymax);
		tui_grid_text(&g, fr.top, 0, line);
		snprintf(line, sizeof line, "%.1e", fr.ymin);
		tui_grid_text(&g, fr.top + fr.rows - 1, 0, line);
		tui_grid_text(&g, fr.top + 1, 0, "m/N");
		for (int c = 0; c < 3; c++) {
			if (!s.has[shown[c]])
				continue;
			for (size_t i = 0; i < s.n; i++)
				mag[i] = hypot(s.h[shown[c]][i].re, s.h[shown[c]][i].im);
			frame_series(&g, &fr, s.f, mag, s.n, 1, glyph[c]);
		}
	}
	free(mag);
	vbix_frf_set_free(&s);
	return g.cell;
}

/* ---- the TMD design ---- */

char *tui_design_render(const vbix_design_result *r, const char *state, int w, int h)
{
	tui_grid g;
	if (w < 30 || h < 6 || tui_grid_new(&g, w, h))
		return strdup("\n  (too small for the TMD design)\n");
	char line[240];
	int y = 0;
	if (state[0])
		tui_grid_text(&g, y++, 0, state);
	if (!r) {
		if (!state[0])
			tui_grid_text(&g, y++, 0, "Enter: compute the robust TMD");
		vbix_design_opts o;
		tui_design_opts(&o);
		tui_grid_text(&g, y++, 0, "design (a few seconds): worst peak");
		snprintf(line, sizeof line, "bridge acc, depths 0..%.2g (%d),", o.delta_max, o.ndepth);
		tui_grid_text(&g, y++, 0, line);
		snprintf(line, sizeof line, "nu x zeta grid %d x %d", o.nu.n, o.zeta.n);
		tui_grid_text(&g, y++, 0, line);
		return g.cell;
	}
	const vbix_design_point *d[2] = {&r->nominal, &r->robust};
	static const char *const name[2] = {"nominal", "robust "};
	for (int i = 0; i < 2; i++) {
		snprintf(line, sizeof line, "%s nu %.3f zeta %.3f%s", name[i], d[i]->nu, d[i]->zeta,
			 d[i]->on_bound ? " (bound)" : "");
		tui_grid_text(&g, y++, 0, line);
		snprintf(line, sizeof line, "  min control %.1f %%, worst peak d %.2f", d[i]->control_min, d[i]->worst_depth);
		tui_grid_text(&g, y++, 0, line);
	}
	tui_grid_text(&g, y++, 0, "depth  ctl nom %  ctl rob %  no TMD");
	for (int i = 0; i < r->ndepth && y < h; i++) {
		const vbix_design_row *row = &r->depth[i];
		snprintf(line, sizeof line, "%5.2f  %9.1f  %9.1f  %-8.4g", row->depth, row->control_nominal,
			 row->control_robust, row->no_tmd);
		tui_grid_text(&g, y++, 0, line);
	}
	tui_grid_text(&g, y++, 0, "(peak bridge acc m/s^2; Enter redoes)");
	if (y < h) {
		snprintf(line, sizeof line, "%d designs, %ld passages", r->designs, r->runs);
		tui_grid_text(&g, y++, 0, line);
	}
	return g.cell;
}
