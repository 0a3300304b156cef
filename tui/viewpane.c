/* The explorer's own views in the plot pane (ui.h, viewpane.c part): the
 * crossing played frame by frame, the mode shapes, the road profile, the
 * vehicle with its presets; compare (A pinned against the current case B)
 * and the explanation of a results line; the sixel image after a frame. */
#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "preset.h"
#include "ui.h"

/* The crossing's speeds: simulated seconds per second of wall time. */
static const double speeds[] = {0.05, 0.1, 0.25, 0.5, 1, 2};
#define NSPEEDS (int)(sizeof speeds / sizeof speeds[0])

static void speed_name(int i, char *buf, size_t size)
{
	if (speeds[i] < 1)
		snprintf(buf, size, "x1/%.0f", 1 / speeds[i]);
	else
		snprintf(buf, size, "x%.0f", speeds[i]);
}

/* Takes the crossing's worker result; starts a worker for the current case
 * when the crossing shown is for another. Returns 1 when a new one arrived. */
static int cross_poll(tui_ui *u)
{
	tui_app *a = u->app;
	int got = 0;
	if (tui_worker_poll(&u->cross.w)) {
		if (u->cross.w.rc == 0 && u->cross.serial == a->serial) {
			tui_crossing_free(&u->crossing);
			u->crossing = u->cross.c;
			memset(&u->cross.c, 0, sizeof u->cross.c); /* now u->crossing's */
			u->cross_serial = u->cross.serial;
			u->cross_frame = tui_crossing_frame_at(&u->crossing, u->cross_t);
			got = 1;
		} else {
			if (u->cross.w.rc && u->cross.serial == a->serial) {
				ui_say(u, UI_MSG_ERROR, "the crossing failed: %s", u->cross.w.err.msg);
				u->cross_serial = a->serial; /* not retried until the case changes */
				tui_crossing_free(&u->crossing);
			}
			tui_crossing_free(&u->cross.c);
		}
	}
	if (a->view == TUI_VIEW_CROSSING && u->cross_serial != a->serial && !tui_worker_running(&u->cross.w)) {
		vbix_error err;
		if (tui_crossjob_start(&u->cross, &a->params, a->serial, &err))
			ui_say(u, UI_MSG_ERROR, "%s", err.msg);
	}
	return got;
}

int ui_cross_playing(const tui_ui *u)
{
	return u->cross_play && u->app->view == TUI_VIEW_CROSSING && !u->show_log;
}

int ui_cross_tick(tui_ui *u)
{
	int redraw = cross_poll(u);
	if (!ui_cross_playing(u) || u->crossing.nframes == 0)
		return redraw;
	double now = tui_now_ms();
	const tui_crossing *c = &u->crossing;
	u->cross_t += (now - u->cross_wall) / 1000 * speeds[u->cross_speed];
	u->cross_wall = now;
	if (u->cross_t > c->t[c->nframes - 1])
		u->cross_t = c->t[0]; /* loops */
	int f = tui_crossing_frame_at(c, u->cross_t);
	if (f == u->cross_frame)
		return redraw;
	u->cross_frame = f;
	return 1;
}

static void cross_step(tui_ui *u, int d)
{
	const tui_crossing *c = &u->crossing;
	if (c->nframes == 0)
		return;
	int f = u->cross_frame + d;
	f = f < 0 ? 0 : f >= c->nframes ? c->nframes - 1 : f;
	u->cross_frame = f;
	u->cross_t = c->t[f];
	u->cross_play = 0;
}

/* The vehicle presets: those that set a vehicle other than the default one
 * (and the default preset, the quarter car). */
