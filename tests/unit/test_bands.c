/* Unit tests: every unstable speed band, and the thesis's equations that
 * its program does not use (the damped vertical frequency, Eq. 1-3, and
 * the yaw values of the side bearers, Eq. 21-22). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <jansson.h>

#include "td_args.h"
#include "td_plot.h"
#include "td_poly.h"
#include "td_preset.h"
#include "td_report.h"

#include "robust_test.h"

static void
load(const char *name, struct td_design *d)
{
	char path[512];
	struct td_error err;

	snprintf(path, sizeof(path), "%s/tests/data/%s", SRCDIR, name);
	if (td_preset_load(path, d, &err) != 0)
		fail_msg("%s", err.msg);
}

/* The least damping of the modes at mph * factor. */
static double
damping_at(const struct td_design *d, double mph, double factor)
{
	return td_least_damping(d, mph * factor / TD_MPH_PER_INS);
}

/* The eigenvalues of Eq. 19-20 agree with every band: stable just below
 * each band and just above each closed one, unstable just inside. */
static void
check_bands_by_eigenvalues(const struct td_design *d, const struct td_results *r)
{
	double last_to = 0;

	for (int k = 0; k < td_unstable_bands(r); k++) {
		double from, to;
		int closed = td_unstable_band(r, k, &from, &to);
		assert_true(from > last_to);
		assert_true(damping_at(d, from, 0.999) > 0);
		assert_true(damping_at(d, from, 1.001) < 0);
		if (closed) {
			assert_true(to > from);
			assert_true(damping_at(d, to, 0.999) < 0);
			assert_true(damping_at(d, to, 1.001) > 0);
			assert_true(damping_at(d, sqrt(from * to), 1) < 0);
			last_to = to;
		} else {
			assert_true(damping_at(d, from, 2) < 0);
			assert_true(damping_at(d, from, 10) < 0);
		}
	}
}

static void
test_one_band(void **state)
{
	struct td_design d;
	struct td_results r;
	double from, to;
	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	assert_int_equal(r.nroots, 1);
	assert_int_equal(td_unstable_bands(&r), 1);
	assert_int_equal(td_unstable_band(&r, 0, &from, &to), 0);
	assert_float_equal(from, 67.437, 0.0005);
	assert_false(r.has_restabilize);
	check_bands_by_eigenvalues(&d, &r);
	/* stable at every speed: no band */
	d.v[TD_P_CONING_RATIO] = 0;
	td_compute(&d, &r);
	assert_int_equal(r.nroots, 0);
	assert_int_equal(td_unstable_bands(&r), 0);
}

static void
test_two_roots(void **state)
{
	struct td_design d;
	struct td_results r;
	double from, to;
	(void)state;
	load("band.truck", &d);
	td_compute(&d, &r);
	assert_int_equal(r.nroots, 2);
	assert_int_equal(td_unstable_bands(&r), 1);
	assert_int_equal(td_unstable_band(&r, 0, &from, &to), 1);
	assert_float_equal(from, 2.234, 0.0005);
	assert_float_equal(to, 140.431, 0.0005);
	/* restabilize_mph keeps its meaning: the first band's upper edge */
	assert_true(r.has_restabilize && r.restabilize_mph == to);
	check_bands_by_eigenvalues(&d, &r);
}

static void
test_three_roots(void **state)
{
	struct td_design d;
	struct td_results r;
	double from, to;
	(void)state;
	load("bands3.truck", &d);
	td_compute(&d, &r);
	assert_int_equal(r.nroots, 3);
	assert_int_equal(td_unstable_bands(&r), 2);
	assert_int_equal(td_unstable_band(&r, 0, &from, &to), 1);
	assert_float_equal(from, 31.244, 0.0005);
	assert_float_equal(to, 353.705, 0.0005);
	assert_true(r.restabilize_mph == to);
	assert_int_equal(td_unstable_band(&r, 1, &from, &to), 0);
	assert_float_equal(from, 2063.188, 0.0005);
	assert_true(r.hunting_mph == r.root_mph[0]);
	check_bands_by_eigenvalues(&d, &r);
}

