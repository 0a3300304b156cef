/* Formatting for the explorer: numbers, parameter values in display units,
 * parameter steps and the lines of the results pane. No curses here. */
#include <math.h>
#include <stddef.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vbix.h"
#include "format.h"

/* v with sig significant digits (see format.h). */
void tui_fmt_sig(char *buf, size_t size, double v, int sig)
{
	if (!isfinite(v)) {
		snprintf(buf, size, "%s", isnan(v) ? "n/a" : v > 0 ? "inf" : "-inf");
		return;
	}
	double a = fabs(v);
	if (a == 0) {
		snprintf(buf, size, "0");
		return;
	}
	if (a >= 1e6 || a < 1e-4) {
		snprintf(buf, size, "%.*e", sig - 1, v);
		return;
	}
	int mag = (int)floor(log10(a)); /* -4 .. 5 */
	int dec = sig - 1 - mag;
	if (dec < 0)
		dec = 0;
	snprintf(buf, size, "%.*f", dec, v);
	/* rounding may have carried into a new digit (9.9996 -> 10.000) */
	if (dec > 0 && strlen(buf) > (size_t)sig + 1 + (v < 0) + (mag < 0 ? (size_t)(-mag) : 0)) {
		snprintf(buf, size, "%.*f", dec - 1, v);
	}
}

/* v with an SI prefix on unit (see format.h). */
void tui_fmt_eng(char *buf, size_t size, double v, const char *unit)
{
	static const struct {
		double f;
		const char *p;
	} pre[] = {{1e9, "G"}, {1e6, "M"}, {1e3, "k"}, {1, ""}, {1e-3, "m"}, {1e-6, "u"}};
	double a = fabs(v);
	size_t i = 0;
	if (a > 0 && isfinite(a))
		while (i + 1 < sizeof pre / sizeof pre[0] && a < pre[i].f * 0.9995)
			i++;
	else
		i = 3;
	char num[32];
	tui_fmt_sig(num, sizeof num, v / pre[i].f, 4);
	snprintf(buf, size, "%s %s%s", num, pre[i].p, unit);
}

/* A control percentage with sign (see format.h). */
void tui_fmt_pct(char *buf, size_t size, double pct)
{
	if (!isfinite(pct))
		snprintf(buf, size, "n/a");
	else if (fabs(pct) < 99.95)
		snprintf(buf, size, "%+.1f%%", fabs(pct) < 0.05 ? 0.0 : pct);
	else /* no decimals from 100 %, so that the column keeps its width */
		snprintf(buf, size, "%+.0f%%", pct);
}

/* 1 improvement, -1 deterioration, 0 neither (within half a percent). */
int tui_verdict(double pct)
{
	if (!isfinite(pct))
		return 0;
	return pct >= 0.5 ? 1 : pct <= -0.5 ? -1 : 0;
}

/* The unit a parameter is shown in and the factor from SI (see format.h). */
const char *tui_display_unit(const vbix_param_info *e, double *scale)
{
	*scale = 1.0;
	if (!strcmp(e->unit, "m/s") && e->type == VBIX_PT_REAL && strstr(e->key, "v0")) {
		*scale = 3.6;
		return "km/h";
	}
	return e->unit;
}

static const struct {
	const char *key, *label;
} front_labels[] = {
	{"crack.depth", "crack depth (CDR)"}, {"crack.x", "crack location"}, {"vehicle.v0", "vehicle speed"},
	{"vehicle.a", "vehicle accel."},      {"tmd.mu", "TMD mass ratio"},
};

/* A short label for a front parameter, or the key. */
const char *tui_param_label(const vbix_param_info *e)
{
	for (size_t i = 0; i < sizeof front_labels / sizeof front_labels[0]; i++)
		if (!strcmp(front_labels[i].key, e->key))
			return front_labels[i].label;
	return e->key;
}

static double get_field(const vbix_params *p, const vbix_param_info *e)
{
	const char *base = (const char *)p + e->offset;
	if (e->type == VBIX_PT_REAL)
		return *(const double *)base;
	return *(const int *)base;
}

