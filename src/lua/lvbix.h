/* Private header of the `vbix` Lua library (lvbix_*.c) and the scenario
 * runner (scenario.c): the running scenario's context, the model userdata,
 * scratch blocks and the helpers the library's files share. Front-ends use
 * scenario.h, never this header. Prefix: vbl_ (library), VBL_ (constants). */
#ifndef VBIX_LVBIX_H
#define VBIX_LVBIX_H

#include <limits.h>
#include <stddef.h>

#include <lua.h>

#include "gnuplot.h"
#include "sandbox.h"
#include "scenario.h"
#include "vbix.h"

#define VBL_MODEL_MT "vbix.model"
#define VBL_SCRATCH_MT "vbix.scratch"
#define VBL_CTX_KEY "vbix.ctx"

/* The running scenario, reachable from every vbix function. */
typedef struct {
	const scn_opts *o;
	sandbox *sb;
	const char *path;
	vbix_params base;
	char out_dir[PATH_MAX];    /* resolved */
	char script_dir[PATH_MAX]; /* resolved directory of the script ("" if unknown) */
	gp_session *gp;
	int gp_missing; /* gnuplot could not be started: plots are skipped */
	int describe;   /* collecting declarations: stop at the first action */
	int stopped;    /* the script was stopped on purpose (describe) */
	int declared;   /* vbix.params was called */
	scn_param decl[SCN_MAX_PARAMS];
	int ndecl;
	char desc[256];
} vbl_ctx;

/* A model: the parameters as given (autos unresolved) and the engine
 * model built from them. */
typedef struct {
	vbix_model *m;
	vbix_params p;
} vbl_model;

/* C resources of one call, freed by __gc if a Lua error unwinds. */
typedef struct {
	vbix_history hist[2];
	vbix_sweep_row *rows;
	vbix_sweep_axis axes[VBIX_SWEEP_MAX_AXES];
	int naxes;
	double *arrays[2 * PLOT_MAX_SERIES];
	int narrays;
	char *text;
	size_t len, cap;
} vbl_scratch;

/* ---- lvbix_aux.c: context, scratch blocks, options, checked strings ---- */

/* The scenario context of L (an error if there is none). */
vbl_ctx *vbl_ctx_of(lua_State *L);

/* In describe mode every action stops the script: only declarations count. */
void vbl_guard(lua_State *L, vbl_ctx *c);

/* One piece of script output to the scenario's log (or stdout). */
void vbl_log(vbl_ctx *c, const char *text);

/* A fresh scratch block on the stack (released when collected). */
vbl_scratch *vbl_scratch_new(lua_State *L);

/* Frees what s holds now (it stays usable). */
void vbl_scratch_release(vbl_scratch *s);

/* __gc of scratch blocks. */
int vbl_scratch_gc(lua_State *L);

/* Appends n bytes / a C string / a number (%.10g, "null" if not finite) to
 * the text of s. */
void vbl_append(lua_State *L, vbl_scratch *s, const char *text, size_t n);
void vbl_puts(lua_State *L, vbl_scratch *s, const char *text);
void vbl_number(lua_State *L, vbl_scratch *s, double v);

/* The array t[1..#t] of numbers at idx in a buffer owned by s; *n its length. */
double *vbl_numbers(lua_State *L, vbl_scratch *s, int idx, size_t *n, const char *fname, const char *what);

/* Options table helpers: opt_bool/opt_int/opt_number/opt_choice read t[key]
 * (def when absent or when t is not a table); opt_int checks lo..hi,
 * opt_number that it is finite, opt_choice that it is one of names (its
 * index is returned). vbl_check_opts: nil or a table. */
int vbl_opt_bool(lua_State *L, int t, const char *key, int def);
lua_Integer vbl_opt_int(lua_State *L, int t, const char *key, lua_Integer def, lua_Integer lo, lua_Integer hi,
			const char *fname);
double vbl_opt_number(lua_State *L, int t, const char *key, double def, const char *fname);
int vbl_opt_choice(lua_State *L, int t, const char *key, const char *const *names, int def, const char *fname);
void vbl_check_opts(lua_State *L, int idx);

