/* Graphics modes of the plot pane and the terminal's sixel probe (graphics.h). */
#include "graphics.h"

#include <fcntl.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include "worker.h" /* tui_now_ms */

int tui_da1_sixel(const char *answer)
{
	const char *p = strstr(answer, "\033[?");
	if (!p)
		return 0;
	p += 3;
	while (*p && *p != 'c') {
		char *end;
		long v = strtol(p, &end, 10);
		if (end == p)
			return 0;
		if (v == 4)
			return 1;
		p = *end == ';' ? end + 1 : end;
	}
	return 0;
}

const char *tui_gfx_name(int mode)
{
	return mode == TUI_GFX_SIXEL ? "sixel" : mode == TUI_GFX_CURSES ? "curses" : "dumb";
}

/* Sends DA1 to the terminal and reads its answer (up to 'c'), raw, at most
 * timeout_ms; 1 if it lists sixel. */
static int probe_sixel(int timeout_ms)
{
	int fd = open("/dev/tty", O_RDWR | O_NOCTTY);
	if (fd < 0)
		return 0;
	struct termios old, raw;
	if (tcgetattr(fd, &old)) {
		close(fd);
		return 0;
	}
	raw = old;
	raw.c_lflag &= ~(ICANON | ECHO);
	raw.c_cc[VMIN] = 0, raw.c_cc[VTIME] = 0;
	tcsetattr(fd, TCSANOW, &raw);
	char ans[128];
	size_t n = 0;
	if (write(fd, "\033[c", 3) == 3) {
		double end = tui_now_ms() + timeout_ms;
		while (n + 1 < sizeof ans) {
			int left = (int)(end - tui_now_ms());
			struct pollfd pf = {fd, POLLIN, 0};
			if (left <= 0 || poll(&pf, 1, left) <= 0)
				break;
			ssize_t k = read(fd, ans + n, 1);
			if (k <= 0)
				break;
			if (ans[n++] == 'c')
				break;
		}
	}
	ans[n] = '\0';
	tcsetattr(fd, TCSANOW, &old);
	close(fd);
	return tui_da1_sixel(ans);
}

int tui_gfx_choose(const char *env, int timeout_ms, char *why, size_t size)
{
	why[0] = '\0';
	if (env && *env) {
		if (!strcmp(env, "sixel"))
			return TUI_GFX_SIXEL;
		if (!strcmp(env, "dumb"))
			return TUI_GFX_DUMB;
		if (!strcmp(env, "curses"))
			return TUI_GFX_CURSES;
		snprintf(why, size, "VBIX_GRAPHICS = '%.40s': allowed sixel, dumb, curses (or unset: ask the terminal)",
			 env);
		return -1;
	}
	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
		return TUI_GFX_DUMB;
	return probe_sixel(timeout_ms) ? TUI_GFX_SIXEL : TUI_GFX_DUMB;
}

void tui_cell_pixels(int fd, int *cw, int *ch)
{
	struct winsize ws;
	*cw = 10, *ch = 20;
	if (ioctl(fd, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 0 && ws.ws_xpixel > 0 &&
	    ws.ws_ypixel > 0) {
		*cw = ws.ws_xpixel / ws.ws_col;
		*ch = ws.ws_ypixel / ws.ws_row;
	}
}
