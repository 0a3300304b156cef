/* The mode shapes, the vehicle and the road views (views.h). */
#include "views.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "grid.h"

/* The scale and sign making mode j of m's largest |Phi| 1 with the sign of
 * the intact sin(n pi x / L) (their product integrated positive). */
static double mode_scale(const vbix_model *m, int j)
{
	const double L = vbix_model_params(m)->L;
	double big = 0, dot = 0, d[4];
	for (int i = 0; i <= 400; i++) {
		double x = L * i / 400;
		vbix_model_shape(m, j, x, d);
		big = fmax(big, fabs(d[0]));
		dot += d[0] * sin((j + 1) * M_PI * x / L);
	}
	return big > 0 ? (dot < 0 ? -1 : 1) / big : 1;
}

double tui_mode_slope_jump(const vbix_model *m, int j, double x)
{
	const double L = vbix_model_params(m)->L, eps = 1e-9 * L;
	double l[4], r[4];
	vbix_model_shape(m, j, x, l); /* the left limit at a crack */
	vbix_model_shape(m, j, x + eps, r);
	return mode_scale(m, j) * (r[1] - l[1] - eps * l[2]);
}

/* 1, 2 or 5 times a power of ten, at most v. */
static double nice_down(double v)
{
	double p = pow(10, floor(log10(v))), f = v / p;
	return (f >= 5 ? 5 : f >= 2 ? 2 : 1) * p;
}

/* Each mode's share of the peak bridge displacement in hist, from row y. */
static int draw_shares(tui_grid *g, const vbix_history *hist, int nmodes, int y)
{
	int cb = vbix_history_col(hist, "bridge_disp");
	if (cb < 0 || hist->nrows == 0 || y >= g->h)
		return y;
	double peak = 0, share[VBIX_MAX_MODES] = {0};
	for (size_t r = 0; r < hist->nrows; r++)
		peak = fmax(peak, fabs(hist->data[r * hist->ncols + cb]));
	tui_grid_text(g, y++, 0, "share of the peak disp at x_obs (no TMD):");
	for (int j = 0; j < nmodes && y < g->h; j++) {
		char name[24], line[160];
		snprintf(name, sizeof name, "mode%d_disp", j + 1);
		int c = vbix_history_col(hist, name);
		if (c < 0)
			break;
		for (size_t r = 0; r < hist->nrows; r++)
			share[j] = fmax(share[j], fabs(hist->data[r * hist->ncols + c]));
		share[j] = peak > 0 ? share[j] / peak : 0;
		if (j > 0 && share[j] < 1e-3 && j >= 3)
			continue;
		int bar = (int)lround(share[j] * (g->w - 16));
		snprintf(line, sizeof line, " %2d %6.3f ", j + 1, share[j]);
		tui_grid_text(g, y, 0, line);
		for (int i = 0; i < bar && i < g->w - 12; i++)
			tui_grid_put(g, y, 12 + i, '#');
		y++;
	}
	return y;
}

char *tui_modes_render(const vbix_model *m, const vbix_history *hist, int j, int w, int h)
{
	tui_grid g;
	if (w < 20 || h < 8 || tui_grid_new(&g, w, h))
		return strdup("\n  (too small for the mode shapes)\n");
	const vbix_params *p = vbix_model_params(m);
	const vbix_mode_info *mi = vbix_model_mode(m, j);
	const int n = vbix_model_nmodes(m);
	const double L = p->L, s = mode_scale(m, j);
	char line[200];
	snprintf(line, sizeof line, "mode %d/%d  f %.4g Hz, intact %.4g Hz", j + 1, n, mi->f_hz,
		 mi->omega_intact / (2 * M_PI));
	tui_grid_text(&g, 0, 0, line);
	snprintf(line, sizeof line, "ratio %.5f (%+.3f %%)", mi->ratio, 100 * (mi->ratio - 1));
	tui_grid_text(&g, 1, 0, line);
	/* the largest difference sets its exaggeration */
	const int x0 = 1, x1 = w - 2;
	double dmax = 0, d[4];
	for (int col = x0; col <= x1; col++) {
		double x = L * (col - x0) / (x1 - x0);
		vbix_model_shape(m, j, x, d);
		dmax = fmax(dmax, fabs(s * d[0] - sin((j + 1) * M_PI * x / L)));
	}
	double k = dmax > 1e-12 ? nice_down(0.9 / dmax) : 0;
	int ncr = 0;
	for (int c = 0; c < VBIX_MAX_CRACKS; c++)
		ncr += p->crack[c].depth > 0;
	int rows = h - 4 - ncr - (hist ? (n < 4 ? n : 4) + 1 : 0);
	if (rows < 5)
		rows = h - 4 - ncr > 5 ? h - 4 - ncr : 5;
	if (k > 0)
		snprintf(line, sizeof line, "* cracked . intact + diff x%g", k);
	else
		snprintf(line, sizeof line, "* cracked . intact (no crack)");
	tui_grid_text(&g, 2, 0, line);
	const int top = 3, mid = top + rows / 2;
	const double half = (rows - 1) / 2.0;
	for (int col = x0; col <= x1; col++)
		tui_grid_put(&g, mid, col, '-');
	for (int col = x0; col <= x1; col++) {
		double x = L * (col - x0) / (x1 - x0), phi_i = sin((j + 1) * M_PI * x / L);
		vbix_model_shape(m, j, x, d);
		double phi_c = s * d[0];
		if (k > 0)
			tui_grid_put(&g, mid - (int)lround(k * (phi_c - phi_i) * half), col, '+');
		tui_grid_put(&g, mid - (int)lround(phi_i * half), col, '.');
		tui_grid_put(&g, mid - (int)lround(phi_c * half), col, '*');
	}
	tui_grid_put(&g, mid, x0 - 1, '^');
	tui_grid_put(&g, mid, x1 + 1, '^');
	int y = top + rows;
	for (int c = 0; c < VBIX_MAX_CRACKS; c++) {
		if (!(p->crack[c].depth > 0))
			continue;
		double xc = p->crack[c].x;
		int col = x0 + (int)lround(xc / L * (x1 - x0));
		tui_grid_put(&g, mid, col, 'X');
		snprintf(line, sizeof line, "X %.3g m CDR %.2g: slope jump %.4g /m", xc, p->crack[c].depth,
			 tui_mode_slope_jump(m, j, xc));
		tui_grid_text(&g, y++, 0, line);
	}
	if (hist)
		draw_shares(&g, hist, n, y);
	return g.cell;
}

