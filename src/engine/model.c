/* Resolving a parameter set into a model: validation, modes, TMD design,
 * kinematics and the time step. */
#include "model_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vbix.h"

/* Steps per period of the highest frequency kept, and the fewest steps in a
 * passage; chosen so that peaks change by < 0.1 % when dt is halved
 * (tests/test_solver.c checks it); 12 steps left bridge accelerations 0.34 % off. */
#define STEPS_PER_PERIOD 32.0
#define MIN_STEPS_PASSAGE 800.0

static int sort_cracks(const vbix_params *p, modes_beam *b)
{
	b->ncracks = 0;
	for (int k = 0; k < VBIX_MAX_CRACKS; k++) {
		if (p->crack[k].depth <= 0)
			continue;
		int i = b->ncracks++;
		double x = p->crack[k].x;
		double th = vbix_crack_theta(p->crack_model, p->crack[k].depth, p->h, p->L);
		while (i > 0 && b->crack_x[i - 1] > x) {
			b->crack_x[i] = b->crack_x[i - 1];
			b->crack_theta[i] = b->crack_theta[i - 1];
			i--;
		}
		b->crack_x[i] = x;
		b->crack_theta[i] = th;
	}
	return b->ncracks;
}

/* omega_j / omega_c of TMD j (1-based) of n with frequencies spread
 * uniformly over beta (Abe & Fujino 1994): 1 + (j - (n + 1)/2) beta/(n - 1);
 * exactly 1 when beta = 0. */
static double spread_factor(double beta, int j, int n)
{
	if (beta == 0 || n < 2)
		return 1.0;
	return 1.0 + (j - (n + 1) / 2.0) * beta / (n - 1);
}

static int design_tmds(vbix_model *m, vbix_error *err)
{
	const vbix_params *p = &m->p;
	const double intact_modal_mass = p->rho * p->A * p->L / 2;
	const double omega_ref = p->tmd_tune_to == VBIX_TUNE_TO_DAMAGED ? m->mode[0].omega
									: m->mode[0].omega_intact;
	const double nu = isnan(p->tmd_nu) ? vbix_tmd_nu(p->tmd_rule, p->tmd_mu, p->zeta) : p->tmd_nu;
	const int n = p->tmd_count;
	const double zeta = p->tmd_damping == VBIX_TMDDAMP_VALUE ? p->tmd_zeta_value
								 : vbix_tmd_zeta(p->tmd_damping, p->tmd_mu);
	m->ntmd = 0;
	for (int i = 0; i < p->tmd_count; i++) {
		double mass = p->tmd[i].mass;
		if (isnan(mass))
			mass = p->tmd_mu * intact_modal_mass / p->tmd_count;
		if (!(mass > 0))
			continue; /* tmd.mu = 0: no TMD */
		vbix_tmd_info *t = &m->tmd[m->ntmd++];
		t->x = p->tmd[i].x;
		t->mass = mass;
		t->mu = mass / intact_modal_mass;
		if (isnan(p->tmd[i].k)) {
			if (!isfinite(nu) || nu <= 0)
				return vbix_fail(err, VBIX_EINPUT,
						 "tmd.rule = %s gives no real tuning ratio for tmd.mu = %g, "
						 "bridge.zeta = %g",
						 vbix_tmd_rule_names[p->tmd_rule], p->tmd_mu, p->zeta);
			t->k = mass * pow(nu * omega_ref * spread_factor(p->tmd_spread, i + 1, n), 2);
		} else {
			t->k = p->tmd[i].k;
		}
		double omega_z = sqrt(t->k / mass);
		/* against the intact beam always: re-tuned, it is the paper's nu_m */
		t->nu = omega_z / m->mode[0].omega_intact;
		t->f_hz = omega_z / (2 * M_PI);
		if (isnan(p->tmd[i].c)) {
			t->zeta = zeta;
			t->c = 2 * zeta * mass * omega_z;
		} else {
			t->c = p->tmd[i].c;
			t->zeta = t->c / (2 * mass * omega_z);
		}
	}
	return VBIX_OK;
}

