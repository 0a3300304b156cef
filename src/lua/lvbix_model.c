/* The vbix.model userdata and its methods: parameters, modes, shapes, TMDs,
 * runs, simulations and sweeps. Engine calls are charged to the sandbox's
 * instruction budget by their work, and histories to its memory cap. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>

#include "lvbix.h"
#include "preset.h"

/* Budget charged for building a model (modal analysis), in instructions. */
#define VBL_BUILD_COST 100000.0
/* Budget charged per integration step of one case. */
#define VBL_STEP_COST 1.0

/* The model at idx; an error if it is not one or was closed. */
vbl_model *vbl_check_model(lua_State *L, int idx)
{
	vbl_model *lm = luaL_checkudata(L, idx, VBL_MODEL_MT);
	if (!lm->m)
		luaL_error(L, "vbix.model: the model was closed");
	return lm;
}

double vbl_case_steps(const vbix_model *m)
{
	long n_passage, n_total;
	vbix_model_steps(m, &n_passage, &n_total);
	return n_total > 0 ? (double)n_total + 1.0 : 1.0;
}

/* Builds the engine model of lm->p (replacing the old one on success). */
static void model_build(lua_State *L, vbl_model *lm, const char *fname)
{
	vbix_model *m = NULL;
	vbix_error err;
	vbix_error_clear(&err);
	sandbox_charge(L, VBL_BUILD_COST, fname);
	if (vbix_model_new(&lm->p, &m, &err) != VBIX_OK)
		luaL_error(L, "%s: %s", fname, err.msg);
	vbix_model_free(lm->m);
	lm->m = m;
}

/* Pushes a new model userdata with parameters p (not yet built). */
static vbl_model *model_push(lua_State *L, const vbix_params *p)
{
	vbl_model *lm = lua_newuserdatauv(L, sizeof *lm, 0);
	lm->m = NULL;
	lm->p = *p;
	luaL_setmetatable(L, VBL_MODEL_MT);
	return lm;
}

/* Applies the override table at idx to p, raising errors as fname. */
/* In the sandbox road.file is data like a preset: a relative name below the
 * working directory, no '..' and no hidden names (no reading of arbitrary
 * files, whose numbers the error messages would show). */
static void check_road_file(lua_State *L, const vbix_params *p, const char *fname)
{
	vbl_ctx *c = vbl_ctx_of(L);
	const char *name = p->road_file;
	if (!name[0] || (c->o && c->o->trusted))
		return;
	if (name[0] == '/')
		luaL_error(L, "%s: road.file '%s': absolute paths are not allowed in the sandbox", fname, name);
	for (const char *s = name; *s;) {
		const char *e = strchr(s, '/');
		size_t n = e ? (size_t)(e - s) : strlen(s);
		if (n > 0 && s[0] == '.' && n != 1)
			luaL_error(L, "%s: road.file '%s': '..' and hidden names are not allowed in the sandbox",
				   fname, name);
		s = e ? e + 1 : s + n;
	}
}

static void apply_overrides(lua_State *L, int idx, vbix_params *p, const char *fname)
{
	static const char *const skip[] = {"preset", NULL};
	vbix_error err;
	vbix_error_clear(&err);
	if (preset_apply_table(L, idx, fname, skip, p, &err) != VBIX_OK)
		luaL_error(L, "%s", err.msg);
	check_road_file(L, p, fname);
}

/* A preset by name; a path only under the script's or the output directory
 * in the sandbox (presets are data: no reading of arbitrary files). */
void vbl_load_preset(lua_State *L, const char *name, vbix_params *p, const char *fname)
{
	vbl_ctx *c = vbl_ctx_of(L);
	const char *dirs[3] = {c->script_dir[0] ? c->script_dir : NULL, c->out_dir, NULL};
	if (!dirs[0]) {
		dirs[0] = c->out_dir;
		dirs[1] = NULL;
	}
	vbix_error err;
	vbix_error_clear(&err);
	int trusted = c->o && c->o->trusted;
	if (preset_load_in(name, trusted ? NULL : dirs, p, &err) != VBIX_OK)
		luaL_error(L, "%s: %s", fname, err.msg);
	check_road_file(L, p, fname);
}

