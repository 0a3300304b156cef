/* Explain (explain.c): a short text for each kind of line of the results
 * pane, found from the line's own words. No curses. */
#ifndef VBIX_TUI_EXPLAIN_H
#define VBIX_TUI_EXPLAIN_H

typedef struct {
	const char *title;
	const char *text; /* a paragraph; the panel wraps it */
} tui_explain_entry;

/* The explanation of a results line (its text as drawn), or a general one
 * about the pane when nothing matches. */
const tui_explain_entry *tui_explain(const char *line);

#endif