/* Newmark's relative period error is (omega dt)^2 / 12: over a free phase
 * it accumulates into a phase drift of omega t (omega dt)^2 / 12 in each
 * mode, which matters while the mode has not decayed (docs/physics.md §7.5:
 * +12 % on a free-phase peak of an undamped beam over 20 s). The free phase gets its own step, the passage's or smaller,
 * so that the drift weighted by the amplitude left,
 * omega t (omega dt)^2 / 12 exp(-zeta omega t) for t in [0, t_free], stays
 * below FREE_PHASE_DRIFT rad in every mode kept. */
#define FREE_PHASE_DRIFT 0.05
/* The same bound on the passage: the drift a high mode carries out of an
 * undamped passage shifts the free phase too (+4 % in the case above). The
 * weighted drift of a mode is at most (omega dt)^2 / (12 e zeta) over any
 * length, about 0.04 at 32 steps per period with zeta = 0.03, so the paper's
 * damped passages keep their step; lightly damped ones (zeta = 0.01) get a
 * smaller one. */
#define PASSAGE_DRIFT 0.05
#define MAX_STEPS 5e7

/* The largest step keeping the weighted drift of the modes of m below
 * bound (rad) over a time t_len (s). */
static double drift_dt(const vbix_model *m, double t_len, double bound)
{
	const double zeta = m->p.zeta;
	double dt = INFINITY;
	for (int j = 0; j < m->n; j++) {
		const double omega = m->mode[j].omega;
		double t = zeta > 0 ? fmin(t_len, 1.0 / (zeta * omega)) : t_len;
		double drift_per_dt2 = pow(omega, 3) * t * exp(-zeta * omega * t) / 12.0;
		if (drift_per_dt2 > 0)
			dt = fmin(dt, sqrt(bound / drift_per_dt2));
	}
	return dt;
}

/* The free phase's step: the passage's unless the drift needs a smaller
 * one, then a whole number of steps in t_free within MAX_STEPS. */
static void choose_dt_free(vbix_model *m)
{
	double dt = drift_dt(m, m->kin.t_free, FREE_PHASE_DRIFT);
	m->dt_free = m->dt;
	if (!(dt < m->dt) || !(m->kin.t_free > 0))
		return;
	const double passage_steps = round(m->kin.t_end / m->dt);
	const double room = MAX_STEPS - passage_steps;
	double n_free = ceil(m->kin.t_free / dt * (1 - 1e-12));
	if (n_free > room) {
		n_free = room;
		snprintf(m->warning, sizeof m->warning,
			 "the free phase (%.3g s, lightly damped) would need a step of %.3g s against phase drift; "
			 "with at most %.3g steps it uses %.3g s and its peaks may be off by more than 0.1 %%",
			 m->kin.t_free, dt, MAX_STEPS, m->kin.t_free / n_free);
	}
	if (n_free > m->kin.t_free / m->dt)
		m->dt_free = m->kin.t_free / n_free;
}

/* Exact stepping (docs/physics.md §7.6): the step follows what varies, not
 * the highest mode. LOAD_STEPS per period of the fastest load: the
 * vehicle's highest frequency, a TMD's, the road's n_max v, and the mode
 * shapes under a moving wheel (mode n passes at n v / 2L); and a sampling
 * rate for the peaks, which are values at the samples: the bridge's
 * response, whose modes fall off as 1/j under a moving load, carries modes
 * up to SAMPLE_MODE at the 0.1 % level, or up to the highest mode that
 * decays by less than exp(-SAMPLE_DECAY) over the passage. The passage
 * samples PASSAGE_SAMPLE_STEPS per period of that mode: between samples
 * its peaks are refined on the scheme's own trajectory at the middle of
 * the steps around them (solver_record.c), which samples them as finely
 * as twice the rate would, and 12 keeps the load under the wheel, linear
 * over a step, within 0.1 % of the wheel's peaks. With the convective
 * term the tyre's rate jumps where the wheel crosses a crack, and a jump
 * is sampled to first order only: that passage keeps FREE_SAMPLE_STEPS.
 * The free phase keeps the passage's step where its peaks are refined
 * the same way (a smooth road: solver_free.c), and otherwise samples
 * FREE_SAMPLE_STEPS per period (tests/test_solver.c halves both);
 * MIN_STEPS_PASSAGE_EXACT in the passage. */