static void load_vehicles(tui_ui *u)
{
	char names[UI_MAX_PRESETS][64];
	int n = preset_list(names, UI_MAX_PRESETS);
	u->nveh = 0;
	for (int i = 0; i < n && u->nveh < UI_MAX_VEHICLES; i++) {
		vbix_params p;
		vbix_error err;
		if (preset_load(names[i], &p, &err))
			continue;
		static const char *const models[] = {"quarter car", "moving force", "half car", "2-axle truck",
						     "5-axle truck"};
		int vm = p.vehicle_model >= 0 && p.vehicle_model < 5 ? p.vehicle_model : 0;
		if (vm == VBIX_VEHICLE_QUARTER_CAR && strcmp(names[i], VBIX_DEFAULT_PRESET))
			continue;
		if (snprintf(u->veh_names[u->nveh], sizeof u->veh_names[0], "%s", names[i]) >= (int)sizeof u->veh_names[0])
			continue; /* a name too long to show whole */
		snprintf(u->veh_desc[u->nveh], sizeof u->veh_desc[0], "%s, %.0f km/h", models[vm], 3.6 * p.v0);
		if (!strcmp(names[i], u->app->preset))
			u->veh_sel = u->nveh;
		u->nveh++;
	}
}

/* Takes a finished drive-by or design job: *shown becomes the case it was
 * for, a failure goes to the status line. */
static void engjob_poll(tui_ui *u, tui_engjob *j, int *shown)
{
	if (!tui_worker_poll(&j->w))
		return;
	*shown = j->serial;
	if (j->w.rc)
		ui_say(u, UI_MSG_ERROR, "%s", j->w.err.msg);
}

/* Starts j for the current case; a failure to start is kept as the job's. */
static void engjob_run(tui_ui *u, tui_engjob *j, int kind, int *shown)
{
	vbix_error err;
	if (tui_engjob_start(j, kind, &u->app->params, u->app->serial, &err)) {
		j->w.rc = -1;
		j->w.err = err;
		*shown = u->app->serial;
		ui_say(u, UI_MSG_ERROR, "%s", err.msg);
	}
}

/* The drive-by spectra of the current case, computed on a worker. */
static int driveby_view(tui_ui *u, int w, int h)
{
	tui_app *a = u->app;
	char buf[sizeof(vbix_error) + 32]; /* the whole message */
	snprintf(u->plot_title, sizeof u->plot_title, "Drive-by spectra: body and contact acceleration");
	engjob_poll(u, &u->db, &u->db_serial);
	if (u->db_serial != a->serial && !tui_worker_running(&u->db.w))
		engjob_run(u, &u->db, TUI_ENGJOB_DRIVEBY, &u->db_serial);
	if (tui_worker_running(&u->db.w)) {
		u->plot_busy = 1;
		u->plot_dirty = 1;
		u->plot_text = strdup("\n\n  computing the drive-by spectra ...\n");
		return 1;
	}
	if (u->db.w.rc) {
		snprintf(buf, sizeof buf, "\n\n  no drive-by: %s\n", u->db.w.err.msg);
		u->plot_text = strdup(buf);
	} else
		u->plot_text = tui_driveby_render(&u->db.db, w, h);
	u->plot_serial = a->serial;
	return 1;
}

static int frf_view(tui_ui *u, int w, int h)
{
	vbix_error err;
	char buf[sizeof(vbix_error) + 32]; /* the whole message */
	snprintf(u->plot_title, sizeof u->plot_title, "FRF: receptance |H| at x_obs (m/N)");
	u->plot_text = tui_frf_render(u->app->model, w, h, &err);
	if (!u->plot_text) {
		ui_say(u, UI_MSG_ERROR, "FRF: %s", err.msg);
		snprintf(buf, sizeof buf, "\n\n  no FRF: %s\n", err.msg);
		u->plot_text = strdup(buf);
	}
	u->plot_serial = u->app->serial;
	return 1;
}

