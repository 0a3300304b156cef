/* `vbix driveby`: the vehicle as a sensor (docs/physics.md §13.1): the
 * spectra of its signals over the passage, the expected and found peaks,
 * the identified bridge frequency and the damage indicator over seeds. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "report_driveby.h"

static void driveby_usage(FILE *f)
{
	fprintf(f,
		"usage: vbix driveby [PRESET] [--set KEY=VALUE]... [--window hann|rect|hamming] [--pad N]\n"
		"                    [--signal body_acc|wheel_acc|contact_disp|contact_acc] [--band LO:HI]\n"
		"                    [--tmd] [--seeds N] [--jobs N] [--fmax F] [--json | --csv FILE]\n"
		"                    [--signals FILE] [--plot FILE.(png|svg|pdf|txt)] [--size WxH]\n"
		"The quarter car as a sensor: the spectra of its body and wheel accelerations while it is\n"
		"on the span and of the contact-point response u_c recovered from them (FFT, mean removed,\n"
		"window, zero padding), the expected peaks (vehicle, v/L, f_b -+ v/2L), the bridge frequency\n"
		"identified as the highest peak of --signal in --band (Hz, default 0.6..1.4 f1 intact), and\n"
		"the damage indicator: its change from the healthy beam (crack depths 0) on the same road,\n"
		"over --seeds road seeds from road.seed (default 1; one on a smooth road). No free phase.\n"
		"--window   default hann; --pad the zero padding factor 1..64 (default 8)\n"
		"--tmd      the bridge carries its TMDs (default without)\n"
		"--fmax     spectra written and plotted up to F Hz (default 1.5 x the wheel-hop frequency)\n"
		"--csv      the spectra: f (Hz) and the amplitude of each signal; --signals the time record\n"
		"--json     everything, spectra up to --fmax\n"
		"exit codes: 0 ok, 1 usage, 2 bad input, 3 numerical failure, 4 gnuplot, 6 file not written\n");
}

typedef struct {
	const char *window, *pad, *signal, *band, *seeds, *jobs, *fmax, *csv, *signals, *plot, *size;
	int json, tmd;
} driveby_args;

static int choice(const char *opt, const char *text, const char *const *names, int *out)
{
	for (int i = 0; names[i]; i++)
		if (!strcmp(text, names[i]))
			return *out = i, VBIX_EXIT_OK;
	fprintf(stderr, "vbix driveby: %s '%s': allowed", opt, text);
	for (int i = 0; names[i]; i++)
		fprintf(stderr, "%s%s", i ? "|" : " ", names[i]);
	fputc('\n', stderr);
	return VBIX_EXIT_USAGE;
}

static int integer(const char *opt, const char *text, int lo, int hi, int *out)
{
	char *end;
	long v = strtol(text, &end, 10);
	if (*end || end == text || v < lo || v > hi) {
		fprintf(stderr, "vbix driveby: %s '%s': allowed %d..%d\n", opt, text, lo, hi);
		return VBIX_EXIT_USAGE;
	}
	*out = (int)v;
	return VBIX_EXIT_OK;
}

static int frequency(const char *opt, const char *text, double *out)
{
	vbix_error err;
	if (vbix_parse_quantity(text, "Hz", 1.0, out, &err) || !isfinite(*out) || *out < 0) {
		fprintf(stderr, "vbix driveby: %s '%s': a frequency >= 0 Hz\n", opt, text);
		return VBIX_EXIT_USAGE;
	}
	return VBIX_EXIT_OK;
}

static int parse_opts(const driveby_args *a, vbix_driveby_opts *o, int *seeds, int *jobs, double *fmax)
{
	vbix_driveby_opts_default(o);
	o->with_tmd = a->tmd;
	*seeds = 1;
	*jobs = 0;
	*fmax = NAN;
	int rc = 0;
	if (a->window && (rc = choice("--window", a->window, vbix_window_names, &o->spectrum.window)))
		return rc;
	if (a->signal && (rc = choice("--signal", a->signal, vbix_driveby_signal_names, &o->signal)))
		return rc;
	if ((a->pad && (rc = integer("--pad", a->pad, 1, 64, &o->spectrum.pad))) ||
	    (a->seeds && (rc = integer("--seeds", a->seeds, 1, 10000, seeds))) ||
	    (a->jobs && (rc = integer("--jobs", a->jobs, 1, 256, jobs))) ||
	    (a->fmax && (rc = frequency("--fmax", a->fmax, fmax))))
		return rc;
	if (a->band) {
		const char *colon = strchr(a->band, ':');
		char lo[64];
		if (!colon || (size_t)(colon - a->band) >= sizeof lo) {
			fprintf(stderr, "vbix driveby: --band '%s': expected LO:HI in Hz\n", a->band);
			return VBIX_EXIT_USAGE;
		}
		memcpy(lo, a->band, (size_t)(colon - a->band));
		lo[colon - a->band] = '\0';
		if ((rc = frequency("--band", lo, &o->f_lo)) || (rc = frequency("--band", colon + 1, &o->f_hi)))
			return rc;
		if (!(o->f_lo < o->f_hi)) {
			fprintf(stderr, "vbix driveby: --band %s: need LO < HI (Hz)\n", a->band);
			return VBIX_EXIT_USAGE;
		}
	}
	return VBIX_EXIT_OK;
}

static void print_text(const vbix_driveby *d, const vbix_driveby_damage *dmg, double fmax)
{
	const vbix_spectrum *s = &d->spec[0];
	printf("record: %zu samples, dt %.4g s, %.4g s on the span at %.4g m/s\n", d->n, d->dt, s->duration, d->speed);
	printf("spectrum: %s window, mean removed, zero padded to %zu points: bins %.4g Hz, resolution 1/T %.4g Hz\n",
	       vbix_window_names[s->window], s->nfft, s->df, s->resolution);
	printf("expected (Hz): vehicle %.4f, wheel hop %.4f, driving v/L %.4f, bridge f1 %.4f (intact %.4f), "
	       "f1 -+ v/2L %.4f %.4f\n",
	       d->f_vehicle, d->f_wheel, d->f_drive, d->f_bridge, d->f_intact, d->f_minus, d->f_plus);
	for (int k = 0; k < VBIX_DB_NSIGNAL; k++) {
		vbix_peak_found pk[5];
		int np = vbix_spectrum_peaks(&d->spec[k], 0, fmax, pk, 5);
		printf("peaks of %-12s (Hz, %s):", vbix_driveby_signal_names[k], vbix_driveby_signal_units[k]);
		for (int i = 0; i < np; i++)
			printf("  %.4f (%.3g)", pk[i].f, pk[i].amp);
		printf("\n");
	}
	printf("contact point: max |u_c - (w_c + r)| %.3g m of a peak %.4g m\n", d->contact_error, d->contact_peak);
	printf("identified bridge frequency (%s, %.4g..%.4g Hz): %.5f Hz\n", vbix_driveby_signal_names[d->signal],
	       d->f_lo, d->f_hi, d->id.f);
	if (!dmg)
		return;
	printf("damage indicator over %d road seed(s): healthy %.5f Hz, damaged %.5f Hz, shift %.5f Hz (sd %.3g, p95 "
	       "%.5f); modal shift %.5f Hz; %s\n",
	       dmg->nseeds, dmg->healthy.mean, dmg->damaged.mean, dmg->shift_stat.mean, dmg->shift_stat.sd,
	       dmg->shift_stat.p95, dmg->f_cracked - dmg->f_intact,
	       !dmg->detectable ? "not detectable" : dmg->nseeds > 1 ? "detectable (a drop beyond 2 sd)" : "a drop on this one road");
}

static int plot_spectra(const driveby_args *a, const vbix_driveby *d, double fmax)
{
	plot_spec spec;
	memset(&spec, 0, sizeof spec);
	const vbix_spectrum *s = &d->spec[VBIX_DB_BODY_ACC];
	snprintf(spec.title, sizeof spec.title,
		 "drive-by spectra (%s, T %.3g s, res %.3g Hz); vehicle %.3g, v/L %.3g, f1 -+ v/2L %.3g %.3g Hz",
		 vbix_window_names[s->window], s->duration, s->resolution, d->f_vehicle, d->f_drive, d->f_minus,
		 d->f_plus);
	snprintf(spec.xlabel, sizeof spec.xlabel, "frequency (Hz)");
	snprintf(spec.ylabel, sizeof spec.ylabel, "amplitude (m/s^2)");
	size_t nb = 0;
	while (nb < s->nbins && s->f[nb] <= fmax)
		nb++;
	const int shown[] = {VBIX_DB_BODY_ACC, VBIX_DB_WHEEL_ACC, VBIX_DB_CONTACT_ACC};
	for (int i = 0; i < 3; i++) {
		plot_series *ser = &spec.series[spec.nseries++];
		snprintf(ser->title, sizeof ser->title, "%s", vbix_driveby_signal_names[shown[i]]);
		ser->n = nb;
		ser->x = s->f;
		ser->y = d->spec[shown[i]].amp;
		ser->stride = 1;
	}
	return cli_plot_file("driveby", &spec, a->plot, a->size);
}

static int write_outputs(const driveby_args *a, const vbix_driveby *d, const vbix_driveby_damage *dmg,
			 double fmax)
{
	outfile o;
	int rc = VBIX_EXIT_OK;
	if (a->csv) {
		if ((rc = cli_open("driveby", &o, a->csv)))
			return rc;
		report_driveby_spectra_csv(o.f, d, fmax);
		if ((rc = cli_commit("driveby", &o)))
			return rc;
	}
	if (a->signals) {
		if ((rc = cli_open("driveby", &o, a->signals)))
			return rc;
		report_driveby_signals_csv(o.f, d);
		if ((rc = cli_commit("driveby", &o)))
			return rc;
	}
	if (a->json) {
		if ((rc = cli_open("driveby", &o, "-")))
			return rc;
		report_driveby_json(o.f, d, dmg, fmax);
		if ((rc = cli_commit("driveby", &o)))
			return rc;
	} else if (!a->csv || strcmp(a->csv, "-")) {
		print_text(d, dmg, fmax);
	}
	if (a->plot)
		rc = plot_spectra(a, d, fmax);
	return rc;
}

int cmd_driveby(int argc, char **argv)
{
	cli_case c;
	char **rest;
	int nrest;
	int rc = cli_case_or_help(argc, argv, driveby_usage, &c, &rest, &nrest);
	if (rc)
		return rc < 0 ? VBIX_EXIT_OK : rc;
	driveby_args a = {0};
	const cli_option opts[] = {
		{.name = "--window", .value = &a.window, .needs = "hann|rect|hamming"},
		{.name = "--pad", .value = &a.pad, .needs = "a factor N"},
		{.name = "--signal", .value = &a.signal, .needs = "a signal name"},
		{.name = "--band", .value = &a.band, .needs = "LO:HI (Hz)"},
		{.name = "--seeds", .value = &a.seeds, .needs = "a count N"},
		{.name = "--jobs", .value = &a.jobs, .needs = "a count N"},
		{.name = "--fmax", .value = &a.fmax, .needs = "a frequency F"},
		{.name = "--csv", .value = &a.csv, .needs = "a FILE"},
		{.name = "--signals", .value = &a.signals, .needs = "a FILE"},
		{.name = "--plot", .value = &a.plot, .needs = "a FILE"},
		{.name = "--size", .value = &a.size, .needs = "WxH"},
		{.name = "--json", .flag = &a.json},
		{.name = "--tmd", .flag = &a.tmd},
	};
	rc = cli_options("driveby", opts, sizeof opts / sizeof opts[0], rest, nrest, NULL);
	free(rest);
	vbix_driveby_opts o;
	int seeds, jobs;
	double fmax;
	if (rc || (rc = parse_opts(&a, &o, &seeds, &jobs, &fmax)))
		return rc;
	vbix_model *m;
	if ((rc = cli_build("driveby", &c, &m)))
		return rc;
	vbix_driveby d;
	vbix_driveby_damage dmg;
	vbix_error err;
	if (vbix_driveby_run(m, &o, &d, &err)) {
		vbix_model_free(m);
		return cli_error("driveby", &err);
	}
	if (vbix_driveby_damage_run(m, &o, vbix_model_params(m)->road_seed, seeds, jobs, &dmg, &err)) {
		vbix_driveby_free(&d);
		vbix_model_free(m);
		return cli_error("driveby", &err);
	}
	if (isnan(fmax))
		fmax = 1.5 * d.f_wheel;
	rc = write_outputs(&a, &d, &dmg, fmax);
	vbix_driveby_damage_free(&dmg);
	vbix_driveby_free(&d);
	vbix_model_free(m);
	return rc;
}
