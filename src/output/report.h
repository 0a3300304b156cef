/* Writers for results: JSON, CSV and TSV, numbers always with '.' and
 * units in every header. Front-end code (does I/O), not engine. The int
 * writers return 0, or -1 when the stream is in error (ferror(f)) after
 * writing; the caller reports which file (see outfile.h). */
#ifndef VBIX_REPORT_H
#define VBIX_REPORT_H

#include <stdio.h>

#include "vbix.h"

/* {"modes": [...]} */
int report_modes_json(FILE *f, const vbix_model *m);
/* {"tmd": [...]} */
int report_tmd_json(FILE *f, const vbix_model *m);
/* The whole `run --json` object. */
int report_run_json(FILE *f, const vbix_model *m, const vbix_run_result *r);
/* The time histories as CSV (sep ',') or TSV (sep '\t'): one header line
 * "name (unit)", then rows. When both are given, the TMD case's columns
 * follow with a "_tmd" suffix. */
int report_history(FILE *f, const vbix_history *no_tmd, const vbix_history *tmd, char sep);
/* A PEAKS object. */
void report_peaks_json(FILE *f, const vbix_peaks *p);
/* The load-effect envelopes as CSV: the header "x (m),M_max (N m),M_min
 * (N m),V_max (N),V_min (N)", the same four with a "_tmd" suffix when tmd is
 * given, then one line per point. */
int report_envelope_csv(FILE *f, const vbix_envelope *no_tmd, const vbix_envelope *tmd);
/* {"rows": [...]} for a sweep. */
int report_sweep_json(FILE *f, const vbix_params *base, const vbix_sweep_axis *axes, int naxes,
		      const vbix_sweep_row *rows, size_t nrows);
/* A sweep as CSV: axis columns then peaks per case and control %. */
int report_sweep_csv(FILE *f, const vbix_sweep_axis *axes, int naxes, const vbix_sweep_row *rows, size_t nrows);
/* The fields of schema s in record rec as one JSON object on one line
 * (REAL, INT, BOOL and TEXT fields; no per-TMD arrays). */
void report_schema_object(FILE *f, const vbix_schema *s, const void *rec);

/* Prints s as a JSON string (quoted, escaped). */
void report_string(FILE *f, const char *s);
/* Prints value v of sweep axis a as JSON: the choice name for an enum, else the number. */
void report_axis_value(FILE *f, const vbix_sweep_axis *a, double v);
/* Prints a double as JSON (null for non-finite values), %.10g. */
void report_number(FILE *f, double v);
/* Prints [v0, v1, ...] of the n values v, each as report_number. */
void report_numbers(FILE *f, const double *v, size_t n);

/* For files read back (sweep shards, sweep_jsonl.h): every double so that
 * strtod gives it back bit for bit and report_number / the CSV writer print
 * it as they would the original. */
/* A double as %.17g; NaN is null ("-nan" with its sign bit set: the CSV
 * writer prints that sign), infinities "inf" and "-inf" (strings). */
void report_number_full(FILE *f, double v);
/* Every parameter of p as report_sweep_json's "base", on one line, numbers
 * as report_number_full. */
void report_params_full(FILE *f, const vbix_params *p);
/* A sweep row's `"cases": ...` value and its control % as report_sweep_json
 * writes them after the axis values: {"no_tmd": {..}, "tmd": {..}},
 * "control_pct": {..} (or null), on one line, numbers as report_number_full. */
void report_cases_full(FILE *f, const vbix_run_result *r);

#endif
