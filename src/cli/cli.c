/* What the commands share: case parsing (PRESET and --set), the option
 * table, building the model, text tables from the result schema, and the
 * reporting of write failures. */
#include "cli.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "preset.h"

int cli_exit_for(vbix_status code)
{
	switch (code) {
	case VBIX_OK:
		return VBIX_EXIT_OK;
	case VBIX_EINPUT:
		return VBIX_EXIT_INPUT;
	default:
		return VBIX_EXIT_NUMERIC;
	}
}

int cli_error(const char *cmd, const vbix_error *err)
{
	fprintf(stderr, "vbix %s: %s\n", cmd, err->msg);
	return cli_exit_for(err->code);
}

int cli_apply_set(vbix_params *p, const char *assignment, vbix_error *err)
{
	const char *eq = strchr(assignment, '=');
	if (!eq || eq == assignment)
		return vbix_fail(err, VBIX_EINPUT, "--set '%s': expected KEY=VALUE", assignment);
	char key[64];
	size_t len = (size_t)(eq - assignment);
	if (len >= sizeof key)
		return vbix_fail(err, VBIX_EINPUT, "--set: key too long");
	memcpy(key, assignment, len);
	key[len] = '\0';
	return vbix_param_set(p, key, eq + 1, err);
}

static const char *set_argument(int argc, char **argv, int *i)
{
	const char *a = argv[*i];
	if (!strncmp(a, "--set=", 6))
		return a + 6;
	if (!strcmp(a, "--set") || !strcmp(a, "-s"))
		return *i + 1 < argc ? argv[++*i] : NULL;
	return NULL;
}

int cli_parse_case(int argc, char **argv, cli_case *c, char **rest, int *nrest)
{
	vbix_error err;
	int i = 0;
	*nrest = 0;
	c->preset = NULL;
	if (argc > 0 && argv[0][0] != '-') {
		c->preset = argv[0];
		i = 1;
	}
	if (preset_load(c->preset ? c->preset : VBIX_DEFAULT_PRESET, &c->params, &err)) {
		fprintf(stderr, "vbix: %s\n", err.msg);
		return VBIX_EXIT_INPUT;
	}
	for (; i < argc; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "--set") || !strcmp(a, "-s") || !strncmp(a, "--set=", 6)) {
			const char *kv = set_argument(argc, argv, &i);
			if (!kv || !strchr(kv, '=') || kv[0] == '=') {
				fprintf(stderr, "vbix: --set '%s': expected KEY=VALUE\n", kv ? kv : "");
				return VBIX_EXIT_USAGE;
			}
			if (cli_apply_set(&c->params, kv, &err)) {
				fprintf(stderr, "vbix: %s\n", err.msg);
				return VBIX_EXIT_INPUT;
			}
			continue;
		}
		rest[(*nrest)++] = argv[i];
	}
	return VBIX_EXIT_OK;
}

int cli_wants_help(int argc, char **argv, void (*usage)(FILE *))
{
	for (int i = 0; i < argc; i++)
		if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
			usage(stdout);
			return 1;
		}
	return 0;
}

/* --help, or the case and the remaining arguments (see cli.h). */
int cli_case_or_help(int argc, char **argv, void (*usage)(FILE *), cli_case *c, char ***rest, int *nrest)
{
	*rest = NULL;
	*nrest = 0;
	if (cli_wants_help(argc, argv, usage))
		return -1;
	*rest = calloc((size_t)argc + 1, sizeof **rest);
	if (!*rest) {
		fprintf(stderr, "vbix: out of memory\n");
		return VBIX_EXIT_NUMERIC;
	}
	int rc = cli_parse_case(argc, argv, c, *rest, nrest);
	if (rc) {
		free(*rest);
		*rest = NULL;
	}
	return rc;
}

/* The option of opts that argument a names, or NULL. */
static const cli_option *find_option(const cli_option *opts, int nopts, const char *a)
{
	for (int k = 0; k < nopts; k++)
		if (!strcmp(a, opts[k].name) || (opts[k].alias && !strcmp(a, opts[k].alias)))
			return &opts[k];
	return NULL;
}

