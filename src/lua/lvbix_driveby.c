/* m:driveby{...} and m:frf{...}: drive-by monitoring and the frequency
 * response of a model as Lua tables (SCRIPTING.md). The engine's work is
 * charged to the sandbox's instruction budget. */
#include <math.h>

#include <lauxlib.h>

#include "lvbix.h"

#define VBL_STEP_COST 1.0
#define VBL_FRF_COST 200.0 /* per frequency and case */

static void set_number(lua_State *L, const char *key, double v)
{
	if (isfinite(v)) {
		lua_pushnumber(L, v);
		lua_setfield(L, -2, key);
	}
}

static void push_array(lua_State *L, const double *x, size_t n)
{
	lua_createtable(L, (int)n, 0);
	for (size_t i = 0; i < n; i++) {
		lua_pushnumber(L, x[i]);
		lua_rawseti(L, -2, (lua_Integer)i + 1);
	}
}

static void push_stat(lua_State *L, const vbix_stat *s)
{
	lua_createtable(L, 0, 6);
	vbl_set_stat(L, s);
}

static void push_damage(lua_State *L, const vbix_driveby_damage *d)
{
	lua_createtable(L, 0, 12);
	lua_pushinteger(L, d->nseeds);
	lua_setfield(L, -2, "nseeds");
	set_number(L, "f_intact", d->f_intact);
	set_number(L, "f_cracked", d->f_cracked);
	set_number(L, "modal_shift", d->f_cracked - d->f_intact);
	set_number(L, "rel_shift", d->rel_shift);
	set_number(L, "z", d->z);
	lua_pushboolean(L, d->detectable);
	lua_setfield(L, -2, "detectable");
	push_stat(L, &d->healthy);
	lua_setfield(L, -2, "healthy");
	push_stat(L, &d->damaged);
	lua_setfield(L, -2, "damaged");
	push_stat(L, &d->shift_stat);
	lua_setfield(L, -2, "shift");
	lua_createtable(L, d->nseeds, 0);
	for (int k = 0; k < d->nseeds; k++) {
		lua_createtable(L, 0, 4);
		lua_pushinteger(L, d->seed[k]);
		lua_setfield(L, -2, "seed");
		set_number(L, "f_healthy", d->f_healthy[k]);
		set_number(L, "f_damaged", d->f_damaged[k]);
		set_number(L, "shift", d->shift[k]);
		lua_rawseti(L, -2, k + 1);
	}
	lua_setfield(L, -2, "seeds");
}

/* {{f = Hz, [amp_key] = height}, ...} of the np peaks pk. */
static void push_peaks(lua_State *L, const vbix_peak_found *pk, int np, const char *amp_key)
{
	lua_createtable(L, np, 0);
	for (int i = 0; i < np; i++) {
		lua_createtable(L, 0, 2);
		set_number(L, "f", pk[i].f);
		set_number(L, amp_key, pk[i].amp);
		lua_rawseti(L, -2, i + 1);
	}
}

