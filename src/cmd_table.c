/* --table FILE|-: many designs, CSV in and CSV out, one row at a time. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "td_error.h"
#include "td_paths.h"
#include "td_table.h"

#include "cli.h"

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

static int
run_table(const struct options *o)
{
	struct td_design base;
	struct td_table table;
	char source[TD_PATH_MAX], msg[512];
	const char *fname = strcmp(o->arg, "-") == 0 ? "<stdin>" : o->arg;
	FILE *in;
	char *line = NULL;
	size_t cap = 0;
	ssize_t len;
	long lineno = 0;
	int errors = 0, rc;

	cli_load_design(o, &base, source, sizeof(source));
	base.units = o->units;
	if (strcmp(o->arg, "-") == 0) {
		in = stdin;
	} else {
		struct stat st;
		in = fopen(o->arg, "r");
		if (!in) {
			fprintf(stderr, "%s: %s: cannot open: %s\n", cli_progname,
			    o->arg, strerror(errno));
			return TD_EX_NOINPUT;
		}
		if (fstat(fileno(in), &st) == 0 && S_ISDIR(st.st_mode)) {
			fprintf(stderr, "%s: %s: is a directory, not a CSV file\n",
			    cli_progname, o->arg);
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

const struct cli_mode cmd_table = {
	.name = "table",
	.arg = "FILE|-",
	.takes = CLI_DESIGN | CLI_OPT(CLI_O_FORMAT),
	.formats = CLI_FMT(TD_FMT_CSV),
	.writes = "CSV",
	.presets = 1,
	.usage = "--table FILE|- [PRESET]",
	.help = "many designs: CSV in, CSV out",
	.run = run_table,
};
