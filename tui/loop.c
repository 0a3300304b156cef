/* The explorer's one loop: poll the workers, redraw the plot when asked,
 * draw, read a key with a timeout, act. */
#include <curses.h>
#include <string.h>

#include "ui.h"

/* Polls the background run, the scenario and the exports; returns
 * UI_REDRAW when the plot must be redrawn. */
static int poll_workers(tui_ui *u)
{
	int failed = 0, rc = 0;
	vbix_error perr;
	int was_busy = tui_app_busy(u->app);
	int res_serial = u->app->res_serial;
	if (tui_app_poll(u->app, &failed, &perr))
		rc |= UI_REDRAW;
	if (u->trace.f && u->app->res_serial != res_serial) {
		double now = tui_now_ms();
		tui_trace_event(&u->trace, now, "run", u->app->res_serial, "worker_ms=%.3f late_ms=%.3f",
				u->app->recompute_ms, now - u->app->res_done_at);
	}
	if (failed)
		ui_say(u, UI_MSG_ERROR, "the run failed: %s", perr.msg);
	else if (was_busy && !tui_app_busy(u->app) && u->msg_kind != UI_MSG_ERROR)
		ui_say(u, UI_MSG_INFO, "results updated (computed in %.0f ms in the background)",
		       u->app->recompute_ms);
	rc |= ui_poll_scenario(u);
	ui_poll_exports(u);
	return rc;
}

/* The trace's frame events, after a refresh: the first frame that shows a
 * case's numbers, its plot, its seed average. */
static void trace_frame(tui_ui *u, double draw_ms, double refresh_ms, double cpu_ms)
{
	tui_trace *t = &u->trace;
	tui_app *a = u->app;
	double now = tui_now_ms();
	int shown = a->model && !u->lay.too_small && u->lay.pane[TUI_PANE_RESULTS].h > 0;
	if (shown && a->res_serial != t->numbers) {
		t->numbers = a->res_serial;
		tui_trace_event(t, now, "numbers", a->res_serial,
				"run_ms=%.3f draw_ms=%.3f refresh_ms=%.3f frame_cpu_ms=%.3f", a->recompute_ms, draw_ms,
				refresh_ms, cpu_ms);
	}
	if (!u->plot_busy && u->plot_serial >= 0 && (u->plot_serial != t->plot || a->view != t->plot_view)) {
		t->plot = u->plot_serial;
		t->plot_view = a->view;
		if (a->view == TUI_VIEW_MOMENT_ENV || a->view == TUI_VIEW_SHEAR_ENV)
			tui_trace_event(t, now, "envelope", u->plot_serial, "worker_ms=%.3f", a->envjob.w.ms);
		else
			tui_trace_event(t, now, a->view == PLOT_VIEW_TIME ? "plot" : "sweep", u->plot_serial,
					"view=%d", a->view);
	}
	if (shown && tui_app_seeds_ready(a) && a->seed_serial != t->seeds) {
		t->seeds = a->seed_serial;
		tui_trace_event(t, now, "seeds", a->seed_serial, "n=%d worker_ms=%.3f", a->seed_nseeds, a->seed_ms);
	}
}

/* Draws the screen and sends it to the terminal. */
static void frame(tui_ui *u)
{
	double t0 = 0, t1 = 0, c0 = 0;
	if (u->trace.f)
		t0 = tui_now_ms(), c0 = tui_trace_cpu_ms();
	ui_draw(u);
	u->drawn_serial = u->app->res_serial;
	if (u->trace.f)
		t1 = tui_now_ms();
	refresh();
	ui_sixel_flush(u);
	if (u->trace.f)
		trace_frame(u, t1 - t0, tui_now_ms() - t1, tui_trace_cpu_ms() - c0);
}

