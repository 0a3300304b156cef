/* Sweep shard files: JSON Lines that `vbix sweep --jsonl/--resume` write a
 * row at a time and `vbix merge` reads back. Front-end code (does I/O).
 *
 * Line 1, the header:
 *   {"format": "vbix-sweep-jsonl 1", "spec": HASH, "rows": GRID_ROWS,
 *    "shard": [K, N], "definition": DEFINITION}
 * DEFINITION is {"vbix": VERSION, "base": {every parameter}, "axes":
 * [{"key": KEY, "values": [...]}, ...]} plus, when road.file is set,
 * "road_file": {"bytes": B, "fnv1a64": HEX} (null when it cannot be read):
 * everything a row's result depends on. HASH is the FNV-1a 64-bit hash of
 * DEFINITION's bytes as written, 16 lowercase hex digits.
 * Every other line is one row, in the order the rows finished:
 *   {"index": I, "spec": HASH, KEY: VALUE..., "cases": {...},
 *    "control_pct": {...} or null}
 * or, for a point that failed, {"index": I, "spec": HASH, KEY: VALUE...,
 * "status": CODE, "error": MESSAGE}. "cases" and "control_pct" are those of
 * `vbix sweep --json`; every number is written so that it reads back bit for
 * bit (report_number_full), so a merge writes what a single sweep would.
 * A shard holds the grid rows I with I % N == K. */
#ifndef VBIX_SWEEP_JSONL_H
#define VBIX_SWEEP_JSONL_H

#include <stdio.h>

#include "vbix.h"

#define SWEEP_JSONL_FORMAT "vbix-sweep-jsonl 1"

/* What a shard file's header says. */
typedef struct {
	vbix_params base;
	vbix_sweep_axis axes[VBIX_SWEEP_MAX_AXES]; /* values owned: sweep_jsonl_spec_free */
	int naxes;
	size_t rows;             /* of the whole grid */
	size_t shard_k, shard_n; /* this file holds rows I with I % shard_n == shard_k */
	int road_file_state;     /* 0: road.file is ""; 1: read (bytes, fnv); -1: unreadable */
	long long road_file_bytes;
	char road_file_fnv[17];
	char *definition; /* DEFINITION as written (hashed) */
	char hash[17];    /* FNV-1a 64 of definition, hex */
} sweep_jsonl_spec;

/* FNV-1a 64-bit hash of n bytes. */
unsigned long long sweep_jsonl_fnv1a64(const void *data, size_t n);

/* The spec of a sweep of base over the axes (copied), shard k of n (n >= 1,
 * k < n); reads road.file, if set, for its hash. Free with
 * sweep_jsonl_spec_free. err: VBIX_EINPUT (bad axes) or VBIX_ENOMEM. */
int sweep_jsonl_spec_make(sweep_jsonl_spec *s, const vbix_params *base, const vbix_sweep_axis *axes, int naxes,
			  size_t k, size_t n, vbix_error *err);

/* Releases what the spec owns (harmless twice, and after a failed make or read). */
void sweep_jsonl_spec_free(sweep_jsonl_spec *s);

/* Writes the header line. 0, or -1 when f is in error. */
int sweep_jsonl_write_header(FILE *f, const sweep_jsonl_spec *s);

/* Writes the line of one row (row->index and row->values as the grid has
 * them). 0, or -1 when f is in error. */
int sweep_jsonl_write_row(FILE *f, const sweep_jsonl_spec *s, const vbix_sweep_row *row);

/* Called for each row read, with the file's header and the row's 1-based
 * line number; returns a status and fills err to stop the reading. */
typedef int (*sweep_jsonl_row_fn)(void *ctx, const sweep_jsonl_spec *spec, const vbix_sweep_row *row, long line,
				  vbix_error *err);

/* Reads the shard file f (named name in messages): the header into *spec
 * (free it with sweep_jsonl_spec_free, whatever the result), then each row,
 * checked (index in the grid and in the shard, the header's hash, values
 * and results that write back to the very same line), to fn. A last line
 * without its newline (the run was killed while writing it) is an error,
 * or with truncated non-NULL it is left out and *truncated is its 1-based
 * line number (0 if none). *good_bytes (may be NULL) is the length of the
 * complete lines read. An empty file, or one whose only line is truncated,
 * gives *spec with rows == 0 when truncated is non-NULL (nothing usable),
 * else an error. Errors (VBIX_EINPUT) name the file and the line. */
int sweep_jsonl_read(FILE *f, const char *name, sweep_jsonl_spec *spec, sweep_jsonl_row_fn fn, void *ctx,
		     long *truncated, long long *good_bytes, vbix_error *err);

#endif
