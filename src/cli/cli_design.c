/* `vbix design`: a TMD that survives the crack (vbix_design): the nu,
 * zeta_z (and spread beta) minimising the worst peak of one response over
 * crack depths 0..delta_max, next to the nominal design, as text, JSON or
 * CSV (the table over crack depth). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "report_design.h"

typedef struct {
	cli_case c;
	vbix_design_opts o;
} design_args;

static void design_usage(FILE *f)
{
	fprintf(f,
		"usage: vbix design [PRESET] [--set KEY=VALUE]... [options] [--json | --csv FILE]\n"
		"\n"
		"Chooses tmd.nu and tmd.damping (and tmd.spread with tmd.count > 1) to minimise the worst\n"
		"peak of a response over crack depths 0..delta_max (crack.depth at crack.x), by a grid and\n"
		"then a bounded compass search on the transient response, on every core; reports it\n"
		"next to the nominal design (tmd.rule, tmd.damping) and the table over crack depth.\n"
		"\n"
		"  --response NAME     bridge_disp|bridge_vel|bridge_acc|body_*|wheel_*|moment|shear\n"
		"                      (default bridge_acc)\n"
		"  --phase NAME        passage|free|overall: which peak (default overall)\n"
		"  --objective NAME    peak: the worst peak (default); control: the lowest control %%\n"
		"  --delta-max D       largest crack depth ratio, (0, 0.9] (default 0.35)\n"
		"  --depths N          depths from 0 to D evenly, 2..%d (default 8)\n"
		"  --speeds LIST       vehicle speeds, as sweep --vary (60km/h,80km/h or 50:110:20km/h)\n"
		"  --seeds N           road seeds road.seed .. road.seed + N - 1 (a rough road)\n"
		"  --nu LO:HI:N        grid of the tuning ratio, N values (default 0.5:1.1:13; V = fixed)\n"
		"  --zeta LO:HI:N      grid of the TMD damping ratio (default 0.02:0.98:9)\n"
		"  --beta LO:HI:N      grid of the frequency spread, tmd.count > 1 (default 0:0.3:4)\n"
		"  --tol T             the compass search stops when its steps are below T (default 1e-3)\n"
		"  --iterations N      at most N polls of the compass search (default 40; 0 = grid only)\n"
		"  --jobs N            threads (default one per core)\n"
		"  --json              everything as JSON on standard output\n"
		"  --csv FILE          the table over crack depth as CSV (- for standard output)\n",
		VBIX_DESIGN_MAX_DEPTHS);
}

static int bad(const char *opt, const char *v, const char *allowed)
{
	fprintf(stderr, "vbix design: %s %s: allowed %s\n", opt, v, allowed);
	return VBIX_EXIT_INPUT;
}

static int choice(const char *opt, const char *v, const char *const *names, int n, int *out)
{
	for (int i = 0; i < n && names[i]; i++)
		if (!strcmp(v, names[i])) {
			*out = i;
			return VBIX_EXIT_OK;
		}
	char allowed[256] = "";
	for (int i = 0; i < n && names[i]; i++)
		snprintf(allowed + strlen(allowed), sizeof allowed - strlen(allowed), "%s%s", i ? "|" : "", names[i]);
	return bad(opt, v, allowed);
}

static int number(const char *v, double *out)
{
	char *end;
	*out = strtod(v, &end);
	return end != v && !*end && isfinite(*out);
}

static int integer(const char *opt, const char *v, int lo, int hi, int *out)
{
	char *end;
	long n = strtol(v, &end, 10);
	if (end == v || *end || n < lo || n > hi) {
		char allowed[64];
		snprintf(allowed, sizeof allowed, "an integer %d..%d", lo, hi);
		return bad(opt, v, allowed);
	}
	*out = (int)n;
	return VBIX_EXIT_OK;
}

/* "LO:HI:N" or a single value V (fixed). */
static int grid(const char *opt, const char *v, vbix_design_axis *a)
{
	char buf[128];
	snprintf(buf, sizeof buf, "%s", v);
	char *c1 = strchr(buf, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
	if (!c1) {
		if (!number(buf, &a->lo))
			return bad(opt, v, "LO:HI:N (N grid values) or one value");
		a->hi = a->lo;
		a->n = 1;
		return VBIX_EXIT_OK;
	}
	if (!c2)
		return bad(opt, v, "LO:HI:N (N grid values) or one value");
	*c1 = *c2 = '\0';
	if (!number(buf, &a->lo) || !number(c1 + 1, &a->hi))
		return bad(opt, v, "LO:HI:N with LO and HI numbers");
	return integer(opt, c2 + 1, 1, VBIX_DESIGN_MAX_GRID, &a->n);
}

static int opt_value(design_args *d, const char *opt, const char *v)
{
	vbix_design_opts *o = &d->o;
	double x;
	if (!strcmp(opt, "--response"))
		return choice(opt, v, vbix_peak_names, VBIX_NPEAK, &o->response);
	if (!strcmp(opt, "--phase"))
		return choice(opt, v, vbix_phase_names, 3, &o->phase);
	if (!strcmp(opt, "--objective"))
		return choice(opt, v, vbix_objective_names, 2, &o->objective);
	if (!strcmp(opt, "--delta-max")) {
		if (!number(v, &o->delta_max))
			return bad(opt, v, "a crack depth ratio in (0, 0.9]");
		return VBIX_EXIT_OK;
	}
	if (!strcmp(opt, "--depths"))
		return integer(opt, v, 2, VBIX_DESIGN_MAX_DEPTHS, &o->ndepth);
	if (!strcmp(opt, "--seeds"))
		return integer(opt, v, 1, VBIX_DESIGN_MAX_SEEDS, &o->nseed);
	if (!strcmp(opt, "--iterations"))
		return integer(opt, v, 0, 1000, &o->max_iter);
	if (!strcmp(opt, "--jobs"))
		return integer(opt, v, 1, 256, &o->jobs);
	if (!strcmp(opt, "--nu"))
		return grid(opt, v, &o->nu);
	if (!strcmp(opt, "--zeta"))
		return grid(opt, v, &o->zeta);
	if (!strcmp(opt, "--beta"))
		return grid(opt, v, &o->beta);
	if (!strcmp(opt, "--tol")) {
		if (!number(v, &x) || !(x > 0 && x < 1))
			return bad(opt, v, "a number in (0, 1)");
		o->tol_nu = o->tol_zeta = o->tol_beta = x;
		return VBIX_EXIT_OK;
	}
	/* --speeds: the registry's units and ranges, as sweep --vary vehicle.v0 */
	vbix_sweep_axis ax;
	vbix_error err;
	if (vbix_sweep_axis_parse("vehicle.v0", v, d->c.params.L, &ax, &err)) {
		fprintf(stderr, "vbix design: --speeds %s: %s\n", v, err.msg);
		return cli_exit_for(err.code);
	}
	int rc = VBIX_EXIT_OK;
	if (ax.n > VBIX_DESIGN_MAX_SPEEDS) {
		char allowed[64];
		snprintf(allowed, sizeof allowed, "at most %d speeds", VBIX_DESIGN_MAX_SPEEDS);
		rc = bad(opt, v, allowed);
	} else {
		o->nspeed = ax.n;
		memcpy(o->speed, ax.values, sizeof(double) * (size_t)ax.n);
	}
	vbix_sweep_axis_free(&ax);
	return rc;
}

/* cli_options hands each option its own function: one per option name. */
#define HANDLER(fn, opt)                                 \
	static int fn(void *ctx, const char *v)          \
	{                                                \
		return opt_value(ctx, opt, v);           \
	}
HANDLER(opt_response, "--response")
HANDLER(opt_phase, "--phase")
HANDLER(opt_objective, "--objective")
HANDLER(opt_delta_max, "--delta-max")
HANDLER(opt_depths, "--depths")
HANDLER(opt_speeds, "--speeds")
HANDLER(opt_seeds, "--seeds")
HANDLER(opt_nu, "--nu")
HANDLER(opt_zeta, "--zeta")
HANDLER(opt_beta, "--beta")
HANDLER(opt_tol, "--tol")
HANDLER(opt_iterations, "--iterations")
HANDLER(opt_jobs, "--jobs")

static void point_line(const char *name, const vbix_design_point *p, int beta)
{
	printf("%-9s %8.4f %8.4f ", name, p->nu, p->zeta);
	if (beta)
		printf("%7.4f ", p->beta);
	printf("%12.6g %6.3f %9.2f %9.2f %12.6g %9.2f%s\n", p->worst, p->worst_depth, p->control_at_worst,
	       p->control_min, p->intact, p->control_intact, p->on_bound ? "  (on the grid's edge: widen it)" : "");
}

static const void *row_at(const void *r, int i)
{
	return &((const vbix_design_result *)r)->depth[i];
}

static void print_text(const design_args *d, const vbix_design_result *r)
{
	const vbix_design_opts *o = &d->o;
	const char *unit = vbix_peak_units[o->response];
	printf("robust TMD design: %s of the %s peak of %s (%s) over crack depths 0..%g (%d)", o->objective ? "the lowest control" : "the worst",
	       vbix_phase_names[o->phase], vbix_peak_names[o->response], unit, o->delta_max, o->ndepth);
	if (o->nspeed)
		printf(", %d speeds", o->nspeed);
	if (o->nseed > 1)
		printf(", %d road seeds", o->nseed);
	printf("\n%-9s %8s %8s ", "design", "nu", "zeta");
	if (r->searched_beta)
		printf("%7s ", "beta");
	printf("%12s %6s %9s %9s %12s %9s\n", "worst", "depth", "ctrl@w %", "min ctrl%", "intact", "intact %");
	point_line("nominal", &r->nominal, r->searched_beta);
	point_line("grid", &r->grid_best, r->searched_beta);
	point_line("robust", &r->robust, r->searched_beta);
	printf("%d designs, %d compass polls, %ld passages (each without and with the TMDs)\n\npeaks in %s\n",
	       r->designs, r->iterations, r->runs, unit);
	static const cli_column cols[] = {{"depth", "%.4f"},          {"no_tmd", "%.6g"},
					  {"nominal", "%.6g"},        {"robust", "%.6g"},
					  {"control_nominal", "%.2f"}, {"control_robust", "%.2f"}};
	cli_table(&vbix_schema_design_row, cols, sizeof cols / sizeof cols[0], NULL, row_at, r, r->ndepth);
}

static int write_out(const design_args *d, const vbix_design_result *r, const char *csv, int json)
{
	if (!csv && !json) {
		print_text(d, r);
		return VBIX_EXIT_OK;
	}
	outfile o;
	int rc = cli_open("design", &o, csv ? csv : "-");
	if (rc)
		return rc;
	if (csv)
		report_design_csv(o.f, &d->o, r);
	else
		report_design_json(o.f, &d->c.params, &d->o, r);
	return cli_commit("design", &o);
}

int cmd_design(int argc, char **argv)
{
	design_args d;
	vbix_design_defaults(&d.o);
	char **rest;
	int nrest, json = 0;
	const char *csv = NULL;
	int rc = cli_case_or_help(argc, argv, design_usage, &d.c, &rest, &nrest);
	if (rc)
		return rc < 0 ? VBIX_EXIT_OK : rc;
	const cli_option opts[] = {
		{.name = "--response", .each = opt_response, .needs = "a response name"},
		{.name = "--phase", .each = opt_phase, .needs = "passage, free or overall"},
		{.name = "--objective", .each = opt_objective, .needs = "peak or control"},
		{.name = "--delta-max", .each = opt_delta_max, .needs = "a crack depth ratio"},
		{.name = "--depths", .each = opt_depths, .needs = "a number of depths"},
		{.name = "--speeds", .each = opt_speeds, .needs = "a list or START:STOP:STEP of speeds"},
		{.name = "--seeds", .each = opt_seeds, .needs = "a number of road seeds"},
		{.name = "--nu", .each = opt_nu, .needs = "LO:HI:N"},
		{.name = "--zeta", .each = opt_zeta, .needs = "LO:HI:N"},
		{.name = "--beta", .each = opt_beta, .needs = "LO:HI:N"},
		{.name = "--tol", .each = opt_tol, .needs = "a tolerance"},
		{.name = "--iterations", .each = opt_iterations, .needs = "a number of polls"},
		{.name = "--jobs", .each = opt_jobs, .needs = "a number of threads"},
		{.name = "--json", .flag = &json},
		{.name = "--csv", .value = &csv, .needs = "a FILE (- for standard output)"},
	};
	rc = cli_options("design", opts, sizeof opts / sizeof opts[0], rest, nrest, &d);
	free(rest);
	if (rc)
		return rc;
	vbix_design_result *r = malloc(sizeof *r);
	if (!r) {
		fprintf(stderr, "vbix design: out of memory\n");
		return VBIX_EXIT_NUMERIC;
	}
	vbix_error err;
	if (vbix_design(&d.c.params, &d.o, r, &err))
		rc = cli_error("design", &err);
	else
		rc = write_out(&d, r, csv, json);
	free(r);
	return rc;
}
