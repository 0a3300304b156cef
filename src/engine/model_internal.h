/* The inside of vbix_model, shared by the engine's model, solver, run and
 * sweep only. */
#ifndef VBIX_MODEL_INTERNAL_H
#define VBIX_MODEL_INTERNAL_H

#include "vbix.h"
#include "modes.h"
#include "modes_cache.h"
#include "road.h"
#include "vehicle.h"

struct vbix_model {
	vbix_params p; /* resolved */
	modes *md;
	int n;
	vbix_mode_info mode[VBIX_MAX_MODES];
	int ntmd;
	vbix_tmd_info tmd[VBIX_MAX_TMDS];
	vehicle_desc veh;
	vbix_kinematics kin;
	double dt;      /* s, step of the passage (and of the free phase unless dt_free says otherwise) */
	double dt_free; /* s, step of the free phase, <= dt (against phase drift) */
	int mid_refine; /* exact, and the passage samples the bridge's modes coarser than 20 a period:
			 * its peaks are refined at the middles of steps (solver_record.c) */
	int mid_free;   /* and so are the free phase's, at the passage's step (smooth road) */
	double static_deflection;
	road_surface *road; /* NULL = smooth; built by model_road_build (model_road.c) */
	double runup;       /* m driven at v0 on the road before x0 (0 = none; p.road_runup resolved) */
	double road_rms;    /* m, RMS elevation of the road built (0 when smooth) */
	/* on a rough road, the vehicle's s, s', s'' at t = 0 after its run-up
	 * (model_runup; m, m/s, m/s^2, rad for pitch), the same for every case */
	double arrival[3][VEHICLE_MAX_DOF];
	int free_stepwise;  /* 1: the free phase step by step even where the map applies (solver_free.h; tests) */
	char warning[256];
};

/* vbix_model_new taking the modes from cache when it has this beam's
 * (modes_cache.h; NULL: computed). */
int model_new_cached(const vbix_params *params, modes_cache *cache, vbix_model **out, vbix_error *err);

/* model_road.c: the road of a model (docs/physics.md §10.1). */

/* Resolves the road's "auto" values in p, in place: road.gd from road.class
 * (0 for none) and road.runup (100 m on a rough road or a file, else 0). */
int model_road_resolve(vbix_params *p, vbix_error *err);

/* Builds m->road from m->p (resolved by model_road_resolve) covering
 * [x_lo, x_hi] m (NULL for the smooth road) and sets m->runup: an ISO 8608
 * realisation, or the profile of road.file, which must cover the range.
 * Errors name the parameter, or the file and line. */
int model_road_build(vbix_model *m, double x_lo, double x_hi, vbix_error *err);

/* Releases m->road (safe when NULL, and twice). */
void model_road_free(vbix_model *m);

/* runup.c: sets m->arrival, the vehicle's state at x0 after the run-up on
 * m->road (docs/physics.md §10.1; zeros on a smooth road). Call after
 * model_road_build, and again if m->road or m->runup change. */
int model_runup(vbix_model *m, vbix_error *err);

#endif
