/* Unit tests of the library: polynomial roots. */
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

/* ---- polynomial roots ---- */

static void
test_poly_known_roots(void **state)
{
	/* (x-1)(x-2)(x-3)(x+1) = x^4 - 5x^3 + 5x^2 + 5x - 6 */
	double c[5] = { -6, 5, 5, -5, 1 }, r[4];
	(void)state;
	assert_int_equal(td_poly_positive_roots(c, 4, r), 3);
	assert_float_equal(r[0], 1, 1e-12);
	assert_float_equal(r[1], 2, 1e-12);
	assert_float_equal(r[2], 3, 1e-12);
	/* no positive root: x^2 + 1, (x+1)(x+2) */
	{
		double q[3] = { 1, 0, 1 }, p[3] = { 2, 3, 1 };
		assert_int_equal(td_poly_positive_roots(q, 2, r), 0);
		assert_int_equal(td_poly_positive_roots(p, 2, r), 0);
	}
	/* a double root does not change sign: (x-2)^2 (x-5) */
	{
		double p[4] = { -20, 24, -9, 1 };
		assert_int_equal(td_poly_positive_roots(p, 3, r), 1);
		assert_float_equal(r[0], 5, 1e-12);
	}
	/* leading zeros lower the degree: 0 x^4 + 0 x^3 + x^2 - 4 */
	{
		double p[5] = { -4, 0, 1, 0, 0 };
		assert_int_equal(td_poly_positive_roots(p, 4, r), 1);
		assert_float_equal(r[0], 2, 1e-14);
	}
	/* roots far apart in scale */
	{
		double p[3] = { 1e-6 * 1e6, -(1e-6 + 1e6), 1 };
		assert_int_equal(td_poly_positive_roots(p, 2, r), 2);
		assert_float_equal(r[0] / 1e-6, 1, 1e-9);
		assert_float_equal(r[1] / 1e6, 1, 1e-12);
	}
}

/* Random quartics with known roots: the fast path and the general search
 * find the same sign-changing positive roots. */
static void
test_poly_random(void **state)
{
	(void)state;
	for (int t = 0; t < 20000; t++) {
		double z[4], c[5] = { 1, 0, 0, 0, 0 }, r[4], g[4];
		int npos = 0, n, m;
		for (int i = 0; i < 4; i++) {
			z[i] = (uniform() * 2 - 1) * pow(10, uniform() * 4 - 2);
			npos += z[i] > 0;
			/* multiply c by (x - z[i]) */
			for (int k = i + 1; k >= 0; k--)
				c[k] = (k ? c[k - 1] : 0) - z[i] * c[k];
		}
		n = td_poly_positive_roots(c, 4, r);
		m = td_poly_roots(c, 4, 0, td_poly_root_bound(c, 4), g);
		assert_int_equal(n, m);
		assert_int_equal(n, npos);
		for (int i = 0; i < n; i++) {
			double best = INFINITY;
			for (int k = 0; k < 4; k++)
				if (fabs(z[k] - r[i]) < best)
					best = fabs(z[k] - r[i]);
			assert_true(best <= 1e-6 * fabs(r[i]) + 1e-12);
			assert_true(fabs(r[i] - g[i]) <= 1e-6 * fabs(r[i]));
			if (i)
				assert_true(r[i] > r[i - 1]);
		}
	}
}

static const struct CMUnitTest tests[] = {
	cmocka_unit_test(test_poly_known_roots),
	cmocka_unit_test(test_poly_random),
};
UNIT_TESTS(tests)