/* v with sig significant digits, trailing zeros dropped: 0.20000 -> 0.2,
 * 3.5000e+10 -> 3.5e+10. */
static void fmt_trimmed(char *num, size_t size, double v, int sig)
{
	tui_fmt_sig(num, size, v, sig);
	char *ex = strchr(num, 'e');
	char expo[16] = "";
	if (ex) {
		snprintf(expo, sizeof expo, "%s", ex);
		*ex = '\0';
	}
	if (strchr(num, '.')) {
		char *z = num + strlen(num) - 1;
		while (*z == '0')
			*z-- = '\0';
		if (*z == '.')
			*z = '\0';
	}
	if (strlen(num) + strlen(expo) < size)
		strcat(num, expo);
}

/* 1 when shown (the rounded value) lies on or beyond a bound of e that the
 * value v itself is inside of. */
static int onto_bound(const vbix_param_info *e, double shown, double v)
{
	return (isfinite(e->max) && shown >= e->max && v < e->max) ||
	       (isfinite(e->min) && shown <= e->min && v > e->min);
}

/* The allowed range of e in the unit it is shown in (see format.h). */
void tui_fmt_range(const vbix_param_info *e, char *buf, size_t size)
{
	double scale;
	const char *unit = tui_display_unit(e, &scale);
	if (scale == 1.0 || e->type != VBIX_PT_REAL) {
		vbix_param_format_range(e, buf, size);
		return;
	}
	char lo[40], hi[40];
	fmt_trimmed(lo, sizeof lo, e->min * scale, 5);
	fmt_trimmed(hi, sizeof hi, e->max * scale, 5);
	snprintf(buf, size, "%c%s, %s%c %s", e->min_open ? '(' : '[', lo, hi, e->max_open ? ')' : ']', unit);
}

/* The value of e in p as shown in the TUI (see format.h). */
void tui_fmt_param(const vbix_params *p, const vbix_params *resolved, const vbix_param_info *e, char *buf,
		   size_t size)
{
	double scale;
	const char *unit = tui_display_unit(e, &scale);
	if (e->type == VBIX_PT_REAL) {
		double v = get_field(p, e);
		char num[40];
		if (isnan(v)) {
			double r = resolved ? get_field(resolved, e) : NAN;
			if (isfinite(r)) {
				tui_fmt_sig(num, sizeof num, r * scale, 4);
				snprintf(buf, size, "auto (%s%s%s)", num, unit[0] ? " " : "", unit);
			} else
				snprintf(buf, size, "auto");
			return;
		}
		/* 5 significant digits, more when 5 would round the value onto or
		 * past one of its bounds (a CDR of 0.99995 is not the refused 1) */
		for (int sig = 5; sig <= 17; sig++) {
			fmt_trimmed(num, sizeof num, v * scale, sig);
			if (!onto_bound(e, strtod(num, NULL) / scale, v))
				break;
		}
		snprintf(buf, size, "%s%s%s", num, unit[0] ? " " : "", unit);
		return;
	}
	vbix_param_format(p, e->key, buf, size);
	if (e->type == VBIX_PT_STRING && !buf[0])
		snprintf(buf, size, "\"\"");
}

static double round_to(double v, double step)
{
	double r = round(v / step) * step;
	return fabs(r) < step * 1e-9 ? 0.0 : r;
}

static double round_sig(double v, int sig)
{
	if (v == 0 || !isfinite(v))
		return v;
	double mag = pow(10.0, sig - 1 - (int)floor(log10(fabs(v))));
	return round(v * mag) / mag;
}