/* vbix.model([preset | model | overrides], [overrides]) -> model */
int vbl_model_new(lua_State *L)
{
	vbl_ctx *c = vbl_ctx_of(L);
	vbix_params p = c->base;
	int over = 0;

	vbl_guard(L, c);
	switch (lua_type(L, 1)) {
	case LUA_TNONE:
	case LUA_TNIL:
		break;
	case LUA_TSTRING:
		vbl_load_preset(L, vbl_tostring_nonul(L, 1, "vbix.model: preset name"), &p, "vbix.model");
		over = 2;
		break;
	case LUA_TUSERDATA:
		p = vbl_check_model(L, 1)->p;
		over = 2;
		break;
	case LUA_TTABLE:
		lua_getfield(L, 1, "preset");
		if (lua_type(L, -1) == LUA_TSTRING)
			vbl_load_preset(L, vbl_tostring_nonul(L, -1, "vbix.model: preset"), &p, "vbix.model");
		else if (!lua_isnil(L, -1))
			luaL_error(L, "vbix.model: 'preset' must be a preset name, got %s", luaL_typename(L, -1));
		lua_pop(L, 1);
		over = 1;
		break;
	default:
		return luaL_typeerror(L, 1, "preset name, model or table of parameters");
	}
	if (over == 2 && !lua_isnoneornil(L, 2))
		luaL_checktype(L, 2, LUA_TTABLE);
	if (over && !lua_isnoneornil(L, over))
		apply_overrides(L, over, &p, "vbix.model");
	vbl_model *lm = model_push(L, &p);
	model_build(L, lm, "vbix.model");
	return 1;
}

/* m:get(key) -> the resolved value (SI number, choice name or boolean) */
static int m_get(lua_State *L)
{
	vbl_model *lm = vbl_check_model(L, 1);
	const vbix_param_info *e = vbl_check_key(L, 2);
	vbl_push_param(L, vbix_model_params(lm->m), e);
	return 1;
}

/* m:set(key, value) or m:set{...} -> m, rebuilt; on error m is unchanged */
static int m_set(lua_State *L)
{
	vbl_model *lm = vbl_check_model(L, 1);
	vbix_params p = lm->p;
	if (lua_type(L, 2) == LUA_TTABLE) {
		apply_overrides(L, 2, &p, "set");
	} else {
		vbl_check_key(L, 2);
		luaL_argexpected(L,
				 lua_type(L, 3) == LUA_TNUMBER || lua_type(L, 3) == LUA_TSTRING ||
					 lua_type(L, 3) == LUA_TBOOLEAN,
				 3, "number, string or boolean");
		lua_createtable(L, 0, 1);
		lua_pushvalue(L, 3);
		lua_setfield(L, -2, lua_tostring(L, 2));
		apply_overrides(L, -1, &p, "set");
		lua_pop(L, 1);
	}
	vbix_model *m = NULL;
	vbix_error err;
	vbix_error_clear(&err);
	sandbox_charge(L, VBL_BUILD_COST, "set");
	if (vbix_model_new(&p, &m, &err) != VBIX_OK)
		return luaL_error(L, "set: %s", err.msg);
	vbix_model_free(lm->m);
	lm->m = m;
	lm->p = p;
	lua_settop(L, 1);
	return 1;
}

/* m:with{...} -> a new model with the overrides applied */
static int m_with(lua_State *L)
{
	vbl_model *lm = vbl_check_model(L, 1);
	vbix_params p = lm->p;
	if (!lua_isnoneornil(L, 2)) {
		luaL_checktype(L, 2, LUA_TTABLE);
		apply_overrides(L, 2, &p, "with");
	}
	vbl_model *nm = model_push(L, &p);
	model_build(L, nm, "with");
	return 1;
}

/* m:params() -> {key = value, ...} for every registry key, resolved */
static int m_params(lua_State *L)
{
	vbl_push_params(L, vbix_model_params(vbl_check_model(L, 1)->m));
	return 1;
}

/* m:modes() -> the modes schema's fields, one table per mode */
static int m_modes(lua_State *L)
{
	vbl_push_modes(L, vbl_check_model(L, 1)->m);
	return 1;
}