static void push_driveby(lua_State *L, const vbix_driveby *d, double fmax, int signals)
{
	const vbix_spectrum *s0 = &d->spec[0];
	lua_createtable(L, 0, 8);
	lua_createtable(L, 0, 12);
	lua_pushinteger(L, (lua_Integer)d->n);
	lua_setfield(L, -2, "samples");
	set_number(L, "dt", d->dt);
	set_number(L, "t_start", d->t_start);
	set_number(L, "t_end", d->t_end);
	set_number(L, "duration", s0->duration);
	set_number(L, "speed", d->speed);
	lua_pushstring(L, vbix_window_names[s0->window]);
	lua_setfield(L, -2, "window");
	lua_pushinteger(L, s0->pad);
	lua_setfield(L, -2, "pad");
	lua_pushinteger(L, (lua_Integer)s0->nfft);
	lua_setfield(L, -2, "nfft");
	set_number(L, "df", s0->df);
	set_number(L, "resolution", s0->resolution);
	set_number(L, "contact_error", d->contact_error);
	set_number(L, "contact_peak", d->contact_peak);
	lua_setfield(L, -2, "record");
	lua_createtable(L, 0, 7);
	set_number(L, "vehicle", d->f_vehicle);
	set_number(L, "wheel_hop", d->f_wheel);
	set_number(L, "driving", d->f_drive);
	set_number(L, "bridge", d->f_bridge);
	set_number(L, "bridge_intact", d->f_intact);
	set_number(L, "bridge_minus", d->f_minus);
	set_number(L, "bridge_plus", d->f_plus);
	lua_setfield(L, -2, "expected");
	lua_createtable(L, 0, 5);
	lua_pushstring(L, vbix_driveby_signal_names[d->signal]);
	lua_setfield(L, -2, "signal");
	set_number(L, "f", d->id.f);
	set_number(L, "amp", d->id.amp);
	set_number(L, "f_lo", d->f_lo);
	set_number(L, "f_hi", d->f_hi);
	lua_setfield(L, -2, "identified");
	size_t nb = 0;
	while (nb < s0->nbins && s0->f[nb] <= fmax)
		nb++;
	lua_createtable(L, 0, VBIX_DB_NSIGNAL + 1);
	push_array(L, s0->f, nb);
	lua_setfield(L, -2, "f");
	lua_createtable(L, 0, VBIX_DB_NSIGNAL);
	for (int s = 0; s < VBIX_DB_NSIGNAL; s++) {
		push_array(L, d->spec[s].amp, nb);
		lua_setfield(L, -3, vbix_driveby_signal_names[s]);
		lua_pushstring(L, vbix_driveby_signal_units[s]);
		lua_setfield(L, -2, vbix_driveby_signal_names[s]);
	}
	lua_setfield(L, -2, "units");
	lua_setfield(L, -2, "spectra");
	lua_createtable(L, 0, VBIX_DB_NSIGNAL);
	for (int s = 0; s < VBIX_DB_NSIGNAL; s++) {
		vbix_peak_found pk[8];
		int np = vbix_spectrum_peaks(&d->spec[s], 0, fmax, pk, 8);
		push_peaks(L, pk, np, "amp");
		lua_setfield(L, -2, vbix_driveby_signal_names[s]);
	}
	lua_setfield(L, -2, "peaks");
	if (signals) {
		lua_createtable(L, 0, 8);
		push_array(L, d->t, d->n);
		lua_setfield(L, -2, "t");
		push_array(L, d->x_v, d->n);
		lua_setfield(L, -2, "x_v");
		for (int s = 0; s < VBIX_DB_NSIGNAL; s++) {
			push_array(L, d->sig[s], d->n);
			lua_setfield(L, -2, vbix_driveby_signal_names[s]);
		}
		push_array(L, d->w_c, d->n);
		lua_setfield(L, -2, "w_c");
		push_array(L, d->r_c, d->n);
		lua_setfield(L, -2, "r_c");
		lua_setfield(L, -2, "signals");
	}
}

/* Steps of one passage of m (without the free phase). */
static double passage_steps(const vbix_model *m)
{
	double dt = vbix_model_dt(m), t = vbix_model_kinematics(m)->t_end;
	return dt > 0 && isfinite(t) ? t / dt + 1.0 : 1.0;
}

/* The model at 1 of m:driveby / m:frf, with the options at 2 (an empty
 * table when none are given); stops there in describe mode. */
static vbl_model *check_args(lua_State *L)
{
	vbl_model *lm = vbl_check_model(L, 1);
	vbl_check_opts(L, 2);
	vbl_guard(L, vbl_ctx_of(L));
	if (lua_isnoneornil(L, 2)) {
		lua_settop(L, 1);
		lua_newtable(L);
	}
	return lm;
}

