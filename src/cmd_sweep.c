/* --sweep KEY=FROM:TO:N: N designs with one input stepped, as CSV. */
#include <stdio.h>
#include <string.h>

#include "td_args.h"
#include "td_error.h"
#include "td_paths.h"

#include "cli.h"

static int
run_sweep(const struct options *o)
{
	struct td_design base, d;
	struct td_results r;
	struct td_sweep sw;
	char source[TD_PATH_MAX], msg[512];
	char fixed[TD_NPARAM][TD_NUM_BUF];
	int errors = 0, rc;

	if (td_arg_sweep_in(o->arg, o->units, &sw, msg, sizeof(msg)) != 0)
		cli_usage_error("%s", msg);
	cli_load_design(o, &base, source, sizeof(source));
	base.units = o->units;
	td_csv_header(stdout, base.units);
	/* every input but the swept one is the same on each row */
	for (int i = 0; i < TD_NPARAM; i++)
		if (i == sw.id)
			fixed[i][0] = '\0';
		else
			td_csv_input(fixed[i], &base, i);
	for (unsigned long long i = 0; i < sw.n; i++) {
		double v = td_from_units(td_sweep_value(&sw, i),
		    td_params[sw.id].dim, o->units);
		d = base;
		d.v[sw.id] = v;
		/* the base design is valid: only the swept input and the rule
		 * joining the two weights can fail */
		if (td_param_check(sw.id, v, msg, sizeof(msg)) != 0 ||
		    ((sw.id == TD_P_TRUCK_WEIGHT || sw.id == TD_P_UNSPRUNG_WEIGHT) &&
		    td_design_check(&d, msg, sizeof(msg)) != 0)) {
			unsigned char have[TD_NPARAM];
			memset(have, 1, sizeof(have));
			if (td_param_check(sw.id, v, msg, sizeof(msg)) != 0)
				have[sw.id] = 0;
			fprintf(stderr, "%s: --sweep row %llu: %s\n", cli_progname,
			    i + 1, msg);
			cli_write_row(&d, NULL, have);
			errors++;
		} else {
			td_compute(&d, &r);
			cli_write_row_fixed(&d, &r, NULL, fixed);
		}
		if (ferror(stdout))
			break;
	}
	rc = cli_finish_output();
	if (rc)
		return rc;
	return errors ? TD_EX_DATAERR : 0;
}

const struct cli_mode cmd_sweep = {
	.name = "sweep",
	.arg = "KEY=FROM:TO:N",
	.takes = CLI_DESIGN | CLI_OPT(CLI_O_FORMAT),
	.formats = CLI_FMT(TD_FMT_CSV),
	.writes = "CSV",
	.presets = 1,
	.usage = "--sweep KEY=FROM:TO:N [PRESET]",
	.help = "N designs with KEY from FROM to TO, as CSV",
	.run = run_sweep,
};
