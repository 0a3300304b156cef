/* Lua scenarios in the explorer: the menu (o), the form of the open
 * scenario's declared parameters in the parameters pane (O), reruns (x),
 * and the presets menu, the other menu overlay. */
#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "preset.h"
#include "ui.h"

/* The selected scenario parameter's description on the status line. */
void ui_describe_form_sel(tui_ui *u)
{
	if (u->form_sel >= u->form.n)
		return;
	char info[400];
	tui_scen_form_info(&u->form, u->form_sel, info, sizeof info);
	ui_say(u, UI_MSG_INFO, "%s", info);
}

/* 1 if the scenario's parameters can be edited now, else says why. */
static int form_ready(tui_ui *u)
{
	if (u->form_wait) {
		ui_say(u, UI_MSG_INFO, "still reading the parameters of %s ...", u->form.name);
		return 0;
	}
	if (u->form.n == 0) {
		ui_say(u, UI_MSG_INFO, "%s declares no parameters (x reruns it, O goes back)", u->form.name);
		return 0;
	}
	return 1;
}

static int step_form(tui_ui *u, int dir, int big)
{
	int steps = dir * (u->count ? u->count : 1);
	u->count = 0;
	if (!form_ready(u))
		return UI_DONE;
	vbix_error err;
	if (tui_scen_form_step(&u->form, u->form_sel, steps, big, &err)) {
		ui_say(u, UI_MSG_ERROR, "%s", err.msg);
		return UI_DONE;
	}
	char val[96];
	tui_scen_form_value(&u->form, u->form_sel, val, sizeof val);
	ui_say(u, UI_MSG_INFO, "%s = %s  (x runs the scenario with it)", u->form.p[u->form_sel].name, val);
	return UI_DONE;
}

/* Shows the scenario's parameters or the model's. */
int ui_set_scen_params(tui_ui *u, int on)
{
	u->scen_params = on;
	u->focus = TUI_PANE_PARAMS;
	return ui_relayout(u);
}

static int form_reset(tui_ui *u)
{
	if (!form_ready(u))
		return UI_DONE;
	int n = tui_scen_form_reset(&u->form);
	ui_say(u, UI_MSG_INFO, "%s: %d value%s back to the defaults%s", u->form.name, n, n == 1 ? "" : "s",
	       n ? " (u undoes)" : "");
	return UI_DONE;
}

/* The scenario form's handler. */
int ui_form_handler(tui_ui *u, enum tui_action act)
{
	vbix_error err;
	switch (act) {
	case TUI_A_UP:
	case TUI_A_DOWN:
		if (u->form.n > 0) {
			u->form_sel = (u->form_sel + (act == TUI_A_UP ? -1 : 1) + u->form.n) % u->form.n;
			ui_describe_form_sel(u);
		}
		return UI_DONE;
	case TUI_A_PGUP:
	case TUI_A_PGDN:
		return UI_DONE; /* the hidden model list is left alone */
	case TUI_A_INC:
	case TUI_A_INC_BIG:
		return step_form(u, 1, act == TUI_A_INC_BIG);
	case TUI_A_DEC:
	case TUI_A_DEC_BIG:
		return step_form(u, -1, act == TUI_A_DEC_BIG);
	case TUI_A_ENTER:
		if (form_ready(u)) {
			u->input = 1;
			u->input_scen = 1;
			snprintf(u->input_key, sizeof u->input_key, "%s", u->form.p[u->form_sel].name);
			u->input_buf[0] = '\0';
		}
		return UI_DONE;
	case TUI_A_ALL_PARAMS: {
		int rc = ui_set_scen_params(u, 0);
		ui_say(u, UI_MSG_INFO, "model parameters (O: the scenario's)");
		return UI_DONE | rc;
	}
	case TUI_A_RESET:
		return form_reset(u);
	case TUI_A_UNDO:
		if (tui_scen_form_undo(&u->form, &err))
			ui_say(u, UI_MSG_ERROR, "%s: %s", u->form.name, err.msg);
		else
			ui_say(u, UI_MSG_INFO, "undone (scenario parameters)");
		return UI_DONE;
	default:
		return UI_PASS;
	}
}

/* x: runs the open scenario with the edited values over the current case. */
int ui_act_scen_run(tui_ui *u, enum tui_action act)
{
	(void)act;
	if (!u->form.name[0]) {
		ui_say(u, UI_MSG_ERROR, "no scenario open: o opens one");
		return UI_DONE;
	}
	if (u->form_wait) {
		ui_say(u, UI_MSG_INFO, "still reading the parameters of %s ...", u->form.name);
		return UI_DONE;
	}
	tui_scenario_stop(&u->scen);
	char sets[TUI_SCEN_MAX_PARAMS][128];
	const char *setp[TUI_SCEN_MAX_PARAMS];
	int n = tui_scen_form_sets(&u->form, sets, TUI_SCEN_MAX_PARAMS);
	char with[300] = "";
	size_t used = 0;
	for (int i = 0; i < n; i++) {
		setp[i] = sets[i];
		if (used < sizeof with) {
			int w = snprintf(with + used, sizeof with - used, " %s", sets[i]);
			used += w > 0 ? (size_t)w : 0;
		}
	}
	vbix_error err;
	if (tui_scenario_start_sets(&u->scen, u->form.name, &u->app->params, setp, n, &err)) {
		ui_say(u, UI_MSG_ERROR, "scenario %s: %s", u->form.name, err.msg);
		return UI_DONE;
	}
	u->show_log = 1;
	u->log_scroll = 0;
	ui_say(u, UI_MSG_INFO, "running %s with%s", u->form.name, n ? with : " its defaults");
	return UI_DONE | UI_REDRAW;
}

