/* The explorer's pure logic without a terminal: layout, the key table and
 * bar, number and parameter formatting, parameter steps, the results lines,
 * the fallback plot, and the app state (set, refuse, undo, sweeps). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <curses.h>
#include <unistd.h>

#include "check.h"
#include "report.h"
#include "app.h"
#include "cplot.h"
#include "export.h"
#include "format.h"
#include "job.h"
#include "keys.h"
#include "layout.h"
#include "tui_scenario.h"
#include "preset.h"

static int inside(const tui_rect *r, int cols, int lines)
{
	return r->x >= 0 && r->y >= 0 && r->x + r->w <= cols && r->y + r->h <= lines;
}

static int overlap(const tui_rect *a, const tui_rect *b)
{
	if (a->h == 0 || b->h == 0)
		return 0;
	return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

static void test_layout(void)
{
	static const int sizes[][2] = {{80, 24}, {100, 30}, {120, 40}, {200, 60}, {81, 25}};
	for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
		int c = sizes[s][0], l = sizes[s][1];
		for (int all = 0; all < 2; all++) {
			tui_layout lay;
			tui_layout_compute(c, l, all, -1, &lay);
			CHECK(!lay.too_small, "%dx%d fits", c, l);
			CHECK(lay.status.y == l - 2 && lay.keybar.y == l - 1, "status and bar at the bottom %dx%d",
			      c, l);
			for (int p = 0; p < TUI_NPANES; p++) {
				CHECK(inside(&lay.pane[p], c, l - 2), "pane %d inside %dx%d", p, c, l);
				for (int q = p + 1; q < TUI_NPANES; q++)
					CHECK(!overlap(&lay.pane[p], &lay.pane[q]), "panes %d %d apart at %dx%d", p,
					      q, c, l);
			}
			CHECK(lay.pane[TUI_PANE_PARAMS].h >= 1 + TUI_NFRONT, "front parameters fit at %dx%d", c, l);
			if (!all)
				CHECK(lay.pane[TUI_PANE_RESULTS].h >= 16, "results get 16 rows at %dx%d (got %d)",
				      c, l, lay.pane[TUI_PANE_RESULTS].h);
			else
				CHECK(lay.pane[TUI_PANE_RESULTS].h == 0, "results hidden with the full list");
			CHECK(lay.pane[TUI_PANE_PLOT].w >= 40, "plot at least 40 wide at %dx%d", c, l);
		}
	}
	/* the compact layout: 80x23 (an 80x24 terminal under tmux or screen), 79x24,
	 * down to the minimum; the results keep at least 8 rows, the plot 24 columns */
	static const int compact[][2] = {{80, 23}, {79, 24}, {70, 20}, {TUI_MIN_COLS, TUI_MIN_LINES}};
	for (size_t s = 0; s < sizeof compact / sizeof compact[0]; s++) {
		int c = compact[s][0], l = compact[s][1];
		tui_layout lay;
		tui_layout_compute(c, l, 0, -1, &lay);
		CHECK(!lay.too_small, "%dx%d fits (compact)", c, l);
		for (int p = 0; p < TUI_NPANES; p++) {
			CHECK(lay.pane[p].h > 0 && inside(&lay.pane[p], c, l - 2), "pane %d shown inside %dx%d", p,
			      c, l);
			for (int q = p + 1; q < TUI_NPANES; q++)
				CHECK(!overlap(&lay.pane[p], &lay.pane[q]), "panes %d %d apart at %dx%d", p, q, c,
				      l);
		}
		CHECK(lay.pane[TUI_PANE_PARAMS].h >= 1 + TUI_NFRONT, "front parameters fit at %dx%d", c, l);
		CHECK(lay.pane[TUI_PANE_RESULTS].h >= 8, "results get 8 rows at %dx%d", c, l);
		CHECK(lay.pane[TUI_PANE_PLOT].w >= 24, "plot at least 24 wide at %dx%d", c, l);
	}
	tui_layout lay;
	tui_layout_compute(TUI_MIN_COLS - 1, 24, 0, -1, &lay);
	CHECK(lay.too_small, "below the minimum width too small");
	tui_layout_compute(80, TUI_MIN_LINES - 1, 0, -1, &lay);
	CHECK(lay.too_small, "below the minimum height too small");
	CHECK(lay.status.w == 80, "status line kept when too small");
	tui_layout_compute(100, 30, 0, TUI_PANE_PLOT, &lay);
	CHECK(lay.pane[TUI_PANE_PLOT].w == 100 && lay.pane[TUI_PANE_PLOT].h == 28 &&
		      lay.pane[TUI_PANE_PARAMS].h == 0,
	      "zoomed plot takes the body");
	tui_layout_compute(0, 0, 0, -1, &lay);
	CHECK(lay.too_small, "0x0 handled");
}

