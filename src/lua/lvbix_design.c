/* vbix.design{...} and m:design{...}: the robust TMD design (vbix_design)
 * of a model, on the engine's threads, charged to the instruction budget
 * and stopped by Ctrl-C or the time limit between passages. */
#include <math.h>
#include <string.h>

#include <lauxlib.h>

#include "lvbix.h"

#define FNAME "vbix.design"

static const char *const option_keys[] = {"model",  "response", "phase", "objective", "delta_max", "depths",
					  "speeds", "seeds",    "nu",    "zeta",      "beta",      "tol",
					  "iterations", "jobs", NULL};

static void check_keys(lua_State *L, int t)
{
	lua_pushnil(L);
	while (lua_next(L, t)) {
		lua_pop(L, 1);
		int known = 0;
		for (int i = 0; option_keys[i] && !known; i++)
			known = lua_type(L, -1) == LUA_TSTRING && !strcmp(lua_tostring(L, -1), option_keys[i]);
		if (!known)
			luaL_error(L, FNAME ": unknown option '%s' (options: model, response, phase, objective, "
				      "delta_max, depths, speeds, seeds, nu, zeta, beta, tol, iterations, jobs)",
				   lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : luaL_typename(L, -1));
	}
}

/* t[key]: {lo, hi, n} or one number (fixed). */
static void opt_grid(lua_State *L, int t, const char *key, vbix_design_axis *a)
{
	lua_getfield(L, t, key);
	if (lua_type(L, -1) == LUA_TNUMBER) {
		a->lo = a->hi = lua_tonumber(L, -1);
		a->n = 1;
	} else if (lua_type(L, -1) == LUA_TTABLE) {
		double v[3];
		for (int i = 0; i < 3; i++) {
			lua_geti(L, -1, i + 1);
			int ok = 0;
			v[i] = lua_tonumberx(L, -1, &ok);
			if (!ok)
				luaL_error(L, FNAME ": option '%s' must be {lo, hi, n} or a number", key);
			lua_pop(L, 1);
		}
		if (v[2] != floor(v[2]) || v[2] < 1 || v[2] > VBIX_DESIGN_MAX_GRID)
			luaL_error(L, FNAME ": option '%s': n = %g grid values, allowed 1..%d", key, v[2],
				   VBIX_DESIGN_MAX_GRID);
		*a = (vbix_design_axis){v[0], v[1], (int)v[2]};
	} else if (!lua_isnil(L, -1)) {
		luaL_error(L, FNAME ": option '%s' must be {lo, hi, n} or a number, got %s", key, luaL_typename(L, -1));
	}
	lua_pop(L, 1);
}

/* t.speeds: numbers (m/s) or strings with units ("80km/h"), through the registry. */
static void opt_speeds(lua_State *L, int t, const vbix_params *base, vbix_design_opts *o)
{
	lua_getfield(L, t, "speeds");
	if (lua_isnil(L, -1)) {
		lua_pop(L, 1);
		return;
	}
	if (lua_type(L, -1) != LUA_TTABLE)
		luaL_error(L, FNAME ": option 'speeds' must be an array of speeds, got %s", luaL_typename(L, -1));
	lua_Integer n = luaL_len(L, -1);
	if (n < 1 || n > VBIX_DESIGN_MAX_SPEEDS)
		luaL_error(L, FNAME ": option 'speeds': %I speeds, allowed 1..%d", n, VBIX_DESIGN_MAX_SPEEDS);
	for (lua_Integer i = 1; i <= n; i++) {
		vbix_params scratch = *base;
		vbix_error err;
		lua_geti(L, -1, i);
		int rc = lua_type(L, -1) == LUA_TNUMBER
				 ? vbix_param_set_number(&scratch, "vehicle.v0", lua_tonumber(L, -1), &err)
			 : lua_type(L, -1) == LUA_TSTRING
				 ? vbix_param_set(&scratch, "vehicle.v0", vbl_tostring_nonul(L, -1, FNAME ": speed"), &err)
				 : vbix_fail(&err, VBIX_EINPUT, "speeds[%d] is a %s", (int)i, luaL_typename(L, -1));
		if (rc)
			luaL_error(L, FNAME ": %s", err.msg);
		o->speed[i - 1] = scratch.v0;
		lua_pop(L, 1);
	}
	o->nspeed = (int)n;
	lua_pop(L, 1);
}

