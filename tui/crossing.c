/* The crossing, animated (crossing.h): the deflection along the span
 * rebuilt from the modal coordinates, w(x, t) = sum_j Phi_j(x) q_j(t), and
 * drawn as text. */
#include "crossing.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "grid.h"

void tui_crossing_free(tui_crossing *c)
{
	free(c->t);
	free(c->xv);
	free(c->w[0]);
	free(c->w[1]);
	free(c->z);
	memset(c, 0, sizeof *c);
}

/* The deflections of history h (modal columns q<j>) at the points of c,
 * into w (c->nframes x c->npts); phi: nmodes x npts mode shapes. */
static int fill_case(tui_crossing *c, const vbix_history *h, const double *phi, int nmodes, double *w)
{
	int qc[VBIX_MAX_MODES];
	for (int j = 0; j < nmodes; j++) {
		char name[24];
		snprintf(name, sizeof name, "q%d", j + 1);
		if ((qc[j] = vbix_history_col(h, name)) < 0)
			return -1;
	}
	for (int r = 0; r < c->nframes; r++) {
		const double *row = h->data + (size_t)r * h->ncols;
		for (int i = 0; i < c->npts; i++) {
			double s = 0;
			for (int j = 0; j < nmodes; j++)
				s += phi[j * c->npts + i] * row[qc[j]];
			w[(size_t)r * c->npts + i] = s;
			if (fabs(s) > c->wmax)
				c->wmax = fabs(s);
		}
	}
	return 0;
}

int tui_crossing_build(tui_crossing *c, const vbix_model *m, int nframes, int npts, vbix_error *err)
{
	memset(c, 0, sizeof *c);
	const vbix_params *p = vbix_model_params(m);
	const vbix_kinematics *kin = vbix_model_kinematics(m);
	long n_passage, n_total;
	vbix_model_steps(m, &n_passage, &n_total);
	double steps = (double)n_total;
	vbix_history_opts o = {.modal = 1, .every = steps > nframes ? (size_t)ceil(steps / nframes) : 1};
	vbix_history h[2];
	vbix_case_result res;
	memset(h, 0, sizeof h);
	c->has_tmd = vbix_model_ntmd(m) > 0;
	int rc = vbix_simulate_opts(m, 0, &res, &h[0], &o, err);
	if (!rc && c->has_tmd)
		rc = vbix_simulate_opts(m, 1, &res, &h[1], &o, err);
	if (rc)
		goto out;
	int nmodes = vbix_model_nmodes(m);
	c->nframes = (int)h[0].nrows;
	if (c->has_tmd && (int)h[1].nrows < c->nframes)
		c->nframes = (int)h[1].nrows;
	c->npts = npts;
	c->L = p->L;
	c->t_end = kin->t_end;
	c->naxles = vbix_model_axles(m, NULL, c->axle_d);
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		if (p->crack[k].depth > 0) {
			c->crack_x[c->ncracks] = p->crack[k].x;
			c->crack_depth[c->ncracks++] = p->crack[k].depth;
		}
	double *phi = malloc(sizeof(double) * (size_t)nmodes * npts);
	c->t = malloc(sizeof(double) * c->nframes);
	c->xv = malloc(sizeof(double) * c->nframes);
	c->z = calloc(c->nframes, sizeof(double));
	for (int k = 0; k < 1 + c->has_tmd; k++)
		c->w[k] = malloc(sizeof(double) * (size_t)c->nframes * npts);
	if (!phi || !c->t || !c->xv || !c->z || !c->w[0] || (c->has_tmd && !c->w[1])) {
		free(phi);
		rc = vbix_fail(err, VBIX_ENOMEM, "out of memory for the crossing's %d frames", c->nframes);
		goto out;
	}
	for (int j = 0; j < nmodes; j++)
		for (int i = 0; i < npts; i++) {
			double d[4];
			vbix_model_shape(m, j, c->L * i / (npts - 1), d);
			phi[j * npts + i] = d[0];
		}
	int ct = vbix_history_col(&h[0], "t"), cx = vbix_history_col(&h[0], "x_v");
	for (int r = 0; r < c->nframes; r++) {
		c->t[r] = h[0].data[(size_t)r * h[0].ncols + ct];
		c->xv[r] = h[0].data[(size_t)r * h[0].ncols + cx];
	}
	rc = fill_case(c, &h[0], phi, nmodes, c->w[0]);
	if (!rc && c->has_tmd) {
		rc = fill_case(c, &h[1], phi, nmodes, c->w[1]);
		int cz = vbix_history_col(&h[1], "tmd1_disp");
		c->tmd_x = vbix_model_tmd(m, 0)->x;
		for (int r = 0; cz >= 0 && r < c->nframes; r++) {
			c->z[r] = h[1].data[(size_t)r * h[1].ncols + cz];
			if (fabs(c->z[r]) > c->zmax)
				c->zmax = fabs(c->z[r]);
		}
	}
	free(phi);
	if (rc)
		rc = vbix_fail(err, VBIX_ENUMERIC, "the history has no modal columns");
out:
	vbix_history_free(&h[0]);
	vbix_history_free(&h[1]);
	if (rc)
		tui_crossing_free(c);
	return rc;
}