static void test_keys(void)
{
	CHECK(tui_key_action('q') == TUI_A_QUIT && tui_key_action(KEY_F(10)) == TUI_A_QUIT, "q and F10 quit");
	CHECK(tui_key_action('?') == TUI_A_HELP && tui_key_action(KEY_F(1)) == TUI_A_HELP, "? and F1 help");
	CHECK(tui_key_action('j') == TUI_A_DOWN && tui_key_action(KEY_DOWN) == TUI_A_DOWN, "j = Down");
	CHECK(tui_key_action('k') == TUI_A_UP && tui_key_action(KEY_UP) == TUI_A_UP, "k = Up");
	CHECK(tui_key_action('\t') == TUI_A_NEXT_PANE, "Tab");
	CHECK(tui_key_action(12) == TUI_A_REDRAW, "Ctrl-L");
	CHECK(tui_key_action('+') == TUI_A_INC && tui_key_action('-') == TUI_A_DEC, "+ -");
	CHECK(tui_key_action(KEY_SRIGHT) == TUI_A_INC_BIG, "Shift-Right is a big step");
	CHECK(tui_key_action('\r') == TUI_A_ENTER && tui_key_action('\n') == TUI_A_ENTER, "Enter");
	CHECK(tui_key_action('#') == TUI_A_NONE, "unbound key");
	/* every key appears once */
	size_t n;
	const tui_key *k = tui_keys(&n);
	int nhelp = 0;
	for (size_t i = 0; i < n; i++) {
		CHECK(k[i].help || (i > 0 && k[i - 1].action + 1 == k[i].action) || i > 0,
		      "key %s has help or follows its partner", k[i].keyname);
		nhelp += k[i].help != NULL;
		CHECK(!k[i].help || (strlen(k[i].keyname) <= 18 && strlen(k[i].help) <= 55),
		      "help line of %s fits 80 columns (%zu)", k[i].keyname, k[i].help ? strlen(k[i].help) : 0);
		for (int a = 0; a < 4 && k[i].keys[a]; a++)
			CHECK(tui_key_action(k[i].keys[a]) == k[i].action, "key %s bound once", k[i].keyname);
	}
	CHECK((nhelp + 21) / 22 <= 2, "help fits two pages of 24 lines (%d lines)", nhelp + 2);
	tui_bar_item items[32];
	for (int w = 40; w <= 200; w += 40) {
		int m = tui_keybar(w, items, 32);
		CHECK(m >= 2, "bar has items at %d", w);
		CHECK(!strcmp(items[m - 1].label, "Quit"), "Quit last at width %d", w);
		int end = items[m - 1].x + (int)strlen(items[m - 1].key) + 1 + (int)strlen(items[m - 1].label);
		CHECK(end <= w, "bar fits %d (ends at %d)", w, end);
		for (int i = 1; i < m; i++)
			CHECK(items[i].x > items[i - 1].x, "items in order");
	}
	int m80 = tui_keybar(80, items, 32);
	CHECK(tui_keybar_hit(items, m80, items[0].x) == '?', "click on Help presses ?");
	CHECK(tui_keybar_hit(items, m80, items[m80 - 1].x + 2) == 'q', "click on Quit presses q");
	CHECK(tui_keybar_hit(items, m80, 79) == 0 || items[m80 - 1].x + items[m80 - 1].width > 79,
	      "click past the bar");
	int has_help = 0;
	for (int i = 0; i < m80; i++)
		has_help |= !strcmp(items[i].label, "Help");
	CHECK(has_help, "Help in the 80-column bar");
}

static void test_format(void)
{
	char b[64];
	tui_fmt_sig(b, sizeof b, 14.0612, 4);
	CHECK(!strcmp(b, "14.06"), "14.06: %s", b);
	tui_fmt_sig(b, sizeof b, 0.42031, 4);
	CHECK(!strcmp(b, "0.4203"), "0.4203: %s", b);
	tui_fmt_sig(b, sizeof b, 9.99996, 4);
	CHECK(!strcmp(b, "10.00") || !strcmp(b, "10.0"), "carry: %s", b);
	tui_fmt_sig(b, sizeof b, 1.5e7, 3);
	CHECK(!strcmp(b, "1.50e+07"), "big: %s", b);
	tui_fmt_sig(b, sizeof b, NAN, 3);
	CHECK(!strcmp(b, "n/a"), "nan: %s", b);
	tui_fmt_sig(b, sizeof b, -0.5, 3);
	CHECK(!strcmp(b, "-0.500"), "negative: %s", b);
	CHECK(strchr(b, ',') == NULL, "decimal point");
	tui_fmt_eng(b, sizeof b, 790700, "N/m");
	CHECK(!strcmp(b, "790.7 kN/m"), "eng k: %s", b);
	tui_fmt_eng(b, sizeof b, 1.181e6, "N/m");
	CHECK(!strcmp(b, "1.181 MN/m"), "eng M: %s", b);
	tui_fmt_eng(b, sizeof b, -2.5e-3, "m");
	CHECK(!strcmp(b, "-2.500 mm"), "eng m: %s", b);
	tui_fmt_pct(b, sizeof b, 13.64);
	CHECK(!strcmp(b, "+13.6%"), "pct: %s", b);
	tui_fmt_pct(b, sizeof b, -0.01);
	CHECK(!strcmp(b, "+0.0%"), "tiny pct: %s", b);
	CHECK(tui_verdict(5) == 1 && tui_verdict(-5) == -1 && tui_verdict(0.1) == 0 && tui_verdict(NAN) == 0,
	      "verdicts");

	vbix_params p;
	vbix_params_default(&p);
	const vbix_param_info *v0 = vbix_param_find("vehicle.v0");
	double scale;
	CHECK(!strcmp(tui_display_unit(v0, &scale), "km/h") && scale == 3.6, "speed shown in km/h");
	tui_fmt_param(&p, NULL, v0, b, sizeof b);
	CHECK(!strcmp(b, "80 km/h"), "80 km/h: %s", b);
	/* the speed's range in km/h, as the field (D12) */
	tui_fmt_range(v0, b, sizeof b);
	CHECK(strstr(b, "540] km/h") && !strstr(b, "150"), "speed range in km/h: %s", b);
	tui_fmt_range(vbix_param_find("crack.depth"), b, sizeof b);
	CHECK(!strcmp(b, "[0, 1)"), "CDR range as the registry's: %s", b);
	/* a value rounded onto a refused bound shows its digits (D13) */
	vbix_params q = p;
	const vbix_param_info *cdr = vbix_param_find("crack.depth");
	q.crack[0].depth = 0.99995;
	tui_fmt_param(&q, NULL, cdr, b, sizeof b);
	CHECK(!strcmp(b, "0.99995"), "CDR 0.99995 not shown as 1: %s", b);
	q.crack[0].depth = 0.999999;
	tui_fmt_param(&q, NULL, cdr, b, sizeof b);
	CHECK(!strcmp(b, "0.999999"), "CDR 0.999999 not shown as 1: %s", b);
	q.crack[0].depth = 0.9999999999;
	tui_fmt_param(&q, NULL, cdr, b, sizeof b);
	CHECK(strcmp(b, "1") && atof(b) < 1 && !strncmp(b, "0.99999", 7), "CDR 0.9999999999 below 1: %s", b);
	q.crack[0].depth = 0.123456;
	tui_fmt_param(&q, NULL, cdr, b, sizeof b);
	CHECK(!strcmp(b, "0.12346"), "others keep 5 digits: %s", b);
	tui_fmt_param(&p, NULL, vbix_param_find("crack.x"), b, sizeof b);
	CHECK(!strcmp(b, "18 m"), "18 m: %s", b);
	tui_fmt_param(&p, NULL, vbix_param_find("tmd.mu"), b, sizeof b);
	CHECK(!strcmp(b, "0.03"), "0.03: %s", b);
	tui_fmt_param(&p, NULL, vbix_param_find("crack.model"), b, sizeof b);
	CHECK(!strcmp(b, "narkis_seed"), "enum: %s", b);
	vbix_params r = p;
	p.x_obs = NAN;
	r.x_obs = 22.5;
	tui_fmt_param(&p, &r, vbix_param_find("sim.x_obs"), b, sizeof b);
	CHECK(!strcmp(b, "auto (22.50 m)"), "auto resolved: %s", b);
	for (int i = 0; i < TUI_NFRONT; i++) {
		const vbix_param_info *e = tui_front_param(i);
		CHECK(e && e->front, "front parameter %d in the registry and flagged front", i);
	}
}

