/* Time integration of the coupled beam-vehicle-TMD system (docs/physics.md
 * §6, §7): Newmark average acceleration on the second-order system, the
 * vehicle and TMD DOFs condensed out and the time-varying low-rank coupling
 * solved by the Woodbury identity, so a step costs O(modes x links). */
#ifndef VBIX_SOLVER_H
#define VBIX_SOLVER_H

#include "model_internal.h"
#include "vbix.h"

/* Integrates one case (with or without the model's TMDs) over the passage
 * and the free phase; fills res and, if hist is not NULL, the history
 * (opts may be NULL); on failure hist is released. */
int solver_run(const vbix_model *m, int with_tmd, vbix_case_result *res, vbix_history *hist,
	       const vbix_history_opts *opts, vbix_error *err);

#endif
