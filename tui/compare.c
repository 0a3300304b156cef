/* Compare A against B (compare.h). */
#include "compare.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int hist_copy(vbix_history *dst, const vbix_history *src)
{
	memset(dst, 0, sizeof *dst);
	if (!src->names)
		return 0;
	*dst = *src;
	dst->names = malloc(sizeof *src->names * src->ncols);
	dst->units = malloc(sizeof *src->units * src->ncols);
	dst->data = src->data ? malloc(sizeof(double) * src->nrows * src->ncols + 1) : NULL;
	if (!dst->names || !dst->units || (src->data && !dst->data)) {
		vbix_history_free(dst);
		return -1;
	}
	memcpy(dst->names, src->names, sizeof *src->names * src->ncols);
	memcpy(dst->units, src->units, sizeof *src->units * src->ncols);
	if (src->data)
		memcpy(dst->data, src->data, sizeof(double) * src->nrows * src->ncols);
	dst->cap = src->nrows;
	return 0;
}

void tui_pin_clear(tui_pin *pin)
{
	vbix_model_free(pin->model);
	vbix_history_free(&pin->no);
	vbix_history_free(&pin->tmd);
	memset(pin, 0, sizeof *pin);
}

int tui_pin_set(tui_pin *pin, const vbix_params *params, const char *preset, const vbix_run_result *res,
		const vbix_history *no, const vbix_history *tmd, vbix_error *err)
{
	tui_pin next = {.on = 1, .params = *params, .res = *res};
	snprintf(next.preset, sizeof next.preset, "%s", preset);
	int rc = vbix_model_new(params, &next.model, err);
	if (!rc && (hist_copy(&next.no, no) || hist_copy(&next.tmd, tmd)))
		rc = vbix_fail(err, VBIX_ENOMEM, "out of memory for a copy of the histories");
	if (rc) {
		tui_pin_clear(&next);
		return rc;
	}
	tui_pin_clear(pin);
	*pin = next;
	return 0;
}

int tui_pin_diff(const tui_pin *pin, const vbix_params *b, char *buf, size_t size)
{
	size_t n, len = 0;
	const vbix_param_info *reg = vbix_registry(&n);
	int ndiff = 0;
	buf[0] = '\0';
	for (size_t i = 0; i < n; i++) {
		char va[96], vb[96];
		vbix_param_format(&pin->params, reg[i].key, va, sizeof va);
		vbix_param_format(b, reg[i].key, vb, sizeof vb);
		if (!strcmp(va, vb))
			continue;
		if (len < size)
			len += snprintf(buf + len, size - len, "%s%s %s -> %s", ndiff ? "; " : "", reg[i].key, va, vb);
		ndiff++;
	}
	return ndiff;
}

/* A row: label, A and B scaled by k, and the difference in %. */
static void row(tui_line *lines, int *n, int max, int width, const char *label, double a, double b, double k,
		int pct_points)
{
	if (*n >= max)
		return;
	tui_line *l = &lines[(*n)++];
	memset(l, 0, sizeof *l);
	char sa[16], sb[16], sd[16];
	tui_fmt_sig(sa, sizeof sa, a * k, 4);
	tui_fmt_sig(sb, sizeof sb, b * k, 4);
	if (!isfinite(a) || !isfinite(b))
		snprintf(sd, sizeof sd, "-");
	else if (pct_points)
		snprintf(sd, sizeof sd, "%+.1f", b - a);
	else
		tui_fmt_pct(sd, sizeof sd, a != 0 ? 100 * (b - a) / fabs(a) : 0);
	int lw = width - 3 * 8 - 1;
	if (lw < 8)
		lw = 8;
	snprintf(l->text, sizeof l->text, "%-*.*s %7.7s %7.7s %7.7s", lw, lw, label, sa, sb, sd);
	double d = pct_points ? b - a : a != 0 ? 100 * (b - a) / fabs(a) : 0;
	if (fabs(d) >= 0.05) {
		l->hl = TUI_HL_WARN;
		l->hl_start = lw + 17;
		l->hl_len = 8;
	}
}