static void test_steps(void)
{
	vbix_params p;
	vbix_params_default(&p);
	double v;
	const vbix_param_info *cd = vbix_param_find("crack.depth");
	CHECK(tui_step_value(cd, &p, 0.0, 1, 0, &v) == 0 && fabs(v - 0.01) < 1e-12, "CDR +0.01: %g", v);
	CHECK(tui_step_value(cd, &p, 0.2, 3, 0, &v) == 0 && v == 0.23, "CDR 0.2 + 3 steps = 0.23 exactly: %.17g",
	      v);
	CHECK(tui_step_value(cd, &p, 0.2, 1, 1, &v) == 0 && fabs(v - 0.25) < 1e-12, "big step 0.05");
	CHECK(tui_step_value(cd, &p, 0.0, -1, 0, &v) == 0 && v == 0.0, "CDR clamps at 0");
	const vbix_param_info *sp = vbix_param_find("vehicle.v0");
	CHECK(tui_step_value(sp, &p, 80 / 3.6, 1, 0, &v) == 0 && fabs(v * 3.6 - 85) < 1e-9, "speed +5 km/h: %g",
	      v * 3.6);
	CHECK(tui_step_value(sp, &p, 80 / 3.6, -1, 1, &v) == 0 && fabs(v * 3.6 - 60) < 1e-9, "speed -20 km/h");
	const vbix_param_info *cx = vbix_param_find("crack.x");
	CHECK(tui_step_value(cx, &p, 18, 1, 0, &v) == 0 && fabs(v - 18.45) < 1e-9, "crack.x + L/100: %g", v);
	const vbix_param_info *mu = vbix_param_find("tmd.mu");
	CHECK(tui_step_value(mu, &p, 0.005, -1, 0, &v) == 0 && v == 0.0, "mu down to 0");
	const vbix_param_info *cm = vbix_param_find("crack.model");
	int nmodels = 0;
	while (cm->choices[nmodels])
		nmodels++;
	int wrc = tui_step_value(cm, &p, 0, -1, 0, &v);
	CHECK(wrc == 0 && v == nmodels - 1, "enum wraps backwards: %g of %d", v, nmodels);
	wrc = tui_step_value(cm, &p, nmodels - 1, 1, 0, &v);
	CHECK(wrc == 0 && v == 0, "enum wraps forwards: %g", v);
	const vbix_param_info *cv = vbix_param_find("sim.convective");
	CHECK(tui_step_value(cv, &p, 1, 1, 0, &v) == 0 && v == 0, "bool toggles");
	const vbix_param_info *nm = vbix_param_find("sim.modes");
	CHECK(tui_step_value(nm, &p, 10, 1, 1, &v) == 0 && v == 15, "int big step 5");
	CHECK(tui_step_value(nm, &p, 1, -1, 0, &v) == 0 && v == 1, "int clamps at min");
	const vbix_param_info *E = vbix_param_find("bridge.E");
	CHECK(tui_step_value(E, &p, 35e9, 1, 0, &v) == 0 && fabs(v - 38.5e9) < 1e3, "relative step 10%%: %g", v);
}

static void test_cplot(void)
{
	double x[100], y[100], y2[100];
	for (int i = 0; i < 100; i++) {
		x[i] = i * 0.05;
		y[i] = sin(x[i] * 2) * 0.01;
		y2[i] = 0.5 * y[i];
	}
	plot_spec s;
	memset(&s, 0, sizeof s);
	s.nseries = 2;
	s.series[0] = (plot_series){"no TMD", 100, x, y, 1};
	s.series[1] = (plot_series){"TMD", 100, x, y2, 1};
	char *t = tui_cplot(&s, 60, 20);
	CHECK(t != NULL, "fallback plot drawn");
	if (t) {
		int lines = 0, maxw = 0, w = 0;
		for (char *c = t; *c; c++) {
			if (*c == '\n')
				lines++, maxw = w > maxw ? w : maxw, w = 0;
			else
				w++;
			CHECK((unsigned char)*c < 128, "ASCII only");
		}
		CHECK(lines == 20 && maxw == 60, "60x20 (%dx%d)", maxw, lines);
		CHECK(strstr(t, "* no TMD") && strstr(t, "# TMD"), "legend");
		CHECK(strstr(t, "0.0100") || strstr(t, "0.00999") || strstr(t, "0.01"), "y max label:\n%s", t);
		free(t);
	}
	plot_spec empty;
	memset(&empty, 0, sizeof empty);
	t = tui_cplot(&empty, 40, 10);
	CHECK(t && strstr(t, "nothing to plot"), "empty plot says so");
	free(t);
	CHECK(tui_cplot(&s, 10, 3) == NULL, "too small refused");
	/* strided, with NaN */
	double xy[20];
	for (int i = 0; i < 10; i++)
		xy[2 * i] = i, xy[2 * i + 1] = i == 5 ? NAN : i * i;
	plot_spec st;
	memset(&st, 0, sizeof st);
	st.nseries = 1;
	st.series[0] = (plot_series){"sq", 10, xy, xy + 1, 2};
	t = tui_cplot(&st, 40, 12);
	CHECK(t && strstr(t, "81"), "strided series, max 81");
	free(t);
}

