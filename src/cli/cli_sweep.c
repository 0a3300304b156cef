/* `vbix sweep`: the case over a grid of parameter values (--vary), as CSV
 * (standard output or --csv FILE) or JSON; with --stats, the statistics over
 * one axis instead of the rows (cli_stats.c); with --jsonl or --resume, a
 * shard of the grid (--shard K/N, or Slurm's array task) as JSON Lines, a
 * row at a time, for `vbix merge` (cli_merge.c). */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "report.h"
#include "sweep_jsonl.h"

/* The sweep being parsed. */
typedef struct {
	cli_case c;
	vbix_sweep_axis axes[VBIX_SWEEP_MAX_AXES];
	int naxes;
	int jobs;
} sweep_args;

static int opt_jobs(void *ctx, const char *v)
{
	sweep_args *s = ctx;
	char *end;
	long j = strtol(v, &end, 10);
	if (end == v || *end || j < 1 || j > 256) {
		fprintf(stderr, "vbix sweep: --jobs %s: allowed 1..256\n", v);
		return VBIX_EXIT_USAGE;
	}
	s->jobs = (int)j;
	return VBIX_EXIT_OK;
}

static int opt_vary(void *ctx, const char *v)
{
	sweep_args *s = ctx;
	const char *eq = strchr(v, '=');
	char key[48];
	vbix_error err;
	if (!eq || eq == v || (size_t)(eq - v) >= sizeof key) {
		fprintf(stderr, "vbix sweep: --vary '%s': expected KEY=START:STOP:STEP or KEY=V1,V2,...\n", v);
		return VBIX_EXIT_USAGE;
	}
	if (s->naxes == VBIX_SWEEP_MAX_AXES) {
		fprintf(stderr, "vbix sweep: at most %d --vary\n", VBIX_SWEEP_MAX_AXES);
		return VBIX_EXIT_USAGE;
	}
	memcpy(key, v, (size_t)(eq - v));
	key[eq - v] = '\0';
	if (vbix_sweep_axis_parse(key, eq + 1, s->c.params.L, &s->axes[s->naxes], &err)) {
		/* say which option it was: the engine's message names the key (and
		 * the value) or not; older engines said "--vary" themselves */
		if (!strncmp(err.msg, "--vary", 6))
			fprintf(stderr, "vbix sweep: %s\n", err.msg);
		else if (!strncmp(err.msg, key, strlen(key)))
			fprintf(stderr, "vbix sweep: --vary %s\n", err.msg);
		else
			fprintf(stderr, "vbix sweep: --vary %s: %s\n", v, err.msg);
		return cli_exit_for(err.code);
	}
	s->naxes++;
	return VBIX_EXIT_OK;
}

static int shard_parse(const char *cmd, const char *text, size_t *k, size_t *n)
{
	char *end;
	errno = 0;
	long long kk = text[0] >= '0' && text[0] <= '9' ? strtoll(text, &end, 10) : -1;
	long long nn = kk >= 0 && *end == '/' && end[1] >= '0' && end[1] <= '9' ? strtoll(end + 1, &end, 10) : -1;
	if (kk < 0 || nn < 0 || *end || errno) {
		fprintf(stderr,
			"vbix %s: --shard '%s': expected K/N, two integers with 0 <= K < N <= %d (rows K, K+N, "
			"K+2N, ...)\n",
			cmd, text, VBIX_SWEEP_MAX_ROWS);
		return VBIX_EXIT_USAGE;
	}
	if (nn < 1 || nn > VBIX_SWEEP_MAX_ROWS) {
		fprintf(stderr, "vbix %s: --shard %s: N must be 1..%d (the number of shards)\n", cmd, text,
			VBIX_SWEEP_MAX_ROWS);
		return VBIX_EXIT_USAGE;
	}
	if (kk >= nn) {
		fprintf(stderr, "vbix %s: --shard %s: K must be 0..%lld (K/N counts from 0: shard K of N)\n", cmd,
			text, nn - 1);
		return VBIX_EXIT_USAGE;
	}
	*k = (size_t)kk;
	*n = (size_t)nn;
	return VBIX_EXIT_OK;
}

/* A non-negative integer from the environment: 1 (set), 0 (unset) or -1 (not one). */
static int env_count(const char *name, long long *v)
{
	const char *t = getenv(name);
	if (!t || !*t)
		return 0;
	char *end;
	errno = 0;
	*v = strtoll(t, &end, 10);
	return *end || errno || *v < 0 || t[0] < '0' || t[0] > '9' ? -1 : 1;
}

