/* vbix benchmark: prints the time of a modal analysis, of one passage of the
 * pakrashi case (each case, with the free phase), ns per time step, and the
 * paper's Fig. 8 sweep (CDR 0..0.35 step 0.05 x 40..120 km/h step 2, with and
 * without TMD: 656 runs) on 1 thread and on all cores; then (issue 9) a
 * passage of the five-axle truck (truck5_vbi2d) on a class-C road with the
 * TMD beside the quarter car's (ratio; target under 3x; the model each
 * is built once for both cases, with its road and the vehicle's run-up,
 * timed apart), and a 100-seed
 * Monte Carlo of the paper's case on a class-C road (200 passages) through
 * vbix_sweep on 2 threads (target under 0.5 s). Medians of repeats. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "vbix.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* CPU time of the process, all threads (s). */
static double cpu_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
	qsort(v, n, sizeof *v, cmp);
	return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static vbix_params pakrashi(void)
{
	vbix_params p;
	vbix_params_default(&p);
	p.convective = 0;
	return p;
}

static void die(const vbix_error *err)
{
	fprintf(stderr, "vbix_bench: %s\n", err->msg);
	exit(1);
}

/* Median wall time (s) of one vbix_simulate of m (with_tmd 0/1) over reps
 * repeats of inner passages each; *steps gets the passage's step count. */
static double time_passage(const vbix_params *p, int with_tmd, int reps, long *steps)
{
	vbix_error err;
	vbix_model *m;
	double t[1000];
	if (vbix_model_new(p, &m, &err))
		die(&err);
	long n_passage;
	vbix_model_steps(m, &n_passage, steps);
	for (int r = 0; r < reps; r++) {
		const int inner = 20;
		vbix_case_result res;
		double t0 = now();
		for (int i = 0; i < inner; i++)
			if (vbix_simulate(m, with_tmd, &res, NULL, &err))
				die(&err);
		t[r] = (now() - t0) / inner;
	}
	vbix_model_free(m);
	return median(t, reps);
}

/* The paper's case on a class-C road (seed 1), or the five-axle truck. */
static vbix_params road_case(int truck5)
{
	vbix_error err;
	vbix_params p = pakrashi();
	if (vbix_param_set(&p, "road.class", "C", &err) || vbix_param_set(&p, "road.seed", "1", &err) ||
	    (truck5 && vbix_param_set(&p, "vehicle.model", "truck5", &err)))
		die(&err);
	return p;
}

/* Median wall time (s) of vbix_model_new + vbix_model_free of p: on a
 * rough road that includes the road's realisation and the run-up. */
static double time_model(const vbix_params *p, int reps)
{
	vbix_error err;
	double t[1000];
	for (int r = 0; r < reps; r++) {
		const int inner = 10;
		double t0 = now();
		for (int i = 0; i < inner; i++) {
			vbix_model *m;
			if (vbix_model_new(p, &m, &err))
				die(&err);
			vbix_model_free(m);
		}
		t[r] = (now() - t0) / inner;
	}
	return median(t, reps);
}

/* Issue 9: the truck passage against the quarter car's, and the Monte Carlo. */
static void bench_issue9(int reps)
{
	vbix_error err;
	double t[1000];
	vbix_params qc_smooth = pakrashi(), qc = road_case(0), tr = road_case(1);
	long s_smooth, s_qc, s_tr;
	double t_smooth = time_passage(&qc_smooth, 1, reps, &s_smooth);
	double t_qc = time_passage(&qc, 1, reps, &s_qc);
	double t_tr = time_passage(&tr, 1, reps, &s_tr);
	printf("passage, quarter car TMD, smooth (the paper's case, %ld steps): %7.3f ms\n", s_smooth, 1e3 * t_smooth);
	printf("passage, quarter car TMD, class-C road (%ld steps):            %7.3f ms\n", s_qc, 1e3 * t_qc);
	printf("passage, truck5_vbi2d TMD, class-C road (%ld steps):           %7.3f ms = %.2fx the paper's "
	       "case, %.2fx the quarter car on the same road (target < 3x)\n",
	       s_tr, 1e3 * t_tr, t_tr / t_smooth, t_tr / t_qc);
	/* built once for both cases: the modes, the road and the vehicle's run-up */
	printf("model on the class-C road (modes, road, 100 m run-up): quarter car %.3f ms, truck5_vbi2d %.3f ms\n",
	       1e3 * time_model(&qc, reps), 1e3 * time_model(&tr, reps));

	vbix_sweep_axis seed;
	if (vbix_sweep_axis_parse("road.seed", "1:100:1", qc.L, &seed, &err))
		die(&err);
	int mc_reps = reps < 7 ? reps : 7;
	double cpu[1000];
	for (int r = 0; r < mc_reps; r++) {
		vbix_sweep_row *rows;
		size_t n;
		double c0 = cpu_now(), t0 = now();
		if (vbix_sweep(&qc, &seed, 1, 2, NULL, NULL, &rows, &n, &err))
			die(&err);
		t[r] = now() - t0;
		cpu[r] = cpu_now() - c0;
		for (size_t i = 0; i < n; i++)
			if (rows[i].status != VBIX_OK) {
				fprintf(stderr, "vbix_bench: Monte Carlo row %zu: %s\n", i, rows[i].msg);
				exit(1);
			}
		free(rows);
	}
	/* the CPU time over 2 is the wall time two idle cores would take */
	printf("Monte Carlo, paper's case on class-C roads, %d seeds (with and without TMD = %d passages), 2 "
	       "threads: %7.3f s (target < 0.5 s); CPU %.3f s, / 2 = %.3f s\n",
	       seed.n, 2 * seed.n, median(t, mc_reps), median(cpu, mc_reps), 0.5 * median(cpu, mc_reps));
	vbix_sweep_axis_free(&seed);
}