/* P(V) never has four positive roots: one root of its reversal
 * y^4 P(1/y) lies at y <= 0 (td_physics.h), that is P changes sign at
 * some V < 0.  Checked on designs across six decades around Table 1,
 * including the stable ones, and none has more than three bands' edges. */
static void
test_never_four_roots(void **state)
{
	uint64_t x = 0x2545f4914f6cdd1dULL;
	long count[5] = { 0 };
	(void)state;
	for (int k = 0; k < 200000; k++) {
		struct td_design d;
		double c[5], s, neg[4], roots[4], bound;
		char msg[256];
		int n;
		td_design_default(&d);
		for (int p = 0; p < TD_NPARAM; p++) {
			x ^= x << 13, x ^= x >> 7, x ^= x << 17;
			d.v[p] *= exp(log(1000.0) * ((double)(x >> 11) /
			    9007199254740992.0 * 2 - 1));
		}
		d.v[TD_P_LEVEL_VALVES] = 3;
		if (td_design_check(&d, msg, sizeof(msg)) != 0)
			continue;
		n = td_hunting_roots(&d, roots);
		count[n]++;
		td_hunting_poly(&d, c, &s);
		bound = td_poly_root_bound(c, 4);
		assert_true(td_poly_roots(c, 4, -bound, 0, neg) >= 1);
	}
	assert_int_equal(count[4], 0);
	/* the sample holds every other count */
	assert_true(count[0] > 0 && count[1] > 0 && count[2] > 0 && count[3] > 0);
}

/* The writers on every band shape, four roots included (a shape the
 * model cannot reach, handled all the same). */
static void
test_band_writers(void **state)
{
	struct td_design d;
	struct td_results r;
	char cell[TD_BANDS_CELL_MAX], *buf = NULL;
	(void)state;
	load("bands3.truck", &d);
	td_compute(&d, &r);
	td_bands_cell(cell, &r, TD_UNITS_US);
	{
		double a, b, c;
		char sp[8];
		assert_int_equal(sscanf(cell, "%lf..%lf %lf..%1s", &a, &b, &c, sp), 3);
		assert_true(a == r.root_mph[0] && b == r.root_mph[1] &&
		    c == r.root_mph[2]);
		assert_null(strchr(cell, ','));
		assert_true(cell[strlen(cell) - 1] == '.');
	}
	REPORT(buf, td_report_text(f_, &d, &r, "x"));
	assert_non_null(strstr(buf, "Stable again above (mph)                            353.705  unstable from 31.244 to 353.705 mph"));
	assert_non_null(strstr(buf, "Unstable again above (mph)                         2063.188  unstable at every higher speed"));
	free(buf);
	buf = NULL;
	REPORT(buf, td_report_json(f_, &d, &r, NULL));
	{
		json_error_t je;
		json_t *j = json_loads(buf, 0, &je), *b;
		assert_non_null(j);
		b = json_object_get(json_object_get(j, "results"), "unstable_bands");
		assert_int_equal(json_array_size(b), 2);
		assert_true(json_real_value(json_array_get(json_array_get(b, 0), 0)) ==
		    r.root_mph[0]);
		assert_true(json_real_value(json_array_get(json_array_get(b, 0), 1)) ==
		    r.root_mph[1]);
		assert_true(json_is_null(json_array_get(json_array_get(b, 1), 1)));
		json_decref(j);
	}
	free(buf);
	buf = NULL;
	/* in SI, km/h */
	d.units = TD_UNITS_SI;
	REPORT(buf, td_report_json(f_, &d, &r, NULL));
	assert_non_null(strstr(buf, "\"unstable_bands\": [[50.28293541893"));
	free(buf);
	td_bands_cell(cell, &r, TD_UNITS_SI);
	assert_true(strncmp(cell, "50.28293541893", 14) == 0);
	/* four roots: two closed bands */
	r.nroots = 4;
	r.root_mph[3] = 3000;
	assert_int_equal(td_unstable_bands(&r), 2);
	td_bands_cell(cell, &r, TD_UNITS_US);
	assert_non_null(strstr(cell, "..3000"));
	assert_true(cell[strlen(cell) - 1] == '0');
	d.units = TD_UNITS_US;
	buf = NULL;
	REPORT(buf, td_report_text(f_, &d, &r, "x"));
	assert_non_null(strstr(buf, "unstable from 2063.188 to 3000.000 mph"));
	assert_non_null(strstr(buf, "Stable again above (mph)                           3000.000"));
	free(buf);
	/* stable at every speed: an empty cell and an empty list */
	td_design_default(&d);
	d.v[TD_P_CONING_RATIO] = 0;
	td_compute(&d, &r);
	assert_int_equal(td_bands_cell(cell, &r, TD_UNITS_US), 0);
	buf = NULL;
	REPORT(buf, td_report_json(f_, &d, &r, NULL));
	assert_non_null(strstr(buf, "\"unstable_bands\": []"));
	free(buf);
}

