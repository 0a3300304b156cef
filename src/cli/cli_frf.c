/* `vbix frf`: the receptance and accelerance at sim.x_obs for a harmonic
 * unit load, of the intact and the model's beam, each without and with its
 * TMDs (docs/physics.md §13.2). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "report_driveby.h"

static void frf_usage(FILE *f)
{
	fprintf(f,
		"usage: vbix frf [PRESET] [--set KEY=VALUE]... [--from F] [--to F] [--points N] [--load X]\n"
		"                [--json | --csv FILE] [--plot FILE.(png|svg|pdf|txt)] [--size WxH]\n"
		"The receptance H = w(sim.x_obs) / F (m/N) and accelerance (2 pi f)^2 |H| (m/s^2/N) for a\n"
		"harmonic force at --load (m, or 0.4L; default midspan), exact from the modes kept and the TMD\n"
		"equations, of the intact beam (crack depths 0) and of the case's beam, each without and with\n"
		"its TMDs, on N (default 2001) equally spaced frequencies from --from (default 0) to --to Hz\n"
		"(default 3 f1 of the intact beam); the static limit and the peaks of each (refined).\n"
		"--csv      per frequency |H|, phase and |A| of each case; --json also re and im\n"
		"exit codes: 0 ok, 1 usage, 2 bad input, 3 numerical failure, 4 gnuplot, 6 file not written\n");
}

static void print_text(const vbix_frf_set *s)
{
	printf("receptance at x_obs = %.4g m for a load at %.4g m, %zu frequencies %.4g..%.4g Hz\n", s->x_obs,
	       s->x_load, s->n, s->f[0], s->f[s->n - 1]);
	for (int c = 0; c < VBIX_FRF_NCASES; c++) {
		if (!s->has[c])
			continue;
		printf("%-12s static %.5e m/N; peaks (Hz, m/N):", vbix_frf_case_names[c], s->static_h[c]);
		for (int i = 0; i < s->npeaks[c]; i++)
			printf("  %.5f %.4e", s->peaks[c][i].f, s->peaks[c][i].amp);
		printf("\n");
	}
}

static int plot_frf(const char *out, const char *size, const vbix_frf_set *s)
{
	plot_spec spec;
	memset(&spec, 0, sizeof spec);
	snprintf(spec.title, sizeof spec.title, "receptance at x = %.4g m, load at %.4g m", s->x_obs, s->x_load);
	snprintf(spec.xlabel, sizeof spec.xlabel, "frequency (Hz)");
	snprintf(spec.ylabel, sizeof spec.ylabel, "|H| (m/N)");
	double *mag = malloc(VBIX_FRF_NCASES * s->n * sizeof *mag);
	if (!mag) {
		fprintf(stderr, "vbix frf: out of memory\n");
		return VBIX_EXIT_NUMERIC;
	}
	for (int c = 0; c < VBIX_FRF_NCASES; c++) {
		if (!s->has[c])
			continue;
		for (size_t i = 0; i < s->n; i++)
			mag[c * s->n + i] = hypot(s->h[c][i].re, s->h[c][i].im);
		plot_series *ser = &spec.series[spec.nseries++];
		snprintf(ser->title, sizeof ser->title, "%s", vbix_frf_case_names[c]);
		ser->n = s->n;
		ser->x = s->f;
		ser->y = mag + c * s->n;
		ser->stride = 1;
	}
	int rc = cli_plot_file("frf", &spec, out, size);
	free(mag);
	return rc;
}

static int parse_number(const char *opt, const char *text, const char *unit, double span, double *out)
{
	vbix_error err;
	if (vbix_parse_quantity(text, unit, span, out, &err) || !isfinite(*out)) {
		fprintf(stderr, "vbix frf: %s '%s': not a number in %s\n", opt, text, unit);
		return VBIX_EXIT_USAGE;
	}
	return VBIX_EXIT_OK;
}

int cmd_frf(int argc, char **argv)
{
	cli_case c;
	char **rest;
	int nrest;
	int rc = cli_case_or_help(argc, argv, frf_usage, &c, &rest, &nrest);
	if (rc)
		return rc < 0 ? VBIX_EXIT_OK : rc;
	const char *from = NULL, *to = NULL, *points = NULL, *load = NULL, *csv = NULL, *plot = NULL, *size = NULL;
	int json = 0;
	const cli_option opts[] = {
		{.name = "--from", .value = &from, .needs = "a frequency F"},
		{.name = "--to", .value = &to, .needs = "a frequency F"},
		{.name = "--points", .value = &points, .needs = "a count N"},
		{.name = "--load", .value = &load, .needs = "a position X"},
		{.name = "--csv", .value = &csv, .needs = "a FILE"},
		{.name = "--plot", .value = &plot, .needs = "a FILE"},
		{.name = "--size", .value = &size, .needs = "WxH"},
		{.name = "--json", .flag = &json},
	};
	rc = cli_options("frf", opts, sizeof opts / sizeof opts[0], rest, nrest, NULL);
	free(rest);
	vbix_model *m;
	if (rc || (rc = cli_build("frf", &c, &m)))
		return rc;
	const vbix_params *p = vbix_model_params(m);
	double f0 = 0, f1 = 3 * vbix_model_mode(m, 0)->omega_intact / (2 * M_PI), xl = p->L / 2, npts = 2001;
	if ((from && (rc = parse_number("--from", from, "Hz", p->L, &f0))) ||
	    (to && (rc = parse_number("--to", to, "Hz", p->L, &f1))) ||
	    (load && (rc = parse_number("--load", load, "m", p->L, &xl))) ||
	    (points && (rc = parse_number("--points", points, "", p->L, &npts)))) {
		vbix_model_free(m);
		return rc;
	}
	vbix_frf_set s;
	vbix_error err;
	if (npts != floor(npts) || npts < 2 || npts > VBIX_FRF_MAX_POINTS) {
		vbix_model_free(m);
		fprintf(stderr, "vbix frf: --points %s: allowed 2..%d\n", points, VBIX_FRF_MAX_POINTS);
		return VBIX_EXIT_USAGE;
	}
	if (vbix_frf_set_run(m, p->x_obs, xl, f0, f1, (size_t)npts, &s, &err)) {
		vbix_model_free(m);
		return cli_error("frf", &err);
	}
	outfile o;
	if (csv && !(rc = cli_open("frf", &o, csv))) {
		report_frf_csv(o.f, &s);
		rc = cli_commit("frf", &o);
	}
	if (!rc && json && !(rc = cli_open("frf", &o, "-"))) {
		report_frf_json(o.f, &s);
		rc = cli_commit("frf", &o);
	} else if (!rc && (!csv || strcmp(csv, "-"))) {
		print_text(&s);
	}
	if (!rc && plot)
		rc = plot_frf(plot, size, &s);
	vbix_frf_set_free(&s);
	vbix_model_free(m);
	return rc;
}
