/* Writers for drive-by monitoring and frequency responses: JSON and CSV,
 * units in every key or header, numbers with '.'. */
#include "report_driveby.h"

#include <math.h>

#include "report.h"

static const char *const window_label[] = {"Hann", "rectangular", "Hamming"};

static void key_num(FILE *f, const char *key, double v, const char *sep)
{
	fprintf(f, "%s\"%s\": ", sep, key);
	report_number(f, v);
}

static void stat_json(FILE *f, const vbix_stat *s)
{
	fprintf(f, "{\"n\": %zu", s->n);
	key_num(f, "mean", s->mean, ", ");
	key_num(f, "sd", s->sd, ", ");
	key_num(f, "p95", s->p95, ", ");
	key_num(f, "min", s->min, ", ");
	key_num(f, "max", s->max, ", ");
	fputc('}', f);
}

/* [{"f": Hz, "<amp_key>": height}, ...] of the np peaks pk. */
static void peaks_json(FILE *f, const vbix_peak_found *pk, int np, const char *amp_key)
{
	fputc('[', f);
	for (int i = 0; i < np; i++) {
		fputs(i ? ", {" : "{", f);
		key_num(f, "f", pk[i].f, "");
		key_num(f, amp_key, pk[i].amp, ", ");
		fputc('}', f);
	}
	fputc(']', f);
}

/* The last bin at or below fmax. */
static size_t bins_to(const vbix_spectrum *s, double fmax)
{
	size_t k = 0;
	while (k < s->nbins && s->f[k] <= fmax)
		k++;
	return k;
}

static void damage_json(FILE *f, const vbix_driveby_damage *d)
{
	fputs("{\"nseeds\": ", f);
	fprintf(f, "%d", d->nseeds);
	key_num(f, "f_intact", d->f_intact, ", ");
	key_num(f, "f_cracked", d->f_cracked, ", ");
	key_num(f, "modal_shift", d->f_cracked - d->f_intact, ", ");
	fputs(",\n   \"healthy\": ", f);
	stat_json(f, &d->healthy);
	fputs(",\n   \"damaged\": ", f);
	stat_json(f, &d->damaged);
	fputs(",\n   \"shift\": ", f);
	stat_json(f, &d->shift_stat);
	key_num(f, "rel_shift", d->rel_shift, ",\n   ");
	key_num(f, "z", d->z, ", ");
	fprintf(f, ", \"detectable\": %s,\n   \"seeds\": [", d->detectable ? "true" : "false");
	for (int k = 0; k < d->nseeds; k++) {
		fprintf(f, "%s{\"seed\": %d", k ? ",\n     " : "\n     ", d->seed[k]);
		key_num(f, "f_healthy", d->f_healthy[k], ", ");
		key_num(f, "f_damaged", d->f_damaged[k], ", ");
		key_num(f, "shift", d->shift[k], ", ");
		fputc('}', f);
	}
	fputs("]}", f);
}

int report_driveby_json(FILE *f, const vbix_driveby *d, const vbix_driveby_damage *dmg, double fmax)
{
	const vbix_spectrum *s0 = &d->spec[0];
	fputs("{\"units\": {\"frequencies\": \"Hz\", \"t\": \"s\", \"speed\": \"m/s\", \"contact\": \"m\", "
	      "\"spectra\": {",
	      f);
	for (int s = 0; s < VBIX_DB_NSIGNAL; s++)
		fprintf(f, "%s\"%s\": \"%s\"", s ? ", " : "", vbix_driveby_signal_names[s], vbix_driveby_signal_units[s]);
	fprintf(f, "}},\n \"record\": {\"samples\": %zu", d->n);
	key_num(f, "dt", d->dt, ", ");
	key_num(f, "t_start", d->t_start, ", ");
	key_num(f, "t_end", d->t_end, ", ");
	key_num(f, "duration", s0->duration, ", ");
	key_num(f, "speed", d->speed, ", ");
	fputs(", \"window\": ", f);
	report_string(f, vbix_window_names[s0->window]);
	fprintf(f, ", \"pad\": %d, \"nfft\": %zu", s0->pad, s0->nfft);
	key_num(f, "df", s0->df, ", ");
	key_num(f, "resolution", s0->resolution, ", ");
	key_num(f, "contact_error", d->contact_error, ", ");
	key_num(f, "contact_peak", d->contact_peak, ", ");
	fputs("},\n \"expected\": {", f);
	key_num(f, "vehicle", d->f_vehicle, "");
	key_num(f, "wheel_hop", d->f_wheel, ", ");
	key_num(f, "driving", d->f_drive, ", ");
	key_num(f, "bridge", d->f_bridge, ", ");
	key_num(f, "bridge_intact", d->f_intact, ", ");
	key_num(f, "bridge_minus", d->f_minus, ", ");
	key_num(f, "bridge_plus", d->f_plus, ", ");
	fputs("},\n \"identified\": {\"signal\": ", f);
	report_string(f, vbix_driveby_signal_names[d->signal]);
	key_num(f, "f_lo", d->f_lo, ", ");
	key_num(f, "f_hi", d->f_hi, ", ");
	key_num(f, "f", d->id.f, ", ");
	key_num(f, "amp", d->id.amp, ", ");
	fputs("},\n \"peaks\": {", f);
	for (int s = 0; s < VBIX_DB_NSIGNAL; s++) {
		vbix_peak_found pk[8];
		int np = vbix_spectrum_peaks(&d->spec[s], 0, fmax, pk, 8);
		fprintf(f, "%s\"%s\": ", s ? ",\n   " : "", vbix_driveby_signal_names[s]);
		peaks_json(f, pk, np, "amp");
	}
	fputs("},\n \"damage\": ", f);
	if (dmg)
		damage_json(f, dmg);
	else
		fputs("null", f);
	fputs(",\n \"spectra\": {\"f\": ", f);
	size_t nb = bins_to(s0, fmax);
	report_numbers(f, s0->f, nb);
	for (int s = 0; s < VBIX_DB_NSIGNAL; s++) {
		fprintf(f, ",\n   \"%s\": ", vbix_driveby_signal_names[s]);
		report_numbers(f, d->spec[s].amp, nb);
	}
	fputs("}}\n", f);
	return ferror(f) ? -1 : 0;
}

