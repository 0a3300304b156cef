/* The plot pane: gnuplot's dumb terminal sized to the pane (with a timeout,
 * so a hung gnuplot cannot hang the UI), the built-in plot when gnuplot is
 * missing or failing, the sweep's progress, or the scenario's log. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cplot.h"
#include "ui.h"

#define GP_TUI_TIMEOUT_MS 600 /* the UI must not hang on a slow gnuplot */
#define GP_MAX_FAILURES 2

/* (Re)starts the gnuplot session (see ui.h). */
void ui_gp_start(tui_ui *u)
{
	vbix_error err;
	gp_close(u->gp);
	u->gp = gp_open(&err);
	u->gp_failures = 0;
	if (u->gp) {
		gp_set_timeout(u->gp, GP_TUI_TIMEOUT_MS);
		u->gp_why[0] = '\0';
	} else
		snprintf(u->gp_why, sizeof u->gp_why, "%s", err.msg);
}

/* The name of a plot view. */
const char *ui_view_name(int v)
{
	return v == PLOT_VIEW_SPEED       ? "control vs speed"
	       : v == PLOT_VIEW_DETUNING  ? "detuning vs CDR"
	       : v == TUI_VIEW_MOMENT_ENV ? "moment envelope (kN m)"
	       : v == TUI_VIEW_SHEAR_ENV  ? "shear envelope (kN)"
	       : v == TUI_VIEW_CROSSING   ? "the crossing"
	       : v == TUI_VIEW_MODES      ? "mode shapes"
	       : v == TUI_VIEW_ROAD       ? "road profile"
	       : v == TUI_VIEW_VEHICLE    ? "vehicle"
	       : v == TUI_VIEW_DRIVEBY    ? "drive-by spectra"
	       : v == TUI_VIEW_FRF        ? "FRF"
	       : v == TUI_VIEW_DESIGN     ? "robust TMD"
					  : "time";
}

/* The plot as a sixel image of the pane's w x h cells (gnuplot's sixelgd
 * into a temporary file, read back): 1 when u->sixel holds it, the pane's
 * text left blank under it; 0 (and a message) when it could not be made. */
static int sixel_plot(tui_ui *u, const plot_spec *spec, int w, int h)
{
	char path[] = "/tmp/vbix-plot-XXXXXX.sixel";
	int fd = mkstemps(path, 6);
	if (fd < 0)
		return 0;
	close(fd);
	int cw, ch;
	tui_cell_pixels(STDOUT_FILENO, &cw, &ch);
	vbix_error err;
	int rc = gp_render_file(u->gp, spec, path, w * cw, (h - 1) * ch, &err);
	FILE *f = rc ? NULL : fopen(path, "rb");
	char *buf = NULL;
	long size = 0;
	if (f && fseek(f, 0, SEEK_END) == 0 && (size = ftell(f)) > 0 && fseek(f, 0, SEEK_SET) == 0 &&
	    (buf = malloc((size_t)size)) && fread(buf, 1, (size_t)size, f) != (size_t)size) {
		free(buf);
		buf = NULL;
	}
	if (f)
		fclose(f);
	unlink(path);
	if (!buf) {
		ui_say(u, UI_MSG_ERROR, "sixel plot failed: %s", rc ? err.msg : "no image");
		return 0;
	}
	u->sixel = buf;
	u->sixel_len = (size_t)size;
	u->sixel_dirty = 1;
	u->plot_text = strdup("");
	return 1;
}

/* Renders the plot pane's text: gnuplot's dumb terminal sized to the pane,
 * or the built-in plot when gnuplot is missing or failing. */