/* The damping plot reaches past the last edge and marks every band. */
static void
test_band_plot(void **state)
{
	static struct td_plot p;
	static char text[1 << 16];
	struct td_design d;
	struct td_results r;
	(void)state;
	load("bands3.truck", &d);
	td_compute(&d, &r);
	td_plot_damping(&d, &r, 201, &p);
	assert_int_equal(p.nband, 2);
	assert_true(p.band[0][0] == r.root_mph[0] && p.band[0][1] == r.root_mph[1]);
	assert_true(p.band[1][0] == r.root_mph[2] && p.band[1][1] == p.xmax);
	assert_true(p.x[p.n - 1] >= r.root_mph[2]);
	/* critical, stable above, unstable above, maximum */
	assert_int_equal(p.nv, 4);
	assert_non_null(strstr(p.vline[1].label, "stable above 353.7"));
	assert_non_null(strstr(p.vline[2].label, "unstable above 2063.2"));
	assert_true(td_plot_text(&p, 160, 24, 0, text, sizeof(text)) > 0);
	assert_non_null(strstr(text, "= unstable"));
	assert_non_null(strstr(text, "=========="));
	{
		char *svg = NULL;
		REPORT(svg, td_plot_svg(f_, &p));
		assert_non_null(strstr(svg, "<title>unstable band</title>"));
		free(svg);
	}
}

/* ---- Eq. 1-3: the damped vertical frequency ---- */

static void
test_damped_vertical(void **state)
{
	struct td_design d;
	struct td_results r;
	double kv = 2550, mc = 71820 / 386.0, dv = 250, fd;
	char *buf = NULL;
	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	/* without the input: 30 % of critical, Eq. 3 (f_d = .3036 sqrt(K/M)) */
	assert_true(r.vertical_zeta_assumed && r.vertical_oscillates);
	assert_true(r.vertical_zeta == 0.3);
	/* the printed .3036 is sqrt(0.91)/pi = 0.30365 cut to 4 digits */
	assert_float_equal(r.damped_vertical_hz, 0.3036 * sqrt(kv / mc), 2e-4);
	assert_float_equal(r.damped_vertical_hz,
	    sqrt(0.91) / TD_PI * sqrt(kv / mc), 1e-12);
	REPORT(buf, td_report_text(f_, &d, &r, "x"));
	assert_non_null(strstr(buf, "Damped vertical frequency (Hz)                        1.124  at 30 % of critical damping (assumed, Eq. 3)"));
	free(buf);
	/* given: Eq. 2 as printed, and zeta = D_V / sqrt(K_V M_c) */
	td_design_set(&d, TD_P_VERTICAL_DAMPING, dv);
	td_compute(&d, &r);
	fd = sqrt(kv / mc - (dv / mc) * (dv / mc)) / TD_PI;
	assert_false(r.vertical_zeta_assumed);
	assert_float_equal(r.damped_vertical_hz, fd, 1e-12);
	assert_float_equal(r.vertical_zeta, dv / sqrt(kv * mc), 1e-15);
	assert_true(r.vertical_hz == td_vertical_hz(&d)); /* unchanged */
	/* critical and above: no oscillation, said in words, never NaN */
	for (double f = 1; f <= 1e6; f *= 10) {
		td_design_set(&d, TD_P_VERTICAL_DAMPING, f * sqrt(kv * mc));
		td_compute(&d, &r);
		assert_false(r.vertical_oscillates);
		buf = NULL;
		REPORT(buf, td_report_text(f_, &d, &r, "x"));
		assert_non_null(strstr(buf, "none  no oscillation: damping ratio"));
		assert_null(strstr(buf, "nan"));
		free(buf);
		buf = NULL;
		REPORT(buf, td_report_json(f_, &d, &r, NULL));
		assert_non_null(strstr(buf, "\"damped_vertical_hz\": null"));
		assert_non_null(strstr(buf, "\"vertical_damping\": "));
		free(buf);
	}
	/* zero damping: the undamped frequency */
	td_design_set(&d, TD_P_VERTICAL_DAMPING, 0);
	td_compute(&d, &r);
	assert_true(r.damped_vertical_hz == r.vertical_hz);
}

