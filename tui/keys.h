/* The key table (keys.c): every key, its action, its label in the bottom
 * bar and its line in the help. Key codes are curses' KEY_* values, but
 * this header does not include curses. */
#ifndef VBIX_TUI_KEYS_H
#define VBIX_TUI_KEYS_H

#include <stddef.h>

enum tui_action {
	TUI_A_NONE,
	TUI_A_QUIT,
	TUI_A_HELP,
	TUI_A_NEXT_PANE,
	TUI_A_PREV_PANE,
	TUI_A_REDRAW,
	TUI_A_UP,
	TUI_A_DOWN,
	TUI_A_PGUP,
	TUI_A_PGDN,
	TUI_A_INC,
	TUI_A_DEC,
	TUI_A_INC_BIG,
	TUI_A_DEC_BIG,
	TUI_A_ENTER,
	TUI_A_ALL_PARAMS,
	TUI_A_NEXT_QUANT,
	TUI_A_PREV_QUANT,
	TUI_A_VIEW,
	TUI_A_EXPORT_PNG,
	TUI_A_EXPORT_SVG,
	TUI_A_EXPORT_PDF,
	TUI_A_EXPORT_CSV,
	TUI_A_PRESETS,
	TUI_A_RESET,
	TUI_A_UNDO,
	TUI_A_GNUPLOT,
	TUI_A_ZOOM,
	TUI_A_SCENARIO,
	TUI_A_SCEN_PARAMS,
	TUI_A_SCEN_RUN,
	TUI_A_CANCEL,
	TUI_A_PHASE,
	TUI_A_SEEDS,
	TUI_A_HOME,
	TUI_A_END,
	TUI_A_VIEW_PREV,
	TUI_A_CROSSING,
	TUI_A_PLAY,
	TUI_A_STEP_FWD,
	TUI_A_STEP_BACK,
	TUI_A_FASTER,
	TUI_A_SLOWER,
	TUI_A_PIN,
	TUI_A_SWAP,
	TUI_A_UNPIN,
	TUI_A_EXPLAIN,
	TUI_NACTIONS
};

typedef struct {
	int keys[4];         /* curses key codes; 0 ends the list */
	const char *keyname; /* as shown: "q F10" */
	enum tui_action action;
	const char *bar;  /* label in the bottom bar, or NULL */
	const char *help; /* one line in the help overlay */
} tui_key;

/* The key table, in help order. */
const tui_key *tui_keys(size_t *n);

/* The action bound to key ch (TUI_A_NONE if none). */
enum tui_action tui_key_action(int ch);

typedef struct {
	int x;          /* column of the key name */
	char key[12];   /* drawn highlighted */
	char label[16]; /* drawn plain after the key */
	int width;      /* of key, blank and label */
	int keycode;    /* the key a click on the item stands for */
} tui_bar_item;

/* Lays out the bottom bar from the key table within width; returns the
 * number of items that fit. */
int tui_keybar(int width, tui_bar_item *items, int max);

/* The key a click at column x of the bar stands for, or 0. */
int tui_keybar_hit(const tui_bar_item *items, int n, int x);

#endif
