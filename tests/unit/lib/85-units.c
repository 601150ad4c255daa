/* Unit tests of the library: SI and US customary units. */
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

/* SI units: suffixes, exact conversions, and results that do not depend
 * on the units. */
static void
test_units(void **state)
{
	struct td_design d, back;
	struct td_results r0, r1;
	struct td_error err;
	char text[16384], msg[256];
	double v;
	int len;
	(void)state;
	/* exact factors, correctly rounded: 4.4482216152605 * 0.0254 in
	 * doubles is an ulp below the exact 0.11298482902761670 */
	assert_true(td_dim_factor(TD_DIM_LENGTH) == 25.4);
	assert_true(td_dim_factor(TD_DIM_WEIGHT) == 0.45359237);
	assert_true(td_dim_factor(TD_DIM_LIN_STIFF) ==
	    strtod("0.17512683524647637795275590551181", NULL));
	assert_true(td_dim_factor(TD_DIM_ROT_DAMP) == 0.1129848290276167);
	assert_true(td_dim_factor(TD_DIM_SPEED) == 1.609344);
	/* suffixes, with every spelling of a compound unit */
	assert_int_equal(td_param_parse(TD_P_WHEEL_DIAMETER, "711.2 mm", 8, &v, msg,
	    sizeof(msg)), 0);
	assert_true(v == 28); /* exactly: 711.2 / 25.4 in doubles is an ulp off */
	assert_int_equal(td_param_parse(TD_P_CAR_WEIGHT, "32577kg", 7, &v, msg,
	    sizeof(msg)), 0);
	assert_true(v == strtod("71819.991151967569472123175264", NULL));
	{
		static const char *const spell[] = {
			"59768.7 N·m/rad", "59768.7 N*m/rad", "59768.7 Nm/rad",
			"59768.7 N m/rad"
		};
		double first = 0;
		for (int i = 0; i < 4; i++) {
			assert_int_equal(td_param_parse(TD_P_YAW_SPRING_RATE, spell[i],
			    strlen(spell[i]), &v, msg, sizeof(msg)), 0);
			if (i == 0)
				first = v;
			assert_true(v == first);
		}
		assert_int_equal(td_param_parse(TD_P_YAW_DAMPING, "1 N·m·s/rad",
		    strlen("1 N·m·s/rad"), &v, msg, sizeof(msg)), 0);
		assert_true(v == 1 / (4.4482216152605 * 0.0254));
		assert_int_equal(td_param_parse(TD_P_LATERAL_DAMPING, "1 N*s/mm", 8, &v,
		    msg, sizeof(msg)), 0);
		assert_int_equal(td_param_parse(TD_P_LATERAL_DAMPING, "1 Ns/mm", 7, &v,
		    msg, sizeof(msg)), 0);
		assert_int_equal(td_param_parse(TD_P_LATERAL_DAMPING, "413 lb-sec/in",
		    13, &v, msg, sizeof(msg)), 0);
		assert_true(v == 413);
	}
	assert_int_not_equal(td_param_parse(TD_P_CAR_WEIGHT, "1 mm", 4, &v, msg,
	    sizeof(msg)), 0);
	assert_string_equal(msg, "car_weight = '1 mm': 'mm' is a length, not a "
	    "weight: use lb, kg or kN");
	/* a bare number in the editor's units */
	assert_int_equal(td_param_parse_in(TD_P_WHEEL_DIAMETER, "711.2", 5,
	    TD_UNITS_SI, &v, msg, sizeof(msg)), 0);
	assert_true(v == 28);

	/* Table 1 through SI and back: identical inputs and results */
	td_design_default(&d);
	td_compute(&d, &r0);
	td_design_set_units(&d, TD_UNITS_SI);
	len = td_preset_format(&d, text, sizeof(text));
	assert_non_null(strstr(text, "units = si\n"));
	assert_non_null(strstr(text, "wheel_diameter = 711.2 mm\n"));
	assert_non_null(strstr(text, "car_roll_radius = 1270 mm\n"));
	assert_int_equal(td_preset_parse(text, (size_t)len, "si", &back, &err), 0);
	assert_int_equal(back.units, TD_UNITS_SI);
	assert_memory_equal(back.v, d.v, sizeof(d.v));
	assert_memory_equal(back.lim, d.lim, sizeof(d.lim));
	td_compute(&back, &r1);
	assert_true(fabs(r1.hunting_mph - r0.hunting_mph) < 1e-9 * r0.hunting_mph);
	assert_true(fabs(r1.roll_hz - r0.roll_hz) < 1e-9 * r0.roll_hz);
	assert_true(fabs(r1.vertical_hz - r0.vertical_hz) < 1e-9 * r0.vertical_hz);
	/* back to US units: the Table 1 values again, exactly */
	td_design_set_units(&back, TD_UNITS_US);
	{
		struct td_design t1;
		td_design_default(&t1);
		assert_memory_equal(back.v, t1.v, sizeof(t1.v));
	}
	/* reading then writing keeps the user's units and text */
	{
		char again[16384];
		int len2 = td_preset_format(&d, again, sizeof(again));
		assert_int_equal(len, len2);
		assert_memory_equal(text, again, (size_t)len);
	}
	/* any value survives an SI file bit for bit (in SI, or in the
	 * thesis's units where no SI decimal reads back exactly) */
	for (int t = 0; t < 3000; t++) {
		struct td_design a, b;
		random_design(&a);
		for (int i = 0; i < TD_NPARAM; i++)
			if (i != TD_P_LEVEL_VALVES)
				a.v[i] *= 1 + (uniform() - 0.5) * 1e-9;
		a.units = TD_UNITS_SI;
		len = td_preset_format(&a, text, sizeof(text));
		assert_int_equal(td_preset_parse(text, (size_t)len, "si", &b, &err), 0);
		assert_memory_equal(a.v, b.v, sizeof(a.v));
	}
}

static const struct CMUnitTest tests[] = {
	cmocka_unit_test(test_units),
};
UNIT_TESTS(tests)
