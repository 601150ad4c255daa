/* Unit tests of the calculation library (cmocka). */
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

static uint64_t rng = 88172645463325252ULL;

static double
uniform(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}

/* A design with every input scaled at random by x0.5 to x2. */
static void
random_design(struct td_design *d)
{
	td_design_default(d);
	for (int p = 0; p < TD_NPARAM; p++)
		d->v[p] *= exp(log(2.0) * (2 * uniform() - 1));
	d->v[TD_P_LEVEL_VALVES] = 2 + (int)(uniform() * 3) % 3;
	if (!(d->v[TD_P_UNSPRUNG_WEIGHT] < d->v[TD_P_TRUCK_WEIGHT]))
		d->v[TD_P_UNSPRUNG_WEIGHT] = d->v[TD_P_TRUCK_WEIGHT] / 3;
}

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

static void
solve_str(const char *key, const char *target, struct td_solution *s,
    struct td_results *r)
{
	struct td_design d;
	struct td_target t;
	char msg[512];
	td_design_default(&d);
	assert_int_equal(td_arg_target(target, &t, msg, sizeof(msg)), 0);
	td_solve(&d, td_param_find(key), &t, s);
	d.v[td_param_find(key)] = s->value;
	td_compute(&d, r);
}

static void
test_solve(void **state)
{
	struct td_solution s;
	struct td_results r;
	struct td_target t;
	char msg[512];
	(void)state;
	/* the thesis's design example, automated: hunting >= 90 mph */
	solve_str("lateral_spring_rate", "hunting_mph>=90", &s, &r);
	assert_int_equal(s.status, TD_SOLVE_OK);
	assert_true(r.hunting_mph >= 90 && r.hunting_mph - 90 < 0.001);
	assert_int_equal(r.roll_band, TD_BAND_OK);
	solve_str("lateral_spring_rate", "hunting_mph=88.22", &s, &r);
	assert_true(fabs(r.hunting_mph - 88.22) < 0.001);
	assert_float_equal(s.value, 3600, 0.5);
	solve_str("truck_weight", "hunting_mph<=60", &s, &r);
	assert_int_equal(s.status, TD_SOLVE_OK);
	assert_true(r.hunting_mph <= 60 && 60 - r.hunting_mph < 0.001);
	/* a reachable roll frequency */
	solve_str("lateral_spring_rate", "roll_hz=0.6", &s, &r);
	assert_int_equal(s.status, TD_SOLVE_OK);
	assert_float_equal(r.roll_hz, 0.6, 1e-9);
	/* 0.65 Hz is out of reach by the lateral rate alone: tops near 0.63 */
	solve_str("lateral_spring_rate", "roll_hz=0.65", &s, &r);
	assert_int_equal(s.status, TD_SOLVE_UNREACHABLE);
	assert_true(s.have_reach);
	assert_true(s.reach_hi > 0.63 && s.reach_hi < 0.65);
	assert_non_null(strstr(s.msg, "roll_hz = 0.65 cannot be reached by changing "
	    "lateral_spring_rate alone"));
	/* no effect: never hangs, says so */
	solve_str("track_gauge", "vertical_hz=1.1", &s, &r);
	assert_int_equal(s.status, TD_SOLVE_NO_EFFECT);
	assert_non_null(strstr(s.msg, "vertical_hz does not depend on track_gauge"));
	/* already met */
	solve_str("lateral_spring_rate", "hunting_mph>=60", &s, &r);
	assert_int_equal(s.status, TD_SOLVE_ALREADY);
	assert_true(s.value == 2066);
	/* a count input */
	solve_str("level_valves", "roll_hz>=0.55", &s, &r);
	assert_int_equal(s.status, TD_SOLVE_OK);
	assert_true(s.value == 4);
	/* stable at all speeds counts as meeting a lower bound on speed */
	solve_str("coning_ratio", "hunting_mph>=1000", &s, &r);
	assert_int_equal(s.status, TD_SOLVE_OK);
	assert_true(r.hunting_status == TD_HUNT_STABLE || r.hunting_mph >= 1000);
	/* the argument parser */
	assert_int_equal(td_arg_target("roll_hz<=0.6", &t, msg, sizeof(msg)), 0);
	assert_int_equal(t.op, TD_TGT_LE);
	assert_int_equal(td_arg_target("roll_hz<0.6", &t, msg, sizeof(msg)), TD_EX_USAGE);
	assert_int_equal(td_arg_target("roll_band=1", &t, msg, sizeof(msg)), TD_EX_USAGE);
	assert_non_null(strstr(msg, "unknown output 'roll_band'"));
	assert_int_equal(td_arg_target("roll_hz=x", &t, msg, sizeof(msg)), TD_EX_USAGE);
	assert_int_equal(td_arg_target("=1", &t, msg, sizeof(msg)), TD_EX_USAGE);
}

