/* The check that every result of a valid design is finite, or reported
 * in words: shared by the whole-range test (test_finite.c) and the
 * fuzz target fuzz_design.c.  The optional inputs are drawn the same way,
 * each present or not.
 *
 * A design is built from numbers u in [0, 1], one per input: 0 and 1 are
 * the ends of the input's range, and between them the value is spread on
 * a logarithmic scale, so that the corners and every decade are reached.
 * Every numeric result, every mode at and around the critical speed, the
 * sensitivity table and each report (text, JSON, CSV, Markdown, the
 * comparison with Table 1, the load cases) must carry no inf or NaN. */
#ifndef TD_FINITE_CHECK_H
#define TD_FINITE_CHECK_H

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "td_cases.h"
#include "td_params.h"
#include "td_physics.h"
#include "td_report.h"
#include "td_sens.h"

/* The value of input i at position u of its range; zero asks for 0
 * where the input allows it. */
static double
finite_value(int i, double u, int zero)
{
	const struct td_param *p = &td_params[i];

	if (p->kind == TD_INT)
		return p->min + floor(u * (p->max - p->min) + 0.5);
	if (zero && p->kind == TD_GE0)
		return 0;
	if (u <= 0)
		return p->min;
	if (u >= 1)
		return p->max;
	return exp(log(p->min) + (log(p->max) - log(p->min)) * u);
}

/* Whether text holds "inf" or "nan" as a word of its own (any case). */
static int
finite_text_bad(const char *s)
{
	for (const char *p = s; *p; p++) {
		if (p > s && isalpha((unsigned char)p[-1]))
			continue;
		if ((strncasecmp(p, "inf", 3) == 0 || strncasecmp(p, "nan", 3) == 0) &&
		    !isalpha((unsigned char)p[3]))
			return 1;
		if (strncasecmp(p, "infinity", 8) == 0)
			return 1;
	}
	return 0;
}

/* Runs one report writer into memory and checks its text. */
#define FINITE_REPORT(why, size, what, call) do { \
	char *buf_ = NULL; \
	size_t len_ = 0; \
	FILE *f_ = open_memstream(&buf_, &len_); \
	if (!f_) \
		abort(); \
	call; \
	fclose(f_); \
	if (finite_text_bad(buf_)) { \
		snprintf(why, size, "%s report carries inf or NaN", what); \
		free(buf_); \
		return -1; \
	} \
	free(buf_); \
} while (0)

/* Draws the optional inputs of d from u[0..TD_NOPT) (u < 0: absent) and
 * zero[]: a side bearer's stiffness or damping brings the spacing with
 * it, so that most such designs are valid. */
static void
finite_optionals(struct td_design *d, const double *u, const int *zero)
{
	for (int k = 0; k < TD_NOPT; k++)
		if (u[k] >= 0)
			td_design_set(d, TD_NPARAM + k,
			    finite_value(TD_NPARAM + k, u[k], zero[k]));
	if ((td_input_present(d, TD_P_SIDEBEARER_STIFFNESS) ||
	    td_input_present(d, TD_P_SIDEBEARER_DAMPING)) &&
	    !td_input_present(d, TD_P_SIDEBEARER_SPACING))
		td_design_set(d, TD_P_SIDEBEARER_SPACING,
		    finite_value(TD_P_SIDEBEARER_SPACING, u[0] < 0 ? 0.5 : u[0], 0));
}

/* The load-case reports of d over two cases: as it is, and with the car
 * weight at the top of its range. */