int report_driveby_spectra_csv(FILE *f, const vbix_driveby *d, double fmax)
{
	const vbix_spectrum *s0 = &d->spec[0];
	fprintf(f, "# %s window, %zu samples over %.6g s, zero padded to %zu points: bins %.6g Hz, resolution %.6g Hz\n",
		window_label[s0->window], s0->n, s0->duration, s0->nfft, s0->df, s0->resolution);
	fputs("f (Hz)", f);
	for (int s = 0; s < VBIX_DB_NSIGNAL; s++)
		fprintf(f, ",%s (%s)", vbix_driveby_signal_names[s], vbix_driveby_signal_units[s]);
	fputc('\n', f);
	size_t nb = bins_to(s0, fmax);
	for (size_t k = 0; k < nb && !ferror(f); k++) {
		fprintf(f, "%.10g", s0->f[k]);
		for (int s = 0; s < VBIX_DB_NSIGNAL; s++)
			fprintf(f, ",%.10g", d->spec[s].amp[k]);
		fputc('\n', f);
	}
	return ferror(f) ? -1 : 0;
}

int report_driveby_signals_csv(FILE *f, const vbix_driveby *d)
{
	fputs("t (s),x_v (m)", f);
	for (int s = 0; s < VBIX_DB_NSIGNAL; s++)
		fprintf(f, ",%s (%s)", vbix_driveby_signal_names[s], vbix_driveby_signal_units[s]);
	fputs(",w_c (m),r_c (m)\n", f);
	for (size_t k = 0; k < d->n && !ferror(f); k++) {
		fprintf(f, "%.10g,%.10g", d->t[k], d->x_v[k]);
		for (int s = 0; s < VBIX_DB_NSIGNAL; s++)
			fprintf(f, ",%.10g", d->sig[s][k]);
		fprintf(f, ",%.10g,%.10g\n", d->w_c[k], d->r_c[k]);
	}
	return ferror(f) ? -1 : 0;
}

int report_frf_json(FILE *f, const vbix_frf_set *s)
{
	fputs("{\"units\": {\"f\": \"Hz\", \"receptance\": \"m/N\", \"accelerance\": \"m/s^2/N\", \"phase\": \"rad\", "
	      "\"x\": \"m\"},\n",
	      f);
	key_num(f, "x_obs", s->x_obs, " ");
	key_num(f, "x_load", s->x_load, ", ");
	fputs(",\n \"cases\": {", f);
	int first = 1;
	for (int c = 0; c < VBIX_FRF_NCASES; c++) {
		if (!s->has[c])
			continue;
		fprintf(f, "%s\"%s\": {", first ? "" : ",\n   ", vbix_frf_case_names[c]);
		first = 0;
		key_num(f, "static", s->static_h[c], "");
		fputs(", \"peaks\": ", f);
		peaks_json(f, s->peaks[c], s->npeaks[c], "receptance");
		fputs(", \"re\": [", f);
		for (size_t i = 0; i < s->n; i++) {
			fputs(i ? ", " : "", f);
			report_number(f, s->h[c][i].re);
		}
		fputs("], \"im\": [", f);
		for (size_t i = 0; i < s->n; i++) {
			fputs(i ? ", " : "", f);
			report_number(f, s->h[c][i].im);
		}
		fputs("]}", f);
	}
	fputs("},\n \"f\": ", f);
	report_numbers(f, s->f, s->n);
	fputs("}\n", f);
	return ferror(f) ? -1 : 0;
}

int report_frf_csv(FILE *f, const vbix_frf_set *s)
{
	fprintf(f, "# receptance w(x_obs = %.6g m) / F(x_load = %.6g m); accelerance = -(2 pi f)^2 receptance\n",
		s->x_obs, s->x_load);
	fputs("f (Hz)", f);
	for (int c = 0; c < VBIX_FRF_NCASES; c++)
		if (s->has[c])
			fprintf(f, ",%s_receptance (m/N),%s_phase (rad),%s_accelerance (m/s^2/N)", vbix_frf_case_names[c],
				vbix_frf_case_names[c], vbix_frf_case_names[c]);
	fputc('\n', f);
	for (size_t i = 0; i < s->n && !ferror(f); i++) {
		double w = 2 * M_PI * s->f[i];
		fprintf(f, "%.10g", s->f[i]);
		for (int c = 0; c < VBIX_FRF_NCASES; c++) {
			if (!s->has[c])
				continue;
			double m = hypot(s->h[c][i].re, s->h[c][i].im);
			fprintf(f, ",%.10g,%.10g,%.10g", m, atan2(s->h[c][i].im, s->h[c][i].re), w * w * m);
		}
		fputc('\n', f);
	}
	return ferror(f) ? -1 : 0;
}
