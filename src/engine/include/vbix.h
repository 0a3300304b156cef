/* The vbix engine's public interface: a cracked simply supported beam, an
 * accelerating vehicle and tuned mass dampers (docs/physics.md). This is the
 * one header a front-end includes; the engine's internal headers live beside
 * its sources, on a private include path. All quantities are SI. */
#ifndef VBIX_H
#define VBIX_H

#include <stddef.h>

#define VBIX_VERSION "0.1.0"

/* ---- status codes and messages ---- */

/* Error reporting for the vbix engine: every fallible call returns a status
 * code and, when given a vbix_error, a one-line message naming the cause. */

typedef enum {
	VBIX_OK = 0,
	VBIX_EINPUT = 1,   /* a parameter or argument is out of range or malformed */
	VBIX_ENUMERIC = 2, /* the numerics failed (root not found, singular system, NaN) */
	VBIX_ENOMEM = 3,   /* an allocation failed */
	VBIX_ECANCEL = 4   /* the caller asked to stop (sweep cancellation) */
} vbix_status;

typedef struct {
	vbix_status code;
	char msg[320];
} vbix_error;

/* Records code and a printf-style message in err (which may be NULL) and
 * returns code, so callers can write `return vbix_fail(err, ...)`. */
int vbix_fail(vbix_error *err, vbix_status code, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* Clears err to VBIX_OK with an empty message. */
void vbix_error_clear(vbix_error *err);

/* ---- the parameter registry ---- */

/* The parameter set of one vbix case and the registry that describes every
 * parameter once: key, unit, default, allowed range, description. The CLI,
 * presets, the TUI and Lua all read and write parameters through it. */



#define VBIX_MAX_CRACKS 8
#define VBIX_MAX_TMDS 8
#define VBIX_MAX_MODES 50
#define VBIX_MAX_AXLES 5
#define VBIX_MAX_ENVELOPE 201 /* points of a load-effect envelope (sim.envelope) */

enum vbix_crack_model {
	VBIX_CRACK_NARKIS_SEED,
	VBIX_CRACK_NARKIS_DELTA2,
	VBIX_CRACK_OSTACHOWICZ_KRAWCZUK,     /* Tada's pure-bending F(s) integrated */
	VBIX_CRACK_RIZOS,                    /* Rizos, Aspragathos & Dimarogonas (1990): 5.346 (h/L) J */
	VBIX_CRACK_OSTACHOWICZ_KRAWCZUK_1991 /* their single-edge f(delta) polynomial */
};

enum vbix_vehicle_model {
	VBIX_VEHICLE_QUARTER_CAR,
	VBIX_VEHICLE_FORCE,
	VBIX_VEHICLE_HALF_CAR, /* body bounce + pitch on axles 1 and 2 */
	VBIX_VEHICLE_TRUCK2,   /* the same 4-DOF model, a rigid two-axle lorry */
	VBIX_VEHICLE_TRUCK5    /* tractor (axles 1, 2) + semi-trailer (axles 3-5) on a fifth wheel */
};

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

/* sim.start: how a vehicle that starts on the span (0 < x0 < L) starts:
 * from the static equilibrium of the coupled system, or on the undeflected
 * beam with the load applied at once (a step load). x0 <= 0: always at rest. */
enum vbix_start { VBIX_START_STATIC, VBIX_START_REST };

/* sim.integrator: each beam mode stepped by its exact propagator under a
 * load linear over the step (the default), or Newmark's average
 * acceleration throughout (for comparison). */
enum vbix_integrator { VBIX_INTEGRATOR_EXACT, VBIX_INTEGRATOR_NEWMARK };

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
	/* multi-axle vehicles: body[0] is vehicle.body.* (the tractor of truck5),
	 * body[1] vehicle.trailer.*; x are distances (m) behind the front axle */
	struct {
		double m, I, x; /* kg, kg m^2, m (centre of mass) */
	} body[2];
	double hitch_x; /* m, fifth wheel behind the front axle (truck5) */
	struct {
		double d, m, ks, cs, kt, ct; /* m behind axle 1, kg, N/m, N s/m, N/m, N s/m */
	} axle[VBIX_MAX_AXLES];
	int moving_force; /* 1: every axle a constant force of its static load */
	/* road roughness (ISO 8608); road_gd 0 = smooth */
	int road_class; /* 0 = none, 1..8 = A..H */
	double road_gd, road_n_min, road_n_max, road_patch, road_runup;
	int road_seed;
	char road_file[256]; /* "" = generated; VBIX_PARAM_STRING_MAX bytes */
	/* TMDs: tmd[0] is tmd.*, tmd[k] is tmd<k+1>.*; mass/k/c 0 = from the rules */
	int tmd_count;
	double tmd_mu;
	struct {
		double x, mass, k, c;
	} tmd[VBIX_MAX_TMDS];
	int tmd_rule;
	double tmd_nu;     /* omega_z / omega_1 (tmd.nu); NaN = from tmd_rule */
	double tmd_spread; /* beta of tmd.spread: omega_j = omega_c (1 + (j - (n+1)/2) beta / (n - 1)) */
	int tmd_damping;
	double tmd_zeta_value;
	int tmd_tune_to;
	/* simulation */
	int modes;
	double dt, t_free, x_obs;
	int convective;
	int start;      /* enum vbix_start */
	int integrator; /* enum vbix_integrator */
	int envelope; /* points of the moment and shear envelope along the span (sim.envelope) */
} vbix_params;

typedef enum {
	VBIX_PT_REAL,
	VBIX_PT_INT,
	VBIX_PT_ENUM,         /* int field, value is an index into choices */
	VBIX_PT_BOOL,         /* int field, 0 or 1; accepts on/off, true/false, yes/no */
	VBIX_PT_ENUM_OR_REAL, /* tmd.damping: a rule name or a number (stored in tmd_zeta_value) */
	VBIX_PT_STRING        /* text (road.file): a char array of VBIX_PARAM_STRING_MAX bytes, "" = none;
				 read it with vbix_param_format, write it with vbix_param_set */
} vbix_ptype;

/* Size of a VBIX_PT_STRING field (the text and its terminating NUL). */
#define VBIX_PARAM_STRING_MAX 256

