/* Graphics where the terminal can (graphics.c): which way the plot pane
 * draws its plots (gnuplot's dumb text, the built-in curses plot, or sixel
 * images from gnuplot's sixelgd terminal), chosen by VBIX_GRAPHICS or by
 * asking the terminal (DA1: a 4 among its attributes = sixel). No curses. */
#ifndef VBIX_TUI_GRAPHICS_H
#define VBIX_TUI_GRAPHICS_H

#include <stddef.h>

enum tui_gfx { TUI_GFX_DUMB, TUI_GFX_CURSES, TUI_GFX_SIXEL };

/* 1 if a DA1 answer ("ESC [ ? 62 ; 4 ; 22 c") lists attribute 4 (sixel). */
int tui_da1_sixel(const char *answer);

/* The mode from VBIX_GRAPHICS's value env (sixel, dumb, curses; NULL or
 * "" = ask the terminal on /dev/tty, waiting at most timeout_ms). An
 * unknown value gives -1 with why naming it and the allowed ones. */
int tui_gfx_choose(const char *env, int timeout_ms, char *why, size_t size);

/* The name of a mode ("sixel"). */
const char *tui_gfx_name(int mode);

/* The pixel size of a character cell of the terminal on fd (10 x 20 when
 * the terminal does not say). */
void tui_cell_pixels(int fd, int *cw, int *ch);

#endif
