/* Drawing: the parameter, results and plot panes, the status line, the key
 * bar, the help and presets overlays and the too-small screen. Everything
 * is drawn into stdscr; the loop refreshes. */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ui.h"

/* Writes s at (y, x), at most w columns, padded with blanks to w. Bytes
 * outside printable ASCII (control codes, UTF-8 from preset files or
 * scenario output) are drawn as '?', so nothing reaches the terminal that
 * could move the cursor or change the screen behind curses' back. */
static void put_fit(int y, int x, int w, const char *s, int attr)
{
	if (w <= 0)
		return;
	char buf[512];
	int n = 0;
	for (; s[n] && n < w && n < (int)sizeof buf - 1; n++)
		buf[n] = (s[n] >= 32 && s[n] < 127) ? s[n] : '?';
	buf[n] = '\0';
	attron(attr);
	mvaddstr(y, x, buf);
	for (int i = n; i < w; i++)
		mvaddch(y, x + i, ' ');
	attroff(attr);
}

static void pane_title(const tui_ui *u, int pane, const tui_rect *r, const char *text)
{
	char buf[256];
	snprintf(buf, sizeof buf, "%c%s", u->focus == pane ? '>' : ' ', text);
	int attr = screen_attr(&u->caps, SCREEN_TITLE) | (u->focus == pane ? A_BOLD : 0);
	put_fit(r->y, r->x, r->w, buf, attr);
}

/* The full parameter list (see ui.h). */
int ui_all_entries(const tui_ui *u, const vbix_param_info **out, int max)
{
	size_t n;
	const vbix_param_info *reg = vbix_registry(&n);
	const vbix_params *p = &u->app->params;
	int k = 0;
	for (size_t i = 0; i < n && k < max; i++) {
		int idx = 0;
		if (sscanf(reg[i].key, "crack%d.", &idx) == 1 && idx >= 2) {
			if (!(p->crack[idx - 2].depth > 0) && !(p->crack[idx - 1].depth > 0))
				continue;
		} else if (sscanf(reg[i].key, "tmd%d.", &idx) == 1 && idx >= 2) {
			if (p->tmd_count < idx)
				continue;
		}
		out[k++] = &reg[i];
	}
	return k;
}

/* The parameters pane showing the open scenario's declared parameters. */
static void draw_scen_params(tui_ui *u, const tui_rect *r, int sel_attr)
{
	char val[96], line[256];
	const tui_scen_form *f = &u->form;
	snprintf(line, sizeof line, "Scenario %s%s", f->name, tui_scenario_running(&u->scen) ? "  [running]" : "");
	pane_title(u, TUI_PANE_PARAMS, r, line);
	int rows = r->h - 1, top = u->form_sel >= rows ? u->form_sel - rows + 1 : 0, nw = 4;
	for (int i = 0; i < f->n; i++)
		nw = (int)strlen(f->p[i].name) > nw ? (int)strlen(f->p[i].name) : nw;
	if (nw > 18)
		nw = 18;
	for (int i = 0; i < rows && top + i < f->n; i++) {
		int k = top + i;
		tui_scen_form_value(f, k, val, sizeof val);
		snprintf(line, sizeof line, "%c %-*.*s  %s%s", k == u->form_sel ? '>' : ' ', nw, nw, f->p[k].name,
			 val, tui_scen_form_changed(f, k) ? " *" : "");
		put_fit(r->y + 1 + i, r->x, r->w, line, k == u->form_sel ? sel_attr : 0);
	}
	const char *hint = u->form_wait ? "  reading its parameters ..."
			   : f->n == 0  ? "  (no parameters declared)  O: model"
					: "  x: run  Enter: type  O: model params";
	if (f->n < rows)
		put_fit(r->y + 1 + f->n, r->x, r->w, hint, screen_attr(&u->caps, SCREEN_DIM));
}

/* 1 when the parameters take the whole left column (see ui.h). */
int ui_left_full(const tui_ui *u)
{
	return u->scen_params ? u->form.n > TUI_NFRONT : u->all;
}