int main(int argc, char **argv)
{
	int reps = argc > 1 ? atoi(argv[1]) : 9;
	if (reps < 1 || reps > 1000)
		reps = 9;
	vbix_error err;
	double t[1000];

	/* modal analysis, 10 modes, one crack (CDR 0.2 at 18 m) */
	vbix_params p = pakrashi();
	p.crack[0].depth = 0.2;
	for (int r = 0; r < reps; r++) {
		const int inner = 50;
		double t0 = now();
		for (int i = 0; i < inner; i++) {
			vbix_model *m;
			if (vbix_model_new(&p, &m, &err))
				die(&err);
			vbix_model_free(m);
		}
		t[r] = (now() - t0) / inner;
	}
	printf("modal analysis + model (10 modes, 1 crack): %8.1f us\n", 1e6 * median(t, reps));

	/* one passage of the pakrashi case, each case: exact stepping (the
	 * default; targets 0.5 ms with TMD and free phase, 0.25 ms without the
	 * free phase), then Newmark at its own step for comparison */
	const char *const variant[3] = {"free phase incl.", "no free phase", "Newmark, free phase incl."};
	for (int v = 0; v < 3; v++) {
	p = pakrashi();
	if (v == 1)
		p.t_free = 0;
	if (v == 2)
		p.integrator = VBIX_INTEGRATOR_NEWMARK;
	vbix_model *m;
	if (vbix_model_new(&p, &m, &err))
		die(&err);
	long steps, n_passage;
	vbix_model_steps(m, &n_passage, &steps);
	char what[96];
	if (steps > n_passage)
		snprintf(what, sizeof what, "%ld + %ld steps of %.3g + %.3g s", n_passage, steps - n_passage,
			 vbix_model_dt(m), vbix_model_dt_free(m));
	else
		snprintf(what, sizeof what, "%ld steps of %.3g s", steps, vbix_model_dt(m));
	for (int with = 0; with < 2; with++) {
		for (int r = 0; r < reps; r++) {
			const int inner = 20;
			vbix_case_result res;
			double t0 = now();
			for (int i = 0; i < inner; i++)
				if (vbix_simulate(m, with, &res, NULL, &err))
					die(&err);
			t[r] = (now() - t0) / inner;
		}
		double med = median(t, reps);
		printf("passage, pakrashi %-7s (10 modes, %s, %s): %7.3f ms, %6.1f ns/step\n", with ? "TMD" : "no TMD",
		       what, variant[v], 1e3 * med, 1e9 * med / steps);
	}
	vbix_model_free(m);
	}
	p = pakrashi();

	/* Fig. 8 sweep */
	vbix_sweep_axis axes[2];
	if (vbix_sweep_axis_parse("crack.depth", "0:0.35:0.05", p.L, &axes[0], &err) ||
	    vbix_sweep_axis_parse("vehicle.v0", "40:120:2km/h", p.L, &axes[1], &err))
		die(&err);
	long cores = sysconf(_SC_NPROCESSORS_ONLN);
	int jobs_list[2] = {1, (int)(cores > 0 ? cores : 1)};
	int sweep_reps = reps < 5 ? reps : 5;
	for (int k = 0; k < 2; k++) {
		for (int r = 0; r < sweep_reps; r++) {
			vbix_sweep_row *rows;
			size_t n;
			double t0 = now();
			if (vbix_sweep(&p, axes, 2, jobs_list[k], NULL, NULL, &rows, &n, &err))
				die(&err);
			t[r] = now() - t0;
			free(rows);
		}
		printf("Fig. 8 sweep (%d x %d points, with and without TMD = %d runs), %d thread%s: %7.3f s\n",
		       axes[0].n, axes[1].n, 2 * axes[0].n * axes[1].n, jobs_list[k], jobs_list[k] > 1 ? "s" : "",
		       median(t, sweep_reps));
	}
	vbix_sweep_axis_free(&axes[0]);
	vbix_sweep_axis_free(&axes[1]);

	bench_issue9(reps);
	return 0;
}