/* Stability in depth: the hunting mode across the critical speed. */
static void
test_modes(void **state)
{
	struct td_design d;
	struct td_results r;
	struct td_mode m[4];
	int n;
	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	assert_float_equal(r.onset_hz, 1.169, 0.0005);
	n = td_modes(&d, r.hunting_ins * 0.999, m);
	assert_int_equal(n, 3);
	assert_int_equal(m[0].kind, TD_MODE_HUNTING);
	assert_true(m[0].oscillatory && m[0].re < 0 && m[0].damping_ratio > 0);
	assert_true(m[1].kind != TD_MODE_HUNTING && !m[1].oscillatory);
	n = td_modes(&d, r.hunting_ins * 1.001, m);
	assert_int_equal(m[0].kind, TD_MODE_HUNTING);
	assert_true(m[0].re > 0 && m[0].damping_ratio < 0);
	/* the onset frequency is sqrt(a1/a3) of Eq. 23 at the critical speed,
	 * and the crossing pair's frequency */
	n = td_modes(&d, r.hunting_ins, m);
	assert_true(fabs(m[0].frequency_hz - r.onset_hz) < 1e-6);
	assert_true(fabs(m[0].re) < 1e-4);
	{
		struct td_truck t;
		double mt, it, A, B, a1, a3;
		td_truck_terms(&d, &t);
		mt = t.mt;
		it = t.it;
		A = 4 * t.f + r.hunting_ins * d.v[TD_P_LATERAL_DAMPING];
		B = 4 * t.f * (t.a * t.a + t.b * t.b) + r.hunting_ins * d.v[TD_P_YAW_DAMPING];
		a3 = (A * it + B * mt) / (mt * it * r.hunting_ins);
		a1 = (A * d.v[TD_P_YAW_SPRING_RATE] + B * d.v[TD_P_LATERAL_SPRING_RATE]) /
		    (mt * it * r.hunting_ins);
		assert_true(fabs(sqrt(a1 / a3) / (2 * TD_PI) - r.onset_hz) < 1e-9);
	}
	/* wavelength: speed / frequency */
	assert_float_equal(r.wavelength_ft, r.hunting_ins / 12 / r.onset_hz, 1e-9);
	/* the kinematic wavelength of the rigid truck */
	{
		double rr = 14, a = 29.5, b = 41, lam = 0.05;
		assert_float_equal(r.kinematic_wavelength_ft,
		    2 * TD_PI * sqrt(rr * a * (1 + b * b / (a * a)) / lam) / 12, 1e-9);
	}
	/* a heavily damped design: no crossing anywhere in 0-500 mph */
	d.v[TD_P_LATERAL_DAMPING] = 20000;
	d.v[TD_P_YAW_DAMPING] = 2e7;
	td_compute(&d, &r);
	assert_int_equal(r.hunting_status, TD_HUNT_STABLE);
	for (double mph = 0.5; mph <= 500; mph += 0.5)
		assert_true(td_least_damping(&d, mph / TD_MPH_PER_INS) > 0);
}

/* A design whose P(V) has a second positive root: unstable in a band,
 * stable again above it (tests/data/band.truck, an extreme design). */
static void
test_unstable_band(void **state)
{
	struct td_design d;
	struct td_results r;
	struct td_error err;
	double lo, hi;
	(void)state;
	assert_int_equal(td_preset_load(SRCDIR "/tests/data/band.truck", &d, &err), 0);
	td_compute(&d, &r);
	assert_int_equal(r.hunting_status, TD_HUNT_CRITICAL);
	assert_true(r.has_restabilize);
	lo = r.hunting_mph;
	hi = r.restabilize_mph;
	assert_float_equal(lo, 2.234, 0.0005);
	assert_float_equal(hi, 140.431, 0.0005);
	/* the eigenvalues agree: stable below, unstable inside, stable above */
	assert_true(td_least_damping(&d, lo * 0.999 / TD_MPH_PER_INS) > 0);
	assert_true(td_least_damping(&d, lo * 1.001 / TD_MPH_PER_INS) < 0);
	assert_true(td_least_damping(&d, (lo + hi) / 2 / TD_MPH_PER_INS) < 0);
	assert_true(td_least_damping(&d, hi * 0.999 / TD_MPH_PER_INS) < 0);
	assert_true(td_least_damping(&d, hi * 1.001 / TD_MPH_PER_INS) > 0);
	assert_true(td_least_damping(&d, 500 / TD_MPH_PER_INS) > 0);
}