/* m:frequencies() -> {f1, f2, ...} in Hz */
static int m_frequencies(lua_State *L)
{
	vbix_model *m = vbl_check_model(L, 1)->m;
	int n = vbix_model_nmodes(m);
	lua_createtable(L, n, 0);
	for (int j = 0; j < n; j++) {
		lua_pushnumber(L, vbix_model_mode(m, j)->f_hz);
		lua_rawseti(L, -2, j + 1);
	}
	return 1;
}

static int check_mode_index(lua_State *L, int idx, const vbix_model *m)
{
	lua_Integer j = luaL_checkinteger(L, idx);
	int n = vbix_model_nmodes(m);
	luaL_argcheck(L, j >= 1 && j <= n, idx, lua_pushfstring(L, "mode %I: the model keeps modes 1..%d", j, n));
	return (int)j - 1;
}

/* m:shape(j, x) -> Phi, Phi', Phi'', Phi''' of mode j at x (m) */
static int m_shape(lua_State *L)
{
	vbl_model *lm = vbl_check_model(L, 1);
	int j = check_mode_index(L, 2, lm->m);
	double x = luaL_checknumber(L, 3);
	double L_span = vbix_model_params(lm->m)->L;
	luaL_argcheck(L, x >= 0 && x <= L_span, 3,
		      lua_pushfstring(L, "x = %f m is off the span [0, %f] m", x, L_span));
	double d[4];
	vbix_model_shape(lm->m, j, x, d);
	for (int i = 0; i < 4; i++)
		lua_pushnumber(L, d[i]);
	return 4;
}

/* m:shape_grid(j, [n = 101], [derivative = 0]) -> xs, values on n points over [0, L] */
static int m_shape_grid(lua_State *L)
{
	vbl_model *lm = vbl_check_model(L, 1);
	int j = check_mode_index(L, 2, lm->m);
	lua_Integer n = luaL_optinteger(L, 3, 101);
	lua_Integer der = luaL_optinteger(L, 4, 0);
	luaL_argcheck(L, n >= 2 && n <= 1000000, 3, "number of points must be 2..1000000");
	luaL_argcheck(L, der >= 0 && der <= 3, 4, "derivative must be 0..3");
	double span = vbix_model_params(lm->m)->L;
	lua_createtable(L, (int)n, 0);
	lua_createtable(L, (int)n, 0);
	for (lua_Integer i = 0; i < n; i++) {
		double x = span * (double)i / (double)(n - 1), d[4];
		vbix_model_shape(lm->m, j, x, d);
		lua_pushnumber(L, x);
		lua_rawseti(L, -3, i + 1);
		lua_pushnumber(L, d[der]);
		lua_rawseti(L, -2, i + 1);
	}
	return 2;
}

/* m:road([dx = 0.01], [x_from], [x_to]) -> xs, elevations (m, positive up,
 * after the tyre-patch average) over the road built (default), and the road
 * schema's fields (class, gd, sigma, rms, runup, ...) */
static int m_road(lua_State *L)
{
	vbl_model *lm = vbl_check_model(L, 1);
	double lo, hi;
	vbix_model_road_range(lm->m, &lo, &hi);
	double dx = luaL_optnumber(L, 2, 0.01);
	double from = luaL_optnumber(L, 3, lo), to = luaL_optnumber(L, 4, hi);
	luaL_argcheck(L, dx > 0 && isfinite(dx), 2, "step dx must be a finite number > 0 m");
	luaL_argcheck(L, isfinite(from), 3, "x_from must be a finite number (m)");
	luaL_argcheck(L, isfinite(to) && to >= from, 4, "x_to must be a finite number >= x_from (m)");
	double count = floor((to - from) / dx * (1 + 1e-12)) + 1;
	if (!(count <= 1e6))
		return luaL_error(L, "road: %.3g samples over [%g, %g] m at dx = %g m, allowed at most 1000000",
				  count, from, to, dx);
	size_t n = (size_t)count;
	double *x = lua_newuserdatauv(L, 2 * n * sizeof *x, 0); /* freed by the GC on an error */
	vbix_error err;
	vbix_error_clear(&err);
	if (vbix_model_road(lm->m, from, dx, n, x, x + n, &err))
		return luaL_error(L, "road: %s", err.msg);
	lua_createtable(L, (int)n, 0);
	lua_createtable(L, (int)n, 0);
	for (size_t i = 0; i < n; i++) {
		lua_pushnumber(L, x[i]);
		lua_rawseti(L, -3, (lua_Integer)i + 1);
		lua_pushnumber(L, x[n + i]);
		lua_rawseti(L, -2, (lua_Integer)i + 1);
	}
	vbix_summary sum;
	vbix_summarise(lm->m, NULL, &sum);
	vbl_push_schema(L, &vbix_schema_road, &sum, 0);
	return 3;
}

