/* Unit tests of the library: the hunting critical speed, checked by eigenvalues. */
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>
#include <jansson.h>

#include "td_csv.h"
#include "td_num.h"
#include "td_physics.h"
#include "td_poly.h"
#include "td_plot.h"
#include "td_preset.h"
#include "td_report.h"
#include "td_sens.h"
#include "td_solve.h"

#include "helpers.h"
#include "unit.h"

static int
count_unstable(const struct td_design *d, double v, int *pairs)
{
	double complex ev[4];
	int n = 0;
	*pairs = 0;
	assert_int_equal(td_eigenvalues(d, v, ev), 0);
	for (int i = 0; i < 4; i++)
		if (creal(ev[i]) > 0) {
			n++;
			*pairs += cimag(ev[i]) > 0;
		}
	return n;
}

/* The independent check: eigenvalues of the Eq. 19-20 state matrix just
 * below and above the critical speed, over many designs. */
static void
test_eigen_cross_check(void **state)
{
	struct td_design d;
	struct td_results r;
	int pairs, checked = 0;
	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	{
		double complex ev[4];
		assert_int_equal(td_eigenvalues(&d, r.hunting_ins, ev), 0);
		/* onset frequency 1.169 Hz, and w^2 = a1/a3 of Eq. 23 */
		assert_float_equal(fabs(cimag(ev[3])) / (2 * TD_PI), 1.169, 0.0005);
	}
	for (int t = 0; t < 2000; t++) {
		random_design(&d);
		td_compute(&d, &r);
		if (r.hunting_status != TD_HUNT_CRITICAL)
			continue;
		checked++;
		assert_int_equal(count_unstable(&d, r.hunting_ins * 0.999, &pairs), 0);
		assert_int_equal(count_unstable(&d, r.hunting_ins * 1.001, &pairs), 2);
		assert_int_equal(pairs, 1);
		/* and nowhere below: stable at a spread of lower speeds */
		for (double f = 0.05; f < 0.99; f += 0.1)
			assert_int_equal(count_unstable(&d, r.hunting_ins * f, &pairs), 0);
	}
	assert_true(checked > 1900);
}

static void
test_stable_designs(void **state)
{
	struct td_design d;
	struct td_results r;
	int pairs;
	double v;
	(void)state;
	td_design_default(&d);
	d.v[TD_P_LATERAL_DAMPING] = 20000;
	d.v[TD_P_YAW_DAMPING] = 2e7;
	td_compute(&d, &r);
	assert_int_equal(r.hunting_status, TD_HUNT_STABLE);
	/* the thesis's iteration returns a meaningless negative speed here */
	assert_int_equal(td_thesis_newton(&d, &v), 0);
	assert_true(v < 0);
	/* no crossing anywhere from 1 to 500 mph (and far beyond) */
	for (double mph = 1; mph <= 5000; mph *= 1.05)
		assert_int_equal(count_unstable(&d, mph / TD_MPH_PER_INS, &pairs), 0);
	td_design_default(&d);
	d.v[TD_P_CONING_RATIO] = 0;
	td_compute(&d, &r);
	assert_int_equal(r.hunting_status, TD_HUNT_STABLE);
}

/* The solver's root against bisection on P in long double. */
static void
test_root_accuracy(void **state)
{
	(void)state;
	for (int t = 0; t < 500; t++) {
		struct td_design d;
		double c[5], s, roots[4];
		long double lo, hi;
		int n;
		random_design(&d);
		n = td_hunting_roots(&d, roots);
		if (n == 0)
			continue;
		td_hunting_poly(&d, c, &s);
		lo = roots[0] / s * 0.99L;
		hi = roots[0] / s * 1.01L;
		for (int it = 0; it < 200; it++) {
			long double m = (lo + hi) / 2, p = 0;
			for (int k = 4; k >= 0; k--)
				p = p * m + c[k];
			if (p < 0)
				lo = m;
			else
				hi = m;
		}
		assert_true(fabsl(lo * s - roots[0]) <= 1e-9L * roots[0]);
	}
}

/* Extreme but valid designs: finite results or a stated status. */
static void
test_extremes(void **state)
{
	static const double scale[] = { 1e-6, 1e6 };
	(void)state;
	for (int k = 0; k < 2; k++) {
		for (int p = -1; p < TD_NPARAM; p++) {
			struct td_design d;
			struct td_results r;
			char msg[256];
			td_design_default(&d);
			if (p == TD_P_LEVEL_VALVES)
				continue;
			for (int i = 0; i < TD_NPARAM; i++)
				if ((p < 0 || i == p) && i != TD_P_LEVEL_VALVES)
					d.v[i] *= scale[k];
			if (td_design_check(&d, msg, sizeof(msg)) != 0)
				continue; /* e.g. unsprung above truck weight */
			td_compute(&d, &r);
			assert_true(isfinite(r.vertical_hz) && r.vertical_hz > 0);
			assert_true(isfinite(r.roll_center_in));
			if (r.roll_status == TD_ROLL_OK)
				assert_true(isfinite(r.roll_hz) && r.roll_hz > 0);
			if (r.hunting_status == TD_HUNT_CRITICAL)
				assert_true(isfinite(r.hunting_mph) && r.hunting_mph > 0);
		}
	}
	{
		struct td_design d;
		struct td_results r;
		td_design_default(&d);
		d.v[TD_P_CONING_RATIO] = 0;
		d.v[TD_P_LATERAL_DAMPING] = 0;
		d.v[TD_P_YAW_DAMPING] = 0;
		d.v[TD_P_YAW_SPRING_RATE] = 0;
		d.v[TD_P_TRUCK_WEIGHT] = d.v[TD_P_UNSPRUNG_WEIGHT] + 1;
		td_compute(&d, &r);
		assert_int_equal(r.hunting_status, TD_HUNT_STABLE);
		d.v[TD_P_CONING_RATIO] = 0.05;
		td_compute(&d, &r);
		if (r.hunting_status == TD_HUNT_CRITICAL)
			assert_true(isfinite(r.hunting_mph) && r.hunting_mph > 0);
	}
}

static const struct CMUnitTest tests[] = {
	cmocka_unit_test(test_eigen_cross_check),
	cmocka_unit_test(test_stable_designs),
	cmocka_unit_test(test_root_accuracy),
	cmocka_unit_test(test_extremes),
};
UNIT_TESTS(tests)
