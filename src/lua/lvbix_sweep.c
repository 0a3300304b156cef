/* m:sweep / vbix.sweep: parameter grids on the engine's thread pool. The
 * whole grid is charged to the instruction budget before it runs; Ctrl-C
 * and the wall-clock limit stop it between points. */
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>

#include "lvbix.h"

/* Reads one axis {key, values} (values: array of numbers/strings, or a
 * "START:STOP:STEP" / "V1,V2" string) into ax. */
static void read_axis(lua_State *L, int key_idx, int val_idx, const vbix_params *base, vbix_sweep_axis *ax,
		      const char *fname)
{
	vbix_error err;
	vbix_error_clear(&err);
	memset(ax, 0, sizeof *ax);
	if (lua_type(L, key_idx) != LUA_TSTRING)
		luaL_error(L, "%s: an axis key must be a parameter name", fname);
	const char *key = vbl_tostring_nonul(L, key_idx, "sweep: axis key");
	if (!vbix_param_find(key)) {
		const char *near = vbix_param_suggest(key);
		luaL_error(L, "%s: unknown parameter '%s'%s%s%s", fname, key, near ? " (did you mean '" : "",
			   near ? near : "", near ? "'?)" : "");
	}
	if (vbix_param_find(key)->type == VBIX_PT_STRING)
		luaL_error(L, "%s: '%s' is text, it cannot be swept (sweep road.seed or road.class instead)", fname,
			   key);
	if (lua_type(L, val_idx) == LUA_TSTRING) {
		if (vbix_sweep_axis_parse(key, vbl_tostring_nonul(L, val_idx, "sweep: values"), base->L, ax,
					  &err) != VBIX_OK)
			luaL_error(L, "%s: %s", fname, err.msg);
		return;
	}
	if (lua_type(L, val_idx) != LUA_TTABLE)
		luaL_error(L, "%s: values of '%s' must be an array or a \"START:STOP:STEP\" string, got %s", fname,
			   key, luaL_typename(L, val_idx));
	lua_Integer n = luaL_len(L, val_idx);
	if (n < 1 || n > VBIX_SWEEP_MAX_ROWS)
		luaL_error(L, "%s: '%s' needs 1..%d values, got %I", fname, key, VBIX_SWEEP_MAX_ROWS, n);
	snprintf(ax->key, sizeof ax->key, "%s", key);
	ax->values = malloc(sizeof *ax->values * (size_t)n);
	if (!ax->values)
		luaL_error(L, "%s: out of memory", fname);
	ax->n = (int)n;
	for (lua_Integer i = 1; i <= n; i++) {
		vbix_params scratch = *base;
		lua_geti(L, val_idx, i);
		int t = lua_type(L, -1);
		int rc;
		if (t == LUA_TNUMBER)
			rc = vbix_param_set_number(&scratch, key, lua_tonumber(L, -1), &err);
		else if (t == LUA_TSTRING)
			rc = vbix_param_set(&scratch, key, vbl_tostring_nonul(L, -1, "sweep: value"), &err);
		else
			rc = vbix_fail(&err, VBIX_EINPUT, "%s[%d] is a %s", key, (int)i, luaL_typename(L, -1));
		if (rc != VBIX_OK)
			luaL_error(L, "%s: %s", fname, err.msg);
		vbix_param_get(&scratch, key, &ax->values[i - 1], NULL);
		lua_pop(L, 1);
	}
}

/* Progress of the engine's sweep: stop on Ctrl-C or past the deadline
 * (called from the pool's threads; sandbox_should_stop only reads). */
static int sweep_progress(void *ctx, size_t done, size_t total)
{
	(void)done;
	(void)total;
	return sandbox_should_stop(ctx);
}

