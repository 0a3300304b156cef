/* The explorer's latency trace (trace.c), read by bench/explorer_latency.sh.
 * With VBIX_TUI_TRACE=FILE set, one line per event, CLOCK_MONOTONIC
 * milliseconds first:
 *
 *     MS EVENT SERIAL [KEY=VALUE ...]
 *
 * SERIAL is the case (tui_app.serial) the event is about. Events:
 *   start     the first frame's cols, lines; realtime_ms (CLOCK_REALTIME at
 *             the same moment, to set a script's wall-clock stamps beside
 *             these); preset (the rest of the line)
 *   key       a key read (getch returned) that changed the case; ch: its code
 *   accepted  that key handled: the model built (build_ms) and, unless bg=1
 *             (the run went to a worker), the run computed on the UI thread
 *             (run_ms: model and run); cpu_ms: the UI thread's CPU time in
 *             it; what: the parameter
 *   run       a background run's results taken by the loop; worker_ms,
 *             late_ms (since the worker finished)
 *   numbers   the frame that first shows the case's results (the peaks
 *             without and with the TMD, control %) refreshed to the terminal;
 *             draw_ms, refresh_ms: that frame's ui_draw and curses refresh,
 *             frame_cpu_ms: the UI thread's CPU time in both
 *   plot, envelope, sweep
 *             the first frame with the plot pane drawn for the case (time
 *             plot, envelope view, sweep view; envelope: worker_ms), or
 *             for the case in a view it had not been drawn in
 *   seeds     the first frame with the case's seed average (n, worker_ms)
 *   end       the explorer is leaving
 * Off (the default) each event site costs a pointer test. */
#ifndef VBIX_TUI_TRACE_H
#define VBIX_TUI_TRACE_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
	FILE *f; /* NULL: off */
	/* the last case each frame event was written for */
	int numbers, plot, seeds;
	int plot_view; /* and the view of that plot */
} tui_trace;

/* Opens the trace named by VBIX_TUI_TRACE (nothing when it is unset or
 * empty). Returns 0, or -1 with a message. */
int tui_trace_open(tui_trace *t, char *err, size_t size);

/* The calling thread's CPU time, ms (CLOCK_THREAD_CPUTIME_ID): beside
 * the wall time it tells the work from the waits for a core. */
double tui_trace_cpu_ms(void);

/* Writes the start event: the screen's size, the preset and the realtime
 * clock at ms (so a script's own wall-clock stamps can be set beside it). */
void tui_trace_start(tui_trace *t, double ms, int serial, int cols, int lines, const char *preset);

/* Writes "MS EVENT SERIAL" and fmt's fields, when the trace is on. */
void tui_trace_event(tui_trace *t, double ms, const char *event, int serial, const char *fmt, ...)
	__attribute__((format(printf, 5, 6)));

/* Writes end and closes the trace (idempotent). */
void tui_trace_close(tui_trace *t, double ms);

#endif
