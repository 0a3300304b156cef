/* A resolved vbix case: the parameters checked, the cracked beam's modes
 * computed, the vehicle's kinematics and the TMDs designed. Front-ends build
 * one with vbix_model_new and pass it to vbix_run or vbix_simulate. */
#ifndef VBIX_MODEL_H
#define VBIX_MODEL_H

#include "params.h"
#include "status.h"

typedef struct vbix_model vbix_model;

typedef struct {
	int n;             /* 1-based mode number */
	double omega;      /* rad/s, cracked beam */
	double f_hz;       /* Hz */
	double omega_intact; /* rad/s */
	double ratio;      /* omega / omega_intact */
	double lambda;     /* 1/m, lambda^4 = m omega^2 / (E I) */
	double K;          /* m, integral of Phi^2 over the span */
	double modal_mass; /* kg, rho A K */
} vbix_mode_info;

typedef struct {
	double x;      /* m */
	double mass;   /* kg */
	double k;      /* N/m */
	double c;      /* N s/m */
	double nu;     /* omega_z / omega_1 of the intact beam (tune_to = damaged: the paper's nu_m) */
	double zeta;   /* damping ratio of the TMD */
	double f_hz;   /* Hz, omega_z / 2 pi */
	double mu;     /* mass ratio against the intact modal mass m L / 2 */
} vbix_tmd_info;

typedef struct {
	double t_entry;  /* s, when the front reaches x = 0 (0 if x0 >= 0) */
	double t_exit;   /* s, when it leaves x = L; NaN if it never leaves */
	int stopped;     /* 1 if it stops on the span */
	double t_stop;   /* s, NaN unless stopped */
	double x_end;    /* m, position at the end of the passage (L or stop point) */
	double t_end;    /* s, end of the passage phase (exit or stop) */
	double t_total;  /* s, passage plus free phase */
	double t_free;   /* s, resolved length of the free phase */
} vbix_kinematics;

/* Validates p, computes the modes of the cracked beam and designs the TMDs. */
int vbix_model_new(const vbix_params *p, vbix_model **out, vbix_error *err);

/* Releases a model (NULL is fine). */
void vbix_model_free(vbix_model *m);

/* The parameters with every "auto" value resolved (SI). */
const vbix_params *vbix_model_params(const vbix_model *m);

/* Number of modes kept. */
int vbix_model_nmodes(const vbix_model *m);

/* Mode j (0-based). */
const vbix_mode_info *vbix_model_mode(const vbix_model *m, int j);

/* Number of TMDs (0 when tmd.count = 0 or tmd.mu = 0 with no explicit mass). */
int vbix_model_ntmd(const vbix_model *m);

/* TMD i (0-based). */
const vbix_tmd_info *vbix_model_tmd(const vbix_model *m, int i);

/* Mode shape j (0-based) at x (m): d[0] = Phi, d[1] = Phi' (1/m),
 * d[2] = Phi'' (1/m^2), d[3] = Phi''' (1/m^3), normalised so that the sin
 * coefficient of the left segment is 1. At a crack the left limit is used. */
void vbix_model_shape(const vbix_model *m, int j, double x, double d[4]);

/* The vehicle's passage: entry, exit or stop, free phase. */
const vbix_kinematics *vbix_model_kinematics(const vbix_model *m);

/* Vehicle weight P = (m_b + m_w) g, N (the force for the `force` model). */
double vbix_model_weight(const vbix_model *m);

/* Static midspan deflection of the intact beam under P at midspan,
 * P L^3 / (48 E I), m. */
double vbix_model_static_deflection(const vbix_model *m);

/* Time step used by the integrator, s (resolved from sim.dt). */
double vbix_model_dt(const vbix_model *m);

/* Non-fatal remarks found while building (e.g. a dt that under-resolves the
 * highest mode); empty string if none. */
const char *vbix_model_warning(const vbix_model *m);

#endif