int tui_crossing_frame_at(const tui_crossing *c, double t)
{
	int lo = 0, hi = c->nframes - 1;
	while (hi - lo > 1) {
		int mid = (lo + hi) / 2;
		if (c->t[mid] <= t)
			lo = mid;
		else
			hi = mid;
	}
	return hi >= 0 && fabs(c->t[hi] - t) < fabs(c->t[lo] - t) ? hi : lo;
}

/* ---- drawing ---- */

/* Deflection of case k of frame f at x (m), linear between the points. */
static double w_at(const tui_crossing *c, int k, int f, double x)
{
	double u = x / c->L * (c->npts - 1);
	int i = (int)floor(u);
	if (i < 0)
		return 0;
	if (i >= c->npts - 1)
		return c->w[k][(size_t)f * c->npts + c->npts - 1];
	const double *w = c->w[k] + (size_t)f * c->npts;
	return w[i] + (u - i) * (w[i + 1] - w[i]);
}

/* Geometry of one panel: the beam from column c0 to c1, undeflected at row
 * base, rows_per_m rows per metre of deflection, the band between top and
 * bot. */
typedef struct {
	int c0, c1, base, top, bot;
	double rows_per_m;
} panel;

static int col_of(const panel *pn, const tui_crossing *c, double x)
{
	return pn->c0 + (int)lround(x / c->L * (pn->c1 - pn->c0));
}

static int row_of(const panel *pn, double w)
{
	int r = pn->base + (int)lround(w * pn->rows_per_m);
	return r < pn->top ? pn->top : r > pn->bot ? pn->bot : r;
}

static void fmt_mm(char *buf, size_t size, double m)
{
	double mm = 1e3 * m;
	snprintf(buf, size, fabs(mm) >= 10 ? "%.1f" : fabs(mm) >= 1 ? "%.2f" : "%.3f", mm);
}

/* One case's panel: title at row y0, vehicle, beam, cracks, TMD, ruler. */
static void draw_panel(tui_grid *g, const tui_crossing *c, int k, int f, int y0, int rows, double rows_per_m)
{
	panel pn = {.c0 = 1, .c1 = g->w - 2, .top = y0 + 3, .bot = y0 + rows - 2, .rows_per_m = rows_per_m};
	int band = pn.bot - pn.top + 1;
	pn.base = pn.top + (band >= 4 ? band / 4 : 0);
	char a[32], b[32], line[160];
	fmt_mm(a, sizeof a, w_at(c, k, f, c->L / 2));
	if (k == 1) {
		fmt_mm(b, sizeof b, c->z[f] - w_at(c, 1, f, c->tmd_x));
		snprintf(line, sizeof line, "TMD #: w(L/2) %s, stroke %s mm", a, b);
	} else
		snprintf(line, sizeof line, "no TMD =: w(L/2) %s mm", a);
	tui_grid_text(g, y0, 0, line);
	const char glyph = k ? '#' : '=';
	for (int col = pn.c0; col <= pn.c1; col++) {
		double x = c->L * (col - pn.c0) / (pn.c1 - pn.c0);
		tui_grid_put(g, row_of(&pn, w_at(c, k, f, x)), col, glyph);
	}
	tui_grid_put(g, pn.base + 1, pn.c0 - 1, '^');
	tui_grid_put(g, pn.base + 1, pn.c1 + 1, '^');
	for (int i = 0; i < c->ncracks; i++) {
		int col = col_of(&pn, c, c->crack_x[i]);
		tui_grid_put(g, row_of(&pn, w_at(c, k, f, c->crack_x[i])), col, 'X');
	}
	if (k == 1) { /* the TMD hangs under the beam, its stroke to the same scale */
		int col = col_of(&pn, c, c->tmd_x), rb = row_of(&pn, w_at(c, 1, f, c->tmd_x));
		int rz = rb + 1 + (int)lround((c->z[f] - w_at(c, 1, f, c->tmd_x)) * rows_per_m);
		rz = rz <= rb ? rb + 1 : rz > pn.bot + 1 ? pn.bot + 1 : rz;
		for (int r = rb + 1; r < rz; r++)
			tui_grid_put(g, r, col, '|');
		tui_grid_put(g, rz, col, 'M');
	}
	/* the axles ride on the beam (off the span: on the level road) */
	int lo = g->w, hi = -1;
	for (int i = 0; i < c->naxles; i++) {
		double xa = c->xv[f] - c->axle_d[i];
		int col = col_of(&pn, c, xa);
		if (col < 0 || col >= g->w)
			continue;
		double wa = xa >= 0 && xa <= c->L ? w_at(c, k, f, xa) : 0;
		tui_grid_put(g, row_of(&pn, wa) - 1, col, 'o');
		lo = col < lo ? col : lo, hi = col > hi ? col : hi;
	}
	if (hi >= 0) {
		double xa = c->xv[f];
		int r = row_of(&pn, xa >= 0 && xa <= c->L ? w_at(c, k, f, xa) : 0) - 2;
		for (int col = lo - 1; col <= hi + 1; col++)
			tui_grid_put(g, r, col, col == lo - 1 ? '[' : col == hi + 1 ? ']' : '_');
	}
	/* the ruler: the span's ends and the cracks */
	int ry = y0 + rows - 1;
	snprintf(line, sizeof line, "%.0f m", c->L);
	tui_grid_text(g, ry, 0, "0");
	tui_grid_text(g, ry, g->w - (int)strlen(line), line);
	for (int i = 0; i < c->ncracks; i++)
		tui_grid_put(g, ry, col_of(&pn, c, c->crack_x[i]), 'X');
}

