/* The key table: every key, its action, its label in the bottom bar and its
 * line in the help overlay, in one place (vi keys and arrows map to the
 * same actions). */
#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "keys.h"

#define CTRL(c) ((c)&0x1f)

/* Entries with a NULL help are shown in the help line of the entry above
 * them (Down under Up, - under +, ...), so the help fits 80x24. */
static const tui_key keys[] = {
	{{'?', KEY_F(1), 0}, "? F1", TUI_A_HELP, "Help", "this help (any key closes it)"},
	{{KEY_UP, 'k', 0}, "Up/Down k/j", TUI_A_UP, NULL, "select a parameter (in other panes: scroll, cycle)"},
	{{KEY_DOWN, 'j', 0}, "Down j", TUI_A_DOWN, NULL, NULL},
	{{KEY_PPAGE, 0},
	 "PgUp/PgDn Home/End",
	 TUI_A_PGUP,
	 NULL,
	 "page the full parameter list or the scenario log"},
	{{KEY_NPAGE, 0}, "PgDn", TUI_A_PGDN, NULL, NULL},
	/* KEY_FIND, KEY_SELECT: Home and End as xterm's terminfo has them (\e[1~, \e[4~, sent by tmux) */
	{{KEY_HOME, KEY_FIND, 0}, "Home", TUI_A_HOME, NULL, NULL},
	{{KEY_END, KEY_SELECT, 0}, "End", TUI_A_END, NULL, NULL},
	{{'+', '=', KEY_RIGHT, 'l'},
	 "+/- Right/Left l/h",
	 TUI_A_INC,
	 "Change",
	 "change the value; a count before it repeats: 5+"},
	{{'-', KEY_LEFT, 'h', 0}, "- Left h", TUI_A_DEC, NULL, NULL},
	{{'>', KEY_SRIGHT, ']', 0}, "> < S-Right/Left", TUI_A_INC_BIG, NULL, "change in big steps"},
	{{'<', KEY_SLEFT, '[', 0}, "< S-Left", TUI_A_DEC_BIG, NULL, NULL},
	{{'\n', '\r', KEY_ENTER, 0},
	 "Enter",
	 TUI_A_ENTER,
	 "Set",
	 "type a value (90km/h, 0.4L, 3%; bare speeds: km/h)"},
	{{'a', KEY_F(3), 0}, "a F3", TUI_A_ALL_PARAMS, "AllPar", "all parameters / back to the front ones"},
	{{'n', KEY_F(5), 0}, "n N F5", TUI_A_NEXT_QUANT, "Plot", "plot the next / previous quantity"},
	{{'N', 0}, "N", TUI_A_PREV_QUANT, NULL, NULL},
	{{'v', KEY_F(4), 0}, "v V F4", TUI_A_VIEW, "View",
	 "time sweep env cross modes road vehicle driveby FRF TMD"},
	{{'V', 0}, "V", TUI_A_VIEW_PREV, NULL, NULL},
	{{'b', 0}, "b Space , . { }", TUI_A_CROSSING, "Bridge",
	 "the crossing: b view, Space play, ,/. step, {/} speed"},
	{{' ', 0}, "Space", TUI_A_PLAY, NULL, NULL},
	{{'.', 0}, ".", TUI_A_STEP_FWD, NULL, NULL},
	{{',', 0}, ",", TUI_A_STEP_BACK, NULL, NULL},
	{{'}', 0}, "}", TUI_A_FASTER, NULL, NULL},
	{{'{', 0}, "{", TUI_A_SLOWER, NULL, NULL},
	{{'A', 0}, "A X c", TUI_A_PIN, "PinA", "compare: A pins this case, X swaps A and B, c clears"},
	{{'X', 0}, "X", TUI_A_SWAP, NULL, NULL},
	{{'c', 0}, "c", TUI_A_UNPIN, NULL, NULL},
	{{'i', 0}, "i (Enter)", TUI_A_EXPLAIN, NULL, "explain the results line selected (Tab to the results)"},
	{{'P', 0}, "P S D", TUI_A_EXPORT_PNG, "PNG", "export the plot to PNG, SVG, PDF (./vbix-*)"},
	{{'S', 0}, "S", TUI_A_EXPORT_SVG, NULL, NULL},
	{{'D', 0}, "D", TUI_A_EXPORT_PDF, NULL, NULL},
	{{'f', 0}, "f m", TUI_A_PHASE, NULL, "peaks: overall/passage/free; m: seed mean/p95/one"},
	{{'m', 0}, "m", TUI_A_SEEDS, NULL, NULL},
	{{'C', 0}, "C", TUI_A_EXPORT_CSV, "CSV", "export the run's time histories to CSV"},
	{{'p', KEY_F(2), 0}, "p F2", TUI_A_PRESETS, "Preset", "presets menu"},
	{{'o', 0}, "o O x F9", TUI_A_SCENARIO, NULL, "Lua scenario: o menu, O its parameters, x (re)run"},
	{{'O', 0}, "O", TUI_A_SCEN_PARAMS, NULL, NULL},
	{{'x', KEY_F(9), 0}, "x F9", TUI_A_SCEN_RUN, NULL, NULL},
	{{'r', 0}, "r", TUI_A_RESET, "Reset", "reset to the preset (or the scenario's defaults)"},
	{{'u', KEY_F(6), 0}, "u F6", TUI_A_UNDO, "Undo", "undo the last change"},
	{{'z', 0}, "z", TUI_A_ZOOM, NULL, "zoom the current pane / back"},
	{{'g', 0}, "g", TUI_A_GNUPLOT, NULL, "restart gnuplot (after installing it, or a hang)"},
	{{'\t', 0}, "Tab S-Tab", TUI_A_NEXT_PANE, "Pane", "next / previous pane"},
	{{KEY_BTAB, 0}, "S-Tab", TUI_A_PREV_PANE, NULL, NULL},
	{{CTRL('l'), 0}, "Ctrl-L", TUI_A_REDRAW, NULL, "redraw the screen"},
	{{27, 0}, "Esc", TUI_A_CANCEL, NULL, "close; cancel typing, a sweep or a scenario"},
	{{'q', KEY_F(10), 0}, "q F10", TUI_A_QUIT, "Quit", "quit (Ctrl-C too)"},
};

