/* Sweep shard files (sweep_jsonl.h). Reading is strict: every line must
 * write back to exactly itself, so whatever a merge writes is what the
 * shard's sweep computed, and a file edited or damaged by hand is refused
 * with its name and line instead of being merged as garbage. */
#define _GNU_SOURCE /* open_memstream, getline */
#include "sweep_jsonl.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "json.h"
#include "report.h"

unsigned long long sweep_jsonl_fnv1a64(const void *data, size_t n)
{
	const unsigned char *p = data;
	unsigned long long h = 0xcbf29ce484222325ULL;
	for (size_t i = 0; i < n; i++) {
		h ^= p[i];
		h *= 0x100000001b3ULL;
	}
	return h;
}

/* Value v of axis a at full precision: the choice name for an enum. */
static void axis_value_full(FILE *f, const vbix_sweep_axis *a, double v)
{
	const vbix_param_info *e = vbix_param_find(a->key);
	if (e && e->type == VBIX_PT_ENUM && v >= 0 && v == floor(v) && e->choices[(int)v])
		report_string(f, e->choices[(int)v]);
	else
		report_number_full(f, v);
}

/* A text written by fn(f, ctx) into memory (malloc'd, NUL-terminated), or
 * NULL when out of memory; *len its length. */
static char *render(void (*fn)(FILE *, const void *), const void *ctx, size_t *len)
{
	char *buf = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&buf, &n);
	if (!f)
		return NULL;
	fn(f, ctx);
	int bad = ferror(f);
	if (fclose(f) != 0 || bad) {
		free(buf);
		return NULL;
	}
	if (len)
		*len = n;
	return buf;
}

static void definition_to(FILE *f, const void *ctx)
{
	const sweep_jsonl_spec *s = ctx;
	fputs("{\"vbix\": ", f);
	report_string(f, VBIX_VERSION);
	fputs(", \"base\": ", f);
	report_params_full(f, &s->base);
	fputs(", \"axes\": [", f);
	for (int a = 0; a < s->naxes; a++) {
		fputs(a ? ", {\"key\": " : "{\"key\": ", f);
		report_string(f, s->axes[a].key);
		fputs(", \"values\": [", f);
		for (int i = 0; i < s->axes[a].n; i++) {
			if (i)
				fputs(", ", f);
			axis_value_full(f, &s->axes[a], s->axes[a].values[i]);
		}
		fputs("]}", f);
	}
	fputc(']', f);
	if (s->road_file_state > 0)
		fprintf(f, ", \"road_file\": {\"bytes\": %lld, \"fnv1a64\": \"%s\"}", s->road_file_bytes,
			s->road_file_fnv);
	else if (s->road_file_state < 0)
		fputs(", \"road_file\": null", f);
	fputc('}', f);
}

/* Sets s->definition and s->hash from the rest of s. */
static int seal(sweep_jsonl_spec *s, vbix_error *err)
{
	size_t len;
	free(s->definition);
	s->definition = render(definition_to, s, &len);
	if (!s->definition)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	snprintf(s->hash, sizeof s->hash, "%016llx", sweep_jsonl_fnv1a64(s->definition, len));
	return VBIX_OK;
}

/* Hashes the file road.file names, as the runs will read it. */
static void hash_road_file(sweep_jsonl_spec *s)
{
	FILE *f = fopen(s->base.road_file, "rb");
	s->road_file_state = -1;
	if (!f)
		return;
	unsigned long long h = 0xcbf29ce484222325ULL;
	long long bytes = 0;
	int c;
	while ((c = getc(f)) != EOF) {
		h ^= (unsigned char)c;
		h *= 0x100000001b3ULL;
		bytes++;
	}
	if (!ferror(f)) {
		s->road_file_state = 1;
		s->road_file_bytes = bytes;
		snprintf(s->road_file_fnv, sizeof s->road_file_fnv, "%016llx", h);
	}
	fclose(f);
}

