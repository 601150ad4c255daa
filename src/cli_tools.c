/* The design tools and stability modes: --sensitivity, --solve, --locus
 * and --plot. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_args.h"
#include "td_paths.h"
#include "td_plot.h"
#include "td_preset.h"
#include "td_sens.h"
#include "td_solve.h"

#include "cli.h"

int
run_sensitivity(const struct options *o)
{
	struct td_design d;
	struct td_results r;
	struct td_sens_row rows[TD_SENS_MAX_ROWS];
	char source[TD_PATH_MAX];
	int n;

	cli_load_design(o, &d, source, sizeof(source));
	td_compute(&d, &r);
	cli_show_units(o, &d);
	n = td_sens_table(&d, &r, o->step_pct, rows);
	if (o->format == TD_FMT_CSV)
		td_sens_csv(stdout, rows, n);
	else if (o->format == TD_FMT_JSON)
		td_sens_json(stdout, &d, rows, n, o->step_pct);
	else
		td_sens_text(stdout, &d, rows, n, o->step_pct);
	return cli_finish_output();
}

int
run_solve(const struct options *o)
{
	struct td_design d;
	struct td_results r;
	struct td_target t;
	struct td_solution sol;
	char source[TD_PATH_MAX], msg[512], tt[128], from[TD_NUM_BUF], to[TD_NUM_BUF];
	int id = td_param_find(o->solve_key), rc;
	enum td_units file_units;
	double old;

	if (id < 0) {
		td_unknown_key_msg("--solve: ", o->solve_key, strlen(o->solve_key),
		    msg, sizeof(msg));
		cli_usage_error("%s", msg);
	}
	if (td_arg_target(o->target, &t, msg, sizeof(msg)) != 0)
		cli_usage_error("%s", msg);
	cli_load_design(o, &d, source, sizeof(source));
	file_units = d.units;
	td_target_text(&t, tt, sizeof(tt));
	switch (td_solve(&d, id, &t, &sol)) {
	case TD_SOLVE_UNREACHABLE:
	case TD_SOLVE_NO_EFFECT:
		fprintf(stderr, "%s: %s\n", cli_progname, sol.msg);
		return TD_EX_FAIL;
	default:
		break;
	}
	old = d.v[id];
	d.v[id] = sol.value;
	td_compute(&d, &r);
	cli_show_units(o, &d);
	/* in the units shown */
	snprintf(from, sizeof(from), "%.10g", td_to_units(old, td_params[id].dim, d.units));
	snprintf(to, sizeof(to), "%.10g", td_to_units(sol.value, td_params[id].dim,
	    d.units));
	if (d.units == TD_UNITS_SI) {
		snprintf(tt, sizeof(tt), "%s %s %.10g", td_rfield_name(t.field, d.units),
		    t.op == TD_TGT_EQ ? "=" : t.op == TD_TGT_GE ? ">=" : "<=",
		    td_to_units(t.value, td_rfields[t.field].dim, d.units));
	}
	if (o->format == TD_FMT_JSON) {
		char extra[512], num[TD_NUM_BUF];
		td_num_format(sol.value, num);
		snprintf(extra, sizeof(extra), "\"solve\": {\"key\": \"%s\", "
		    "\"value\": %s, \"target\": \"%s\", \"status\": \"%s\"}",
		    td_params[id].key, num, tt,
		    sol.status == TD_SOLVE_ALREADY ? "already met" : "solved");
		td_report_json(stdout, &d, &r, extra);
	} else if (o->format == TD_FMT_CSV) {
		char row[TD_CSV_ROW_MAX];
		size_t len = td_csv_row(row, &d, &r, NULL);
		td_csv_header(stdout, d.units);
		fwrite(row, 1, len, stdout);
	} else {
		if (sol.status == TD_SOLVE_ALREADY)
			printf("Target %s is already met: %s stays %s %s.\n\n", tt,
			    td_params[id].key, from, td_param_unit(id, d.units));
		else
			printf("Target %s: %s %s -> %s %s (%+.2f%%)\n\n", tt,
			    td_params[id].key, from, to, td_param_unit(id, d.units),
			    old != 0 ? 100 * (sol.value - old) / old : 0.0);
		td_report_text(stdout, &d, &r, source);
	}
	rc = cli_finish_output();
	return rc ? rc : cli_write_design(o, &d, file_units);
}