void ui_update_plot(tui_ui *u)
{
	const tui_rect *r = &u->lay.pane[TUI_PANE_PLOT];
	u->plot_dirty = 0;
	u->plot_busy = 0;
	u->plot_serial = -1;
	free(u->plot_text);
	u->plot_text = NULL;
	free(u->sixel);
	u->sixel = NULL;
	u->sixel_len = 0;
	tui_app *a = u->app;
	if (a->view == PLOT_VIEW_TIME)
		snprintf(u->plot_title, sizeof u->plot_title, "Plot %d/%d %s", a->quant + 1, plot_quantity_count(),
			 plot_quantity_label(a->quant));
	else
		snprintf(u->plot_title, sizeof u->plot_title, "Plot: %s", ui_view_name(a->view));
	if (r->h < 3 || r->w < 22 || u->lay.too_small)
		return;
	int w = r->w - (r->x > 0 ? 1 : 0), h = r->h - 1;
	if (u->show_log) {
		tui_scenario *sc = &u->scen;
		if (tui_scenario_running(sc))
			snprintf(u->plot_title, sizeof u->plot_title, "Scenario %s: running (Esc stops)", sc->name);
		else if (sc->w.rc)
			snprintf(u->plot_title, sizeof u->plot_title, "Scenario %s: failed", sc->name);
		else
			snprintf(u->plot_title, sizeof u->plot_title, "Scenario %s: done in %.1f s (Esc closes)",
				 sc->name, sc->w.ms / 1000);
		u->scen_gen = atomic_load(&sc->gen);
		u->log_rows = h;
		int total = 0;
		u->plot_text = tui_scenario_view(sc, h, w, &u->log_scroll, &total);
		if (u->log_scroll > 0) /* scrolled back: where, instead of the state */
			snprintf(u->plot_title, sizeof u->plot_title, "Scenario %s: %d rows below (End)", sc->name,
				 u->log_scroll);
		return;
	}
	if (ui_text_view(u, w, h))
		return;
	plot_spec spec;
	double progress = 0;
	char why[200];
	int rc = a->view == TUI_VIEW_ROAD ? ui_road_plot(u, &spec, why, sizeof why)
					  : tui_app_plot(a, &spec, &progress, why, sizeof why);
	if (rc == 0 && a->view == TUI_VIEW_ROAD)
		rc = -1; /* a smooth road: why says so */
	char buf[256];
	if (rc == 0) {
		u->plot_busy = 1;
		u->plot_dirty = 1; /* keep the progress moving */
		if (progress < 0)
			snprintf(buf, sizeof buf, "\n\n  computing the envelope ...\n");
		else
			snprintf(buf, sizeof buf, "\n\n  computing the sweep ... %3.0f%%\n\n  (Esc cancels)\n",
				 100 * progress);
		u->plot_text = strdup(buf);
		return;
	}
	/* a time plot shows the results' histories, the other views the case's */
	u->plot_serial = a->view == PLOT_VIEW_TIME ? a->res_serial : a->serial;
	if (rc < 0) {
		snprintf(buf, sizeof buf, "\n\n  %s\n", why);
		u->plot_text = strdup(buf);
		return;
	}
	spec.title[0] = '\0'; /* the pane title says it, with the unit */
	if (a->view == PLOT_VIEW_TIME && u->pin.on)
		tui_pin_overlay(&u->pin, a->quant, &spec);
	if (a->view == PLOT_VIEW_TIME) {
		char q[24];
		snprintf(q, sizeof q, " %d/%d", a->quant + 1, plot_quantity_count());
		snprintf(u->plot_title, sizeof u->plot_title, "Plot%s %s", q, spec.ylabel);
	} else
		snprintf(u->plot_title, sizeof u->plot_title, "Plot: %s", ui_view_name(a->view));
	if (u->gfx == TUI_GFX_SIXEL && u->gp && u->gp_failures < GP_MAX_FAILURES && sixel_plot(u, &spec, w, h))
		return;
	if (u->gfx != TUI_GFX_CURSES && u->gp && u->gp_failures < GP_MAX_FAILURES) {
		vbix_error err;
		char *text = NULL;
		if (gp_render_dumb(u->gp, &spec, w, h, &text, &err) == 0) {
			u->gp_failures = 0;
			u->plot_text = text;
			return;
		}
		/* a hung gnuplot is not waited for twice; other errors get a retry */
		u->gp_failures = gp_timed_out(u->gp) ? GP_MAX_FAILURES : u->gp_failures + 1;
		if (u->gp_failures >= GP_MAX_FAILURES)
			snprintf(u->gp_why, sizeof u->gp_why, "%.300s; built-in plot (g retries)", err.msg);
		ui_say(u, UI_MSG_ERROR, "%s", err.msg);
	}
	u->plot_text = tui_cplot(&spec, w, h);
	if (u->gp_why[0] && !u->msg[0])
		ui_say(u, UI_MSG_INFO, "built-in plot: %s", u->gp_why);
}
