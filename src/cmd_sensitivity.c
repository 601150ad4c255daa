/* --sensitivity: the change of each result per input (the thesis's
 * Table 2), at the --step chosen. */
#include <stdio.h>

#include "td_paths.h"
#include "td_sens.h"

#include "cli.h"

static int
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

const struct cli_mode cmd_sensitivity = {
	.name = "sensitivity",
	.takes = CLI_DESIGN | CLI_OPT(CLI_O_FORMAT) | CLI_OPT(CLI_O_STEP),
	.formats = CLI_FMT_TEXT_CSV_JSON,
	.presets = 1,
	.usage = "--sensitivity [--step PCT] [PRESET]",
	.help = "change of each result per input (Table 2)",
	.run = run_sensitivity,
};
