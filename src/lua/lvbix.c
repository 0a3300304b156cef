/* The `vbix` Lua library: luaopen_vbix, the small module functions (design
 * helpers, the registry, presets, the result schema, print) and the Lua
 * prelude (prelude.lua, embedded at build time). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <lauxlib.h>
#include <lualib.h>

#include "lvbix.h"
#include "preset.h"
#include "prelude_lua.h" /* generated: vbl_prelude[], from prelude.lua */

/* vbix.tune(rule, mu, zeta) -> nu */
static int l_tune(lua_State *L)
{
	int rule = luaL_checkoption(L, 1, NULL, vbix_tmd_rule_names);
	double mu = luaL_checknumber(L, 2);
	double zeta = luaL_checknumber(L, 3);
	luaL_argcheck(L, mu >= 0 && mu <= 0.5, 2, "mass ratio mu must be in [0, 0.5]");
	luaL_argcheck(L, zeta >= 0 && zeta < 1, 3, "damping ratio zeta must be in [0, 1)");
	double nu = vbix_tmd_nu(rule, mu, zeta);
	if (isnan(nu))
		return luaL_error(L, "vbix.tune: rule %s has no real tuning ratio at mu = %f, zeta = %f",
				  vbix_tmd_rule_names[rule], mu, zeta);
	lua_pushnumber(L, nu);
	return 1;
}

/* vbix.tmd_damping(rule, mu) -> zeta of the TMD */
static int l_tmd_damping(lua_State *L)
{
	int rule = luaL_checkoption(L, 1, NULL, vbix_tmd_damping_names);
	double mu = luaL_checknumber(L, 2);
	luaL_argcheck(L, mu >= 0 && mu <= 0.5, 2, "mass ratio mu must be in [0, 0.5]");
	lua_pushnumber(L, vbix_tmd_zeta(rule, mu));
	return 1;
}

/* vbix.crack_theta(model, delta, h, L) -> non-dimensional flexibility */
static int l_crack_theta(lua_State *L)
{
	int model = luaL_checkoption(L, 1, NULL, vbix_crack_model_names);
	double delta = luaL_checknumber(L, 2), h = luaL_checknumber(L, 3), span = luaL_checknumber(L, 4);
	luaL_argcheck(L, delta >= 0 && delta < 1, 2, "crack depth ratio must be in [0, 1)");
	luaL_argcheck(L, h > 0 && isfinite(h), 3, "depth h must be a finite number > 0 m");
	luaL_argcheck(L, span > 0 && isfinite(span), 4, "span L must be a finite number > 0 m");
	double theta = vbix_crack_theta(model, delta, h, span);
	if (!isfinite(theta)) {
		char msg[200];
		snprintf(msg, sizeof msg,
			 "vbix.crack_theta: theta is not finite for h = %g m, L = %g m (h / L = %g): "
			 "give the depth and span of a real beam",
			 h, span, h / span);
		return luaL_error(L, "%s", msg);
	}
	lua_pushnumber(L, theta);
	return 1;
}

/* vbix.quantity(text, unit, [span]) -> number in the SI unit */
static int l_quantity(lua_State *L)
{
	luaL_checkstring(L, 1);
	const char *text = vbl_tostring_nonul(L, 1, "vbix.quantity: text");
	const char *unit = lua_isnoneornil(L, 2) ? "" : vbl_tostring_nonul(L, 2, "vbix.quantity: unit");
	double span = luaL_optnumber(L, 3, NAN), v;
	vbix_error err;
	vbix_error_clear(&err);
	/* the target must be a unit vbix converts to: "1 <unit>" parses as it */
	char probe[64];
	snprintf(probe, sizeof probe, "1%s", unit);
	if (*unit &&
	    (strlen(unit) >= sizeof probe - 2 || vbix_parse_quantity(probe, unit, 1.0, &v, &err) != VBIX_OK))
		return luaL_error(L,
				  "vbix.quantity: '%s' is not an SI unit vbix converts to (m, m/s, m/s^2, Pa, kg, "
				  "N/m, N s/m, s, m^2, m^4, kg/m^3, or \"\")",
				  unit);
	if (vbix_parse_quantity(text, unit, span, &v, &err) != VBIX_OK)
		return luaL_error(L, "vbix.quantity: %s", err.msg);
	if (!isfinite(v))
		return luaL_error(L, "vbix.quantity: '%s' needs the span: vbix.quantity(\"%s\", \"m\", L)", text,
				  text);
	lua_pushnumber(L, v);
	return 1;
}

