/* The headless modes that compute designs: --batch, --table, --sweep
 * and --compare. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "td_args.h"
#include "td_paths.h"
#include "td_preset.h"
#include "td_stream.h"

#include "cli.h"

int
run_batch(const struct options *o)
{
	struct td_design d;
	struct td_results r;
	char source[TD_PATH_MAX];
	enum td_units file_units;
	int rc;

	cli_load_design(o, &d, source, sizeof(source));
	file_units = d.units;
	td_compute(&d, &r);
	cli_show_units(o, &d);
	switch (o->format) {
	case TD_FMT_JSON:
		td_report_json(stdout, &d, &r, NULL);
		break;
	case TD_FMT_CSV: {
		char row[TD_CSV_ROW_MAX];
		size_t len = td_csv_row(row, &d, &r, NULL);
		td_csv_header(stdout, d.units);
		fwrite(row, 1, len, stdout);
		break;
	}
	case TD_FMT_MARKDOWN:
		td_report_markdown(stdout, &d, &r, source);
		break;
	default:
		td_report_text(stdout, &d, &r, source);
		break;
	}
	rc = cli_finish_output();
	return rc ? rc : cli_write_design(o, &d, file_units);
}

int
run_table(const struct options *o)
{
	struct td_design base;
	char source[TD_PATH_MAX];
	const char *fname = strcmp(o->table, "-") == 0 ? "<stdin>" : o->table;
	FILE *in;
	int rc;

	cli_load_design(o, &base, source, sizeof(source));
	base.units = o->units;
	if (strcmp(o->table, "-") == 0) {
		in = stdin;
	} else {
		struct stat st;
		in = fopen(o->table, "r");
		if (!in) {
			fprintf(stderr, "%s: %s: cannot open: %s\n", cli_progname,
			    o->table, strerror(errno));
			return TD_EX_NOINPUT;
		}
		if (fstat(fileno(in), &st) == 0 && S_ISDIR(st.st_mode)) {
			fprintf(stderr, "%s: %s: is a directory, not a CSV file\n",
			    cli_progname, o->table);
			fclose(in);
			return TD_EX_NOINPUT;
		}
	}
	rc = td_stream_table(&(struct td_stream){ .progname = cli_progname,
	    .name = fname, .base = &base, .out = stdout, .err = stderr }, in);
	if (in != stdin)
		fclose(in);
	return cli_finish_output() ? TD_EX_IOERR : rc;
}

int
run_sweep(const struct options *o)
{
	struct td_design base;
	struct td_sweep sw;
	char source[TD_PATH_MAX], msg[512];
	int rc;

	if (td_arg_sweep(o->sweep, &sw, msg, sizeof(msg)) != 0)
		cli_usage_error("%s", msg);
	cli_load_design(o, &base, source, sizeof(source));
	base.units = o->units;
	rc = td_stream_sweep(&(struct td_stream){ .progname = cli_progname,
	    .base = &base, .out = stdout, .err = stderr }, &sw);
	return cli_finish_output() ? TD_EX_IOERR : rc;
}

int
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
