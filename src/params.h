/* The parameter set of one vbix case and the registry that describes every
 * parameter once: key, unit, default, allowed range, description. The CLI,
 * presets, the TUI and Lua all read and write parameters through it. */
#ifndef VBIX_PARAMS_H
#define VBIX_PARAMS_H

#include <stddef.h>

#include "status.h"

#define VBIX_MAX_CRACKS 8
#define VBIX_MAX_TMDS 8
#define VBIX_MAX_MODES 50

enum vbix_crack_model {
	VBIX_CRACK_NARKIS_SEED,
	VBIX_CRACK_NARKIS_DELTA2,
	VBIX_CRACK_OSTACHOWICZ_KRAWCZUK,
	VBIX_CRACK_RIZOS
};

enum vbix_vehicle_model { VBIX_VEHICLE_QUARTER_CAR, VBIX_VEHICLE_FORCE };

enum vbix_tmd_rule {
	VBIX_TUNE_GHOSH_BASU,
	VBIX_TUNE_GHOSH_BASU_EQ34,
	VBIX_TUNE_GHOSH_BASU_EQ35,
	VBIX_TUNE_GHOSH_BASU_EQ36,
	VBIX_TUNE_DEN_HARTOG,
	VBIX_TUNE_WARBURTON_WHITE_NOISE
};

enum vbix_tmd_damping {
	VBIX_TMDDAMP_SQRT_MU_HALF,
	VBIX_TMDDAMP_DEN_HARTOG,
	VBIX_TMDDAMP_WARBURTON_WHITE_NOISE,
	VBIX_TMDDAMP_VALUE /* tmd_zeta_value holds the damping ratio */
};

enum vbix_tune_to { VBIX_TUNE_TO_INTACT, VBIX_TUNE_TO_DAMAGED };

/* One case, in SI units. A NaN in a field flagged "auto" in the registry
 * means "resolve automatically" (midspan, passage length, step from the
 * highest frequency); vbix_model_new resolves it. */
typedef struct {
	/* bridge */
	double L, E, I, rho, A, h, zeta;
	/* cracks: depth 0 = no crack; crack[0] is crack.*, crack[k] is crack<k+1>.* */
	struct {
		double depth, x;
	} crack[VBIX_MAX_CRACKS];
	int crack_model;
	/* vehicle */
	int vehicle_model;
	double mb, mw, kb, cb, kw, cw, v0, acc, x0;
	/* TMDs: tmd[0] is tmd.*, tmd[k] is tmd<k+1>.*; mass/k/c 0 = from the rules */
	int tmd_count;
	double tmd_mu;
	struct {
		double x, mass, k, c;
	} tmd[VBIX_MAX_TMDS];
	int tmd_rule;
	int tmd_damping;
	double tmd_zeta_value;
	int tmd_tune_to;
	/* simulation */
	int modes;
	double dt, t_free, x_obs;
	int convective;
} vbix_params;

typedef enum {
	VBIX_PT_REAL,
	VBIX_PT_INT,
	VBIX_PT_ENUM,       /* int field, value is an index into choices */
	VBIX_PT_BOOL,       /* int field, 0 or 1; accepts on/off, true/false, yes/no */
	VBIX_PT_ENUM_OR_REAL /* tmd.damping: a rule name or a number (stored in tmd_zeta_value) */
} vbix_ptype;

typedef struct {
	const char *key;   /* e.g. "bridge.L" */
	const char *unit;  /* SI unit, "" when dimensionless */
	vbix_ptype type;
	double def;        /* default, SI; NaN = auto (see auto_desc) */
	double min, max;   /* allowed range for REAL/INT */
	int min_open, max_open; /* 1 = the bound itself is not allowed */
	const char *const *choices; /* ENUM: NULL-terminated names */
	const char *auto_desc;      /* what "auto" (NaN) means, or NULL if not allowed */
	const char *desc;           /* one line */
	size_t offset;              /* of the field in vbix_params */
	const char *group;          /* "bridge", "crack", ... for front-ends */
	int front;                  /* 1 = shown in front in the TUI */
} vbix_param_info;

/* The registry, in a stable order (bridge, crack, vehicle, tmd, sim). */
const vbix_param_info *vbix_registry(size_t *count);

/* The entry for key, or NULL. */
const vbix_param_info *vbix_param_find(const char *key);

/* The registered key closest to key (edit distance), for "did you mean". */
const char *vbix_param_suggest(const char *key);

/* Fills p with every registry default (the `pakrashi` case). */
void vbix_params_default(vbix_params *p);

/* Parses text (a number with an optional unit such as "80km/h", "18m",
 * "35GPa", "3%", "0.4L" for a fraction of the current span, "auto", or an
 * enum name) and stores it under key after range checking. */
int vbix_param_set(vbix_params *p, const char *key, const char *text, vbix_error *err);

/* Stores a number (SI; enum index for ENUM) under key after range checking. */
int vbix_param_set_number(vbix_params *p, const char *key, double value, vbix_error *err);

/* Reads the value under key as a number (SI; enum index; NaN = auto). */
int vbix_param_get(const vbix_params *p, const char *key, double *value, vbix_error *err);

/* Formats the value under key as text ("0.2", "narkis_seed", "auto"). */
int vbix_param_format(const vbix_params *p, const char *key, char *buf, size_t size);

/* Formats the registry default of e as text. */
void vbix_param_format_default(const vbix_param_info *e, char *buf, size_t size);

/* Formats the allowed range of e ("(0, 1)", "1..50", "narkis_seed|rizos"). */
void vbix_param_format_range(const vbix_param_info *e, char *buf, size_t size);

/* Replaces the "auto" positions with their values: tmd.x and sim.x_obs at
 * midspan, tmd<k>.x at tmd.x. */
void vbix_params_resolve_positions(vbix_params *p);

/* Cross-parameter checks (a crack strictly inside the span, distinct crack
 * locations, TMD and observation point on the span, a vehicle that reaches
 * the span, dt not too large, ...). */
int vbix_params_validate(const vbix_params *p, vbix_error *err);

/* Parses a number with an optional unit for a parameter of the given SI
 * unit; span is used for the "L" suffix. Returns 0 on success. */
int vbix_parse_quantity(const char *text, const char *si_unit, double span, double *out, vbix_error *err);

#endif
