/* The latency trace (trace.h): a line-buffered file, one event a line, so
 * that a killed explorer leaves every event before the kill. */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <time.h>

#include "trace.h"

/* Opens VBIX_TUI_TRACE (see trace.h). */
int tui_trace_open(tui_trace *t, char *err, size_t size)
{
	memset(t, 0, sizeof *t);
	t->numbers = t->plot = t->seeds = t->plot_view = -1;
	const char *path = getenv("VBIX_TUI_TRACE");
	if (!path || !path[0])
		return 0;
	/* "e": close-on-exec, so gnuplot and the exports' children do not hold it */
	t->f = fopen(path, "we");
	if (!t->f) {
		snprintf(err, size, "VBIX_TUI_TRACE: cannot write %s: %s", path, strerror(errno));
		return -1;
	}
	setvbuf(t->f, NULL, _IOLBF, 0);
	return 0;
}

/* One event (see trace.h). */
void tui_trace_event(tui_trace *t, double ms, const char *event, int serial, const char *fmt, ...)
{
	if (!t->f)
		return;
	char line[512];
	int n = snprintf(line, sizeof line, "%.3f %s %d", ms, event, serial);
	if (fmt && fmt[0] && n > 0 && n < (int)sizeof line - 1) {
		line[n++] = ' ';
		va_list ap;
		va_start(ap, fmt);
		vsnprintf(line + n, sizeof line - (size_t)n, fmt, ap);
		va_end(ap);
	}
	/* one line whatever the fields hold */
	for (char *p = line; *p; p++)
		if (*p == '\n' || *p == '\r')
			*p = ' ';
	fprintf(t->f, "%s\n", line);
}

/* The thread's CPU time (see trace.h). */
double tui_trace_cpu_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
	return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

/* The start event (see trace.h). */
void tui_trace_start(tui_trace *t, double ms, int serial, int cols, int lines, const char *preset)
{
	if (!t->f)
		return;
	struct timespec ts;
	clock_gettime(CLOCK_REALTIME, &ts);
	tui_trace_event(t, ms, "start", serial, "cols=%d lines=%d realtime_ms=%.3f preset=%s", cols, lines,
			ts.tv_sec * 1e3 + ts.tv_nsec / 1e6, preset);
}

/* Ends the trace (see trace.h). */
void tui_trace_close(tui_trace *t, double ms)
{
	if (!t->f)
		return;
	tui_trace_event(t, ms, "end", 0, NULL);
	fclose(t->f);
	t->f = NULL;
}
