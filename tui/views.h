/* The explorer's text views drawn without gnuplot (views.c): the mode
 * shapes, intact against cracked, with the mode contributions of the
 * response (the paper's Fig. 2), and the vehicle with the presets to pick
 * one from; and the road profile as a plot. No curses. */
#ifndef VBIX_TUI_VIEWS_H
#define VBIX_TUI_VIEWS_H

#include "plot.h"
#include "vbix.h"

/* Mode j (0-based) of m in a w x h text (malloc'ed): the cracked shape
 * (*), the intact sin(n pi x / L) (.) and their difference (+, scaled so it
 * shows, the factor stated), the cracks (X), the frequencies and their
 * ratio, the slope jump at each crack, and each mode's share of the peak
 * displacement at sim.x_obs in hist (mode<j>_disp columns; may be NULL). */
char *tui_modes_render(const vbix_model *m, const vbix_history *hist, int j, int w, int h);

/* The slope jump of mode j's shape at x (m): Phi'(x+) - Phi'(x-), 1/m,
 * of the shape scaled to a largest |Phi| of 1. */
double tui_mode_slope_jump(const vbix_model *m, int j, double x);

/* The vehicle of m (its axles and static loads drawn) and n vehicle
 * presets (names[i], desc[i]), sel highlighted with '>', in a w x h text. */
char *tui_vehicle_render(const vbix_model *m, const char (*names)[64], const char (*desc)[96], int n, int sel,
			 int w, int h);

#define TUI_ROAD_PTS 400

/* The road profile of m over the span and the approach (elevation in mm
 * against x in m) into spec; x and y hold TUI_ROAD_PTS values. Returns 1,
 * or 0 on a smooth road (why says so), -1 on an error (why). */
int tui_road_spec(const vbix_model *m, plot_spec *spec, double *x, double *y, char *why, size_t size);

#endif
