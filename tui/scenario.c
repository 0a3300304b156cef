/* Lua scenarios from the explorer (issue 4's entry point, lua_api.h): the
 * script runs on a background thread over the current case, its print()
 * output collects in a log the plot pane shows, Esc stops it through the
 * abort flag. */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lua_api.h"
#include "tui.h"

#define LOG_MAX (256 * 1024) /* older output is dropped beyond this */

static void log_add(void *ctx, const char *text)
{
	tui_scenario *s = ctx;
	size_t n = strlen(text);
	pthread_mutex_lock(&s->lock);
	if (s->len + n + 2 > LOG_MAX) {
		size_t drop = s->len + n + 2 - LOG_MAX;
		if (drop > s->len)
			drop = s->len;
		memmove(s->log, s->log + drop, s->len - drop);
		s->len -= drop;
	}
	if (s->len + n + 2 > s->cap) {
		size_t cap = s->cap ? s->cap : 4096;
		while (cap < s->len + n + 2)
			cap *= 2;
		char *p = realloc(s->log, cap);
		if (!p) {
			pthread_mutex_unlock(&s->lock);
			return;
		}
		s->log = p;
		s->cap = cap;
	}
	if (n > LOG_MAX - 2)
		n = LOG_MAX - 2;
	for (size_t i = 0; i < n; i++) {
		unsigned char c = (unsigned char)text[i];
		s->log[s->len++] = (c == '\n' || (c >= 32 && c < 127)) ? (char)c : c == '\t' ? ' ' : '?';
	}
	s->log[s->len++] = '\n';
	s->log[s->len] = '\0';
	atomic_fetch_add(&s->gen, 1);
	pthread_mutex_unlock(&s->lock);
}

static void *scenario_main(void *arg)
{
	tui_scenario *s = arg;
	struct timespec t0, t1;
	clock_gettime(CLOCK_MONOTONIC, &t0);
	s->rc = lua_scenario_run(s->path, &s->base, log_add, s, &s->abort_flag, &s->err);
	clock_gettime(CLOCK_MONOTONIC, &t1);
	s->ms = (t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) / 1e6;
	atomic_store(&s->finished, 1);
	atomic_fetch_add(&s->gen, 1);
	return NULL;
}

/* The shipped scenarios (names relative to the scenario directory). */
int tui_scenario_list(char names[][128], int max)
{
	return lua_scenario_list(names, max);
}

/* Starts scenario name over base on a background thread. */
int tui_scenario_start(tui_scenario *s, const char *name, const vbix_params *base, vbix_error *err)
{
	if (s->started && !atomic_load(&s->finished))
		return vbix_fail(err, VBIX_EINPUT, "a scenario is running (Esc stops it)");
	tui_scenario_free(s);
	snprintf(s->name, sizeof s->name, "%s", name);
	if (name[0] == '/')
		snprintf(s->path, sizeof s->path, "%s", name);
	else
		snprintf(s->path, sizeof s->path, "%s/%s", lua_scenario_dir(), name);
	s->base = *base;
	s->abort_flag = 0;
	atomic_store(&s->finished, 0);
	vbix_error_clear(&s->err);
	s->rc = 0;
	if (!s->lock_ready) {
		pthread_mutex_init(&s->lock, NULL);
		s->lock_ready = 1;
	}
	if (pthread_create(&s->thread, NULL, scenario_main, s) != 0)
		return vbix_fail(err, VBIX_ENOMEM, "cannot start a thread for the scenario");
	s->started = 1;
	s->joined = 0;
	return 0;
}

/* 1 when the scenario has just finished (joined now). */
int tui_scenario_poll(tui_scenario *s)
{
	if (!s->started || s->joined || !atomic_load(&s->finished))
		return 0;
	pthread_join(s->thread, NULL);
	s->joined = 1;
	return 1;
}

/* 1 while a scenario runs. */
int tui_scenario_running(const tui_scenario *s)
{
	return s->started && !s->joined;
}

/* Asks a running scenario to stop and waits for it. */
void tui_scenario_stop(tui_scenario *s)
{
	if (!tui_scenario_running(s))
		return;
	s->abort_flag = 1;
	pthread_join(s->thread, NULL);
	s->joined = 1;
}

/* The last `lines` lines of the log (malloc'ed). */
char *tui_scenario_tail(tui_scenario *s, int lines)
{
	if (!s->lock_ready)
		return strdup("");
	pthread_mutex_lock(&s->lock);
	const char *start = s->log ? s->log : "";
	size_t len = s->log ? s->len : 0;
	int seen = 0;
	size_t i = len;
	if (i > 0 && start[i - 1] == '\n')
		i--;
	while (i > 0) {
		if (start[i - 1] == '\n' && ++seen >= lines)
			break;
		i--;
	}
	char *out = strndup(start + i, len - i);
	pthread_mutex_unlock(&s->lock);
	return out ? out : strdup("");
}

/* Stops a running scenario and frees its log. */
void tui_scenario_free(tui_scenario *s)
{
	tui_scenario_stop(s);
	if (s->lock_ready)
		pthread_mutex_lock(&s->lock);
	free(s->log);
	s->log = NULL;
	s->len = s->cap = 0;
	if (s->lock_ready)
		pthread_mutex_unlock(&s->lock);
	s->started = 0;
}
