/* The explorer's screen state and the pieces of its front-end shared by the
 * drawing (panes.c), the loop (loop.c), the key handlers (actions.c and
 * act_*.c), the plot pane (plotpane.c) and the command (main.c). */
#ifndef VBIX_TUI_UI_H
#define VBIX_TUI_UI_H

#include "app.h"
#include "compare.h"
#include "crossing.h"
#include "explain.h"
#include "graphics.h"
#include "views.h"
#include "engviews.h"
#include "export.h"
#include "format.h"
#include "gnuplot.h"
#include "keys.h"
#include "layout.h"
#include "tui_scenario.h"
#include "screen.h"
#include "trace.h"

enum ui_overlay { UI_NONE, UI_HELP, UI_PRESETS, UI_SCENARIOS, UI_EXPLAIN };
#define UI_MAX_VEHICLES 16
enum ui_msg { UI_MSG_INFO, UI_MSG_ERROR };

#define UI_MAX_PRESETS 64
#define UI_MAX_SCENARIOS 64
#define UI_MAX_LAT 4096

typedef struct {
	tui_app *app;
	screen_caps caps;
	tui_layout lay;
	int cols, lines;
	int focus; /* enum tui_pane */
	int sel;   /* front parameter selected */
	int all;   /* the full parameter list is shown */
	int all_sel, all_top;
	int zoom;        /* pane shown alone, or -1 */
	int results_top; /* scroll of the results pane */
	int phase;       /* peaks shown: enum tui_phase */
	int seed_show;   /* rough road: 0 the mean over the seeds, 1 their p95, 2 this seed */
	int overlay;
	int count;   /* numeric prefix, 0 = none */
	int counted; /* the key being handled was a digit of the count */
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
	int show_log;       /* the plot pane shows the scenario's output */
	int log_scroll;     /* its rows above the last one shown (0 = follows the end) */
	int log_rows;       /* its rows on screen (a page) */
	unsigned scen_gen;  /* output generation drawn */
	tui_scen_form form; /* the open scenario's declared parameters */
	int scen_params;    /* the parameters pane shows them */
	int form_sel;
	int form_wait;  /* the worker is still reading them */
	int input_scen; /* the value typed is for a scenario parameter */
	/* exports */
	tui_export exp;  /* a PNG/SVG/PDF being written */
	tui_csv csv;     /* the run's CSV being written */
	int csv_confirm; /* waiting for y/C before a large CSV */
	char csv_path[256];
	/* plot */
	gp_session *gp;
	char gp_why[400]; /* why gnuplot is not used, "" if it is */
	int gp_failures;
	char *plot_text; /* lines for the plot pane */
	char plot_title[320];
	int plot_dirty;
	int plot_busy; /* a sweep is computing */
	int plot_serial; /* the case plot_text is for (-1: none, a progress note) */
	int drawn_serial; /* the results (app res_serial) of the last frame drawn */
	/* timing */
	int debug_timing;
	double lat[UI_MAX_LAT];
	int nlat;
	double last_lat;
	double num_lat[UI_MAX_LAT]; /* key to the numbers drawn, when a plot follows */
	int nnum;
	double plot_lat[UI_MAX_LAT]; /* time of each plot render */
	int nplot;
	tui_trace trace; /* VBIX_TUI_TRACE; trace.f NULL when off */
	int help_page;   /* the help's page shown */
	/* the crossing view: the frames of cross_serial, the player */
	tui_crossjob cross;
	tui_crossing crossing;
	int cross_serial; /* the case crossing is for, -1 none */
	int cross_frame, cross_play, cross_speed;
	double cross_t;    /* s, simulated time shown */
	double cross_wall; /* tui_now_ms of the last tick */
	/* the modes view's mode (0-based); the vehicle view's presets */
	/* the drive-by and the TMD design views: their jobs and results */
	tui_engjob db, des;
	int db_serial, des_serial; /* the case shown, -1 none */
	int des_told;              /* the status line has said the design ended */
	int mode_sel;
	char veh_names[UI_MAX_VEHICLES][64];
	char veh_desc[UI_MAX_VEHICLES][96];
	int nveh, veh_sel;
	double road_x[TUI_ROAD_PTS], road_y[TUI_ROAD_PTS];
	/* compare: A pinned, the results pane's selected line, its explanation */
	tui_pin pin;
	int results_sel;
	const tui_explain_entry *explain;
	/* graphics: the mode and, in sixel mode, the image of the plot pane */
	int gfx;
	char *sixel;
	size_t sixel_len;
	int sixel_dirty;
} tui_ui;

/* What a key handler did: UI_PASS (not its key: the next handler gets
 * it), else UI_DONE, with UI_REDRAW when the plot pane must be redrawn and
 * UI_QUIT to leave. */
enum { UI_PASS = 0, UI_DONE = 1, UI_REDRAW = 2, UI_QUIT = 4 };

/* A handler of one pane or mode for an action. */
typedef int (*ui_handler)(tui_ui *u, enum tui_action act);

/* ---- panes.c ---- */

/* Entries of the full parameter list (registry order, unused extra cracks
 * and TMDs left out); returns their count. */
int ui_all_entries(const tui_ui *u, const vbix_param_info **out, int max);