static void
test_plots(void **state)
{
	static struct td_plot p;
	struct td_design d;
	struct td_results r;
	double lo = 0, hi = 1, t[TD_PLOT_TICKS];
	int n;
	(void)state;
	n = td_nice_ticks(&lo, &hi, 6, t);
	assert_true(n >= 3 && n <= 6);
	assert_true(t[0] == 0 && t[n - 1] == 1);
	lo = 3.2;
	hi = 97;
	n = td_nice_ticks(&lo, &hi, 8, t);
	assert_true(lo <= 3.2 && hi >= 97 && n <= 8);
	td_design_default(&d);
	td_compute(&d, &r);
	td_plot_damping(&d, &r, 121, &p);
	assert_int_equal(p.n, 121);
	assert_true(p.x[120] == 1.5 * r.hunting_mph);
	assert_true(p.x[0] > 0);
	assert_int_equal(p.nv, 2);
	assert_true(p.vline[0].at == r.hunting_mph);
	assert_true(p.vline[1].at == 80);
	/* the curve crosses zero damping at the critical speed */
	for (int i = 1; i < p.n; i++)
		if (p.x[i] < r.hunting_mph * 0.999)
			assert_true(p.y[i] > 0);
		else if (p.x[i] > r.hunting_mph * 1.001)
			assert_true(p.y[i] < 0);
	td_plot_output(&d, TD_P_LATERAL_SPRING_RATE, TD_RF_ROLL_HZ, 51, &p);
	assert_true(p.x[0] == 1033 && p.x[50] == 4132);
	assert_int_equal(p.nh, 2);
	assert_true(p.has_mark && p.mark_x == 2066);
	assert_float_equal(p.mark_y, 0.5386, 0.0001);
	assert_true(p.ymin <= 0.45 && p.ymax >= 0.65);
	/* stable everywhere: 0-200 mph */
	d.v[TD_P_CONING_RATIO] = 0;
	td_compute(&d, &r);
	td_plot_damping(&d, &r, 11, &p);
	assert_true(p.x[10] == 200);
	assert_int_equal(p.nv, 1);
}

/* The terminal plot: size, the critical-speed marker at its column, and
 * the ASCII fallback. */
static void
test_plot_text(void **state)
{
	static struct td_plot p;
	static char buf[200000];
	struct td_design d;
	struct td_results r;
	int col, lines = 0;
	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	td_plot_damping(&d, &r, 161, &p);
	assert_int_equal(td_plot_text(&p, 20, 16, 0, buf, sizeof(buf)), 0);
	assert_int_equal(td_plot_text(&p, 70, 16, 1, buf, 100), 0);
	assert_true(td_plot_text(&p, 70, 16, 0, buf, sizeof(buf)) > 0);
	col = td_plot_text_column(&p, 70, r.hunting_mph);
	/* 0 to 120 mph across 60 columns after a 10-column margin: 67.4 mph
	 * falls in column 10 + round(67.437 / 120 * 59) = 43 */
	assert_int_equal(col, 43);
	for (char *line = buf, *nl; (nl = strchr(line, '\n')); line = nl + 1) {
		assert_int_equal(nl - line, 70); /* ASCII: one byte a column */
		if (lines >= 1 && lines <= 13)
			assert_true(line[col] == '|' || line[col] == '*');
		lines++;
	}
	assert_int_equal(lines, 16);
	assert_non_null(strstr(buf, "critical 67.4 mph"));
	assert_non_null(strstr(buf, "speed (mph)"));
	/* UTF-8: braille and box lines, the same number of lines */
	assert_true(td_plot_text(&p, 70, 16, 1, buf, sizeof(buf)) > 0);
	assert_non_null(strstr(buf, "\xe2\x94\x82")); /* U+2502 */
	lines = 0;
	for (char *c = buf; *c; c++)
		lines += *c == '\n';
	assert_int_equal(lines, 16);
	/* the output plot marks the current value */
	td_plot_output(&d, TD_P_LATERAL_SPRING_RATE, TD_RF_ROLL_HZ, 101, &p);
	assert_true(td_plot_text(&p, 60, 12, 0, buf, sizeof(buf)) > 0);
	assert_non_null(strchr(buf, 'o'));
	assert_non_null(strstr(buf, "band 0.65 Hz"));
}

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

