/* Key dispatch, as htop's panels: a key first goes to the mode that owns
 * it (a value being typed, an overlay, the CSV confirmation, a screen that
 * is too small), then as an action to the focused pane's handler, then to
 * the parameter list on the left (the model's or the scenario's form), and
 * last to the table of actions that belong to no pane. Handlers return
 * UI_* flags: UI_REDRAW asks the loop to redraw the plot. */
#include <curses.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "preset.h"
#include "ui.h"

/* The status line message. */
void ui_say(tui_ui *u, int kind, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(u->msg, sizeof u->msg, fmt, ap);
	va_end(ap);
	u->msg_kind = kind;
}

static void next_pane(tui_ui *u, int dir)
{
	for (int i = 0; i < TUI_NPANES; i++) {
		u->focus = (u->focus + dir + TUI_NPANES) % TUI_NPANES;
		if (u->lay.pane[u->focus].h > 0)
			break;
	}
}

/* Recomputes the layout (see ui.h). */
int ui_relayout(tui_ui *u)
{
	getmaxyx(stdscr, u->lines, u->cols);
	tui_layout_compute(u->cols, u->lines, ui_left_full(u), u->zoom, &u->lay);
	if (u->lay.pane[u->focus].h == 0)
		next_pane(u, 1);
	return UI_REDRAW;
}

/* ---- the panes on the right ---- */

static int step_quantity(tui_ui *u, int d)
{
	tui_app *a = u->app;
	int n = plot_quantity_count();
	a->view = PLOT_VIEW_TIME;
	a->quant = ((a->quant + d) % n + n) % n;
	return UI_DONE | UI_REDRAW;
}

/* An envelope view: Up/Down and +/- switch between moment and shear. */
static int envelope_handler(tui_ui *u, enum tui_action act)
{
	switch (act) {
	case TUI_A_UP:
	case TUI_A_DOWN:
	case TUI_A_INC:
	case TUI_A_INC_BIG:
	case TUI_A_DEC:
	case TUI_A_DEC_BIG:
		u->count = 0;
		u->app->view = u->app->view == TUI_VIEW_MOMENT_ENV ? TUI_VIEW_SHEAR_ENV : TUI_VIEW_MOMENT_ENV;
		ui_say(u, UI_MSG_INFO, "view: %s", ui_view_name(u->app->view));
		return UI_DONE | UI_REDRAW;
	default:
		return UI_PASS;
	}
}

/* The plot pane: Up/Down and +/- cycle the quantity (in an envelope view:
 * moment or shear). */
static int plot_handler(tui_ui *u, enum tui_action act)
{
	int count = u->count ? u->count : 1;
	if (u->app->view == TUI_VIEW_MOMENT_ENV || u->app->view == TUI_VIEW_SHEAR_ENV)
		return envelope_handler(u, act);
	if (u->app->view >= TUI_VIEW_CROSSING)
		return ui_view_handler(u, act);
	switch (act) {
	case TUI_A_UP:
	case TUI_A_DOWN:
		return step_quantity(u, act == TUI_A_UP ? -1 : 1);
	case TUI_A_INC:
	case TUI_A_INC_BIG:
	case TUI_A_DEC:
	case TUI_A_DEC_BIG:
		u->count = 0;
		return step_quantity(u, (act == TUI_A_INC || act == TUI_A_INC_BIG ? 1 : -1) * count);
	default:
		return UI_PASS;
	}
}

/* The scenario log, while it is shown: PgUp/PgDn page it, Home/End go to
 * its top and end, Up/Down scroll it a row when the plot pane has the focus. */
static int log_handler(tui_ui *u, enum tui_action act)
{
	int page = u->log_rows > 1 ? u->log_rows - 1 : 1;
	switch (act) {
	case TUI_A_PGUP:
		u->log_scroll += page;
		break;
	case TUI_A_PGDN:
		u->log_scroll -= page;
		break;
	case TUI_A_HOME:
		u->log_scroll = 1 << 30; /* clamped to the top when drawn */
		break;
	case TUI_A_END:
		u->log_scroll = 0;
		break;
	case TUI_A_UP:
	case TUI_A_DOWN:
		if (u->focus != TUI_PANE_PLOT)
			return UI_PASS;
		u->log_scroll += act == TUI_A_UP ? 1 : -1;
		break;
	default:
		return UI_PASS;
	}
	if (u->log_scroll < 0)
		u->log_scroll = 0;
	return UI_DONE | UI_REDRAW;
}