static int copy_axes(sweep_jsonl_spec *s, const vbix_sweep_axis *axes, int naxes, vbix_error *err)
{
	for (int a = 0; a < naxes; a++) {
		s->axes[a] = axes[a];
		s->axes[a].values = malloc(sizeof(double) * (size_t)(axes[a].n > 0 ? axes[a].n : 1));
		if (!s->axes[a].values)
			return vbix_fail(err, VBIX_ENOMEM, "out of memory");
		s->naxes = a + 1;
		memcpy(s->axes[a].values, axes[a].values, sizeof(double) * (size_t)axes[a].n);
	}
	return VBIX_OK;
}

int sweep_jsonl_spec_make(sweep_jsonl_spec *s, const vbix_params *base, const vbix_sweep_axis *axes, int naxes,
			  size_t k, size_t n, vbix_error *err)
{
	memset(s, 0, sizeof *s);
	int rc = vbix_sweep_size(axes, naxes, &s->rows, err);
	if (!rc && (n < 1 || k >= n))
		rc = vbix_fail(err, VBIX_EINPUT, "shard %zu/%zu: K must be below N", k, n);
	if (!rc)
		rc = copy_axes(s, axes, naxes, err);
	if (rc)
		return rc;
	s->base = *base;
	s->shard_k = k;
	s->shard_n = n;
	if (base->road_file[0])
		hash_road_file(s);
	return seal(s, err);
}

void sweep_jsonl_spec_free(sweep_jsonl_spec *s)
{
	for (int a = 0; a < s->naxes; a++)
		vbix_sweep_axis_free(&s->axes[a]);
	s->naxes = 0;
	free(s->definition);
	s->definition = NULL;
}

static void header_to(FILE *f, const void *ctx)
{
	const sweep_jsonl_spec *s = ctx;
	fprintf(f,
		"{\"format\": \"%s\", \"spec\": \"%s\", \"rows\": %zu, \"shard\": [%zu, %zu], \"definition\": %s}",
		SWEEP_JSONL_FORMAT, s->hash, s->rows, s->shard_k, s->shard_n, s->definition);
}

int sweep_jsonl_write_header(FILE *f, const sweep_jsonl_spec *s)
{
	header_to(f, s);
	fputc('\n', f);
	return ferror(f) ? -1 : 0;
}

typedef struct {
	const sweep_jsonl_spec *s;
	const vbix_sweep_row *row;
} row_ctx;

static void row_to(FILE *f, const void *ctx)
{
	const row_ctx *c = ctx;
	const sweep_jsonl_spec *s = c->s;
	const vbix_sweep_row *row = c->row;
	fprintf(f, "{\"index\": %zu, \"spec\": \"%s\"", row->index, s->hash);
	for (int a = 0; a < s->naxes; a++) {
		fputs(", ", f);
		report_string(f, s->axes[a].key);
		fputs(": ", f);
		axis_value_full(f, &s->axes[a], row->values[a]);
	}
	if (row->status) {
		fprintf(f, ", \"status\": %d, \"error\": ", (int)row->status);
		report_string(f, row->msg);
	} else {
		fputs(", \"cases\": ", f);
		report_cases_full(f, &row->result);
	}
	fputc('}', f);
}

int sweep_jsonl_write_row(FILE *f, const sweep_jsonl_spec *s, const vbix_sweep_row *row)
{
	row_ctx c = {s, row};
	row_to(f, &c);
	fputc('\n', f);
	return ferror(f) ? -1 : 0;
}

/* ---- reading ---- */

/* A REAL as report_number_full writes it. */
static int get_real(const json_value *v, double *out)
{
	if (v && v->type == JSON_NUMBER)
		*out = v->number;
	else if (v && v->type == JSON_NULL)
		*out = NAN;
	else if (v && v->type == JSON_STRING && !strcmp(v->string, "-nan"))
		*out = copysign(NAN, -1.0);
	else if (v && v->type == JSON_STRING && !strcmp(v->string, "inf"))
		*out = INFINITY;
	else if (v && v->type == JSON_STRING && !strcmp(v->string, "-inf"))
		*out = -INFINITY;
	else
		return -1;
	return 0;
}