/* m:tmds() -> the TMD schema's fields, one table per TMD */
static int m_tmds(lua_State *L)
{
	vbl_push_tmds(L, vbl_check_model(L, 1)->m);
	return 1;
}

/* m:kinematics() -> the vehicle schema's fields */
static int m_kinematics(lua_State *L)
{
	vbl_push_kinematics(L, vbl_check_model(L, 1)->m);
	return 1;
}

/* m:static_deflection() -> P L^3 / (48 E I), m */
static int m_static(lua_State *L)
{
	lua_pushnumber(L, vbix_model_static_deflection(vbl_check_model(L, 1)->m));
	return 1;
}

/* m:weight() -> P, N */
static int m_weight(lua_State *L)
{
	lua_pushnumber(L, vbix_model_weight(vbl_check_model(L, 1)->m));
	return 1;
}

/* m:dt() -> the integrator's step, s */
static int m_dt(lua_State *L)
{
	lua_pushnumber(L, vbix_model_dt(vbl_check_model(L, 1)->m));
	return 1;
}

/* m:warning() -> the engine's remark about the model, or nil */
static int m_warning(lua_State *L)
{
	const char *w = vbix_model_warning(vbl_check_model(L, 1)->m);
	if (w && *w)
		lua_pushstring(L, w);
	else
		lua_pushnil(L);
	return 1;
}

/* Refuses histories that do not fit the scenario's memory cap (what the
 * Lua heap leaves of it) and fills the engine's options: decimation and
 * that limit. cases = 2: the run's two cases. */
static void history_opts(lua_State *L, const vbix_model *m, int cases, int with_tmd, size_t every,
			 vbix_history_opts *o, const char *fname)
{
	memset(o, 0, sizeof *o);
	o->every = every;
	sandbox *sb = sandbox_of(L);
	size_t cap = sandbox_memory_cap(sb);
	if (!cap)
		return; /* trusted: the engine's default limit */
	double need = (double)vbix_history_bytes(m, cases > 1 ? 0 : with_tmd, every) +
		      (cases > 1 ? (double)vbix_history_bytes(m, with_tmd, every) : 0.0);
	double have = (double)cap - (double)sandbox_memory(sb);
	if (need > have) {
		char msg[300];
		snprintf(msg, sizeof msg,
			 "%s: the time history needs %.0f bytes (%.1f MiB), over the memory left "
			 "under --max-memory (%.1f of %.0f MiB): use every = N, coarsen sim.dt or drop history",
			 fname, need, need / 1048576.0, have > 0 ? have / 1048576.0 : 0.0, (double)cap / 1048576.0);
		luaL_error(L, "%s", msg);
	}
	o->max_bytes = (size_t)have;
}

/* What run and simulate share: the model, the options history/every and a
 * scratch block for the histories. */
typedef struct {
	vbl_model *lm;
	int hist;
	size_t every;
	vbl_scratch *s;
} run_args;

static run_args run_begin(lua_State *L, const char *fname)
{
	run_args a;
	a.lm = vbl_check_model(L, 1);
	vbl_check_opts(L, 2);
	vbl_guard(L, vbl_ctx_of(L));
	a.hist = vbl_opt_bool(L, 2, "history", 0);
	a.every = (size_t)vbl_opt_int(L, 2, "every", 1, 1, 1000000, fname);
	a.s = vbl_scratch_new(L);
	return a;
}