static void draw_params(tui_ui *u)
{
	const tui_rect *r = &u->lay.pane[TUI_PANE_PARAMS];
	if (r->h == 0)
		return;
	if (u->scen_params) {
		draw_scen_params(u, r,
				 u->focus == TUI_PANE_PARAMS ? screen_attr(&u->caps, SCREEN_SELECT) : (int)A_BOLD);
		return;
	}
	const vbix_params *res = u->app->model ? vbix_model_params(u->app->model) : NULL;
	char val[96], line[256];
	int sel_attr = u->focus == TUI_PANE_PARAMS ? screen_attr(&u->caps, SCREEN_SELECT) : (int)A_BOLD;
	if (!u->all) {
		snprintf(line, sizeof line, "Parameters  %s%s", u->app->preset,
			 tui_app_busy(u->app) ? "  [computing]" : "");
		pane_title(u, TUI_PANE_PARAMS, r, line);
		for (int i = 0; i < TUI_NFRONT && i + 1 < r->h; i++) {
			const vbix_param_info *e = tui_front_param(i);
			tui_fmt_param(&u->app->params, res, e, val, sizeof val);
			snprintf(line, sizeof line, "%c %-18s %s", i == u->sel ? '>' : ' ', tui_param_label(e),
				 val);
			put_fit(r->y + 1 + i, r->x, r->w, line, i == u->sel ? sel_attr : 0);
		}
		if (r->h > TUI_NFRONT + 1)
			put_fit(r->y + TUI_NFRONT + 1, r->x, r->w, "  a: all parameters  Enter: type value",
				screen_attr(&u->caps, SCREEN_DIM));
		return;
	}
	const vbix_param_info *ents[256];
	int n = ui_all_entries(u, ents, 256);
	if (u->all_sel >= n)
		u->all_sel = n - 1;
	int rows = r->h - 1;
	if (u->all_sel < u->all_top)
		u->all_top = u->all_sel;
	if (u->all_sel >= u->all_top + rows)
		u->all_top = u->all_sel - rows + 1;
	snprintf(line, sizeof line, "All parameters %d/%d  (a: back)", u->all_sel + 1, n);
	pane_title(u, TUI_PANE_PARAMS, r, line);
	for (int i = 0; i < rows && u->all_top + i < n; i++) {
		int k = u->all_top + i;
		tui_fmt_param(&u->app->params, res, ents[k], val, sizeof val);
		snprintf(line, sizeof line, "%c %-17s %s", k == u->all_sel ? '>' : ' ', ents[k]->key, val);
		put_fit(r->y + 1 + i, r->x, r->w, line, k == u->all_sel ? sel_attr : 0);
	}
}

static int hl_attr(const tui_ui *u, enum tui_hl h)
{
	switch (h) {
	case TUI_HL_GOOD:
		return screen_attr(&u->caps, SCREEN_GOOD);
	case TUI_HL_BAD:
		return screen_attr(&u->caps, SCREEN_BAD);
	case TUI_HL_WARN:
		return screen_attr(&u->caps, SCREEN_WARN);
	case TUI_HL_HEAD:
		return screen_attr(&u->caps, SCREEN_TITLE);
	case TUI_HL_DIM:
		return screen_attr(&u->caps, SCREEN_DIM);
	default:
		return 0;
	}
}

/* The results of a rough road: the mean or p95 over the seeds when they
 * are there (*res then points to them), with a note saying which and over
 * how many seeds; "" and the run itself on a smooth road. */
enum tui_hl ui_seed_note(const tui_ui *u, const vbix_run_result **res, char *note, size_t size)
{
	const tui_app *a = u->app;
	note[0] = '\0';
	if (a->seeds <= 0 || !a->model || !tui_seeds_rough(vbix_model_params(a->model)))
		return TUI_HL_NONE;
	int seed = vbix_model_params(a->model)->road_seed;
	if (u->seed_show == 2) {
		snprintf(note, size, "road.seed %d alone (m: mean of %d seeds)", seed, a->seeds);
		return TUI_HL_DIM;
	}
	if (!tui_app_seeds_ready(a)) {
		snprintf(note, size, "mean of %d seeds: computing (seed %d shown)", a->seeds, seed);
		return TUI_HL_DIM;
	}
	if (a->seed_failed) {
		snprintf(note, size, "seed average failed: %s", a->seed_err);
		return TUI_HL_BAD;
	}
	*res = u->seed_show == 1 ? &a->seed_p95 : &a->seed_mean;
	snprintf(note, size, "%s of %d seeds%s (m: %s)", u->seed_show == 1 ? "p95" : "mean", a->seed_nseeds,
		 a->seed_nfailed ? ", some failed" : "", u->seed_show == 1 ? "one seed" : "p95");
	return TUI_HL_WARN;
}