#define LOAD_STEPS 32.0
#define PASSAGE_SAMPLE_STEPS 12.0
#define FREE_SAMPLE_STEPS 20.0
#define MIN_STEPS_PASSAGE_EXACT 400.0
#define SAMPLE_MODE 5
/* with the convective term the tyre feels v w', whose modes fall off one
 * power of j slower than w's: the vehicle's accelerations carry higher
 * modes */
#define SAMPLE_MODE_CONVECTIVE 7
#define SAMPLE_DECAY 8.0

/* The frequency (Hz) whose period the samples must resolve (above). */
static double sample_frequency(const vbix_model *m, double passage)
{
	const vbix_params *p = &m->p;
	const int jmin = p->convective ? SAMPLE_MODE_CONVECTIVE : SAMPLE_MODE;
	int js = m->n < jmin ? m->n : jmin;
	while (js < m->n && p->zeta * m->mode[js].omega * passage < SAMPLE_DECAY)
		js++;
	return m->mode[js - 1].f_hz;
}

static double exact_dt(const vbix_model *m, double f_vehicle, double passage)
{
	const vbix_params *p = &m->p;
	const double v_max = fmax(fabs(p->v0), fabs(p->v0 + p->acc * m->kin.t_end));
	double f_load = fmax(f_vehicle, m->n * v_max / (2 * p->L));
	for (int i = 0; i < m->ntmd; i++)
		f_load = fmax(f_load, m->tmd[i].f_hz);
	if (m->road)
		f_load = fmax(f_load, p->road_n_max * v_max);
	const double per_period = p->convective ? FREE_SAMPLE_STEPS : PASSAGE_SAMPLE_STEPS;
	double dt = fmin(1.0 / (LOAD_STEPS * f_load), 1.0 / (per_period * sample_frequency(m, passage)));
	return fmin(dt, passage / MIN_STEPS_PASSAGE_EXACT);
}

/* The exact free phase's step: the passage's, or a whole number of
 * steps in t_free with FREE_SAMPLE_STEPS per period of the sampled mode. */
static void exact_dt_free(vbix_model *m, double passage)
{
	m->dt_free = m->dt;
	const double dt = 1.0 / (FREE_SAMPLE_STEPS * sample_frequency(m, passage));
	if (m->kin.t_free > 0 && dt < m->dt)
		m->dt_free = m->kin.t_free / ceil(m->kin.t_free / dt * (1 - 1e-12));
}

