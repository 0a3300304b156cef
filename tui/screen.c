/* The terminal: curses set-up and teardown, colours (only where the
 * terminal has them, never with NO_COLOR or --no-color), the signal flag
 * and the handlers that restore the terminal on Ctrl-C, Ctrl-\\, SIGTERM,
 * SIGHUP and fatal signals, the refusal of terminals without cursor
 * addressing, and stderr held back while curses owns the screen. */
#include <curses.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <term.h>
#include <unistd.h>

#include "screen.h"

/* Set by the signal handlers, read by the UI loop (the TUI's one piece of
 * global mutable state, as a signal flag must be). */
static volatile sig_atomic_t screen_signal;
static volatile sig_atomic_t screen_active;
static int saved_stderr = -1;
static FILE *held_stderr;
static struct sigaction old_fatal[NSIG]; /* handlers before ours (a sanitizer's) */

static void on_quit_signal(int sig)
{
	screen_signal = sig;
}

static void on_fatal_signal(int sig)
{
	if (screen_active) {
		screen_active = 0;
		endwin();
	}
	if (saved_stderr >= 0)
		dup2(saved_stderr, STDERR_FILENO);
	/* hand over to what was there before (SIG_DFL, or a sanitizer's
	 * reporter) and let the signal happen again */
	sigaction(sig, &old_fatal[sig], NULL);
	raise(sig);
}

static void at_exit_restore(void)
{
	screen_end();
}

/* The pending quit signal (SIGINT, SIGQUIT, SIGTERM, SIGHUP) or 0. */
int screen_pending_signal(void)
{
	return screen_signal;
}

/* Sends stderr to a temporary file while curses runs, if it is the
 * terminal (a file or pipe is left alone). */
static void hold_stderr(void)
{
	if (!isatty(STDERR_FILENO))
		return;
	held_stderr = tmpfile();
	if (!held_stderr)
		return;
	saved_stderr = fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
	if (saved_stderr < 0 || dup2(fileno(held_stderr), STDERR_FILENO) < 0) {
		fclose(held_stderr);
		held_stderr = NULL;
	}
}

static void release_stderr(void)
{
	if (saved_stderr < 0)
		return;
	fflush(stderr);
	dup2(saved_stderr, STDERR_FILENO);
	close(saved_stderr);
	saved_stderr = -1;
	if (held_stderr) {
		rewind(held_stderr);
		char buf[4096];
		size_t n;
		while ((n = fread(buf, 1, sizeof buf, held_stderr)) > 0)
			if (fwrite(buf, 1, n, stderr) != n)
				break;
		fclose(held_stderr);
		held_stderr = NULL;
	}
}