/* The results pane's lines (see ui.h). */
int ui_results_lines(tui_ui *u, int width, tui_line *lines, int max)
{
	const vbix_run_result *res = &u->app->res;
	if (u->pin.on)
		return tui_pin_lines(&u->pin, u->app->model, res, &u->app->params, width, lines, max);
	char note[160];
	enum tui_hl hl = ui_seed_note(u, &res, note, sizeof note);
	return tui_results_lines_note(u->app->model, res, u->phase, width, note, hl, lines, max);
}

static void draw_results(tui_ui *u)
{
	const tui_rect *r = &u->lay.pane[TUI_PANE_RESULTS];
	if (r->h == 0 || !u->app->model)
		return;
	tui_line lines[48];
	int n = ui_results_lines(u, r->w - 1, lines, 48);
	if (n == 0)
		return;
	/* line 0 is the table header, drawn as the pane title */
	pane_title(u, TUI_PANE_RESULTS, r, lines[0].text);
	int rows = r->h - 1, focused = u->focus == TUI_PANE_RESULTS;
	if (u->results_sel > n - 2)
		u->results_sel = n - 2 > 0 ? n - 2 : 0;
	if (focused && u->results_sel < u->results_top)
		u->results_top = u->results_sel;
	if (focused && u->results_sel >= u->results_top + rows)
		u->results_top = u->results_sel - rows + 1;
	if (u->results_top > n - 1 - rows)
		u->results_top = n - 1 - rows > 0 ? n - 1 - rows : 0;
	for (int i = 0; i < rows && 1 + u->results_top + i < n; i++) {
		const tui_line *l = &lines[1 + u->results_top + i];
		int y = r->y + 1 + i;
		int sel = focused && u->results_top + i == u->results_sel;
		put_fit(y, r->x + 1, r->w - 1, l->text, sel ? screen_attr(&u->caps, SCREEN_SELECT) : 0);
		if (sel) {
			mvaddch(y, r->x, '>');
			continue;
		}
		mvaddch(y, r->x, ' ');
		if (l->hl != TUI_HL_NONE && l->hl_len > 0 && l->hl_start < r->w - 1) {
			int len = l->hl_len;
			if (l->hl_start + len > r->w - 1)
				len = r->w - 1 - l->hl_start;
			attron(hl_attr(u, l->hl));
			mvaddnstr(y, r->x + 1 + l->hl_start, l->text + l->hl_start, len);
			attroff(hl_attr(u, l->hl));
		}
	}
}

static void draw_plot(tui_ui *u)
{
	const tui_rect *r = &u->lay.pane[TUI_PANE_PLOT];
	if (r->h == 0)
		return;
	int x = r->x, w = r->w;
	if (x > 0) { /* separator */
		for (int y = r->y; y < r->y + r->h; y++) {
			if (u->caps.ascii)
				mvaddch(y, x, '|');
			else
				mvaddch(y, x, ACS_VLINE);
		}
		x++, w--;
	}
	tui_rect t = {r->y, x, 1, w};
	pane_title(u, TUI_PANE_PLOT, &t, u->plot_title);
	if (!u->plot_text)
		return;
	const char *p = u->plot_text;
	for (int row = 1; row < r->h && *p; row++) {
		const char *nl = strchr(p, '\n');
		int len = nl ? (int)(nl - p) : (int)strlen(p);
		char line[512];
		snprintf(line, sizeof line, "%.*s", len < 511 ? len : 511, p);
		put_fit(r->y + row, x, w, line, 0);
		p = nl ? nl + 1 : p + len;
	}
}