char *tui_crossing_render(const tui_crossing *c, int k, int w, int h, const char *status)
{
	if (w < 20 || h < 8 || c->nframes <= 0)
		return strdup("\n  (too small for the crossing)\n");
	tui_grid g;
	if (tui_grid_new(&g, w, h))
		return NULL;
	if (k < 0)
		k = 0;
	if (k >= c->nframes)
		k = c->nframes - 1;
	int ncase = 1 + c->has_tmd, prows = (h - 3) / ncase;
	if (prows < 6)
		ncase = 1, prows = h - 3;
	/* one scale for both panels: the largest deflection fills the band */
	int band = prows - 4, below = band - (band >= 4 ? band / 4 : 0) - 1;
	double wm = c->wmax > 0 ? c->wmax : 1e-3;
	double rows_per_m = (below > 0 ? below : 1) / wm;
	/* a character cell about twice as tall as wide: the exaggeration */
	double col_m = c->L / (w - 3), row_m = 1 / rows_per_m;
	char mm[32], line[200];
	fmt_mm(mm, sizeof mm, row_m);
	snprintf(line, sizeof line, "w x%.0f: 1 row %s mm, 1 col %.2f m", 2 * col_m / row_m, mm, col_m);
	tui_grid_text(&g, 0, 0, line);
	for (int i = 0; i < ncase; i++)
		draw_panel(&g, c, i, k, 1 + i * prows, prows, rows_per_m);
	/* the time slider: '|' now, ':' where the vehicle leaves */
	double t0 = c->t[0], t1 = c->t[c->nframes - 1];
	char tl[24], tr[24];
	snprintf(tl, sizeof tl, "t %.2f s ", c->t[k]);
	snprintf(tr, sizeof tr, " %.2f", t1);
	int sw = w - (int)strlen(tl) - (int)strlen(tr) - 2, sy = h - 2;
	if (sw > 4) {
		tui_grid_text(&g, sy, 0, tl);
		int x0 = (int)strlen(tl);
		tui_grid_put(&g, sy, x0, '[');
		for (int i = 0; i < sw; i++)
			tui_grid_put(&g, sy, x0 + 1 + i, '-');
		if (t1 > t0 && isfinite(c->t_end))
			tui_grid_put(&g, sy, x0 + 1 + (int)lround((c->t_end - t0) / (t1 - t0) * (sw - 1)), ':');
		tui_grid_put(&g, sy, x0 + 1 + (t1 > t0 ? (int)lround((c->t[k] - t0) / (t1 - t0) * (sw - 1)) : 0), '|');
		tui_grid_put(&g, sy, x0 + 1 + sw, ']');
		tui_grid_text(&g, sy, x0 + 2 + sw, tr);
	}
	snprintf(line, sizeof line, "%s  Spc play ,/. step {/} speed", status);
	if ((int)strlen(line) > w)
		snprintf(line, sizeof line, "%s  Spc ,/. {/}", status);
	tui_grid_text(&g, h - 1, 0, line);
	return g.cell;
}

static int crossjob_fn(tui_worker *w, void *ctx)
{
	tui_crossjob *job = ctx;
	vbix_model *m = NULL;
	int rc = vbix_model_new(&job->p, &m, &w->err);
	if (!rc)
		rc = tui_crossing_build(&job->c, m, TUI_CROSS_FRAMES, TUI_CROSS_PTS, &w->err);
	vbix_model_free(m);
	return rc;
}

int tui_crossjob_start(tui_crossjob *job, const vbix_params *p, int serial, vbix_error *err)
{
	job->p = *p;
	job->serial = serial;
	memset(&job->c, 0, sizeof job->c);
	return tui_worker_start(&job->w, crossjob_fn, job, "the crossing", err);
}