static int get_int(const json_value *v, long long lo, long long hi, long long *out)
{
	if (!v || v->type != JSON_NUMBER || v->number != floor(v->number) || v->number < (double)lo ||
	    v->number > (double)hi)
		return -1;
	*out = (long long)v->number;
	return 0;
}

/* Room for the doubles of ARRAY field fl in its record: up to the next
 * field or count of the schema (or the record's end). Only bounds the
 * writes; the read-back check refuses any count the writer would not give. */
static size_t array_room(const vbix_schema *s, const vbix_field *fl, size_t recsize)
{
	size_t end = recsize;
	for (int i = 0; i < s->nfields; i++) {
		const vbix_field *o = &s->fields[i];
		if (o->offset > fl->offset && o->offset < end)
			end = o->offset;
		if (o->type == VBIX_FIELD_ARRAY && o->count_offset > fl->offset && o->count_offset < end)
			end = o->count_offset;
	}
	return (end - fl->offset) / sizeof(double);
}

/* The fields of schema s from object obj into rec (recsize bytes); *ntmd
 * gets the length of a PER_TMD field. On failure *bad names the field. */
static int decode_fields(const json_value *obj, const vbix_schema *s, void *rec, size_t recsize, int *ntmd,
			 const char **bad)
{
	if (!obj || obj->type != JSON_OBJECT) {
		*bad = s->name;
		return -1;
	}
	for (int i = 0; i < s->nfields; i++) {
		const vbix_field *fl = &s->fields[i];
		const json_value *v = json_get(obj, fl->name);
		char *p = (char *)rec + fl->offset;
		double d;
		long long k;
		int iv, ok = 1;
		*bad = fl->name;
		switch (fl->type) {
		case VBIX_FIELD_REAL:
			ok = !get_real(v, &d);
			if (ok)
				memcpy(p, &d, sizeof d);
			break;
		case VBIX_FIELD_INT:
			ok = !get_int(v, INT_MIN, INT_MAX, &k);
			iv = (int)k;
			if (ok)
				memcpy(p, &iv, sizeof iv);
			break;
		case VBIX_FIELD_BOOL:
			ok = v && (v->type == JSON_TRUE || v->type == JSON_FALSE);
			iv = ok && v->type == JSON_TRUE;
			if (ok)
				memcpy(p, &iv, sizeof iv);
			break;
		case VBIX_FIELD_PEAKS:
			if (decode_fields(v, &vbix_schema_peaks, p, sizeof(vbix_peaks), NULL, bad))
				return -1;
			break;
		case VBIX_FIELD_PER_TMD:
		case VBIX_FIELD_ARRAY: {
			size_t room = fl->type == VBIX_FIELD_PER_TMD ? VBIX_MAX_TMDS : array_room(s, fl, recsize);
			size_t n = v ? v->n : 0;
			ok = (!v || (v->type == JSON_ARRAY && n >= 1 && n <= room)) &&
			     (fl->type == VBIX_FIELD_ARRAY || ntmd);
			for (size_t t = 0; ok && t < n; t++)
				if ((ok = !get_real(&v->items[t], &d)))
					memcpy(p + t * sizeof d, &d, sizeof d);
			iv = (int)n;
			if (ok && fl->type == VBIX_FIELD_PER_TMD)
				*ntmd = iv;
			else if (ok)
				memcpy((char *)rec + fl->count_offset, &iv, sizeof iv);
			break;
		}
		default: /* no TEXT in the row schemas */
			ok = 0;
		}
		if (!ok)
			return -1;
	}
	return 0;
}

/* Every parameter from the "base" object into *p. */
static int decode_params(const json_value *obj, vbix_params *p, const char **bad, vbix_error *err)
{
	size_t n;
	const vbix_param_info *reg = vbix_registry(&n);
	vbix_params_default(p);
	*bad = "base";
	if (!obj || obj->type != JSON_OBJECT)
		return -1;
	for (size_t i = 0; i < n; i++) {
		const json_value *v = json_get(obj, reg[i].key);
		double d;
		int rc;
		*bad = reg[i].key;
		if (!v)
			return -1;
		if (v->type == JSON_TRUE || v->type == JSON_FALSE)
			rc = reg[i].type == VBIX_PT_BOOL
				     ? vbix_param_set_number(p, reg[i].key, v->type == JSON_TRUE, err)
				     : -1;
		else if (v->type == JSON_STRING && reg[i].type != VBIX_PT_REAL && reg[i].type != VBIX_PT_INT)
			rc = vbix_param_set(p, reg[i].key, v->string, err);
		else
			rc = get_real(v, &d) ? -1 : vbix_param_set_number(p, reg[i].key, d, err);
		if (rc)
			return -1;
	}
	return 0;
}