/* The robust TMD design: computed on Enter only (a few seconds). */
static int design_view(tui_ui *u, int w, int h)
{
	tui_app *a = u->app;
	char state[300] = "";
	snprintf(u->plot_title, sizeof u->plot_title, "Robust TMD: control vs crack depth (Enter computes)");
	engjob_poll(u, &u->des, &u->des_serial);
	const vbix_design_result *r = NULL;
	if (tui_worker_running(&u->des.w)) {
		u->plot_busy = 1;
		u->plot_dirty = 1;
		snprintf(state, sizeof state, "computing the robust TMD design ...");
	} else if (u->des_serial == a->serial && u->des.w.rc)
		snprintf(state, sizeof state, "the design failed: %.250s", u->des.w.err.msg);
	else if (u->des_serial == a->serial)
		r = &u->des.des;
	if (!u->des_told && u->des_serial == a->serial && !tui_worker_running(&u->des.w)) {
		u->des_told = 1; /* replaces "computing ..." */
		if (u->des.w.rc)
			ui_say(u, UI_MSG_ERROR, "robust TMD design: %s", u->des.w.err.msg);
		else
			ui_say(u, UI_MSG_INFO, "robust TMD design done");
	}
	u->plot_text = tui_design_render(r, state, w, h);
	u->plot_serial = a->serial;
	return 1;
}

static int design_start(tui_ui *u)
{
	if (tui_worker_running(&u->des.w))
		return ui_say(u, UI_MSG_INFO, "the design is computing"), UI_DONE;
	u->des_serial = -1;
	u->des_told = 0;
	engjob_run(u, &u->des, TUI_ENGJOB_DESIGN, &u->des_serial);
	if (tui_worker_running(&u->des.w))
		ui_say(u, UI_MSG_INFO, "computing the robust TMD design ...");
	return UI_DONE | UI_REDRAW;
}

int ui_text_view(tui_ui *u, int w, int h)
{
	tui_app *a = u->app;
	if (!a->model)
		return 0;
	char status[64], sp[16];
	switch (a->view) {
	case TUI_VIEW_CROSSING:
		cross_poll(u);
		snprintf(u->plot_title, sizeof u->plot_title, "Crossing: deflected beam, vehicle, TMD");
		if (u->cross_serial != a->serial) {
			u->plot_busy = 1; /* polled until it is in; the old crossing plays meanwhile */
			u->plot_dirty = 1;
			if (u->crossing.nframes == 0) {
				u->plot_text = strdup("\n\n  computing the crossing ...\n");
				return 1;
			}
		}
		if (u->crossing.nframes == 0) {
			u->plot_text = strdup("\n\n  no crossing (the run failed)\n");
			return 1;
		}
		speed_name(u->cross_speed, sp, sizeof sp);
		snprintf(status, sizeof status, "%s %s%s", u->cross_play ? "playing" : "paused", sp,
			 u->cross_serial != a->serial ? " [computing]" : "");
		u->plot_text = tui_crossing_render(&u->crossing, u->cross_frame, w, h, status);
		u->plot_serial = a->serial;
		return 1;
	case TUI_VIEW_MODES: {
		int n = vbix_model_nmodes(a->model);
		u->mode_sel = u->mode_sel < 0 ? 0 : u->mode_sel >= n ? n - 1 : u->mode_sel;
		snprintf(u->plot_title, sizeof u->plot_title, "Mode shapes (,/. or Up/Down: mode)");
		u->plot_text = tui_modes_render(a->model, a->hist_no.data ? &a->hist_no : NULL, u->mode_sel, w, h);
		u->plot_serial = a->res_serial;
		return 1;
	}
	case TUI_VIEW_VEHICLE:
		if (u->nveh == 0)
			load_vehicles(u);
		snprintf(u->plot_title, sizeof u->plot_title, "Vehicle (,/. or Up/Down, Enter loads)");
		u->plot_text = tui_vehicle_render(a->model, u->veh_names, u->veh_desc, u->nveh, u->veh_sel, w, h);
		u->plot_serial = a->serial;
		return 1;
	case TUI_VIEW_DRIVEBY:
		return driveby_view(u, w, h);
	case TUI_VIEW_FRF:
		return frf_view(u, w, h);
	case TUI_VIEW_DESIGN:
		return design_view(u, w, h);
	default:
		return 0;
	}
}

int ui_road_plot(tui_ui *u, plot_spec *spec, char *why, size_t size)
{
	if (!u->app->model)
		return snprintf(why, size, "no case computed"), -1;
	return tui_road_spec(u->app->model, spec, u->road_x, u->road_y, why, size);
}