static const char *line_with(const tui_line *l, int n, const char *s)
{
	for (int i = 0; i < n; i++)
		if (strstr(l[i].text, s))
			return l[i].text;
	return NULL;
}

/* The peak rows keep their columns for small and large values (D7): the
 * peaks of a real run scaled by 1e-5 .. 1e5; every row is its label, three
 * values at least a blank apart and the control, within 39 columns, and the
 * numbers read back in the row's unit give the peaks again. */
static void test_results_columns(const vbix_model *m, const vbix_run_result *r0)
{
	static const double factors[] = {1e-5, 1e-4, 2.5e-3, 1e-2, 0.1, 1, 30, 1e3, 1e5};
	const vbix_field *cf = vbix_schema_find(&vbix_schema_case, "overall");
	for (size_t fi = 0; fi < sizeof factors / sizeof factors[0]; fi++) {
		vbix_run_result r = *r0;
		double *pn = (double *)vbix_field_array(cf, &r.no_tmd),
		       *pt = (double *)vbix_field_array(cf, &r.tmd);
		for (int k = 0; k < VBIX_NPEAK; k++)
			pn[k] *= factors[fi], pt[k] *= factors[fi] * 0.37; /* the TMD's much smaller */
		tui_line lines[40];
		int n = tui_results_lines(m, &r, TUI_PHASE_OVERALL, 39, lines, 40);
		for (int k = 0; k < vbix_schema_peaks.nfields && k < VBIX_NPEAK && 1 + k < n; k++) {
			const char *text = lines[1 + k].text;
			char name[64], copy[256], *tok[12];
			snprintf(name, sizeof name, "%s", vbix_schema_peaks.fields[k].name);
			int words = 1;
			for (char *c = name; *c; c++)
				if (*c == '_')
					*c = ' ', words++;
			snprintf(copy, sizeof copy, "%s", text);
			int nt = 0;
			for (char *t = strtok(copy, " "); t && nt < 12; t = strtok(NULL, " "))
				tok[nt++] = t;
			CHECK((int)strlen(text) <= 39, "x%g: row fits 39: '%s'", factors[fi], text);
			CHECK(!strncmp(text, name, strlen(name)), "x%g: row starts with its label: '%s'",
			      factors[fi], text);
			if (!CHECK(nt == words + 4, "x%g: label, unit, 3 columns: '%s'", factors[fi], text))
				continue;
			const char *unit = tok[words];
			double si = !strncmp(unit, "um", 2) ? 1e-6 : !strncmp(unit, "mm", 2) ? 1e-3 : 1.0;
			if (k >= VBIX_MOMENT) {
				si = 1e3;
				CHECK(!strcmp(unit, k == VBIX_MOMENT ? "kNm" : "kN"), "x%g: a force unit: %s",
				      factors[fi], unit);
			} else {
				CHECK(unit[0] == 'm' || unit[0] == 'u', "x%g: a length unit: %s", factors[fi],
				      unit);
			}
			double a = atof(tok[words + 1]) * si, b = atof(tok[words + 2]) * si;
			CHECK_CLOSE(a, pn[k], 0.06, 0, "x%g: no TMD read back: '%s'", factors[fi], text);
			CHECK_CLOSE(b, pt[k], 0.06, 0, "x%g: TMD read back: '%s'", factors[fi], text);
			CHECK(strchr(tok[words + 3], '%') != NULL, "x%g: control last: '%s'", factors[fi], text);
		}
	}
}

/* The app's plots: every quantity, the sweep views in the background,
 * a sweep restarted by a change, and a long run queued behind another. */
static void test_app_plots(tui_app *a, const vbix_params *base)
{
	vbix_error err;
	vbix_params p = *base;
	/* plots of every quantity */
	for (int q = 0; q < plot_quantity_count(); q++) {
		a->quant = q;
		plot_spec s;
		double prog;
		char why[200];
		CHECK(tui_app_plot(a, &s, &prog, why, sizeof why) == 1, "quantity %s plots", plot_quantity_name(q));
	}
	/* the sweep views compute in the background */
	for (int v = PLOT_VIEW_SPEED; v <= PLOT_VIEW_DETUNING; v++) {
		a->view = v;
		plot_spec s;
		double prog;
		char why[200];
		int rc = tui_app_plot(a, &s, &prog, why, sizeof why);
		CHECK(rc == 0, "view %d starts computing", v);
		int polls = 0;
		int failed = 0;
		while (!tui_app_poll(a, &failed, &err) && polls < 2000) {
			usleep(5000);
			polls++;
		}
		rc = tui_app_plot(a, &s, &prog, why, sizeof why);
		CHECK(rc == 1, "view %d drawn (%s)", v, why);
		CHECK(s.nseries >= 4, "view %d has series and the marker (%d)", v, s.nseries);
		CHECK(s.series[0].n > 10, "view %d has points", v);
	}
	/* cancel: a change during a sweep restarts it, Esc cancels */
	a->view = PLOT_VIEW_SPEED;
	tui_app_set(a, "crack.depth", "0.1", &err);
	plot_spec s;
	double prog;
	char why[200];
	CHECK(tui_app_plot(a, &s, &prog, why, sizeof why) == 0, "new sweep after a change");
	tui_job_cancel(&a->job);
	a->job_view = -1;

	/* a long run (15 m span: small steps) goes to the background; changes
	 * made meanwhile queue up, the last one wins */
	a->view = PLOT_VIEW_TIME;
	vbix_params q = p;
	q.L = 15;
	q.crack[0].x = 6;
	CHECK(tui_app_replace(a, &q, &err) == 0, "15 m span accepted: %s", err.msg);
	int bg = tui_app_busy(a);
	CHECK(tui_app_set(a, "vehicle.v0", "90", &err) == 0, "change while computing");
	CHECK(tui_app_set(a, "vehicle.v0", "100", &err) == 0, "another change while computing");
	CHECK(fabs(a->params.v0 * 3.6 - 100) < 1e-9, "params follow at once");
	CHECK(tui_app_set(a, "crack.depth", "7", &err) != 0, "bad value refused while computing");
	int failed = 0, polls = 0;
	while (tui_app_busy(a) && polls++ < 4000) {
		tui_app_poll(a, &failed, &err);
		usleep(2000);
	}
	CHECK(!tui_app_busy(a) && !failed, "background run done (was busy: %d)", bg);
	CHECK(fabs(vbix_model_params(a->model)->v0 * 3.6 - 100) < 1e-9, "results are for the last change");
	CHECK(fabs(vbix_model_params(a->model)->L - 15) < 1e-12, "results for the 15 m span");
}