/* The axes from the definition's "axes" array. */
static int decode_axes(const json_value *arr, sweep_jsonl_spec *s, const char **bad)
{
	*bad = "axes";
	if (!arr || arr->type != JSON_ARRAY || arr->n < 1 || arr->n > VBIX_SWEEP_MAX_AXES)
		return -1;
	for (size_t a = 0; a < arr->n; a++) {
		const json_value *key = json_get(&arr->items[a], "key"), *vals = json_get(&arr->items[a], "values");
		if (!key || key->type != JSON_STRING || strlen(key->string) >= sizeof s->axes[a].key || !vals ||
		    vals->type != JSON_ARRAY || vals->n < 1 || vals->n > VBIX_SWEEP_MAX_ROWS)
			return -1;
		const vbix_param_info *e = vbix_param_find(key->string);
		*bad = key->string;
		if (!e)
			return -1;
		vbix_sweep_axis *ax = &s->axes[a];
		snprintf(ax->key, sizeof ax->key, "%s", key->string);
		ax->values = malloc(sizeof(double) * vals->n);
		if (!ax->values)
			return -1;
		s->naxes = (int)a + 1;
		for (size_t i = 0; i < vals->n; i++) {
			const json_value *v = &vals->items[i];
			if (v->type == JSON_STRING && e->type == VBIX_PT_ENUM) {
				int c = 0;
				while (e->choices[c] && strcmp(e->choices[c], v->string))
					c++;
				if (!e->choices[c])
					return -1;
				ax->values[ax->n++] = c;
			} else if (!get_real(v, &ax->values[ax->n])) {
				ax->n++;
			} else {
				return -1;
			}
		}
	}
	return 0;
}

/* Fails with "NAME:LINE: what". */
static int line_fail(vbix_error *err, const char *name, long line, const char *what, const char *detail)
{
	return vbix_fail(err, VBIX_EINPUT, "%s:%ld: %s%s%s", name, line, what, detail ? ": " : "",
			 detail ? detail : "");
}

/* Whether fn(ctx) writes exactly text[0..len). */
static int writes_back(void (*fn)(FILE *, const void *), const void *ctx, const char *text, size_t len)
{
	size_t n;
	char *again = render(fn, ctx, &n);
	int same = again && n == len && !memcmp(again, text, len);
	free(again);
	return same;
}