static int choose_dt(vbix_model *m, vbix_error *err)
{
	vbix_params *p = &m->p;
	double f_lo, f_hi;
	vehicle_frequencies(&m->veh, &f_lo, &f_hi);
	double f_max = fmax(m->mode[m->n - 1].f_hz, f_hi);
	double f_dom = fmax(m->mode[0].f_hz, f_hi);
	for (int i = 0; i < m->ntmd; i++) {
		f_max = fmax(f_max, m->tmd[i].f_hz);
		f_dom = fmax(f_dom, m->tmd[i].f_hz);
	}
	if (m->road) {
		/* the road's highest temporal frequency n_max v */
		const double v_max = fmax(p->v0, p->v0 + p->acc * m->kin.t_end);
		f_max = fmax(f_max, p->road_n_max * v_max);
	}
	double passage = m->kin.t_end - m->kin.t_entry;
	const int exact = p->integrator == VBIX_INTEGRATOR_EXACT;
	const double dt_auto = exact ? exact_dt(m, f_hi, passage)
				     : fmin(1.0 / (STEPS_PER_PERIOD * f_max), passage / MIN_STEPS_PASSAGE);
	if (isnan(p->dt)) {
		m->dt = dt_auto;
		if (!exact)
			m->dt = fmin(m->dt, fmax(drift_dt(m, m->kin.t_end, PASSAGE_DRIFT), m->kin.t_total / MAX_STEPS));
	} else {
		m->dt = p->dt;
		/* fewer than 10 steps per period of the first mode, the vehicle or a
		 * TMD: the response itself is not resolved */
		if (m->dt > 0.1 / f_dom)
			return vbix_fail(err, VBIX_EINPUT,
					 "sim.dt = %g s: too large to be accurate; allowed up to %.3g s (10 steps "
					 "per "
					 "period of the %.3g Hz dominant frequency), or auto",
					 m->dt, 0.1 / f_dom, f_dom);
		if (exact && m->dt > 2 * dt_auto)
			snprintf(m->warning, sizeof m->warning,
				 "sim.dt = %g s under-resolves the load or the response sampled at sim.x_obs; "
				 "auto would use %.3g s",
				 m->dt, dt_auto);
		if (!exact && m->dt > 1.0 / (STEPS_PER_PERIOD * f_max))
			snprintf(m->warning, sizeof m->warning,
				 "sim.dt = %g s under-resolves the highest frequency kept (%.4g Hz); auto would "
				 "use %.3g s",
				 m->dt, f_max, dt_auto);
	}
	/* a whole number of steps in the passage, so its peaks end at the exit */
	const int given = !isnan(p->dt);
	m->dt = m->kin.t_end / ceil(m->kin.t_end / m->dt * (1 - 1e-12));
	double steps = m->kin.t_total / m->dt;
	if (!(steps <= MAX_STEPS * (1 + 1e-9))) {
		if (given)
			return vbix_fail(err, VBIX_EINPUT,
					 "sim.dt = %g s with %g s to simulate: %.3g steps, more than %.3g", m->dt,
					 m->kin.t_total, steps, MAX_STEPS);
		return vbix_fail(err, VBIX_EINPUT,
				 "the highest frequency kept (%.3g Hz) needs a step of %.3g s: %.3g steps for %g "
				 "s, more than "
				 "%.3g (fewer sim.modes, or a heavier or more flexible bridge)",
				 f_max, m->dt, steps, m->kin.t_total, MAX_STEPS);
	}
	p->dt = m->dt;
	m->mid_refine = exact && m->dt > (1 + 1e-9) / (FREE_SAMPLE_STEPS * sample_frequency(m, passage));
	/* on a rough road the vehicle's middles would need the road there, which the
	 * free phase's map does not carry (solver_free.c) */
	m->mid_free = m->mid_refine && !m->road;
	if (!given && !exact)
		choose_dt_free(m);
	else if (!given && !m->mid_free)
		exact_dt_free(m, passage);
	else
		m->dt_free = m->dt; /* the user's step, or the passage's refined between samples */
	return VBIX_OK;
}