typedef struct {
	const char *key;  /* e.g. "bridge.L" */
	const char *unit; /* SI unit, "" when dimensionless */
	vbix_ptype type;
	double def;                 /* default, SI; NaN = auto (see auto_desc) */
	double min, max;            /* allowed range for REAL/INT */
	int min_open, max_open;     /* 1 = the bound itself is not allowed */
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

/* Reads the value under key as a number (SI; enum index; NaN = auto). A
 * string parameter has no number: *value = NaN and VBIX_EINPUT. */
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

/* ---- crack flexibility ---- */

/* Crack flexibility models: the non-dimensional flexibility
 * theta = E I / (K_t L) of an open crack of depth ratio delta = c/h. */

/* Model names in enum vbix_crack_model order, NULL-terminated. */
extern const char *const vbix_crack_model_names[];

/* theta for the given model, depth ratio delta in [0, 1), beam depth h (m)
 * and span L (m); 0 for delta = 0. */
double vbix_crack_theta(int model, double delta, double h, double L);

/* ---- TMD tuning rules ---- */

/* Tuning rules for a TMD on the first beam mode (docs/physics.md §5). */

/* Rule names in enum vbix_tmd_rule order, NULL-terminated. */
extern const char *const vbix_tmd_rule_names[];

/* Damping rule names in enum vbix_tmd_damping order (without the numeric
 * choice), NULL-terminated. */
extern const char *const vbix_tmd_damping_names[];

/* Tuning ratio nu = omega_z / omega_1 for mass ratio mu and beam damping
 * ratio zeta under rule (enum vbix_tmd_rule); NaN if the rule's square root
 * has a negative argument. */
double vbix_tmd_nu(int rule, double mu, double zeta);

/* TMD damping ratio for mass ratio mu under rule (enum vbix_tmd_damping,
 * not VBIX_TMDDAMP_VALUE). */
double vbix_tmd_zeta(int rule, double mu);

/* ---- the model ---- */

/* A resolved vbix case: the parameters checked, the cracked beam's modes
 * computed, the vehicle's kinematics and the TMDs designed. Front-ends build
 * one with vbix_model_new and pass it to vbix_run or vbix_simulate. */


typedef struct vbix_model vbix_model;

typedef struct {
	int n;               /* 1-based mode number */
	double omega;        /* rad/s, cracked beam */
	double f_hz;         /* Hz */
	double omega_intact; /* rad/s */
	double ratio;        /* omega / omega_intact */
	double lambda;       /* 1/m, lambda^4 = m omega^2 / (E I) */
	double K;            /* m, integral of Phi^2 over the span */
	double modal_mass;   /* kg, rho A K */
} vbix_mode_info;

typedef struct {
	double x;    /* m */
	double mass; /* kg */
	double k;    /* N/m */
	double c;    /* N s/m */
	double nu;   /* omega_z / omega_1 of the intact beam (tune_to = damaged: the paper's nu_m) */
	double zeta; /* damping ratio of the TMD */
	double f_hz; /* Hz, omega_z / 2 pi */
	double mu;   /* mass ratio against the intact modal mass m L / 2 */
} vbix_tmd_info;

typedef struct {
	double t_entry; /* s, when the front reaches x = 0 (0 if x0 >= 0) */
	double t_exit;  /* s, when it leaves x = L; NaN if it never leaves */
	int stopped;    /* 1 if it stops on the span */
	double t_stop;  /* s, NaN unless stopped */
	double x_end;   /* m, position at the end of the passage (L or stop point) */
	double t_end;   /* s, end of the passage phase (exit or stop) */
	double t_total; /* s, passage plus free phase */
	double t_free;  /* s, resolved length of the free phase */
} vbix_kinematics;

/* Validates p, computes the modes of the cracked beam and designs the TMDs. */
int vbix_model_new(const vbix_params *p, vbix_model **out, vbix_error *err);

/* Releases a model (NULL is fine). */
void vbix_model_free(vbix_model *m);

/* The parameters with every "auto" value resolved (SI). */
const vbix_params *vbix_model_params(const vbix_model *m);

/* Number of modes kept. */
int vbix_model_nmodes(const vbix_model *m);

/* Mode j (0-based). */
const vbix_mode_info *vbix_model_mode(const vbix_model *m, int j);

/* Number of TMDs (0 when tmd.count = 0 or tmd.mu = 0 with no explicit mass). */
int vbix_model_ntmd(const vbix_model *m);

/* TMD i (0-based). */
const vbix_tmd_info *vbix_model_tmd(const vbix_model *m, int i);

/* Mode shape j (0-based) at x (m): d[0] = Phi, d[1] = Phi' (1/m),
 * d[2] = Phi'' (1/m^2), d[3] = Phi''' (1/m^3), normalised so that the sin
 * coefficient of the left segment is 1. At a crack the left limit is used. */
void vbix_model_shape(const vbix_model *m, int j, double x, double d[4]);

/* The vehicle's passage: entry, exit or stop, free phase. */
const vbix_kinematics *vbix_model_kinematics(const vbix_model *m);

/* Vehicle weight P, N: its total mass times g (the force for the `force` model). */
double vbix_model_weight(const vbix_model *m);

/* Number of axles; fills load[] with their static loads (N) and d[] with
 * their distances behind axle 1 (m), VBIX_MAX_AXLES each (either may be NULL). */
int vbix_model_axles(const vbix_model *m, double *load, double *d);

/* Static midspan deflection of the intact beam under P at midspan,
 * P L^3 / (48 E I), m. */
double vbix_model_static_deflection(const vbix_model *m);

/* Time step used by the integrator, s (resolved from sim.dt): the
 * passage's, and the free phase's (the same, or smaller). */
double vbix_model_dt(const vbix_model *m);
double vbix_model_dt_free(const vbix_model *m);

/* The number of steps of a run: the passage's and in all (passage and
 * free phase). */
void vbix_model_steps(const vbix_model *m, long *n_passage, long *n_total);

/* Non-fatal remarks found while building (e.g. a dt that under-resolves the
 * highest mode); empty string if none. */
const char *vbix_model_warning(const vbix_model *m);

/* ---- the road ---- */

/* The road profile the vehicle drives on (docs/physics.md §10.1): smooth,
 * an ISO 8608 realisation (road.class or road.gd, road.seed) or a file
 * (road.file), built once per model over the range the vehicle covers. */

/* The road of a model (docs/physics.md §10.1), for the "road" schema. */
typedef struct {
	int rough;     /* 0 = the smooth road (every other field then describes nothing) */
	int from_file; /* 1 = read from road.file, 0 = an ISO 8608 realisation */
	char cls[4];   /* ISO 8608 class letter of gd ("A".."H"), "-" below class A or from a file */
	double gd;     /* m^3, Gd(n0) (generated only, else NaN) */
	double n_min;  /* cycles/m, band (generated only, else NaN) */
	double n_max;  /* cycles/m */
	int seed;      /* road.seed (generated only) */
	double sigma;  /* m, sqrt(Gd(n0) n0^2 (1/n_min - 1/n_max)), the ensemble RMS (generated only) */
	double rms;    /* m, RMS of this realisation's elevation over [x_from, x_to] (after the patch average) */
	double patch;  /* m, tyre-patch length */
	double runup;  /* m, run-up driven at v0 before vehicle.x0 */
	double x_from; /* m, start of the road built */
	double x_to;   /* m, end of the road built */
	int lines;     /* spectral lines of the realisation (generated only) */
} vbix_road_summary;

/* Samples the model's road elevation (m, positive up, after the tyre-patch
 * average) at x_from + i dx, i = 0 .. n-1 (m), into x[i] (may be NULL) and
 * elev[i]; the smooth road gives zeros. dx > 0 and the samples must lie in
 * the range built (vbix_model_road_range) unless the road is smooth;
 * VBIX_EINPUT otherwise, naming the ranges. */
int vbix_model_road(const vbix_model *m, double x_from, double dx, size_t n, double *x, double *elev,
		    vbix_error *err);

/* The range (m) the model's road covers: from the start of the run-up to
 * past the end of the passage (the smooth road: from vehicle.x0 - road.runup
 * to the end of the passage). */
void vbix_model_road_range(const vbix_model *m, double *x_from, double *x_to);

/* Describes the model's road (class, Gd(n0), band, seed, sigma and the RMS
 * of the realisation, run-up, file or generated). */
void vbix_model_road_summary(const vbix_model *m, vbix_road_summary *s);

/* ---- runs, peaks and histories ---- */

/* The coupled time response of a model: peaks over the passage, the free
 * phase and overall, with and without the TMDs, control percentages, and
 * optionally the full time histories. */



/* Peak quantities, each the maximum absolute value (bridge at sim.x_obs). */
enum vbix_peak {
	VBIX_BRIDGE_DISP, /* m */
	VBIX_BRIDGE_VEL,  /* m/s */
	VBIX_BRIDGE_ACC,  /* m/s^2 */
	VBIX_BODY_DISP,
	VBIX_BODY_VEL,
	VBIX_BODY_ACC,
	VBIX_WHEEL_DISP,
	VBIX_WHEEL_VEL,
	VBIX_WHEEL_ACC,
	VBIX_MOMENT, /* N m, bending moment at sim.x_obs (sagging positive) */
	VBIX_SHEAR,  /* N, shear force at sim.x_obs */
	VBIX_NPEAK
};

/* Names ("bridge_disp", ...) and units ("m", "m/s", "m/s^2") of the peaks. */
extern const char *const vbix_peak_names[VBIX_NPEAK];
extern const char *const vbix_peak_units[VBIX_NPEAK];

typedef struct {
	double v[VBIX_NPEAK];
} vbix_peaks;

typedef struct {
	vbix_peaks passage, free, overall;
	double min_contact_force;              /* N, over the time the vehicle is on the span */
	double max_stroke[VBIX_MAX_TMDS];      /* m, max |z_i - w(x_i)| over the run */
	int ntmd;                              /* TMDs in this case (0 for no_tmd) */
	double peak_time[VBIX_NPEAK];          /* s, when the overall peak occurs */
	int naxles;                            /* axles of the vehicle */
	double axle_min_force[VBIX_MAX_AXLES]; /* N, each axle's minimum contact force on the span */
	int liftoff_axle;                      /* 1-based axle whose contact force goes most negative; 0 none */
	/* load effects (docs/physics.md, load effects) */
	int ncracks; /* cracks of the beam (depth > 0), in the order crack, crack2, ... */
	/* N m, the largest (sagging, the crack opens) bending moment at each
	 * crack over the run */
	double crack_moment[VBIX_MAX_CRACKS];
	/* N m, the largest |moment at sim.x_obs| of the axles' static loads at
	 * their positions over the passage */
	double static_moment;
	/* passage peak |moment at sim.x_obs| / static_moment; NaN when that is 0 */
	double moment_daf;
} vbix_case_result;

typedef struct {
	vbix_case_result no_tmd;
	vbix_case_result tmd; /* valid when has_tmd */
	int has_tmd;
	/* 100 (peak_without - peak_with) / peak_without; 0 when the peak without is 0 */
	vbix_peaks control_passage, control_free, control_overall;
	/* overall peaks of the intact beam without TMD, same vehicle (the
	 * paper's normalisation); valid when has_intact (vbix_run_intact) */
	vbix_peaks intact;
	int has_intact;
} vbix_run_result;

/* Time histories: one row per step, columns named with units. Columns are
 * t, x_v, v_v, bridge_disp/vel/acc, body_*, wheel_*, contact_force,
 * then tmd<i>_disp and tmd<i>_stroke per TMD, then mode<j>_disp per mode
 * (the contribution Phi_j(x_obs) q_j of mode j to the bridge displacement). */
typedef struct {
	size_t nrows; /* rows stored (or, streaming, sent to the sink) */
	int ncols;
	double *data;      /* row-major, nrows * ncols; NULL when streamed */
	char (*names)[24]; /* ncols names */
	char (*units)[12]; /* ncols units */
	size_t cap;        /* rows allocated */
	size_t every;      /* steps between two rows (1 = every step) */
} vbix_history;

/* The default limit on a stored history, bytes (1 GiB). */
#define VBIX_HISTORY_MAX_BYTES ((size_t)1 << 30)

/* The envelope of the load effects of one case: the largest and smallest
 * bending moment (sagging positive) and shear force over the whole run at n
 * points x[i] = i L / (n - 1) along the span (n = sim.envelope). The shear
 * at a point where a load acts is the shear just to its left. */
typedef struct {
	int n;
	double x[VBIX_MAX_ENVELOPE];     /* m */
	double m_max[VBIX_MAX_ENVELOPE]; /* N m */
	double m_min[VBIX_MAX_ENVELOPE]; /* N m */
	double v_max[VBIX_MAX_ENVELOPE]; /* N */
	double v_min[VBIX_MAX_ENVELOPE]; /* N */
} vbix_envelope;

/* Options for a history: decimation, a memory limit, streaming, the
 * load-effect envelope. */
typedef struct {
	/* keep one step in `every` (0 or 1: every step): rows are the steps
	 * k = 0, every, 2 every, ...; the first row (t = 0) is always kept */
	size_t every;
	/* refuse a STORED history larger than this (vbix_history_bytes), before
	 * integrating, with VBIX_ENOMEM and a message giving the bytes needed
	 * and the limit; 0 = VBIX_HISTORY_MAX_BYTES. Not applied to a sink. */
	size_t max_bytes;
	/* when set, rows are streamed to sink as the run proceeds and not
	 * stored: h->data stays NULL, h->nrows counts the rows sent, names and
	 * units are filled before the first row (layout is the history itself).
	 * A non-zero return stops the run: vbix_simulate then returns that code
	 * with a generic message in err (err->code the same), which the sink's
	 * owner may overwrite with its own. */
	int (*sink)(void *ctx, const vbix_history *layout, const double *row);
	void *ctx;
	/* when set, filled with the case's envelope (costs about sim.envelope
	 * times the moment at sim.x_obs per step); works with or without a
	 * history. Valid after a successful run. */
	vbix_envelope *envelope;
	/* 1: the mode columns hold the modal coordinates q_j themselves (named
	 * q<j>, m), not Phi_j(x_obs) q_j, so that the deflection anywhere on the
	 * span is w(x, t) = sum_j vbix_model_shape(j, x)[0] q_j(t) */
	int modal;
} vbix_history_opts;

/* Bytes a stored history of this model's case (with_tmd as vbix_simulate)
 * takes with this decimation (0 or 1 = every step): the data rows plus the
 * column names and units, so a front-end can check a cap first. */
size_t vbix_history_bytes(const vbix_model *m, int with_tmd, size_t every);

/* Column index of name in h, or -1. */
int vbix_history_col(const vbix_history *h, const char *name);

/* Releases the arrays of h (h itself is the caller's). */
void vbix_history_free(vbix_history *h);

/* Integrates one case. with_tmd = 0 ignores the model's TMDs. hist may be
 * NULL (peaks only, fastest). Same as vbix_simulate_opts with opts NULL
 * (every step kept, the default memory limit). */
int vbix_simulate(const vbix_model *m, int with_tmd, vbix_case_result *res, vbix_history *hist, vbix_error *err);

/* As vbix_simulate, with history options (opts NULL = defaults). On any
 * failure hist is released and left empty (freeing it again is harmless).
 * A state that stops being finite ends the run with VBIX_ENUMERIC and a
 * message naming the quantity, the time and the step. */
int vbix_simulate_opts(const vbix_model *m, int with_tmd, vbix_case_result *res, vbix_history *hist,
		       const vbix_history_opts *opts, vbix_error *err);

/* Runs the case without TMD and, when the model has TMDs, with them, and
 * computes the control percentages. hist_no/hist_tmd may be NULL. Same as
 * vbix_run_opts with both options NULL. */
int vbix_run(const vbix_model *m, vbix_run_result *res, vbix_history *hist_no, vbix_history *hist_tmd,
	     vbix_error *err);

/* As vbix_run, with options for each case's history (NULL = defaults).
 * hist_tmd is left empty when the model has no TMD; on any failure both
 * histories are released and left empty. */
int vbix_run_opts(const vbix_model *m, vbix_run_result *res, vbix_history *hist_no,
		  const vbix_history_opts *opts_no, vbix_history *hist_tmd, const vbix_history_opts *opts_tmd,
		  vbix_error *err);

/* Fills res->intact with the overall peaks of the same case on the intact
 * beam without TMD (every crack depth set to 0); res comes from vbix_run,
 * whose no-TMD case already is that when the beam has no crack. */
int vbix_run_intact(const vbix_model *m, vbix_run_result *res, vbix_error *err);

/* ---- sweeps ---- */

/* Parametric sweeps: the full grid of several parameters varied together,
 * each point a vbix_run, computed on several threads, rows in a fixed
 * (row-major, first axis slowest) order whatever the thread count. */



#define VBIX_SWEEP_MAX_AXES 8
#define VBIX_SWEEP_MAX_ROWS 100000 /* larger grids are refused */

typedef struct {
	char key[48];   /* registry key */
	int n;          /* number of values */
	double *values; /* SI (enum index for ENUM) */
} vbix_sweep_axis;

typedef struct {
	double values[VBIX_SWEEP_MAX_AXES]; /* this row's value on each axis */
	vbix_run_result result;
	vbix_status status; /* VBIX_OK, or why this point failed */
	char msg[320];
	size_t index; /* its grid index: 0-based, row-major (first axis slowest) */
} vbix_sweep_row;

/* Parses "START:STOP:STEP" or "V1,V2,..." (units allowed, as --set) for key
 * into axis; span is the current bridge.L for the "L" suffix. */
int vbix_sweep_axis_parse(const char *key, const char *text, double span, vbix_sweep_axis *axis, vbix_error *err);

/* Releases axis->values. */
void vbix_sweep_axis_free(vbix_sweep_axis *axis);

/* Progress callback: called from worker threads with the rows done so far;
 * return non-zero to cancel. May be NULL. */
typedef int (*vbix_sweep_progress)(void *ctx, size_t done, size_t total);

/* Runs the grid over base. jobs <= 0 means one per core. *rows (nrows of
 * them, caller frees with free()) are filled in grid order. A point that
 * fails (e.g. a crack outside the span) keeps its status and message and
 * does not stop the sweep; invalid axes or a grid above
 * VBIX_SWEEP_MAX_ROWS fail the whole call. */
int vbix_sweep(const vbix_params *base, const vbix_sweep_axis *axes, int naxes, int jobs,
	       vbix_sweep_progress progress, void *ctx, vbix_sweep_row **rows, size_t *nrows, vbix_error *err);

/* Checks the axes (1 to VBIX_SWEEP_MAX_AXES known keys, none twice, at most
 * VBIX_SWEEP_MAX_ROWS points) and gives the number of grid rows in *nrows. */
int vbix_sweep_size(const vbix_sweep_axis *axes, int naxes, size_t *nrows, vbix_error *err);

/* The value on each axis of grid row index (< the grid size), into values[naxes]. */
void vbix_sweep_row_values(const vbix_sweep_axis *axes, int naxes, size_t index, double *values);

/* Called once per finished row, one call at a time (under the sweep's lock,
 * from whichever thread ran it), in the order rows finish, which is not the
 * grid order with several threads; row->index says which it is. row is only
 * valid during the call. Return non-zero to stop the sweep: rows already
 * running finish without further calls, and vbix_sweep_run returns
 * VBIX_ECANCEL. */
typedef int (*vbix_sweep_row_done)(void *ctx, const vbix_sweep_row *row);

/* How vbix_sweep_run runs (zero-initialise, then set what you need). */
typedef struct {
	int jobs; /* threads; <= 0: one per core */
	/* run only these grid indices (each < the grid size), started in this
	 * order; NULL: every row of the grid. nindex may be 0 (nothing to run). */
	const size_t *index;
	size_t nindex;
	vbix_sweep_row_done row_done; /* may be NULL */
	vbix_sweep_progress progress; /* may be NULL; total is the number of rows run */
	void *ctx;                    /* for row_done and progress */
} vbix_sweep_opts;

/* The general sweep: the rows of opts->index (or the whole grid) over base,
 * each handed to opts->row_done as it finishes. With rows non-NULL, *rows
 * (*nrows of them, free()) also keeps them in the order of opts->index (grid
 * order without it); with rows NULL nothing is kept, so memory does not grow
 * with the grid. A row's result depends only on base, the axes and its grid
 * index: not on the threads, the subset or the order. opts NULL = every row
 * on one thread per core. vbix_sweep is this with jobs, progress and ctx. */
int vbix_sweep_run(const vbix_params *base, const vbix_sweep_axis *axes, int naxes, const vbix_sweep_opts *opts,
		   vbix_sweep_row **rows, size_t *nrows, vbix_error *err);

/* ---- the result schema ---- */

/* Every result field, listed once: its name (the JSON key and the Lua
 * field), SI unit, a short label, a description and where it lives in its
 * record. The JSON and CSV writers, the Lua result tables, the command line's
 * text tables and the explorer's results pane are produced from these
 * tables, so adding a result field is one line in schema.c. */

typedef enum {
	VBIX_FIELD_REAL,    /* double; NaN means "none" (null in JSON, absent in Lua) */
	VBIX_FIELD_INT,     /* int */
	VBIX_FIELD_BOOL,    /* int, 0 or 1 */
	VBIX_FIELD_PEAKS,   /* vbix_peaks: one value per peak quantity (vbix_schema_peaks) */
	VBIX_FIELD_PER_TMD, /* double[VBIX_MAX_TMDS], one per TMD of the case; absent without TMDs */
	VBIX_FIELD_ARRAY,   /* double[], as many as the int at count_offset of the record says (absent when 0) */
	VBIX_FIELD_TEXT     /* a NUL-terminated char array in the record (vbix_field_text) */
} vbix_field_type;

typedef struct {
	const char *name;        /* "f_hz" */
	const char *unit;        /* SI unit, "" if dimensionless; for PEAKS, NULL means each peak's own unit */
	const char *label;       /* short human label, e.g. "frequency" */
	const char *description; /* one sentence */
	vbix_field_type type;
	size_t offset;       /* offset of the value in its record */
	size_t count_offset; /* ARRAY: offset of its int count in the record */
} vbix_field;

typedef struct {
	const char *name;   /* the JSON/Lua object it fills: "modes", "tmd", ... */
	const char *record; /* the C record its offsets refer to */
	const vbix_field *fields;
	int nfields;
} vbix_schema;

/* What a run reports besides its cases, gathered in one record. */
typedef struct {
	double weight; /* N, vehicle weight P */
	int naxles;
	double axle_load[VBIX_MAX_AXLES]; /* N, static axle loads (on rigid ground) */
	double axle_d[VBIX_MAX_AXLES];    /* m, each axle behind axle 1 */
	vbix_kinematics kin;              /* the passage */
	double dt;                        /* s, time step */
	double static_deflection;         /* m, P L^3 / (48 E I) */
	double daf; /* passage peak midspan deflection without TMD / static_deflection; NaN without a run */
	double moment_daf; /* the no-TMD case's moment_daf; NaN without a run */
	vbix_road_summary road; /* the road (schema "road") */
} vbix_summary;

extern const vbix_schema vbix_schema_mode;    /* "modes", over vbix_mode_info */
extern const vbix_schema vbix_schema_tmd;     /* "tmd", over vbix_tmd_info */
extern const vbix_schema vbix_schema_vehicle; /* "vehicle", over vbix_summary */
extern const vbix_schema vbix_schema_run;  /* top-level scalars (dt, static_deflection, daf), over vbix_summary */
extern const vbix_schema vbix_schema_case; /* "cases.no_tmd" / "cases.tmd", over vbix_case_result */
extern const vbix_schema vbix_schema_control; /* "control_pct" (percent), over vbix_run_result */
extern const vbix_schema vbix_schema_peaks;   /* one field per peak quantity, over vbix_peaks */
extern const vbix_schema vbix_schema_road;    /* "road", over vbix_summary (its road member) */

/* Fills s from a model and (optionally, may be NULL) its run. */
void vbix_summarise(const vbix_model *m, const vbix_run_result *r, vbix_summary *s);

/* The value of a REAL, INT or BOOL field of record rec, as a double. */
double vbix_field_number(const vbix_field *f, const void *rec);

/* The text of a TEXT field of rec. */
const char *vbix_field_text(const vbix_field *f, const void *rec);

/* The number of values of an ARRAY field of rec (0 for other types). */
int vbix_field_count(const vbix_field *f, const void *rec);

/* The peaks of a PEAKS field, or the values of a PER_TMD or ARRAY field, of rec. */
const double *vbix_field_array(const vbix_field *f, const void *rec);

/* The unit of peak quantity i in a PEAKS field f ("s" for peak_time). */
const char *vbix_field_peak_unit(const vbix_field *f, int i);

/* Field `name` of schema s, or NULL. */
const vbix_field *vbix_schema_find(const vbix_schema *s, const char *name);

/* ---- statistics over a sweep axis (Monte Carlo) ---- */

/* Sweep rows that differ only by one axis (road.seed for a Monte Carlo over
 * road realisations, but any axis) reduced to statistics of every result
 * quantity: each PEAKS, REAL, PER_TMD and ARRAY field of vbix_schema_case, for the
 * case without and with TMD, and each field of vbix_schema_control. Rows
 * that failed are counted and left out; values that are NaN (absent: the
 * TMD case of a run without TMD, a TMD the case lacks) are not counted. */

/* Statistics of n values, in the quantity's unit. */
typedef struct {
	size_t n;    /* values reduced */
	double mean; /* arithmetic mean; NaN when n = 0 */
	double sd;   /* sample standard deviation, (n - 1) in the denominator; NaN when n < 2 */
	/* 95th percentile, linear interpolation between order statistics
	 * (Hyndman & Fan type 7, the default of R and numpy): with x sorted
	 * ascending and h = 0.95 (n - 1), x[floor h] + (h - floor h)
	 * (x[floor h + 1] - x[floor h]); NaN when n = 0 */
	double p95;
	double min, max; /* NaN when n = 0 */
} vbix_stat;

/* Fills st from the n values x (sorted in place). Non-finite values are
 * the caller's to leave out. */
void vbix_stat_compute(double *x, size_t n, vbix_stat *st);

/* Percentile p (0..1) of n >= 1 values sorted ascending, type 7 as above. */
double vbix_percentile(const double *sorted, size_t n, double p);

/* One reduced quantity: schema, field and element. */
typedef struct {
	const char *group;       /* "no_tmd", "tmd" (vbix_schema_case) or "control_pct" (vbix_schema_control) */
	const vbix_field *field; /* its field: passage, min_contact_force, max_stroke, overall, ... */
	int index;               /* peak (PEAKS), TMD (PER_TMD) or axle (ARRAY) index, 0-based; -1 for REAL */
	const char *unit;        /* SI unit ("%" for control, "s" for peak_time) */
} vbix_stat_quantity;

/* Number of quantities reduced (fixed: it depends on the schema only). */
int vbix_stats_nquantities(void);

/* Describes quantity q (0 <= q < vbix_stats_nquantities()). */
void vbix_stats_quantity(int q, vbix_stat_quantity *info);

/* Writes the name of quantity q, e.g. "tmd.overall.bridge_acc",
 * "no_tmd.min_contact_force", "tmd.max_stroke.1" (TMDs and array
 * elements 1-based),
 * "control_pct.passage.bridge_disp"; returns snprintf's count. */
int vbix_stats_quantity_name(int q, char *buf, size_t size);

/* The quantity named name (as vbix_stats_quantity_name writes it), or -1. */
int vbix_stats_quantity_find(const char *name);

/* Quantity q of one run, or NaN when the run does not have it. */
double vbix_stats_value(int q, const vbix_run_result *r);

/* Stores v as quantity q of r, whatever r->has_tmd and the TMD counts say
 * (for results read back from a file; NaN marks a value absent). */
void vbix_stats_set(int q, vbix_run_result *r, double v);

/* The rows of one group: equal values on every axis but the reduced one. */
typedef struct {
	double values[VBIX_SWEEP_MAX_AXES]; /* the group's value on each axis; NaN on the reduced axis */
	size_t nrows;                       /* rows in the group */
	size_t nfailed;                     /* of them failed (status != VBIX_OK): counted, not reduced */
	const size_t *rows;                 /* the nrows row indices, ascending */
	vbix_stat *stat;                    /* one per quantity (vbix_stats_nquantities) */
} vbix_stats_group;

typedef struct {
	int axis;                 /* index of the reduced axis */
	size_t ngroups;           /* groups, in the order of their first row */
	vbix_stats_group *groups; /* ngroups of them */
	size_t nrows, nfailed;    /* over all groups */
	size_t *index_;           /* private storage */
	vbix_stat *stat_;
} vbix_stats;

/* Groups nrows sweep rows (over naxes axes; only their keys are read) by
 * their values on every axis except `axis` (NULL = "road.seed"), and
 * reduces each group. Values compare exactly. Fails with VBIX_EINPUT when
 * axis is not one of the axes. Free *out with vbix_stats_free. */
int vbix_stats_reduce(const vbix_sweep_axis *axes, int naxes, const char *axis, const vbix_sweep_row *rows,
		      size_t nrows, vbix_stats *out, vbix_error *err);

/* Releases what vbix_stats_reduce allocated (harmless twice). */
void vbix_stats_free(vbix_stats *s);

/* ---- spectra ---- */

/* Amplitude spectra of sampled signals (docs/physics.md §13.1): the
 * mean removed, a window, zero padding to a power of two, a radix-2 FFT,
 * single-sided and divided by the window's coherent gain, so a sinusoid of
 * amplitude A gives a peak of height A. */

enum vbix_window { VBIX_WINDOW_HANN, VBIX_WINDOW_RECT, VBIX_WINDOW_HAMMING };

/* Window names in enum vbix_window order, NULL-terminated. */
extern const char *const vbix_window_names[];

typedef struct {
	int window; /* enum vbix_window */
	int pad;    /* zero padding: the FFT has the next power of two >= pad n points (1..64) */
} vbix_spectrum_opts;

typedef struct {
	size_t n;          /* samples of the record */
	double dt;         /* s, sample step */
	double duration;   /* s, n dt */
	size_t nfft;       /* FFT points after zero padding */
	int window, pad;   /* as asked */
	double df;         /* Hz, bin spacing 1 / (nfft dt) */
	double resolution; /* Hz, 1 / duration: two peaks closer than this merge */
	double mean;       /* the record's mean, removed before the window (signal units) */
	size_t nbins;      /* nfft / 2 + 1 */
	double *f;         /* Hz, k df */
	double *amp;       /* amplitude, signal units */
} vbix_spectrum;

/* A spectral peak: frequency (Hz) and height, between bins by a parabola
 * through the three bins around the local maximum. */
typedef struct {
	double f, amp;
} vbix_peak_found;

/* The spectrum of x[0..n) sampled every dt s (opts NULL: Hann, pad 8). */
int vbix_spectrum_compute(const double *x, size_t n, double dt, const vbix_spectrum_opts *opts, vbix_spectrum *s,
			  vbix_error *err);

/* Releases the arrays of s (harmless twice). */
void vbix_spectrum_free(vbix_spectrum *s);

/* The local maxima of s with f_lo <= f <= f_hi (Hz), the highest first,
 * at most max of them into peaks; returns how many. */
int vbix_spectrum_peaks(const vbix_spectrum *s, double f_lo, double f_hi, vbix_peak_found *peaks, int max);

/* The highest local maximum in [f_lo, f_hi] Hz; VBIX_ENUMERIC (peak NaN)
 * when there is none. */
int vbix_spectrum_peak(const vbix_spectrum *s, double f_lo, double f_hi, vbix_peak_found *peak);

/* ---- drive-by monitoring ---- */

/* The vehicle as a sensor (docs/physics.md §13.1): the spectra of the
 * quarter car's body and wheel accelerations while it is on the span, and
 * of the contact-point response u_c recovered from them, with the expected
 * peaks; the bridge frequency identified from a peak; the damage indicator
 * (its change from the healthy beam) over road seeds. */

enum vbix_driveby_signal {
	VBIX_DB_BODY_ACC,     /* m/s^2, body acceleration */
	VBIX_DB_WHEEL_ACC,    /* m/s^2, wheel acceleration */
	VBIX_DB_CONTACT_DISP, /* m, contact-point response u_c from the vehicle's signals */
	VBIX_DB_CONTACT_ACC,  /* m/s^2, its second derivative (central differences) */
	VBIX_DB_NSIGNAL
};

/* Signal names in enum order ("body_acc", "wheel_acc", "contact_disp",
 * "contact_acc") and units, NULL-terminated. */
extern const char *const vbix_driveby_signal_names[];
extern const char *const vbix_driveby_signal_units[];

typedef struct {
	vbix_spectrum_opts spectrum; /* window and zero padding */
	int signal;                  /* enum vbix_driveby_signal the bridge frequency is identified from */
	double f_lo, f_hi;           /* Hz, band searched for it; NaN: 0.6 .. 1.4 times the intact f1 */
	int with_tmd;                /* 1: the bridge carries the model's TMDs */
} vbix_driveby_opts;

/* Fills o with the defaults: Hann, pad 8, contact_acc, the auto band, no TMD. */
void vbix_driveby_opts_default(vbix_driveby_opts *o);

typedef struct {
	/* the record: the samples with the vehicle on the span */
	size_t n;
	double dt;                     /* s */
	double t_start, t_end;         /* s */
	double *t, *x_v;               /* s, m (n each) */
	double *sig[VBIX_DB_NSIGNAL];  /* n each */
	double *w_c;                   /* m, beam deflection under the wheel (from the modes), n */
	double *r_c;                   /* m, road displacement under the wheel (positive down), n */
	double contact_error;          /* m, max |u_c - (w_c + r_c)| after 5 c_w / k_w: how well u_c was recovered */
	double contact_peak;           /* m, max |w_c + r_c| */
	vbix_spectrum spec[VBIX_DB_NSIGNAL];
	/* expected peaks, Hz */
	double f_vehicle; /* the body (bounce) frequency of the quarter car on rigid ground */
	double f_wheel;   /* its wheel-hop frequency */
	double f_drive;   /* v / L, v the mean speed on the span */
	double f_bridge;  /* f1 of this (cracked) beam */
	double f_intact;  /* f1 of the intact beam */
	double f_minus, f_plus; /* f_bridge -+ v / (2 L) */
	double speed;     /* m/s, mean speed on the span */
	/* identification */
	int signal;
	double f_lo, f_hi;  /* Hz, band searched */
	vbix_peak_found id; /* the highest peak of spec[signal] in the band (f NaN: none) */
} vbix_driveby;

/* Drives the model's quarter car over its beam (without the free phase)
 * and analyses the passage; o NULL = defaults. VBIX_EINPUT for another
 * vehicle model, a bad band or window. Free d with vbix_driveby_free. */
int vbix_driveby_run(const vbix_model *m, const vbix_driveby_opts *o, vbix_driveby *d, vbix_error *err);

/* Releases the arrays of d (harmless twice). */
void vbix_driveby_free(vbix_driveby *d);

/* The damage indicator over road seeds: per seed, the identified frequency
 * of the healthy beam (every crack depth 0) and of the model's beam on the
 * same road, and its change. */
typedef struct {
	int nseeds;               /* seeds run (1 on a smooth road: there is only one road) */
	int *seed;                /* road.seed of each */
	double *f_healthy;        /* Hz, identified, healthy beam */
	double *f_damaged;        /* Hz, identified, the model's beam */
	double *shift;            /* Hz, f_damaged - f_healthy (NaN when a peak was not found) */
	vbix_stat healthy, damaged, shift_stat; /* Hz, over the seeds */
	double f_intact, f_cracked; /* Hz, f1 of the two beams (the modal truth) */
	double rel_shift;         /* mean shift / mean f_healthy */
	double z;                 /* |mean shift| / sd of the shift (NaN for one seed) */
	int detectable;           /* 1 when the mean shift is negative and |mean| > 2 sd (one seed: shift < 0) */
} vbix_driveby_damage;

/* Runs seeds seed0 .. seed0 + nseeds - 1 (1..10000 of them) with jobs
 * threads (<= 0: one per core). Free with vbix_driveby_damage_free. */
int vbix_driveby_damage_run(const vbix_model *m, const vbix_driveby_opts *o, int seed0, int nseeds, int jobs,
			    vbix_driveby_damage *out, vbix_error *err);

/* Releases the arrays of d (harmless twice). */
void vbix_driveby_damage_free(vbix_driveby_damage *d);

/* ---- frequency response ---- */

/* The receptance H(x_obs, x_load, f) = w(x_obs) / F of the beam under a
 * harmonic force F e^{i 2 pi f t} at x_load, exact from the modes kept and
 * the TMD equations (docs/physics.md §13.2):
 * [diag(M_j (omega_j^2 - omega^2 + 2 i zeta omega_j omega)) - sum_i D_i phi_i phi_i^T] q = Phi(x_load),
 * D_i = omega^2 m_i s_i / (s_i - omega^2 m_i), s_i = k_i + i omega c_i. */

typedef struct {
	double re, im; /* m/N */
} vbix_receptance;

/* H at f Hz (f >= 0) for a load at x_load and the response at x_obs (m,
 * on the span); with_tmd = 0 ignores the TMDs. */
int vbix_frf_at(const vbix_model *m, int with_tmd, double x_obs, double x_load, double f, vbix_receptance *h,
		vbix_error *err);

/* H at the n frequencies f[i] into h[i]. */
int vbix_frf(const vbix_model *m, int with_tmd, double x_obs, double x_load, const double *f, size_t n,
	     vbix_receptance *h, vbix_error *err);

/* The local maxima of |H| on the grid f[0..n) (ascending), each refined by
 * golden-section search between its neighbours (|H| = inf exactly at an
 * undamped resonance), in ascending frequency, at
 * most max of them into peaks (f Hz, amp = |H| m/N); returns how many, or
 * -1 with err set. */
int vbix_frf_peaks(const vbix_model *m, int with_tmd, double x_obs, double x_load, const double *f, size_t n,
		   vbix_peak_found *peaks, int max, vbix_error *err);

/* The four receptances a front-end overlays: the intact beam (every crack
 * depth 0) and the model's beam, each without and with its TMDs. */
enum vbix_frf_case { VBIX_FRF_INTACT, VBIX_FRF_INTACT_TMD, VBIX_FRF_DAMAGED, VBIX_FRF_DAMAGED_TMD, VBIX_FRF_NCASES };

/* Case names in enum order: "intact", "intact_tmd", "damaged", "damaged_tmd". */
extern const char *const vbix_frf_case_names[];

#define VBIX_FRF_MAX_PEAKS 8
#define VBIX_FRF_MAX_POINTS 1000000

typedef struct {
	double x_obs, x_load; /* m */
	size_t n;             /* frequencies */
	double *f;            /* Hz, n of them, equally spaced */
	int has[VBIX_FRF_NCASES];                 /* 0 for the TMD cases of a model without TMD */
	vbix_receptance *h[VBIX_FRF_NCASES];      /* m/N, n each (NULL when !has) */
	double static_h[VBIX_FRF_NCASES];         /* m/N, H at 0 Hz */
	vbix_peak_found peaks[VBIX_FRF_NCASES][VBIX_FRF_MAX_PEAKS]; /* ascending in f */
	int npeaks[VBIX_FRF_NCASES];
} vbix_frf_set;

/* The four cases on n (2..VBIX_FRF_MAX_POINTS) frequencies from f_from to
 * f_to Hz (0 <= f_from < f_to) with their peaks; an undamped resonance met
 * exactly on the grid gives re = +inf there. Free with vbix_frf_set_free. */
int vbix_frf_set_run(const vbix_model *m, double x_obs, double x_load, double f_from, double f_to, size_t n,
		     vbix_frf_set *s, vbix_error *err);

/* Releases the arrays of s (harmless twice). */
void vbix_frf_set_free(vbix_frf_set *s);
/* ---- damage-tolerant TMD design ---- */

/* A TMD that survives the crack (docs/physics.md §13): the tuning ratio nu,
 * the damping ratio zeta_z and, for several TMDs, the frequency spread beta
 * (tmd.nu, tmd.damping, tmd.spread) that minimise the WORST peak of one
 * response over crack depths [0, delta_max] (and optionally speeds and road
 * seeds), by direct search on the transient response: a grid, then a bounded
 * compass search from its best point, every batch of passages on the sweep's
 * threads. The nominal design is the base case's own (tmd.rule, tmd.damping). */

#define VBIX_DESIGN_MAX_DEPTHS 101
#define VBIX_DESIGN_MAX_SPEEDS 32
#define VBIX_DESIGN_MAX_SEEDS 1000
#define VBIX_DESIGN_MAX_GRID 101 /* values on one design axis */

/* Which peak of a run the design minimises. */
enum vbix_phase { VBIX_PHASE_PASSAGE, VBIX_PHASE_FREE, VBIX_PHASE_OVERALL };

/* "passage", "free", "overall", NULL. */
extern const char *const vbix_phase_names[];

/* What the design minimises over the scenarios: the largest peak with the
 * TMDs, or the largest ratio of the peak with them to the peak without (the
 * lowest control %, so that every depth counts, not only the deepest). */
enum vbix_design_objective { VBIX_OBJECTIVE_PEAK, VBIX_OBJECTIVE_CONTROL };

/* "peak", "control", NULL. */
extern const char *const vbix_objective_names[];

/* n values evenly from lo to hi (n = 1: lo alone, the axis is not searched). */
typedef struct {
	double lo, hi;
	int n;
} vbix_design_axis;

typedef struct {
	int response;     /* enum vbix_peak */
	int phase;        /* enum vbix_phase */
	int objective;    /* enum vbix_design_objective */
	double delta_max; /* largest crack depth ratio (crack.depth), (0, 0.9] */
	int ndepth;       /* depths 0 .. delta_max evenly, 2 .. VBIX_DESIGN_MAX_DEPTHS */
	int nspeed;       /* 0: the base's vehicle.v0; else speed[0 .. nspeed) */
	double speed[VBIX_DESIGN_MAX_SPEEDS]; /* m/s */
	int nseed;        /* road seeds road.seed .. road.seed + nseed - 1 (a rough road); 0 or 1: road.seed */
	/* the grid; beta only with tmd.count > 1 */
	vbix_design_axis nu, zeta, beta;
	/* the compass search halves its step until it is below these (in the
	 * axis' own units); max_iter polls at most (0: the grid's best) */
	double tol_nu, tol_zeta, tol_beta;
	int max_iter;
	int jobs;                     /* threads; <= 0: one per core */
	vbix_sweep_progress progress; /* may be NULL; non-zero cancels (VBIX_ECANCEL) */
	void *ctx;
} vbix_design_opts;

/* Fills o with the defaults: the worst peak of bridge_acc over the whole
 * run, delta_max 0.35 in 8 depths, the base's speed and seed, nu 0.5..1.1
 * (13), zeta_z 0.02..0.98 (9), beta 0..0.3 (4), tolerances 1e-3, 40 polls. */
void vbix_design_defaults(vbix_design_opts *o);

/* One design over the scenarios. Peaks in the response's unit
 * (vbix_peak_units), control in percent as vbix_run_result's. */
typedef struct {
	double nu, zeta, beta;
	double objective;        /* what was minimised: worst, or 1 - control_min / 100 */
	double worst;            /* the largest peak with the TMD over the scenarios */
	double worst_depth;      /* crack depth ratio where it occurs */
	double worst_speed;      /* m/s */
	int worst_seed;          /* road.seed */
	double control_at_worst; /* % control in that scenario */
	double control_min;      /* % the lowest control over the scenarios */
	double intact;           /* the largest peak with the TMD on the intact beam (depth 0) */
	double control_intact;   /* % the lowest control on the intact beam */
	int on_bound;            /* 1: a searched variable ends on the edge of its grid */
} vbix_design_point;

/* One crack depth: the worst over the speeds and seeds. */
typedef struct {
	double depth;           /* crack depth ratio */
	double no_tmd;          /* the largest peak without TMD */
	double nominal, robust; /* the largest peak with each design */
	double control_nominal, control_robust; /* % the lowest control */
} vbix_design_row;

typedef struct {
	vbix_design_point nominal, grid_best, robust;
	int ndepth;
	vbix_design_row depth[VBIX_DESIGN_MAX_DEPTHS];
	int searched_beta; /* 1 when beta was a design variable */
	int designs;       /* designs evaluated */
	int iterations;    /* compass polls */
	long runs;         /* passages (each a run without and with the TMDs) */
} vbix_design_result;

/* The robust design of the TMDs of base under o (NULL: defaults). Refuses
 * (VBIX_EINPUT, naming the option or key and its allowed range) a case
 * without a TMD, TMDs given an explicit k or c, tmd.tune_to = damaged, and
 * options out of range; VBIX_ECANCEL when progress says stop. */
int vbix_design(const vbix_params *base, const vbix_design_opts *o, vbix_design_result *res, vbix_error *err);

/* "nominal" / "robust" records (over vbix_design_point) and the table over
 * crack depth (over vbix_design_row); a NULL unit is the response's. */
extern const vbix_schema vbix_schema_design_point;
extern const vbix_schema vbix_schema_design_row;

#endif
