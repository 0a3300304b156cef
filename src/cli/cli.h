/* The command line front-end: shared option handling and the subcommands.
 * Each cmd_* takes the arguments after the subcommand name and returns a
 * process exit code (see enum vbix_exit). One file per command family:
 * cli_modes.c (modes, tune), cli_run.c, cli_sweep.c, cli_merge.c, cli_stats.c,
 * cli_params.c, cli_plot.c, cli_script.c; cli.c holds what they share. */
#ifndef VBIX_CLI_H
#define VBIX_CLI_H

#include <stdio.h>

#include "outfile.h"
#include "plot.h"
#include "vbix.h"

/* Exit codes, documented in --help and the README. */
enum vbix_exit {
	VBIX_EXIT_OK = 0,
	VBIX_EXIT_USAGE = 1,   /* unknown command or option, missing argument */
	VBIX_EXIT_INPUT = 2,   /* a parameter, preset or value is invalid */
	VBIX_EXIT_NUMERIC = 3, /* the numerics failed */
	VBIX_EXIT_GNUPLOT = 4, /* a plot was asked for and gnuplot is missing or failed */
	VBIX_EXIT_SCRIPT = 5,  /* a Lua scenario raised an error */
	VBIX_EXIT_IO = 6,      /* a file (or standard output) could not be written */
	VBIX_EXIT_PIPE = 141   /* standard output is a closed pipe (128 + SIGPIPE), quietly */
};

/* Maps an engine status to an exit code. */
int cli_exit_for(vbix_status code);

/* Prints "vbix CMD: MESSAGE" and returns the exit code of err->code. */
int cli_error(const char *cmd, const vbix_error *err);

/* A parsed case: the preset named (or NULL for the default) with the
 * --set overrides applied in order. */
typedef struct {
	vbix_params params;
	const char *preset; /* as given, or NULL */
} cli_case;

/* Handles the common arguments of every model command: an optional first
 * positional PRESET and any number of `--set KEY=VALUE` (also `--set=K=V`
 * and `-s K=V`). Arguments it does not know are left in rest[] (in order)
 * for the command (rest must hold argc entries); *nrest is their count.
 * Prints a one-line error to stderr and returns an exit code != 0 on
 * failure. */
int cli_parse_case(int argc, char **argv, cli_case *c, char **rest, int *nrest);

/* Applies one "KEY=VALUE" override to p; errors name the key, the value and
 * the allowed range, and suggest the nearest key for an unknown one. */
int cli_apply_set(vbix_params *p, const char *assignment, vbix_error *err);

/* Prints usage(stdout) and returns 1 if argv holds --help or -h. */
int cli_wants_help(int argc, char **argv, void (*usage)(FILE *));

/* The start of every model command: prints usage(stdout) and returns -1 for
 * --help/-h; otherwise runs cli_parse_case with a fresh *rest (the caller
 * frees it) and returns its exit code (0 = go on). */
int cli_case_or_help(int argc, char **argv, void (*usage)(FILE *), cli_case *c, char ***rest, int *nrest);

/* One option of a command: a flag (value NULL: *flag = 1), an option with a
 * value (*value = the argument, the last one wins), or a repeatable option
 * with a value (each, called once per occurrence; returns an exit code). */
typedef struct {
	const char *name;  /* "--csv" */
	const char *alias; /* "-o", or NULL */
	int *flag;
	const char **value;
	int (*each)(void *ctx, const char *value);
	const char *needs; /* what the value is, for "--csv needs a FILE" */
} cli_option;

/* Parses the arguments rest[0..nrest) of command cmd against opts[0..nopts);
 * an unknown argument or a missing value is reported on stderr (exit 1). */
int cli_options(const char *cmd, const cli_option *opts, int nopts, char **rest, int nrest, void *ctx);

/* Builds the model of a command's case; prints the error or the warning. */
int cli_build(const char *cmd, const cli_case *c, vbix_model **m);