static int read_header(const char *line, size_t len, const char *name, sweep_jsonl_spec *s, vbix_error *err)
{
	char why[160];
	json_value *h;
	if (json_parse(line, len, &h, why, sizeof why))
		return line_fail(err, name, 1, "not a vbix sweep shard (its first line is not JSON)", why);
	const json_value *fmt = json_get(h, "format"), *def = json_get(h, "definition");
	const json_value *ver = json_get(def, "vbix"), *hash = json_get(h, "spec"), *shard = json_get(h, "shard");
	const json_value *road = json_get(def, "road_file");
	const char *bad = NULL;
	long long k = -1, n = -1, bytes = -1;
	int rc = VBIX_OK;
	vbix_error perr;
	if (!fmt || fmt->type != JSON_STRING || strcmp(fmt->string, SWEEP_JSONL_FORMAT))
		rc = line_fail(err, name, 1, "not a vbix sweep shard (no \"format\": \"" SWEEP_JSONL_FORMAT "\")",
			       NULL);
	else if (!ver || ver->type != JSON_STRING)
		rc = line_fail(err, name, 1, "the header has no \"definition\" with the vbix version", NULL);
	else if (strcmp(ver->string, VBIX_VERSION))
		rc = vbix_fail(err, VBIX_EINPUT,
			       "%s: written by vbix %.40s, this is vbix %s: results and output may differ; merge "
			       "and resume with the vbix that ran the sweep",
			       name, ver->string, VBIX_VERSION);
	else if (decode_params(json_get(def, "base"), &s->base, &bad, &perr) ||
		 decode_axes(json_get(def, "axes"), s, &bad))
		rc = line_fail(err, name, 1, "a bad value in the sweep definition", bad);
	else if (vbix_sweep_size(s->axes, s->naxes, &s->rows, &perr))
		rc = line_fail(err, name, 1, "a bad sweep definition", perr.msg);
	else if (!shard || shard->type != JSON_ARRAY || shard->n != 2 ||
		 get_int(&shard->items[0], 0, VBIX_SWEEP_MAX_ROWS, &k) ||
		 get_int(&shard->items[1], 1, VBIX_SWEEP_MAX_ROWS, &n) || k >= n)
		rc = line_fail(err, name, 1, "a bad \"shard\": expected [K, N] with 0 <= K < N", NULL);
	if (!rc) {
		s->shard_k = (size_t)k;
		s->shard_n = (size_t)n;
		if (road && road->type == JSON_OBJECT &&
		    !get_int(json_get(road, "bytes"), 0, LLONG_MAX / 2, &bytes) && json_get(road, "fnv1a64") &&
		    json_get(road, "fnv1a64")->type == JSON_STRING &&
		    strlen(json_get(road, "fnv1a64")->string) == 16) {
			s->road_file_state = 1;
			s->road_file_bytes = bytes;
			snprintf(s->road_file_fnv, sizeof s->road_file_fnv, "%s",
				 json_get(road, "fnv1a64")->string);
		} else if (road && road->type == JSON_NULL) {
			s->road_file_state = -1;
		} else if (road) {
			rc = line_fail(err, name, 1, "a bad value in the sweep definition", "road_file");
		}
		if (!rc && (s->road_file_state != 0) != (s->base.road_file[0] != '\0'))
			rc = line_fail(err, name, 1, "a bad value in the sweep definition", "road_file");
	}
	if (!rc)
		rc = seal(s, err);
	if (!rc && (!hash || hash->type != JSON_STRING || strcmp(hash->string, s->hash))) {
		char d[120];
		snprintf(d, sizeof d, "\"spec\": %.20s, the definition hashes to %s",
			 hash && hash->type == JSON_STRING ? hash->string : "missing", s->hash);
		rc = line_fail(err, name, 1, "the header's hash does not match its definition (edited?)", d);
	}
	if (!rc && !writes_back(header_to, s, line, len))
		rc = line_fail(err, name, 1, "the header does not read back as vbix writes it (edited?)", NULL);
	json_free(h);
	return rc;
}