/* Steps a parameter (see format.h). */
int tui_step_value(const vbix_param_info *e, const vbix_params *p, double cur, int steps, int big, double *out)
{
	if (e->type == VBIX_PT_BOOL) {
		*out = (steps % 2) ? !(int)cur : cur;
		return 0;
	}
	if (e->type == VBIX_PT_ENUM || e->type == VBIX_PT_ENUM_OR_REAL) {
		int n = 0;
		const char *const *ch = e->choices;
		if (e->type == VBIX_PT_ENUM_OR_REAL && !ch)
			ch = vbix_tmd_damping_names;
		while (ch && ch[n])
			n++;
		if (n == 0)
			return -1;
		int i = (int)cur;
		if (i < 0 || i >= n)
			i = 0;
		*out = ((i + steps) % n + n) % n;
		return 0;
	}
	if (e->type == VBIX_PT_STRING)
		return -1; /* typed, not stepped */
	if (e->type == VBIX_PT_INT) {
		*out = cur + steps * (big ? 5 : 1);
		if (*out < e->min)
			*out = e->min;
		if (*out > e->max)
			*out = e->max;
		return 0;
	}
	/* REAL: fixed steps for the front parameters and positions, relative
	 * steps for the rest */
	double step = 0;
	if (!strcmp(e->key, "crack.depth") || strstr(e->key, ".depth"))
		step = big ? 0.05 : 0.01;
	else if (!strcmp(e->unit, "m") && (strstr(e->key, ".x") || strstr(e->key, "x_obs")))
		step = (big ? 0.1 : 0.01) * p->L;
	else if (!strcmp(e->key, "vehicle.v0"))
		step = (big ? 20.0 : 5.0) / 3.6;
	else if (!strcmp(e->key, "vehicle.a"))
		step = big ? 1.0 : 0.25;
	else if (!strcmp(e->key, "tmd.mu"))
		step = big ? 0.01 : 0.005;
	else if (!strcmp(e->key, "bridge.zeta"))
		step = big ? 0.01 : 0.005;
	double v;
	if (step > 0)
		v = round_to(cur + steps * step, step / 100.0);
	else {
		double f = pow(big ? 2.0 : 1.1, steps);
		if (cur == 0)
			v = steps > 0 ? (isfinite(e->def) && e->def > 0 ? e->def : 1.0) : 0.0;
		else
			v = round_sig(cur * f, 4);
	}
	/* clamp to closed bounds; open bounds are left to the registry to refuse */
	if (v < e->min && !e->min_open)
		v = e->min;
	if (v > e->max && !e->max_open)
		v = e->max;
	*out = v;
	return 0;
}

/* ---- results pane ---- */

static tui_line *add_line(tui_line *lines, int *n, int max, const char *fmt, ...)
	__attribute__((format(printf, 4, 5)));

static tui_line *add_line(tui_line *lines, int *n, int max, const char *fmt, ...)
{
	if (*n >= max)
		return NULL;
	tui_line *l = &lines[(*n)++];
	memset(l, 0, sizeof *l);
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(l->text, sizeof l->text, fmt, ap);
	va_end(ap);
	return l;
}

static void mark(tui_line *l, const char *what, enum tui_hl hl)
{
	if (!l)
		return;
	const char *p = strstr(l->text, what);
	if (!p)
		return;
	l->hl_start = (int)(p - l->text);
	l->hl_len = (int)strlen(what);
	l->hl = hl;
}

static int is_force_model(const vbix_model *m)
{
	return vbix_model_params(m)->vehicle_model == VBIX_VEHICLE_FORCE;
}

/* The pane's unit for a schema unit and the factor from SI to it: lengths
 * and velocities in mm and mm/s (a bridge moves millimetres), other units
 * as they are, written compactly ("m/s^2" -> "m/s2", "N s/m" -> "Ns/m"). */
static const char *pane_unit(const char *unit, double *scale, char *buf, size_t size)
{
	*scale = 1.0;
	if (!strcmp(unit, "m") || !strcmp(unit, "m/s")) {
		*scale = 1000.0;
		snprintf(buf, size, "m%s", unit);
		return buf;
	}
	size_t n = 0;
	for (const char *c = unit; *c && n + 1 < size; c++)
		if (*c != '^' && *c != ' ')
			buf[n++] = *c;
	buf[n] = '\0';
	return buf;
}

/* The unit of a peak row whose largest value is peak (SI): lengths, and the
 * m in velocities and accelerations, in m, mm or um so that the largest
 * value lies in [0.1, 1e5) where it can (mm and mm/s as pane_unit has
 * them unless that is too small or too large; mm/s2 for small
 * accelerations); *scale converts from SI. Other units as pane_unit. */