static void draw_status(tui_ui *u)
{
	const tui_rect *r = &u->lay.status;
	if (r->w == 0)
		return;
	char right[200] = "";
	if (u->debug_timing && u->last_lat > 0)
		snprintf(right, sizeof right, "key %.1f ms ", u->last_lat);
	if (u->count)
		snprintf(right + strlen(right), sizeof right - strlen(right), " count %d ", u->count);
	int rw = (int)strlen(right);
	if (u->input) {
		char line[256];
		snprintf(line, sizeof line, "%s = %s", u->input_key, u->input_buf);
		put_fit(r->y, r->x, r->w, line, A_BOLD);
		curs_set(1);
		move(r->y, r->x + (int)strlen(line) < r->w ? r->x + (int)strlen(line) : r->w - 1);
		return;
	}
	int attr = u->msg_kind == UI_MSG_ERROR && u->msg[0] ? screen_attr(&u->caps, SCREEN_ERROR) : 0;
	put_fit(r->y, r->x, r->w - rw, u->msg, attr);
	if (rw && rw < r->w)
		put_fit(r->y, r->x + r->w - rw, rw, right, A_BOLD);
}

static void draw_keybar(tui_ui *u)
{
	const tui_rect *r = &u->lay.keybar;
	tui_bar_item items[32];
	int n = tui_keybar(r->w, items, 32);
	move(r->y, 0);
	clrtoeol();
	for (int i = 0; i < n; i++) {
		attron(screen_attr(&u->caps, SCREEN_KEY));
		mvaddstr(r->y, items[i].x, items[i].key);
		attroff(screen_attr(&u->caps, SCREEN_KEY));
		addch(' ');
		addstr(items[i].label);
	}
}

static void box_at(const tui_ui *u, int y, int x, int h, int w)
{
	for (int i = 0; i < h; i++)
		put_fit(y + i, x, w, "", 0);
	if (u->caps.ascii) {
		for (int i = 1; i < w - 1; i++)
			mvaddch(y, x + i, '-'), mvaddch(y + h - 1, x + i, '-');
		for (int i = 1; i < h - 1; i++)
			mvaddch(y + i, x, '|'), mvaddch(y + i, x + w - 1, '|');
		mvaddch(y, x, '+'), mvaddch(y, x + w - 1, '+');
		mvaddch(y + h - 1, x, '+'), mvaddch(y + h - 1, x + w - 1, '+');
	} else {
		mvhline(y, x + 1, ACS_HLINE, w - 2);
		mvhline(y + h - 1, x + 1, ACS_HLINE, w - 2);
		mvvline(y + 1, x, ACS_VLINE, h - 2);
		mvvline(y + 1, x + w - 1, ACS_VLINE, h - 2);
		mvaddch(y, x, ACS_ULCORNER), mvaddch(y, x + w - 1, ACS_URCORNER);
		mvaddch(y + h - 1, x, ACS_LLCORNER), mvaddch(y + h - 1, x + w - 1, ACS_LRCORNER);
	}
}

static void draw_help(tui_ui *u)
{
	size_t nk;
	const tui_key *k = tui_keys(&nk);
	int nh = 0;
	for (size_t i = 0; i < nk; i++)
		nh += k[i].help != NULL;
	int w = u->cols - 2 < 84 ? u->cols - 2 : 84;
	int h = nh + 2 < u->lines ? nh + 2 : u->lines;
	int y = (u->lines - h) / 2, x = (u->cols - w) / 2;
	int per = h - 2 > 0 ? h - 2 : 1, pages = (nh + per - 1) / per;
	if (u->help_page >= pages)
		u->help_page = 0;
	box_at(u, y, x, h, w);
	attron(A_BOLD);
	char line[256];
	if (pages > 1)
		snprintf(line, sizeof line, " vbix explorer: keys %d/%d (Down: more, any other closes) ",
			 u->help_page + 1, pages);
	else
		snprintf(line, sizeof line, " vbix explorer: keys (any key closes) ");
	mvaddnstr(y, x + 2, line, w - 4);
	attroff(A_BOLD);
	int row = 0, skip = u->help_page * per;
	for (size_t i = 0; i < nk && row < h - 2; i++) {
		if (!k[i].help || skip-- > 0)
			continue;
		snprintf(line, sizeof line, "%-18s %s", k[i].keyname, k[i].help);
		put_fit(y + 1 + row++, x + 2, w - 4, line, 0);
	}
}

