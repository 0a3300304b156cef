/* JSON, CSV and TSV writers. Numbers use '.' (the front-ends set
 * LC_NUMERIC to "C"); non-finite values become null. */
#include "report.h"

#include <math.h>
#include <string.h>

void report_number(FILE *f, double v)
{
	if (isfinite(v))
		fprintf(f, "%.10g", v);
	else
		fputs("null", f);
}

void report_numbers(FILE *f, const double *v, size_t n)
{
	fputc('[', f);
	for (size_t i = 0; i < n; i++) {
		fputs(i ? ", " : "", f);
		report_number(f, v[i]);
	}
	fputc(']', f);
}

void report_number_full(FILE *f, double v)
{
	if (isfinite(v))
		fprintf(f, "%.17g", v);
	else if (isnan(v))
		fputs(signbit(v) ? "\"-nan\"" : "null", f);
	else
		fputs(v > 0 ? "\"inf\"" : "\"-inf\"", f);
}

/* A number as people read it (%.10g) or, when full, as shard files keep it. */
static void number(FILE *f, double v, int full)
{
	if (full)
		report_number_full(f, v);
	else
		report_number(f, v);
}

static void json_string(FILE *f, const char *s)
{
	fputc('"', f);
	for (; *s; s++) {
		if (*s == '"' || *s == '\\')
			fprintf(f, "\\%c", *s);
		else if ((unsigned char)*s < 0x20)
			fprintf(f, "\\u%04x", *s);
		else
			fputc(*s, f);
	}
	fputc('"', f);
}

static void key_number(FILE *f, const char *key, double v, int comma, int full)
{
	fprintf(f, "%s\"%s\": ", comma ? ", " : "", key);
	number(f, v, full);
}

static void peaks_json(FILE *f, const vbix_peaks *p, int full)
{
	fputc('{', f);
	for (int i = 0; i < VBIX_NPEAK; i++)
		key_number(f, vbix_schema_peaks.fields[i].name, p->v[i], i, full);
	fputc('}', f);
}

void report_peaks_json(FILE *f, const vbix_peaks *p)
{
	peaks_json(f, p, 0);
}

/* The fields of schema s in record rec as JSON members, each preceded by
 * sep (the first by nothing); ntmd is the record's TMD count for PER_TMD
 * (ARRAY counts come from the record, vbix_field_count); full: numbers as
 * report_number_full. */
static void schema_members_as(FILE *f, const vbix_schema *s, const void *rec, int ntmd, const char *sep, int full)
{
	int first = 1;
	for (int i = 0; i < s->nfields; i++) {
		const vbix_field *fl = &s->fields[i];
		/* per-TMD and counted arrays: absent when empty */
		const int count = fl->type == VBIX_FIELD_PER_TMD ? ntmd : vbix_field_count(fl, rec);
		if ((fl->type == VBIX_FIELD_PER_TMD || fl->type == VBIX_FIELD_ARRAY) && count == 0)
			continue;
		fprintf(f, "%s\"%s\": ", first ? "" : sep, fl->name);
		first = 0;
		const double *a = vbix_field_array(fl, rec);
		switch (fl->type) {
		case VBIX_FIELD_INT:
			fprintf(f, "%d", (int)vbix_field_number(fl, rec));
			break;
		case VBIX_FIELD_BOOL:
			fputs(vbix_field_number(fl, rec) != 0 ? "true" : "false", f);
			break;
		case VBIX_FIELD_TEXT:
			json_string(f, vbix_field_text(fl, rec));
			break;
		case VBIX_FIELD_PEAKS:
			peaks_json(f, (const vbix_peaks *)(const void *)a, full);
			break;
		case VBIX_FIELD_PER_TMD:
		case VBIX_FIELD_ARRAY:
			fputc('[', f);
			for (int t = 0; t < count; t++) {
				if (t)
					fputs(", ", f);
				number(f, a[t], full);
			}
			fputc(']', f);
			break;
		default:
			number(f, vbix_field_number(fl, rec), full);
		}
	}
}

static void schema_members(FILE *f, const vbix_schema *s, const void *rec, int ntmd, const char *sep)
{
	schema_members_as(f, s, rec, ntmd, sep, 0);
}

