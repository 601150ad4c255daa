/* Unit tests of the library: the parameter declaration. */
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

/* ---- parameters ---- */

static void
test_params_declaration(void **state)
{
	(void)state;
	assert_int_equal(TD_NPARAM, 18);
	for (int i = 0; i < TD_NPARAM; i++) {
		char msg[256];
		assert_int_equal(td_params[i].item, i + 1);
		assert_int_equal(td_param_find(td_params[i].key), i);
		assert_int_equal(td_param_check(i, td_params[i].def, msg, sizeof(msg)), 0);
		/* zero allowed exactly for coning, dampers and yaw spring */
		assert_int_equal(td_param_check(i, 0, msg, sizeof(msg)) == 0,
		    i == TD_P_CONING_RATIO || i == TD_P_LATERAL_DAMPING ||
		    i == TD_P_YAW_DAMPING || i == TD_P_YAW_SPRING_RATE);
		assert_int_not_equal(td_param_check(i, -1, msg, sizeof(msg)), 0);
		assert_non_null(strstr(msg, td_params[i].key));
		assert_non_null(strstr(msg, "allowed"));
		assert_int_not_equal(td_param_check(i, NAN, msg, sizeof(msg)), 0);
		assert_int_not_equal(td_param_check(i, INFINITY, msg, sizeof(msg)), 0);
		assert_int_not_equal(td_param_check(i, td_params[i].max * 2, msg,
		    sizeof(msg)), 0);
	}
	assert_int_equal(td_param_find("nope"), -1);
}

static void
test_params_level_valves(void **state)
{
	char msg[256];
	(void)state;
	assert_int_equal(td_param_check(TD_P_LEVEL_VALVES, 2, msg, sizeof(msg)), 0);
	assert_int_equal(td_param_check(TD_P_LEVEL_VALVES, 4, msg, sizeof(msg)), 0);
	assert_int_not_equal(td_param_check(TD_P_LEVEL_VALVES, 1, msg, sizeof(msg)), 0);
	assert_int_not_equal(td_param_check(TD_P_LEVEL_VALVES, 5, msg, sizeof(msg)), 0);
	assert_int_not_equal(td_param_check(TD_P_LEVEL_VALVES, 3.5, msg, sizeof(msg)), 0);
	assert_non_null(strstr(msg, "2, 3 or 4"));
}

static void
test_params_messages(void **state)
{
	char msg[256];
	double v;
	struct td_design d;
	(void)state;
	assert_int_not_equal(td_param_parse(TD_P_CAR_WEIGHT, "abc", 3, &v, msg,
	    sizeof(msg)), 0);
	assert_string_equal(msg, "car_weight = 'abc': not a decimal number; "
	    "allowed: 1e-3 to 1e12 lb");
	assert_int_not_equal(td_param_parse(TD_P_CONING_RATIO, "-0.1", 4, &v, msg,
	    sizeof(msg)), 0);
	assert_string_equal(msg, "coning_ratio = -0.1 is out of range; "
	    "allowed: 0, or 1e-8 to 100000 in/in");
	td_design_default(&d);
	d.v[TD_P_UNSPRUNG_WEIGHT] = 12000;
	assert_int_not_equal(td_design_check(&d, msg, sizeof(msg)), 0);
	assert_non_null(strstr(msg, "unsprung_weight = 12000 must be less than "
	    "truck_weight = 12000"));
}

static void
test_params_suggest(void **state)
{
	(void)state;
	assert_string_equal(td_param_suggest("lateral_spring"), "lateral_spring_rate");
	assert_string_equal(td_param_suggest("car_wieght"), "car_weight");
	assert_string_equal(td_param_suggest("coning"), "coning_ratio");
	assert_string_equal(td_param_suggest("levelvalves"), "level_valves");
	assert_null(td_param_suggest("zzzzzzzzzzzzzzzzzzzz"));
}

static const struct CMUnitTest tests[] = {
	cmocka_unit_test(test_params_declaration),
	cmocka_unit_test(test_params_level_valves),
	cmocka_unit_test(test_params_messages),
	cmocka_unit_test(test_params_suggest),
};
UNIT_TESTS(tests)
