/* The explorer's views without a terminal: the crossing's deflection
 * against the run's own displacement at sim.x_obs, the slope jump of a
 * cracked mode against the crack's spring (theta L Phi''), the DA1 answer
 * read for sixel, the explanation picked for each results line, compare's
 * parameter diff. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "compare.h"
#include "crossing.h"
#include "explain.h"
#include "graphics.h"
#include "views.h"

static vbix_model *build(double depth)
{
	vbix_params p;
	vbix_params_default(&p);
	p.crack[0].depth = depth;
	p.t_free = 0.5;
	vbix_model *m = NULL;
	vbix_error err;
	CHECK(vbix_model_new(&p, &m, &err) == 0, "model: %s", err.msg);
	return m;
}

/* The crossing at midspan (point (npts-1)/2) equals bridge_disp of the run
 * at the same times (sim.x_obs is midspan), both cases. */
static void test_crossing(void)
{
	vbix_model *m = build(0.3);
	if (!m)
		return;
	tui_crossing c;
	vbix_error err;
	int rc = tui_crossing_build(&c, m, 200, 41, &err);
	CHECK(rc == 0, "crossing: %s", err.msg);
	vbix_run_result r;
	vbix_history h0, h1;
	rc |= vbix_run(m, &r, &h0, &h1, &err);
	if (rc) {
		vbix_model_free(m);
		return;
	}
	CHECK(c.nframes >= 150 && c.nframes <= 260 && c.has_tmd && c.ncracks == 1, "%d frames", c.nframes);
	int cb = vbix_history_col(&h0, "bridge_disp"), ct = vbix_history_col(&h0, "t");
	double worst = 0, peak = 0;
	for (int k = 0; k < 2; k++) {
		const vbix_history *h = k ? &h1 : &h0;
		size_t r0 = 0;
		for (int f = 0; f < c.nframes; f++) {
			while (r0 + 1 < h->nrows && h->data[r0 * h->ncols + ct] < c.t[f] - 1e-12)
				r0++;
			double want = h->data[r0 * h->ncols + cb], got = c.w[k][(size_t)f * c.npts + 20];
			worst = fmax(worst, fabs(got - want));
			peak = fmax(peak, fabs(want));
		}
	}
	CHECK(peak > 1e-3 && worst < 1e-9 * peak, "crossing at midspan off the run by %.3g m of %.3g", worst, peak);
	CHECK_CLOSE(c.wmax, r.no_tmd.overall.v[VBIX_BRIDGE_DISP] > r.tmd.overall.v[VBIX_BRIDGE_DISP]
				    ? r.no_tmd.overall.v[VBIX_BRIDGE_DISP]
				    : r.tmd.overall.v[VBIX_BRIDGE_DISP],
		    0.25, 0, "largest deflection along the span near the peak at midspan");
	char *txt = tui_crossing_render(&c, c.nframes / 3, 60, 20, "paused");
	CHECK(txt && strstr(txt, "X") && strstr(txt, "M") && strstr(txt, "o") && strstr(txt, "1 row"),
	      "the frame shows the crack, the TMD, an axle and the scale:\n%s", txt ? txt : "");
	free(txt);
	tui_crossing_free(&c);
	vbix_history_free(&h0);
	vbix_history_free(&h1);
	vbix_model_free(m);
}

/* The crack is a rotational spring: Phi'(x+) - Phi'(x-) = theta L Phi''(x). */
static void test_slope_jump(void)
{
	vbix_model *m = build(0.4);
	if (!m)
		return;
	const vbix_params *p = vbix_model_params(m);
	double theta = vbix_crack_theta(p->crack_model, 0.4, p->h, p->L);
	for (int j = 0; j < 3; j++) {
		double d[4], big = 0;
		for (int i = 0; i <= 400; i++) {
			vbix_model_shape(m, j, p->L * i / 400, d);
			big = fmax(big, fabs(d[0]));
		}
		vbix_model_shape(m, j, p->crack[0].x, d);
		double want = fabs(theta * p->L * d[2] / big), got = fabs(tui_mode_slope_jump(m, j, p->crack[0].x));
		CHECK_CLOSE(got, want, 1e-4, 1e-12, "mode %d slope jump", j + 1);
	}
	char *txt = tui_modes_render(m, NULL, 0, 60, 20);
	CHECK(txt && strstr(txt, "slope jump") && strstr(txt, "ratio 0.9"), "modes view:\n%s", txt ? txt : "");
	free(txt);
	vbix_model_free(m);
}

static void test_da1(void)
{
	CHECK(tui_da1_sixel("\033[?62;4;6;22c"), "VT220 with sixel");
	CHECK(tui_da1_sixel("\033[?4c"), "attribute 4 alone");
	CHECK(!tui_da1_sixel("\033[?1;2c"), "VT100 with AVO: no sixel");
	CHECK(!tui_da1_sixel("\033[?62;14;22c"), "14 is not 4");
	CHECK(!tui_da1_sixel(""), "no answer");
	char why[200];
	CHECK(tui_gfx_choose("sixel", 0, why, sizeof why) == TUI_GFX_SIXEL, "forced sixel");
	CHECK(tui_gfx_choose("curses", 0, why, sizeof why) == TUI_GFX_CURSES, "forced curses");
	CHECK(tui_gfx_choose("bogus", 0, why, sizeof why) < 0 && strstr(why, "bogus") && strstr(why, "sixel"),
	      "bad value named: %s", why);
}

static void test_explain(void)
{
	static const struct {
		const char *line, *title;
	} cases[] = {{"DAF 0.9906  max TMD stroke 6.014 mm", "DAF"},
		     {"min contact force 379.3 kN", "contact force"},
		     {"bridge disp mm    14.06   14.10   -0.3%", "peak displacement"},
		     {"control disp % -0.2861 -0.3336    -0.0", "control %"},
		     {"f1 Hz            1.309   1.294   -1.2%", "frequencies"},
		     {"nu 0.9709  zeta 0.1061", "nu (tuning ratio)"},
		     {"tuned to intact beam: detuned +2.3%", "detuning"},
		     {"TMD stroke mm    6.014   6.393   +6.3%", "TMD stroke"}};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const tui_explain_entry *e = tui_explain(cases[i].line);
		CHECK(!strncmp(e->title, cases[i].title, strlen(cases[i].title)), "'%s' explained as '%s'",
		      cases[i].line, e->title);
	}
}

static void test_pin_diff(void)
{
	tui_pin pin = {0};
	vbix_params a, b;
	vbix_params_default(&a);
	b = a;
	b.crack[0].depth = 0.2;
	b.v0 = 25;
	pin.params = a;
	char buf[512];
	int n = tui_pin_diff(&pin, &b, buf, sizeof buf);
	CHECK(n == 2 && strstr(buf, "crack.depth 0 -> 0.2") && strstr(buf, "vehicle.v0"), "%d: %s", n, buf);
	CHECK(tui_pin_diff(&pin, &a, buf, sizeof buf) == 0 && buf[0] == '\0', "same case: no diff");
}

int main(void)
{
	test_crossing();
	test_slope_jump();
	test_da1();
	test_explain();
	test_pin_diff();
	return check_summary(25);
}