/* Is any crack depth non-zero (vbix_run_intact then runs the intact beam)? */
static int cracked(const vbix_model *m)
{
	const vbix_params *p = vbix_model_params(m);
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		if (p->crack[k].depth > 0)
			return 1;
	return 0;
}

/* m:run([{history = false, every = 1}]) -> the `vbix run --json` object as a
 * table, plus history = {no_tmd = H, tmd = H} when asked */
static int m_run(lua_State *L)
{
	run_args a = run_begin(L, "run");
	const vbix_model *m = a.lm->m;
	int ncases = 1 + (vbix_model_ntmd(m) > 0) + cracked(m);
	vbix_history_opts ho;
	if (a.hist)
		history_opts(L, m, 2, 1, a.every, &ho, "run");
	sandbox_charge(L, VBL_STEP_COST * vbl_case_steps(m) * ncases, "run");
	vbix_run_result r;
	vbix_error err;
	vbix_error_clear(&err);
	if (vbix_run_opts(m, &r, a.hist ? &a.s->hist[0] : NULL, a.hist ? &ho : NULL, a.hist ? &a.s->hist[1] : NULL,
			  a.hist ? &ho : NULL, &err) != VBIX_OK ||
	    vbix_run_intact(m, &r, &err) != VBIX_OK)
		vbl_engine_error(L, "run", &err);
	sandbox_check_abort(L);
	vbl_push_run(L, m, &r);
	if (a.hist) {
		lua_createtable(L, 0, 2);
		vbl_push_history(L, &a.s->hist[0], 1); /* decimated by the engine */
		lua_setfield(L, -2, "no_tmd");
		if (r.has_tmd) {
			vbl_push_history(L, &a.s->hist[1], 1);
			lua_setfield(L, -2, "tmd");
		}
		lua_setfield(L, -2, "history");
	}
	vbl_scratch_release(a.s);
	return 1;
}

/* m:simulate([{tmd = true, history = false, every = 1}]) -> one case */
static int m_simulate(lua_State *L)
{
	run_args a = run_begin(L, "simulate");
	const vbix_model *m = a.lm->m;
	int with_tmd = vbl_opt_bool(L, 2, "tmd", 1);
	vbix_history_opts ho;
	if (a.hist)
		history_opts(L, m, 1, with_tmd, a.every, &ho, "simulate");
	sandbox_charge(L, VBL_STEP_COST * vbl_case_steps(m), "simulate");
	vbix_case_result res;
	vbix_error err;
	vbix_error_clear(&err);
	if (vbix_simulate_opts(m, with_tmd, &res, a.hist ? &a.s->hist[0] : NULL, a.hist ? &ho : NULL, &err) !=
	    VBIX_OK)
		vbl_engine_error(L, "simulate", &err);
	sandbox_check_abort(L);
	vbl_push_case(L, &res);
	if (a.hist) {
		vbl_push_history(L, &a.s->hist[0], 1);
		lua_setfield(L, -2, "history");
	}
	vbl_scratch_release(a.s);
	return 1;
}

/* {x = {...}, M_max = {...}, M_min, V_max, V_min, units = {...}} of e. */
static void push_envelope(lua_State *L, const vbix_envelope *e)
{
	const char *const names[] = {"x", "M_max", "M_min", "V_max", "V_min"};
	const char *const units[] = {"m", "N m", "N m", "N", "N"};
	const double *cols[] = {e->x, e->m_max, e->m_min, e->v_max, e->v_min};
	lua_createtable(L, 0, 7);
	lua_pushinteger(L, e->n);
	lua_setfield(L, -2, "n");
	lua_createtable(L, 0, 5);
	for (int c = 0; c < 5; c++) {
		lua_pushstring(L, units[c]);
		lua_setfield(L, -2, names[c]);
	}
	lua_setfield(L, -2, "units");
	for (int c = 0; c < 5; c++) {
		lua_createtable(L, e->n, 0);
		for (int i = 0; i < e->n; i++) {
			lua_pushnumber(L, cols[c][i]);
			lua_rawseti(L, -2, i + 1);
		}
		lua_setfield(L, -2, names[c]);
	}
}

