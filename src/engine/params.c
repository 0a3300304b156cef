/* The parameter registry: every parameter described once, and the parsing,
 * range checks and formatting that all front-ends share. */
#include "vbix.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "road.h"

static const char *const vehicle_models[] = {"quarter_car", "force", "half_car", "truck2", "truck5", NULL};
static const char *const tune_to_names[] = {"intact", "damaged", NULL};
static const char *const start_names[] = {"static", "rest", NULL};
static const char *const integrator_names[] = {"exact", "newmark", NULL};
static const char *const road_class_names[] = {"none", "A", "B", "C", "D", "E", "F", "G", "H", NULL};

#define OFF(field) offsetof(vbix_params, field)
#define AUTO NAN
#define HUGE_M 1e4
/* tmd.spread up to 1: the outermost TMDs at omega_c (1 -/+ 1/2), all positive */
#define TMD_SPREAD_MAX 1.0
#define TMD_NU_MAX 2.0

/* Entries for the k-th extra crack and TMD (k = 2..VBIX_MAX_*). */
#define CRACK_ENTRIES(N)                                                                                  \
	{"crack" #N ".depth",                                                                             \
	 "",                                                                                              \
	 VBIX_PT_REAL,                                                                                    \
	 0.0,                                                                                             \
	 0.0,                                                                                             \
	 1.0,                                                                                             \
	 0,                                                                                               \
	 1,                                                                                               \
	 NULL,                                                                                            \
	 NULL,                                                                                            \
	 "depth ratio c/h of crack " #N " (0 = none)",                                                    \
	 OFF(crack[N - 1].depth),                                                                         \
	 "crack",                                                                                         \
	 0},                                                                                              \
	{                                                                                                 \
		"crack" #N ".x", "m", VBIX_PT_REAL, 0.0, 0.0, HUGE_M, 0, 0, NULL, NULL,                   \
			"location of crack " #N " from the left support", OFF(crack[N - 1].x), "crack", 0 \
	}
/* Entries for axle N of a multi-axle vehicle, with VBI-2D's Vehicle_2A3
 * values as defaults (docs/physics.md §4.6). */