/* ---- Eq. 21-22: the side bearers ---- */

static const char *const sb_lines[] = {
	"car_weight = 71820", "truck_weight = 12000", "unsprung_weight = 4000",
	"car_roll_radius = 50", "truck_yaw_radius = 30",
	"vertical_spring_spacing = 71", "cg_to_lateral_spring = 29",
	"wheel_diameter = 28", "track_gauge = 59", "wheel_base = 82",
	"coning_ratio = 0.05", "level_valves = 3", "vertical_spring_rate = 2550",
	"roll_spring_rate = 1693.9", "lateral_spring_rate = 2066",
	"lateral_damping = 413",
};

/* The Table 1 preset without its yaw lines, then extra. */
static int
parse_sb(const char *extra, struct td_design *d, struct td_error *err)
{
	char text[4096];
	size_t n = 0;

	for (size_t i = 0; i < sizeof(sb_lines) / sizeof(sb_lines[0]); i++)
		n += (size_t)snprintf(text + n, sizeof(text) - n, "%s\n", sb_lines[i]);
	n += (size_t)snprintf(text + n, sizeof(text) - n, "%s", extra);
	return td_preset_parse(text, n, "t.truck", d, err);
}

static void
expect_error(const char *extra, const char *msg)
{
	expect_parse_error(parse_sb, extra, msg);
}

