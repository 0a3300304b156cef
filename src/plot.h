/* A plot described as data, independent of how it is drawn (gnuplot or a
 * plain curses fallback). */
#ifndef VBIX_PLOT_H
#define VBIX_PLOT_H

#include <stddef.h>

#define PLOT_MAX_SERIES 16

typedef struct {
	char title[64];   /* legend entry */
	size_t n;
	const double *x;  /* not owned */
	const double *y;  /* not owned */
	size_t stride;    /* distance between consecutive values (1 = contiguous) */
} plot_series;

typedef struct {
	char title[128];
	char xlabel[64];  /* with unit, e.g. "time (s)" */
	char ylabel[64];  /* with unit */
	int nseries;
	plot_series series[PLOT_MAX_SERIES];
} plot_spec;

#endif
