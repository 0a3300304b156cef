/* `vbix merge FILE...`: the shard files of one sweep (`vbix sweep --jsonl`
 * or --resume, sweep_jsonl.h) into what `vbix sweep` would have written on
 * one machine: the same CSV, JSON or statistics, byte for byte. Refuses
 * files of different sweeps (their spec hashes) and a grid index missing or
 * present twice, naming them. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sweep_jsonl.h"

#define MAX_LISTED 20 /* duplicates named one by one; missing ranges listed */

typedef struct {
	char **files;
	int nfiles, file;     /* the file being read */
	sweep_jsonl_spec ref; /* the first file's header: the sweep (once it is read) */
	char hash[17];        /* its spec hash, known from its first line on */
	size_t nrows;         /* grid rows */
	vbix_sweep_row *rows; /* nrows slots, by grid index */
	long *line;           /* where each index was first seen: line, 0 = not yet */
	int *in_file;         /* ... and in which file */
	size_t nduplicates;
} merge_state;

/* Sizes the grid after the first file's header, or refuses the header of a
 * later file that is not of the same sweep. */
static int check_sweep(merge_state *m, const sweep_jsonl_spec *spec, vbix_error *err)
{
	if (m->rows)
		return strcmp(spec->hash, m->hash)
			       ? vbix_fail(err, VBIX_EINPUT,
					   "%s is another sweep than %s (spec %s, not %s): its parameters, axes, "
					   "road file or vbix version differ",
					   m->files[m->file], m->files[0], spec->hash, m->hash)
			       : VBIX_OK;
	memcpy(m->hash, spec->hash, sizeof m->hash);
	m->nrows = spec->rows;
	m->rows = calloc(m->nrows, sizeof *m->rows);
	m->line = calloc(m->nrows, sizeof *m->line);
	m->in_file = calloc(m->nrows, sizeof *m->in_file);
	if (!m->rows || !m->line || !m->in_file)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory for %zu rows", m->nrows);
	return VBIX_OK;
}

static int merge_row(void *ctx, const sweep_jsonl_spec *spec, const vbix_sweep_row *row, long line, vbix_error *err)
{
	merge_state *m = ctx;
	int rc = check_sweep(m, spec, err);
	if (rc)
		return rc;
	size_t i = row->index;
	if (m->line[i]) {
		if (m->nduplicates++ < MAX_LISTED)
			fprintf(stderr, "vbix merge: grid index %zu twice: %s:%ld and %s:%ld\n", i,
				m->files[m->in_file[i]], m->line[i], m->files[m->file], line);
		return VBIX_OK;
	}
	m->line[i] = line;
	m->in_file[i] = m->file;
	m->rows[i] = *row;
	return VBIX_OK;
}

/* Reads file m->file into m. */
static int merge_file(merge_state *m)
{
	const char *path = m->files[m->file];
	FILE *f = fopen(path, "r");
	if (!f) {
		fprintf(stderr, "vbix merge: cannot read %s: %s\n", path, strerror(errno));
		return VBIX_EXIT_INPUT;
	}
	sweep_jsonl_spec spec;
	vbix_error err;
	int rc = sweep_jsonl_read(f, path, &spec, merge_row, m, NULL, NULL, &err);
	fclose(f);
	if (!rc) /* a file without rows too must be of the same sweep */
		rc = check_sweep(m, &spec, &err);
	if (!rc && m->file == 0) {
		m->ref = spec; /* kept for the output: base and axes */
		memset(&spec, 0, sizeof spec);
	}
	sweep_jsonl_spec_free(&spec);
	return rc ? cli_error("merge", &err) : VBIX_EXIT_OK;
}

/* Names the grid indices no file had, as ranges ("3, 7, 9-12"). */
static int report_missing(const merge_state *m)
{
	size_t missing = 0, ranges = 0;
	char list[1024] = "";
	size_t used = 0;
	for (size_t i = 0; i < m->nrows; i++) {
		if (m->line[i])
			continue;
		size_t j = i;
		while (j + 1 < m->nrows && !m->line[j + 1])
			j++;
		missing += j - i + 1;
		if (ranges++ < MAX_LISTED && used < sizeof list)
			used += (size_t)snprintf(list + used, sizeof list - used, "%s%zu%s%.0zu",
						 ranges > 1 ? ", " : "", i, j > i ? "-" : "", j > i ? j : 0);
		i = j;
	}
	if (!missing)
		return 0;
	fprintf(stderr,
		"vbix merge: %zu of the %zu grid indices missing: %s%s (run their shards, or resume them "
		"with vbix sweep ... --resume FILE)\n",
		missing, m->nrows, list, ranges > MAX_LISTED ? ", ..." : "");
	return 1;
}

int cmd_merge(int argc, char **argv)
{
	if (cli_wants_help(argc, argv, cli_usage))
		return VBIX_EXIT_OK;
	merge_state m = {.nfiles = 0};
	int json = 0, stats = 0, rc = VBIX_EXIT_OK;
	const char *csv = NULL, *over = NULL;
	m.files = calloc((size_t)argc + 1, sizeof *m.files);
	if (!m.files) {
		fprintf(stderr, "vbix merge: out of memory\n");
		return VBIX_EXIT_NUMERIC;
	}
	for (int i = 0; i < argc && !rc; i++) {
		const char *a = argv[i];
		const char **value = !strcmp(a, "--csv") ? &csv : !strcmp(a, "--over") ? &over : NULL;
		if (!strcmp(a, "--json"))
			json = 1;
		else if (!strcmp(a, "--stats"))
			stats = 1;
		else if (value && i + 1 < argc)
			*value = argv[++i];
		else if (value) {
			fprintf(stderr, "vbix merge: %s needs %s\n", a,
				value == &csv ? "a FILE (- for standard output)"
					      : "a parameter KEY (the axis --stats reduces)");
			rc = VBIX_EXIT_USAGE;
		} else if (a[0] == '-' && a[1]) {
			fprintf(stderr, "vbix merge: unknown option '%s' (see vbix --help)\n", a);
			rc = VBIX_EXIT_USAGE;
		} else
			m.files[m.nfiles++] = argv[i];
	}
	if (!rc && !m.nfiles) {
		fprintf(stderr, "vbix merge: give the shard FILEs (written by vbix sweep --jsonl or --resume)\n");
		rc = VBIX_EXIT_USAGE;
	}
	if (!rc && over && !stats) {
		fprintf(stderr, "vbix merge: --over %s goes with --stats\n", over);
		rc = VBIX_EXIT_USAGE;
	}
	for (m.file = 0; !rc && m.file < m.nfiles; m.file++)
		rc = merge_file(&m);
	if (!rc) {
		int missing = report_missing(&m);
		if (m.nduplicates > MAX_LISTED)
			fprintf(stderr, "vbix merge: ... %zu grid indices more than once in all\n", m.nduplicates);
		if (missing || m.nduplicates) {
			fprintf(stderr, "vbix merge: not merged: every grid index must be in exactly one file\n");
			rc = VBIX_EXIT_INPUT;
		}
	}
	if (!rc)
		rc = cli_sweep_output("merge", &m.ref.base, m.ref.axes, m.ref.naxes, m.rows, m.nrows, csv, json,
				      stats, over);
	free(m.rows);
	free(m.line);
	free(m.in_file);
	free(m.files);
	sweep_jsonl_spec_free(&m.ref);
	return rc;
}