/* 1 when the parameters take the whole left column (the full registry,
 * or more scenario parameters than the front pane holds). */
int ui_left_full(const tui_ui *u);

/* The results a rough road shows (*res: the seed mean or p95 when ready)
 * and the note saying so ("mean of 8 seeds (m: p95)"); "" when smooth. */
enum tui_hl ui_seed_note(const tui_ui *u, const vbix_run_result **res, char *note, size_t size);

/* The results pane's lines for width (compare mode: A | B | diff), the
 * first its title; returns their count. */
int ui_results_lines(tui_ui *u, int width, tui_line *lines, int max);

/* Draws the whole screen (no refresh). */
void ui_draw(tui_ui *u);

/* ---- actions.c: dispatch and the actions of no pane ---- */

/* The status line message. */
void ui_say(tui_ui *u, int kind, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* Recomputes the layout for the terminal's size; returns UI_REDRAW. */
int ui_relayout(tui_ui *u);

/* Handles one key (UI_* flags). */
int ui_handle_key(tui_ui *u, int ch);

/* ---- act_params.c: the model's parameter list and typed values ---- */

/* The parameter list's handler (front or full list). */
int ui_params_handler(tui_ui *u, enum tui_action act);

/* The key under the cursor: a front parameter or one of the full list. */
const vbix_param_info *ui_selected(tui_ui *u);

/* Puts the selected parameter's description on the status line. */
void ui_describe_selected(tui_ui *u);

/* Says what changed and how long the recompute took; UI_REDRAW. */
int ui_changed(tui_ui *u, const char *what);

/* A key while a value is typed. */
int ui_input_key(tui_ui *u, int ch);

/* ---- act_scenario.c: the scenario menu and form ---- */

/* The scenario form's handler (when the parameters pane shows it). */
int ui_form_handler(tui_ui *u, enum tui_action act);

/* The scenarios menu (overlay) and the presets menu. */
int ui_scenarios_key(tui_ui *u, int ch);
int ui_presets_key(tui_ui *u, int ch);

/* Loads preset name as the case (undo restores the one before); UI_* flags. */
int ui_load_preset(tui_ui *u, const char *name);

/* o, O, x: the menu, the form on/off, a rerun. */
int ui_act_scenario(tui_ui *u, enum tui_action act);
int ui_act_scen_params(tui_ui *u, enum tui_action act);
int ui_act_scen_run(tui_ui *u, enum tui_action act);

/* Shows the scenario's parameters (on = 1) or the model's. */
int ui_set_scen_params(tui_ui *u, int on);

/* Puts the selected scenario parameter's description on the status line. */
void ui_describe_form_sel(tui_ui *u);

/* The loop's part: takes the declarations once read; reports a finished
 * scenario. Returns UI_REDRAW when something changed. */
int ui_poll_scenario(tui_ui *u);

/* ---- act_export.c: P S D C and the CSV's confirmation ---- */

int ui_act_export(tui_ui *u, enum tui_action act);

/* The key answering "write the large CSV?". */
int ui_csv_confirm_key(tui_ui *u, int ch);

/* Esc: cancels a running CSV export (no file is left); 0 if none runs. */
int ui_cancel_csv(tui_ui *u);

/* The loop's part: progress and results of the exports. */
void ui_poll_exports(tui_ui *u);

/* 1 while an export is being written. */
int ui_exporting(const tui_ui *u);

/* ---- plotpane.c ---- */

/* (Re)starts the gnuplot session of the plot pane. */
void ui_gp_start(tui_ui *u);

/* Renders the plot pane's text. */
void ui_update_plot(tui_ui *u);

/* The name of a plot view ("control vs speed"). */
const char *ui_view_name(int view);

/* ---- viewpane.c: the crossing, modes, road and vehicle views, compare, explain ---- */

/* The text of the plot pane for the views drawn without gnuplot (crossing,
 * modes, vehicle) into u->plot_text; 0 if the view is not one of them. */
int ui_text_view(tui_ui *u, int w, int h);

/* The plot of the road view into spec (1), or a reason (0, -1). */
int ui_road_plot(tui_ui *u, plot_spec *spec, char *why, size_t size);

/* The plot pane's keys in those views (UI_PASS when not theirs). */
int ui_view_handler(tui_ui *u, enum tui_action act);

/* Advances a playing crossing; 1 when the plot must be redrawn. Polls the
 * crossing's worker too. */
int ui_cross_tick(tui_ui *u);

/* 1 while the crossing plays (the loop then wakes every frame). */
int ui_cross_playing(const tui_ui *u);

/* The view actions: v V b, Space , . { }, A X c, i. */
int ui_act_views(tui_ui *u, enum tui_action act);

/* Enter or i on the results pane: explains its selected line. */
int ui_explain_selected(tui_ui *u);

/* Writes the sixel image of the plot pane after a frame, when it changed. */
void ui_sixel_flush(tui_ui *u);

/* Frees the views' state. */
void ui_views_free(tui_ui *u);

/* ---- loop.c ---- */

/* The explorer's loop until quit (or max_frames > 0 frames). */
int ui_run_loop(tui_ui *u, long max_frames);

#endif
