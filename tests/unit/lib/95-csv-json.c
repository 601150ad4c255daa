/* Unit tests of the library: CSV and JSON output. */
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

/* ---- CSV and JSON ---- */

static void
test_csv_split(void **state)
{
	struct td_cell c[4];
	char a[] = "1,\"2,5\",,\"say \"\"hi\"\"\"";
	char b[] = "1,2,3,4,5";
	char q[] = "1,\"open";
	char e[] = "";
	(void)state;
	assert_int_equal(td_csv_split(a, strlen(a), c, 4), 4);
	assert_int_equal(c[1].len, 3);
	assert_memory_equal(c[1].p, "2,5", 3);
	assert_int_equal(c[2].len, 0);
	assert_int_equal(c[3].len, 8);
	assert_memory_equal(c[3].p, "say \"hi\"", 8);
	assert_int_equal(td_csv_split(b, strlen(b), c, 4), 5);
	assert_int_equal(td_csv_split(q, strlen(q), c, 4), -1);
	assert_int_equal(td_csv_split(e, 0, c, 4), 1);
}

static json_t *
json_of(const struct td_design *d, const struct td_results *r)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	json_error_t jerr;
	json_t *j;
	td_report_json(f, d, r, NULL);
	fclose(f);
	j = json_loads(buf, 0, &jerr);
	if (!j)
		fail_msg("JSON does not parse: %s: %s", jerr.text, buf);
	free(buf);
	return j;
}

static void
test_json(void **state)
{
	struct td_design d;
	struct td_results r;
	json_t *j, *res;
	(void)state;
	td_design_default(&d);
	snprintf(d.name, sizeof(d.name), "q\" b\\ t\t ü ☃ \x7f");
	td_compute(&d, &r);
	j = json_of(&d, &r);
	assert_string_equal(json_string_value(json_object_get(j, "name")),
	    "q\" b\\ t\t ü ☃ \x7f");
	res = json_object_get(j, "results");
	assert_true(json_real_value(json_object_get(res, "hunting_mph")) == r.hunting_mph);
	assert_true(json_real_value(json_object_get(res, "vertical_hz")) == r.vertical_hz);
	assert_string_equal(json_string_value(json_object_get(res, "hunting_status")),
	    "critical");
	assert_int_equal(json_object_size(json_object_get(j, "inputs")), TD_NPARAM);
	assert_true(json_number_value(json_object_get(json_object_get(j, "inputs"),
	    "roll_spring_rate")) == 1693.9);
	json_decref(j);

	/* results that do not exist are null */
	d.v[TD_P_CONING_RATIO] = 0;
	d.v[TD_P_LEVEL_VALVES] = 2;
	d.v[TD_P_ROLL_SPRING_RATE] = 100;
	td_compute(&d, &r);
	j = json_of(&d, &r);
	res = json_object_get(j, "results");
	assert_true(json_is_null(json_object_get(res, "hunting_mph")));
	assert_true(json_is_null(json_object_get(res, "roll_hz")));
	assert_string_equal(json_string_value(json_object_get(res, "roll_band")),
	    "unstable");
	assert_string_equal(json_string_value(json_object_get(res, "hunting_status")),
	    "stable");
	json_decref(j);
}

static void
test_csv_row(void **state)
{
	struct td_design d;
	struct td_results r;
	char row[TD_CSV_ROW_MAX];
	unsigned char have[TD_NPARAM];
	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	td_csv_row(row, &d, &r, NULL);
	assert_non_null(strstr(row, "71820,12000,4000,50,30,71,29,28,59,82,0.05,3,"
	    "2550,1693.9,2066,529000,413,761000,1.178"));
	assert_non_null(strstr(row, ",ok,critical,ok,ok,0.84"));
	assert_non_null(strstr(row, ",low,1.16"));
	/* no second root: restabilize_mph is empty */
	assert_non_null(strstr(row, ",,81.47"));
	memset(have, 1, sizeof(have));
	have[0] = 0;
	td_csv_row(row, &d, NULL, have);
	assert_true(strncmp(row, ",12000,", 7) == 0);
	assert_non_null(strstr(row, "761000,,,,,error,error,error,error,,error,,,,,,,error,,,,,\n"));
}

static const struct CMUnitTest tests[] = {
	cmocka_unit_test(test_csv_split),
	cmocka_unit_test(test_json),
	cmocka_unit_test(test_csv_row),
};
UNIT_TESTS(tests)