/* Steps the item of a view: the crossing's frame, the mode, the vehicle. */
static int view_step(tui_ui *u, int d)
{
	tui_app *a = u->app;
	switch (a->view) {
	case TUI_VIEW_CROSSING:
		cross_step(u, d);
		break;
	case TUI_VIEW_MODES:
		u->mode_sel += d;
		break;
	case TUI_VIEW_VEHICLE:
		if (u->nveh > 0)
			u->veh_sel = ((u->veh_sel + d) % u->nveh + u->nveh) % u->nveh;
		break;
	default:
		return UI_PASS;
	}
	return UI_DONE | UI_REDRAW;
}

static int load_vehicle(tui_ui *u)
{
	return u->nveh > 0 ? ui_load_preset(u, u->veh_names[u->veh_sel]) : UI_DONE;
}

int ui_view_handler(tui_ui *u, enum tui_action act)
{
	int count = u->count ? u->count : 1;
	u->count = 0;
	int big = u->app->view == TUI_VIEW_CROSSING ? 20 : 1;
	switch (act) {
	case TUI_A_UP:
	case TUI_A_DEC:
		return view_step(u, -count);
	case TUI_A_DOWN:
	case TUI_A_INC:
		return view_step(u, count);
	case TUI_A_DEC_BIG:
		return view_step(u, -big * count);
	case TUI_A_INC_BIG:
		return view_step(u, big * count);
	case TUI_A_HOME:
	case TUI_A_END:
		if (u->app->view != TUI_VIEW_CROSSING)
			return UI_PASS;
		return view_step(u, act == TUI_A_HOME ? -(1 << 20) : 1 << 20);
	case TUI_A_ENTER:
		return u->app->view == TUI_VIEW_VEHICLE ? load_vehicle(u)
		       : u->app->view == TUI_VIEW_DESIGN ? design_start(u)
							 : UI_PASS;
	default:
		return UI_PASS;
	}
}

/* A: pins the current case as A; X: swaps A and B; c: clears. */
static int compare_action(tui_ui *u, enum tui_action act)
{
	tui_app *a = u->app;
	vbix_error err;
	if (act == TUI_A_UNPIN) {
		if (!u->pin.on)
			return ui_say(u, UI_MSG_INFO, "nothing pinned (A pins this case as A)"), UI_DONE;
		tui_pin_clear(&u->pin);
		ui_say(u, UI_MSG_INFO, "compare cleared");
		return UI_DONE | UI_REDRAW;
	}
	if (!a->model || tui_app_busy(a))
		return ui_say(u, UI_MSG_INFO, "wait for the results (computing)"), UI_DONE;
	if (act == TUI_A_PIN || !u->pin.on) {
		if (tui_pin_set(&u->pin, &a->params, a->preset, &a->res, &a->hist_no, &a->hist_tmd, &err))
			return ui_say(u, UI_MSG_ERROR, "cannot pin: %s", err.msg), UI_DONE;
		ui_say(u, UI_MSG_INFO, "pinned as A: change parameters to compare B against it (X swaps, c clears)");
		return UI_DONE | UI_REDRAW;
	}
	/* swap: the current case becomes A, A's parameters the case */
	tui_pin old = u->pin;
	memset(&u->pin, 0, sizeof u->pin);
	if (tui_pin_set(&u->pin, &a->params, a->preset, &a->res, &a->hist_no, &a->hist_tmd, &err)) {
		tui_pin_clear(&u->pin);
		u->pin = old;
		return ui_say(u, UI_MSG_ERROR, "cannot swap: %s", err.msg), UI_DONE;
	}
	int rc = tui_app_replace(a, &old.params, &err);
	tui_pin_clear(&old);
	if (rc)
		return ui_say(u, UI_MSG_ERROR, "cannot swap: %s", err.msg), UI_DONE;
	return UI_DONE | ui_changed(u, "swapped A and B (u undoes)");
}