int cli_options(const char *cmd, const cli_option *opts, int nopts, char **rest, int nrest, void *ctx)
{
	for (int i = 0; i < nrest; i++) {
		const cli_option *o = find_option(opts, nopts, rest[i]);
		if (!o) {
			fprintf(stderr, "vbix %s: unknown option '%s' (see vbix %s --help)\n", cmd, rest[i], cmd);
			return VBIX_EXIT_USAGE;
		}
		if (o->flag) {
			*o->flag = 1;
			continue;
		}
		if (i + 1 >= nrest) {
			fprintf(stderr, "vbix %s: %s needs %s\n", cmd, rest[i], o->needs ? o->needs : "a value");
			return VBIX_EXIT_USAGE;
		}
		const char *v = rest[++i];
		if (o->value)
			*o->value = v;
		int rc = o->each ? o->each(ctx, v) : 0;
		if (rc)
			return rc;
	}
	return VBIX_EXIT_OK;
}

int cli_build(const char *cmd, const cli_case *c, vbix_model **m)
{
	vbix_error err;
	if (vbix_model_new(&c->params, m, &err))
		return cli_error(cmd, &err);
	if (vbix_model_warning(*m)[0])
		fprintf(stderr, "vbix %s: warning: %s\n", cmd, vbix_model_warning(*m));
	return VBIX_EXIT_OK;
}

/* "label (unit)", or the label alone for a dimensionless field. */
static void heading(const vbix_field *f, char *buf, size_t size)
{
	if (f->unit && f->unit[0])
		snprintf(buf, size, "%s (%s)", f->label, f->unit);
	else
		snprintf(buf, size, "%s", f->label);
}

/* Formats field f of rec with fmt into buf ("-" for an unknown field). */
static void cell(const vbix_field *f, const char *fmt, const void *rec, char *buf, size_t size)
{
	if (!f)
		snprintf(buf, size, "-");
	else if (f->type == VBIX_FIELD_INT || f->type == VBIX_FIELD_BOOL)
		snprintf(buf, size, "%d", (int)vbix_field_number(f, rec));
	else if (f->type == VBIX_FIELD_TEXT)
		snprintf(buf, size, "%s", vbix_field_text(f, rec));
	else
		snprintf(buf, size, fmt, vbix_field_number(f, rec));
}

void cli_table(const vbix_schema *s, const cli_column *cols, int ncols, const char *index,
	       const void *(*at)(const void *ctx, int i), const void *ctx, int nrows)
{
	enum { MAXCOLS = 16 };
	const vbix_field *fl[MAXCOLS];
	int width[MAXCOLS];
	char h[MAXCOLS][80], v[64];
	if (ncols > MAXCOLS)
		ncols = MAXCOLS;
	/* each column as wide as its heading or its widest value */
	for (int c = 0; c < ncols; c++) {
		fl[c] = vbix_schema_find(s, cols[c].name);
		if (fl[c])
			heading(fl[c], h[c], sizeof h[c]);
		else
			snprintf(h[c], sizeof h[c], "%s", cols[c].name);
		width[c] = (int)strlen(h[c]);
		for (int i = 0; i < nrows; i++) {
			cell(fl[c], cols[c].fmt, at(ctx, i), v, sizeof v);
			if ((int)strlen(v) > width[c])
				width[c] = (int)strlen(v);
		}
	}
	int iw = index ? (int)strlen(index) : 0;
	if (index)
		printf("%s", index);
	for (int c = 0; c < ncols; c++)
		printf("%s%*s", c || index ? "  " : "", width[c], h[c]);
	printf("\n");
	for (int i = 0; i < nrows; i++) {
		if (index)
			printf("%*d", iw, i + 1);
		for (int c = 0; c < ncols; c++) {
			cell(fl[c], cols[c].fmt, at(ctx, i), v, sizeof v);
			printf("%s%*s", c || index ? "  " : "", width[c], v);
		}
		printf("\n");
	}
}

/* Set once a command reported a failed write of stdout, so that main does
 * not report it a second time. */
static int stdout_reported;

int cli_write_failed(const char *cmd, const char *name, int e, const vbix_error *err)
{
	if (e == EPIPE)
		return VBIX_EXIT_PIPE;
	if (!name || !strcmp(outfile_label(name), "standard output"))
		stdout_reported = 1;
	if (err && err->msg[0])
		fprintf(stderr, "vbix %s: %s\n", cmd, err->msg);
	else
		fprintf(stderr, "vbix %s: cannot write %s: %s\n", cmd, outfile_label(name), strerror(e));
	return VBIX_EXIT_IO;
}

int cli_open(const char *cmd, outfile *o, const char *path)
{
	vbix_error err;
	int e = outfile_open(o, path, &err);
	return e ? cli_write_failed(cmd, path, e, &err) : VBIX_EXIT_OK;
}

int cli_open_reserved(const char *cmd, outfile *o, const char *path)
{
	vbix_error err;
	int e = outfile_reserve(o, path, &err);
	return e ? cli_write_failed(cmd, path, e, &err) : VBIX_EXIT_OK;
}