/* The string at idx (a string or number), refused when it holds a NUL byte;
 * what names it in the message ("vbix.quantity: argument #1"). */
const char *vbl_tostring_nonul(lua_State *L, int idx, const char *what);

/* The registry entry of the key at idx (an error suggesting the nearest key). */
const vbix_param_info *vbl_check_key(lua_State *L, int idx);

/* Raises "fname: message" of an engine error. */
void vbl_engine_error(lua_State *L, const char *fname, const vbix_error *err);

/* ---- lvbix_push.c: engine results as Lua tables, from the result schema ---- */

/* Pushes the fields of schema s in record rec as a new table (REAL NaN
 * fields absent, PER_TMD fields with ntmd values, absent when ntmd = 0,
 * ARRAY fields with the count their record gives). */
void vbl_push_schema(lua_State *L, const vbix_schema *s, const void *rec, int ntmd);
void vbl_push_peaks(lua_State *L, const vbix_peaks *p);
/* Sets n, mean, sd, p95, min and max of st in the table on top (the
 * non-finite ones absent). */
void vbl_set_stat(lua_State *L, const vbix_stat *st);
void vbl_push_case(lua_State *L, const vbix_case_result *c);
/* Sets cases = {no_tmd, tmd} and control_pct in the table on top. */
void vbl_set_cases(lua_State *L, const vbix_run_result *r);
void vbl_push_param(lua_State *L, const vbix_params *p, const vbix_param_info *e);
void vbl_push_params(lua_State *L, const vbix_params *p);
void vbl_push_modes(lua_State *L, const vbix_model *m);
void vbl_push_tmds(lua_State *L, const vbix_model *m);
void vbl_push_kinematics(lua_State *L, const vbix_model *m);
/* The whole m:run result (without history) of m and r. */
void vbl_push_run(lua_State *L, const vbix_model *m, const vbix_run_result *r);
/* The units object of `vbix run --json` (schema name -> field -> unit). */
void vbl_push_units(lua_State *L);
/* vbix.schema() -> {name = {{name, unit, label, description, type}, ...}, ...} */
int vbl_schema(lua_State *L);
void vbl_push_history(lua_State *L, const vbix_history *h, size_t every);

/* ---- lvbix_model.c ---- */

/* The model at idx; an error if it is not one or was closed. */
vbl_model *vbl_check_model(lua_State *L, int idx);
/* Integration steps of one case of m, plus one (the sandbox's cost unit). */
double vbl_case_steps(const vbix_model *m);
/* vbix.model(...) and the metatable with the methods. */
int vbl_model_new(lua_State *L);
void vbl_model_register(lua_State *L);
/* vbix.sweep(model, axes, opts) */
int vbl_sweep(lua_State *L);
/* Loads a preset by name, or (sandboxed) by a path under the script's or
 * the output directory, into p; raises fname: message. */
void vbl_load_preset(lua_State *L, const char *name, vbix_params *p, const char *fname);

/* ---- lvbix_driveby.c: m:driveby{...}, m:frf{...} ---- */

int vbl_driveby(lua_State *L);
int vbl_frf(lua_State *L);
/* ---- lvbix_design.c ---- */

/* vbix.design{model = m, ...} and m:design{...}: the robust TMD design. */
int vbl_design(lua_State *L);
int vbl_model_design(lua_State *L);

/* ---- lvbix_out.c: output files and plots ---- */

int vbl_write_csv(lua_State *L);
int vbl_write_json(lua_State *L);
int vbl_write_text(lua_State *L);
int vbl_json(lua_State *L);
int vbl_out_dir(lua_State *L);
int vbl_plot(lua_State *L);

/* ---- lvbix_decl.c: scenario parameters ---- */

int vbl_params(lua_State *L);

/* ---- lvbix.c ---- */

/* print(...) through the scenario's log. */
int vbl_print(lua_State *L);

/* Opens the `vbix` library into L for a scenario context set up by the
 * runner (scenario.c); leaves the library table on the stack. */
int luaopen_vbix(lua_State *L);

#endif