/* m:driveby{window, pad, signal, band = {lo, hi}, tmd, seeds, jobs, fmax, signals} */
int vbl_driveby(lua_State *L)
{
	const char *fn = "driveby";
	vbl_model *lm = check_args(L);
	vbix_driveby_opts o;
	vbix_driveby_opts_default(&o);
	o.spectrum.window = vbl_opt_choice(L, 2, "window", vbix_window_names, o.spectrum.window, fn);
	o.spectrum.pad = (int)vbl_opt_int(L, 2, "pad", o.spectrum.pad, 1, 64, fn);
	o.signal = vbl_opt_choice(L, 2, "signal", vbix_driveby_signal_names, o.signal, fn);
	o.with_tmd = vbl_opt_bool(L, 2, "tmd", 0);
	int seeds = (int)vbl_opt_int(L, 2, "seeds", 1, 1, 10000, fn);
	int jobs = (int)vbl_opt_int(L, 2, "jobs", 0, 0, 256, fn);
	int signals = vbl_opt_bool(L, 2, "signals", 0);
	lua_getfield(L, 2, "band");
	if (!lua_isnil(L, -1)) {
		luaL_argexpected(L, lua_istable(L, -1), 2, "band = {lo, hi} (Hz)");
		lua_rawgeti(L, -1, 1);
		lua_rawgeti(L, -2, 2);
		int ok1 = 0, ok2 = 0;
		o.f_lo = lua_tonumberx(L, -2, &ok1);
		o.f_hi = lua_tonumberx(L, -1, &ok2);
		if (!ok1 || !ok2)
			luaL_error(L, "%s: option 'band' must be {lo, hi} in Hz", fn);
		lua_pop(L, 2);
	}
	lua_pop(L, 1);
	double fmax = vbl_opt_number(L, 2, "fmax", NAN, fn);
	int has_fmax = !isnan(fmax);
	const vbix_model *m = lm->m;
	sandbox_charge(L, VBL_STEP_COST * passage_steps(m) * (1 + 2.0 * seeds), fn);
	vbix_driveby *d = lua_newuserdatauv(L, sizeof *d, 0);
	vbix_driveby_damage dmg;
	vbix_error err;
	vbix_error_clear(&err);
	if (vbix_driveby_run(m, &o, d, &err))
		vbl_engine_error(L, fn, &err);
	if (vbix_driveby_damage_run(m, &o, vbix_model_params(m)->road_seed, seeds, jobs, &dmg, &err)) {
		vbix_driveby_free(d);
		vbl_engine_error(L, fn, &err);
	}
	sandbox_check_abort(L);
	push_driveby(L, d, has_fmax ? fmax : 1.5 * d->f_wheel, signals);
	push_damage(L, &dmg);
	lua_setfield(L, -2, "damage");
	vbix_driveby_damage_free(&dmg);
	vbix_driveby_free(d);
	return 1;
}

/* m:frf{from = 0, to = 3 f1, points = 2001, load = L/2, obs = sim.x_obs} */
int vbl_frf(lua_State *L)
{
	const char *fn = "frf";
	vbl_model *lm = check_args(L);
	const vbix_model *m = lm->m;
	const vbix_params *p = vbix_model_params(m);
	double from = vbl_opt_number(L, 2, "from", 0, fn);
	double to = vbl_opt_number(L, 2, "to", 3 * vbix_model_mode(m, 0)->omega_intact / (2 * M_PI), fn);
	double load = vbl_opt_number(L, 2, "load", p->L / 2, fn), obs = vbl_opt_number(L, 2, "obs", p->x_obs, fn);
	lua_Integer n = vbl_opt_int(L, 2, "points", 2001, 2, VBIX_FRF_MAX_POINTS, fn);
	sandbox_charge(L, VBL_FRF_COST * (double)n * VBIX_FRF_NCASES * vbix_model_nmodes(m), fn);
	vbix_frf_set *s = lua_newuserdatauv(L, sizeof *s, 0);
	vbix_error err;
	vbix_error_clear(&err);
	if (vbix_frf_set_run(m, obs, load, from, to, (size_t)n, s, &err))
		vbl_engine_error(L, fn, &err);
	lua_createtable(L, 0, 4);
	set_number(L, "x_obs", s->x_obs);
	set_number(L, "x_load", s->x_load);
	push_array(L, s->f, s->n);
	lua_setfield(L, -2, "f");
	lua_createtable(L, 0, VBIX_FRF_NCASES);
	for (int c = 0; c < VBIX_FRF_NCASES; c++) {
		if (!s->has[c])
			continue;
		lua_createtable(L, 0, 5);
		set_number(L, "static", s->static_h[c]);
		const char *const names[] = {"receptance", "phase", "accelerance"};
		for (int k = 0; k < 3; k++) {
			lua_createtable(L, (int)s->n, 0);
			for (size_t i = 0; i < s->n; i++) {
				double re = s->h[c][i].re, im = s->h[c][i].im, w = 2 * M_PI * s->f[i];
				double v = k == 0 ? hypot(re, im) : k == 1 ? atan2(im, re) : w * w * hypot(re, im);
				lua_pushnumber(L, v);
				lua_rawseti(L, -2, (lua_Integer)i + 1);
			}
			lua_setfield(L, -2, names[k]);
		}
		push_peaks(L, s->peaks[c], s->npeaks[c], "receptance");
		lua_setfield(L, -2, "peaks");
		lua_setfield(L, -2, vbix_frf_case_names[c]);
	}
	lua_setfield(L, -2, "cases");
	vbix_frf_set_free(s);
	return 1;
}
