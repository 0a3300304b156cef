/* gnuplot as a child process: spawned with pipes (no shell, no temp files),
 * kept running between plots, errors read back, absence survived. */
#ifndef VBIX_GNUPLOT_H
#define VBIX_GNUPLOT_H

#include <stddef.h>

#include "plot.h"
#include "vbix.h"

typedef struct gp_session gp_session;

/* Starts gnuplot (found on PATH). Returns NULL with err set ("gnuplot not
 * found: install it with apt-get install gnuplot-nox") when it is absent. */
gp_session *gp_open(vbix_error *err);

/* Stops gnuplot (its whole process group) and frees the session (NULL is
 * fine). */
void gp_close(gp_session *g);

/* 1 if the child is still alive. */
int gp_alive(const gp_session *g);

/* Draws spec with `set term dumb size w,h` and returns the text (malloc'ed,
 * form feed stripped, lines separated by '\n') in *text. */
int gp_render_dumb(gp_session *g, const plot_spec *spec, int w, int h, char **text, vbix_error *err);

/* Writes spec to path; the terminal follows the extension: .png (pngcairo),
 * .svg, .pdf (pdfcairo), .txt (dumb, w x h characters), .sixel (sixelgd,
 * the escape sequence a sixel terminal draws). w, h are pixels for
 * png/svg, ignored for pdf. path may hold any character (quotes included).
 * The file must be non-empty afterwards (an empty one is an error, see
 * gp_write_failed); give a fresh, empty file (e.g. outfile_reserve's
 * temporary) to know that this call wrote it. */
int gp_render_file(gp_session *g, const plot_spec *spec, const char *path, int w, int h, vbix_error *err);

/* Sets how long one plot may take before gnuplot is killed (ms; it is
 * respawned on the next call). Default 5000. */
void gp_set_timeout(gp_session *g, int ms);

/* 1 if the last plot gave up waiting for gnuplot (it was killed). */
int gp_timed_out(const gp_session *g);

/* 1 if the last gp_render_file failed because the file could not be
 * written (gnuplot left it empty, or rewriting the text failed), not
 * because of gnuplot itself. */
int gp_write_failed(const gp_session *g);

/* Stops gnuplot (end of input, then up to the timeout for it to exit; its
 * process group is killed after), frees the session and checks gnuplot's
 * exit status: 0, or an error naming the status or the signal. NULL gives
 * the "gnuplot not found" error. */
int gp_finish(gp_session *g, vbix_error *err);

#endif
