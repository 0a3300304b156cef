/* JSON and CSV of a robust TMD design, from its schemas (vbix.h). */
#include "report_design.h"

#include <string.h>

#include "report.h"

/* The unit of field fl: the response's where the schema leaves it NULL. */
static const char *field_unit(const vbix_field *fl, const vbix_design_opts *o)
{
	return fl->unit ? fl->unit : vbix_peak_units[o->response];
}

static void units_json(FILE *f, const vbix_schema *s, const vbix_design_opts *o)
{
	fputc('{', f);
	for (int i = 0; i < s->nfields; i++) {
		fputs(i ? ", " : "", f);
		report_string(f, s->fields[i].name);
		fputs(": ", f);
		const char *u = field_unit(&s->fields[i], o);
		/* the control objective is a ratio */
		report_string(f, !s->fields[i].unit && o->objective == VBIX_OBJECTIVE_CONTROL &&
						 !strcmp(s->fields[i].name, "objective")
					 ? ""
					 : u);
	}
	fputc('}', f);
}

static void axis_json(FILE *f, const char *name, const vbix_design_axis *a, int comma)
{
	fprintf(f, "%s\"%s\": {\"lo\": ", comma ? ", " : "", name);
	report_number(f, a->lo);
	fputs(", \"hi\": ", f);
	report_number(f, a->hi);
	fprintf(f, ", \"n\": %d}", a->n);
}

int report_design_json(FILE *f, const vbix_params *base, const vbix_design_opts *o, const vbix_design_result *r)
{
	fputs("{\"units\": {\"design\": ", f);
	units_json(f, &vbix_schema_design_point, o);
	fputs(", \"depths\": ", f);
	units_json(f, &vbix_schema_design_row, o);
	fputs(", \"speeds\": \"m/s\"},\n \"response\": ", f);
	report_string(f, vbix_peak_names[o->response]);
	fputs(", \"unit\": ", f);
	report_string(f, vbix_peak_units[o->response]);
	fputs(", \"phase\": ", f);
	report_string(f, vbix_phase_names[o->phase]);
	fputs(", \"objective\": ", f);
	report_string(f, vbix_objective_names[o->objective]);
	fputs(",\n \"scenarios\": {\"delta_max\": ", f);
	report_number(f, o->delta_max);
	fprintf(f, ", \"depths\": %d, \"speeds\": ", o->ndepth);
	if (o->nspeed)
		report_numbers(f, o->speed, (size_t)o->nspeed);
	else
		report_numbers(f, &base->v0, 1);
	fprintf(f, ", \"seeds\": %d, \"first_seed\": %d},\n \"grid\": {", o->nseed > 1 ? o->nseed : 1,
		base->road_seed);
	axis_json(f, "nu", &o->nu, 0);
	axis_json(f, "zeta", &o->zeta, 1);
	if (r->searched_beta)
		axis_json(f, "beta", &o->beta, 1);
	fputs(", \"tol\": ", f);
	const double tol[3] = {o->tol_nu, o->tol_zeta, o->tol_beta};
	report_numbers(f, tol, r->searched_beta ? 3 : 2);
	fprintf(f, ", \"max_iter\": %d},\n", o->max_iter);
	static const char *const names[3] = {"nominal", "grid_best", "robust"};
	const vbix_design_point *pts[3] = {&r->nominal, &r->grid_best, &r->robust};
	for (int i = 0; i < 3; i++) {
		fprintf(f, " \"%s\": ", names[i]);
		report_schema_object(f, &vbix_schema_design_point, pts[i]);
		fputs(",\n", f);
	}
	fputs(" \"depths\": [", f);
	for (int i = 0; i < r->ndepth; i++) {
		fputs(i ? ",\n  " : "\n  ", f);
		report_schema_object(f, &vbix_schema_design_row, &r->depth[i]);
	}
	fprintf(f, "],\n \"designs\": %d, \"iterations\": %d, \"runs\": %ld,\n \"base\": ", r->designs,
		r->iterations, r->runs);
	report_params_full(f, base);
	fputs("}\n", f);
	return ferror(f) ? -1 : 0;
}

int report_design_csv(FILE *f, const vbix_design_opts *o, const vbix_design_result *r)
{
	const vbix_schema *s = &vbix_schema_design_row;
	for (int i = 0; i < s->nfields; i++) {
		const char *u = field_unit(&s->fields[i], o);
		fprintf(f, "%s%s (%s)", i ? "," : "", s->fields[i].name, u[0] ? u : "-");
	}
	fputc('\n', f);
	for (int k = 0; k < r->ndepth && !ferror(f); k++) {
		for (int i = 0; i < s->nfields; i++)
			fprintf(f, i ? ",%.10g" : "%.10g", vbix_field_number(&s->fields[i], &r->depth[k]));
		fputc('\n', f);
	}
	return ferror(f) ? -1 : 0;
}