static void
test_sidebearers(void **state)
{
	struct td_design d, back;
	struct td_results r, t1;
	struct td_error err;
	char text[16384];
	int len;
	(void)state;
	assert_int_equal(parse_sb("sidebearer_stiffness = 423.2\n"
	    "sidebearer_damping = 608.8\nsidebearer_spacing = 50\n", &d, &err), 0);
	/* K_theta = 2 K_L L^2 = 2 x 423.2 x 25^2, D_theta = 2 D_L L^2 */
	assert_true(d.v[TD_P_YAW_SPRING_RATE] == 529000);
	assert_true(d.v[TD_P_YAW_DAMPING] == 761000);
	assert_int_equal(td_input_derived(&d, TD_P_YAW_SPRING_RATE),
	    TD_P_SIDEBEARER_STIFFNESS);
	assert_int_equal(td_input_derived(&d, TD_P_YAW_DAMPING),
	    TD_P_SIDEBEARER_DAMPING);
	assert_int_equal(td_input_derived(&d, TD_P_LATERAL_DAMPING), 0);
	/* the same truck as Table 1 */
	td_compute(&d, &r);
	{
		struct td_design t;
		td_design_default(&t);
		td_compute(&t, &t1);
		assert_true(r.hunting_mph == t1.hunting_mph);
	}
	/* written with the derived values as comments only, read back */
	len = td_preset_format(&d, text, sizeof(text));
	assert_true(len > 0);
	assert_null(strstr(text, "\nyaw_spring_rate ="));
	assert_null(strstr(text, "\nyaw_damping ="));
	assert_non_null(strstr(text, "529000, derived from the side bearers as 2 K_L L^2 (Eq. 21)"));
	assert_non_null(strstr(text, "\nsidebearer_spacing = 50\n"));
	assert_int_equal(td_preset_parse(text, (size_t)len, "w.truck", &back, &err), 0);
	assert_memory_equal(back.v, d.v, sizeof(d.v));
	assert_memory_equal(back.has, d.has, sizeof(d.has));
	/* and in SI */
	td_design_set_units(&d, TD_UNITS_SI);
	len = td_preset_format(&d, text, sizeof(text));
	assert_non_null(strstr(text, "\nsidebearer_spacing = 1270 mm\n"));
	assert_int_equal(td_preset_parse(text, (size_t)len, "w.truck", &back, &err), 0);
	assert_memory_equal(back.v, d.v, sizeof(d.v));
	/* only the stiffness from the side bearers: the damping is direct */
	assert_int_equal(parse_sb("sidebearer_stiffness = 400\nsidebearer_spacing = 40\n"
	    "yaw_damping = 761000\n", &d, &err), 0);
	assert_true(d.v[TD_P_YAW_SPRING_RATE] == 2 * 400 * 20.0 * 20.0);
	assert_int_equal(td_input_derived(&d, TD_P_YAW_DAMPING), 0);
	/* the errors, each on its line */
	expect_error("yaw_spring_rate = 529000\nyaw_damping = 761000\n"
	    "sidebearer_stiffness = 400\nsidebearer_spacing = 40\n",
	    "t.truck:19: sidebearer_stiffness and yaw_spring_rate (line 17) give "
	    "the same value, yaw_spring_rate = 2 K_L L^2 (Eq. 21) of the side "
	    "bearers: give one of them");
	expect_error("sidebearer_damping = 1\nyaw_spring_rate = 1\n"
	    "sidebearer_spacing = 40\nyaw_damping = 761000\n",
	    "t.truck:20: yaw_damping and sidebearer_damping (line 17)");
	expect_error("sidebearer_stiffness = 400\nyaw_damping = 761000\n",
	    "t.truck:17: sidebearer_stiffness needs sidebearer_spacing (2L)");
	expect_error("yaw_spring_rate = 1\nyaw_damping = 761000\n"
	    "sidebearer_spacing = 40\n",
	    "t.truck:19: sidebearer_spacing is used only with");
	expect_error("sidebearer_stiffness = 1e12\nsidebearer_spacing = 1e9\n"
	    "yaw_damping = 761000\n", "t.truck:17: yaw_spring_rate derived from "
	    "the side bearers, 2 K_L L^2 (Eq. 21) = 5e+29, is out of range; "
	    "allowed: 0, or 0.1 to 1e18 in-lb/rad/truck");
	expect_error("yaw_damping = 761000\n", "t.truck: missing 1 key: yaw_spring_rate");
	expect_error("yaw_spring_rate = 1\nyaw_damping = 1\nvertical_damping = -1\n",
	    "t.truck:19: vertical_damping = -1 is out of range; allowed: 0, or "
	    "1e-4 to 1e12 lb-sec/in/spring");
	expect_error("yaw_spring_rate = 1\nyaw_damping = 1\nvertical_damping = 1\n"
	    "vertical_damping = 2\n", "t.truck:20: duplicate key 'vertical_damping'");
	expect_error("yaw_spring_rate = 1\nyaw_damping = 1\nvertical_dampin = 1\n",
	    "did you mean 'vertical_damping'?");
}

/* --set and the library's setter: a value given for a derived input
 * replaces the side-bearer form. */
