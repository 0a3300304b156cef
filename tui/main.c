/* `vbix tui`: the explorer's options, its start and end, and the timing
 * summary of --debug-timing. The loop is loop.c, the keys actions.c. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "cli.h"
#include "preset.h"
#include "tui.h"
#include "ui.h"

static void tui_usage(FILE *f)
{
	fprintf(f, "usage: vbix tui [PRESET] [--set KEY=VALUE]... [--no-color] [--ascii] [--max-frames N]\n"
		   "                [--seeds N] [--debug-timing]\n"
		   "The explorer: change the crack, the vehicle and the TMD and see the bridge and\n"
		   "vehicle responses with and without the TMD at once. Press ? inside for the keys.\n"
		   "  --no-color      no colours (NO_COLOR is honoured too)\n"
		   "  --ascii         plain ASCII, no line drawing characters\n"
		   "  --seeds N       on a rough road, show the mean over road.seed 1..N (default 4,\n"
		   "                  0 = off; computed in the background)\n"
		   "  --max-frames N  exit after N frames (for automated smoke runs)\n"
		   "  --debug-timing  show the key-to-screen time; print a summary on exit\n");
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static void print_stats(const char *what, const double *v, int n)
{
	if (n == 0)
		return;
	double s[UI_MAX_LAT];
	memcpy(s, v, (size_t)n * sizeof s[0]);
	qsort(s, (size_t)n, sizeof s[0], cmp_double);
	double sum = 0;
	for (int i = 0; i < n; i++)
		sum += s[i];
	fprintf(stderr, "vbix tui: %s over %d: median %.2f ms, mean %.2f ms, p90 %.2f ms, max %.2f ms\n", what, n,
		s[n / 2], sum / n, s[(int)(n * 0.9)], s[n - 1]);
}

static void print_timing(const tui_ui *u)
{
	if (u->nlat == 0)
		fprintf(stderr, "vbix tui: no key presses timed\n");
	print_stats("key-to-numbers (before the plot)", u->num_lat, u->nnum);
	print_stats("key-to-screen (plot included)", u->lat, u->nlat);
	print_stats("plot renders", u->plot_lat, u->nplot);
	if (u->app->nseed_lat > 0) {
		char what[96];
		snprintf(what, sizeof what, "key-to-seed-average (mean of %d seeds shown)", u->app->seeds);
		print_stats(what, u->app->seed_lat, u->app->nseed_lat);
		print_stats("seed average computing (worker)", u->app->seed_work, u->app->nseed_lat);
	}
}

/* Every key frees a run's histories and allocates the next one's (about
 * 0.9 MB per case for the paper's case). With glibc's adaptive thresholds
 * that memory went back to the kernel each time (munmap, or the heap's top
 * trimmed) and the next run faulted ~450 fresh pages in: ~5 ms of the UI
 * thread per key on this machine, half the run. Kept in the heap below
 * these thresholds, it is reused. */
static void keep_run_memory(void)
{
#ifdef __GLIBC__
	mallopt(M_MMAP_THRESHOLD, 32 << 20); /* glibc's largest on 64-bit */
	mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

/* vbix tui [PRESET] [--set K=V]... [options]. */
int cmd_tui(int argc, char **argv)
{
	cli_case c;
	char **rest;
	int nrest;
	int rc = cli_case_or_help(argc, argv, tui_usage, &c, &rest, &nrest);
	if (rc)
		return rc < 0 ? VBIX_EXIT_OK : rc;
	screen_opts so = {0};
	long max_frames = 0;
	int debug_timing = 0, seeds = TUI_SEEDS_DEFAULT;
	for (int i = 0; i < nrest; i++) {
		if (!strcmp(rest[i], "--no-color"))
			so.no_color = 1;
		else if (!strcmp(rest[i], "--ascii"))
			so.ascii = 1;
		else if (!strcmp(rest[i], "--debug-timing"))
			debug_timing = 1;
		else if (!strcmp(rest[i], "--seeds") && i + 1 < nrest) {
			char *end;
			long n = strtol(rest[++i], &end, 10);
			if (*end || end == rest[i] || n < 0 || n > TUI_SEEDS_MAX) {
				fprintf(stderr, "vbix tui: --seeds wants a count in [0, %d] (0 = off), not '%s'\n",
					TUI_SEEDS_MAX, rest[i]);
				free(rest);
				return VBIX_EXIT_USAGE;
			}
			seeds = (int)n;
		} else if (!strcmp(rest[i], "--max-frames") && i + 1 < nrest) {
			char *end;
			max_frames = strtol(rest[++i], &end, 10);
			if (*end || max_frames <= 0) {
				fprintf(stderr, "vbix tui: --max-frames wants a positive number, not '%s'\n",
					rest[i]);
				free(rest);
				return VBIX_EXIT_USAGE;
			}
		} else {
			fprintf(stderr, "vbix tui: unknown argument '%s' (try vbix tui --help)\n", rest[i]);
			free(rest);
			return VBIX_EXIT_USAGE;
		}
	}
	free(rest);
	keep_run_memory();
	tui_app *app = calloc(1, sizeof *app);
	tui_ui *u = calloc(1, sizeof *u);
	if (!app || !u) {
		free(app);
		free(u);
		fprintf(stderr, "vbix tui: out of memory\n");
		return VBIX_EXIT_NUMERIC;
	}
	vbix_error err;
	if (tui_app_init(app, &c.params, c.preset ? c.preset : VBIX_DEFAULT_PRESET, &err)) {
		fprintf(stderr, "vbix tui: %s\n", err.msg);
		tui_app_free(app);
		free(app);
		free(u);
		return cli_exit_for(err.code);
	}
	tui_app_set_seeds(app, seeds);
	u->app = app;
	u->zoom = -1;
	u->debug_timing = debug_timing;
	char msg[256];
	u->cross_serial = -1;
	u->db_serial = u->des_serial = -1;
	u->cross_speed = 2; /* a quarter of real time */
	u->gfx = tui_gfx_choose(getenv("VBIX_GRAPHICS"), 300, msg, sizeof msg);
	if (u->gfx < 0 || tui_trace_open(&u->trace, msg, sizeof msg) ||
	    screen_begin(&so, &u->caps, msg, sizeof msg)) {
		fprintf(stderr, "vbix tui: %s\n", msg);
		tui_trace_close(&u->trace, tui_now_ms());
		tui_app_free(app);
		free(app);
		free(u);
		return VBIX_EXIT_USAGE;
	}
	ui_gp_start(u);
	ui_say(u, UI_MSG_INFO, "%s%s",
	       u->gp ? "Up/Down choose a parameter, +/- change it, b the crossing, ? for help, q quits"
		     : "no gnuplot: built-in plot (apt-get install gnuplot-nox for better plots)",
	       u->gfx == TUI_GFX_SIXEL ? " (sixel plots)" : u->gfx == TUI_GFX_CURSES ? " (curses plots)" : "");
	ui_run_loop(u, max_frames);
	int sig = screen_pending_signal();
	screen_end();
	tui_trace_close(&u->trace, tui_now_ms());
	tui_scenario_free(&u->scen);
	tui_csv_cancel(&u->csv);
	tui_app_give_back(app);
	tui_export_free(&u->exp);
	ui_views_free(u);
	gp_close(u->gp);
	free(u->plot_text);
	tui_app_free(app);
	if (debug_timing)
		print_timing(u);
	free(app);
	free(u);
	return sig ? 128 + sig : VBIX_EXIT_OK;
}
