/* The explorer's screen state, shared by the drawing (panes.c) and the
 * loop (tui_main.c). */
#ifndef VBIX_TUI_UI_H
#define VBIX_TUI_UI_H

#include "gnuplot.h"
#include "screen.h"
#include "tui.h"

enum ui_overlay { UI_NONE, UI_HELP, UI_PRESETS, UI_SCENARIOS };
enum ui_msg { UI_MSG_INFO, UI_MSG_ERROR };

#define UI_MAX_PRESETS 64
#define UI_MAX_SCENARIOS 64
#define UI_MAX_LAT 4096

typedef struct {
	tui_app *app;
	screen_caps caps;
	tui_layout lay;
	int cols, lines;
	int focus;        /* enum tui_pane */
	int sel;          /* front parameter selected */
	int all;          /* the full parameter list is shown */
	int all_sel, all_top;
	int zoom;         /* pane shown alone, or -1 */
	int results_top;  /* scroll of the results pane */
	int phase;        /* peaks shown: enum tui_phase */
	int overlay;
	int count;        /* numeric prefix, 0 = none */
	/* typing a value */
	int input;
	char input_key[48];
	char input_buf[96];
	/* status line */
	char msg[400];
	int msg_kind;
	/* presets menu */
	char presets[UI_MAX_PRESETS][64];
	char preset_desc[UI_MAX_PRESETS][96];
	int npresets, preset_sel;
	/* scenarios menu and the running scenario */
	char scenarios[UI_MAX_SCENARIOS][128];
	int nscenarios, scenario_sel;
	tui_scenario scen;
	int show_log;      /* the plot pane shows the scenario's output */
	unsigned scen_gen; /* output generation drawn */
	tui_scen_form form; /* the open scenario's declared parameters */
	int scen_params;   /* the parameters pane shows them */
	int form_sel;
	int form_wait;     /* the worker is still reading them */
	int input_scen;    /* the value typed is for a scenario parameter */
	tui_export exp;    /* a PNG/SVG/PDF being written */
	/* plot */
	gp_session *gp;
	char gp_why[400];  /* why gnuplot is not used, "" if it is */
	int gp_failures;
	char *plot_text;   /* lines for the plot pane */
	char plot_title[320];
	int plot_dirty;
	int plot_busy;     /* a sweep is computing */
	/* timing */
	int debug_timing;
	double lat[UI_MAX_LAT];
	int nlat;
	double last_lat;
	double num_lat[UI_MAX_LAT];  /* key to the numbers drawn, when a plot follows */
	int nnum;
	double plot_lat[UI_MAX_LAT]; /* time of each plot render */
	int nplot;
} tui_ui;

/* Entries of the full parameter list (registry order, unused extra cracks
 * and TMDs left out); returns their count. */
int ui_all_entries(const tui_ui *u, const vbix_param_info **out, int max);

/* 1 when the parameters take the whole left column (the full registry,
 * or more scenario parameters than the front pane holds). */
int ui_left_full(const tui_ui *u);

/* Draws the whole screen (no refresh). */
void ui_draw(tui_ui *u);

#endif
