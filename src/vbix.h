/* The vbix engine: a cracked simply supported beam, an accelerating quarter
 * car and tuned mass dampers (see MODEL.md). Include this one header. */
#ifndef VBIX_H
#define VBIX_H

#define VBIX_VERSION "0.1.0"

#include "crack.h"
#include "model.h"
#include "params.h"
#include "run.h"
#include "status.h"
#include "sweep.h"
#include "tmd.h"

#endif