static const char *row_unit(const char *unit, double peak, double *scale, char *buf, size_t size)
{
	if (!strcmp(unit, "N") || !strcmp(unit, "N m")) { /* forces and moments in kN, kNm */
		*scale = 1e-3;
		snprintf(buf, size, "%s", unit[1] ? "kNm" : "kN");
		return buf;
	}
	const char *shown = pane_unit(unit, scale, buf, size);
	if (unit[0] != 'm' || (unit[1] && unit[1] != '/'))
		return shown;
	static const char *const prefix[] = {"", "m", "u"};
	char rest[8]; /* "/s", "/s^2" */
	snprintf(rest, sizeof rest, "%s", shown + (*scale > 1.0 ? 2 : 1)); /* after "mm" or "m" */
	int level = *scale > 1.0 ? 1 : 0;
	double v = fabs(peak) * *scale;
	while (isfinite(v) && v > 0 && v < 0.1 && level < 2)
		level++, v *= 1000.0, *scale *= 1000.0;
	while (isfinite(v) && v >= 1e5 && level > 0)
		level--, v /= 1000.0, *scale /= 1000.0;
	snprintf(buf, size, "%sm%s", prefix[level], rest);
	return buf;
}

/* v in at most width characters: 4 significant digits, fewer if needed. */
static void fmt_cell(char *buf, size_t size, double v, int width)
{
	for (int sig = 4; sig >= 1; sig--) {
		tui_fmt_sig(buf, size, v, sig);
		if ((int)strlen(buf) <= width)
			return;
	}
	snprintf(buf, size, "%.0e", v);
}

/* A field of schema s by name (the schema lists every one the pane uses). */
static const vbix_field *field(const vbix_schema *s, const char *name)
{
	return vbix_schema_find(s, name);
}

static double number(const vbix_schema *s, const char *name, const void *rec)
{
	const vbix_field *f = field(s, name);
	return f ? vbix_field_number(f, rec) : NAN;
}

/* The schema's name of a phase: the case's and control's PEAKS fields. */
static const char *phase_field(int phase)
{
	return phase == TUI_PHASE_PASSAGE ? "passage" : phase == TUI_PHASE_FREE ? "free" : "overall";
}

/* The peak table: a header line (drawn as the pane's title) and one row per
 * peak quantity of vbix_schema_peaks ("bridge disp mm" from the field
 * bridge_disp in m, the unit scaled to the row's values), with the control
 * % highlighted. Columns: the label in 16, then 7, 8 and 8, every value at
 * least one blank from the one before. */
static void peak_lines(const vbix_run_result *r, int phase, tui_line *lines, int *n, int max)
{
	static const char *const title[TUI_NPHASES] = {"Peaks overall", "Peaks passage", "Peaks free"};
	const char *name = phase_field(phase);
	const vbix_field *cf = field(&vbix_schema_case, name), *kf = field(&vbix_schema_control, name);
	const double *pn = vbix_field_array(cf, &r->no_tmd), *pt = vbix_field_array(cf, &r->tmd);
	const double *pc = vbix_field_array(kf, r);
	tui_line *h = add_line(lines, n, max, "%-16s%7s%8s%8s",
			       title[phase >= 0 && phase < TUI_NPHASES ? phase : 0], "no TMD", "TMD", "control");
	if (h) {
		h->hl = TUI_HL_HEAD;
		h->hl_len = (int)strlen(h->text);
	}
	for (int k = 0; k < vbix_schema_peaks.nfields && k < VBIX_NPEAK; k++) {
		const vbix_field *f = &vbix_schema_peaks.fields[k];
		char label[40], ubuf[16], a[40], b[40], c[40];
		double s;
		double big = fmax(fabs(pn[k]), r->has_tmd ? fabs(pt[k]) : 0.0);
		const char *unit = row_unit(vbix_field_peak_unit(cf, k), big, &s, ubuf, sizeof ubuf);
		snprintf(label, sizeof label, "%.16s %s", f->name, unit);
		label[16] = '\0';
		for (char *u = label; *u; u++)
			if (*u == '_')
				*u = ' ';
		fmt_cell(a, sizeof a, pn[k] * s, 6);
		double pct = r->has_tmd ? pc[k] : NAN;
		if (r->has_tmd) {
			fmt_cell(b, sizeof b, pt[k] * s, 7);
			tui_fmt_pct(c, sizeof c, pct);
			if (tui_verdict(pct) < 0)
				strcat(c, "!");
		} else {
			snprintf(b, sizeof b, "-");
			snprintf(c, sizeof c, "-");
		}
		tui_line *l = add_line(lines, n, max, "%-16s%7s%8s%8s", label, a, b, c);
		if (l && r->has_tmd && tui_verdict(pct)) {
			l->hl = tui_verdict(pct) > 0 ? TUI_HL_GOOD : TUI_HL_BAD;
			l->hl_start = 31;
			l->hl_len = 8;
		}
	}
}

