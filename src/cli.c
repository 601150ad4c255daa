/* What the command line's modes share: the program's name in messages,
 * usage errors, the base design (PRESET, then --set), the units results
 * are shown in, --write, CSV rows, the optimiser's problem, and the end
 * of the output. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_args.h"
#include "td_error.h"
#include "td_optimize.h"
#include "td_paths.h"
#include "td_preset.h"

#include "cli.h"

const char *cli_progname = "truckdyn";

void
cli_usage_error(const char *fmt, ...)
{
	va_list ap;

	fprintf(stderr, "%s: ", cli_progname);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\nTry '%s --help' for more information.\n", cli_progname);
	exit(TD_EX_USAGE);
}

/* Reads the base design: PRESET or the built-in truck, then --set. */
void
cli_load_design(const struct options *o, struct td_design *d, char *source,
    size_t size)
{
	struct td_error err;
	char msg[512];

	if (o->preset) {
		char why[TD_PATH_MAX + 256];
		if (td_preset_resolve(o->preset, source, size, why,
		    sizeof(why)) != 0) {
			fprintf(stderr, "%s: %s: %s\n", cli_progname, o->preset, why);
			exit(TD_EX_NOINPUT);
		}
		if (td_preset_load(source, d, &err) != 0) {
			fprintf(stderr, "%s", err.msg);
			exit(err.code);
		}
	} else {
		td_design_default(d);
		snprintf(source, size, "built-in");
	}

	for (int i = 0; i < o->nsets; i++) {
		int id, rc;
		double v;
		rc = td_arg_set_in(o->sets[i], o->units, &id, &v, msg, sizeof(msg));
		if (rc == TD_EX_USAGE)
			cli_usage_error("%s", msg);
		if (rc != 0) {
			fprintf(stderr, "%s: %s\n", cli_progname, msg);
			exit(rc);
		}
		td_design_set(d, id, v);
	}
	if (td_design_check(d, msg, sizeof(msg)) != 0) {
		fprintf(stderr, "%s: %s: %s\n", cli_progname, source, msg);
		exit(TD_EX_DATAERR);
	}
}

/* Output that cannot be written ends the run: quietly on a closed pipe. */
int
cli_finish_output(void)
{
	if (fflush(stdout) == 0 && !ferror(stdout))
		return 0;
	if (errno != EPIPE)
		fprintf(stderr, "%s: cannot write output: %s\n", cli_progname,
		    strerror(errno));
	return TD_EX_IOERR;
}

/* The units results are shown in: --units, else the thesis's units for
 * machine-readable output (so its names and units are the documented
 * ones) and the preset's own units for people. */
void
cli_show_units(const struct options *o, struct td_design *d)
{
	if (o->units_set)
		d->units = o->units;
	else if (o->format == TD_FMT_CSV || o->format == TD_FMT_JSON)
		d->units = TD_UNITS_US;
}

/* --write: saves the design in --units, else in the preset's own units.
 * Returns the exit code. */
int
cli_write_design(const struct options *o, const struct td_design *shown,
    enum td_units file_units)
{
	struct td_design d = *shown;
	struct td_error err;

	if (!o->write)
		return 0;
	d.units = file_units;
	if (o->units_set)
		td_design_set_units(&d, o->units);
	if (td_preset_save(o->write, &d, &err) != 0) {
		fprintf(stderr, "%s: %s", cli_progname, err.msg);
		return err.code;
	}
	return 0;
}

int
cli_write_row_fixed(const struct td_design *d, const struct td_results *r,
    const unsigned char *have, char (*fixed)[TD_NUM_BUF])
{
	char row[TD_CSV_ROW_MAX];
	size_t n = td_csv_row_fixed(row, d, r, have, fixed);
	return fwrite(row, 1, n, stdout) == n ? 0 : -1;
}

int
cli_write_row(const struct td_design *d, const struct td_results *r,
    const unsigned char *have)
{
	return cli_write_row_fixed(d, r, have, NULL);
}

void
cli_opt_problem(const struct options *o, const char *objective,
    struct td_opt_problem *p)
{
	char msg[512];

	td_opt_problem_init(p);
	if (objective &&
	    td_opt_parse_objective(objective, &p->obj, msg, sizeof(msg)) != 0)
		cli_usage_error("%s", msg);
	for (int i = 0; i < o->nvaries; i++) {
		struct td_opt_var v;
		if (td_opt_parse_vary(o->varies[i], o->units, &v, msg,
		    sizeof(msg)) != 0 || td_opt_add_var(p, &v, msg, sizeof(msg)) != 0)
			cli_usage_error("%s", msg);
	}
	for (int i = 0; i < o->nrequires; i++) {
		struct td_target t;
		if (td_opt_parse_require(o->requires[i], &t, msg, sizeof(msg)) != 0 ||
		    td_opt_add_require(p, &t, msg, sizeof(msg)) != 0)
			cli_usage_error("%s", msg);
	}
	p->no_bands = o->no_bands;
}
