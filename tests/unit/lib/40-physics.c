/* Unit tests of the library: the thesis's figures, bands and roll. */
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

/* ---- physics ---- */

static void
test_table1(void **state)
{
	struct td_design d;
	struct td_results r;
	double v;
	char buf[64];
	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	snprintf(buf, sizeof(buf), "%.3f %.3f %.3f %.3f", r.vertical_hz, r.roll_hz,
	    r.hunting_mph, r.roll_center_in);
	assert_string_equal(buf, "1.178 0.539 67.437 118.268");
	assert_int_equal(r.roll_status, TD_ROLL_OK);
	assert_int_equal(r.hunting_status, TD_HUNT_CRITICAL);
	assert_int_equal(r.vertical_band, TD_BAND_OK);
	assert_int_equal(r.roll_band, TD_BAND_OK);
	assert_false(r.has_restabilize);
	assert_int_equal(td_thesis_newton(&d, &v), 0);
	assert_true(fabs(v * TD_MPH_PER_INS - r.hunting_mph) < 0.001);
	assert_true(fabs(r.hunting_ins - 1186.9) < 0.05);
}

static void
test_design_example_and_gauge(void **state)
{
	struct td_design d;
	struct td_results r, r2;
	(void)state;
	td_design_default(&d);
	d.v[TD_P_LATERAL_SPRING_RATE] = 3600;
	d.v[TD_P_TRUCK_WEIGHT] = 11500;
	td_compute(&d, &r);
	assert_float_equal(r.hunting_mph, 90.24, 0.005);
	assert_float_equal(r.roll_hz, 0.603, 0.0005);
	/* BART gauge: less than one mph slower (0.80 mph) */
	td_design_default(&d);
	td_compute(&d, &r);
	d.v[TD_P_TRACK_GAUGE] = 69;
	td_compute(&d, &r2);
	assert_float_equal(r.hunting_mph - r2.hunting_mph, 0.80, 0.005);
	/* The row-15 edit the editor tests rely on */
	td_design_default(&d);
	d.v[TD_P_LATERAL_SPRING_RATE] = 3600;
	td_compute(&d, &r);
	assert_float_equal(r.hunting_mph, 88.220, 0.0005);
}

static void
test_bands(void **state)
{
	struct td_design d;
	struct td_results r;
	(void)state;
	td_design_default(&d);
	d.v[TD_P_VERTICAL_SPRING_RATE] = 4000;
	td_compute(&d, &r);
	assert_float_equal(r.vertical_hz, 1.476, 0.0005);
	assert_int_equal(r.vertical_band, TD_BAND_HIGH);
	d.v[TD_P_VERTICAL_SPRING_RATE] = 1500;
	td_compute(&d, &r);
	assert_int_equal(r.vertical_band, TD_BAND_LOW);
	assert_int_equal(td_band_of(1.0, 1.0, 1.2), TD_BAND_OK);
	assert_int_equal(td_band_of(1.2, 1.0, 1.2), TD_BAND_OK);
	td_design_default(&d);
	d.v[TD_P_LATERAL_SPRING_RATE] = 500;
	td_compute(&d, &r);
	assert_int_equal(r.roll_band, TD_BAND_LOW);
}

static void
test_roll_unstable_and_valves(void **state)
{
	struct td_design d;
	struct td_results r;
	double hz2, hz3, hz4, rc;
	(void)state;
	td_design_default(&d);
	d.v[TD_P_LEVEL_VALVES] = 2;
	d.v[TD_P_ROLL_SPRING_RATE] = 100;
	td_compute(&d, &r);
	assert_int_equal(r.roll_status, TD_ROLL_UNSTABLE);
	assert_int_equal(r.roll_band, TD_BAND_UNSTABLE);
	assert_true(isfinite(r.roll_center_in));
	/* more independent valves, more roll stiffness */
	td_design_default(&d);
	d.v[TD_P_LEVEL_VALVES] = 2;
	assert_int_equal(td_roll(&d, &hz2, &rc), TD_ROLL_OK);
	d.v[TD_P_LEVEL_VALVES] = 3;
	assert_int_equal(td_roll(&d, &hz3, &rc), TD_ROLL_OK);
	d.v[TD_P_LEVEL_VALVES] = 4;
	assert_int_equal(td_roll(&d, &hz4, &rc), TD_ROLL_OK);
	assert_true(hz2 < hz3 && hz3 < hz4);
}

static const struct CMUnitTest tests[] = {
	cmocka_unit_test(test_table1),
	cmocka_unit_test(test_design_example_and_gauge),
	cmocka_unit_test(test_bands),
	cmocka_unit_test(test_roll_unstable_and_valves),
};
UNIT_TESTS(tests)
