/* Engine results as Lua tables. Every result table is produced from the
 * result schema (vbix.h): the same names as `vbix run --json`, no field
 * listed here by hand. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <lauxlib.h>

#include "lvbix.h"

/* The schemas in the order of run --json's units object. */
static const vbix_schema *const all_schemas[] = {&vbix_schema_mode,  &vbix_schema_tmd,  &vbix_schema_vehicle,
						 &vbix_schema_run,   &vbix_schema_case, &vbix_schema_control,
						 &vbix_schema_peaks, &vbix_schema_road};
#define NSCHEMAS ((int)(sizeof all_schemas / sizeof all_schemas[0]))

static void set_num(lua_State *L, const char *key, double v)
{
	if (isfinite(v)) {
		lua_pushnumber(L, v);
		lua_setfield(L, -2, key);
	}
}

/* {bridge_disp = ..., ...}: one entry per peak quantity of the schema. */
void vbl_push_peaks(lua_State *L, const vbix_peaks *p)
{
	lua_createtable(L, 0, VBIX_NPEAK);
	for (int i = 0; i < vbix_schema_peaks.nfields; i++) {
		const vbix_field *f = &vbix_schema_peaks.fields[i];
		set_num(L, f->name, vbix_field_number(f, p));
	}
}

/* n, mean, sd, p95, min and max of st into the table on top. */
void vbl_set_stat(lua_State *L, const vbix_stat *st)
{
	lua_pushinteger(L, (lua_Integer)st->n);
	lua_setfield(L, -2, "n");
	const char *const keys[] = {"mean", "sd", "p95", "min", "max"};
	const double v[] = {st->mean, st->sd, st->p95, st->min, st->max};
	for (int i = 0; i < 5; i++)
		set_num(L, keys[i], v[i]);
}

/* Sets field f of record rec into the table on top. */
static void set_field(lua_State *L, const vbix_field *f, const void *rec, int ntmd)
{
	switch (f->type) {
	case VBIX_FIELD_INT:
		lua_pushinteger(L, (lua_Integer)vbix_field_number(f, rec));
		break;
	case VBIX_FIELD_BOOL:
		lua_pushboolean(L, vbix_field_number(f, rec) != 0);
		break;
	case VBIX_FIELD_TEXT:
		lua_pushstring(L, vbix_field_text(f, rec));
		break;
	case VBIX_FIELD_PEAKS:
		vbl_push_peaks(L, (const vbix_peaks *)(const void *)vbix_field_array(f, rec));
		break;
	case VBIX_FIELD_PER_TMD:
	case VBIX_FIELD_ARRAY: {
		const int count = f->type == VBIX_FIELD_PER_TMD ? ntmd : vbix_field_count(f, rec);
		if (count <= 0)
			return;
		const double *a = vbix_field_array(f, rec);
		lua_createtable(L, count, 0);
		for (int i = 0; i < count; i++) {
			lua_pushnumber(L, a[i]);
			lua_rawseti(L, -2, i + 1);
		}
		break;
	}
	default:
		set_num(L, f->name, vbix_field_number(f, rec));
		return;
	}
	lua_setfield(L, -2, f->name);
}

/* A table of the schema's fields of rec. */
void vbl_push_schema(lua_State *L, const vbix_schema *s, const void *rec, int ntmd)
{
	lua_createtable(L, 0, s->nfields);
	for (int i = 0; i < s->nfields; i++)
		set_field(L, &s->fields[i], rec, ntmd);
}

/* One case: passage, free, overall, min_contact_force, peak_time, max_stroke. */
void vbl_push_case(lua_State *L, const vbix_case_result *c)
{
	vbl_push_schema(L, &vbix_schema_case, c, c->ntmd);
}

/* cases = {no_tmd, tmd} and control_pct = {passage, free, overall}. */
void vbl_set_cases(lua_State *L, const vbix_run_result *r)
{
	lua_createtable(L, 0, 2);
	vbl_push_case(L, &r->no_tmd);
	lua_setfield(L, -2, "no_tmd");
	if (r->has_tmd) {
		vbl_push_case(L, &r->tmd);
		lua_setfield(L, -2, "tmd");
	}
	lua_setfield(L, -2, "cases");
	if (r->has_tmd) {
		vbl_push_schema(L, &vbix_schema_control, r, 0);
		lua_setfield(L, -2, "control_pct");
	}
}