/* o: the scenarios menu. */
int ui_act_scenario(tui_ui *u, enum tui_action act)
{
	(void)act;
	u->nscenarios = tui_scenario_list(u->scenarios, UI_MAX_SCENARIOS);
	u->overlay = UI_SCENARIOS;
	return UI_DONE;
}

/* O: the open scenario's parameters / the model's. */
int ui_act_scen_params(tui_ui *u, enum tui_action act)
{
	(void)act;
	if (!u->form.name[0]) {
		ui_say(u, UI_MSG_ERROR, "no scenario open: o opens one");
		return UI_DONE;
	}
	int rc = ui_set_scen_params(u, !u->scen_params);
	if (u->scen_params && !u->form_wait && u->form.n)
		ui_describe_form_sel(u);
	else
		ui_say(u, UI_MSG_INFO, "%s",
		       u->scen_params ? "scenario parameters (O: back to the model's)"
				      : "model parameters (O: the scenario's)");
	return UI_DONE | rc;
}

/* Up/Down/Enter/Esc in a menu of n items; returns 1 on Enter. */
static int menu_key(tui_ui *u, int ch, int *sel, int n)
{
	enum tui_action act = tui_key_action(ch);
	if (act == TUI_A_UP && *sel > 0)
		(*sel)--;
	else if (act == TUI_A_DOWN && *sel + 1 < n)
		(*sel)++;
	else if (act == TUI_A_CANCEL || act == TUI_A_QUIT || act == TUI_A_PRESETS || act == TUI_A_SCENARIO)
		u->overlay = UI_NONE;
	else if (act == TUI_A_ENTER && n > 0) {
		u->overlay = UI_NONE;
		return 1;
	}
	return 0;
}

/* A key in the scenarios menu: Enter opens the scenario. */
int ui_scenarios_key(tui_ui *u, int ch)
{
	if (!menu_key(u, ch, &u->scenario_sel, u->nscenarios))
		return UI_DONE;
	vbix_error err;
	const char *name = u->scenarios[u->scenario_sel];
	tui_scenario_stop(&u->scen);
	if (tui_scenario_open(&u->scen, name, &u->app->params, &err)) {
		ui_say(u, UI_MSG_ERROR, "scenario %s: %s", name, err.msg);
		return UI_DONE;
	}
	tui_scen_form_load(&u->form, name, "", NULL, 0);
	u->form_wait = 1;
	u->form_sel = 0;
	u->show_log = 1;
	u->log_scroll = 0;
	ui_set_scen_params(u, 1);
	ui_say(u, UI_MSG_INFO,
	       "running %s on the current case with its defaults (files go to the current directory)", name);
	return UI_DONE | UI_REDRAW;
}

/* A key in the presets menu: Enter loads the preset. */
int ui_presets_key(tui_ui *u, int ch)
{
	if (!menu_key(u, ch, &u->preset_sel, u->npresets))
		return UI_DONE;
	return ui_load_preset(u, u->presets[u->preset_sel]);
}

/* Loads preset name as the case (see ui.h). */
int ui_load_preset(tui_ui *u, const char *name)
{
	vbix_params p;
	vbix_error err;
	if (preset_load(name, &p, &err) || tui_app_load_preset(u->app, name, &p, &err)) {
		ui_say(u, UI_MSG_ERROR, "preset %s: %s", name, err.msg);
		return UI_DONE;
	}
	char what[128];
	snprintf(what, sizeof what, "loaded preset %s (u undoes)", name);
	return UI_DONE | ui_changed(u, what);
}

/* The loop's part of the scenario (see ui.h). */
int ui_poll_scenario(tui_ui *u)
{
	int rc = 0;
	if (u->form_wait) {
		int got = tui_scen_form_take(&u->scen, &u->form);
		if (got) {
			u->form_wait = 0;
			u->form_sel = 0;
			if (got < 0) {
				ui_say(u, UI_MSG_ERROR, "cannot read the parameters of %s: %s", u->form.name,
				       u->scen.describe_err.msg);
				u->form.name[0] = '\0';
				u->scen_params = 0;
			} else
				ui_say(u, UI_MSG_INFO, "%s: %s", u->form.name,
				       u->form.desc[0] ? u->form.desc : "(no description)");
			rc |= ui_relayout(u);
		}
	}
	if (tui_scenario_poll(&u->scen)) {
		rc |= UI_REDRAW;
		if (u->scen.w.rc && u->scen.w.err.code == VBIX_ECANCEL)
			ui_say(u, UI_MSG_INFO, "scenario %s stopped", u->scen.name);
		else if (u->scen.w.rc)
			ui_say(u, UI_MSG_ERROR, "scenario %s: %s", u->scen.name, u->scen.w.err.msg);
		else
			ui_say(u, UI_MSG_INFO, "scenario %s finished in %.1f s%s", u->scen.name,
			       u->scen.w.ms / 1000,
			       u->scen_params && u->form.n ? " (edit its parameters, x reruns)" : "");
	}
	if (u->show_log && atomic_load(&u->scen.gen) != u->scen_gen)
		rc |= UI_REDRAW;
	return rc;
}