/* ---- presets ---- */

static const char *
table1_text(void)
{
	static char buf[16384];
	struct td_design d;
	td_design_default(&d);
	assert_true(td_preset_format(&d, buf, sizeof(buf)) > 0);
	return buf;
}

static int
parse_str(const char *text, struct td_design *d, struct td_error *err)
{
	return td_preset_parse(text, strlen(text), "t.truck", d, err);
}

static void
test_preset_parse_good(void **state)
{
	struct td_design d, def;
	struct td_error err;
	char text[20000];
	(void)state;
	td_design_default(&def);
	assert_int_equal(parse_str(table1_text(), &d, &err), 0);
	assert_memory_equal(d.v, def.v, sizeof(d.v));
	assert_string_equal(d.name, def.name);
	/* BOM, CRLF, blanks and comments, spaces around '=' */
	snprintf(text, sizeof(text), "\xef\xbb\xbf# c\r\n\r\n  name  =  A \"quoted\" truck  \r\n");
	for (int i = 0; i < TD_NPARAM; i++) {
		char num[TD_NUM_BUF];
		td_num_format(def.v[i], num);
		snprintf(text + strlen(text), sizeof(text) - strlen(text),
		    "\t%s=%s\r\n", td_params[i].key, num);
	}
	assert_int_equal(parse_str(text, &d, &err), 0);
	assert_memory_equal(d.v, def.v, sizeof(d.v));
	assert_string_equal(d.name, "A \"quoted\" truck");
	assert_string_equal(d.description, "");
}

/* Replaces the line of key in the Table 1 text (or drops it when repl is
 * NULL) and returns the new text. */
static const char *
edit_line(const char *key, const char *repl)
{
	static char out[20000];
	const char *src = table1_text(), *p = src;
	size_t n = 0, kl = strlen(key);
	while (*p) {
		const char *eol = strchr(p, '\n');
		size_t len = eol ? (size_t)(eol - p + 1) : strlen(p);
		if (strncmp(p, key, kl) == 0 && p[kl] == ' ') {
			if (repl)
				n += (size_t)snprintf(out + n, sizeof(out) - n, "%s\n", repl);
		} else {
			memcpy(out + n, p, len);
			n += len;
		}
		p += len;
	}
	out[n] = '\0';
	return out;
}

static void
expect_error(const char *text, const char *fragment)
{
	struct td_design d;
	struct td_error err;
	assert_int_equal(parse_str(text, &d, &err), -1);
	assert_int_equal(err.code, TD_EX_DATAERR);
	if (!strstr(err.msg, fragment))
		fail_msg("expected '%s' in: %s", fragment, err.msg);
}

