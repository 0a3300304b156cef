/* Compare (compare.c): a case pinned as A, its parameters, model, results
 * and histories kept, against the current case B: the results as columns
 * A | B | diff, the parameters that differ, and A's curves to overlay on
 * B's plot. No curses. */
#ifndef VBIX_TUI_COMPARE_H
#define VBIX_TUI_COMPARE_H

#include "format.h"
#include "plot.h"
#include "vbix.h"

typedef struct {
	int on;
	vbix_params params;
	char preset[128];
	vbix_model *model;
	vbix_run_result res;
	vbix_history no, tmd; /* deep copies */
} tui_pin;

/* Pins a copy of case (params, preset, its results res and histories) as
 * A, replacing any earlier A. */
int tui_pin_set(tui_pin *pin, const vbix_params *params, const char *preset, const vbix_run_result *res,
		const vbix_history *no, const vbix_history *tmd, vbix_error *err);

/* Forgets A. */
void tui_pin_clear(tui_pin *pin);

/* The results pane in compare mode: the title, then rows "label A B diff"
 * (peaks without and with the TMD, control, DAF, contact force, stroke,
 * f1) for B = (m, r), then the parameters that differ. Returns the lines. */
int tui_pin_lines(const tui_pin *pin, const vbix_model *m, const vbix_run_result *r, const vbix_params *b,
		  int width, tui_line *lines, int max);

/* The parameters that differ between A and b, as "key A -> B" joined by
 * "; " into buf; returns how many differ. */
int tui_pin_diff(const tui_pin *pin, const vbix_params *b, char *buf, size_t size);

/* Appends A's curves of quantity q to spec (titled "A ..."), as many as
 * fit; B's series are renamed "B ...". */
void tui_pin_overlay(const tui_pin *pin, int q, plot_spec *spec);

#endif