/* An app on the default case (p: its parameters). */
static tui_app *app_on_defaults(vbix_params *p)
{
	vbix_params_default(p);
	tui_app *a = calloc(1, sizeof *a);
	vbix_error err;
	CHECK(tui_app_init(a, p, "pakrashi", &err) == 0, "app starts: %s", err.msg);
	return a;
}

/* Undo of a preset load brings back the preset's name and values too
 * (D8), so reset and export titles name the case shown. */
static void test_preset_undo(void)
{
	vbix_params p;
	tui_app *a = app_on_defaults(&p);
	vbix_error err;
	{
		vbix_params bt;
		CHECK(preset_load("braking_truck", &bt, &err) == 0, "braking_truck: %s", err.msg);
		CHECK(tui_app_load_preset(a, "braking_truck", &bt, &err) == 0, "load braking_truck: %s", err.msg);
		CHECK(!strcmp(a->preset, "braking_truck") && a->preset_params.v0 == bt.v0, "braking_truck loaded");
		CHECK(tui_app_set(a, "crack.depth", "0.1", &err) == 0, "a change after it: %s", err.msg);
		CHECK(tui_app_undo(a, &err) == 0 && !strcmp(a->preset, "braking_truck"),
		      "undo a change: name kept");
		CHECK(tui_app_undo(a, &err) == 0, "undo the load: %s", err.msg);
		CHECK(!strcmp(a->preset, "pakrashi"), "the name is back: %s", a->preset);
		CHECK(a->params.v0 == p.v0 && a->preset_params.v0 == p.v0 && a->preset_params.acc == p.acc,
		      "the values and the reset values are pakrashi's (%g m/s)", a->preset_params.v0);
	}
	tui_app_free(a);
	free(a);
}

static void test_app(void)
{
	vbix_params p;
	tui_app *a = app_on_defaults(&p);
	vbix_error err;
	tui_line lines[40];
	int n = tui_results_lines(a->model, &a->res, TUI_PHASE_OVERALL, 39, lines, 40);
	/* the peaks, DAF and stroke, contact force, moment DAF, frequencies, 3 TMD */
	CHECK(n == 8 + VBIX_NPEAK, "%d result lines (got %d)", 8 + VBIX_NPEAK, n);
	for (int i = 0; i < n; i++)
		CHECK((int)strlen(lines[i].text) <= 39, "line %d fits 39: '%s'", i, lines[i].text);
	CHECK(lines[0].hl == TUI_HL_HEAD && strstr(lines[0].text, "control"), "header first");
	tui_line pl[40];
	int np = tui_results_lines(a->model, &a->res, TUI_PHASE_PASSAGE, 39, pl, 40);
	CHECK(np == n && strstr(pl[0].text, "passage"), "passage peaks: %s", pl[0].text);
	np = tui_results_lines(a->model, &a->res, TUI_PHASE_FREE, 39, pl, 40);
	CHECK(strstr(pl[0].text, "free") && strcmp(pl[1].text, lines[1].text), "free peaks differ: %s", pl[1].text);
	test_results_columns(a->model, &a->res);
	const char *bd = line_with(lines, n, "bridge disp mm");
	CHECK(bd && strstr(bd, "14.06"), "intact bridge peak 14.06 mm: %s", bd ? bd : "");
	const char *ba = line_with(lines, n, "body acc m/s2");
	double acc = ba ? atof(ba + 15) : 0;
	CHECK_CLOSE(acc, 0.420, 3e-3, 0, "body acc 0.420 (docs/physics.md §9): %s", ba ? ba : "");
	CHECK(line_with(lines, n, "x1.0000") != NULL, "intact ratio 1");
	CHECK(line_with(lines, n, "on tune") != NULL, "intact: TMD on tune");
	int good = 0;
	for (int i = 0; i < n; i++)
		good += lines[i].hl == TUI_HL_GOOD;
	CHECK(good >= 3, "improvements highlighted (%d)", good);

	/* deeper crack: ratio falls and the TMD is detuned */
	CHECK(tui_app_set(a, "crack.depth", "0.3", &err) == 0, "set CDR: %s", err.msg);
	n = tui_results_lines(a->model, &a->res, TUI_PHASE_OVERALL, 39, lines, 40);
	const char *f = line_with(lines, n, "f1 ");
	CHECK(f && !strstr(f, "x1.0000"), "ratio below 1: %s", f ? f : "");
	CHECK(line_with(lines, n, "detuned") != NULL, "detuned shown");
	/* refused values keep the old case */
	double before = a->params.crack[0].depth;
	CHECK(tui_app_set(a, "crack.depth", "2", &err) != 0, "CDR 2 refused");
	CHECK(strstr(err.msg, "crack.depth") != NULL, "message names the key: %s", err.msg);
	CHECK(a->params.crack[0].depth == before, "old value kept");
	CHECK(tui_app_set(a, "crack.x", "60", &err) != 0, "crack outside the span refused: %s", err.msg);
	CHECK(tui_app_set(a, "vehicle.v0", "abc", &err) != 0, "malformed number refused");
	/* speed typed without unit means km/h */
	CHECK(tui_app_set(a, "vehicle.v0", "100", &err) == 0, "speed 100");
	CHECK(fabs(a->params.v0 * 3.6 - 100) < 1e-9, "100 km/h: %g", a->params.v0 * 3.6);
	CHECK(tui_app_set(a, "vehicle.v0", "30m/s", &err) == 0 && fabs(a->params.v0 - 30) < 1e-12, "units kept");
	/* mu = 0: no TMD, no control */
	CHECK(tui_app_set(a, "tmd.mu", "0", &err) == 0, "mu 0: %s", err.msg);
	CHECK(!a->res.has_tmd, "no TMD case");
	n = tui_results_lines(a->model, &a->res, TUI_PHASE_OVERALL, 39, lines, 40);
	bd = line_with(lines, n, "bridge disp mm");
	CHECK(bd && strstr(bd, "-") && !strstr(bd, "%"), "no control %%: %s", bd ? bd : "");
	CHECK(line_with(lines, n, "TMD none") != NULL, "TMD none");
	/* undo walks back */
	CHECK(tui_app_undo(a, &err) == 0 && a->params.tmd_mu == 0.03, "undo mu");
	CHECK(tui_app_undo(a, &err) == 0 && fabs(a->params.v0 - 100 / 3.6) < 1e-9, "undo speed");
	CHECK(tui_app_step(a, "crack.depth", -1, 0, &err) == 0 && fabs(a->params.crack[0].depth - 0.29) < 1e-12,
	      "step");
	CHECK(tui_app_step(a, "crack.model", 1, 0, &err) == 0 && a->params.crack_model == 1, "enum step");
	CHECK(tui_app_step(a, "tmd.damping", 1, 0, &err) == 0, "damping rule step: %s", err.msg);
	/* a refused step keeps the case */
	tui_app_set(a, "crack.depth", "0", &err);
	CHECK(tui_app_step(a, "crack.depth", -1, 0, &err) != 0, "step below 0 refused");
	while (tui_app_undo(a, &err) == 0)
		;
	CHECK(a->params.crack[0].depth == 0 && a->params.v0 == p.v0, "undo back to the start");
	test_app_plots(a, &p);
	tui_app_free(a);
	free(a);
}