/* vbix.registry() -> {{key, unit, type, default, min, max, choices, desc, group}, ...} */
static int l_registry(lua_State *L)
{
	static const char *const types[] = {"real", "integer", "choice", "boolean", "choice_or_real", "string"};
	size_t n = 0;
	const vbix_param_info *reg = vbix_registry(&n);
	lua_createtable(L, (int)n, 0);
	for (size_t i = 0; i < n; i++) {
		const vbix_param_info *e = &reg[i];
		char buf[200];
		lua_createtable(L, 0, 10);
		lua_pushstring(L, e->key);
		lua_setfield(L, -2, "key");
		lua_pushstring(L, e->unit);
		lua_setfield(L, -2, "unit");
		lua_pushstring(L, types[e->type]);
		lua_setfield(L, -2, "type");
		vbix_param_format_default(e, buf, sizeof buf);
		lua_pushstring(L, buf);
		lua_setfield(L, -2, "default");
		vbix_param_format_range(e, buf, sizeof buf);
		lua_pushstring(L, buf);
		lua_setfield(L, -2, "range");
		if ((e->type == VBIX_PT_REAL || e->type == VBIX_PT_INT) && isfinite(e->min)) {
			lua_pushnumber(L, e->min);
			lua_setfield(L, -2, "min");
		}
		if ((e->type == VBIX_PT_REAL || e->type == VBIX_PT_INT) && isfinite(e->max)) {
			lua_pushnumber(L, e->max);
			lua_setfield(L, -2, "max");
		}
		if (e->choices) {
			lua_newtable(L);
			for (int k = 0; e->choices[k]; k++) {
				lua_pushstring(L, e->choices[k]);
				lua_rawseti(L, -2, k + 1);
			}
			lua_setfield(L, -2, "choices");
		}
		lua_pushstring(L, e->desc);
		lua_setfield(L, -2, "desc");
		lua_pushstring(L, e->group);
		lua_setfield(L, -2, "group");
		lua_rawseti(L, -2, (lua_Integer)i + 1);
	}
	return 1;
}

/* vbix.presets() -> {name, ...} sorted */
static int l_presets(lua_State *L)
{
	char names[64][64];
	int n = preset_list(names, 64);
	lua_createtable(L, n, 0);
	for (int i = 0; i < n; i++) {
		lua_pushstring(L, names[i]);
		lua_rawseti(L, -2, i + 1);
	}
	return 1;
}

/* vbix.preset_description(name) -> its description, or "" */
static int l_preset_description(lua_State *L)
{
	luaL_checkstring(L, 1);
	const char *name = vbl_tostring_nonul(L, 1, "vbix.preset_description: name");
	vbl_ctx *c = vbl_ctx_of(L);
	const char *dirs[3] = {c->script_dir[0] ? c->script_dir : c->out_dir, c->out_dir, NULL};
	char buf[256];
	vbix_error err;
	vbix_error_clear(&err);
	if (preset_describe_in(name, c->o && c->o->trusted ? NULL : dirs, buf, sizeof buf, &err) != VBIX_OK)
		return luaL_error(L, "vbix.preset_description: %s", err.msg);
	lua_pushstring(L, buf);
	return 1;
}

/* vbix.sweep(model, axes, [opts]) = model:sweep(axes, opts) */
static int l_sweep(lua_State *L)
{
	vbl_check_model(L, 1);
	return vbl_sweep(L);
}

/* print(...) through the scenario's log (the TUI's pane, or stdout). */
int vbl_print(lua_State *L)
{
	vbl_ctx *c = vbl_ctx_of(L);
	int n = lua_gettop(L);
	luaL_Buffer b;
	luaL_buffinit(L, &b);
	for (int i = 1; i <= n; i++) {
		if (i > 1)
			luaL_addchar(&b, '\t');
		luaL_tolstring(L, i, NULL);
		luaL_addvalue(&b);
	}
	luaL_pushresult(&b);
	vbl_log(c, lua_tostring(L, -1));
	return 0;
}

/* vbix.printf(fmt, ...) = print(string.format(fmt, ...)) */
static int l_printf(lua_State *L)
{
	vbl_ctx *c = vbl_ctx_of(L);
	luaL_checkstring(L, 1);
	lua_pushvalue(L, lua_upvalueindex(1)); /* string.format */
	lua_insert(L, 1);
	lua_call(L, lua_gettop(L) - 1, 1);
	vbl_log(c, lua_tostring(L, -1));
	return 0;
}

/* The library table, its metatables, and the prelude run over it. */
int luaopen_vbix(lua_State *L)
{
	static const luaL_Reg funcs[] = {
		{"model", vbl_model_new},
		{"params", vbl_params},
		{"tune", l_tune},
		{"tmd_damping", l_tmd_damping},
		{"crack_theta", l_crack_theta},
		{"quantity", l_quantity},
		{"registry", l_registry},
		{"schema", vbl_schema},
		{"presets", l_presets},
		{"preset_description", l_preset_description},
		{"sweep", l_sweep},
		{"design", vbl_design},
		{"write_csv", vbl_write_csv},
		{"write_json", vbl_write_json},
		{"write_text", vbl_write_text},
		{"json", vbl_json},
		{"plot", vbl_plot},
		{"out_dir", vbl_out_dir},
		{NULL, NULL},
	};

	luaL_newmetatable(L, VBL_SCRATCH_MT);
	lua_pushcfunction(L, vbl_scratch_gc);
	lua_setfield(L, -2, "__gc");
	lua_pushboolean(L, 0);
	lua_setfield(L, -2, "__metatable");
	lua_pop(L, 1);
	vbl_model_register(L);

	luaL_newlib(L, funcs);
	lua_pushliteral(L, VBIX_VERSION);
	lua_setfield(L, -2, "version");
	lua_getglobal(L, LUA_STRLIBNAME);
	lua_getfield(L, -1, "format");
	lua_remove(L, -2);
	lua_pushcclosure(L, l_printf, 1);
	lua_setfield(L, -2, "printf");
	if (luaL_loadbufferx(L, vbl_prelude, sizeof vbl_prelude - 1, "=vbix prelude", "t") != LUA_OK)
		return lua_error(L);
	lua_pushvalue(L, -2);
	lua_call(L, 1, 0);
	return 1;
}