int model_new_cached(const vbix_params *params, modes_cache *cache, vbix_model **out, vbix_error *err)
{
	*out = NULL;
	int rc = vbix_params_validate(params, err);
	if (rc)
		return rc;
	vbix_model *m = calloc(1, sizeof *m);
	if (!m)
		return vbix_fail(err, VBIX_ENOMEM, "out of memory");
	m->p = *params;
	vbix_params_resolve_positions(&m->p);
	vbix_params *p = &m->p;

	modes_beam beam = {.L = p->L, .EI = p->E * p->I, .m = p->rho * p->A};
	sort_cracks(p, &beam);
	rc = modes_cache_get(cache, &beam, p->modes, &m->md, err);
	if (rc)
		goto fail;
	m->n = p->modes;
	const double c = sqrt(beam.EI / beam.m);
	for (int j = 0; j < m->n; j++) {
		vbix_mode_info *mi = &m->mode[j];
		mi->n = j + 1;
		mi->lambda = modes_lambda(m->md, j);
		mi->omega = modes_omega(m->md, j);
		mi->f_hz = mi->omega / (2 * M_PI);
		mi->omega_intact = pow((j + 1) * M_PI / p->L, 2) * c;
		mi->ratio = mi->omega / mi->omega_intact;
		mi->K = modes_K(m->md, j);
		mi->modal_mass = beam.m * mi->K;
	}
	rc = design_tmds(m, err);
	if (rc)
		goto fail;
	rc = vehicle_build(p, &m->veh, err);
	if (rc)
		goto fail;
	/* the passage ends when the last axle leaves */
	rc = vehicle_kinematics(p->x0, p->v0, p->acc, p->L + m->veh.length, isnan(p->t_free) ? -1.0 : p->t_free,
				&m->kin, err);
	if (rc)
		goto fail;
	p->t_free = m->kin.t_free;
	/* the road under every axle: the last one at the start of the run-up to
	 * axle 1 at the end of the passage, and 1 m more each side (lead: check) */
	rc = model_road_resolve(p, err);
	if (rc == VBIX_OK) {
		const double margin = 1.0 + 0.5 * p->road_patch;
		rc = model_road_build(m, p->x0 - p->road_runup - m->veh.length - margin, m->kin.x_end + margin,
				      err);
	}
	if (rc == VBIX_OK)
		rc = model_runup(m, err);
	if (rc)
		goto fail;
	rc = choose_dt(m, err);
	if (rc)
		goto fail;
	m->static_deflection = m->veh.weight * pow(p->L, 3) / (48 * p->E * p->I);
	*out = m;
	return VBIX_OK;
fail:
	vbix_model_free(m);
	return rc;
}

int vbix_model_new(const vbix_params *params, vbix_model **out, vbix_error *err)
{
	return model_new_cached(params, NULL, out, err);
}

void vbix_model_free(vbix_model *m)
{
	if (!m)
		return;
	modes_free(m->md);
	model_road_free(m);
	free(m);
}

const vbix_params *vbix_model_params(const vbix_model *m)
{
	return &m->p;
}

int vbix_model_nmodes(const vbix_model *m)
{
	return m->n;
}

const vbix_mode_info *vbix_model_mode(const vbix_model *m, int j)
{
	return j >= 0 && j < m->n ? &m->mode[j] : NULL;
}

int vbix_model_ntmd(const vbix_model *m)
{
	return m->ntmd;
}

const vbix_tmd_info *vbix_model_tmd(const vbix_model *m, int i)
{
	return i >= 0 && i < m->ntmd ? &m->tmd[i] : NULL;
}

void vbix_model_shape(const vbix_model *m, int j, double x, double d[4])
{
	modes_eval(m->md, j, x, d);
}

const vbix_kinematics *vbix_model_kinematics(const vbix_model *m)
{
	return &m->kin;
}

double vbix_model_weight(const vbix_model *m)
{
	return m->veh.weight;
}

int vbix_model_axles(const vbix_model *m, double *load, double *d)
{
	for (int a = 0; a < m->veh.naxles; a++) {
		if (load)
			load[a] = m->veh.axle[a].static_load;
		if (d)
			d[a] = m->veh.axle[a].d;
	}
	return m->veh.naxles;
}

double vbix_model_static_deflection(const vbix_model *m)
{
	return m->static_deflection;
}

double vbix_model_dt(const vbix_model *m)
{
	return m->dt;
}

double vbix_model_dt_free(const vbix_model *m)
{
	return m->dt_free;
}

void vbix_model_steps(const vbix_model *m, long *n_passage, long *n_total)
{
	*n_passage = lround(m->kin.t_end / m->dt);
	*n_total = *n_passage + lround(m->kin.t_free / m->dt_free);
}

const char *vbix_model_warning(const vbix_model *m)
{
	return m->warning;
}
