/* make bench: the critical-speed solver against the thesis's Newton
 * iteration on 10^6 designs around Table 1. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "td_physics.h"

#define NDESIGN 1000000

static uint64_t rng = 0x9e3779b97f4a7c15ULL;

static double
uniform(void)
{
	/* xorshift64*: fixed seed, so every run solves the same designs. */
	rng ^= rng >> 12;
	rng ^= rng << 25;
	rng ^= rng >> 27;
	return (double)((rng * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}

static double
now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

int
main(void)
{
	/* The inputs only, packed: the benchmark measures the solvers, not
	 * cache misses on the name and description buffers of a design. */
	double (*in)[TD_NPARAM] = malloc(sizeof(*in) * NDESIGN);
	struct td_design d;
	double t0, t_solver, t_newton, sum = 0;
	long newton_fail = 0, newton_negative = 0, disagree = 0, stable = 0;
	long band = 0;

	if (!in)
		return 1;
	td_design_default(&d);
	/* Every input within +-30 % of Table 1; valves 2, 3 or 4. */
	for (int i = 0; i < NDESIGN; i++) {
		for (int p = 0; p < TD_NPARAM; p++)
			in[i][p] = td_params[p].def * (0.7 + 0.6 * uniform());
		in[i][TD_P_LEVEL_VALVES] = 2 + (int)(uniform() * 3) % 3;
	}

	t0 = now();
	for (int i = 0; i < NDESIGN; i++) {
		double roots[4];
		int n;
		memcpy(d.v, in[i], sizeof(d.v));
		n = td_hunting_roots(&d, roots);
		sum += n ? roots[0] : 0;
		stable += n == 0;
		band += n >= 2;
	}
	t_solver = now() - t0;

	t0 = now();
	for (int i = 0; i < NDESIGN; i++) {
		double v;
		memcpy(d.v, in[i], sizeof(d.v));
		if (td_thesis_newton(&d, &v) != 0)
			newton_fail++;
		else if (v < 0)
			newton_negative++;
		sum += v;
	}
	t_newton = now() - t0;

	/* Where the iteration converged to a positive speed, compare. */
	for (int i = 0; i < NDESIGN; i++) {
		double roots[4], v;
		int n;
		memcpy(d.v, in[i], sizeof(d.v));
		n = td_hunting_roots(&d, roots);
		if (td_thesis_newton(&d, &v) == 0 && v > 0 &&
		    (n == 0 || fabs(v - roots[0]) * TD_MPH_PER_INS > 0.001))
			disagree++;
	}

	printf("critical speed, %d designs within +-30%% of Table 1\n", NDESIGN);
	printf("  solver (quartic roots):   %10.0f designs/s  (%.0f ns each)\n",
	    NDESIGN / t_solver, t_solver / NDESIGN * 1e9);
	printf("  thesis Newton iteration:  %10.0f designs/s  (%.0f ns each)\n",
	    NDESIGN / t_newton, t_newton / NDESIGN * 1e9);
	printf("  ratio solver/thesis speed: %.2f\n", t_newton / t_solver);
	printf("  stable at all speeds: %ld; with an unstable speed band: %ld\n",
	    stable, band);
	printf("  thesis iteration gave up: %ld, returned a negative speed: %ld, "
	    "converged elsewhere (> 0.001 mph off): %ld\n",
	    newton_fail, newton_negative, disagree);
	/* Robustness on a wider spread: every input x0.2 to x5 (log-uniform). */
	{
		long wide = 100000, crit = 0, nstable = 0, fail = 0, neg = 0, off = 0;
		for (long i = 0; i < wide; i++) {
			double roots[4], v;
			int n, rc;
			td_design_default(&d);
			for (int p = 0; p < TD_NPARAM; p++)
				d.v[p] *= exp(log(5.0) * (2 * uniform() - 1));
			d.v[TD_P_LEVEL_VALVES] = 3;
			if (!(d.v[TD_P_UNSPRUNG_WEIGHT] < d.v[TD_P_TRUCK_WEIGHT]))
				d.v[TD_P_UNSPRUNG_WEIGHT] = 0.5 * d.v[TD_P_TRUCK_WEIGHT];
			n = td_hunting_roots(&d, roots);
			rc = td_thesis_newton(&d, &v);
			crit += n > 0;
			nstable += n == 0;
			if (rc != 0)
				fail++;
			else if (v < 0)
				neg++;
			else if (n == 0 || fabs(v - roots[0]) * TD_MPH_PER_INS > 0.001)
				off++;
		}
		printf("wider spread, %ld designs with every input x0.2 to x5:\n", wide);
		printf("  solver: %ld critical, %ld stable at all speeds\n", crit, nstable);
		printf("  thesis iteration: gave up %ld, negative speed %ld, "
		    "wrong root or none exists %ld\n", fail, neg, off);
	}
	if (sum == 12345.678)
		printf("\n");
	free(in);
	return 0;
}