/* The results pane: Up/Down select a line (the pane scrolls to keep it
 * shown), Enter or i explains it. */
static int results_handler(tui_ui *u, enum tui_action act)
{
	if (act == TUI_A_ENTER || act == TUI_A_EXPLAIN)
		return ui_explain_selected(u);
	if (act != TUI_A_UP && act != TUI_A_DOWN)
		return UI_PASS;
	u->results_sel += act == TUI_A_UP ? -1 : 1;
	if (u->results_sel < 0)
		u->results_sel = 0;
	return UI_DONE;
}

/* ---- actions of no pane ---- */

static int act_quit(tui_ui *u, enum tui_action act)
{
	(void)u, (void)act;
	return UI_QUIT;
}

static int act_help(tui_ui *u, enum tui_action act)
{
	(void)act;
	u->overlay = UI_HELP;
	return UI_DONE;
}

static int act_pane(tui_ui *u, enum tui_action act)
{
	next_pane(u, act == TUI_A_NEXT_PANE ? 1 : -1);
	return UI_DONE;
}

static int act_redraw(tui_ui *u, enum tui_action act)
{
	(void)act;
	clearok(curscr, TRUE);
	return UI_DONE | ui_relayout(u);
}

static int act_quantity(tui_ui *u, enum tui_action act)
{
	if (u->show_log) {
		u->show_log = 0;
		return UI_DONE | UI_REDRAW;
	}
	int d = (act == TUI_A_NEXT_QUANT ? 1 : -1) * (u->count ? u->count : 1);
	u->count = 0;
	if (u->app->view != PLOT_VIEW_TIME) {
		u->app->view = PLOT_VIEW_TIME;
		return UI_DONE | UI_REDRAW;
	}
	return step_quantity(u, d);
}

static int act_view(tui_ui *u, enum tui_action act)
{
	(void)act;
	u->show_log = 0;
	u->app->view = (u->app->view + 1) % TUI_NVIEWS;
	return ui_act_views(u, TUI_A_NONE);
}

static int act_phase(tui_ui *u, enum tui_action act)
{
	(void)act;
	static const char *const names[TUI_NPHASES] = {"overall", "during the passage", "in the free phase"};
	u->phase = (u->phase + 1) % TUI_NPHASES;
	ui_say(u, UI_MSG_INFO, "peaks %s", names[u->phase]);
	return UI_DONE;
}

/* m: the results of a rough road as the mean, the p95 over the seeds, or
 * this seed's run. */
static int act_seeds(tui_ui *u, enum tui_action act)
{
	(void)act;
	static const char *const names[3] = {"mean over the seeds", "95th percentile over the seeds",
					     "this seed's run (road.seed)"};
	tui_app *a = u->app;
	u->seed_show = (u->seed_show + 1) % 3;
	if (a->seeds <= 0)
		ui_say(u, UI_MSG_INFO, "seed average off (vbix tui --seeds N turns it on)");
	else if (!a->model || !tui_seeds_rough(vbix_model_params(a->model)))
		ui_say(u, UI_MSG_INFO, "results: %s (applies on a rough road: road.class or road.gd)",
		       names[u->seed_show]);
	else
		ui_say(u, UI_MSG_INFO, "results: %s", names[u->seed_show]);
	return UI_DONE;
}

static int act_presets(tui_ui *u, enum tui_action act)
{
	(void)act;
	u->npresets = preset_list(u->presets, UI_MAX_PRESETS);
	u->preset_sel = 0;
	for (int i = 0; i < u->npresets; i++)
		if (preset_describe(u->presets[i], u->preset_desc[i], sizeof u->preset_desc[i]))
			u->preset_desc[i][0] = '\0';
	for (int i = 0; i < u->npresets; i++)
		if (!strcmp(u->presets[i], u->app->preset))
			u->preset_sel = i;
	u->overlay = UI_PRESETS;
	return UI_DONE;
}

