/* Helpers shared by the `vbix` library's files: the scenario context,
 * scratch blocks (C buffers freed when a Lua error unwinds, like
 * luaL_Buffer), option tables, checked strings and keys. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>

#include "lvbix.h"

/* The context the runner stored in the registry. */
vbl_ctx *vbl_ctx_of(lua_State *L)
{
	lua_getfield(L, LUA_REGISTRYINDEX, VBL_CTX_KEY);
	vbl_ctx *c = lua_touserdata(L, -1);
	lua_pop(L, 1);
	if (!c)
		luaL_error(L, "vbix: no scenario context (internal error)");
	return c;
}

/* Stops the script in describe mode. */
void vbl_guard(lua_State *L, vbl_ctx *c)
{
	if (c->describe) {
		c->stopped = 1;
		luaL_error(L, "vbix: stopped after reading the scenario's parameters");
	}
}

/* To the log callback, or stdout. */
void vbl_log(vbl_ctx *c, const char *text)
{
	if (c->describe)
		return;
	if (c->o && c->o->log) {
		c->o->log(c->o->log_ctx, text);
	} else {
		fputs(text, stdout);
		fputc('\n', stdout);
		fflush(stdout);
	}
}

/* Frees the buffers of s. */
void vbl_scratch_release(vbl_scratch *s)
{
	vbix_history_free(&s->hist[0]);
	vbix_history_free(&s->hist[1]);
	free(s->rows);
	s->rows = NULL;
	for (int i = 0; i < s->naxes; i++)
		vbix_sweep_axis_free(&s->axes[i]);
	s->naxes = 0;
	for (int i = 0; i < s->narrays; i++)
		free(s->arrays[i]);
	s->narrays = 0;
	free(s->text);
	s->text = NULL;
	s->len = s->cap = 0;
}

/* __gc of a scratch block. */
int vbl_scratch_gc(lua_State *L)
{
	vbl_scratch_release(luaL_checkudata(L, 1, VBL_SCRATCH_MT));
	return 0;
}

/* A zeroed scratch userdata on the stack. */
vbl_scratch *vbl_scratch_new(lua_State *L)
{
	vbl_scratch *s = lua_newuserdatauv(L, sizeof *s, 0);
	memset(s, 0, sizeof *s);
	luaL_setmetatable(L, VBL_SCRATCH_MT);
	return s;
}

/* Grows the text by doubling. */
void vbl_append(lua_State *L, vbl_scratch *s, const char *text, size_t n)
{
	if (s->len + n + 1 > s->cap) {
		size_t cap = s->cap ? s->cap : 256;
		while (cap < s->len + n + 1)
			cap *= 2;
		char *q = realloc(s->text, cap);
		if (!q)
			luaL_error(L, "out of memory");
		s->text = q;
		s->cap = cap;
	}
	memcpy(s->text + s->len, text, n);
	s->len += n;
	s->text[s->len] = '\0';
}

/* A C string. */
void vbl_puts(lua_State *L, vbl_scratch *s, const char *text)
{
	vbl_append(L, s, text, strlen(text));
}

/* %.10g, or null when not finite (JSON). */
void vbl_number(lua_State *L, vbl_scratch *s, double v)
{
	char buf[40];
	if (isfinite(v))
		snprintf(buf, sizeof buf, "%.10g", v);
	else
		snprintf(buf, sizeof buf, "null");
	vbl_puts(L, s, buf);
}

/* Reads t[1..#t] as numbers into a buffer owned by s. */
double *vbl_numbers(lua_State *L, vbl_scratch *s, int idx, size_t *n, const char *fname, const char *what)
{
	idx = lua_absindex(L, idx);
	if (lua_type(L, idx) != LUA_TTABLE)
		luaL_error(L, "%s: %s must be an array of numbers, got %s", fname, what, luaL_typename(L, idx));
	if (s->narrays >= (int)(sizeof s->arrays / sizeof s->arrays[0]))
		luaL_error(L, "%s: too many arrays", fname);
	lua_Integer len = luaL_len(L, idx);
	if (len < 0 || (lua_Unsigned)len > ((size_t)-1) / sizeof(double) / 2)
		luaL_error(L, "%s: %s has a length of %I", fname, what, (lua_Integer)len);
	double *a = malloc(sizeof *a * (size_t)(len > 0 ? len : 1));
	if (!a)
		luaL_error(L, "%s: out of memory for %I values of %s", fname, (lua_Integer)len, what);
	s->arrays[s->narrays++] = a;
	for (lua_Integer i = 1; i <= len; i++) {
		int isnum = 0;
		lua_geti(L, idx, i);
		a[i - 1] = lua_tonumberx(L, -1, &isnum);
		if (!isnum)
			luaL_error(L, "%s: %s[%I] is a %s, not a number", fname, what, (lua_Integer)i,
				   luaL_typename(L, -1));
		lua_pop(L, 1);
	}
	*n = (size_t)len;
	return a;
}

