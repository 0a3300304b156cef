/* A character grid for the views drawn as text (grid.c): w x h cells,
 * each line ended by '\n', the whole a C string the plot pane draws. */
#ifndef VBIX_TUI_GRID_H
#define VBIX_TUI_GRID_H

typedef struct {
	char *cell; /* (w + 1) x h + 1 bytes, malloc'ed: the caller keeps it */
	int w, h;
} tui_grid;

/* A blank w x h grid; -1 if out of memory. */
int tui_grid_new(tui_grid *g, int w, int h);

/* ch at row y, column x (nothing outside the grid). */
void tui_grid_put(tui_grid *g, int y, int x, char ch);

/* s from row y, column x, clipped at the edge. */
void tui_grid_text(tui_grid *g, int y, int x, const char *s);

#endif