static void
test_preset_errors(void **state)
{
	char big[6000];
	(void)state;
	expect_error(edit_line("lateral_spring_rate", "lateral_spring = 2066"),
	    "t.truck:49: unknown key 'lateral_spring'; did you mean 'lateral_spring_rate'?");
	expect_error(edit_line("car_weight", "car_weight = 1\ncar_weight = 2"),
	    "t.truck:8: duplicate key 'car_weight' (first set on line 7)");
	expect_error(edit_line("car_weight", NULL), "t.truck: missing 1 key: car_weight");
	expect_error(edit_line("yaw_damping", "yaw_damping = lots"),
	    "t.truck:58: yaw_damping = 'lots': not a decimal number");
	expect_error(edit_line("wheel_diameter", "wheel_diameter = -28"),
	    "t.truck:28: wheel_diameter = -28 is out of range; allowed: 1e-5 to 1e9 in");
	expect_error(edit_line("level_valves", "level_valves = 5"),
	    "level_valves = 5 is out of range; allowed: 2, 3 or 4");
	expect_error(edit_line("coning_ratio", "coning_ratio = nan"),
	    "NaN and infinity are not allowed");
	expect_error(edit_line("coning_ratio", "coning_ratio = 1e999"), "number too large");
	expect_error(edit_line("coning_ratio", "coning_ratio ="), "empty value");
	expect_error(edit_line("coning_ratio", "coning_ratio = 0.05 # worn"),
	    "not a decimal number");
	expect_error(edit_line("unsprung_weight", "unsprung_weight = 13000"),
	    "t.truck:13: unsprung_weight = 13000 must be less than truck_weight = 12000");
	expect_error(edit_line("car_weight", "car_weight 71820"),
	    "expected 'key = value', found 'car_weight 71820'");
	expect_error(edit_line("car_weight", "= 71820"), "missing key before '='");
	expect_error(edit_line("car_weight", "[brakes]"),
	    "t.truck:7: unknown section '[brakes]' (the only section is [limits])");
	expect_error("", "no keys found");
	expect_error("# only a comment\n", "no keys found");
	expect_error("name = x\n", "missing 18 keys: car_weight, truck_weight");
	expect_error(edit_line("name", "name = a\nname = b"),
	    "t.truck:4: duplicate key 'name' (first set on line 3)");
	expect_error(edit_line("name", "name = bad\x01"), "t.truck:3: name: control character");
	expect_error(edit_line("description", "description = \xff\xfe"),
	    "t.truck:4: description: not valid UTF-8");
	memset(big, 'x', sizeof(big) - 1);
	big[sizeof(big) - 1] = '\0';
	memcpy(big, "name = ", 7);
	expect_error(edit_line("name", big), "t.truck:3: line longer than 4096");
	{
		struct td_design d;
		struct td_error err;
		static const char bin[] = "car_weight = 1\0\x01\x02";
		assert_int_equal(td_preset_parse(bin, sizeof(bin), "b", &d, &err), -1);
		assert_non_null(strstr(err.msg, "NUL bytes"));
	}
	/* Every problem in the file is reported, not just the first. */
	{
		struct td_design d;
		struct td_error err;
		const char *t = edit_line("car_weight", "car_weigth = 1\nfoo = 2");
		assert_int_equal(parse_str(t, &d, &err), -1);
		assert_true(err.count >= 3);
		assert_non_null(strstr(err.msg, "did you mean 'car_weight'"));
		assert_non_null(strstr(err.msg, "unknown key 'foo'"));
		assert_non_null(strstr(err.msg, "missing 1 key: car_weight"));
	}
}

static void
test_preset_limits(void **state)
{
	struct td_design d;
	struct td_results r;
	struct td_error err;
	char text[20000], back[20000];
	int len;
	(void)state;
	snprintf(text, sizeof(text), "%s\n[limits]\nmax_speed_mph = 60\n"
	    "roll_hz_max = 0.5\n", table1_text());
	assert_int_equal(parse_str(text, &d, &err), 0);
	assert_true(d.lim[TD_L_MAX_SPEED_MPH] == 60);
	assert_true(d.lim[TD_L_ROLL_HZ_MAX] == 0.5);
	assert_true(d.lim[TD_L_VERTICAL_HZ_MIN] == 1.0);
	td_compute(&d, &r);
	assert_int_equal(r.roll_band, TD_BAND_HIGH);
	assert_float_equal(r.hunting_margin, 67.437466 / 60, 1e-6);
	assert_int_equal(r.margin_band, TD_BAND_OK);
	/* written back with its section, and read back the same */
	len = td_preset_format(&d, back, sizeof(back));
	assert_non_null(strstr(back, "\n[limits]\n"));
	assert_non_null(strstr(back, "max_speed_mph = 60\n"));
	{
		struct td_design e;
		assert_int_equal(td_preset_parse(back, (size_t)len, "b", &e, &err), 0);
		assert_memory_equal(d.lim, e.lim, sizeof(d.lim));
	}
	/* default limits: no section written */
	td_design_default(&d);
	td_preset_format(&d, back, sizeof(back));
	assert_null(strstr(back, "[limits]"));
	td_compute(&d, &r);
	assert_int_equal(r.margin_band, TD_BAND_LOW); /* 67.4 mph < 80 mph */

	snprintf(text, sizeof(text), "%s\n[limits]\nroll_hz_min = 0.7\n", table1_text());
	expect_error(text, "roll_hz_min = 0.7 must be less than roll_hz_max = 0.65");
	snprintf(text, sizeof(text), "%s\n[limits]\nmax_speed = 60\n", table1_text());
	expect_error(text, "unknown key 'max_speed' in [limits] (known: vertical_hz_min,");
	snprintf(text, sizeof(text), "%s\n[limits]\nmax_speed_mph = -1\n", table1_text());
	expect_error(text, "max_speed_mph = -1 is out of range");
	snprintf(text, sizeof(text), "max_speed_mph = 60\n%s", table1_text());
	expect_error(text, "t.truck:1: 'max_speed_mph' belongs in the [limits] section");
	snprintf(text, sizeof(text), "[limits]\n%s", table1_text());
	expect_error(text, "'car_weight' is a design input: inputs go before [limits]");
	snprintf(text, sizeof(text), "%s\n[limits]\n[limits]\n", table1_text());
	expect_error(text, "second [limits] section");
}