/* The explanation of a results line: its title and the text wrapped. */
static void draw_explain(tui_ui *u)
{
	const tui_explain_entry *e = u->explain;
	int w = u->cols - 4 < 72 ? u->cols - 4 : 72, tw = w - 4;
	char lines[24][96];
	int n = 0;
	for (const char *s = e->text; *s && n < 24;) {
		int len = (int)strlen(s);
		if (len > tw) {
			len = tw;
			while (len > 0 && s[len] != ' ')
				len--;
			if (len == 0)
				len = tw;
		}
		snprintf(lines[n++], sizeof lines[0], "%.*s", len, s);
		s += len;
		while (*s == ' ')
			s++;
	}
	int h = n + 3 < u->lines - 2 ? n + 3 : u->lines - 2;
	int y = (u->lines - 2 - h) / 2, x = (u->cols - w) / 2;
	box_at(u, y, x, h, w);
	char title[128];
	snprintf(title, sizeof title, " %s (any key closes) ", e->title);
	attron(A_BOLD);
	mvaddnstr(y, x + 2, title, w - 4);
	attroff(A_BOLD);
	for (int i = 0; i < n && i < h - 3; i++)
		put_fit(y + 1 + i, x + 2, tw, lines[i], 0);
}

/* A centred menu of n names (stride bytes apart) with sel highlighted. */
static void draw_menu(tui_ui *u, const char *title, const char *names, size_t stride, const char (*desc)[96], int n,
		      int sel)
{
	int w = u->cols - 4 < 76 ? u->cols - 4 : 76, h = n + 2;
	if (h < 3)
		h = 3;
	if (h > u->lines - 2)
		h = u->lines - 2;
	int rows = h - 2, top = sel >= rows ? sel - rows + 1 : 0;
	int nw = 4;
	for (int i = 0; i < n; i++) {
		int l = (int)strlen(names + (size_t)i * stride);
		nw = l > nw ? l : nw;
	}
	int y = (u->lines - 2 - h) / 2, x = (u->cols - w) / 2;
	box_at(u, y, x, h, w);
	attron(A_BOLD);
	mvaddnstr(y, x + 2, title, w - 4);
	attroff(A_BOLD);
	for (int i = 0; i < rows && top + i < n; i++) {
		char line[160];
		snprintf(line, sizeof line, "%c %-*s  %s", top + i == sel ? '>' : ' ', nw,
			 names + (size_t)(top + i) * stride, desc ? desc[top + i] : "");
		put_fit(y + 1 + i, x + 2, w - 4, line, top + i == sel ? screen_attr(&u->caps, SCREEN_SELECT) : 0);
	}
	if (n == 0)
		put_fit(y + 1, x + 2, w - 4, "(none found)", 0);
}

/* Draws the whole screen (see ui.h). */
void ui_draw(tui_ui *u)
{
	erase();
	curs_set(0);
	if (u->lay.too_small) {
		/* short lines, so that the minimum size is readable even at 20 columns */
		char msg[3][80];
		snprintf(msg[0], sizeof msg[0], "terminal too small: %dx%d", u->cols, u->lines);
		snprintf(msg[1], sizeof msg[1], "vbix needs at least %dx%d", TUI_MIN_COLS, TUI_MIN_LINES);
		snprintf(msg[2], sizeof msg[2], "enlarge it, or q quits");
		int y = u->lines / 2 - 1;
		for (int i = 0; i < 3; i++)
			if (y + i >= 0 && y + i < u->lines)
				mvaddnstr(y + i > 0 ? y + i : 0, 0, msg[i], u->cols);
		return;
	}
	draw_params(u);
	draw_results(u);
	draw_plot(u);
	draw_keybar(u);
	draw_status(u);
	if (u->overlay == UI_HELP)
		draw_help(u);
	else if (u->overlay == UI_EXPLAIN && u->explain)
		draw_explain(u);
	else if (u->overlay == UI_PRESETS)
		draw_menu(u, " presets (Enter loads, Esc closes) ", u->presets[0], sizeof u->presets[0],
			  u->preset_desc, u->npresets, u->preset_sel);
	else if (u->overlay == UI_SCENARIOS)
		draw_menu(u, " scenarios (Enter opens and runs it on this case, Esc closes) ", u->scenarios[0],
			  sizeof u->scenarios[0], NULL, u->nscenarios, u->scenario_sel);
	if (u->input)
		draw_status(u); /* the cursor ends on the typed value */
}