/* t[key] as a boolean. */
int vbl_opt_bool(lua_State *L, int t, const char *key, int def)
{
	if (lua_type(L, t) != LUA_TTABLE)
		return def;
	lua_getfield(L, t, key);
	int v = lua_isnil(L, -1) ? def : lua_toboolean(L, -1);
	lua_pop(L, 1);
	return v;
}

/* t[key] as an integer in lo..hi. */
lua_Integer vbl_opt_int(lua_State *L, int t, const char *key, lua_Integer def, lua_Integer lo, lua_Integer hi,
			const char *fname)
{
	if (lua_type(L, t) != LUA_TTABLE)
		return def;
	lua_getfield(L, t, key);
	lua_Integer v = def;
	if (!lua_isnil(L, -1)) {
		int ok = 0;
		v = lua_tointegerx(L, -1, &ok);
		if (!ok || v < lo || v > hi)
			luaL_error(L, "%s: option '%s' must be an integer in %I..%I", fname, key, (lua_Integer)lo,
				   (lua_Integer)hi);
	}
	lua_pop(L, 1);
	return v;
}

/* t[key] as a finite number. */
double vbl_opt_number(lua_State *L, int t, const char *key, double def, const char *fname)
{
	if (lua_type(L, t) != LUA_TTABLE)
		return def;
	lua_getfield(L, t, key);
	int given = !lua_isnil(L, -1), ok = 0;
	double v = given ? lua_tonumberx(L, -1, &ok) : def;
	if (given && !(ok && isfinite(v)))
		luaL_error(L, "%s: option '%s' must be a finite number, got %s", fname, key, luaL_typename(L, -1));
	lua_pop(L, 1);
	return v;
}

/* t[key], one of names (NULL-terminated), as its index. */
int vbl_opt_choice(lua_State *L, int t, const char *key, const char *const *names, int def, const char *fname)
{
	if (lua_type(L, t) != LUA_TTABLE)
		return def;
	lua_getfield(L, t, key);
	int v = def;
	if (!lua_isnil(L, -1)) {
		const char *s = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "";
		for (v = 0; names[v] && strcmp(names[v], s); v++)
			;
		if (!names[v]) {
			luaL_Buffer b;
			luaL_buffinit(L, &b);
			for (int i = 0; names[i]; i++) {
				luaL_addstring(&b, i ? "|" : "");
				luaL_addstring(&b, names[i]);
			}
			luaL_pushresult(&b);
			const char *allowed = lua_tostring(L, -1);
			const char *given = luaL_tolstring(L, -2, NULL);
			luaL_error(L, "%s: option '%s' = '%s': allowed %s", fname, key, given, allowed);
		}
	}
	lua_pop(L, 1);
	return v;
}

/* nil or a table. */
void vbl_check_opts(lua_State *L, int idx)
{
	if (!lua_isnoneornil(L, idx))
		luaL_checktype(L, idx, LUA_TTABLE);
}

/* A string without NUL bytes: "80\0km/h" would otherwise be read as 80. */
const char *vbl_tostring_nonul(lua_State *L, int idx, const char *what)
{
	size_t n = 0;
	const char *s = lua_tolstring(L, idx, &n);
	if (!s)
		luaL_error(L, "%s: a string expected, got %s", what, luaL_typename(L, idx));
	if (strlen(s) != n)
		luaL_error(L, "%s: '%s...' holds a NUL byte (\\0): refused", what, s);
	return s;
}

/* A registry key, with the nearest one suggested. */
const vbix_param_info *vbl_check_key(lua_State *L, int idx)
{
	luaL_checkstring(L, idx);
	const char *key = vbl_tostring_nonul(L, idx, "parameter name");
	const vbix_param_info *e = vbix_param_find(key);
	if (!e) {
		const char *near = vbix_param_suggest(key);
		luaL_error(L, "unknown parameter '%s'%s%s%s (see vbix params)", key, near ? " (did you mean '" : "",
			   near ? near : "", near ? "'?)" : "");
	}
	return e;
}

/* fname: the engine's message. */
void vbl_engine_error(lua_State *L, const char *fname, const vbix_error *err)
{
	luaL_error(L, "%s: %s", fname, err->msg);
}