/* DAF, stroke, minimum contact force (flagged when the tyre would lift):
 * the run's and the case's schema fields. */
static void misc_lines(const vbix_model *m, const vbix_run_result *r, tui_line *lines, int *n, int max)
{
	char a[40], b[40], ubuf[16];
	double s;
	vbix_summary sum;
	vbix_summarise(m, r, &sum);
	const vbix_field *daf = field(&vbix_schema_run, "daf");
	const vbix_field *st = field(&vbix_schema_case, "max_stroke");
	const vbix_field *fc = field(&vbix_schema_case, "min_contact_force");
	tui_fmt_sig(a, sizeof a, vbix_field_number(daf, &sum), 4);
	const char *unit = pane_unit(st->unit, &s, ubuf, sizeof ubuf);
	if (r->has_tmd) {
		const double *strokes = vbix_field_array(st, &r->tmd);
		double stroke = 0;
		for (int i = 0; i < r->tmd.ntmd && i < VBIX_MAX_TMDS; i++)
			stroke = fmax(stroke, strokes[i]);
		tui_fmt_sig(b, sizeof b, stroke * s, 4);
		add_line(lines, n, max, "%s %s  %s %s %s", daf->label, a, st->label, b, unit);
	} else
		add_line(lines, n, max, "%s %s  %s -", daf->label, a, st->label);
	if (is_force_model(m)) {
		add_line(lines, n, max, "%s - (moving force)", fc->label);
		return;
	}
	double f = vbix_field_number(fc, &r->no_tmd);
	if (r->has_tmd)
		f = fmin(f, vbix_field_number(fc, &r->tmd));
	tui_fmt_eng(a, sizeof a, f, fc->unit);
	tui_line *l = add_line(lines, n, max, "%s %s%s", fc->label, a, f < 0 ? " LIFT-OFF" : "");
	if (f < 0)
		mark(l, "LIFT-OFF", TUI_HL_BAD);
}

/* Frequencies (as many modes as fit) with their ratio to the intact beam
 * (the mode schema's f_hz and ratio). */
static void freq_line(const vbix_model *m, int width, tui_line *lines, int *n, int max)
{
	char buf[160] = "", a[40];
	size_t len = 0;
	int nm = vbix_model_nmodes(m);
	const char *hz = field(&vbix_schema_mode, "f_hz")->unit;
	for (int j = 0; j < nm && j < 5; j++) {
		const vbix_mode_info *mi = vbix_model_mode(m, j);
		char item[64];
		int num = (int)number(&vbix_schema_mode, "n", mi);
		double ratio = number(&vbix_schema_mode, "ratio", mi);
		tui_fmt_sig(a, sizeof a, number(&vbix_schema_mode, "f_hz", mi), 4);
		if (j == 0)
			snprintf(item, sizeof item, "f%d %s %s x%.4f", num, a, hz, ratio);
		else
			snprintf(item, sizeof item, "  f%d %s x%.4f", num, a, ratio);
		if (len + strlen(item) > (size_t)width)
			break;
		strcat(buf, item);
		len += strlen(item);
	}
	tui_line *l = add_line(lines, n, max, "%s", buf);
	const vbix_mode_info *m1 = vbix_model_mode(m, 0);
	if (l && m1 && number(&vbix_schema_mode, "ratio", m1) < 0.9995) {
		/* the ratio of mode 1 falls with the crack: show it */
		char *x = strstr(l->text, " x");
		if (x) {
			l->hl_start = (int)(x - l->text) + 1;
			l->hl_len = 7;
			l->hl = TUI_HL_WARN;
		}
	}
}