/* The shard of a Slurm array task: K = (SLURM_ARRAY_TASK_ID -
 * SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP of N =
 * SLURM_ARRAY_TASK_COUNT, so --array=0-3, 1-4 and 0-30:10 all give shards
 * 0/4 .. 3/4. Outside an array job, *k and *n are left as they are. */
static int shard_from_slurm(size_t *k, size_t *n)
{
	long long id, min = 0, step = 1, count = 0;
	int has_id = env_count("SLURM_ARRAY_TASK_ID", &id);
	if (has_id == 0)
		return VBIX_EXIT_OK;
	int has_count = env_count("SLURM_ARRAY_TASK_COUNT", &count),
	    has_min = env_count("SLURM_ARRAY_TASK_MIN", &min), has_step = env_count("SLURM_ARRAY_TASK_STEP", &step);
	if (has_id < 0 || has_count <= 0 || has_min < 0 || has_step < 0 || step < 1 || count < 1 ||
	    count > VBIX_SWEEP_MAX_ROWS || id < min || (id - min) % step || (id - min) / step >= count) {
		const char *v[4] = {getenv("SLURM_ARRAY_TASK_ID"), getenv("SLURM_ARRAY_TASK_MIN"),
				    getenv("SLURM_ARRAY_TASK_STEP"), getenv("SLURM_ARRAY_TASK_COUNT")};
		fprintf(stderr,
			"vbix sweep: SLURM_ARRAY_TASK_ID=%s, SLURM_ARRAY_TASK_MIN=%s, SLURM_ARRAY_TASK_STEP=%s, "
			"SLURM_ARRAY_TASK_COUNT=%s: not shard K of N with K = (ID - MIN) / STEP in 0..COUNT-1; "
			"submit an evenly spaced --array (such as --array=0-3) or give --shard K/N\n",
			v[0], v[1] ? v[1] : "(unset)", v[2] ? v[2] : "(unset)", v[3] ? v[3] : "(unset)");
		return VBIX_EXIT_USAGE;
	}
	*k = (size_t)((id - min) / step);
	*n = (size_t)count;
	return VBIX_EXIT_OK;
}

/* The shard file being written. */
typedef struct {
	outfile o;
	const sweep_jsonl_spec *spec;
	int e; /* errno of a failed write */
	vbix_error werr;
	size_t run, failed;
} shard_out;

/* vbix_sweep_row_done: each row to the file as it finishes, flushed. */
static int shard_row(void *ctx, const vbix_sweep_row *row)
{
	shard_out *w = ctx;
	sweep_jsonl_write_row(w->o.f, w->spec, row);
	w->e = outfile_flush(&w->o, &w->werr);
	w->run++;
	w->failed += row->status != VBIX_OK;
	return w->e != 0;
}

/* What --resume found in its file. */
typedef struct {
	long *line;    /* per grid index: the line that holds it, 0 = none */
	size_t nslots; /* grid rows of this sweep */
	size_t nrows, nfailed;
	const char *path;
} resume_seen;

static int resume_row(void *ctx, const sweep_jsonl_spec *spec, const vbix_sweep_row *row, long line,
		      vbix_error *err)
{
	resume_seen *r = ctx;
	if (spec->rows != r->nslots) /* another grid: refused after the reading */
		return VBIX_OK;
	if (r->line[row->index])
		return vbix_fail(err, VBIX_EINPUT, "%s:%ld: grid index %zu again (first on line %ld)", r->path,
				 line, row->index, r->line[row->index]);
	r->line[row->index] = line;
	r->nrows++;
	r->nfailed += row->status != VBIX_OK;
	return VBIX_OK;
}

/* Reads the file --resume names: the rows it has (in seen->line) and the
 * length of its complete lines (*keep; -1 when it must be started afresh:
 * missing, empty or without a whole header). */