static int
finite_cases(const struct td_design *d, char *why, size_t size)
{
	static struct td_design c;
	struct td_case_run run;
	char line[128];
	int id;

	c = *d;
	td_cases_clear(&c.cases);
	snprintf(line, sizeof(line), "car_weight = %.17g, %.17g",
	    d->v[TD_P_CAR_WEIGHT], td_params[TD_P_CAR_WEIGHT].max);
	if (d->v[TD_P_CAR_WEIGHT] == td_params[TD_P_CAR_WEIGHT].max)
		snprintf(line, sizeof(line), "car_weight = %.17g",
		    d->v[TD_P_CAR_WEIGHT]);
	if (td_cases_line(&c.cases, line, strlen(line), TD_UNITS_US, &id, why,
	    size) != 0)
		return -1;
	td_case_run_init(&run);
	if (td_cases_run(&c, &run) != 0)
		abort();
	for (int u = 0; u < 2; u++) {
		c.units = (enum td_units)u;
		FINITE_REPORT(why, size, "cases text", td_cases_text(f_, &c, &run));
		FINITE_REPORT(why, size, "cases JSON", td_cases_json(f_, &c, &run));
		FINITE_REPORT(why, size, "cases CSV", td_cases_csv(f_, &c, &run));
	}
	td_case_run_free(&run);
	return 0;
}

/* 0 when d (valid or not) is refused or gives finite results; else -1
 * with what went wrong. */
static int
finite_check(const struct td_design *d, int reports, char *why, size_t size)
{
	struct td_results r;
	struct td_sens_row rows[TD_SENS_MAX_ROWS];
	struct td_design t1;
	char msg[512];
	int n;

	if (td_design_check(d, msg, sizeof(msg)) != 0)
		return 0;
	td_compute(d, &r);
	for (int f = 0; f < TD_NRFIELD; f++) {
		double v;
		const char *s;
		for (int u = 0; u < 2; u++)
			if (td_result_field_in(&r, f, (enum td_units)u, &v, &s) == 1 &&
			    !isfinite(v)) {
				snprintf(why, size, "%s is not finite", td_rfields[f].name);
				return -1;
			}
	}
	for (int i = 0; i < r.nroots; i++)
		if (!isfinite(r.root_mph[i]) || !(r.root_mph[i] > 0)) {
			snprintf(why, size, "unstable band edge %d is not finite", i + 1);
			return -1;
		}
	if (r.hunting_status == TD_HUNT_CRITICAL) {
		static const double at[] = { 0.5, 0.999, 1.001, 2 };
		for (size_t k = 0; k < sizeof(at) / sizeof(at[0]); k++) {
			struct td_mode m[4];
			int nm = td_modes(d, r.hunting_ins * at[k], m);
			for (int j = 0; j < nm; j++)
				if (!isfinite(m[j].re) || !isfinite(m[j].im) ||
				    !isfinite(m[j].frequency_hz) ||
				    !isfinite(m[j].damping_ratio)) {
					snprintf(why, size, "a mode at %g x the critical "
					    "speed is not finite", at[k]);
					return -1;
				}
		}
	}
	if (!reports)
		return 0;
	n = td_sens_table(d, &r, 10, rows);
	for (int i = 0; i < n; i++)
		for (int o = 0; o < TD_NOUT; o++)
			if (rows[i].cell[o].valid && !isfinite(rows[i].cell[o].pct)) {
				snprintf(why, size, "sensitivity of %s is not finite",
				    td_params[rows[i].id].key);
				return -1;
			}
	td_design_default(&t1);
	for (int u = 0; u < 2; u++) {
		struct td_design s = *d;
		char row[TD_CSV_ROW_MAX];
		s.units = (enum td_units)u;
		FINITE_REPORT(why, size, "text", td_report_text(f_, &s, &r, "x"));
		FINITE_REPORT(why, size, "JSON", td_report_json(f_, &s, &r, NULL));
		FINITE_REPORT(why, size, "CSV", (td_csv_header(f_, &s),
		    fwrite(row, 1, td_csv_row(row, &s, &r, NULL), f_)));
		FINITE_REPORT(why, size, "Markdown",
		    td_report_markdown(f_, &s, &r, "x"));
		FINITE_REPORT(why, size, "sensitivity",
		    td_sens_text(f_, &s, rows, n, 10));
		FINITE_REPORT(why, size, "comparison", td_compare_report(f_,
		    TD_FMT_JSON, &t1, "built-in", &s, "x"));
	}
	return finite_cases(d, why, size);
}

#endif
