/* --solve KEY --target OUTPUT=VALUE: the value of one input that meets a
 * target, and --write. */
#include <stdio.h>
#include <string.h>

#include "td_args.h"
#include "td_error.h"
#include "td_human.h"
#include "td_paths.h"
#include "td_solve.h"

#include "cli.h"

/* --target OUTPUT=VALUE|>=VALUE|<=VALUE: its own option. */
static const char *target;

static const struct cli_option options[] = {
	{ "target", NULL, 0, "OUTPUT=VALUE|>=VALUE|<=VALUE", NULL, 0, NULL, 0,
	  &target },
};

static int
run_solve(const struct options *o)
{
	struct td_design d;
	struct td_results r;
	struct td_target t;
	struct td_solution sol;
	char source[TD_PATH_MAX], msg[512], tt[128], from[TD_NUM_BUF], to[TD_NUM_BUF];
	char line[512], shown[TD_ORIGIN_MAX];
	int id = td_input_findn(o->arg, strlen(o->arg)), had;
	enum td_units file_units;
	double old;

	if (id < 0) {
		td_unknown_key_msg("--solve: ", o->arg, strlen(o->arg),
		    msg, sizeof(msg));
		cli_usage_error("%s", msg);
	}
	if (td_arg_target(target, &t, msg, sizeof(msg)) != 0)
		cli_usage_error("%s", msg);
	cli_load_design(o, &d, source, sizeof(source));
	file_units = d.units;
	td_target_text(&t, tt, sizeof(tt));
	switch (td_solve(&d, id, &t, &sol)) {
	case TD_SOLVE_UNREACHABLE:
	case TD_SOLVE_NO_EFFECT:
		fprintf(stderr, "%s: %s\n", cli_progname, sol.msg);
		return TD_ST_FAIL;
	default:
		break;
	}
	old = d.v[id];
	had = td_input_present(&d, id);
	td_design_set(&d, id, sol.value);
	td_compute(&d, &r);
	cli_show_units(o, &d);
	/* in the units shown, as the report shows them */
	if (had)
		td_num_column(td_to_units(old, td_params[id].dim, d.units), -1,
		    TD_NUM_BUF - 1, from);
	else
		snprintf(from, sizeof(from), "(not given)");
	td_num_column(td_to_units(sol.value, td_params[id].dim, d.units), -1,
	    TD_NUM_BUF - 1, to);
	if (d.units == TD_UNITS_SI) {
		char num[TD_NUM_BUF];
		td_num_column(td_to_units(t.value, td_rfields[t.field].dim, d.units),
		    -1, TD_NUM_BUF - 1, num);
		snprintf(tt, sizeof(tt), "%s %s %s", td_rfield_name(t.field, d.units),
		    t.op == TD_TGT_EQ ? "=" : t.op == TD_TGT_GE ? ">=" : "<=", num);
	}
	if (sol.status == TD_SOLVE_ALREADY)
		snprintf(line, sizeof(line), "Target %s is already met: %s stays %s "
		    "%s.", tt, td_params[id].key, from, td_param_unit(id, d.units));
	else if (!had)
		snprintf(line, sizeof(line), "Target %s: %s %s -> %s %s", tt,
		    td_params[id].key, from, to, td_param_unit(id, d.units));
	else
		snprintf(line, sizeof(line), "Target %s: %s %s -> %s %s (%+.2f%%)",
		    tt, td_params[id].key, from, to, td_param_unit(id, d.units),
		    old != 0 ? 100 * (sol.value - old) / old : 0.0);
	if (o->format == TD_FMT_JSON) {
		char extra[TD_ORIGIN_MAX + 512], num[TD_NUM_BUF];
		size_t n;
		td_num_format(sol.value, num);
		n = (size_t)snprintf(extra, sizeof(extra), "\"solve\": {\"key\": "
		    "\"%s\", \"value\": %s, \"target\": \"%s\", \"status\": "
		    "\"%s\"},\n ", td_params[id].key, num, tt,
		    sol.status == TD_SOLVE_ALREADY ? "already met" : "solved");
		cli_source_json(o, &d, source, extra + n, sizeof(extra) - n);
		td_report_json(stdout, &d, &r, extra);
	} else if (o->format == TD_FMT_CSV) {
		char row[TD_CSV_ROW_MAX];
		size_t len = td_csv_row(row, &d, &r, NULL);
		td_csv_header(stdout, &d);
		fwrite(row, 1, len, stdout);
	} else if (o->format == TD_FMT_MARKDOWN) {
		cli_source_text(o, &d, source, shown, sizeof(shown));
		fputs("**", stdout);
		td_md_text(stdout, line);
		fputs("**\n\n", stdout);
		td_report_markdown(stdout, &d, &r, shown);
	} else {
		cli_source_text(o, &d, source, shown, sizeof(shown));
		printf("%s\n\n", line);
		td_report_text(stdout, &d, &r, shown);
	}
	return cli_report_end(o, &d, file_units);
}

static void
check_solve(const struct options *o)
{
	if (!target)
		cli_usage_error("--solve %s needs --target OUTPUT=VALUE, >=VALUE "
		    "or <=VALUE", o->arg);
}

const struct cli_mode cmd_solve = {
	.name = "solve",
	.arg = "KEY",
	.takes = CLI_DESIGN | CLI_OPT(CLI_O_FORMAT) | CLI_WRITE,
	.opts = options,
	.nopts = sizeof(options) / sizeof(options[0]),
	.formats = CLI_FMT_TEXT_CSV_JSON | CLI_FMT(TD_FMT_MARKDOWN),
	.presets = 1,
	.usage = "--solve KEY --target OUTPUT=VALUE|>=VALUE|<=VALUE [PRESET]",
	.help = "the KEY value that meets the target",
	.check = check_solve,
	.run = run_solve,
};
