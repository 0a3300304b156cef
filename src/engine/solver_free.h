/* The free phase by one affine map of the state (solver_free.c). */
#ifndef VBIX_SOLVER_FREE_H
#define VBIX_SOLVER_FREE_H

#include "solver_sys.h"

/* Whether the n_free steps from S's state may be taken by the map: the
 * exact integrator, every axle off the span, and enough steps to pay for
 * building it. */
int solver_free_applies(const sys *S, long n_free);

/* Steps k_first..k_last of S, the first to t0 + dt and dt (s) apart, by
 * the map, each sample handed to o as the free phase's; S ends in the last
 * state. 0 on success. */
int solver_free_run(sys *S, out_state *o, long k_first, long k_last, double t0, double dt, vbix_error *err);

#endif