// clang-format off
#define AXLE_ENTRIES(N, D, M, KS, CS, KT, CT) \
	{"vehicle.axle" #N ".d", "m", VBIX_PT_REAL, D, 0.0, 100.0, 0, 0, NULL, NULL, \
	 "distance of axle " #N " behind axle 1", OFF(axle[N - 1].d), "vehicle", 0}, \
	{"vehicle.axle" #N ".m", "kg", VBIX_PT_REAL, M, 0.0, 1e6, 1, 0, NULL, NULL, \
	 "mass of axle " #N " (unsprung)", OFF(axle[N - 1].m), "vehicle", 0}, \
	{"vehicle.axle" #N ".ks", "N/m", VBIX_PT_REAL, KS, 0.0, 1e12, 1, 0, NULL, NULL, \
	 "suspension stiffness of axle " #N, OFF(axle[N - 1].ks), "vehicle", 0}, \
	{"vehicle.axle" #N ".cs", "N s/m", VBIX_PT_REAL, CS, 0.0, 1e10, 0, 0, NULL, NULL, \
	 "suspension damping of axle " #N, OFF(axle[N - 1].cs), "vehicle", 0}, \
	{"vehicle.axle" #N ".kt", "N/m", VBIX_PT_REAL, KT, 0.0, 1e12, 1, 0, NULL, NULL, \
	 "tyre stiffness of axle " #N, OFF(axle[N - 1].kt), "vehicle", 0}, \
	{"vehicle.axle" #N ".ct", "N s/m", VBIX_PT_REAL, CT, 0.0, 1e10, 0, 0, NULL, NULL, \
	 "tyre damping of axle " #N, OFF(axle[N - 1].ct), "vehicle", 0}
// clang-format on
#define TMD_ENTRIES(N)                                                                                 \
	{"tmd" #N ".x",                                                                                \
	 "m",                                                                                          \
	 VBIX_PT_REAL,                                                                                 \
	 AUTO,                                                                                         \
	 0.0,                                                                                          \
	 HUGE_M,                                                                                       \
	 0,                                                                                            \
	 0,                                                                                            \
	 NULL,                                                                                         \
	 "same as tmd.x",                                                                              \
	 "location of TMD " #N,                                                                        \
	 OFF(tmd[N - 1].x),                                                                            \
	 "tmd",                                                                                        \
	 0},                                                                                           \
		{"tmd" #N ".mass",                                                                     \
		 "kg",                                                                                 \
		 VBIX_PT_REAL,                                                                         \
		 AUTO,                                                                                 \
		 0.0,                                                                                  \
		 1e9,                                                                                  \
		 1,                                                                                    \
		 0,                                                                                    \
		 NULL,                                                                                 \
		 "from tmd.mu",                                                                        \
		 "mass of TMD " #N,                                                                    \
		 OFF(tmd[N - 1].mass),                                                                 \
		 "tmd",                                                                                \
		 0},                                                                                   \
		{"tmd" #N ".k",                                                                        \
		 "N/m",                                                                                \
		 VBIX_PT_REAL,                                                                         \
		 AUTO,                                                                                 \
		 0.0,                                                                                  \
		 1e13,                                                                                 \
		 1,                                                                                    \
		 0,                                                                                    \
		 NULL,                                                                                 \
		 "from tmd.rule",                                                                      \
		 "stiffness of TMD " #N,                                                               \
		 OFF(tmd[N - 1].k),                                                                    \
		 "tmd",                                                                                \
		 0},                                                                                   \
	{                                                                                              \
		"tmd" #N ".c", "N s/m", VBIX_PT_REAL, AUTO, 0.0, 1e12, 0, 0, NULL, "from tmd.damping", \
			"damping coefficient of TMD " #N, OFF(tmd[N - 1].c), "tmd", 0                  \
	}

static const vbix_param_info registry[] = {
	{"bridge.L", "m", VBIX_PT_REAL, 45.0, 0.0, HUGE_M, 1, 0, NULL, NULL, "span of the simply supported beam",
	 OFF(L), "bridge", 0},
	{"bridge.E", "Pa", VBIX_PT_REAL, 35e9, 0.0, 1e13, 1, 0, NULL, NULL, "Young's modulus", OFF(E), "bridge", 0},
	{"bridge.I", "m^4", VBIX_PT_REAL, 1.5, 0.0, 1e4, 1, 0, NULL, NULL, "second moment of area", OFF(I),
	 "bridge", 0},
	{"bridge.rho", "kg/m^3", VBIX_PT_REAL, 2000.0, 0.0, 1e5, 1, 0, NULL, NULL, "density", OFF(rho), "bridge",
	 0},
	{"bridge.A", "m^2", VBIX_PT_REAL, 9.22, 0.0, 1e4, 1, 0, NULL, NULL, "cross-section area", OFF(A), "bridge",
	 0},
	{"bridge.h", "m", VBIX_PT_REAL, 0.69859744, 0.0, 100.0, 1, 0, NULL, NULL,
	 "section depth used by the crack model (pakrashi: sqrt(3 I/A))", OFF(h), "bridge", 0},
	{"bridge.zeta", "", VBIX_PT_REAL, 0.03, 0.0, 1.0, 0, 1, NULL, NULL,
	 "modal damping ratio, every mode (0.03 = 3 %)", OFF(zeta), "bridge", 0},
	{"crack.depth", "", VBIX_PT_REAL, 0.0, 0.0, 1.0, 0, 1, NULL, NULL,
	 "crack depth ratio CDR = c/h (0 = intact)", OFF(crack[0].depth), "crack", 1},
	{"crack.x", "m", VBIX_PT_REAL, 18.0, 0.0, HUGE_M, 0, 0, NULL, NULL,
	 "crack location from the left support (strictly inside the span)", OFF(crack[0].x), "crack", 1},
	CRACK_ENTRIES(2),
	CRACK_ENTRIES(3),
	CRACK_ENTRIES(4),
	CRACK_ENTRIES(5),
	CRACK_ENTRIES(6),
	CRACK_ENTRIES(7),
	CRACK_ENTRIES(8),
	{"crack.model", "", VBIX_PT_ENUM, VBIX_CRACK_NARKIS_SEED, 0, 0, 0, 0, vbix_crack_model_names, NULL,
	 "crack flexibility model theta(CDR), all cracks", OFF(crack_model), "crack", 0},
	{"vehicle.model", "", VBIX_PT_ENUM, VBIX_VEHICLE_QUARTER_CAR, 0, 0, 0, 0, vehicle_models, NULL,
	 "quarter_car (2 DOF), force (constant moving force P), half_car or truck2 (bounce, pitch, 2 axles), "
	 "truck5 (tractor and semi-trailer, 5 axles)",
	 OFF(vehicle_model), "vehicle", 0},
	{"vehicle.mb", "kg", VBIX_PT_REAL, 35000.0, 0.0, 1e7, 1, 0, NULL, NULL, "body (sprung) mass", OFF(mb),
	 "vehicle", 0},
	{"vehicle.mw", "kg", VBIX_PT_REAL, 5000.0, 0.0, 1e7, 1, 0, NULL, NULL, "wheel (unsprung) mass", OFF(mw),
	 "vehicle", 0},
	{"vehicle.kb", "N/m", VBIX_PT_REAL, 5.1e6, 0.0, 1e12, 1, 0, NULL, NULL, "suspension stiffness", OFF(kb),
	 "vehicle", 0},
	{"vehicle.cb", "N s/m", VBIX_PT_REAL, 6e4, 0.0, 1e10, 0, 0, NULL, NULL, "suspension damping", OFF(cb),
	 "vehicle", 0},
	{"vehicle.kw", "N/m", VBIX_PT_REAL, 9.6e6, 0.0, 1e12, 1, 0, NULL, NULL, "tyre stiffness", OFF(kw),
	 "vehicle", 0},
	{"vehicle.cw", "N s/m", VBIX_PT_REAL, 6e4, 0.0, 1e10, 0, 0, NULL, NULL, "tyre damping", OFF(cw), "vehicle",
	 0},
	{"vehicle.v0", "m/s", VBIX_PT_REAL, 80.0 / 3.6, 0.0, 150.0, 0, 0, NULL, NULL,
	 "initial speed (km/h accepted: 80km/h)", OFF(v0), "vehicle", 1},
	{"vehicle.a", "m/s^2", VBIX_PT_REAL, 0.0, -20.0, 20.0, 0, 0, NULL, NULL,
	 "acceleration (negative = braking; stops and stays if v reaches 0)", OFF(acc), "vehicle", 1},
	{"vehicle.x0", "m", VBIX_PT_REAL, 0.0, -HUGE_M, HUGE_M, 0, 0, NULL, NULL,
	 "start position (negative = on the approach road)", OFF(x0), "vehicle", 0},
	{"vehicle.moving_force", "", VBIX_PT_BOOL, 0, 0, 1, 0, 0, NULL, NULL,
	 "replace the vehicle by constant forces of its static axle loads", OFF(moving_force), "vehicle", 0},
	{"vehicle.body.m", "kg", VBIX_PT_REAL, 4500.0, 0.0, 1e7, 1, 0, NULL, NULL,
	 "body mass (the tractor of truck5)", OFF(body[0].m), "vehicle", 0},
	{"vehicle.body.I", "kg m^2", VBIX_PT_REAL, 4604.0, 0.0, 1e9, 1, 0, NULL, NULL,
	 "body pitch inertia about its centre of mass", OFF(body[0].I), "vehicle", 0},
	{"vehicle.body.x", "m", VBIX_PT_REAL, 0.5, -100.0, 100.0, 0, 0, NULL, NULL,
	 "body centre of mass behind axle 1", OFF(body[0].x), "vehicle", 0},
	{"vehicle.trailer.m", "kg", VBIX_PT_REAL, 31450.0, 0.0, 1e7, 1, 0, NULL, NULL, "semi-trailer mass (truck5)",
	 OFF(body[1].m), "vehicle", 0},
	{"vehicle.trailer.I", "kg m^2", VBIX_PT_REAL, 16302.0, 0.0, 1e9, 1, 0, NULL, NULL,
	 "semi-trailer pitch inertia about its centre of mass", OFF(body[1].I), "vehicle", 0},
	{"vehicle.trailer.x", "m", VBIX_PT_REAL, 8.8, -100.0, 100.0, 0, 0, NULL, NULL,
	 "semi-trailer centre of mass behind axle 1", OFF(body[1].x), "vehicle", 0},
	{"vehicle.hitch.x", "m", VBIX_PT_REAL, 2.65, 0.0, 100.0, 0, 0, NULL, NULL,
	 "fifth wheel behind axle 1 (truck5)", OFF(hitch_x), "vehicle", 0},
	AXLE_ENTRIES(1, 0.0, 700.0, 400e3, 1e3, 1750e3, 10e3),
	AXLE_ENTRIES(2, 3.0, 1100.0, 1000e3, 1e3, 3500e3, 10e3),
	AXLE_ENTRIES(3, 10.6, 750.0, 750e3, 1e3, 3500e3, 10e3),
	AXLE_ENTRIES(4, 11.7, 750.0, 750e3, 1e3, 3500e3, 10e3),
	AXLE_ENTRIES(5, 12.8, 750.0, 750e3, 1e3, 3500e3, 10e3),
	/* ---- road roughness (docs/physics.md §10.1) ---- */
	{"road.class", "", VBIX_PT_ENUM, 0, 0, 0, 0, 0, road_class_names, NULL,
	 "ISO 8608 roughness class (none = smooth; A very good ... H very poor)", OFF(road_class), "road", 0},
	{"road.gd", "m^3", VBIX_PT_REAL, AUTO, 0.0, ROAD_GD_LIMIT, 0, 0, NULL, "from road.class",
	 "displacement PSD Gd(n0) at n0 = 0.1 cycles/m (0 = smooth; overrides road.class)", OFF(road_gd), "road",
	 0},
	{"road.n_min", "cycles/m", VBIX_PT_REAL, ROAD_N_MIN_DEFAULT, ROAD_N_MIN_LIMIT, ROAD_N_MAX_LIMIT, 0, 1, NULL,
	 NULL, "lowest spatial frequency of the generated road (1/longest wavelength)", OFF(road_n_min), "road", 0},
	{"road.n_max", "cycles/m", VBIX_PT_REAL, ROAD_N_MAX_DEFAULT, ROAD_N_MIN_LIMIT, ROAD_N_MAX_LIMIT, 1, 0, NULL,
	 NULL, "highest spatial frequency of the generated road (1/shortest wavelength)", OFF(road_n_max), "road",
	 0},
	{"road.seed", "", VBIX_PT_INT, 1, 0, 2147483647.0, 0, 0, NULL, NULL,
	 "seed of the random phases (the same seed gives the same road everywhere)", OFF(road_seed), "road", 0},
	{"road.patch", "m", VBIX_PT_REAL, ROAD_PATCH_DEFAULT, 0.0, ROAD_PATCH_LIMIT, 0, 0, NULL, NULL,
	 "tyre contact patch: the road is averaged over this length (0 = point contact)", OFF(road_patch), "road",
	 0},
	{"road.runup", "m", VBIX_PT_REAL, AUTO, 0.0, HUGE_M, 0, 0, NULL, "100 m on a rough road, 0 on a smooth one",
	 "approach driven at v0 before vehicle.x0, so the vehicle arrives in a steady state", OFF(road_runup),
	 "road", 0},
	{"road.file", "", VBIX_PT_STRING, 0, 0, 0, 0, 0, NULL, NULL,
	 "road profile file: columns x (m), elevation (m, up), # comments (\"\" = generated)", OFF(road_file),
	 "road", 0},
	{"tmd.count", "", VBIX_PT_INT, 1, 0, VBIX_MAX_TMDS, 0, 0, NULL, NULL,
	 "number of TMDs (they share tmd.mu equally unless given a mass)", OFF(tmd_count), "tmd", 0},
	{"tmd.spread", "", VBIX_PT_REAL, 0.0, 0.0, TMD_SPREAD_MAX, 0, 0, NULL, NULL,
	 "frequency spread beta of several TMDs: omega_j = omega_c (1 + (j - (n+1)/2) beta/(n-1)) "
	 "(Abe & Fujino 1994; 0 = all at omega_c)",
	 OFF(tmd_spread), "tmd", 0},
	{"tmd.mu", "", VBIX_PT_REAL, 0.03, 0.0, 0.5, 0, 0, NULL, NULL,
	 "total TMD mass / intact modal mass m L/2 (0 = no TMD)", OFF(tmd_mu), "tmd", 1},
	{"tmd.x", "m", VBIX_PT_REAL, AUTO, 0.0, HUGE_M, 0, 0, NULL, "midspan", "location of TMD 1", OFF(tmd[0].x),
	 "tmd", 0},
	{"tmd.mass", "kg", VBIX_PT_REAL, AUTO, 0.0, 1e9, 1, 0, NULL, "from tmd.mu", "mass of TMD 1",
	 OFF(tmd[0].mass), "tmd", 0},
	{"tmd.k", "N/m", VBIX_PT_REAL, AUTO, 0.0, 1e13, 1, 0, NULL, "from tmd.rule", "stiffness of TMD 1",
	 OFF(tmd[0].k), "tmd", 0},
	{"tmd.c", "N s/m", VBIX_PT_REAL, AUTO, 0.0, 1e12, 0, 0, NULL, "from tmd.damping",
	 "damping coefficient of TMD 1", OFF(tmd[0].c), "tmd", 0},
	TMD_ENTRIES(2),
	TMD_ENTRIES(3),
	TMD_ENTRIES(4),
	TMD_ENTRIES(5),
	TMD_ENTRIES(6),
	TMD_ENTRIES(7),
	TMD_ENTRIES(8),
	{"tmd.rule", "", VBIX_PT_ENUM, VBIX_TUNE_GHOSH_BASU, 0, 0, 0, 0, vbix_tmd_rule_names, NULL,
	 "tuning rule for nu = omega_z / omega_1", OFF(tmd_rule), "tmd", 0},
	{"tmd.nu", "", VBIX_PT_REAL, AUTO, 0.0, TMD_NU_MAX, 1, 0, NULL, "from tmd.rule",
	 "tuning ratio nu = omega_z / omega_1 given directly (replaces tmd.rule)", OFF(tmd_nu), "tmd", 0},
	{"tmd.damping", "", VBIX_PT_ENUM_OR_REAL, VBIX_TMDDAMP_SQRT_MU_HALF, 0.0, 1.0, 0, 1, vbix_tmd_damping_names,
	 NULL, "TMD damping rule, or a damping ratio in [0, 1)", OFF(tmd_damping), "tmd", 0},
	{"tmd.tune_to", "", VBIX_PT_ENUM, VBIX_TUNE_TO_INTACT, 0, 0, 0, 0, tune_to_names, NULL,
	 "tune to the intact beam's omega_1 or re-tune to the cracked one", OFF(tmd_tune_to), "tmd", 0},
	{"sim.modes", "", VBIX_PT_INT, 10, 1, VBIX_MAX_MODES, 0, 0, NULL, NULL, "number of beam modes kept",
	 OFF(modes), "sim", 0},
	{"sim.dt", "s", VBIX_PT_REAL, AUTO, 0.0, 0.1, 1, 0, NULL, "peaks converged to 0.1 %",
	 "time step of the integrator", OFF(dt), "sim", 0},
	{"sim.t_free", "s", VBIX_PT_REAL, AUTO, 0.0, 1000.0, 0, 0, NULL, "as long as the passage",
	 "free vibration after the vehicle leaves or stops", OFF(t_free), "sim", 0},
	{"sim.x_obs", "m", VBIX_PT_REAL, AUTO, 0.0, HUGE_M, 0, 0, NULL, "midspan",
	 "observation point for the bridge response", OFF(x_obs), "sim", 0},
	{"sim.convective", "", VBIX_PT_BOOL, 1, 0, 1, 0, 0, NULL, NULL,
	 "include v * dw/dx in the road rate under the wheel", OFF(convective), "sim", 0},
	{"sim.start", "", VBIX_PT_ENUM, VBIX_START_STATIC, 0, 0, 0, 0, start_names, NULL,
	 "a vehicle starting on the span: from static equilibrium, or on the undeflected beam (rest)", OFF(start),
	 "sim", 0},
	{"sim.integrator", "", VBIX_PT_ENUM, VBIX_INTEGRATOR_EXACT, 0, 0, 0, 0, integrator_names, NULL,
	 "beam modes stepped exactly under a load linear over the step, or Newmark's average acceleration",
	 OFF(integrator), "sim", 0},
	{"sim.envelope", "", VBIX_PT_INT, 41, 2, VBIX_MAX_ENVELOPE, 0, 0, NULL, NULL,
	 "points of the moment and shear envelope along the span (ends included)", OFF(envelope), "sim", 0},
};

#define NREG (sizeof registry / sizeof registry[0])

const vbix_param_info *vbix_registry(size_t *count)
{
	if (count)
		*count = NREG;
	return registry;
}

const vbix_param_info *vbix_param_find(const char *key)
{
	for (size_t i = 0; i < NREG; i++)
		if (!strcmp(registry[i].key, key))
			return &registry[i];
	return NULL;
}

static size_t edit_distance(const char *a, const char *b)
{
	size_t la = strlen(a), lb = strlen(b);
	if (la > 63 || lb > 63)
		return (size_t)-1;
	size_t row[64];
	for (size_t j = 0; j <= lb; j++)
		row[j] = j;
	for (size_t i = 1; i <= la; i++) {
		size_t diag = row[0];
		row[0] = i;
		for (size_t j = 1; j <= lb; j++) {
			size_t up = row[j];
			size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
			size_t best = diag + cost;
			if (up + 1 < best)
				best = up + 1;
			if (row[j - 1] + 1 < best)
				best = row[j - 1] + 1;
			row[j] = best;
			diag = up;
		}
	}
	return row[lb];
}

const char *vbix_param_suggest(const char *key)
{
	const char *best = NULL;
	size_t best_d = (size_t)-1;
	const char *dot = strchr(key, '.');
	for (size_t i = 0; i < NREG; i++) {
		size_t d = edit_distance(key, registry[i].key);
		/* a bare field name ("L", "depth") matches its full key */
		const char *rdot = strchr(registry[i].key, '.');
		if (!dot && rdot && !strcmp(rdot + 1, key))
			d = 0;
		if (d < best_d) {
			best_d = d;
			best = registry[i].key;
		}
	}
	return best;
}

static double *real_field(vbix_params *p, const vbix_param_info *e)
{
	return (double *)((char *)p + e->offset);
}

static int *int_field(vbix_params *p, const vbix_param_info *e)
{
	return (int *)((char *)p + e->offset);
}

static double get_number(const vbix_params *p, const vbix_param_info *e)
{
	const char *field = (const char *)p + e->offset;
	if (e->type == VBIX_PT_REAL)
		return *(const double *)field;
	return *(const int *)field;
}

void vbix_params_default(vbix_params *p)
{
	memset(p, 0, sizeof *p);
	for (size_t i = 0; i < NREG; i++) {
		const vbix_param_info *e = &registry[i];
		if (e->type == VBIX_PT_REAL)
			*real_field(p, e) = e->def;
		else if (e->type != VBIX_PT_STRING) /* strings default to "" (memset) */
			*int_field(p, e) = (int)e->def;
	}
	p->tmd_zeta_value = 0.0;
}

void vbix_param_format_range(const vbix_param_info *e, char *buf, size_t size)
{
	switch (e->type) {
	case VBIX_PT_ENUM:
	case VBIX_PT_ENUM_OR_REAL: {
		size_t used = 0;
		buf[0] = '\0';
		for (int i = 0; e->choices[i]; i++)
			used += snprintf(buf + used, used < size ? size - used : 0, "%s%s", i ? "|" : "",
					 e->choices[i]);
		if (e->type == VBIX_PT_ENUM_OR_REAL && used < size)
			snprintf(buf + used, size - used, "|a number in [%g, %g)", e->min, e->max);
		break;
	}
	case VBIX_PT_BOOL:
		snprintf(buf, size, "on|off");
		break;
	case VBIX_PT_INT:
		snprintf(buf, size, "%.0f..%.0f", e->min, e->max);
		break;
	case VBIX_PT_STRING:
		snprintf(buf, size, "a file name (< %d bytes) or \"\"", VBIX_PARAM_STRING_MAX);
		break;
	default:
		snprintf(buf, size, "%c%g, %g%c", e->min_open ? '(' : '[', e->min, e->max, e->max_open ? ')' : ']');
		if (e->auto_desc) {
			size_t used = strlen(buf);
			snprintf(buf + used, size > used ? size - used : 0, " or auto");
		}
		break;
	}
}

static int count_choices(const vbix_param_info *e)
{
	int n = 0;
	while (e->choices && e->choices[n])
		n++;
	return n;
}

static void format_value(const vbix_param_info *e, double v, char *buf, size_t size)
{
	if (isnan(v) && e->auto_desc) {
		snprintf(buf, size, "auto");
		return;
	}
	switch (e->type) {
	case VBIX_PT_ENUM:
	case VBIX_PT_ENUM_OR_REAL:
		if (v >= 0 && v < count_choices(e) && v == floor(v))
			snprintf(buf, size, "%s", e->choices[(int)v]);
		else
			snprintf(buf, size, "%d", (int)v);
		break;
	case VBIX_PT_BOOL:
		snprintf(buf, size, "%s", v != 0 ? "on" : "off");
		break;
	default:
		snprintf(buf, size, "%.10g", v);
		break;
	}
}

static char *string_field(vbix_params *p, const vbix_param_info *e)
{
	return (char *)p + e->offset;
}

void vbix_param_format_default(const vbix_param_info *e, char *buf, size_t size)
{
	if (e->type == VBIX_PT_STRING) {
		snprintf(buf, size, "%s", "");
		return;
	}
	format_value(e, e->def, buf, size);
}

int vbix_param_format(const vbix_params *p, const char *key, char *buf, size_t size)
{
	const vbix_param_info *e = vbix_param_find(key);
	if (!e) {
		snprintf(buf, size, "?");
		return VBIX_EINPUT;
	}
	if (e->type == VBIX_PT_ENUM_OR_REAL && p->tmd_damping == VBIX_TMDDAMP_VALUE) {
		snprintf(buf, size, "%.10g", p->tmd_zeta_value);
		return VBIX_OK;
	}
	if (e->type == VBIX_PT_STRING) {
		snprintf(buf, size, "%.*s", VBIX_PARAM_STRING_MAX - 1, (const char *)p + e->offset);
		return VBIX_OK;
	}
	format_value(e, get_number(p, e), buf, size);
	return VBIX_OK;
}

static int unknown_key(const char *key, vbix_error *err)
{
	return vbix_fail(err, VBIX_EINPUT, "unknown parameter '%s' (did you mean %s?)", key,
			 vbix_param_suggest(key));
}

static int not_a_number(const vbix_param_info *e, vbix_error *err)
{
	return vbix_fail(err, VBIX_EINPUT, "%s is text (%s), not a number", e->key, e->desc);
}

/* Stores text in the string field of e after a length check. */
static int set_string(vbix_params *p, const vbix_param_info *e, const char *text, vbix_error *err)
{
	size_t len = strlen(text);
	if (len >= VBIX_PARAM_STRING_MAX)
		return vbix_fail(err, VBIX_EINPUT, "%s = '%.40s...': %zu bytes, allowed fewer than %d", e->key,
				 text, len, VBIX_PARAM_STRING_MAX);
	memcpy(string_field(p, e), text, len + 1);
	return VBIX_OK;
}

static int range_error(const vbix_param_info *e, double v, vbix_error *err)
{
	char range[160];
	vbix_param_format_range(e, range, sizeof range);
	return vbix_fail(err, VBIX_EINPUT, "%s = %.6g%s%s: allowed %s%s%s (%s)", e->key, v, e->unit[0] ? " " : "",
			 e->unit, range, e->unit[0] ? " " : "", e->unit, e->desc);
}

static int in_range(const vbix_param_info *e, double v)
{
	if (e->min_open ? !(v > e->min) : !(v >= e->min))
		return 0;
	if (e->max_open ? !(v < e->max) : !(v <= e->max))
		return 0;
	return 1;
}

/* Checks v against e's type and range without storing it. */
static int check_number(const vbix_param_info *e, double v, vbix_error *err)
{
	if (!isfinite(v))
		return vbix_fail(err, VBIX_EINPUT, "%s: value is not a finite number", e->key);
	int ok;
	switch (e->type) {
	case VBIX_PT_INT:
		ok = v == floor(v) && in_range(e, v);
		break;
	case VBIX_PT_BOOL:
		ok = v == 0 || v == 1;
		break;
	case VBIX_PT_ENUM:
		ok = v == floor(v) && v >= 0 && v < count_choices(e);
		break;
	default: /* REAL, and ENUM_OR_REAL's number (the damping ratio itself) */
		ok = in_range(e, v);
		break;
	}
	return ok ? VBIX_OK : range_error(e, v, err);
}

int vbix_param_set_number(vbix_params *p, const char *key, double v, vbix_error *err)
{
	const vbix_param_info *e = vbix_param_find(key);
	if (!e)
		return unknown_key(key, err);
	if (e->type == VBIX_PT_STRING)
		return not_a_number(e, err);
	if (isnan(v) && e->auto_desc) {
		*real_field(p, e) = NAN;
		return VBIX_OK;
	}
	int rc = check_number(e, v, err);
	if (rc)
		return rc;
	switch (e->type) {
	case VBIX_PT_REAL:
		*real_field(p, e) = v;
		break;
	case VBIX_PT_ENUM_OR_REAL:
		p->tmd_damping = VBIX_TMDDAMP_VALUE;
		p->tmd_zeta_value = v;
		break;
	default:
		*int_field(p, e) = (int)v;
		break;
	}
	return VBIX_OK;
}

int vbix_param_get(const vbix_params *p, const char *key, double *value, vbix_error *err)
{
	const vbix_param_info *e = vbix_param_find(key);
	*value = NAN; /* set on failure too */
	if (!e)
		return unknown_key(key, err);
	if (e->type == VBIX_PT_STRING)
		return not_a_number(e, err);
	if (e->type == VBIX_PT_ENUM_OR_REAL && p->tmd_damping == VBIX_TMDDAMP_VALUE)
		*value = p->tmd_zeta_value;
	else
		*value = get_number(p, e);
	return VBIX_OK;
}

static int match_choice(const vbix_param_info *e, const char *text)
{
	for (int i = 0; e->choices[i]; i++)
		if (!strcmp(e->choices[i], text))
			return i;
	return -1;
}

int vbix_param_set(vbix_params *p, const char *key, const char *text, vbix_error *err)
{
	const vbix_param_info *e = vbix_param_find(key);
	if (!e)
		return unknown_key(key, err);
	if (e->type == VBIX_PT_STRING)
		return set_string(p, e, text, err);
	if (e->auto_desc && !strcmp(text, "auto"))
		return vbix_param_set_number(p, key, NAN, err);
	char range[200];
	switch (e->type) {
	case VBIX_PT_ENUM:
	case VBIX_PT_ENUM_OR_REAL: {
		int i = match_choice(e, text);
		if (i >= 0) {
			*int_field(p, e) = i;
			return VBIX_OK;
		}
		if (e->type == VBIX_PT_ENUM) {
			vbix_param_format_range(e, range, sizeof range);
			return vbix_fail(err, VBIX_EINPUT, "%s = '%s': allowed %s", key, text, range);
		}
		break;
	}
	case VBIX_PT_BOOL: {
		static const char *const on[] = {"on", "true", "yes", "1"}, *const off[] = {"off", "false", "no",
											    "0"};
		for (int i = 0; i < 4; i++) {
			if (!strcmp(text, on[i]))
				return vbix_param_set_number(p, key, 1, err);
			if (!strcmp(text, off[i]))
				return vbix_param_set_number(p, key, 0, err);
		}
		return vbix_fail(err, VBIX_EINPUT, "%s = '%s': allowed on|off", key, text);
	}
	default:
		break;
	}
	double v;
	vbix_error perr;
	if (vbix_parse_quantity(text, e->unit, p->L, &v, &perr)) {
		vbix_param_format_range(e, range, sizeof range);
		return vbix_fail(err, VBIX_EINPUT, "%s: %s; allowed %s%s%s", key, perr.msg, range,
				 e->unit[0] ? " " : "", e->unit);
	}
	return vbix_param_set_number(p, key, v, err);
}

void vbix_params_resolve_positions(vbix_params *p)
{
	if (isnan(p->tmd[0].x))
		p->tmd[0].x = p->L / 2;
	for (int i = 1; i < VBIX_MAX_TMDS; i++)
		if (isnan(p->tmd[i].x))
			p->tmd[i].x = p->tmd[0].x;
	if (isnan(p->x_obs))
		p->x_obs = p->L / 2;
}

/* Cross-checks of the road.* parameters (each is in its own range already). */
static int validate_road(const vbix_params *p, vbix_error *err)
{
	if (!(p->road_n_min < p->road_n_max))
		return vbix_fail(err, VBIX_EINPUT,
				 "road.n_min = %g cycles/m, road.n_max = %g cycles/m: the band needs n_min < n_max "
				 "(allowed [%g, %g] cycles/m)",
				 p->road_n_min, p->road_n_max, ROAD_N_MIN_LIMIT, ROAD_N_MAX_LIMIT);
	if (p->road_file[0] && (p->road_class != 0 || (!isnan(p->road_gd) && p->road_gd > 0)))
		return vbix_fail(err, VBIX_EINPUT,
				 "road.file = '%s' with road.class = %s, road.gd = %g m^3: a profile file replaces "
				 "the generated road; give one or the other (road.class=none, road.gd=auto)",
				 p->road_file, road_class_names[p->road_class], p->road_gd);
	return VBIX_OK;
}

int vbix_params_validate(const vbix_params *given, vbix_error *err)
{
	/* each field against its own range first: a struct filled by hand or a
	 * preset must meet the same rules as --set */
	for (size_t i = 0; i < NREG; i++) {
		const vbix_param_info *e = &registry[i];
		if (e->type == VBIX_PT_STRING) {
			if (!memchr((const char *)given + e->offset, '\0', VBIX_PARAM_STRING_MAX))
				return vbix_fail(err, VBIX_EINPUT,
						 "%s: not a terminated string of fewer than %d bytes", e->key,
						 VBIX_PARAM_STRING_MAX);
			continue;
		}
		double v = get_number(given, e);
		if (e->type == VBIX_PT_ENUM_OR_REAL) {
			if (given->tmd_damping != VBIX_TMDDAMP_VALUE)
				continue;
			v = given->tmd_zeta_value;
		}
		if (isnan(v) && e->auto_desc)
			continue;
		int rc = check_number(e, v, err);
		if (rc)
			return rc;
	}
	/* positions as the model will see them */
	vbix_params resolved = *given;
	vbix_params_resolve_positions(&resolved);
	const vbix_params *p = &resolved;
	for (int k = 0; k < VBIX_MAX_CRACKS; k++) {
		double d = p->crack[k].depth, x = p->crack[k].x;
		char key[24];
		snprintf(key, sizeof key, k ? "crack%d.x" : "crack.x", k + 1);
		if (d <= 0)
			continue;
		if (!(x > 0 && x < p->L))
			return vbix_fail(err, VBIX_EINPUT,
					 "%s = %g m: a crack must lie strictly inside the span (0, %g) m", key, x,
					 p->L);
		for (int j = 0; j < k; j++) {
			if (p->crack[j].depth > 0 && fabs(p->crack[j].x - x) <= 1e-9 * p->L) {
				char other[24];
				snprintf(other, sizeof other, j ? "crack%d.x" : "crack.x", j + 1);
				return vbix_fail(err, VBIX_EINPUT,
						 "%s = %g m: two cracks at one place (%s = %g m); merge them or "
						 "move one",
						 key, x, other, p->crack[j].x);
			}
		}
	}
	for (int i = 0; i < p->tmd_count; i++) {
		double x = p->tmd[i].x;
		if (!(x >= 0 && x <= p->L)) {
			char key[16];
			snprintf(key, sizeof key, i ? "tmd%d.x" : "tmd.x", i + 1);
			return vbix_fail(err, VBIX_EINPUT, "%s = %g m: a TMD must be on the span [0, %g] m", key, x,
					 p->L);
		}
	}
	if (p->tmd_spread > 0 && p->tmd_count < 2)
		return vbix_fail(err, VBIX_EINPUT,
				 "tmd.spread = %g with tmd.count = %d: a frequency spread needs at least 2 TMDs "
				 "(give tmd.count >= 2 or tmd.spread = 0)",
				 p->tmd_spread, p->tmd_count);
	if (!(p->x_obs >= 0 && p->x_obs <= p->L))
		return vbix_fail(err, VBIX_EINPUT,
				 "sim.x_obs = %g m: the observation point must be on the span [0, %g] m", p->x_obs,
				 p->L);
	if (!(p->x0 < p->L))
		return vbix_fail(err, VBIX_EINPUT,
				 "vehicle.x0 = %g m: the vehicle must start before the end of the span (< %g m)",
				 p->x0, p->L);
	if (p->v0 <= 0 && p->acc <= 0)
		return vbix_fail(err, VBIX_EINPUT,
				 "vehicle.v0 = %g m/s with vehicle.a = %g m/s^2: the vehicle never moves (give v0 "
				 "> 0 or a > 0)",
				 p->v0, p->acc);
	int rc = validate_road(p, err);
	if (rc)
		return rc;
	if (p->acc < 0) {
		double x_stop = p->x0 + p->v0 * p->v0 / (2.0 * -p->acc);
		if (x_stop <= 0)
			return vbix_fail(err, VBIX_EINPUT,
					 "vehicle.a = %g m/s^2: the vehicle brakes to a stop at x = %.4g m, before "
					 "the span "
					 "(it needs a > %.4g m/s^2 from v0 = %g m/s at x0 = %g m)",
					 p->acc, x_stop, p->x0 < 0 ? -p->v0 * p->v0 / (2.0 * -p->x0) : 0.0, p->v0,
					 p->x0);
	}
	return VBIX_OK;
}