char *tui_vehicle_render(const vbix_model *m, const char (*names)[64], const char (*desc)[96], int n, int sel,
			 int w, int h)
{
	tui_grid g;
	if (w < 20 || h < 8 || tui_grid_new(&g, w, h))
		return strdup("\n  (too small for the vehicle)\n");
	const vbix_params *p = vbix_model_params(m);
	double load[VBIX_MAX_AXLES], d[VBIX_MAX_AXLES];
	int na = vbix_model_axles(m, load, d);
	static const char *const model_names[] = {"quarter_car", "force", "half_car", "truck2", "truck5"};
	const char *mn = p->vehicle_model >= 0 && p->vehicle_model < 5 ? model_names[p->vehicle_model] : "?";
	char line[200];
	snprintf(line, sizeof line, "%s, %d axle%s, %.4g kN", mn, na, na > 1 ? "s" : "",
		 vbix_model_weight(m) / 1e3);
	tui_grid_text(&g, 0, 0, line);
	/* the axles to scale along the row, the front (axle 1) on the right */
	double len = d[na - 1] > 0 ? d[na - 1] : 1;
	int x0 = 2, x1 = w - 3;
	int col[VBIX_MAX_AXLES] = {0};
	for (int a = 0; a < na; a++)
		col[a] = na > 1 ? x1 - (int)lround(d[a] / len * (x1 - x0)) : (x0 + x1) / 2;
	for (int c = col[na - 1] - 1; c <= col[0] + 1; c++)
		tui_grid_put(&g, 2, c, c == col[na - 1] - 1 ? '[' : c == col[0] + 1 ? ']' : '_');
	for (int a = 0; a < na; a++) {
		tui_grid_put(&g, 3, col[a], 'o');
		snprintf(line, sizeof line, "%d", a + 1);
		tui_grid_text(&g, 4, col[a], line);
	}
	int y = 5;
	for (int a = 0; a < na && y < h; a++, y++) {
		snprintf(line, sizeof line, "axle %d at %5.2f m  %7.1f kN", a + 1, d[a], load[a] / 1e3);
		tui_grid_text(&g, y, 0, line);
	}
	y++;
	tui_grid_text(&g, y++, 0, "vehicle presets (Up/Down, Enter loads):");
	int rows = h - y, top = sel >= rows ? sel - rows + 1 : 0;
	for (int i = 0; i < rows && top + i < n; i++) {
		snprintf(line, sizeof line, "%c %-12s %s", top + i == sel ? '>' : ' ', names[top + i], desc[top + i]);
		tui_grid_text(&g, y + i, 0, line);
	}
	return g.cell;
}

int tui_road_spec(const vbix_model *m, plot_spec *spec, double *x, double *y, char *why, size_t size)
{
	vbix_road_summary rs;
	vbix_model_road_summary(m, &rs);
	if (!rs.rough) {
		snprintf(why, size, "smooth road: set road.class (A..H), road.gd or road.file (a: all parameters)");
		return 0;
	}
	double from, to;
	vbix_model_road_range(m, &from, &to);
	vbix_error err;
	double dx = (to - from) / (TUI_ROAD_PTS - 1);
	if (vbix_model_road(m, from, dx * (1 - 1e-12), TUI_ROAD_PTS, x, y, &err)) {
		snprintf(why, size, "%s", err.msg);
		return -1;
	}
	for (int i = 0; i < TUI_ROAD_PTS; i++)
		y[i] *= 1e3; /* mm, positive up */
	memset(spec, 0, sizeof *spec);
	snprintf(spec->xlabel, sizeof spec->xlabel, "x (m), span 0 to %.4g", vbix_model_params(m)->L);
	snprintf(spec->ylabel, sizeof spec->ylabel, "road elevation (mm)");
	snprintf(spec->title, sizeof spec->title, "road class %s, RMS %.3g mm", rs.cls, 1e3 * rs.rms);
	spec->nseries = 1;
	plot_series *s = &spec->series[0];
	snprintf(s->title, sizeof s->title, "road %s seed %d", rs.from_file ? "file" : rs.cls, rs.seed);
	s->n = TUI_ROAD_PTS, s->x = x, s->y = y, s->stride = 1;
	return 1;
}