int ui_act_views(tui_ui *u, enum tui_action act)
{
	tui_app *a = u->app;
	char sp[16];
	switch (act) {
	case TUI_A_VIEW_PREV:
		u->show_log = 0;
		a->view = (a->view + TUI_NVIEWS - 1) % TUI_NVIEWS;
		break;
	case TUI_A_CROSSING:
		u->show_log = 0;
		a->view = TUI_VIEW_CROSSING;
		break;
	case TUI_A_PLAY:
		if (a->view != TUI_VIEW_CROSSING)
			u->show_log = 0, a->view = TUI_VIEW_CROSSING;
		u->cross_play = !u->cross_play;
		u->cross_wall = tui_now_ms();
		speed_name(u->cross_speed, sp, sizeof sp);
		ui_say(u, UI_MSG_INFO, "crossing %s %s", u->cross_play ? "playing" : "paused", sp);
		return UI_DONE | UI_REDRAW;
	case TUI_A_STEP_FWD:
	case TUI_A_STEP_BACK: {
		int rc = view_step(u, act == TUI_A_STEP_FWD ? 1 : -1);
		return rc == UI_PASS ? (ui_say(u, UI_MSG_INFO, ",/. step the crossing, the mode, the vehicle: v"),
					UI_DONE)
				     : rc;
	}
	case TUI_A_FASTER:
	case TUI_A_SLOWER:
		u->cross_speed += act == TUI_A_FASTER ? 1 : -1;
		u->cross_speed = u->cross_speed < 0 ? 0 : u->cross_speed >= NSPEEDS ? NSPEEDS - 1 : u->cross_speed;
		speed_name(u->cross_speed, sp, sizeof sp);
		ui_say(u, UI_MSG_INFO, "crossing speed %s of real time", sp);
		return UI_DONE | UI_REDRAW;
	case TUI_A_PIN:
	case TUI_A_SWAP:
	case TUI_A_UNPIN:
		return compare_action(u, act);
	case TUI_A_EXPLAIN:
		return ui_explain_selected(u);
	default: /* v: the view already set */
		break;
	}
	if (a->view == TUI_VIEW_VEHICLE) {
		load_vehicles(u);
		u->focus = TUI_PANE_PLOT; /* Up/Down pick, Enter loads */
	}
	if (a->view == TUI_VIEW_DESIGN)
		u->focus = TUI_PANE_PLOT; /* Enter computes */
	ui_say(u, UI_MSG_INFO, "view: %s%s", ui_view_name(a->view),
	       a->view == TUI_VIEW_CROSSING ? " (Space plays, ,/. step, {/} speed)" : "");
	return UI_DONE | UI_REDRAW;
}

int ui_explain_selected(tui_ui *u)
{
	tui_line lines[48];
	if (!u->app->model)
		return UI_DONE;
	int n = ui_results_lines(u, u->lay.pane[TUI_PANE_RESULTS].w - 1, lines, 48);
	int k = 1 + u->results_sel;
	u->explain = tui_explain(k < n ? lines[k].text : "");
	u->overlay = UI_EXPLAIN;
	return UI_DONE;
}

void ui_sixel_flush(tui_ui *u)
{
	if (!u->sixel || !u->sixel_dirty || u->overlay != UI_NONE || u->lay.too_small)
		return;
	const tui_rect *r = &u->lay.pane[TUI_PANE_PLOT];
	if (r->h < 2)
		return;
	u->sixel_dirty = 0;
	int x = r->x + (r->x > 0 ? 1 : 0);
	printf("\0337\033[%d;%dH", r->y + 2, x + 1);
	fwrite(u->sixel, 1, u->sixel_len, stdout);
	printf("\0338");
	fflush(stdout);
}

void ui_views_free(tui_ui *u)
{
	tui_worker_cancel(&u->cross.w);
	tui_crossing_free(&u->cross.c);
	tui_crossing_free(&u->crossing);
	tui_worker_cancel(&u->db.w);
	tui_worker_cancel(&u->des.w);
	tui_engjob_free(&u->db);
	tui_engjob_free(&u->des);
	tui_pin_clear(&u->pin);
	free(u->sixel);
	u->sixel = NULL;
}