/* "k 790.7 kN/m": a TMD schema field by its name, value and unit. */
static void tmd_item(const vbix_tmd_info *t, const char *name, char *buf, size_t size)
{
	const vbix_field *f = field(&vbix_schema_tmd, name);
	char ubuf[16], num[40];
	double s;
	const char *unit = pane_unit(f->unit, &s, ubuf, sizeof ubuf);
	tui_fmt_eng(num, sizeof num, vbix_field_number(f, t) * s, unit);
	snprintf(buf, size, "%s %s", f->name, num);
}

/* The TMD's design and how far the crack has detuned it. */
static void tmd_lines(const vbix_model *m, tui_line *lines, int *n, int max)
{
	char a[40], b[64], c[64];
	int nt = vbix_model_ntmd(m);
	if (nt == 0) {
		add_line(lines, n, max, "TMD none (tmd.mu = 0)");
		return;
	}
	const vbix_tmd_info *t = vbix_model_tmd(m, 0);
	const vbix_schema *ts = &vbix_schema_tmd;
	double f_hz = number(ts, "f_hz", t);
	tui_fmt_sig(a, sizeof a, f_hz, 4);
	add_line(lines, n, max, "TMD%s nu %.4f zeta %.4f f %s %s", nt > 1 ? "s" : "", number(ts, "nu", t),
		 number(ts, "zeta", t), a, field(ts, "f_hz")->unit);
	double mass = 0;
	for (int i = 0; i < nt; i++)
		mass += number(ts, "mass", vbix_model_tmd(m, i));
	if (mass >= 1000)
		snprintf(a, sizeof a, "%.4g t", mass / 1000);
	else
		snprintf(a, sizeof a, "%.4g kg", mass);
	tmd_item(t, "k", b, sizeof b);
	tmd_item(t, "c", c, sizeof c);
	add_line(lines, n, max, " m %s %s %s", a, b, c);
	const vbix_params *p = vbix_model_params(m);
	const vbix_mode_info *m1 = vbix_model_mode(m, 0);
	double nu_opt = vbix_tmd_nu(p->tmd_rule, number(ts, "mu", t), p->zeta);
	double f_opt = nu_opt * number(&vbix_schema_mode, "f_hz", m1);
	double det = isfinite(f_opt) && f_opt > 0 ? 100.0 * (f_hz / f_opt - 1.0) : NAN;
	const char *to = p->tmd_tune_to == VBIX_TUNE_TO_DAMAGED ? "re-tuned to cracked beam"
								: "tuned to intact beam";
	if (!isfinite(det) || nt > 1) {
		add_line(lines, n, max, " %s", to);
		return;
	}
	if (fabs(det) < 0.05) {
		add_line(lines, n, max, " %s: on tune", to);
		return;
	}
	tui_line *l = add_line(lines, n, max, " %s: detuned %+.1f%%", to, det);
	if (l && fabs(det) >= 1.0)
		mark(l, "detuned", TUI_HL_WARN), l->hl_len = (int)strlen(l->text) - l->hl_start;
}

/* The unit of an axle or load-effect value and the factor from SI: forces
 * in kN, moments in kNm, lengths in m. */
static const char *load_unit(const char *unit, double *scale)
{
	*scale = 1.0;
	if (!strcmp(unit, "N"))
		return *scale = 1e-3, "kN";
	if (!strcmp(unit, "N m"))
		return *scale = 1e-3, "kNm";
	return unit;
}