/* {"name": "unit", ...} of a schema; PEAKS fields give each peak's unit. */
static void schema_units(FILE *f, const vbix_schema *s)
{
	fputc('{', f);
	for (int i = 0; i < s->nfields; i++) {
		const vbix_field *fl = &s->fields[i];
		fprintf(f, "%s", i ? ", " : "");
		json_string(f, fl->name);
		fputs(": ", f);
		if (fl->type == VBIX_FIELD_PEAKS && !fl->unit) {
			fputs("\"peaks\"", f);
			continue;
		}
		json_string(f, fl->unit ? fl->unit : "");
	}
	fputc('}', f);
}

static void units_object(FILE *f)
{
	static const vbix_schema *const all[] = {&vbix_schema_mode,  &vbix_schema_tmd,  &vbix_schema_vehicle,
						 &vbix_schema_run,   &vbix_schema_case, &vbix_schema_control,
						 &vbix_schema_peaks, &vbix_schema_road};
	fputs("{\"system\": \"SI: m, s, kg, N, Pa, rad/s, Hz; control_pct in percent\"", f);
	for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
		fputs(",\n   ", f);
		json_string(f, all[i]->name);
		fputs(": ", f);
		schema_units(f, all[i]);
	}
	fputc('}', f);
}

static void modes_array(FILE *f, const vbix_model *m)
{
	fputc('[', f);
	for (int j = 0; j < vbix_model_nmodes(m); j++) {
		fputs(j ? ",\n  {" : "\n  {", f);
		schema_members(f, &vbix_schema_mode, vbix_model_mode(m, j), 0, ", ");
		fputc('}', f);
	}
	fputs("]", f);
}

static void tmd_array(FILE *f, const vbix_model *m)
{
	fputc('[', f);
	for (int i = 0; i < vbix_model_ntmd(m); i++) {
		fputs(i ? ",\n  {" : "\n  {", f);
		schema_members(f, &vbix_schema_tmd, vbix_model_tmd(m, i), 0, ", ");
		fputc('}', f);
	}
	fputs("]", f);
}

int report_modes_json(FILE *f, const vbix_model *m)
{
	fputs("{\"modes\": ", f);
	modes_array(f, m);
	fputs("}\n", f);
	return ferror(f) ? -1 : 0;
}

int report_tmd_json(FILE *f, const vbix_model *m)
{
	fputs("{\"tmd\": ", f);
	tmd_array(f, m);
	fputs("}\n", f);
	return ferror(f) ? -1 : 0;
}

/* Every parameter of p, a member per line, or with full on one line at
 * full precision. */
static void model_object_as(FILE *f, const vbix_params *p, int full)
{
	size_t n;
	const vbix_param_info *reg = vbix_registry(&n);
	fputc('{', f);
	for (size_t i = 0; i < n; i++) {
		char buf[VBIX_PARAM_STRING_MAX];
		double v;
		vbix_param_format(p, reg[i].key, buf, sizeof buf);
		vbix_param_get(p, reg[i].key, &v, NULL);
		fprintf(f, "%s", full ? (i ? ", " : "") : i ? ",\n  " : "\n  ");
		json_string(f, reg[i].key);
		fputs(": ", f);
		int is_text = reg[i].type == VBIX_PT_ENUM || reg[i].type == VBIX_PT_STRING ||
			      (reg[i].type == VBIX_PT_ENUM_OR_REAL && p->tmd_damping != VBIX_TMDDAMP_VALUE);
		if (reg[i].type == VBIX_PT_BOOL)
			fputs(v != 0 ? "true" : "false", f);
		else if (is_text)
			json_string(f, buf);
		else
			number(f, v, full);
	}
	fputc('}', f);
}

static void model_object(FILE *f, const vbix_params *p)
{
	model_object_as(f, p, 0);
}

void report_params_full(FILE *f, const vbix_params *p)
{
	model_object_as(f, p, 1);
}

static void case_object(FILE *f, const vbix_case_result *c, int full)
{
	fputc('{', f);
	schema_members_as(f, &vbix_schema_case, c, c->ntmd, full ? ", " : ",\n    ", full);
	fputc('}', f);
}

/* The cases of r and its control %; with full on one line at full precision. */
static void cases_and_control_as(FILE *f, const vbix_run_result *r, int full)
{
	fputs("{\"no_tmd\": ", f);
	case_object(f, &r->no_tmd, full);
	if (r->has_tmd) {
		fputs(full ? ", \"tmd\": " : ",\n   \"tmd\": ", f);
		case_object(f, &r->tmd, full);
	}
	fputs(full ? "}, \"control_pct\": " : "},\n \"control_pct\": ", f);
	if (r->has_tmd) {
		fputc('{', f);
		schema_members_as(f, &vbix_schema_control, r, 0, full ? ", " : ",\n    ", full);
		fputc('}', f);
	} else {
		fputs("null", f);
	}
}