/* A column of a text table: field `name` of the table's schema printed with
 * printf format fmt (a double; INT and BOOL fields print as integers). The
 * heading is the field's label and unit, from the schema. */
typedef struct {
	const char *name;
	const char *fmt;
} cli_column;

/* Prints a text table to stdout: the headings, then one line per record
 * at(ctx, i), i = 0 .. nrows-1, each column as wide as its heading or its
 * widest value. index names an extra first column holding 1, 2, ... (NULL
 * for none). */
void cli_table(const vbix_schema *s, const cli_column *cols, int ncols, const char *index,
	       const void *(*at)(const void *ctx, int i), const void *ctx, int nrows);

/* Reports a failed write of `name` (outfile names, "-" for stdout): for a
 * closed pipe (EPIPE) returns 141 without a message, otherwise prints
 * "vbix CMD: MESSAGE" (err from outfile, or strerror(e)) and returns 6. */
int cli_write_failed(const char *cmd, const char *name, int e, const vbix_error *err);

/* Commits o (see outfile_commit) and reports a failure: 0, 6 or 141. */
int cli_commit(const char *cmd, outfile *o);

/* Opens path (see outfile_open) and reports a failure: 0 or 6. */
int cli_open(const char *cmd, outfile *o, const char *path);

/* Reserves path for another program to write (see outfile_reserve) and
 * reports a failure: 0 or 6. */
int cli_open_reserved(const char *cmd, outfile *o, const char *path);

/* Checks stdout after a command (fflush, ferror) and closes it: rc, or 6
 * (message naming "standard output") or 141 (closed pipe, quietly) when
 * the output was lost. Called once at the end of main. */
int cli_finish_stdout(int rc);

/* Draws spec into out (.png, .svg, .pdf or .txt; size "WxH" or NULL)
 * through gnuplot as `vbix plot` does, messages under "vbix CMD"; returns
 * an exit code (0, 1, 4 or 6). */
int cli_plot_file(const char *cmd, const plot_spec *spec, const char *out, const char *size);

int cmd_modes(int argc, char **argv);  /* cli_modes.c */
int cmd_road(int argc, char **argv);   /* cli_road.c */
int cmd_tune(int argc, char **argv);   /* cli_modes.c */
int cmd_run(int argc, char **argv);    /* cli_run.c */
int cmd_sweep(int argc, char **argv);  /* cli_sweep.c */
int cmd_stats(int argc, char **argv);  /* cli_stats.c */
int cmd_params(int argc, char **argv); /* cli_params.c */
int cmd_plot(int argc, char **argv);   /* cli_plot.c */
int cmd_script(int argc, char **argv); /* cli_script.c */
int cmd_merge(int argc, char **argv);  /* cli_merge.c */
int cmd_driveby(int argc, char **argv); /* cli_driveby.c */
int cmd_frf(int argc, char **argv);     /* cli_frf.c */
int cmd_design(int argc, char **argv); /* cli_design.c */

/* Reduces sweep rows over the axis `over` (NULL = road.seed) and writes the
 * statistics to path (CSV, or JSON when json) for command cmd; reports
 * failed rows on stderr. 0, or the exit code (2 when rows failed, after
 * writing the statistics of the others). cli_stats.c. */
int cli_stats_write(const char *cmd, const char *path, int json, const vbix_sweep_axis *axes, int naxes,
		    const char *over, const vbix_sweep_row *rows, size_t nrows);

/* Writes a sweep's rows as `vbix sweep` does for command cmd: CSV to csv
 * (NULL: standard output), or JSON to standard output when json and not
 * csv, or with stats their statistics over `over` (cli_stats_write); then
 * reports failed points (exit 2). cli_sweep.c. */
int cli_sweep_output(const char *cmd, const vbix_params *base, const vbix_sweep_axis *axes, int naxes,
		     const vbix_sweep_row *rows, size_t nrows, const char *csv, int json, int stats,
		     const char *over);

/* Prints the top-level help to f. */
void cli_usage(FILE *f);

#endif