static int act_gnuplot(tui_ui *u, enum tui_action act)
{
	(void)act;
	ui_gp_start(u);
	if (u->gp)
		ui_say(u, UI_MSG_INFO, "gnuplot (re)started");
	else
		ui_say(u, UI_MSG_ERROR, "%s", u->gp_why);
	return UI_DONE | UI_REDRAW;
}

static int act_zoom(tui_ui *u, enum tui_action act)
{
	(void)act;
	u->zoom = u->zoom >= 0 ? -1 : u->focus;
	return UI_DONE | ui_relayout(u);
}

/* Esc: closes or stops the innermost thing open. */
static int act_cancel(tui_ui *u, enum tui_action act)
{
	(void)act;
	tui_app *a = u->app;
	u->count = 0;
	if (ui_cancel_csv(u))
		return UI_DONE;
	if (tui_scenario_running(&u->scen)) {
		tui_scenario_stop(&u->scen);
		ui_say(u, UI_MSG_INFO, "%s",
		       tui_scenario_running(&u->scen) ? "stopping the scenario ..." : "scenario stopped");
		return UI_DONE | UI_REDRAW;
	}
	if (u->show_log) {
		u->show_log = 0;
		return UI_DONE | UI_REDRAW;
	}
	if (a->job_view >= 0) {
		tui_job_cancel(&a->job);
		a->job_view = -1;
		a->view = PLOT_VIEW_TIME;
		ui_say(u, UI_MSG_INFO, "sweep cancelled");
		return UI_DONE | UI_REDRAW;
	}
	if (u->zoom >= 0) {
		u->zoom = -1;
		return UI_DONE | ui_relayout(u);
	}
	if (u->scen_params) {
		ui_say(u, UI_MSG_INFO, "model parameters (O: the scenario's)");
		return UI_DONE | ui_set_scen_params(u, 0);
	}
	if (u->all) {
		u->all = 0;
		return UI_DONE | ui_relayout(u);
	}
	return UI_DONE;
}

static const struct {
	enum tui_action act;
	ui_handler fn;
} actions[] = {
	{TUI_A_QUIT, act_quit},
	{TUI_A_HELP, act_help},
	{TUI_A_NEXT_PANE, act_pane},
	{TUI_A_PREV_PANE, act_pane},
	{TUI_A_REDRAW, act_redraw},
	{TUI_A_NEXT_QUANT, act_quantity},
	{TUI_A_PREV_QUANT, act_quantity},
	{TUI_A_VIEW, act_view},
	{TUI_A_EXPORT_PNG, ui_act_export},
	{TUI_A_EXPORT_SVG, ui_act_export},
	{TUI_A_EXPORT_PDF, ui_act_export},
	{TUI_A_EXPORT_CSV, ui_act_export},
	{TUI_A_PHASE, act_phase},
	{TUI_A_SEEDS, act_seeds},
	{TUI_A_PRESETS, act_presets},
	{TUI_A_GNUPLOT, act_gnuplot},
	{TUI_A_ZOOM, act_zoom},
	{TUI_A_SCENARIO, ui_act_scenario},
	{TUI_A_SCEN_PARAMS, ui_act_scen_params},
	{TUI_A_SCEN_RUN, ui_act_scen_run},
	{TUI_A_CANCEL, act_cancel},
	{TUI_A_VIEW_PREV, ui_act_views},
	{TUI_A_CROSSING, ui_act_views},
	{TUI_A_PLAY, ui_act_views},
	{TUI_A_STEP_FWD, ui_act_views},
	{TUI_A_STEP_BACK, ui_act_views},
	{TUI_A_FASTER, ui_act_views},
	{TUI_A_SLOWER, ui_act_views},
	{TUI_A_PIN, ui_act_views},
	{TUI_A_SWAP, ui_act_views},
	{TUI_A_UNPIN, ui_act_views},
	{TUI_A_EXPLAIN, ui_act_views},
};

/* ---- dispatch ---- */

/* A click: on the key bar it presses that key; on a parameter row it
 * selects the parameter; on a pane it focuses the pane. */