static void draw(tui_ui *u, double key_t0)
{
	/* new numbers (a key's, or a background run's just taken) are shown
	 * before the plot is rendered (gnuplot: tens of ms) */
	int fresh = u->app->res_serial != u->drawn_serial;
	if (u->plot_dirty && u->plot_text && (key_t0 > 0 || fresh)) {
		frame(u);
		if (key_t0 > 0 && u->nnum < UI_MAX_LAT)
			u->num_lat[u->nnum++] = tui_now_ms() - key_t0;
	}
	if (u->plot_dirty) {
		double t0 = tui_now_ms();
		ui_update_plot(u);
		if (u->nplot < UI_MAX_LAT && !u->plot_busy)
			u->plot_lat[u->nplot++] = tui_now_ms() - t0;
	}
	frame(u);
	if (key_t0 > 0) {
		u->last_lat = tui_now_ms() - key_t0;
		if (u->nlat < UI_MAX_LAT)
			u->lat[u->nlat++] = u->last_lat;
	}
}

/* The trace's key events: a key read at t_read that changed the case, and
 * when its handling returned (the model built, a short run computed). */
static void trace_key(tui_ui *u, int ch, double t_read, double cpu0)
{
	double cpu = tui_trace_cpu_ms() - cpu0;
	tui_app *a = u->app;
	char what[48];
	snprintf(what, sizeof what, "%.*s", (int)strcspn(u->msg, " "), u->msg);
	int bg = tui_app_busy(a);
	tui_trace_event(&u->trace, t_read, "key", a->serial, "ch=%d", ch);
	tui_trace_event(&u->trace, tui_now_ms(), "accepted", a->serial,
			"bg=%d build_ms=%.3f run_ms=%.3f cpu_ms=%.3f what=%s", bg, a->build_ms,
			bg ? 0.0 : a->recompute_ms, cpu, what[0] ? what : "-");
}

/* Handles a key read at t_read and the keys typed before the next frame
 * (key repeat); returns 1 to quit. */
static int keys(tui_ui *u, int ch, double t_read)
{
	if (u->msg_kind == UI_MSG_ERROR || !u->input)
		u->msg[0] = '\0';
	for (int n = 0; n < 64; n++) {
		int serial = u->app->serial;
		double cpu0 = u->trace.f ? tui_trace_cpu_ms() : 0;
		int rc = ui_handle_key(u, ch);
		int changed = u->app->serial != serial;
		if (u->trace.f && changed)
			trace_key(u, ch, t_read, cpu0);
		/* a change whose run went to a worker leaves the time plot as it
		 * is: rendered now it would be the old results' again, and the loop
		 * would sit in gnuplot while the new ones wait; they redraw it */
		if ((rc & UI_REDRAW) &&
		    !(changed && tui_app_busy(u->app) && u->app->view == PLOT_VIEW_TIME && !u->show_log))
			u->plot_dirty = 1;
		if (rc & UI_QUIT)
			return 1;
		timeout(0);
		if ((ch = getch()) == ERR)
			break;
		t_read = tui_now_ms();
	}
	return 0;
}

/* The loop (see ui.h). */
int ui_run_loop(tui_ui *u, long max_frames)
{
	long frames = 0;
	double key_t0 = 0;
	u->plot_dirty = 1;
	u->plot_serial = -1;
	ui_relayout(u);
	tui_trace_start(&u->trace, tui_now_ms(), u->app->serial, u->cols, u->lines, u->app->preset);
	for (;;) {
		if (screen_pending_signal())
			return 0;
		if (poll_workers(u) & UI_REDRAW)
			u->plot_dirty = 1;
		if (ui_cross_tick(u))
			u->plot_dirty = 1;
		draw(u, key_t0);
		key_t0 = 0;
		if (max_frames > 0 && ++frames >= max_frames)
			return 0;
		/* a result the screen waits for (a long run's numbers, the seed
		 * average, the envelope) is shown within 5 ms of its worker's end;
		 * the progress of sweeps, scenarios and exports every 50 ms */
		int awaited = tui_app_busy(u->app) || tui_app_seeds_busy(u->app) ||
			      tui_worker_running(&u->app->envjob.w);
		int busy = u->plot_busy || tui_scenario_running(&u->scen) || ui_exporting(u);
		timeout(awaited ? 5 : ui_cross_playing(u) ? 30 : busy ? 50 : 250);
		int ch = getch();
		if (ch == ERR)
			continue;
		key_t0 = tui_now_ms();
		if (keys(u, ch, key_t0))
			return 0;
	}
}