static int resume_read(const char *path, const sweep_jsonl_spec *want, resume_seen *seen, long long *keep)
{
	*keep = -1;
	FILE *f = fopen(path, "r");
	if (!f && errno == ENOENT)
		return VBIX_EXIT_OK;
	struct stat st;
	if (!f || fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) {
		fprintf(stderr, "vbix sweep: --resume %s: %s\n", path, f ? "not a regular file" : strerror(errno));
		if (f)
			fclose(f);
		return VBIX_EXIT_INPUT;
	}
	sweep_jsonl_spec got;
	vbix_error err;
	long truncated;
	long long good;
	seen->path = path;
	int rc = sweep_jsonl_read(f, path, &got, resume_row, seen, &truncated, &good, &err);
	fclose(f);
	if (rc) {
		fprintf(stderr, "vbix sweep: --resume: %s\n", err.msg);
		rc = cli_exit_for(err.code);
	} else if (got.rows && strcmp(got.hash, want->hash)) {
		fprintf(stderr,
			"vbix sweep: --resume %s: the file holds another sweep (spec %s; this one is %s): other "
			"parameters, axes, road file or vbix version; give another FILE\n",
			path, got.hash, want->hash);
		rc = VBIX_EXIT_INPUT;
	} else if (got.rows && (got.shard_k != want->shard_k || got.shard_n != want->shard_n)) {
		fprintf(stderr, "vbix sweep: --resume %s: the file holds shard %zu/%zu, this is shard %zu/%zu\n",
			path, got.shard_k, got.shard_n, want->shard_k, want->shard_n);
		rc = VBIX_EXIT_INPUT;
	} else if (got.rows) {
		*keep = good;
	}
	if (!rc && truncated)
		fprintf(stderr, "vbix sweep: --resume %s: line %ld was cut short (a stopped run): dropped, %s\n",
			path, truncated, truncated == 1 ? "the file starts again" : "its row runs again");
	sweep_jsonl_spec_free(&got);
	return rc;
}

/* --jsonl PATH (resume 0) or --resume PATH: the rows of shard k/n not
 * already in the file, appended as they finish. */
static int sweep_shard(sweep_args *s, const char *path, int resume, size_t k, size_t n)
{
	sweep_jsonl_spec spec;
	vbix_error err;
	if (sweep_jsonl_spec_make(&spec, &s->c.params, s->axes, s->naxes, k, n, &err)) {
		fprintf(stderr, "vbix sweep: %s\n", err.msg);
		return cli_exit_for(err.code);
	}
	resume_seen seen = {.line = NULL};
	long long keep = -1;
	size_t *todo = malloc(sizeof *todo * (spec.rows / n + 1));
	seen.line = calloc(spec.rows, sizeof *seen.line);
	seen.nslots = spec.rows;
	int rc = todo && seen.line ? VBIX_EXIT_OK
				   : (fprintf(stderr, "vbix sweep: out of memory\n"), VBIX_EXIT_NUMERIC);
	if (!rc && resume)
		rc = resume_read(path, &spec, &seen, &keep);
	size_t ntodo = 0;
	for (size_t i = k; !rc && i < spec.rows; i += n)
		if (!seen.line[i])
			todo[ntodo++] = i;
	shard_out w = {.spec = &spec};
	if (!rc) {
		int e = outfile_open_inplace(&w.o, path, keep, &err);
		if (e)
			rc = cli_write_failed("sweep", path, e, &err);
	}
	if (!rc && keep < 0) {
		sweep_jsonl_write_header(w.o.f, &spec);
		if ((w.e = outfile_flush(&w.o, &w.werr)))
			rc = cli_write_failed("sweep", path, w.e, &w.werr);
	}
	if (!rc) {
		vbix_sweep_opts opts = {.jobs = s->jobs,
					.index = todo,
					.nindex = ntodo,
					.row_done = shard_row,
					.ctx = &w};
		if (vbix_sweep_run(&s->c.params, s->axes, s->naxes, &opts, NULL, NULL, &err))
			rc = w.e ? cli_write_failed("sweep", path, w.e, &w.werr) : cli_error("sweep", &err);
	}
	if (w.o.f && !rc)
		rc = cli_commit("sweep", &w.o);
	else if (w.o.f)
		outfile_abort(&w.o);
	size_t failed = w.failed + seen.nfailed, total = w.run + seen.nrows;
	if (!rc && failed) {
		fprintf(stderr, "vbix sweep: %zu of the %zu rows of shard %zu/%zu failed (see their error field)\n",
			failed, total, k, n);
		rc = VBIX_EXIT_INPUT;
	}
	free(todo);
	free(seen.line);
	sweep_jsonl_spec_free(&spec);
	return rc;
}

/* Writes the rows to path (CSV, or JSON when json and path is "-"). */
static int write_rows(const char *cmd, const vbix_params *base, const vbix_sweep_axis *axes, int naxes,
		      const char *path, int json, const vbix_sweep_row *rows, size_t nrows)
{
	outfile o;
	int rc = cli_open(cmd, &o, path);
	if (rc)
		return rc;
	if (json)
		report_sweep_json(o.f, base, axes, naxes, rows, nrows);
	else
		report_sweep_csv(o.f, axes, naxes, rows, nrows);
	return cli_commit(cmd, &o);
}

