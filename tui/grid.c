/* A character grid for the text views (grid.h). */
#include "grid.h"

#include <stdlib.h>
#include <string.h>

int tui_grid_new(tui_grid *g, int w, int h)
{
	g->w = w, g->h = h;
	g->cell = malloc((size_t)(w + 1) * h + 1);
	if (!g->cell)
		return -1;
	for (int y = 0; y < h; y++) {
		memset(g->cell + y * (w + 1), ' ', w);
		g->cell[y * (w + 1) + w] = '\n';
	}
	g->cell[(w + 1) * h] = '\0';
	return 0;
}

void tui_grid_put(tui_grid *g, int y, int x, char ch)
{
	if (y >= 0 && y < g->h && x >= 0 && x < g->w)
		g->cell[y * (g->w + 1) + x] = ch;
}

void tui_grid_text(tui_grid *g, int y, int x, const char *s)
{
	for (; *s; s++, x++)
		tui_grid_put(g, y, x, *s);
}