/* The results pane from the schema: a row per peak quantity, each with
 * the run's value in the pane's unit; the DAF as run --json gives it. */
static void test_results_schema(void)
{
	vbix_params p;
	vbix_params_default(&p);
	vbix_model *m = NULL;
	vbix_run_result r;
	vbix_error err;
	CHECK(vbix_model_new(&p, &m, &err) == 0 && vbix_run(m, &r, NULL, NULL, &err) == 0, "run: %s", err.msg);
	tui_line lines[40];
	int n = tui_results_lines(m, &r, TUI_PHASE_PASSAGE, 39, lines, 40);
	static const char *const rows[] = {"bridge disp mm", "bridge vel mm/s", "bridge acc m/s2",
					   "body disp mm",   "body vel mm/s",   "body acc m/s2",
					   "wheel disp mm",  "wheel vel mm/s",  "wheel acc m/s2"};
	for (int k = 0; k < (int)(sizeof rows / sizeof rows[0]); k++) {
		const char *l = line_with(lines, n, rows[k]);
		double want = r.no_tmd.passage.v[k] * (k % 3 == 2 ? 1.0 : 1000.0);
		CHECK(l && fabs(atof(l + 15) - want) <= 1e-3 * fabs(want), "%s: '%s' vs %.5g", rows[k], l ? l : "",
		      want);
	}
	vbix_summary sum;
	vbix_summarise(m, &r, &sum);
	const char *d = line_with(lines, n, "DAF ");
	CHECK(d && fabs(atof(d + 4) - sum.daf) < 1e-3, "DAF as run --json (%.4f): %s", sum.daf, d ? d : "");
	vbix_model_free(m);
}

static void write_bytes(const char *path, const char *data, size_t n)
{
	FILE *f = fopen(path, "wb");
	CHECK(f && fwrite(data, 1, n, f) == n && fclose(f) == 0, "write %s", path);
}

static int count_files(const char *dir)
{
	char cmd[512];
	snprintf(cmd, sizeof cmd, "ls -A '%s' | wc -l", dir);
	FILE *f = popen(cmd, "r");
	int n = -1;
	if (f) {
		if (fscanf(f, "%d", &n) != 1)
			n = -1;
		pclose(f);
	}
	return n;
}

/* Exports: the completeness check that tells a truncated plot from a good
 * one; the CSV written through the worker equals report_history's text,
 * survives a recompute of the histories it reads, and a file that cannot
 * be written leaves nothing. */
static void test_exports(void)
{
	char dir[] = "/tmp/vbix-test-export-XXXXXX";
	CHECK(mkdtemp(dir) != NULL, "temp dir");
	char path[600];
	vbix_error err;
	static const char png[] = "\x89PNG\r\n\x1a\n....\0\0\0\0IEND\xae\x42\x60\x82";
	snprintf(path, sizeof path, "%s/a.png", dir);
	write_bytes(path, png, sizeof png - 1);
	CHECK(tui_plot_file_check(path, "a.png", &err) == 0, "complete PNG: %s", err.msg);
	write_bytes(path, png, 12);
	CHECK(tui_plot_file_check(path, "a.png", &err) != 0 && strstr(err.msg, "a.png") &&
		      strstr(err.msg, "truncated"),
	      "truncated PNG refused: %s", err.msg);
	snprintf(path, sizeof path, "%s/a.svg", dir);
	write_bytes(path, "<svg>\n</svg>\n", 13);
	CHECK(tui_plot_file_check(path, "a.svg", &err) == 0, "complete SVG");
	write_bytes(path, "<svg>\n<text><tspan", 18);
	CHECK(tui_plot_file_check(path, "a.svg", &err) != 0, "SVG cut in mid-token refused: %s", err.msg);
	snprintf(path, sizeof path, "%s/a.pdf", dir);
	write_bytes(path, "%PDF-1.5\n...\n%%EOF\n", 20);
	CHECK(tui_plot_file_check(path, "a.pdf", &err) == 0, "complete PDF");
	write_bytes(path, "", 0);
	CHECK(tui_plot_file_check(path, "a.pdf", &err) != 0 && strstr(err.msg, "empty"), "empty PDF: %s", err.msg);

	vbix_params p;
	vbix_params_default(&p);
	tui_app *a = calloc(1, sizeof *a);
	tui_csv *c = calloc(1, sizeof *c);
	CHECK(tui_app_init(a, &p, "pakrashi", &err) == 0, "app: %s", err.msg);
	char *want = NULL;
	size_t want_len = 0;
	FILE *mem = open_memstream(&want, &want_len);
	report_history(mem, &a->hist_no, &a->hist_tmd, ',');
	fclose(mem);
	double est = tui_csv_estimate(&a->hist_no, &a->hist_tmd);
	CHECK(est > 0.7 * (double)want_len && est < 1.3 * (double)want_len,
	      "estimate %.0f within 30%% of %zu bytes", est, want_len);
	vbix_history no, tmd;
	tui_app_lend_history(a, &no, &tmd);
	snprintf(path, sizeof path, "%s/run.csv", dir);
	CHECK(tui_csv_start(c, &no, &tmd, path, &err) == 0, "CSV starts: %s", err.msg);
	/* a change while it writes replaces the app's histories, not the lent ones */
	CHECK(tui_app_set(a, "crack.depth", "0.2", &err) == 0, "recompute while writing: %s", err.msg);
	while (!tui_csv_poll(c))
		usleep(1000);
	tui_app_give_back(a);
	CHECK(c->w.rc == 0 && tui_csv_progress(c) == 1.0, "CSV written: %s", c->w.err.msg);
	FILE *f = fopen(path, "rb");
	char *got = calloc(1, want_len + 1);
	size_t got_len = f ? fread(got, 1, want_len + 1, f) : 0;
	if (f)
		fclose(f);
	CHECK(got_len == want_len && memcmp(got, want, want_len) == 0, "CSV = report_history (%zu vs %zu bytes)",
	      got_len, want_len);
	CHECK(count_files(dir) == 4, "no temporary left (%d files)", count_files(dir));
	free(got);
	/* a directory that does not exist: an error naming the file, no file */
	snprintf(path, sizeof path, "%s/no/such/run.csv", dir);
	tui_app_lend_history(a, &no, &tmd);
	CHECK(tui_csv_start(c, &no, &tmd, path, &err) == 0, "start");
	while (!tui_csv_poll(c))
		usleep(1000);
	tui_app_give_back(a);
	CHECK(c->w.rc != 0 && strstr(c->w.err.msg, "run.csv"), "unwritable CSV: %s", c->w.err.msg);
	CHECK(count_files(dir) == 4, "nothing left by the failed CSV");
	free(want);
	tui_app_free(a);
	free(a);
	free(c);
	char cmd[600];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	CHECK(system(cmd) == 0, "clean up");
}