/* --locus FROM:TO:N: the eigenvalues over speed, one row each. */
int
run_locus(const struct options *o)
{
	struct td_design d;
	struct td_sweep sw;
	char source[TD_PATH_MAX], msg[512];
	int errors = 0;

	if (td_arg_locus(o->locus, &sw, msg, sizeof(msg)) != 0)
		cli_usage_error("%s", msg);
	cli_load_design(o, &d, source, sizeof(source));
	fputs("speed_mph,mode,real,imag,frequency_hz,damping_ratio\n", stdout);
	for (unsigned long long i = 0; i < sw.n && !ferror(stdout); i++) {
		double mph = td_sweep_value(&sw, i);
		struct td_mode m[4];
		char sp[TD_NUM_BUF];
		int n = td_modes(&d, mph / TD_MPH_PER_INS, m);
		td_num_format(mph, sp);
		if (n < 0) {
			fprintf(stderr, "%s: --locus: the eigenvalues at %s mph could "
			    "not be computed\n", cli_progname, sp);
			errors++;
			continue;
		}
		for (int k = 0; k < n; k++)
			for (int sign = 1; sign >= (m[k].oscillatory ? -1 : 1); sign -= 2) {
				char re[TD_NUM_BUF], im[TD_NUM_BUF], f[TD_NUM_BUF];
				char z[TD_NUM_BUF];
				td_num_format(m[k].re, re);
				td_num_format(sign * m[k].im, im);
				td_num_format(m[k].frequency_hz, f);
				td_num_format(m[k].damping_ratio, z);
				printf("%s,%s,%s,%s,%s,%s\n", sp, td_mode_name(m[k].kind),
				    re, im, f, z);
			}
	}
	{
		int rc = cli_finish_output();
		return rc ? rc : errors ? TD_EX_SOFTWARE : 0;
	}
}

/* Writes one plot as DIR/NAME.svg, atomically.  Returns the exit code. */
static int
write_plot(const char *dir, const char *name, const struct td_plot *p)
{
	char path[TD_PATH_MAX], *buf = NULL;
	size_t len = 0;
	struct td_error err;
	FILE *f;
	int rc;

	if ((size_t)snprintf(path, sizeof(path), "%s/%s.svg", dir, name) >=
	    sizeof(path)) {
		fprintf(stderr, "%s: --plot: path too long\n", cli_progname);
		return TD_EX_CANTCREAT;
	}
	f = open_memstream(&buf, &len);
	if (!f) {
		fprintf(stderr, "%s: out of memory\n", cli_progname);
		return TD_EX_SOFTWARE;
	}
	td_plot_svg(f, p);
	fclose(f);
	rc = td_atomic_write(path, buf, len, &err);
	free(buf);
	if (rc != 0) {
		fprintf(stderr, "%s: %s", cli_progname, err.msg);
		return err.code;
	}
	printf("%s\n", path);
	return 0;
}

/* --plot DIR: the damping plot and one result against one input. */
int
run_plot(const struct options *o)
{
	static struct td_plot p;
	struct td_design d;
	struct td_results r;
	char source[TD_PATH_MAX], name[128];
	const char *in = o->plot_input ? o->plot_input : "lateral_spring_rate";
	const char *out = o->plot_output ? o->plot_output : "hunting_mph";
	int id = td_param_find(in), field = td_result_findn(out, strlen(out)), rc;

	if (id < 0) {
		char msg[512];
		td_unknown_key_msg("--plot-input: ", in, strlen(in), msg, sizeof(msg));
		cli_usage_error("%s", msg);
	}
	if (field < 0 || td_rfields[field].is_text)
		cli_usage_error("--plot-output: '%s' is not a numeric result (such as "
		    "vertical_hz, roll_hz, roll_center_in, hunting_mph)", out);
	cli_load_design(o, &d, source, sizeof(source));
	td_compute(&d, &r);
	if (o->units_set)
		d.units = o->units;
	if (td_mkdirs(o->plot_dir) != 0) {
		fprintf(stderr, "%s: %s: cannot create the folder: %s\n", cli_progname,
		    o->plot_dir, strerror(errno));
		return TD_EX_CANTCREAT;
	}
	td_plot_damping(&d, &r, 241, &p);
	if ((rc = write_plot(o->plot_dir, "damping", &p)) != 0)
		return rc;
	td_plot_output(&d, id, field, 241, &p);
	snprintf(name, sizeof(name), "%s-vs-%s", out, in);
	if ((rc = write_plot(o->plot_dir, name, &p)) != 0)
		return rc;
	return cli_finish_output();
}
