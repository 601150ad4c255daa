/* Every result is finite over the whole allowed range of the inputs:
 * every corner of the range box (each continuous input at its lower or
 * upper end, or 0 where 0 is allowed; each level-valve count), and
 * random designs spread over the decades between them. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "finite_check.h"

/* The continuous inputs, in declaration order. */
static int cont[TD_NPARAM], ncont;

static void
setup_inputs(void)
{
	ncont = 0;
	for (int i = 0; i < TD_NPARAM; i++)
		if (td_params[i].kind != TD_INT)
			cont[ncont++] = i;
}

static void
test_corners(void **state)
{
	long checked = 0;
	char why[256];
	(void)state;
	setup_inputs();
	assert_int_equal(ncont, 17);
	for (long m = 0; m < (1L << ncont); m++) {
		for (int valves = 2; valves <= 4; valves++) {
			for (int zero = 0; zero < 2; zero++) {
				struct td_design d;
				td_design_default(&d);
				d.v[TD_P_LEVEL_VALVES] = valves;
				for (int k = 0; k < ncont; k++)
					d.v[cont[k]] = finite_value(cont[k],
					    (double)((m >> k) & 1), zero && !((m >> k) & 1));
				/* the reports are slow: every 97th corner has them */
				if (finite_check(&d, (m * 6 + valves * 2 + zero) % 97 == 0,
				    why, sizeof(why)) != 0)
					fail_msg("corner %lx, %d valves, zero %d: %s", m,
					    valves, zero, why);
				checked++;
			}
		}
	}
	assert_true(checked == 6L << 17);
}

static void
test_random(void **state)
{
	uint64_t x = 0x9e3779b97f4a7c15u;
	char why[256];
	(void)state;
	for (int k = 0; k < 100000; k++) {
		struct td_design d;
		td_design_default(&d);
		double ou[TD_NOPT];
		int oz[TD_NOPT];
		for (int i = 0; i < TD_NINPUT; i++) {
			double u;
			x ^= x << 13, x ^= x >> 7, x ^= x << 17;
			u = (double)(x >> 11) / 9007199254740992.0;
			if (i < TD_NPARAM) {
				d.v[i] = finite_value(i, u, (x & 0x3f) == 0);
				continue;
			}
			/* each optional input present in half the designs */
			ou[i - TD_NPARAM] = (x & 0x100) ? u : -1;
			oz[i - TD_NPARAM] = (x & 0x3f) == 0;
		}
		finite_optionals(&d, ou, oz);
		if (finite_check(&d, k % 50 == 0, why, sizeof(why)) != 0)
			fail_msg("random design %d: %s", k, why);
	}
}

/* The optional inputs at the ends of their ranges (0 where allowed,
 * absent), over a spread of corners of the others: the vertical damper
 * against the extreme spring rates and car weights, the side bearers'
 * products against the yaw ranges. */
static void
test_optional_corners(void **state)
{
	static const double ends[] = { -1, 0, 1 };
	long checked = 0, valid = 0;
	char why[256], msg[256];
	(void)state;
	setup_inputs();
	for (long m = 0; m < (1L << ncont); m += 37) {
		for (int v = 0; v < 81; v++) {
			struct td_design d;
			double ou[TD_NOPT];
			int oz[TD_NOPT], code = v;
			td_design_default(&d);
			for (int k = 0; k < ncont; k++)
				d.v[cont[k]] = finite_value(cont[k], (double)((m >> k) & 1), 0);
			/* each optional input absent, 0 (or its lower end), or its
			 * upper end */
			for (int k = 0; k < TD_NOPT; k++) {
				int e = code % 3;
				code /= 3;
				ou[k] = e == 0 ? -1 : ends[e];
				oz[k] = e == 1;
			}
			finite_optionals(&d, ou, oz);
			valid += td_design_check(&d, msg, sizeof(msg)) == 0;
			if (finite_check(&d, (m + v) % 211 == 0, why, sizeof(why)) != 0)
				fail_msg("corner %lx, optional %d: %s", m, v, why);
			checked++;
		}
	}
	assert_true(checked > 250000);
	printf("optional corners: %ld designs, %ld valid\n", checked, valid);
	assert_true(valid > checked / 8);
}

/* The values just outside each range are refused, so that no design
 * outside the box the tests cover is ever computed. */
static void
test_outside_refused(void **state)
{
	char msg[256];
	(void)state;
	for (int i = 0; i < TD_NINPUT; i++) {
		const struct td_param *p = &td_params[i];
		assert_int_equal(td_param_check(i, p->min, msg, sizeof(msg)), 0);
		assert_int_equal(td_param_check(i, p->max, msg, sizeof(msg)), 0);
		assert_int_not_equal(td_param_check(i, nextafter(p->max, INFINITY),
		    msg, sizeof(msg)), 0);
		if (p->kind != TD_INT) {
			assert_int_not_equal(td_param_check(i, nextafter(p->min, 0),
			    msg, sizeof(msg)), 0);
			assert_int_not_equal(td_param_check(i, 1e-300, msg,
			    sizeof(msg)), 0);
		}
		assert_int_equal(td_param_check(i, 0, msg, sizeof(msg)) == 0,
		    p->kind == TD_GE0);
	}
}

/* The designs of issue reports: each gave inf or NaN once. */
static void
test_known_cases(void **state)
{
	char why[256], msg[256];
	struct td_design d;
	(void)state;
	td_design_default(&d);
	d.v[TD_P_TRACK_GAUGE] = 1e-300;
	assert_int_not_equal(td_design_check(&d, msg, sizeof(msg)), 0);
	assert_non_null(strstr(msg, "track_gauge = 1e-300 is out of range"));
	td_design_default(&d);
	d.v[TD_P_TRACK_GAUGE] = td_params[TD_P_TRACK_GAUGE].min;
	d.v[TD_P_WHEEL_BASE] = td_params[TD_P_WHEEL_BASE].max;
	d.v[TD_P_CONING_RATIO] = td_params[TD_P_CONING_RATIO].min;
	assert_int_equal(finite_check(&d, 1, why, sizeof(why)), 0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_outside_refused),
		cmocka_unit_test(test_known_cases),
		cmocka_unit_test(test_corners),
		cmocka_unit_test(test_random),
		cmocka_unit_test(test_optional_corners),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