int cli_commit(const char *cmd, outfile *o)
{
	vbix_error err;
	char name[4096];
	snprintf(name, sizeof name, "%s", o->name ? o->name : "-");
	int e = outfile_commit(o, &err);
	return e ? cli_write_failed(cmd, name, e, &err) : VBIX_EXIT_OK;
}

int cli_finish_stdout(int rc)
{
	int e = outfile_check_stream(stdout);
	if (fclose(stdout) != 0 && !e)
		e = errno ? errno : EIO;
	if (!e)
		return rc;
	if (e == EPIPE)
		return VBIX_EXIT_PIPE;
	if (!stdout_reported)
		fprintf(stderr, "vbix: cannot write standard output: %s\n", strerror(e));
	return rc ? rc : VBIX_EXIT_IO;
}

void cli_usage(FILE *f)
{
	fprintf(f,
		"vbix %s: a cracked bridge, an accelerating quarter car and tuned mass dampers\n"
		"\n"
		"usage:\n"
		"  vbix                      the explorer on the default preset (needs a terminal)\n"
		"  vbix tui    [PRESET] [--set KEY=VALUE]... [--no-color] [--ascii]\n"
		"  vbix modes  [PRESET] [--set KEY=VALUE]... [--json]\n"
		"  vbix tune   [PRESET] [--set KEY=VALUE]... [--json]\n"
		"  vbix run    [PRESET] [--set KEY=VALUE]... [--json | --csv FILE | --tsv] [--envelope FILE]\n"
		"  vbix sweep  [PRESET] [--set ...] --vary KEY=START:STOP:STEP|V1,V2,... [--vary ...]\n"
		"              [--jobs N] [--stats [--over KEY]] [--json | --csv FILE]\n"
		"              [--shard K/N] (--jsonl FILE | --resume FILE)   a shard as JSON Lines, a row\n"
		"              at a time (K/N from SLURM_ARRAY_TASK_* in an array job); --resume appends\n"
		"              the rows FILE lacks\n"
		"  vbix merge  SHARD.jsonl... [--stats [--over KEY]] [--json | --csv FILE]\n"
		"              the shards of one sweep: what vbix sweep would write, byte for byte\n"
		"  vbix stats  FILE.csv [--over KEY] [--json | --csv OUT]  mean, sd, p95 over road.seed (or KEY)\n"
		"  vbix plot   [PRESET] [--set ...] --what QUANTITY --out FILE.(png|svg|pdf|txt)\n"
		"  vbix road   [PRESET] [--set ...] [--csv FILE] [--plot FILE.(png|svg|pdf|txt)]\n"
		"              the road profile (road.class, road.seed, road.file): summary, CSV, plot\n"
		"  vbix driveby [PRESET] [--set ...] [--seeds N] [--json | --csv FILE]  the vehicle as a sensor\n"
		"  vbix frf    [PRESET] [--set ...] [--from F --to F --load X] [--json | --csv FILE]  receptance\n"
		"  vbix design [PRESET] [--set ...] [--response NAME] [--delta-max D] [--speeds LIST]\n"
		"              [--nu LO:HI:N] [--zeta LO:HI:N] [--json | --csv FILE]   a TMD that survives\n"
		"              the crack: the worst peak over crack depths, against the nominal design\n"
		"  vbix script FILE.lua [--set NAME=VALUE]... [-- ARGS...]\n"
		"  vbix params [--markdown]  every parameter: key, unit, default, range, description\n"
		"  vbix --help | --version\n"
		"\n"
		"PRESET is a name from presets/ (default %s) or a path to a .lua file.\n"
		"Values are SI; units are accepted where natural: 80km/h, 18m, 0.4L (of the span),\n"
		"35GPa, 3%%, 40t. More cracks: crack2.depth, crack2.x ... crack%d.*; more TMDs: tmd.count\n"
		"with tmd2.x ... tmd%d.x (and tmdN.mass, tmdN.k, tmdN.c). Sweeps are limited to %d runs.\n"
		"Displacements are positive downward.\n"
		"\n"
		"exit codes: 0 ok, 1 usage error, 2 invalid input (parameter, preset, value),\n"
		"            3 numerical failure, 4 gnuplot missing or failed, 5 Lua script error,\n"
		"            6 a file or standard output could not be written, 141 stdout is a closed pipe\n",
		VBIX_VERSION, VBIX_DEFAULT_PRESET, VBIX_MAX_CRACKS, VBIX_MAX_TMDS, VBIX_SWEEP_MAX_ROWS);
}