static int read_row(const char *line, size_t len, const char *name, long lineno, const sweep_jsonl_spec *s,
		    vbix_sweep_row *row, vbix_error *err)
{
	char why[160], d[200];
	json_value *j;
	if (json_parse(line, len, &j, why, sizeof why))
		return line_fail(err, name, lineno, "not a JSON row", why);
	const json_value *spec = json_get(j, "spec"), *cases = json_get(j, "cases"), *msg = json_get(j, "error");
	long long index = 0, status = 0;
	const char *bad = NULL;
	int rc = VBIX_OK;
	memset(row, 0, sizeof *row);
	if (get_int(json_get(j, "index"), 0, (long long)s->rows - 1, &index)) {
		snprintf(d, sizeof d, "expected 0 to %zu", s->rows - 1);
		rc = line_fail(err, name, lineno, "a bad \"index\"", d);
	} else if ((size_t)index % s->shard_n != s->shard_k) {
		snprintf(d, sizeof d, "grid index %lld is not in shard %zu/%zu (whose rows are I %% %zu = %zu)",
			 index, s->shard_k, s->shard_n, s->shard_n, s->shard_k);
		rc = line_fail(err, name, lineno, "a row of another shard", d);
	} else if (!spec || spec->type != JSON_STRING || strcmp(spec->string, s->hash)) {
		snprintf(d, sizeof d, "\"spec\": %.20s, the header's %s",
			 spec && spec->type == JSON_STRING ? spec->string : "missing", s->hash);
		rc = line_fail(err, name, lineno, "a row of another sweep", d);
	}
	if (!rc) {
		row->index = (size_t)index;
		vbix_sweep_row_values(s->axes, s->naxes, row->index, row->values);
		if (msg) {
			if (msg->type != JSON_STRING || strlen(msg->string) >= sizeof row->msg ||
			    get_int(json_get(j, "status"), VBIX_EINPUT, VBIX_ECANCEL, &status))
				rc = line_fail(err, name, lineno, "a bad failed row", "\"status\" or \"error\"");
			else {
				row->status = (vbix_status)status;
				snprintf(row->msg, sizeof row->msg, "%s", msg->string);
			}
		} else {
			vbix_run_result *r = &row->result;
			const json_value *tmd = json_get(cases, "tmd"), *ctl = json_get(j, "control_pct");
			r->has_tmd = tmd != NULL;
			int bad_result = decode_fields(json_get(cases, "no_tmd"), &vbix_schema_case, &r->no_tmd,
						       sizeof r->no_tmd, &r->no_tmd.ntmd, &bad) ||
					 (tmd && decode_fields(tmd, &vbix_schema_case, &r->tmd, sizeof r->tmd,
							       &r->tmd.ntmd, &bad));
			if (!bad_result && tmd)
				bad_result = decode_fields(ctl, &vbix_schema_control, r, sizeof *r, NULL, &bad);
			else if (!bad_result && (!ctl || ctl->type != JSON_NULL)) {
				bad_result = 1;
				bad = "control_pct";
			}
			if (bad_result)
				rc = line_fail(err, name, lineno, "a bad value in the row's results", bad);
		}
	}
	row_ctx c = {s, row};
	if (!rc && !writes_back(row_to, &c, line, len))
		rc = line_fail(err, name, lineno, "the row does not read back as vbix writes it (edited?)", NULL);
	json_free(j);
	return rc;
}

int sweep_jsonl_read(FILE *f, const char *name, sweep_jsonl_spec *spec, sweep_jsonl_row_fn fn, void *ctx,
		     long *truncated, long long *good_bytes, vbix_error *err)
{
	memset(spec, 0, sizeof *spec);
	if (truncated)
		*truncated = 0;
	if (good_bytes)
		*good_bytes = 0;
	char *line = NULL;
	size_t cap = 0;
	ssize_t n;
	long lineno = 0;
	long long good = 0;
	int rc = VBIX_OK;
	vbix_sweep_row *row = malloc(sizeof *row);
	if (!row)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	errno = 0;
	while (!rc && (n = getline(&line, &cap, f)) >= 0) {
		lineno++;
		if (line[n - 1] != '\n') {
			if (!truncated)
				rc = line_fail(err, name, lineno,
					       "a truncated last line (no newline: the run was stopped while "
					       "writing "
					       "it?)",
					       "vbix sweep ... --resume FILE completes the shard");
			else
				*truncated = lineno;
			break;
		}
		size_t len = (size_t)n - 1;
		if (memchr(line, '\0', len))
			rc = line_fail(err, name, lineno, "a NUL byte in the line", NULL);
		else if (lineno == 1)
			rc = read_header(line, len, name, spec, err);
		else if (!(rc = read_row(line, len, name, lineno, spec, row, err)) && fn)
			rc = fn(ctx, spec, row, lineno, err);
		if (!rc)
			good += n;
	}
	if (!rc && ferror(f))
		rc = vbix_fail(err, VBIX_EINPUT, "%s: read error after line %ld: %s", name, lineno,
			       strerror(errno ? errno : EIO));
	if (!rc && good == 0 && !truncated)
		rc = vbix_fail(err, VBIX_EINPUT, "%s: empty: not a vbix sweep shard (no header line)", name);
	if (!rc && good == 0)
		spec->rows = 0; /* nothing usable: the caller starts afresh */
	free(row);
	free(line);
	if (good_bytes)
		*good_bytes = good;
	return rc;
}
