/* Writers for a robust TMD design (vbix_design): JSON (everything) and CSV
 * (the table over crack depth), numbers with '.', units in every header.
 * Return 0, or -1 when the stream is in error after writing. */
#ifndef VBIX_REPORT_DESIGN_H
#define VBIX_REPORT_DESIGN_H

#include <stdio.h>

#include "vbix.h"

/* {"units", "response", "unit", "phase", "objective", "scenarios", "grid",
 * "nominal", "grid_best", "robust", "depths": [...], "designs",
 * "iterations", "runs", "base": {every parameter}}. */
int report_design_json(FILE *f, const vbix_params *base, const vbix_design_opts *o, const vbix_design_result *r);

/* One line per crack depth: "depth (-),no_tmd (UNIT),nominal (UNIT),
 * robust (UNIT),control_nominal (%),control_robust (%)". */
int report_design_csv(FILE *f, const vbix_design_opts *o, const vbix_design_result *r);

#endif
