/* What driveby.c shares with driveby_damage.c. */
#ifndef VBIX_DRIVEBY_INTERNAL_H
#define VBIX_DRIVEBY_INTERNAL_H

#include <stddef.h>

#include "vbix.h"

/* Checks that m's vehicle is a quarter car and o is in range. */
int driveby_check(const vbix_model *m, const vbix_driveby_opts *o, vbix_error *err);

/* The start of a public drive-by call: zeroes the size bytes of its result
 * out (so that freeing it is safe whatever follows), points *o at the
 * defaults, filled into *def, when it is NULL, and checks m and *o. */
int driveby_start(const vbix_model *m, const vbix_driveby_opts **o, vbix_driveby_opts *def, void *out, size_t size,
		  vbix_error *err);

/* The model a passage over m's beam is simulated on, from parameters p
 * (m's, or a variant: another seed, no crack): no free phase, m's step, and
 * an observation point where no mode has a node, so that the beam's
 * deflection under the wheel is recovered from the modal columns. */
int driveby_model(const vbix_model *m, const vbix_params *p, vbix_model **out, vbix_error *err);

/* One passage over dm (from driveby_model) analysed into d. */
int driveby_passage(const vbix_model *dm, const vbix_driveby_opts *o, vbix_driveby *d, vbix_error *err);

#endif