/* Pushes the value of registry entry e in p: number, integer, boolean or
 * choice name; nil for an unresolved auto. */
void vbl_push_param(lua_State *L, const vbix_params *p, const vbix_param_info *e)
{
	double v = 0;
	vbix_param_get(p, e->key, &v, NULL);
	if (e->type == VBIX_PT_BOOL) {
		lua_pushboolean(L, v != 0);
	} else if (e->type == VBIX_PT_STRING) {
		char buf[VBIX_PARAM_STRING_MAX];
		vbix_param_format(p, e->key, buf, sizeof buf);
		lua_pushstring(L, buf);
	} else if (e->type == VBIX_PT_ENUM ||
		   (e->type == VBIX_PT_ENUM_OR_REAL && p->tmd_damping != VBIX_TMDDAMP_VALUE)) {
		char buf[64];
		vbix_param_format(p, e->key, buf, sizeof buf);
		lua_pushstring(L, buf);
	} else if (e->type == VBIX_PT_INT) {
		lua_pushinteger(L, (lua_Integer)v);
	} else if (isnan(v)) {
		lua_pushnil(L);
	} else {
		lua_pushnumber(L, v);
	}
}

/* {key = value} for every registry key. */
void vbl_push_params(lua_State *L, const vbix_params *p)
{
	size_t n = 0;
	const vbix_param_info *reg = vbix_registry(&n);
	lua_createtable(L, 0, (int)n);
	for (size_t i = 0; i < n; i++) {
		vbl_push_param(L, p, &reg[i]);
		lua_setfield(L, -2, reg[i].key);
	}
}

/* {{n, f_hz, ...}, ...} of every mode kept. */
void vbl_push_modes(lua_State *L, const vbix_model *m)
{
	int n = vbix_model_nmodes(m);
	lua_createtable(L, n, 0);
	for (int j = 0; j < n; j++) {
		vbl_push_schema(L, &vbix_schema_mode, vbix_model_mode(m, j), 0);
		lua_rawseti(L, -2, j + 1);
	}
}

/* {{x, mass, ...}, ...} of every TMD. */
void vbl_push_tmds(lua_State *L, const vbix_model *m)
{
	int n = vbix_model_ntmd(m);
	lua_createtable(L, n, 0);
	for (int i = 0; i < n; i++) {
		vbl_push_schema(L, &vbix_schema_tmd, vbix_model_tmd(m, i), 0);
		lua_rawseti(L, -2, i + 1);
	}
}

/* The vehicle object: weight and the passage's kinematics. */
void vbl_push_kinematics(lua_State *L, const vbix_model *m)
{
	vbix_summary sum;
	vbix_summarise(m, NULL, &sum);
	vbl_push_schema(L, &vbix_schema_vehicle, &sum, 0);
}

/* Pushes p / ref peak by peak (0 where ref is 0). */
static void push_normalised(lua_State *L, const vbix_peaks *p, const vbix_peaks *ref)
{
	vbix_peaks n;
	for (int i = 0; i < VBIX_NPEAK; i++)
		n.v[i] = ref->v[i] > 0 ? p->v[i] / ref->v[i] : 0.0;
	vbl_push_peaks(L, &n);
}

/* The run --json object of m and r as a table. */
void vbl_push_run(lua_State *L, const vbix_model *m, const vbix_run_result *r)
{
	vbix_summary sum;
	vbix_summarise(m, r, &sum);
	vbl_push_schema(L, &vbix_schema_run, &sum, 0); /* dt, static_deflection, daf */
	vbl_push_units(L);
	lua_setfield(L, -2, "units");
	vbl_push_params(L, vbix_model_params(m));
	lua_setfield(L, -2, "model");
	vbl_push_modes(L, m);
	lua_setfield(L, -2, "modes");
	vbl_push_tmds(L, m);
	lua_setfield(L, -2, "tmd");
	vbl_push_schema(L, &vbix_schema_vehicle, &sum, 0);
	lua_setfield(L, -2, "vehicle");
	vbl_push_schema(L, &vbix_schema_road, &sum, 0);
	lua_setfield(L, -2, "road");
	vbl_set_cases(L, r);
	if (r->has_intact) {
		/* the paper's normalisation: over the intact beam's peaks without TMD */
		lua_createtable(L, 0, 2);
		push_normalised(L, &r->no_tmd.overall, &r->intact);
		lua_setfield(L, -2, "no_tmd");
		if (r->has_tmd) {
			push_normalised(L, &r->tmd.overall, &r->intact);
			lua_setfield(L, -2, "tmd");
		}
		lua_setfield(L, -2, "normalised");
	}
}