/* Starts curses. Returns 0, or -1 with a message in err. */
int screen_begin(const screen_opts *o, screen_caps *caps, char *err, size_t size)
{
	memset(caps, 0, sizeof *caps);
	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
		snprintf(err, size, "the explorer needs a terminal (for batch work use vbix run/plot)");
		return -1;
	}
	const char *term = getenv("TERM");
	/* a terminal that cannot place the cursor (TERM=dumb) would garble
	 * every frame: refuse it like an unknown one, before curses starts */
	int errret = 0;
	if (setupterm(NULL, STDOUT_FILENO, &errret) != OK) {
		snprintf(err, size, "cannot use the terminal type '%s' (set TERM, e.g. TERM=xterm)",
			 term ? term : "");
		return -1;
	}
	char *cup = tigetstr("cup");
	int addressable = cup && cup != (char *)-1;
	del_curterm(cur_term);
	if (!addressable) {
		snprintf(err, size, "the terminal type '%s' cannot move the cursor (set TERM, e.g. TERM=xterm)",
			 term ? term : "");
		return -1;
	}
	SCREEN *s = newterm(NULL, stdout, stdin);
	if (!s) {
		snprintf(err, size, "cannot use the terminal type '%s' (set TERM, e.g. TERM=xterm)",
			 term ? term : "");
		return -1;
	}
	set_term(s);
	screen_active = 1;
	atexit(at_exit_restore);
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_quit_signal;
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGQUIT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
	sa.sa_handler = on_fatal_signal;
	int fatal[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
	for (size_t i = 0; i < sizeof fatal / sizeof fatal[0]; i++)
		sigaction(fatal[i], &sa, &old_fatal[fatal[i]]);
	hold_stderr();
	cbreak();
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	intrflush(stdscr, FALSE);
	set_escdelay(25);
	/* Home and End as tmux and screen send them (their own TERMs), which
	 * xterm's terminfo does not list: read as Esc [ 1 ~ they would close
	 * the log and leave a count behind */
	static const struct {
		const char *seq;
		int key;
	} extra[] = {{"\033[1~", KEY_HOME}, {"\033[4~", KEY_END}, {"\033[H", KEY_HOME},  {"\033[F", KEY_END},
		     {"\033OH", KEY_HOME},  {"\033OF", KEY_END},  {"\033[7~", KEY_HOME}, {"\033[8~", KEY_END}};
	for (size_t i = 0; i < sizeof extra / sizeof extra[0]; i++)
		if (key_defined(extra[i].seq) == 0)
			define_key(extra[i].seq, extra[i].key);
	curs_set(0);
	mousemask(BUTTON1_CLICKED | BUTTON1_PRESSED, NULL);
	mouseinterval(0);
	const char *nc = getenv("NO_COLOR");
	if (has_colors() && !o->no_color && !(nc && nc[0])) {
		start_color();
		use_default_colors();
		init_pair(SCREEN_GOOD, COLOR_GREEN, -1);
		init_pair(SCREEN_BAD, COLOR_RED, -1);
		init_pair(SCREEN_WARN, COLOR_YELLOW, -1);
		init_pair(SCREEN_TITLE, COLOR_BLACK, COLOR_CYAN);
		init_pair(SCREEN_KEY, COLOR_BLACK, COLOR_CYAN);
		init_pair(SCREEN_ERROR, COLOR_WHITE, COLOR_RED);
		caps->colors = 1;
	}
	caps->ascii = o->ascii;
	/* ncurses (6.4 here, 6.6 the same) flushes its output after every
	 * cursor move while the screen has never come back from endwin (its
	 * _endwin state stays ewInitial, meant for terminfo-level programs):
	 * a frame went out as dozens of writes of a few bytes, each waking
	 * the terminal (a median 1.8 ms per frame in tmux at 120x40, see
	 * bench/explorer_latency.sh). One endwin and refresh, as after a shell
	 * escape, puts it in its running state: a frame is one write. */
	endwin();
	refresh();
	return 0;
}

/* The attribute for a role: colour where available, else bold/reverse/
 * underline so monochrome terminals still show the difference. */
int screen_attr(const screen_caps *c, enum screen_role r)
{
	switch (r) {
	case SCREEN_GOOD:
		return c->colors ? (int)(COLOR_PAIR(SCREEN_GOOD) | A_BOLD) : (int)A_BOLD;
	case SCREEN_BAD:
		return c->colors ? (int)(COLOR_PAIR(SCREEN_BAD) | A_BOLD) : (int)(A_REVERSE);
	case SCREEN_WARN:
		return c->colors ? (int)(COLOR_PAIR(SCREEN_WARN) | A_BOLD) : (int)A_UNDERLINE;
	case SCREEN_TITLE:
		return c->colors ? (int)COLOR_PAIR(SCREEN_TITLE) : (int)A_REVERSE;
	case SCREEN_KEY:
		return c->colors ? (int)COLOR_PAIR(SCREEN_KEY) : (int)A_REVERSE;
	case SCREEN_ERROR:
		return c->colors ? (int)(COLOR_PAIR(SCREEN_ERROR) | A_BOLD) : (int)(A_REVERSE | A_BOLD);
	case SCREEN_SELECT:
		return (int)A_REVERSE;
	case SCREEN_DIM:
		return c->colors ? (int)A_DIM : 0;
	}
	return 0;
}

/* Ends curses and restores the terminal and stderr (idempotent). */
void screen_end(void)
{
	if (screen_active) {
		screen_active = 0;
		curs_set(1);
		endwin();
	}
	release_stderr();
}