int cli_sweep_output(const char *cmd, const vbix_params *base, const vbix_sweep_axis *axes, int naxes,
		     const vbix_sweep_row *rows, size_t nrows, const char *csv, int json, int stats,
		     const char *over)
{
	if (stats)
		return cli_stats_write(cmd, csv ? csv : "-", json && !csv, axes, naxes, over, rows, nrows);
	int rc = write_rows(cmd, base, axes, naxes, csv ? csv : "-", json && !csv, rows, nrows);
	size_t failed = 0;
	for (size_t r = 0; r < nrows; r++)
		failed += rows[r].status != VBIX_OK;
	if (!rc && failed) {
		fprintf(stderr, "vbix %s: %zu of %zu points failed (see their error field)\n", cmd, failed, nrows);
		rc = VBIX_EXIT_INPUT;
	}
	return rc;
}

static int sweep_go(sweep_args *s, const char *csv, int json, int stats, const char *over)
{
	vbix_sweep_row *rows = NULL;
	size_t nrows = 0;
	vbix_error err;
	if (vbix_sweep(&s->c.params, s->axes, s->naxes, s->jobs, NULL, NULL, &rows, &nrows, &err)) {
		fprintf(stderr, "vbix sweep: %s\n", err.msg);
		return cli_exit_for(err.code);
	}
	int rc = cli_sweep_output("sweep", &s->c.params, s->axes, s->naxes, rows, nrows, csv, json, stats, over);
	free(rows);
	return rc;
}

int cmd_sweep(int argc, char **argv)
{
	sweep_args s = {.naxes = 0, .jobs = 0};
	char **rest;
	int nrest, json = 0, stats = 0;
	const char *csv = NULL, *over = NULL, *jsonl = NULL, *resume = NULL, *shard = NULL;
	int rc = cli_case_or_help(argc, argv, cli_usage, &s.c, &rest, &nrest);
	if (rc)
		return rc < 0 ? VBIX_EXIT_OK : rc;
	const cli_option opts[] = {
		{.name = "--json", .flag = &json},
		{.name = "--csv", .value = &csv, .needs = "a FILE (- for standard output)"},
		{.name = "--jobs", .each = opt_jobs, .needs = "a value"},
		{.name = "--vary", .each = opt_vary, .needs = "a value"},
		{.name = "--stats", .flag = &stats},
		{.name = "--over", .value = &over, .needs = "a parameter KEY (the axis --stats reduces)"},
		{.name = "--jsonl", .value = &jsonl, .needs = "a FILE (- for standard output)"},
		{.name = "--resume", .value = &resume, .needs = "a FILE (a shard file to complete)"},
		{.name = "--shard", .value = &shard, .needs = "K/N (rows K, K+N, K+2N, ... of the grid)"},
	};
	rc = cli_options("sweep", opts, sizeof opts / sizeof opts[0], rest, nrest, &s);
	free(rest);
	if (!rc && !s.naxes) {
		fprintf(stderr, "vbix sweep: give at least one --vary KEY=START:STOP:STEP|V1,V2,...\n");
		rc = VBIX_EXIT_USAGE;
	}
	if (!rc && over && !stats) {
		fprintf(stderr, "vbix sweep: --over %s goes with --stats\n", over);
		rc = VBIX_EXIT_USAGE;
	}
	if (!rc && jsonl && resume) {
		fprintf(stderr,
			"vbix sweep: --jsonl %s and --resume %s: give one (--resume FILE appends to FILE)\n", jsonl,
			resume);
		rc = VBIX_EXIT_USAGE;
	}
	if (!rc && (jsonl || resume) && (json || csv || stats)) {
		fprintf(stderr,
			"vbix sweep: --%s writes a shard file; --json, --csv and --stats are for vbix merge "
			"(or a sweep without it)\n",
			jsonl ? "jsonl" : "resume");
		rc = VBIX_EXIT_USAGE;
	}
	if (!rc && shard && !jsonl && !resume) {
		fprintf(stderr,
			"vbix sweep: --shard %s goes with --jsonl FILE or --resume FILE (merged by vbix merge)\n",
			shard);
		rc = VBIX_EXIT_USAGE;
	}
	if (!rc && resume && !strcmp(outfile_label(resume), "standard output")) {
		fprintf(stderr, "vbix sweep: --resume %s: give a FILE (standard output cannot be read back)\n",
			resume);
		rc = VBIX_EXIT_USAGE;
	}
	size_t k = 0, n = 1;
	if (!rc && shard)
		rc = shard_parse("sweep", shard, &k, &n);
	else if (!rc && (jsonl || resume))
		rc = shard_from_slurm(&k, &n);
	if (!rc && (jsonl || resume))
		rc = sweep_shard(&s, jsonl ? jsonl : resume, resume != NULL, k, n);
	else if (!rc)
		rc = sweep_go(&s, csv, json, stats, over);
	for (int a = 0; a < s.naxes; a++)
		vbix_sweep_axis_free(&s.axes[a]);
	return rc;
}