static void
test_preset_round_trip(void **state)
{
	(void)state;
	for (int t = 0; t < 5000; t++) {
		struct td_design a, b;
		struct td_error err;
		char text[16384];
		int len;
		random_design(&a);
		/* arbitrary bits in the low digits */
		for (int i = 0; i < TD_NPARAM; i++)
			if (i != TD_P_LEVEL_VALVES)
				a.v[i] *= 1 + (uniform() - 0.5) * 1e-9;
		snprintf(a.name, 64, "Truck #%d \"é\" = ü", t);
		if (t % 2)
			for (int i = 0; i < TD_NLIMIT; i++)
				a.lim[i] *= 1 + 0.1 * uniform();
		len = td_preset_format(&a, text, sizeof(text));
		assert_true(len > 0);
		assert_int_equal(td_preset_parse(text, (size_t)len, "rt", &b, &err), 0);
		assert_memory_equal(a.v, b.v, sizeof(a.v));
		assert_memory_equal(a.lim, b.lim, sizeof(a.lim));
		assert_string_equal(a.name, b.name);
	}
}

static char tmpdir[256];

static int
setup_tmp(void **state)
{
	(void)state;
	snprintf(tmpdir, sizeof(tmpdir), "/tmp/truckdyn-unit-XXXXXX");
	return mkdtemp(tmpdir) ? 0 : -1;
}

static int
teardown_tmp(void **state)
{
	char cmd[700];
	(void)state;
	snprintf(cmd, sizeof(cmd), "chmod -R u+w %s; rm -rf %s", tmpdir, tmpdir);
	return system(cmd) == 0 ? 0 : -1;
}

static size_t
count_entries(const char *dir)
{
	char cmd[300], line[64];
	FILE *p;
	snprintf(cmd, sizeof(cmd), "ls -A %s | wc -l", dir);
	p = popen(cmd, "r");
	assert_non_null(p);
	assert_non_null(fgets(line, sizeof(line), p));
	pclose(p);
	return (size_t)strtoul(line, NULL, 10);
}

static void
test_preset_save(void **state)
{
	struct td_design d, back;
	struct td_error err;
	char path[300], ro[300], rop[320];
	struct stat st;
	(void)state;
	td_design_default(&d);
	snprintf(path, sizeof(path), "%s/t.truck", tmpdir);
	assert_int_equal(td_preset_save(path, &d, &err), 0);
	assert_int_equal(td_preset_load(path, &back, &err), 0);
	assert_memory_equal(d.v, back.v, sizeof(d.v));
	assert_int_equal(stat(path, &st), 0);
	{
		/* a new file: 0666 less the umask, not mkstemp's 0600 */
		mode_t mask = umask(022);
		umask(mask);
		assert_int_equal(st.st_mode & 0777, 0666 & ~mask);
	}
	/* permissions of an existing file are kept */
	assert_int_equal(chmod(path, 0600), 0);
	d.v[TD_P_CAR_WEIGHT] = 70000;
	assert_int_equal(td_preset_save(path, &d, &err), 0);
	assert_int_equal(stat(path, &st), 0);
	assert_int_equal(st.st_mode & 0777, 0600);
	assert_int_equal(count_entries(tmpdir), 1);

	/* A missing folder: cannot create, 73 */
	snprintf(rop, sizeof(rop), "%s/no/such/dir/x.truck", tmpdir);
	assert_int_equal(td_preset_save(rop, &d, &err), -1);
	assert_int_equal(err.code, TD_EX_CANTCREAT);
	assert_non_null(strstr(err.msg, "cannot create"));

	/* A read-only folder leaves the old file as it was */
	if (geteuid() != 0) {
		char before[16384], after[16384];
		FILE *f;
		size_t nb, na;
		snprintf(ro, sizeof(ro), "%s/ro", tmpdir);
		assert_int_equal(mkdir(ro, 0755), 0);
		snprintf(rop, sizeof(rop), "%s/t.truck", ro);
		assert_int_equal(td_preset_save(rop, &d, &err), 0);
		f = fopen(rop, "r");
		nb = fread(before, 1, sizeof(before), f);
		fclose(f);
		assert_int_equal(chmod(ro, 0555), 0);
		d.v[TD_P_CAR_WEIGHT] = 1;
		assert_int_equal(td_preset_save(rop, &d, &err), -1);
		assert_int_equal(err.code, TD_EX_CANTCREAT);
		f = fopen(rop, "r");
		na = fread(after, 1, sizeof(after), f);
		fclose(f);
		assert_int_equal(na, nb);
		assert_memory_equal(before, after, nb);
		assert_int_equal(count_entries(ro), 1);
	}
	/* a directory as target */
	assert_int_equal(td_preset_save(tmpdir, &d, &err), -1);
	assert_int_equal(err.code, TD_EX_CANTCREAT);
}

