/* The explorer's views of the newer engine features (engviews.c): the
 * drive-by spectra, the receptance (FRF) with and without the crack and the
 * TMD, and the damage-tolerant TMD design; drawn as text on a grid, the
 * heavy ones computed on a worker (tui_engjob). No curses. */
#ifndef VBIX_TUI_ENGVIEWS_H
#define VBIX_TUI_ENGVIEWS_H

#include "vbix.h"
#include "worker.h"

enum tui_engjob_kind { TUI_ENGJOB_DRIVEBY, TUI_ENGJOB_DESIGN };

/* A drive-by passage or a TMD design computed on a worker from a copy of
 * the parameters. */
typedef struct {
	tui_worker w;
	int kind;       /* enum tui_engjob_kind */
	vbix_params p;
	int serial;     /* the app serial of p */
	vbix_driveby db;         /* TUI_ENGJOB_DRIVEBY's result */
	vbix_design_result des;  /* TUI_ENGJOB_DESIGN's result */
} tui_engjob;

/* Starts job (not running) of kind for p (serial: the case's). */
int tui_engjob_start(tui_engjob *job, int kind, const vbix_params *p, int serial, vbix_error *err);

/* Releases the job's results (after it has been joined). */
void tui_engjob_free(tui_engjob *job);

/* The design options of the explorer: the defaults on coarse grids (4
 * depths to 0.35, nu 7 x zeta 5, 12 polls), so it takes a few seconds. */
void tui_design_opts(vbix_design_opts *o);

/* The amplitude spectra of the body acceleration (b) and of the contact
 * acceleration (c) of d over 0..2 f1, each scaled to its own peak, the
 * expected peaks marked (V vehicle, D v/L, - + f1 -+ v/2L, F f1) and the
 * identified bridge frequency; a w x h text (malloc'ed). */
char *tui_driveby_render(const vbix_driveby *d, int w, int h);

/* |H| at x_obs for a load at x_obs over 0.5..1.5 f1, log scale: the intact
 * beam (.), the cracked one (o) and the cracked one with its TMDs (#), and
 * the TMD case's two highest peaks; a w x h text, NULL with err set. */
char *tui_frf_render(const vbix_model *m, int w, int h, vbix_error *err);

/* The control % against crack depth of the nominal and the robust design
 * in r (NULL: not computed yet, the hint shown), a w x h text. state is
 * the line above it ("computing ..." or ""). */
char *tui_design_render(const vbix_design_result *r, const char *state, int w, int h);

#endif