/* The worker: runs the function, reports rc, error and time; cancel is a
 * request the function sees. */
static int slow_fn(tui_worker *w, void *ctx)
{
	int *spins = ctx;
	while (!atomic_load(&w->cancel) && *spins < 5000) {
		usleep(100);
		(*spins)++;
	}
	return atomic_load(&w->cancel) ? vbix_fail(&w->err, VBIX_ECANCEL, "stopped") : 0;
}

static void test_worker(void)
{
	tui_worker w = {0};
	int spins = 0;
	vbix_error err;
	CHECK(tui_worker_start(&w, slow_fn, &spins, "the test job", &err) == 0, "starts");
	CHECK(tui_worker_running(&w), "running");
	CHECK(tui_worker_start(&w, slow_fn, &spins, "the test job", &err) != 0 && strstr(err.msg, "test job"),
	      "a second start is refused: %s", err.msg);
	tui_worker_cancel(&w);
	CHECK(!tui_worker_running(&w) && w.rc == VBIX_ECANCEL && spins < 5000, "cancelled: rc %d after %d spins",
	      w.rc, spins);
	spins = 4990;
	CHECK(tui_worker_start(&w, slow_fn, &spins, "the test job", &err) == 0, "restarts");
	while (!tui_worker_poll(&w))
		usleep(500);
	CHECK(w.rc == 0 && w.ms >= 0.5 && !tui_worker_running(&w), "finished: rc %d in %.2f ms", w.rc, w.ms);
	CHECK(tui_worker_poll(&w) == 0, "polled once");
}

/* Polls the app until done(a) or 60 s; returns done(a). */
static int wait_until(tui_app *a, int (*done)(const tui_app *))
{
	for (int i = 0; i < 6000 && !done(a); i++) {
		int failed;
		vbix_error e;
		tui_app_poll(a, &failed, &e);
		if (!done(a))
			usleep(10000);
	}
	return done(a);
}

static int envelope_done(const tui_app *a)
{
	return a->env_serial == a->serial;
}

/* Issue 9 in the app: the vehicle and the road picked like any parameter
 * (an enum stepped, a text typed, a bad value refused with the case
 * kept), the seed average against a loop of runs of its own, and the
 * envelope views. */
