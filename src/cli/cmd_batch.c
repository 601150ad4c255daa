/* --batch: the report of one design, as text, CSV, JSON or Markdown, and
 * --write.  A value outside its typical range is warned about on standard
 * error; the run still succeeds. */
#include <stdio.h>

#include "td_paths.h"
#include "td_typical.h"

#include "cli.h"

static int
run_batch(const struct options *o)
{
	struct td_design d;
	struct td_results r;
	char source[TD_PATH_MAX], shown[TD_ORIGIN_MAX];
	enum td_units file_units;

	cli_load_design(o, &d, source, sizeof(source));
	file_units = d.units;
	td_compute(&d, &r);
	cli_show_units(o, &d);
	{
		struct td_warning w[TD_NPARAM + 4];
		int n = td_design_warnings(&d, w, TD_NPARAM + 4);
		for (int i = 0; i < n && i < TD_NPARAM + 4; i++)
			fprintf(stderr, "%s: warning: %s\n", cli_progname, w[i].text);
	}
	switch (o->format) {
	case TD_FMT_JSON:
		cli_source_json(o, &d, source, shown, sizeof(shown));
		td_report_json(stdout, &d, &r, shown);
		break;
	case TD_FMT_CSV: {
		char row[TD_CSV_ROW_MAX];
		size_t len = td_csv_row(row, &d, &r, NULL);
		td_csv_header(stdout, &d);
		fwrite(row, 1, len, stdout);
		break;
	}
	case TD_FMT_MARKDOWN:
		cli_source_text(o, &d, source, shown, sizeof(shown));
		td_report_markdown(stdout, &d, &r, shown);
		break;
	default:
		cli_source_text(o, &d, source, shown, sizeof(shown));
		td_report_text(stdout, &d, &r, shown);
		break;
	}
	return cli_report_end(o, &d, file_units);
}

const struct cli_mode cmd_batch = {
	.name = "batch",
	.letter = 'b',
	.takes = CLI_DESIGN | CLI_OPT(CLI_O_FORMAT) | CLI_WRITE,
	.formats = CLI_FMT_TEXT_CSV_JSON | CLI_FMT(TD_FMT_MARKDOWN),
	.presets = 1,
	.usage = "--batch [PRESET]",
	.help = "print the report and exit",
	.run = run_batch,
};
