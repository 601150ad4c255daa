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
#include "td_table.h"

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

/* One data row of --table: its output row, and its messages on stderr.
 * Returns 0 when valid. */
static int
table_row(const struct td_table *t, const struct td_design *base, char *line,
    size_t len, const char *fname, long lineno)
{
	struct td_design d;
	struct td_results r;
	unsigned char have[TD_NPARAM];
	char msg[2048];

	if (td_table_row(t, base, line, len, &d, &r, have, msg, sizeof(msg)) == 0) {
		cli_write_row(&d, &r, NULL);
		return 0;
	}
	for (char *m = msg, *nl; m; m = nl ? nl + 1 : NULL) {
		nl = strchr(m, '\n');
		fprintf(stderr, "%s:%ld: %.*s\n", fname, lineno,
		    nl ? (int)(nl - m) : (int)strlen(m), m);
	}
	cli_write_row(&d, NULL, have);
	return -1;
}

static void
strip_eol(char *line, ssize_t *len)
{
	while (*len > 0 && (line[*len - 1] == '\n' || line[*len - 1] == '\r'))
		line[--*len] = '\0';
}

int
run_table(const struct options *o)
{
	struct td_design base;
	struct td_table table;
	char source[TD_PATH_MAX], msg[512];
	const char *fname = strcmp(o->table, "-") == 0 ? "<stdin>" : o->table;
	FILE *in;
	char *line = NULL;
	size_t cap = 0;
	ssize_t len;
	long lineno = 0;
	int errors = 0, rc;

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

	/* The header: input keys in any order; result columns are ignored so
	 * that output can be fed back in. */
	do {
		len = getline(&line, &cap, in);
		lineno++;
		if (len >= 0)
			strip_eol(line, &len);
	} while (len == 0);
	if (len < 0) {
		fprintf(stderr, "%s: %s: empty: expected a header line of input keys\n",
		    cli_progname, fname);
		free(line);
		if (in != stdin)
			fclose(in);
		return TD_EX_DATAERR;
	}
	if (td_table_header(&table, line, (size_t)len, o->units, msg,
	    sizeof(msg)) != 0) {
		fprintf(stderr, "%s:%ld: %s\n", fname, lineno, msg);
		free(line);
		if (in != stdin)
			fclose(in);
		return TD_EX_DATAERR;
	}

	td_csv_header(stdout, base.units);
	while ((len = getline(&line, &cap, in)) >= 0) {
		lineno++;
		strip_eol(line, &len);
		if (len == 0)
			continue;
		if (table_row(&table, &base, line, (size_t)len, fname, lineno) != 0)
			errors++;
		if (ferror(stdout))
			break;
	}
	if (ferror(in) && !ferror(stdout)) {
		fprintf(stderr, "%s: %s: read error: %s\n", cli_progname, fname,
		    strerror(errno));
		errors++;
	}
	free(line);
	if (in != stdin)
		fclose(in);
	rc = cli_finish_output();
	if (rc)
		return rc;
	return errors ? TD_EX_DATAERR : 0;
}

int
run_sweep(const struct options *o)
{
	struct td_design base, d;
	struct td_results r;
	struct td_sweep sw;
	char source[TD_PATH_MAX], msg[512];
	char fixed[TD_NPARAM][TD_NUM_BUF];
	int errors = 0, rc;

	if (td_arg_sweep(o->sweep, &sw, msg, sizeof(msg)) != 0)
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