/* {system = ..., modes = {f_hz = "Hz", ...}, ...}: run --json's units;
 * a PEAKS field without a unit of its own gives "peaks" (see the peaks
 * schema). */
void vbl_push_units(lua_State *L)
{
	lua_createtable(L, 0, NSCHEMAS + 1);
	lua_pushliteral(L, "SI: m, s, kg, N, Pa, rad/s, Hz; control_pct in percent");
	lua_setfield(L, -2, "system");
	for (int k = 0; k < NSCHEMAS; k++) {
		const vbix_schema *s = all_schemas[k];
		lua_createtable(L, 0, s->nfields);
		for (int i = 0; i < s->nfields; i++) {
			const vbix_field *f = &s->fields[i];
			lua_pushstring(L, f->type == VBIX_FIELD_PEAKS && !f->unit ? "peaks"
					  : f->unit                               ? f->unit
										  : "");
			lua_setfield(L, -2, f->name);
		}
		lua_setfield(L, -2, s->name);
	}
}

/* vbix.schema() -> {modes = {record =, {name, unit, label, description, type}, ...}, ...} */
int vbl_schema(lua_State *L)
{
	static const char *const types[] = {"real", "integer", "boolean", "peaks", "per_tmd", "array", "text"};
	lua_createtable(L, 0, NSCHEMAS);
	for (int k = 0; k < NSCHEMAS; k++) {
		const vbix_schema *s = all_schemas[k];
		lua_createtable(L, s->nfields, 1);
		lua_pushstring(L, s->record);
		lua_setfield(L, -2, "record");
		for (int i = 0; i < s->nfields; i++) {
			const vbix_field *f = &s->fields[i];
			lua_createtable(L, 0, 5);
			lua_pushstring(L, f->name);
			lua_setfield(L, -2, "name");
			lua_pushstring(L, f->type == VBIX_FIELD_PEAKS && !f->unit ? "peaks"
					  : f->unit                               ? f->unit
										  : "");
			lua_setfield(L, -2, "unit");
			lua_pushstring(L, f->label);
			lua_setfield(L, -2, "label");
			lua_pushstring(L, f->description);
			lua_setfield(L, -2, "description");
			lua_pushstring(L, types[f->type]);
			lua_setfield(L, -2, "type");
			lua_rawseti(L, -2, i + 1);
		}
		lua_setfield(L, -2, s->name);
	}
	return 1;
}

/* Pushes a history as {n, columns, units, <name> = {...}}, keeping every
 * every-th row. */
void vbl_push_history(lua_State *L, const vbix_history *h, size_t every)
{
	size_t rows = every > 1 ? (h->nrows + every - 1) / every : h->nrows;
	lua_createtable(L, 0, h->ncols + 3);
	lua_pushinteger(L, (lua_Integer)rows);
	lua_setfield(L, -2, "n");
	lua_createtable(L, h->ncols, 0);
	for (int c = 0; c < h->ncols; c++) {
		lua_pushstring(L, h->names[c]);
		lua_rawseti(L, -2, c + 1);
	}
	lua_setfield(L, -2, "columns");
	lua_createtable(L, 0, h->ncols);
	for (int c = 0; c < h->ncols; c++) {
		lua_pushstring(L, h->units[c]);
		lua_setfield(L, -2, h->names[c]);
	}
	lua_setfield(L, -2, "units");
	for (int c = 0; c < h->ncols; c++) {
		lua_createtable(L, (int)rows, 0);
		lua_Integer k = 1;
		for (size_t r = 0; r < h->nrows; r += every ? every : 1) {
			lua_pushnumber(L, h->data[r * (size_t)h->ncols + (size_t)c]);
			lua_rawseti(L, -2, k++);
		}
		lua_setfield(L, -2, h->names[c]);
	}
}