static void cases_and_control(FILE *f, const vbix_run_result *r)
{
	cases_and_control_as(f, r, 0);
}

void report_cases_full(FILE *f, const vbix_run_result *r)
{
	cases_and_control_as(f, r, 1);
}

static void normalised(FILE *f, const vbix_peaks *p, const vbix_peaks *ref)
{
	vbix_peaks n;
	for (int i = 0; i < VBIX_NPEAK; i++)
		n.v[i] = ref->v[i] > 0 ? p->v[i] / ref->v[i] : 0.0;
	report_peaks_json(f, &n);
}

int report_run_json(FILE *f, const vbix_model *m, const vbix_run_result *r)
{
	vbix_summary sum;
	vbix_summarise(m, r, &sum);
	fputs("{\"units\": ", f);
	units_object(f);
	fputs(",\n \"model\": ", f);
	model_object(f, vbix_model_params(m));
	fputs(",\n \"modes\": ", f);
	modes_array(f, m);
	fputs(",\n \"tmd\": ", f);
	tmd_array(f, m);
	fputs(",\n \"vehicle\": {", f);
	schema_members(f, &vbix_schema_vehicle, &sum, 0, ", ");
	fputs("},\n ", f);
	schema_members(f, &vbix_schema_run, &sum, 0, ",\n ");
	fputs(",\n \"road\": {", f);
	schema_members(f, &vbix_schema_road, &sum, 0, ", ");
	fputs("},\n \"cases\": ", f);
	cases_and_control(f, r);
	if (r->has_intact) {
		/* peaks over those of the intact beam without TMD */
		fputs(",\n \"normalised\": {\"no_tmd\": ", f);
		normalised(f, &r->no_tmd.overall, &r->intact);
		if (r->has_tmd) {
			fputs(", \"tmd\": ", f);
			normalised(f, &r->tmd.overall, &r->intact);
		}
		fputc('}', f);
	}
	fputs("}\n", f);
	return ferror(f) ? -1 : 0;
}

static void history_header(FILE *f, const vbix_history *h, const char *suffix, char sep, int first)
{
	for (int c = 0; c < h->ncols; c++) {
		if (!first || c)
			fputc(sep, f);
		fprintf(f, "%s%s (%s)", h->names[c], suffix, h->units[c]);
	}
}

int report_history(FILE *f, const vbix_history *no_tmd, const vbix_history *tmd, char sep)
{
	history_header(f, no_tmd, "", sep, 1);
	/* the TMD case shares t, x_v and v_v */
	if (tmd)
		for (int c = 3; c < tmd->ncols; c++)
			fprintf(f, "%c%s_tmd (%s)", sep, tmd->names[c], tmd->units[c]);
	fputc('\n', f);
	for (size_t r = 0; r < no_tmd->nrows && !ferror(f); r++) {
		const double *row = no_tmd->data + r * no_tmd->ncols;
		for (int c = 0; c < no_tmd->ncols; c++) {
			if (c)
				fputc(sep, f);
			fprintf(f, "%.9g", row[c]);
		}
		if (tmd && r < tmd->nrows) {
			const double *tr = tmd->data + r * tmd->ncols;
			for (int c = 3; c < tmd->ncols; c++)
				fprintf(f, "%c%.9g", sep, tr[c]);
		}
		fputc('\n', f);
	}
	return ferror(f) ? -1 : 0;
}

int report_envelope_csv(FILE *f, const vbix_envelope *no_tmd, const vbix_envelope *tmd)
{
	static const char *const cols[] = {"M_max (N m)", "M_min (N m)", "V_max (N)", "V_min (N)"};
	fputs("x (m)", f);
	for (int g = 0; g < (tmd ? 2 : 1); g++)
		for (int c = 0; c < 4; c++) {
			const char *name = cols[c], *unit = strchr(name, ' ');
			fprintf(f, ",%.*s%s%s", (int)(unit - name), name, g ? "_tmd" : "", unit);
		}
	fputc('\n', f);
	for (int i = 0; i < no_tmd->n && !ferror(f); i++) {
		fprintf(f, "%.10g", no_tmd->x[i]);
		const vbix_envelope *e[2] = {no_tmd, tmd};
		for (int g = 0; g < (tmd ? 2 : 1); g++)
			fprintf(f, ",%.10g,%.10g,%.10g,%.10g", e[g]->m_max[i], e[g]->m_min[i], e[g]->v_max[i],
				e[g]->v_min[i]);
		fputc('\n', f);
	}
	return ferror(f) ? -1 : 0;
}