/* m:envelope() -> {no_tmd = ENV, tmd = ENV (nil without TMDs)}: the largest
 * and smallest moment and shear over the run at sim.envelope points */
static int m_envelope(lua_State *L)
{
	const vbix_model *m = vbl_check_model(L, 1)->m;
	vbl_guard(L, vbl_ctx_of(L));
	sandbox_charge(L, VBL_STEP_COST * vbl_case_steps(m) * (1 + (vbix_model_ntmd(m) > 0)), "envelope");
	vbix_envelope *env = lua_newuserdatauv(L, 2 * sizeof *env, 0); /* collected on an error */
	const vbix_history_opts o0 = {.envelope = &env[0]}, o1 = {.envelope = &env[1]};
	vbix_run_result r;
	vbix_error err;
	vbix_error_clear(&err);
	if (vbix_run_opts(m, &r, NULL, &o0, NULL, &o1, &err) != VBIX_OK)
		vbl_engine_error(L, "envelope", &err);
	sandbox_check_abort(L);
	lua_createtable(L, 0, 2);
	push_envelope(L, &env[0]);
	lua_setfield(L, -2, "no_tmd");
	if (r.has_tmd) {
		push_envelope(L, &env[1]);
		lua_setfield(L, -2, "tmd");
	}
	return 1;
}

static int m_gc(lua_State *L)
{
	vbl_model *lm = luaL_checkudata(L, 1, VBL_MODEL_MT);
	vbix_model_free(lm->m);
	lm->m = NULL;
	return 0;
}

static int m_tostring(lua_State *L)
{
	vbl_model *lm = luaL_checkudata(L, 1, VBL_MODEL_MT);
	if (!lm->m) {
		lua_pushstring(L, "vbix.model (closed)");
		return 1;
	}
	const vbix_params *p = vbix_model_params(lm->m);
	int ncr = 0;
	for (int k = 0; k < VBIX_MAX_CRACKS; k++)
		ncr += p->crack[k].depth > 0;
	char buf[160];
	snprintf(buf, sizeof buf, "vbix.model(L = %g m, f1 = %.5g Hz, %d crack(s), %d TMD(s), %d modes)", p->L,
		 vbix_model_mode(lm->m, 0)->f_hz, ncr, vbix_model_ntmd(lm->m), vbix_model_nmodes(lm->m));
	lua_pushstring(L, buf);
	return 1;
}

/* Methods; any use of a model whose __close already ran is an error. */
static int m_index(lua_State *L)
{
	vbl_check_model(L, 1);
	lua_pushvalue(L, 2);
	lua_rawget(L, lua_upvalueindex(1));
	return 1;
}

/* Registers the model metatable (methods, __gc, __close, __tostring). */
void vbl_model_register(lua_State *L)
{
	static const luaL_Reg methods[] = {
		{"get", m_get},
		{"set", m_set},
		{"with", m_with},
		{"params", m_params},
		{"modes", m_modes},
		{"frequencies", m_frequencies},
		{"shape", m_shape},
		{"shape_grid", m_shape_grid},
		{"tmds", m_tmds},
		{"road", m_road},
		{"kinematics", m_kinematics},
		{"static_deflection", m_static},
		{"weight", m_weight},
		{"dt", m_dt},
		{"warning", m_warning},
		{"run", m_run},
		{"simulate", m_simulate},
		{"envelope", m_envelope},
		{"sweep", vbl_sweep},
		{"driveby", vbl_driveby},
		{"frf", vbl_frf},
		{"design", vbl_model_design},
		{NULL, NULL},
	};
	luaL_newmetatable(L, VBL_MODEL_MT);
	luaL_newlib(L, methods);
	lua_pushcclosure(L, m_index, 1);
	lua_setfield(L, -2, "__index");
	lua_pushcfunction(L, m_gc);
	lua_setfield(L, -2, "__gc");
	lua_pushcfunction(L, m_gc);
	lua_setfield(L, -2, "__close");
	lua_pushcfunction(L, m_tostring);
	lua_setfield(L, -2, "__tostring");
	lua_pushboolean(L, 0);
	lua_setfield(L, -2, "__metatable");
	lua_pop(L, 1);
}