static int key_cmp(const void *a, const void *b)
{
	return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* Reads the axes table at index 2 into s->axes. */
static void read_axes(lua_State *L, vbl_model *lm, vbl_scratch *s)
{
	lua_Integer n = luaL_len(L, 2);
	if (n > 0) {
		if (n > VBIX_SWEEP_MAX_AXES)
			luaL_error(L, "sweep: at most %d axes, got %I", VBIX_SWEEP_MAX_AXES, n);
		for (lua_Integer i = 1; i <= n; i++) {
			lua_geti(L, 2, i);
			if (lua_type(L, -1) != LUA_TTABLE)
				luaL_error(L, "sweep: axis %I must be {\"key\", values}, got %s", i,
					   luaL_typename(L, -1));
			lua_geti(L, -1, 1);
			lua_geti(L, -2, 2);
			read_axis(L, -2, -1, &lm->p, &s->axes[s->naxes++], "sweep");
			lua_pop(L, 3);
		}
		return;
	}
	const char *keys[VBIX_SWEEP_MAX_AXES];
	int nk = 0;
	lua_pushnil(L);
	while (lua_next(L, 2)) {
		lua_pop(L, 1);
		if (lua_type(L, -1) != LUA_TSTRING)
			luaL_error(L, "sweep: axes must be {{\"key\", values}, ...} or {key = values}");
		if (nk >= VBIX_SWEEP_MAX_AXES)
			luaL_error(L, "sweep: at most %d axes", VBIX_SWEEP_MAX_AXES);
		keys[nk++] = lua_tostring(L, -1); /* anchored by the table */
	}
	if (nk == 0)
		luaL_error(L, "sweep: no axes given");
	qsort(keys, (size_t)nk, sizeof keys[0], key_cmp);
	for (int i = 0; i < nk; i++) {
		lua_pushstring(L, keys[i]);
		lua_getfield(L, 2, keys[i]);
		read_axis(L, -2, -1, &lm->p, &s->axes[s->naxes++], "sweep");
		lua_pop(L, 2);
	}
}

/* Pushes value v of axis ax: a choice name, a boolean or a number. */
static void push_axis_value(lua_State *L, const vbix_sweep_axis *ax, double v)
{
	const vbix_param_info *e = vbix_param_find(ax->key);
	if (e && e->type == VBIX_PT_ENUM && v >= 0 && e->choices[(int)v])
		lua_pushstring(L, e->choices[(int)v]);
	else if (e && e->type == VBIX_PT_BOOL)
		lua_pushboolean(L, v != 0);
	else
		lua_pushnumber(L, v);
}

/* Pushes row r's axis values (by key and in row.values). */
static void push_row_values(lua_State *L, const vbl_scratch *s, const vbix_sweep_row *row)
{
	lua_createtable(L, s->naxes, 0);
	for (int a = 0; a < s->naxes; a++) {
		push_axis_value(L, &s->axes[a], row->values[a]);
		lua_pushvalue(L, -1);
		lua_rawseti(L, -3, a + 1);
		lua_setfield(L, -3, s->axes[a].key);
	}
	lua_setfield(L, -2, "values");
}

/* Sets t[k] (t at index t, a string key or, for k NULL, the integer i) to
 * its table, created when absent, and leaves that table on the stack. */
static void subtable(lua_State *L, int t, const char *k, lua_Integer i)
{
	if (k)
		lua_getfield(L, t, k);
	else
		lua_geti(L, t, i);
	if (!lua_isnil(L, -1))
		return;
	lua_pop(L, 1);
	lua_newtable(L);
	lua_pushvalue(L, -1);
	if (k)
		lua_setfield(L, t < 0 ? t - 2 : t, k);
	else
		lua_seti(L, t < 0 ? t - 2 : t, i);
}

/* Stores the statistics of quantity q in the group table on top of the
 * stack: g[no_tmd|tmd|control_pct][field][peak] (a REAL field directly, a
 * PER_TMD or ARRAY field by TMD or axle number). */
static void set_stat(lua_State *L, int q, const vbix_stat *st)
{
	vbix_stat_quantity info;
	vbix_stats_quantity(q, &info);
	if (!info.field)
		return;
	subtable(L, -1, info.group, 0);
	if (info.field->type == VBIX_FIELD_REAL)
		subtable(L, -1, info.field->name, 0);
	else if (info.field->type == VBIX_FIELD_PEAKS) {
		subtable(L, -1, info.field->name, 0);
		subtable(L, -1, vbix_schema_peaks.fields[info.index].name, 0);
		lua_remove(L, -2);
	} else {
		subtable(L, -1, info.field->name, 0);
		subtable(L, -1, NULL, info.index + 1);
		lua_remove(L, -2);
	}
	vbl_set_stat(L, st);
	lua_pushstring(L, info.unit ? info.unit : "");
	lua_setfield(L, -2, "unit");
	lua_pop(L, 2);
}

/* Sets rows.stats (rows on top of the stack) to the statistics over axis:
 * {axis, rows, failed, groups = {{[key] = value of each other axis, rows,
 * failed, failures = {{[axis] = value, error}}, no_tmd, tmd, control_pct}}}. */
static void set_stats(lua_State *L, const vbl_scratch *s, size_t nrows, const char *axis)
{
	vbix_stats st;
	vbix_error err;
	vbix_error_clear(&err);
	if (vbix_stats_reduce(s->axes, s->naxes, axis, s->rows, nrows, &st, &err) != VBIX_OK)
		vbl_engine_error(L, "sweep", &err);
	const vbix_sweep_axis *ax = &s->axes[st.axis];
	int nq = vbix_stats_nquantities();
	lua_createtable(L, 0, 4);
	lua_pushstring(L, ax->key);
	lua_setfield(L, -2, "axis");
	lua_pushinteger(L, (lua_Integer)st.nrows);
	lua_setfield(L, -2, "rows");
	lua_pushinteger(L, (lua_Integer)st.nfailed);
	lua_setfield(L, -2, "failed");
	lua_createtable(L, (int)st.ngroups, 0);
	for (size_t g = 0; g < st.ngroups; g++) {
		const vbix_stats_group *G = &st.groups[g];
		lua_createtable(L, 0, s->naxes + 6);
		for (int a = 0; a < s->naxes; a++) {
			if (a == st.axis)
				continue;
			push_axis_value(L, &s->axes[a], G->values[a]);
			lua_setfield(L, -2, s->axes[a].key);
		}
		lua_pushinteger(L, (lua_Integer)G->nrows);
		lua_setfield(L, -2, "rows");
		lua_pushinteger(L, (lua_Integer)G->nfailed);
		lua_setfield(L, -2, "failed");
		lua_createtable(L, (int)G->nfailed, 0);
		lua_Integer nf = 0;
		for (size_t k = 0; k < G->nrows; k++) {
			const vbix_sweep_row *r = &s->rows[G->rows[k]];
			if (r->status == VBIX_OK)
				continue;
			lua_createtable(L, 0, 2);
			push_axis_value(L, ax, r->values[st.axis]);
			lua_setfield(L, -2, ax->key);
			lua_pushstring(L, r->msg);
			lua_setfield(L, -2, "error");
			lua_rawseti(L, -2, ++nf);
		}
		lua_setfield(L, -2, "failures");
		for (int q = 0; q < nq; q++)
			if (G->stat[q].n > 0)
				set_stat(L, q, &G->stat[q]);
		lua_rawseti(L, -2, (lua_Integer)g + 1);
	}
	vbix_stats_free(&st);
	lua_setfield(L, -2, "groups");
	lua_setfield(L, -2, "stats");
}

/* m:sweep(axes, [{jobs = 0, stats = KEY|true}]) -> rows. axes: {{"key",
 * values}, ...} in order (first slowest), or {key = values} (keys sorted).
 * Each row: {[key] = value..., values = {...}, ok, error, cases,
 * control_pct}; with stats, rows.stats holds the statistics over axis KEY
 * (true: road.seed), see set_stats. */
int vbl_sweep(lua_State *L)
{
	vbl_model *lm = vbl_check_model(L, 1);
	luaL_checktype(L, 2, LUA_TTABLE);
	vbl_check_opts(L, 3);
	vbl_ctx *c = vbl_ctx_of(L);
	vbl_guard(L, c);
	int jobs = (int)vbl_opt_int(L, 3, "jobs", c->o ? c->o->jobs : 0, 0, 1024, "sweep");
	const char *stats_axis = NULL;
	if (lua_istable(L, 3)) {
		lua_getfield(L, 3, "stats");
		if (lua_type(L, -1) == LUA_TSTRING)
			stats_axis = vbl_tostring_nonul(L, -1, "sweep: stats"); /* anchored by opts */
		else if (lua_toboolean(L, -1) && lua_type(L, -1) == LUA_TBOOLEAN)
			stats_axis = "road.seed";
		else if (!lua_isnil(L, -1) && lua_toboolean(L, -1))
			luaL_error(L, "sweep: stats must be an axis key or true (road.seed), got %s",
				   luaL_typename(L, -1));
		lua_pop(L, 1);
	}
	vbl_scratch *s = vbl_scratch_new(L);
	read_axes(L, lm, s);

	/* the budget: every point about as long as the base model's run */
	double points = 1;
	for (int a = 0; a < s->naxes; a++)
		points *= s->axes[a].n;
	const vbix_model *m = lm->m;
	double steps = vbl_case_steps(m);
	sandbox_charge(L, points * steps * (1 + (vbix_model_ntmd(m) > 0)), "sweep");

	size_t nrows = 0;
	vbix_error err;
	vbix_error_clear(&err);
	int rc = vbix_sweep(&lm->p, s->axes, s->naxes, jobs, sweep_progress, c->sb, &s->rows, &nrows, &err);
	sandbox_check_abort(L);
	if (rc != VBIX_OK)
		vbl_engine_error(L, "sweep", &err);

	lua_createtable(L, (int)nrows, 0);
	for (size_t r = 0; r < nrows; r++) {
		const vbix_sweep_row *row = &s->rows[r];
		lua_createtable(L, 0, s->naxes + 5);
		push_row_values(L, s, row);
		lua_pushboolean(L, row->status == VBIX_OK);
		lua_setfield(L, -2, "ok");
		if (row->status != VBIX_OK) {
			lua_pushstring(L, row->msg);
			lua_setfield(L, -2, "error");
		} else {
			vbl_set_cases(L, &row->result);
		}
		lua_rawseti(L, -2, (lua_Integer)r + 1);
	}
	if (stats_axis)
		set_stats(L, s, nrows, stats_axis);
	vbl_scratch_release(s);
	return 1;
}