static void axis_value(FILE *f, const vbix_sweep_axis *a, double v)
{
	const vbix_param_info *e = vbix_param_find(a->key);
	if (e && e->type == VBIX_PT_ENUM && v >= 0 && e->choices[(int)v])
		json_string(f, e->choices[(int)v]);
	else
		report_number(f, v);
}

int report_sweep_json(FILE *f, const vbix_params *base, const vbix_sweep_axis *axes, int naxes,
		      const vbix_sweep_row *rows, size_t nrows)
{
	fputs("{\"base\": ", f);
	model_object(f, base);
	fputs(",\n \"axes\": [", f);
	for (int a = 0; a < naxes; a++) {
		const vbix_param_info *e = vbix_param_find(axes[a].key);
		fprintf(f, "%s{\"key\": ", a ? ", " : "");
		json_string(f, axes[a].key);
		fputs(", \"unit\": ", f);
		json_string(f, e ? e->unit : "");
		fprintf(f, ", \"n\": %d}", axes[a].n);
	}
	fputs("],\n \"rows\": [", f);
	for (size_t r = 0; r < nrows; r++) {
		const vbix_sweep_row *row = &rows[r];
		fputs(r ? ",\n {" : "\n {", f);
		for (int a = 0; a < naxes; a++) {
			json_string(f, axes[a].key);
			fputs(": ", f);
			axis_value(f, &axes[a], row->values[a]);
			fputs(", ", f);
		}
		if (row->status) {
			fputs("\"error\": ", f);
			json_string(f, row->msg);
			fputc('}', f);
			continue;
		}
		fputs("\"cases\": ", f);
		cases_and_control(f, &row->result);
		fputc('}', f);
	}
	fputs("]}\n", f);
	return ferror(f) ? -1 : 0;
}

int report_sweep_csv(FILE *f, const vbix_sweep_axis *axes, int naxes, const vbix_sweep_row *rows, size_t nrows)
{
	for (int a = 0; a < naxes; a++) {
		const vbix_param_info *e = vbix_param_find(axes[a].key);
		fprintf(f, "%s%s (%s)", a ? "," : "", axes[a].key, e && e->unit[0] ? e->unit : "-");
	}
	static const char *const groups[] = {"no_tmd", "tmd"};
	for (int g = 0; g < 2; g++)
		for (int i = 0; i < VBIX_NPEAK; i++)
			fprintf(f, ",%s_%s (%s)", groups[g], vbix_schema_peaks.fields[i].name,
				vbix_schema_peaks.fields[i].unit);
	for (int i = 0; i < VBIX_NPEAK; i++)
		fprintf(f, ",control_%s (%s)", vbix_schema_peaks.fields[i].name,
			vbix_schema_control.fields[0].unit);
	fputs(",error\n", f);
	for (size_t r = 0; r < nrows && !ferror(f); r++) {
		const vbix_sweep_row *row = &rows[r];
		for (int a = 0; a < naxes; a++)
			fprintf(f, a ? ",%.10g" : "%.10g", row->values[a]);
		const vbix_peaks *cols[3] = {&row->result.no_tmd.overall, &row->result.tmd.overall,
					     &row->result.control_overall};
		for (int g = 0; g < 3; g++)
			for (int i = 0; i < VBIX_NPEAK; i++) {
				if (row->status || (g > 0 && !row->result.has_tmd))
					fputc(',', f);
				else
					fprintf(f, ",%.10g", cols[g]->v[i]);
			}
		fprintf(f, ",%s\n", row->status ? row->msg : "");
	}
	return ferror(f) ? -1 : 0;
}

void report_schema_object(FILE *f, const vbix_schema *s, const void *rec)
{
	fputc('{', f);
	schema_members(f, s, rec, 0, ", ");
	fputc('}', f);
}

void report_string(FILE *f, const char *s)
{
	json_string(f, s);
}

void report_axis_value(FILE *f, const vbix_sweep_axis *a, double v)
{
	axis_value(f, a, v);
}