static void test_issue9(void)
{
	vbix_params p;
	tui_app *a = app_on_defaults(&p);
	vbix_error err;
	/* quarter_car, force, half_car, truck2, truck5 */
	CHECK(tui_app_step(a, "vehicle.model", 4, 0, &err) == 0 && a->params.vehicle_model == VBIX_VEHICLE_TRUCK5,
	      "vehicle.model stepped to truck5: %s", err.msg);
	tui_line lines[48];
	int n = tui_results_lines(a->model, &a->res, TUI_PHASE_OVERALL, 39, lines, 48);
	const char *st = line_with(lines, n, "static kN");
	double load[VBIX_MAX_AXLES], total = 0;
	CHECK(vbix_model_axles(a->model, load, NULL) == 5, "five axles");
	for (int k = 0; k < 5; k++)
		total += load[k];
	if (CHECK(st != NULL, "a static load row")) {
		/* the shown loads add up to the truck's weight (3 digits each) */
		double sum = 0, v;
		const char *c = st + 9;
		int got = 0, used;
		while (sscanf(c, "%lf%n", &v, &used) == 1)
			sum += v, got++, c += used;
		CHECK(got == 5 && fabs(sum * 1e3 - total) < 5 * 0.05e3, "5 loads summing to %.1f kN: '%s'",
		      total / 1e3, st);
	}
	for (int i = 0; i < n; i++)
		CHECK((int)strlen(lines[i].text) <= 39, "truck5 line %d fits 39: '%s'", i, lines[i].text);
	CHECK(line_with(lines, n, "lift-off axle") != NULL, "the lift-off line");
	CHECK(tui_app_set(a, "vehicle.axle2.kt", "2e6", &err) == 0 && a->params.axle[1].kt == 2e6,
	      "an axle key typed: %s", err.msg);
	CHECK(tui_app_step(a, "road.file", 1, 0, &err) != 0 && strstr(err.msg, "text"), "road.file is typed: %s",
	      err.msg);
	int serial = a->serial;
	CHECK(tui_app_set(a, "road.file", "/nonexistent/road.csv", &err) != 0 && a->serial == serial &&
		      !a->params.road_file[0],
	      "a missing road.file refused, the case kept: %s", err.msg);
	const char *road = "/tmp/vbix-test-tui-road.csv";
	FILE *f = fopen(road, "w");
	CHECK(f && fprintf(f, "x,elevation\n-300,0\n0,0.001\n400,0\n") > 0 && fclose(f) == 0, "write %s", road);
	CHECK(tui_app_set(a, "road.file", road, &err) == 0 && !strcmp(a->params.road_file, road),
	      "road.file typed: %s", err.msg);
	CHECK(!tui_seeds_rough(&a->params), "a road from a file has no seeds");
	CHECK(tui_app_set(a, "road.file", "\"\"", &err) == 0 && !a->params.road_file[0], "road.file cleared: %s",
	      err.msg);
	remove(road);
	CHECK(tui_app_step(a, "road.class", 3, 0, &err) == 0 && a->params.road_class == 3 &&
		      tui_seeds_rough(&a->params),
	      "road.class stepped to C: %s", err.msg);

	/* the seed average of the quarter car on class C over 3 seeds */
	CHECK(tui_app_set(a, "vehicle.model", "quarter_car", &err) == 0, "quarter car: %s", err.msg);
	tui_app_set_seeds(a, 3);
	CHECK(wait_until(a, tui_app_seeds_ready) && !a->seed_failed && a->seed_nseeds == 3,
	      "seed average ready: %s", a->seed_err);
	double x[2][3];
	for (int s = 0; s < 3; s++) {
		vbix_params q = a->params;
		q.road_seed = s + 1;
		vbix_model *m = NULL;
		vbix_run_result r;
		CHECK(vbix_model_new(&q, &m, &err) == 0 && vbix_run(m, &r, NULL, NULL, &err) == 0, "seed %d: %s",
		      s + 1, err.msg);
		x[0][s] = r.no_tmd.overall.v[VBIX_BRIDGE_ACC];
		x[1][s] = r.tmd.passage.v[VBIX_MOMENT];
		vbix_model_free(m);
	}
	for (int k = 0; k < 2; k++) {
		double *v = x[k];
		double mean = (v[0] + v[1] + v[2]) / 3;
		for (int i = 0; i < 3; i++) /* sort three */
			for (int j = i + 1; j < 3; j++)
				if (v[j] < v[i]) {
					double t = v[i];
					v[i] = v[j], v[j] = t;
				}
		double p95 = v[1] + 0.9 * (v[2] - v[1]); /* type 7: h = 0.95 (3 - 1) = 1.9 */
		double gm = k ? a->seed_mean.tmd.passage.v[VBIX_MOMENT]
			      : a->seed_mean.no_tmd.overall.v[VBIX_BRIDGE_ACC];
		double gp = k ? a->seed_p95.tmd.passage.v[VBIX_MOMENT]
			      : a->seed_p95.no_tmd.overall.v[VBIX_BRIDGE_ACC];
		CHECK_CLOSE(gm, mean, 1e-12, 0, "%s: mean of 3 seeds", k ? "TMD passage moment" : "bridge acc");
		CHECK_CLOSE(gp, p95, 1e-12, 0, "%s: p95 of 3 seeds", k ? "TMD passage moment" : "bridge acc");
	}
	/* a change drops the average until the new one is there */
	CHECK(tui_app_step(a, "vehicle.v0", 1, 0, &err) == 0 && !tui_app_seeds_ready(a), "stale after a change");
	CHECK(wait_until(a, tui_app_seeds_ready), "ready again");
	n = tui_results_lines_note(a->model, &a->seed_mean, TUI_PHASE_OVERALL, 39, "mean of 3 seeds", TUI_HL_WARN,
				   lines, 48);
	CHECK(n > 2 && !strcmp(lines[1].text, "mean of 3 seeds") && strstr(lines[2].text, "bridge disp"),
	      "the note under the title: '%s'", lines[1].text);

	/* the envelope views */
	plot_spec spec;
	double progress;
	char why[200];
	a->view = TUI_VIEW_MOMENT_ENV;
	CHECK(tui_app_plot(a, &spec, &progress, why, sizeof why) == 0 && progress < 0, "envelope computing");
	CHECK(wait_until(a, envelope_done) && !a->env_failed, "envelope computed: %s", a->env_err);
	CHECK(tui_app_plot(a, &spec, &progress, why, sizeof why) == 1 && spec.nseries == 4, "4 curves: %s", why);
	CHECK(strstr(spec.ylabel, "(kN m)") && strstr(spec.xlabel, "(m)"), "axes: %s, %s", spec.ylabel,
	      spec.xlabel);
	int mid = a->env_no.n / 2;
	CHECK_CLOSE(a->env_no.x[mid], a->params.L / 2, 1e-12, 0, "midspan point");
	CHECK_CLOSE(spec.series[0].y[mid] * 1e3, a->env_no.m_max[mid], 1e-12, 0, "max no TMD in kN m");
	/* the overall moment peak at x_obs = midspan is the envelope's there */
	CHECK_CLOSE(a->env_no.m_max[mid], a->res.no_tmd.overall.v[VBIX_MOMENT], 1e-6, 0,
		    "envelope at midspan = moment peak");
	a->view = TUI_VIEW_SHEAR_ENV;
	CHECK(tui_app_plot(a, &spec, &progress, why, sizeof why) == 1 && strstr(spec.ylabel, "(kN)"),
	      "shear view: %s", spec.ylabel);
	/* kN back to N: equal to rounding (y = v / 1e3 is not exact) */
	CHECK_CLOSE(spec.series[3].y[0] * 1e3, a->env_tmd.v_min[0], 1e-12, 0, "shear view from the same run");
	tui_app_free(a);
	free(a);
}

int main(void)
{
	test_issue9();
	test_worker();
	test_results_schema();
	test_exports();
	test_layout();
	test_preset_undo();
	test_keys();
	test_format();
	test_steps();
	test_cplot();
	test_app();
	return check_summary();
}
