/* Writers for `vbix driveby` and `vbix frf` (and their Lua forms): JSON and
 * CSV with units in every key or header. Each returns 0, or -1 when the
 * stream is in error after writing. */
#ifndef VBIX_REPORT_DRIVEBY_H
#define VBIX_REPORT_DRIVEBY_H

#include <stdio.h>

#include "vbix.h"

/* The passage's record, expected and found peaks, identification, the
 * damage indicator (dmg may be NULL) and the spectra up to fmax Hz. */
int report_driveby_json(FILE *f, const vbix_driveby *d, const vbix_driveby_damage *dmg, double fmax);
/* A comment line (window, samples, padding, bins, resolution), a header,
 * then f and the amplitude of each signal per bin up to fmax Hz. */
int report_driveby_spectra_csv(FILE *f, const vbix_driveby *d, double fmax);
/* The record: t, x_v, the four signals, w_c and r_c per sample. */
int report_driveby_signals_csv(FILE *f, const vbix_driveby *d);
/* x_obs, x_load, per case the static receptance, the peaks, re and im. */
int report_frf_json(FILE *f, const vbix_frf_set *s);
/* A comment line, a header, then per frequency |H|, phase and |A| of each case. */
int report_frf_csv(FILE *f, const vbix_frf_set *s);

#endif
