/* --compare A B: two designs side by side. */
#include <stdio.h>

#include "td_paths.h"

#include "cli.h"

static int
run_compare(const struct options *o)
{
	struct options oa = *o, ob = *o;
	struct td_design a, b;
	char sa[TD_PATH_MAX], sb[TD_PATH_MAX];

	ob.preset = o->preset2;
	cli_load_design(&oa, &a, sa, sizeof(sa));
	cli_load_design(&ob, &b, sb, sizeof(sb));
	cli_show_units(o, &a);
	cli_show_units(o, &b);
	td_compare_report(stdout, o->format, &a, sa, &b, sb);
	return cli_finish_output();
}

static void
check_compare(const struct options *o)
{
	if (!o->preset2)
		cli_usage_error("%s needs two presets, A and B", "--compare");
}

const struct cli_mode cmd_compare = {
	.name = "compare",
	.takes = CLI_DESIGN | CLI_OPT(CLI_O_FORMAT),
	.formats = CLI_FMT_TEXT_CSV_JSON,
	.presets = 2,
	.usage = "--compare A B",
	.help = "two designs side by side",
	.check = check_compare,
	.run = run_compare,
};