static int handle_mouse(tui_ui *u)
{
	MEVENT ev;
	if (getmouse(&ev) != OK || !(ev.bstate & (BUTTON1_CLICKED | BUTTON1_PRESSED)))
		return UI_DONE;
	if (ev.y == u->lay.keybar.y) {
		tui_bar_item items[32];
		int n = tui_keybar(u->lay.keybar.w, items, 32);
		int key = tui_keybar_hit(items, n, ev.x);
		return key ? ui_handle_key(u, key) : UI_DONE;
	}
	if (u->overlay != UI_NONE || u->input || u->lay.too_small)
		return UI_DONE;
	for (int p = 0; p < TUI_NPANES; p++) {
		const tui_rect *r = &u->lay.pane[p];
		if (ev.y < r->y || ev.y >= r->y + r->h || ev.x < r->x || ev.x >= r->x + r->w)
			continue;
		u->focus = p;
		int row = ev.y - r->y - 1;
		if (p == TUI_PANE_PARAMS && row >= 0 && u->scen_params) {
			int rows = r->h - 1, top = u->form_sel >= rows ? u->form_sel - rows + 1 : 0;
			if (top + row < u->form.n) {
				u->form_sel = top + row;
				ui_describe_form_sel(u);
			}
		} else if (p == TUI_PANE_PARAMS && row >= 0) {
			if (!u->all && row < TUI_NFRONT)
				u->sel = row;
			else if (u->all)
				u->all_sel = u->all_top + row;
			ui_describe_selected(u);
		}
	}
	return UI_DONE;
}

/* The modes that take every key while they are open; UI_PASS if none. */
static int mode_key(tui_ui *u, int ch)
{
	if (ch == KEY_RESIZE)
		return UI_DONE | ui_relayout(u);
	if (ch == KEY_MOUSE)
		return handle_mouse(u);
	if (u->input)
		return ui_input_key(u, ch);
	if (u->csv_confirm)
		return ui_csv_confirm_key(u, ch);
	switch (u->overlay) {
	case UI_HELP:
		if (ch == KEY_NPAGE || ch == KEY_DOWN) {
			u->help_page++; /* wraps to the first page when drawn */
			return UI_DONE;
		}
		u->overlay = UI_NONE;
		u->help_page = 0;
		u->sixel_dirty = 1;
		return UI_DONE;
	case UI_EXPLAIN:
		u->overlay = UI_NONE;
		u->sixel_dirty = 1;
		return UI_DONE;
	case UI_PRESETS:
		return ui_presets_key(u, ch);
	case UI_SCENARIOS:
		return ui_scenarios_key(u, ch);
	}
	if (u->lay.too_small)
		return tui_key_action(ch) == TUI_A_QUIT ? UI_QUIT : UI_DONE;
	if ((ch >= '1' && ch <= '9') || (ch == '0' && u->count > 0)) {
		u->count = u->count * 10 + (ch - '0');
		if (u->count > 999)
			u->count = 999;
		u->counted = 1;
		return UI_DONE;
	}
	return UI_PASS;
}

static int handle_key(tui_ui *u, int ch)
{
	int rc = mode_key(u, ch);
	if (rc != UI_PASS)
		return rc;
	enum tui_action act = tui_key_action(ch);
	ui_handler left = u->scen_params ? ui_form_handler : ui_params_handler;
	ui_handler pane = u->focus == TUI_PANE_PLOT      ? plot_handler
			  : u->focus == TUI_PANE_RESULTS ? results_handler
							 : left;
	if (u->show_log && (rc = log_handler(u, act)) != UI_PASS)
		return rc;
	if ((rc = pane(u, act)) != UI_PASS || (pane != left && (rc = left(u, act)) != UI_PASS))
		return rc;
	for (size_t i = 0; i < sizeof actions / sizeof actions[0]; i++)
		if (actions[i].act == act)
			return actions[i].fn(u, act);
	if (ch != ERR)
		ui_say(u, UI_MSG_INFO, "key not bound: press ? for help");
	return UI_DONE;
}

/* Handles one key (see ui.h). A count lives only until the next key that
 * is not a digit of it: the key it repeats uses it, any other drops it. */
int ui_handle_key(tui_ui *u, int ch)
{
	u->counted = 0;
	int rc = handle_key(u, ch);
	if (!u->counted && ch != ERR && ch != KEY_RESIZE && ch != KEY_MOUSE)
		u->count = 0;
	return rc;
}