int tui_pin_lines(const tui_pin *pin, const vbix_model *m, const vbix_run_result *r, const vbix_params *b,
		  int width, tui_line *lines, int max)
{
	int n = 0, lw = width - 3 * 8 - 1;
	if (lw < 8)
		lw = 8;
	memset(lines, 0, sizeof *lines * (size_t)(max < 2 ? max : 2));
	snprintf(lines[n++].text, sizeof lines[0].text, "%-*.*s %7s %7s %7s", lw, lw, "Compare", "A", "B",
		 "diff");
	if (n < max) {
		snprintf(lines[n].text, sizeof lines[n].text, "A: %s  (X swap, c clear)", pin->preset);
		lines[n].hl = TUI_HL_DIM, lines[n++].hl_len = width;
	}
	/* the parameters that differ, one a line, above the table */
	char diff[1024];
	int nd = tui_pin_diff(pin, b, diff, sizeof diff);
	if (n < max) {
		memset(&lines[n], 0, sizeof lines[n]);
		snprintf(lines[n++].text, sizeof lines[0].text, "%d parameter%s differ%s%s", nd, nd == 1 ? "" : "s",
			 nd == 1 ? "s" : "", nd ? " (A -> B):" : "");
	}
	for (char *s = diff; *s && n < max;) {
		size_t len = strcspn(s, ";");
		memset(&lines[n], 0, sizeof lines[n]);
		snprintf(lines[n].text, sizeof lines[0].text, " %.*s", (int)len, s);
		lines[n].hl = TUI_HL_WARN, lines[n++].hl_len = width;
		s += len;
		while (*s == ';' || *s == ' ')
			s++;
	}
	const vbix_run_result *a = &pin->res;
	static const struct {
		int q;
		const char *label, *narrow; /* narrow: where label would lose its unit */
		double k;
	} peaks[] = {{VBIX_BRIDGE_DISP, "bridge disp mm", "br. disp mm", 1e3},
		     {VBIX_BRIDGE_ACC, "bridge acc m/s2", "br. acc m/s2", 1},
		     {VBIX_BODY_ACC, "body acc m/s2", "body acc m/s2", 1},
		     {VBIX_MOMENT, "moment kNm", "moment kNm", 1e-3}};
	for (size_t i = 0; i < sizeof peaks / sizeof peaks[0]; i++) {
		int q = peaks[i].q;
		const char *label = (int)strlen(peaks[i].label) <= lw ? peaks[i].label : peaks[i].narrow;
		row(lines, &n, max, width, label, a->no_tmd.overall.v[q], r->no_tmd.overall.v[q], peaks[i].k, 0);
		if (a->has_tmd || r->has_tmd)
			row(lines, &n, max, width, "  with TMD", a->has_tmd ? a->tmd.overall.v[q] : NAN,
			    r->has_tmd ? r->tmd.overall.v[q] : NAN, peaks[i].k, 0);
	}
	row(lines, &n, max, width, "control disp %", a->has_tmd ? a->control_overall.v[VBIX_BRIDGE_DISP] : NAN,
	    r->has_tmd ? r->control_overall.v[VBIX_BRIDGE_DISP] : NAN, 1, 1);
	vbix_summary sa, sb;
	vbix_summarise(pin->model, a, &sa);
	vbix_summarise(m, r, &sb);
	row(lines, &n, max, width, "DAF", sa.daf, sb.daf, 1, 0);
	row(lines, &n, max, width, "min contact kN", a->no_tmd.min_contact_force, r->no_tmd.min_contact_force, 1e-3,
	    0);
	row(lines, &n, max, width, "TMD stroke mm", a->has_tmd ? a->tmd.max_stroke[0] : NAN,
	    r->has_tmd ? r->tmd.max_stroke[0] : NAN, 1e3, 0);
	row(lines, &n, max, width, "f1 Hz", vbix_model_mode(pin->model, 0)->f_hz, vbix_model_mode(m, 0)->f_hz, 1, 0);
	return n;
}

void tui_pin_overlay(const tui_pin *pin, int q, plot_spec *spec)
{
	plot_spec a;
	const vbix_history *tmd = pin->res.has_tmd ? &pin->tmd : NULL;
	if (!pin->on || plot_history_spec(&a, q, &pin->no, tmd) == 0)
		return;
	int nb = spec->nseries;
	for (int i = 0; i < nb; i++) {
		char t[64];
		snprintf(t, sizeof t, "B %.60s", spec->series[i].title);
		snprintf(spec->series[i].title, sizeof spec->series[i].title, "%s", t);
	}
	for (int i = 0; i < a.nseries && spec->nseries < PLOT_MAX_SERIES; i++) {
		plot_series *s = &spec->series[spec->nseries++];
		*s = a.series[i];
		snprintf(s->title, sizeof s->title, "A %.60s", a.series[i].title);
	}
}