static void
test_preset_load_errors(void **state)
{
	struct td_design d;
	struct td_error err;
	char path[300];
	FILE *f;
	(void)state;
	assert_int_equal(td_preset_load("/nonexistent/x.truck", &d, &err), -1);
	assert_int_equal(err.code, TD_EX_NOINPUT);
	assert_non_null(strstr(err.msg, "/nonexistent/x.truck: cannot open"));
	assert_int_equal(td_preset_load(tmpdir, &d, &err), -1);
	assert_int_equal(err.code, TD_EX_NOINPUT);
	assert_non_null(strstr(err.msg, "is a directory"));
	snprintf(path, sizeof(path), "%s/huge.truck", tmpdir);
	f = fopen(path, "w");
	for (int i = 0; i < 1100; i++) {
		char line[1024];
		memset(line, '#', sizeof(line) - 1);
		line[sizeof(line) - 1] = '\n';
		fwrite(line, 1, sizeof(line), f);
	}
	fclose(f);
	assert_int_equal(td_preset_load(path, &d, &err), -1);
	assert_int_equal(err.code, TD_EX_DATAERR);
	assert_non_null(strstr(err.msg, "file too large"));
}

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
	assert_non_null(strstr(row, "761000,,,,,error,error,error,error,,error,,,,\n"));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_num_parse_accepts),
		cmocka_unit_test(test_num_parse_rejects),
		cmocka_unit_test(test_num_format_shortest),
		cmocka_unit_test(test_num_format_round_trip),
		cmocka_unit_test(test_params_declaration),
		cmocka_unit_test(test_params_level_valves),
		cmocka_unit_test(test_params_messages),
		cmocka_unit_test(test_params_suggest),
		cmocka_unit_test(test_poly_known_roots),
		cmocka_unit_test(test_poly_random),
		cmocka_unit_test(test_table1),
		cmocka_unit_test(test_design_example_and_gauge),
		cmocka_unit_test(test_bands),
		cmocka_unit_test(test_roll_unstable_and_valves),
		cmocka_unit_test(test_eigen_cross_check),
		cmocka_unit_test(test_stable_designs),
		cmocka_unit_test(test_root_accuracy),
		cmocka_unit_test(test_extremes),
		cmocka_unit_test(test_sensitivity),
		cmocka_unit_test(test_sens_table),
		cmocka_unit_test(test_solve),
		cmocka_unit_test(test_modes),
		cmocka_unit_test(test_unstable_band),
		cmocka_unit_test(test_plots),
		cmocka_unit_test(test_plot_text),
		cmocka_unit_test(test_units),
		cmocka_unit_test(test_preset_parse_good),
		cmocka_unit_test(test_preset_errors),
		cmocka_unit_test(test_preset_limits),
		cmocka_unit_test(test_preset_round_trip),
		cmocka_unit_test_setup_teardown(test_preset_save, setup_tmp, teardown_tmp),
		cmocka_unit_test_setup_teardown(test_preset_load_errors, setup_tmp, teardown_tmp),
		cmocka_unit_test(test_csv_split),
		cmocka_unit_test(test_json),
		cmocka_unit_test(test_csv_row),
	};
	return cmocka_run_group_tests_name("truckdyn library", tests, NULL, NULL);
}
