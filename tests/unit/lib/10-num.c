/* Unit tests of the library: numbers, parsed and written. */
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

/* ---- numbers ---- */

static void
test_num_parse_accepts(void **state)
{
	static const struct { const char *s; double v; } ok[] = {
		{ "0", 0 }, { "2066", 2066 }, { "  1693.9\t", 1693.9 },
		{ "+5", 5 }, { "-0.5", -0.5 }, { ".25", 0.25 }, { "3.", 3 },
		{ "1e3", 1000 }, { "2.5E-2", 0.025 }, { "-0", 0 },
	};
	(void)state;
	for (size_t i = 0; i < sizeof(ok) / sizeof(ok[0]); i++) {
		double v = -1;
		assert_int_equal(td_num_parse(ok[i].s, strlen(ok[i].s), &v), TD_NUM_OK);
		assert_true(v == ok[i].v);
		assert_false(signbit(v) && v == 0);
	}
}

static void
test_num_parse_rejects(void **state)
{
	static const struct { const char *s; enum td_num_status st; } bad[] = {
		{ "", TD_NUM_EMPTY }, { "   ", TD_NUM_EMPTY },
		{ "nan", TD_NUM_NONFINITE }, { "-inf", TD_NUM_NONFINITE },
		{ "Infinity", TD_NUM_NONFINITE }, { "NaN", TD_NUM_NONFINITE },
		{ "12abc", TD_NUM_BAD }, { "12 lb", TD_NUM_BAD }, { "0x10", TD_NUM_BAD },
		{ "1,5", TD_NUM_BAD }, { "1e", TD_NUM_BAD }, { ".", TD_NUM_BAD },
		{ "--1", TD_NUM_BAD }, { "1 2", TD_NUM_BAD }, { "e5", TD_NUM_BAD },
		{ "1e999", TD_NUM_OVERFLOW }, { "-1e400", TD_NUM_OVERFLOW },
		{ "1e-400", TD_NUM_UNDERFLOW }, { "4e-320", TD_NUM_UNDERFLOW },
	};
	(void)state;
	for (size_t i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
		double v = 42;
		assert_int_equal(td_num_parse(bad[i].s, strlen(bad[i].s), &v), bad[i].st);
		assert_true(v == 42);
	}
	{
		char longnum[600];
		memset(longnum, '1', sizeof(longnum) - 1);
		longnum[sizeof(longnum) - 1] = '\0';
		assert_int_equal(td_num_parse(longnum, strlen(longnum), &(double){0}),
		    TD_NUM_TOOLONG);
	}
	/* Not NUL-terminated: only len bytes count. */
	assert_int_equal(td_num_parse("12x", 2, &(double){0}), TD_NUM_OK);
}

static void
test_num_format_shortest(void **state)
{
	static const struct { double v; const char *s; } cases[] = {
		{ 0, "0" }, { 2066, "2066" }, { 1693.9, "1693.9" }, { 0.05, "0.05" },
		{ 0.025, "0.025" }, { 71820, "71820" }, { -3.5, "-3.5" },
		{ 1e12, "1000000000000" }, { 0.1 + 0.2, "0.30000000000000004" },
		{ 1e-7, "1e-07" }, { 1e20, "1e+20" }, { 123456789.125, "123456789.125" },
	};
	char buf[TD_NUM_BUF];
	(void)state;
	for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		td_num_format(cases[i].v, buf);
		assert_string_equal(buf, cases[i].s);
	}
}

/* Every double written reads back bit-identical, and is never longer
 * than printf's %.17g. */
static void
test_num_format_round_trip(void **state)
{
	char buf[TD_NUM_BUF], ref[64];
	(void)state;
	for (int i = 0; i < 200000; i++) {
		double x;
		uint64_t bits;
		if (i % 2) {
			/* any finite bit pattern */
			do {
				uniform();
				bits = rng;
				memcpy(&x, &bits, sizeof(x));
			} while (!isfinite(x));
		} else {
			/* decimal-looking values of every magnitude */
			x = round(uniform() * 1e6) / pow(10, (int)(uniform() * 12)) *
			    pow(10, (int)(uniform() * 10));
		}
		td_num_format(x, buf);
		assert_true(strtod(buf, NULL) == x || (x == 0 && strtod(buf, NULL) == 0));
		snprintf(ref, sizeof(ref), "%.17g", x);
		assert_true(strlen(buf) <= strlen(ref));
		/* and as few significant digits as any text that reads back */
		if (i % 10 == 0 && x != 0) {
			int want = 17, got = 0;
			for (int p = 1; p <= 17; p++) {
				snprintf(ref, sizeof(ref), "%.*e", p - 1, x);
				if (strtod(ref, NULL) == x) {
					want = p;
					break;
				}
			}
			for (const char *c = buf; *c && *c != 'e'; c++)
				if (*c >= '0' && *c <= '9' && (got || *c != '0'))
					got++;
			/* trailing zeros of an integer are not significant */
			for (const char *c = buf + strlen(buf); c > buf && !strchr(buf, '.') &&
			    !strchr(buf, 'e') && c[-1] == '0' && got > 1; c--)
				got--;
			if (got > want)
				fail_msg("%.17g written as %s: %d digits, %d would do", x, buf,
				    got, want);
		}
	}
}

static const struct CMUnitTest tests[] = {
	cmocka_unit_test(test_num_parse_accepts),
	cmocka_unit_test(test_num_parse_rejects),
	cmocka_unit_test(test_num_format_shortest),
	cmocka_unit_test(test_num_format_round_trip),
};
UNIT_TESTS(tests)