static void read_opts(lua_State *L, int t, const vbix_params *base, vbix_design_opts *o, int jobs)
{
	vbix_design_defaults(o);
	o->jobs = jobs;
	if (lua_type(L, t) != LUA_TTABLE)
		return;
	check_keys(L, t);
	o->response = vbl_opt_choice(L, t, "response", vbix_peak_names, o->response, FNAME);
	o->phase = vbl_opt_choice(L, t, "phase", vbix_phase_names, o->phase, FNAME);
	o->objective = vbl_opt_choice(L, t, "objective", vbix_objective_names, o->objective, FNAME);
	o->delta_max = vbl_opt_number(L, t, "delta_max", o->delta_max, FNAME);
	o->ndepth = (int)vbl_opt_int(L, t, "depths", o->ndepth, 2, VBIX_DESIGN_MAX_DEPTHS, FNAME);
	o->nseed = (int)vbl_opt_int(L, t, "seeds", o->nseed, 0, VBIX_DESIGN_MAX_SEEDS, FNAME);
	o->max_iter = (int)vbl_opt_int(L, t, "iterations", o->max_iter, 0, 1000, FNAME);
	o->jobs = (int)vbl_opt_int(L, t, "jobs", o->jobs, 0, 1024, FNAME);
	o->tol_nu = o->tol_zeta = o->tol_beta = vbl_opt_number(L, t, "tol", o->tol_nu, FNAME);
	opt_grid(L, t, "nu", &o->nu);
	opt_grid(L, t, "zeta", &o->zeta);
	opt_grid(L, t, "beta", &o->beta);
	opt_speeds(L, t, base, o);
}

static int stop_requested(void *ctx, size_t done, size_t total)
{
	(void)done;
	(void)total;
	return sandbox_should_stop(ctx);
}

static void push_result(lua_State *L, const vbix_design_opts *o, const vbix_design_result *r)
{
	lua_createtable(L, 0, 12);
	lua_pushstring(L, vbix_peak_names[o->response]);
	lua_setfield(L, -2, "response");
	lua_pushstring(L, vbix_peak_units[o->response]);
	lua_setfield(L, -2, "unit");
	lua_pushstring(L, vbix_phase_names[o->phase]);
	lua_setfield(L, -2, "phase");
	lua_pushstring(L, vbix_objective_names[o->objective]);
	lua_setfield(L, -2, "objective");
	vbl_push_schema(L, &vbix_schema_design_point, &r->nominal, 0);
	lua_setfield(L, -2, "nominal");
	vbl_push_schema(L, &vbix_schema_design_point, &r->grid_best, 0);
	lua_setfield(L, -2, "grid_best");
	vbl_push_schema(L, &vbix_schema_design_point, &r->robust, 0);
	lua_setfield(L, -2, "robust");
	lua_createtable(L, r->ndepth, 0);
	for (int i = 0; i < r->ndepth; i++) {
		vbl_push_schema(L, &vbix_schema_design_row, &r->depth[i], 0);
		lua_rawseti(L, -2, i + 1);
	}
	lua_setfield(L, -2, "depths");
	lua_pushinteger(L, r->designs);
	lua_setfield(L, -2, "designs");
	lua_pushinteger(L, r->iterations);
	lua_setfield(L, -2, "iterations");
	lua_pushinteger(L, r->runs);
	lua_setfield(L, -2, "runs");
	lua_pushboolean(L, r->searched_beta);
	lua_setfield(L, -2, "searched_beta");
}

/* The design of p under the options table at t. */
static int design(lua_State *L, const vbl_model *lm, int t)
{
	vbl_ctx *c = vbl_ctx_of(L);
	vbl_guard(L, c);
	vbix_design_opts o;
	read_opts(L, t, &lm->p, &o, c->o ? c->o->jobs : 0);
	/* the budget: every passage of the grid and of the polls allowed, each
	 * about as long as the model's run with and without the TMDs */
	const vbix_model *m = lm->m;
	double steps = vbl_case_steps(m);
	double scen = o.ndepth * (o.nspeed ? o.nspeed : 1) * (o.nseed > 1 ? o.nseed : 1);
	double designs = 1 + (double)o.nu.n * o.zeta.n * (lm->p.tmd_count > 1 ? o.beta.n : 1) + 6.0 * o.max_iter;
	sandbox_charge(L, designs * scen * steps * 2, FNAME);
	o.progress = stop_requested;
	o.ctx = c->sb;
	vbix_design_result *r = lua_newuserdatauv(L, sizeof *r, 0);
	vbix_error err;
	vbix_error_clear(&err);
	int rc = vbix_design(&lm->p, &o, r, &err);
	sandbox_check_abort(L);
	if (rc != VBIX_OK)
		vbl_engine_error(L, FNAME, &err);
	push_result(L, &o, r);
	return 1;
}

/* vbix.design{[model = m], response, phase, objective, delta_max, depths,
 * speeds, seeds, nu, zeta, beta, tol, iterations, jobs} -> result; the
 * model defaults to vbix.model(). */
int vbl_design(lua_State *L)
{
	vbl_check_opts(L, 1);
	if (lua_istable(L, 1)) {
		lua_getfield(L, 1, "model");
		if (!lua_isnil(L, -1))
			return design(L, vbl_check_model(L, -1), 1);
		lua_pop(L, 1);
	}
	lua_pushcfunction(L, vbl_model_new);
	lua_call(L, 0, 1);
	return design(L, vbl_check_model(L, -1), 1);
}

/* m:design([opts]) = vbix.design{model = m, ...} */
int vbl_model_design(lua_State *L)
{
	const vbl_model *lm = vbl_check_model(L, 1);
	vbl_check_opts(L, 2);
	return design(L, lm, 2);
}
