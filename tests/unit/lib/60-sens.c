/* Unit tests of the library: sensitivity and Table 2. */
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

static void
test_sensitivity(void **state)
{
	struct td_design d;
	struct td_results r;
	struct td_sens_cell c[TD_NOUT];
	char msg[256];
	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	assert_int_equal(td_sensitivity_at(&d, &r, TD_P_LATERAL_SPRING_RATE,
	    2066 * 1.1, c, msg, sizeof(msg)), 0);
	assert_float_equal(c[TD_OUT_ROLL].pct, 2.44, 0.05);
	assert_float_equal(c[TD_OUT_HUNTING].pct, 4.61, 0.05);
	/* into a region where hunting does not exist */
	assert_int_equal(td_sensitivity_at(&d, &r, TD_P_CONING_RATIO, 0, c, msg,
	    sizeof(msg)), 0);
	assert_false(c[TD_OUT_HUNTING].valid);
	assert_string_equal(c[TD_OUT_HUNTING].why, "stable at all speeds");
	/* an invalid step is refused with the reason */
	assert_int_not_equal(td_sensitivity_at(&d, &r, TD_P_UNSPRUNG_WEIGHT,
	    13000, c, msg, sizeof(msg)), 0);
	assert_non_null(strstr(msg, "must be less than"));
}

/* The +10 % column of the sensitivity table against the notes' Table 2. */
static void
test_sens_table(void **state)
{
	static const double notes[][3] = {
		{ -4.65, -5.81, -0.14 }, { 0, 0, -4.86 }, { 0, 0, +0.02 },
		{ 0, -1.56, 0 }, { 0, 0, -2.75 }, { 0, +6.40, 0 }, { 0, -4.35, 0 },
		{ 0, 0, +4.88 }, { 0, 0, -0.88 }, { 0, 0, +7.88 }, { 0, 0, -4.82 },
		{ 0 }, /* level valves: counts, not a percentage */
		{ +4.88, +2.05, 0 }, { 0, +1.38, 0 }, { 0, +2.44, +4.61 },
		{ 0, 0, +0.48 }, { 0, 0, +0.18 }, { 0, 0, +0.19 },
	};
	struct td_design d;
	struct td_results r;
	struct td_sens_row rows[TD_SENS_MAX_ROWS];
	int n, seen = 0, levers[5];
	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	n = td_sens_table(&d, &r, 10, rows);
	assert_int_equal(n, 17 * 2 + 2);
	for (int i = 0; i < n; i++) {
		if (rows[i].id == TD_P_LEVEL_VALVES) {
			assert_true(strcmp(rows[i].change, "=2") == 0 ||
			    strcmp(rows[i].change, "=4") == 0);
			continue;
		}
		if (strcmp(rows[i].change, "+10%") != 0)
			continue;
		seen++;
		for (int o = 0; o < TD_NOUT; o++) {
			assert_true(rows[i].cell[o].valid);
			assert_true(fabs(rows[i].cell[o].pct - notes[rows[i].id][o]) <= 0.05);
		}
	}
	assert_int_equal(seen, 17);
	/* the thesis's five major hunting parameters */
	assert_int_equal(td_sens_levers(rows, n, levers, 5), 5);
	assert_int_equal(levers[0], TD_P_WHEEL_BASE);
	{
		int want[] = { TD_P_TRUCK_WEIGHT, TD_P_CONING_RATIO,
		    TD_P_WHEEL_DIAMETER, TD_P_LATERAL_SPRING_RATE };
		for (int k = 0; k < 4; k++) {
			int found = 0;
			for (int j = 1; j < 5; j++)
				found |= levers[j] == want[k];
			assert_true(found);
		}
	}
	/* sorting by hunting: the largest effect first, empties last */
	td_sens_sort(rows, n, TD_OUT_HUNTING);
	assert_int_equal(rows[0].id, TD_P_WHEEL_BASE);
	for (int i = 1; i < n; i++)
		assert_true(fabs(rows[i - 1].cell[2].pct) >= fabs(rows[i].cell[2].pct));
	/* a step into a region where a result does not exist says why */
	d.v[TD_P_LEVEL_VALVES] = 2;
	d.v[TD_P_ROLL_SPRING_RATE] = 440; /* unstable below about 430 */
	td_compute(&d, &r);
	assert_int_equal(r.roll_status, TD_ROLL_OK);
	n = td_sens_table(&d, &r, 10, rows);
	{
		int found = 0;
		for (int i = 0; i < n; i++)
			if (!rows[i].cell[TD_OUT_ROLL].valid) {
				assert_non_null(strstr(rows[i].note, "unstable in roll"));
				found = 1;
			}
		assert_true(found);
	}
}

static const struct CMUnitTest tests[] = {
	cmocka_unit_test(test_sensitivity),
	cmocka_unit_test(test_sens_table),
};
UNIT_TESTS(tests)