static void
test_set_optional(void **state)
{
	struct td_design d;
	struct td_error err;
	char msg[512];
	int id;
	double v;
	(void)state;
	assert_int_equal(parse_sb("sidebearer_stiffness = 423.2\n"
	    "sidebearer_spacing = 50\nyaw_damping = 761000\n", &d, &err), 0);
	assert_int_equal(td_arg_set("yaw_spring_rate=500000", &id, &v, msg,
	    sizeof(msg)), 0);
	td_design_set(&d, id, v);
	assert_true(d.v[TD_P_YAW_SPRING_RATE] == 500000);
	assert_false(td_input_present(&d, TD_P_SIDEBEARER_STIFFNESS));
	assert_false(td_input_present(&d, TD_P_SIDEBEARER_SPACING));
	assert_int_equal(td_design_check(&d, msg, sizeof(msg)), 0);
	/* optional keys on the command line, with units */
	assert_int_equal(td_arg_set("sidebearer_spacing=1.27 m", &id, &v, msg,
	    sizeof(msg)), 0);
	assert_true(v == 50);
	assert_int_equal(td_arg_set("sidebearer_spacing=1270 mm", &id, &v, msg,
	    sizeof(msg)), 0);
	td_design_set(&d, id, v);
	assert_int_not_equal(td_design_check(&d, msg, sizeof(msg)), 0);
	assert_non_null(strstr(msg, "sidebearer_spacing is used only with"));
	assert_int_equal(td_arg_set("sidebearer_damping=608.8", &id, &v, msg,
	    sizeof(msg)), 0);
	td_design_set(&d, id, v);
	assert_int_equal(td_design_check(&d, msg, sizeof(msg)), 0);
	assert_float_equal(d.v[TD_P_YAW_DAMPING], 761000, 1e-6);
	assert_int_equal(td_arg_set("vertical_dampng=1", &id, &v, msg,
	    sizeof(msg)), TD_ST_USAGE);
	assert_non_null(strstr(msg, "did you mean 'vertical_damping'?"));
	/* a derived value changed directly in v[] (as a client might) is saved
	 * as a value of its own, and the file stays valid */
	{
		struct td_design e, back;
		struct td_error err2;
		char text[16384];
		int len;
		assert_int_equal(parse_sb("sidebearer_stiffness = 423.2\n"
		    "sidebearer_spacing = 50\nyaw_damping = 761000\n", &e, &err2), 0);
		e.v[TD_P_YAW_SPRING_RATE] = 600000;
		assert_int_equal(td_input_derived(&e, TD_P_YAW_SPRING_RATE), 0);
		assert_false(td_input_in_effect(&e, TD_P_SIDEBEARER_STIFFNESS));
		assert_false(td_input_in_effect(&e, TD_P_SIDEBEARER_SPACING));
		assert_int_equal(td_design_check(&e, msg, sizeof(msg)), 0);
		len = td_preset_format(&e, text, sizeof(text));
		assert_non_null(strstr(text, "\nyaw_spring_rate = 600000\n"));
		assert_null(strstr(text, "sidebearer"));
		assert_int_equal(td_preset_parse(text, (size_t)len, "w.truck", &back,
		    &err2), 0);
		assert_true(back.v[TD_P_YAW_SPRING_RATE] == 600000);
	}
	/* removing an optional input */
	td_design_unset(&d, TD_P_SIDEBEARER_DAMPING);
	assert_false(td_input_present(&d, TD_P_SIDEBEARER_DAMPING));
	assert_float_equal(d.v[TD_P_YAW_DAMPING], 761000, 1e-6);
}

/* CSV: the optional columns come last; --table reads them back, an empty
 * cell meaning absent. */
static void
test_optional_csv(void **state)
{
	struct td_design d;
	struct td_results r;
	char row[TD_CSV_ROW_MAX], *head = NULL;
	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	td_csv_row(row, &d, &r, NULL);
	assert_non_null(strstr(row, ",assumed,67.43746616186156..,,,,\n"));
	td_design_set(&d, TD_P_VERTICAL_DAMPING, 250);
	td_compute(&d, &r);
	td_csv_row(row, &d, &r, NULL);
	assert_non_null(strstr(row, ",given,67.43746616186156..,250,,,\n"));
	d.units = TD_UNITS_SI;
	REPORT(head, td_csv_header(f_, &d));
	assert_non_null(strstr(head, ",unstable_bands,vertical_damping (N·s/mm),"
	    "sidebearer_stiffness (N/mm),sidebearer_damping (N·s/mm),"
	    "sidebearer_spacing (mm)\n"));
	free(head);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_one_band),
		cmocka_unit_test(test_two_roots),
		cmocka_unit_test(test_three_roots),
		cmocka_unit_test(test_never_four_roots),
		cmocka_unit_test(test_band_writers),
		cmocka_unit_test(test_band_plot),
		cmocka_unit_test(test_damped_vertical),
		cmocka_unit_test(test_sidebearers),
		cmocka_unit_test(test_set_optional),
		cmocka_unit_test(test_optional_csv),
	};
	return cmocka_run_group_tests_name("bands and optional inputs", tests,
	    NULL, NULL);
}