/* The row label of an axle field in the axle table. */
static const char *axle_row_name(const char *name)
{
	static const struct {
		const char *field, *row;
	} rows[] = {{"axle_d", "at"}, {"axle_load", "static"}, {"axle_min_force", "min"}};
	for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++)
		if (!strcmp(rows[i].field, name))
			return rows[i].row;
	return name;
}

/* One row of the axle table: a 9-column label, then a 6-column cell per
 * axle; the cell of axle `mark` (1-based, 0 none) highlighted bad. */
static void axle_row(const char *label, const char *unit, const double *v, int nax, double scale, int mark,
		     tui_line *lines, int *n, int max)
{
	char text[160], cell[40];
	snprintf(text, sizeof text, "%-9.9s", label);
	if (unit[0]) {
		char lab[40];
		snprintf(lab, sizeof lab, "%s %s", label, unit);
		snprintf(text, sizeof text, "%-9.9s", lab);
	}
	for (int k = 0; k < nax; k++) {
		fmt_cell(cell, sizeof cell, v[k] * scale, 5);
		snprintf(text + strlen(text), sizeof text - strlen(text), "%6s", cell);
	}
	tui_line *l = add_line(lines, n, max, "%s", text);
	if (l && mark > 0 && mark <= nax) {
		l->hl = TUI_HL_BAD;
		l->hl_start = 9 + 6 * (mark - 1);
		l->hl_len = 6;
	}
}

/* The axles of a vehicle with more than one: a header of axle numbers and
 * a row per ARRAY field counted by the axles, of the vehicle schema
 * (positions, static loads) and of the case schema (each axle's minimum
 * contact force, without and with TMD, the lift-off axle marked), then the
 * lift-off axle of each case. */
static void axle_lines(const vbix_model *m, const vbix_run_result *r, tui_line *lines, int *n, int max)
{
	vbix_summary sum;
	vbix_summarise(m, r, &sum);
	int nax = sum.naxles;
	if (nax <= 1 || nax > VBIX_MAX_AXLES)
		return;
	char text[160];
	snprintf(text, sizeof text, "%-9s", "axle");
	for (int k = 0; k < nax; k++)
		snprintf(text + strlen(text), sizeof text - strlen(text), "%6d", k + 1);
	tui_line *h = add_line(lines, n, max, "%s", text);
	if (h)
		h->hl = TUI_HL_DIM, h->hl_len = (int)strlen(h->text);
	double scale;
	const vbix_schema *vs = &vbix_schema_vehicle, *cs = &vbix_schema_case;
	for (int i = 0; i < vs->nfields; i++) {
		const vbix_field *f = &vs->fields[i];
		if (f->type != VBIX_FIELD_ARRAY || vbix_field_count(f, &sum) != nax)
			continue;
		const char *unit = load_unit(f->unit, &scale);
		axle_row(axle_row_name(f->name), unit, vbix_field_array(f, &sum), nax, scale, 0, lines, n, max);
	}
	const vbix_field *lift = field(cs, "liftoff_axle");
	for (int i = 0; i < cs->nfields; i++) {
		const vbix_field *f = &cs->fields[i];
		if (f->type != VBIX_FIELD_ARRAY || f->count_offset != offsetof(vbix_case_result, naxles) ||
		    vbix_field_count(f, &r->no_tmd) != nax)
			continue;
		const char *unit = load_unit(f->unit, &scale);
		const char *row = axle_row_name(f->name);
		int mark = is_force_model(m) ? 0 : (int)vbix_field_number(lift, &r->no_tmd);
		axle_row(row, unit, vbix_field_array(f, &r->no_tmd), nax, scale, mark, lines, n, max);
		if (r->has_tmd && vbix_field_count(f, &r->tmd) == nax) {
			char lab[40];
			snprintf(lab, sizeof lab, " TMD");
			mark = is_force_model(m) ? 0 : (int)vbix_field_number(lift, &r->tmd);
			axle_row(lab, unit, vbix_field_array(f, &r->tmd), nax, scale, mark, lines, n, max);
		}
	}
	if (is_force_model(m) || !lift)
		return;
	int ln = (int)vbix_field_number(lift, &r->no_tmd),
	    lt = r->has_tmd ? (int)vbix_field_number(lift, &r->tmd) : 0;
	char a[16] = "none", b[16] = "none";
	if (ln > 0)
		snprintf(a, sizeof a, "%d", ln);
	if (lt > 0)
		snprintf(b, sizeof b, "%d", lt);
	tui_line *l = r->has_tmd ? add_line(lines, n, max, "%s %s, TMD %s", lift->label, a, b)
				 : add_line(lines, n, max, "%s %s", lift->label, a);
	if (l && (ln > 0 || lt > 0))
		l->hl = TUI_HL_BAD, l->hl_start = 0, l->hl_len = (int)strlen(l->text);
}