/* The key table, in help order. */
const tui_key *tui_keys(size_t *n)
{
	*n = sizeof keys / sizeof keys[0];
	return keys;
}

/* The action bound to key ch. */
enum tui_action tui_key_action(int ch)
{
	for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
		for (int k = 0; k < 4 && keys[i].keys[k]; k++)
			if (keys[i].keys[k] == ch)
				return keys[i].action;
	return TUI_A_NONE;
}

static const tui_key *find_action(enum tui_action a)
{
	for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
		if (keys[i].action == a)
			return &keys[i];
	return NULL;
}

static int bar_item(const tui_key *k, int x, tui_bar_item *item)
{
	/* the first key of the name: "?" of "? F1", "+" of "+ Right l" */
	snprintf(item->key, sizeof item->key, "%s", k->keyname);
	item->key[strcspn(item->key, " ")] = '\0';
	snprintf(item->label, sizeof item->label, "%s", k->bar);
	item->x = x;
	item->keycode = k->keys[0];
	item->width = (int)strlen(item->key) + 1 + (int)strlen(item->label);
	return item->width;
}

/* The key a click at column x of the bar stands for, or 0. */
int tui_keybar_hit(const tui_bar_item *items, int n, int x)
{
	for (int i = 0; i < n; i++)
		if (x >= items[i].x && x < items[i].x + items[i].width)
			return items[i].keycode;
	return 0;
}

/* Lays out the bottom bar within width, table order, Quit always last and
 * always shown (see tui.h). */
int tui_keybar(int width, tui_bar_item *items, int max)
{
	const tui_key *quit = find_action(TUI_A_QUIT);
	tui_bar_item q;
	int qlen = bar_item(quit, 0, &q);
	int x = 0, n = 0;
	for (size_t i = 0; i < sizeof keys / sizeof keys[0] && n < max - 1; i++) {
		if (!keys[i].bar || &keys[i] == quit)
			continue;
		tui_bar_item it;
		int len = bar_item(&keys[i], x, &it);
		if (x + len + 2 + qlen > width)
			break;
		items[n++] = it;
		x += len + 2;
	}
	if (n < max && x + qlen <= width) {
		q.x = x;
		items[n++] = q;
	}
	return n;
}
