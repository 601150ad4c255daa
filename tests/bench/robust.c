/* make bench: the cost of load cases and tolerances.
 *
 *   bench-robust cases [N]      recomputes the Table 1 truck's 3 x 3 grid
 *                               (empty, seated, crush; new, part worn,
 *                               worn) N times, as the editor does on every
 *                               keystroke; run under callgrind with
 *                               --toggle-collect='recompute*' it counts the
 *                               instructions of one recompute
 *   bench-robust tolerance [N [THREADS]]
 *                               N samples (default 10^6) of three
 *                               tolerances with their statistics; prints
 *                               the seconds taken (best and median of 5)
 *                               and the threads used
 *   bench-robust sample [N]     the same, once, for callgrind (per
 *                               sample: --toggle-collect='td_tol_run') */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "td_cases.h"
#include "td_tolerance.h"

static double
now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

static long __attribute__((noinline))
recompute(const struct td_design *d, struct td_case_run *run)
{
	if (td_cases_run(d, run) != 0)
		exit(1);
	return run->worst[TD_W_HUNTING_LOW].index;
}

static int
cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

static void
tolerances(struct td_design *d, struct td_tol_spec *s)
{
	char msg[256];

	td_design_default(d);
	td_tol_init(s);
	if (td_tol_arg(s, "vertical_spring_rate=+-10", msg, sizeof(msg)) ||
	    td_tol_arg(s, "car_weight=~5", msg, sizeof(msg)) ||
	    td_tol_arg(s, "lateral_spring_rate=~8", msg, sizeof(msg))) {
		fprintf(stderr, "bench-robust: %s\n", msg);
		exit(1);
	}
}

int
main(int argc, char **argv)
{
	const char *mode = argc > 1 ? argv[1] : "cases";
	long n = argc > 2 ? atol(argv[2]) : 0;

	if (strcmp(mode, "cases") == 0) {
		struct td_design d;
		struct td_case_run run;
		char msg[256];
		long sum = 0;
		td_design_default(&d);
		if (td_cases_arg(&d.cases, "car_weight=71820,85000,98000", TD_UNITS_US,
		    msg, sizeof(msg)) || td_cases_arg(&d.cases,
		    "coning_ratio=0.05,0.15,0.25", TD_UNITS_US, msg, sizeof(msg))) {
			fprintf(stderr, "bench-robust: %s\n", msg);
			return 1;
		}
		td_case_run_init(&run);
		if (n <= 0)
			n = 1000;
		for (long i = 0; i < n; i++) {
			d.v[TD_P_LATERAL_SPRING_RATE] = 2066 + (double)(i % 100);
			sum += recompute(&d, &run);
		}
		printf("recomputes: %ld (%ld cases each)\n", n, run.n);
		td_case_run_free(&run);
		return sum < 0;
	}
	if (strcmp(mode, "tolerance") == 0 || strcmp(mode, "sample") == 0) {
		struct td_design d;
		struct td_tol_spec s;
		struct td_tol_result res;
		int threads = argc > 3 ? atoi(argv[3]) : 0, reps;
		double t[5];
		char msg[256];
		tolerances(&d, &s);
		s.samples = n > 0 ? n : 1000000;
		td_tol_result_init(&res);
		reps = strcmp(mode, "sample") == 0 ? 1 : 5;
		for (int r = 0; r < reps; r++) {
			double t0 = now();
			if (td_tol_run(&d, &s, threads, &res, NULL, NULL, msg,
			    sizeof(msg)) != 0) {
				fprintf(stderr, "bench-robust: %s\n", msg);
				return 1;
			}
			t[r] = now() - t0;
		}
		qsort(t, (size_t)reps, sizeof(t[0]), cmp);
		printf("samples: %ld\nthreads: %s\nbest: %.3f s\nmedian: %.3f s\n",
		    s.samples, threads > 0 ? argv[3] : "all cores", t[0],
		    t[reps / 2]);
		td_tol_result_free(&res);
		return 0;
	}
	fprintf(stderr, "usage: bench-robust cases|tolerance|sample [N [THREADS]]\n");
	return 2;
}