/* The moment's dynamic amplification (the case schema's moment_daf, both
 * cases) and the ARRAY fields of the case counted by the cracks (the
 * largest moment at each crack), without and with TMD. */
static void load_lines(const vbix_run_result *r, tui_line *lines, int *n, int max)
{
	const vbix_schema *cs = &vbix_schema_case;
	const vbix_field *md = field(cs, "moment_daf");
	char a[40], b[40];
	if (md) {
		tui_fmt_sig(a, sizeof a, vbix_field_number(md, &r->no_tmd), 4);
		tui_fmt_sig(b, sizeof b, vbix_field_number(md, &r->tmd), 4);
		if (r->has_tmd)
			add_line(lines, n, max, "%s %s, TMD %s", md->label, a, b);
		else
			add_line(lines, n, max, "%s %s", md->label, a);
	}
	for (int i = 0; i < cs->nfields; i++) {
		const vbix_field *f = &cs->fields[i];
		if (f->type != VBIX_FIELD_ARRAY || f->count_offset != offsetof(vbix_case_result, ncracks))
			continue;
		int nc = vbix_field_count(f, &r->no_tmd);
		const double *vn = vbix_field_array(f, &r->no_tmd), *vt = vbix_field_array(f, &r->tmd);
		double scale;
		const char *unit = load_unit(f->unit, &scale);
		for (int k = 0; k < nc; k++) {
			char lab[48];
			if (nc > 1)
				snprintf(lab, sizeof lab, "%s %d", f->label, k + 1);
			else
				snprintf(lab, sizeof lab, "%s", f->label);
			fmt_cell(a, sizeof a, vn[k] * scale, 6);
			fmt_cell(b, sizeof b, vt[k] * scale, 6);
			if (r->has_tmd && vbix_field_count(f, &r->tmd) == nc)
				add_line(lines, n, max, "%s %s %s, TMD %s", lab, unit, a, b);
			else
				add_line(lines, n, max, "%s %s %s", lab, unit, a);
		}
	}
}

/* The results pane with a note line under the title (see format.h). */
int tui_results_lines_note(const vbix_model *m, const vbix_run_result *r, int phase, int width, const char *note,
			   enum tui_hl note_hl, tui_line *lines, int max)
{
	int n = 0;
	peak_lines(r, phase, lines, &n, max);
	if (note && note[0] && n > 0 && n < max) {
		/* after the title: move the peak rows down one */
		memmove(lines + 2, lines + 1, (size_t)(n - 1 < max - 2 ? n - 1 : max - 2) * sizeof *lines);
		n = n < max ? n + 1 : max;
		tui_line *l = &lines[1];
		memset(l, 0, sizeof *l);
		snprintf(l->text, sizeof l->text, "%s", note);
		l->hl = note_hl;
		l->hl_len = (int)strlen(l->text);
	}
	misc_lines(m, r, lines, &n, max);
	load_lines(r, lines, &n, max);
	axle_lines(m, r, lines, &n, max);
	freq_line(m, width, lines, &n, max);
	tmd_lines(m, lines, &n, max);
	return n;
}

/* The results pane as lines, the first one its title (see format.h). */
int tui_results_lines(const vbix_model *m, const vbix_run_result *r, int phase, int width, tui_line *lines, int max)
{
	return tui_results_lines_note(m, r, phase, width, NULL, TUI_HL_NONE, lines, max);
}
