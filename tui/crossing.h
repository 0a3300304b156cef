/* The crossing, animated (crossing.c): the deflected beam along the span
 * frame by frame, without and with the TMD, the vehicle's axles, the
 * cracks and the TMD mass, rebuilt from modal histories
 * (vbix_history_opts.modal) on a worker; and its drawing as text for the
 * plot pane. No curses. */
#ifndef VBIX_TUI_CROSSING_H
#define VBIX_TUI_CROSSING_H

#include "vbix.h"
#include "worker.h"

#define TUI_CROSS_FRAMES 400 /* frames over the whole run (passage and free phase) */
#define TUI_CROSS_PTS 121    /* points along the span */

typedef struct {
	int nframes, npts, has_tmd, naxles, ncracks;
	double L;                        /* m */
	double *t, *xv;                  /* per frame: time (s), position of axle 1 (m) */
	double *w[2];                    /* [0 no TMD, 1 TMD] nframes x npts deflections, m, positive down */
	double *z;                       /* per frame: the first TMD's displacement (m, down), TMD case */
	double tmd_x;                    /* m */
	double axle_d[VBIX_MAX_AXLES];   /* m behind axle 1 */
	double crack_x[VBIX_MAX_CRACKS]; /* m */
	double crack_depth[VBIX_MAX_CRACKS];
	double wmax;  /* largest |w| of either case, m */
	double zmax;  /* largest |z|, m */
	double t_end; /* s, the vehicle leaves or stops */
} tui_crossing;

/* Fills c for model m: both cases run with modal histories decimated to
 * about nframes frames, the deflection at npts points. */
int tui_crossing_build(tui_crossing *c, const vbix_model *m, int nframes, int npts, vbix_error *err);

/* Releases c's arrays (c zeroed). */
void tui_crossing_free(tui_crossing *c);

/* The frame closest to time t (s). */
int tui_crossing_frame_at(const tui_crossing *c, double t);

/* Draws frame k into a w x h text (malloc'ed, lines ended by '\n'): a panel
 * per case (the TMD case below), each with the vehicle, the beam (deflection
 * exaggerated, the scale on its title line), the supports, the cracks (X
 * under the beam) and the TMD mass (M), then a time slider and the keys.
 * status is the player's state ("playing x1"). */
char *tui_crossing_render(const tui_crossing *c, int k, int w, int h, const char *status);

/* The crossing computed on a worker from a copy of the parameters. */
typedef struct {
	tui_worker w;
	vbix_params p;
	tui_crossing c; /* the result, taken by the UI when finished */
	int serial;     /* the app serial of p */
} tui_crossjob;

/* Starts job for p (serial: the case's); the job must not be running. */
int tui_crossjob_start(tui_crossjob *job, const vbix_params *p, int serial, vbix_error *err);

#endif
