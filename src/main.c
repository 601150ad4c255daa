/* The command line: option parsing and the headless modes (batch report,
 * --table, --sweep, --self-test).  The editor is started from here too. */
#include <errno.h>
#include <getopt.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "td_args.h"
#include "td_cli.h"
#include "td_csv.h"
#include "td_error.h"
#include "td_num.h"
#include "td_paths.h"
#include "td_plot.h"
#include "td_preset.h"
#include "td_report.h"
#include "td_sens.h"
#include "td_solve.h"
#include "td_table.h"
#include "td_tui.h"

enum mode {
	MODE_EDITOR, MODE_BATCH, MODE_TABLE, MODE_SWEEP, MODE_SELFTEST,
	MODE_SENS, MODE_SOLVE, MODE_COMPARE, MODE_LOCUS, MODE_PLOT
};

#define MAX_SETS 256

struct options {
	enum mode mode;
	int mode_set;
	enum td_format format;
	int format_set;
	const char *write;
	const char *table;
	const char *sweep;
	const char *preset;
	const char *preset2;   /* --compare B */
	const char *solve_key;
	const char *locus;
	const char *plot_dir;
	const char *plot_input;
	const char *plot_output;
	const char *target;
	double step_pct;
	const char *sets[MAX_SETS];
	int nsets;
	int no_color, no_mouse;
	enum td_units units;  /* of output, and of bare numbers on the line */
	int units_set;
};

static const char *progname = "truckdyn";

static void usage_error(const char *fmt, ...)
	__attribute__((format(printf, 1, 2), noreturn));

static void
usage_error(const char *fmt, ...)
{
	va_list ap;

	fprintf(stderr, "%s: ", progname);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\nTry '%s --help' for more information.\n", progname);
	exit(TD_EX_USAGE);
}

static void
print_help(void)
{
	printf("Usage: truckdyn [OPTIONS] [PRESET]\n"
	    "Dynamic and stability characteristics of a rail transit truck:\n"
	    "vertical and roll frequencies and the hunting critical speed.\n"
	    "\n"
	    "  truckdyn [PRESET]             full-screen editor (built-in Table 1 truck\n"
	    "                                when no PRESET)\n"
	    "  truckdyn --batch [PRESET]     print the report and exit\n"
	    "  truckdyn --table FILE|- [PRESET]\n"
	    "                                many designs: CSV in, CSV out\n"
	    "  truckdyn --sweep KEY=FROM:TO:N [PRESET]\n"
	    "                                N designs with KEY from FROM to TO, as CSV\n"
	    "  truckdyn --sensitivity [--step PCT] [PRESET]\n"
	    "                                change of each result per input (Table 2)\n"
	    "  truckdyn --solve KEY --target OUTPUT=VALUE|>=VALUE|<=VALUE [PRESET]\n"
	    "                                the KEY value that meets the target\n"
	    "  truckdyn --compare A B        two designs side by side\n"
	    "  truckdyn --locus FROM:TO:N [PRESET]\n"
	    "                                eigenvalues at N speeds (mph), as CSV\n"
	    "  truckdyn --plot DIR [--plot-input KEY] [--plot-output RESULT] [PRESET]\n"
	    "                                SVG plots: damping against speed, and\n"
	    "                                RESULT against KEY\n"
	    "  truckdyn --self-test          built-in reference checks\n"
	    "\n"
	    "Options:\n"
	    "  -s, --set KEY=VALUE     override one input (repeatable)\n"
	    "  -f, --format FMT        text (default), csv, json; markdown for --batch\n"
	    "  -w, --write FILE        also save the design as a preset (--batch, --solve)\n"
	    "      --step PCT          --sensitivity step, percent (default 10)\n"
	    "      --no-color          editor: no colours (also NO_COLOR)\n"
	    "  -M, --no-mouse          editor: do not use the mouse\n"
	    "  -h, --help              show this help\n"
	    "  -V, --version           show the version\n"
	    "\n"
	    "PRESET is a path, or a name looked up in ./presets, the user's preset\n"
	    "folder and %s.\n"
	    "Exit status: 0 ok, 1 self-test failure, 64 usage, 65 bad data,\n"
	    "66 missing input, 73 cannot create output, 74 I/O error.\n"
	    "See truckdyn(1) and truckdyn-preset(5).\n", td_system_preset_dir());
}

static void
set_mode(struct options *o, enum mode m, const char *name)
{
	if (o->mode_set && o->mode != m)
		usage_error("%s cannot be combined with another mode "
		    "(--batch, --table, --sweep, --self-test)", name);
	o->mode = m;
	o->mode_set = 1;
}

static void
parse_options(int argc, char **argv, struct options *o)
{
	enum {
		OPT_SELFTEST = 1000, OPT_NOCOLOR, OPT_TABLE, OPT_SWEEP, OPT_SENS,
		OPT_STEP, OPT_SOLVE, OPT_TARGET, OPT_COMPARE, OPT_LOCUS, OPT_PLOT,
		OPT_PLOT_INPUT, OPT_PLOT_OUTPUT, OPT_UNITS
	};
	static const struct option longopts[] = {
		{ "batch", no_argument, NULL, 'b' },
		{ "set", required_argument, NULL, 's' },
		{ "format", required_argument, NULL, 'f' },
		{ "write", required_argument, NULL, 'w' },
		{ "table", required_argument, NULL, OPT_TABLE },
		{ "sweep", required_argument, NULL, OPT_SWEEP },
		{ "self-test", no_argument, NULL, OPT_SELFTEST },
		{ "sensitivity", no_argument, NULL, OPT_SENS },
		{ "step", required_argument, NULL, OPT_STEP },
		{ "solve", required_argument, NULL, OPT_SOLVE },
		{ "target", required_argument, NULL, OPT_TARGET },
		{ "compare", no_argument, NULL, OPT_COMPARE },
		{ "locus", required_argument, NULL, OPT_LOCUS },
		{ "plot", required_argument, NULL, OPT_PLOT },
		{ "units", required_argument, NULL, OPT_UNITS },
		{ "plot-input", required_argument, NULL, OPT_PLOT_INPUT },
		{ "plot-output", required_argument, NULL, OPT_PLOT_OUTPUT },
		{ "no-color", no_argument, NULL, OPT_NOCOLOR },
		{ "no-colour", no_argument, NULL, OPT_NOCOLOR },
		{ "no-mouse", no_argument, NULL, 'M' },
		{ "help", no_argument, NULL, 'h' },
		{ "version", no_argument, NULL, 'V' },
		{ NULL, 0, NULL, 0 }
	};
	int c;

	memset(o, 0, sizeof(*o));
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":bs:f:w:MhV", longopts, NULL)) != -1) {
		switch (c) {
		case 'b':
			set_mode(o, MODE_BATCH, "--batch");
			break;
		case 's':
			if (o->nsets == MAX_SETS)
				usage_error("too many --set options (at most %s)", "256");
			o->sets[o->nsets++] = optarg;
			break;
		case 'f':
			if (strcmp(optarg, "text") == 0)
				o->format = TD_FMT_TEXT;
			else if (strcmp(optarg, "csv") == 0)
				o->format = TD_FMT_CSV;
			else if (strcmp(optarg, "json") == 0)
				o->format = TD_FMT_JSON;
			else if (strcmp(optarg, "markdown") == 0)
				o->format = TD_FMT_MARKDOWN;
			else
				usage_error("unknown format '%s' (use text, csv, json or "
				    "markdown)", optarg);
			o->format_set = 1;
			break;
		case 'w':
			o->write = optarg;
			break;
		case OPT_TABLE:
			set_mode(o, MODE_TABLE, "--table");
			o->table = optarg;
			break;
		case OPT_SWEEP:
			set_mode(o, MODE_SWEEP, "--sweep");
			o->sweep = optarg;
			break;
		case OPT_SELFTEST:
			set_mode(o, MODE_SELFTEST, "--self-test");
			break;
		case OPT_SENS:
			set_mode(o, MODE_SENS, "--sensitivity");
			break;
		case OPT_STEP:
			if (td_num_parse(optarg, strlen(optarg), &o->step_pct) != TD_NUM_OK ||
			    !(o->step_pct > 0 && o->step_pct < 100))
				usage_error("--step takes a percentage greater than 0 and "
				    "less than 100, got '%s'", optarg);
			break;
		case OPT_SOLVE:
			set_mode(o, MODE_SOLVE, "--solve");
			o->solve_key = optarg;
			break;
		case OPT_TARGET:
			o->target = optarg;
			break;
		case OPT_COMPARE:
			set_mode(o, MODE_COMPARE, "--compare");
			break;
		case OPT_LOCUS:
			set_mode(o, MODE_LOCUS, "--locus");
			o->locus = optarg;
			break;
		case OPT_PLOT:
			set_mode(o, MODE_PLOT, "--plot");
			o->plot_dir = optarg;
			break;
		case OPT_UNITS:
			if (td_units_parse(optarg, strlen(optarg), &o->units) != 0)
				usage_error("--units takes si or us, got '%s'", optarg);
			o->units_set = 1;
			break;
		case OPT_PLOT_INPUT:
			o->plot_input = optarg;
			break;
		case OPT_PLOT_OUTPUT:
			o->plot_output = optarg;
			break;
		case OPT_NOCOLOR:
			o->no_color = 1;
			break;
		case 'M':
			o->no_mouse = 1;
			break;
		case 'h':
			print_help();
			exit(fflush(stdout) == 0 ? 0 : TD_EX_IOERR);
		case 'V':
			printf("truckdyn %s\n", TD_VERSION);
			exit(fflush(stdout) == 0 ? 0 : TD_EX_IOERR);
		case ':':
			usage_error("option '%s' needs an argument", argv[optind - 1]);
			break;
		default:
			usage_error("unknown option '%s'", argv[optind - 1]);
		}
	}
	if (optind < argc)
		o->preset = argv[optind++];
	if (o->mode == MODE_COMPARE) {
		if (optind >= argc)
			usage_error("%s needs two presets, A and B", "--compare");
		o->preset2 = argv[optind++];
	}
	if (optind < argc)
		usage_error("unexpected argument '%s' (only one PRESET)", argv[optind]);
	if (o->step_pct == 0)
		o->step_pct = 10;
	else if (o->mode != MODE_SENS)
		usage_error("%s goes with --sensitivity", "--step");
	if (o->mode == MODE_SOLVE && !o->target)
		usage_error("--solve %s needs --target OUTPUT=VALUE, >=VALUE or <=VALUE",
		    o->solve_key);
	if ((o->plot_input || o->plot_output) && o->mode != MODE_PLOT)
		usage_error("%s goes with --plot", o->plot_input ? "--plot-input" :
		    "--plot-output");
	if (o->mode == MODE_PLOT && o->format_set)
		usage_error("%s writes SVG files; --format does not apply", "--plot");
	if (o->target && o->mode != MODE_SOLVE)
		usage_error("%s goes with --solve", "--target");
	if (o->format == TD_FMT_MARKDOWN && o->mode != MODE_BATCH)
		usage_error("%s is a format of --batch only", "markdown");

	if (o->mode == MODE_SELFTEST && (o->preset || o->nsets || o->write))
		usage_error("%s takes no PRESET, --set or --write", "--self-test");
	if ((o->mode == MODE_TABLE || o->mode == MODE_SWEEP ||
	    o->mode == MODE_LOCUS) && o->format_set && o->format != TD_FMT_CSV)
		usage_error("%s writes CSV only", o->mode == MODE_TABLE ?
		    "--table" : o->mode == MODE_SWEEP ? "--sweep" : "--locus");
	if (o->write && o->mode != MODE_BATCH && o->mode != MODE_SOLVE)
		usage_error("%s goes with --batch or --solve", "--write");
	if (o->format_set && o->mode == MODE_EDITOR)
		usage_error("%s goes with --batch", "--format");
}

/* Reads the base design: PRESET or the built-in truck, then --set. */
static void
load_design(const struct options *o, struct td_design *d, char *source,
    size_t size)
{
	struct td_error err;
	char msg[512];

	if (o->preset) {
		char why[TD_PATH_MAX + 256];
		if (td_preset_resolve(o->preset, source, size, why,
		    sizeof(why)) != 0) {
			fprintf(stderr, "%s: %s: %s\n", progname, o->preset, why);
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
			usage_error("%s", msg);
		if (rc != 0) {
			fprintf(stderr, "%s: %s\n", progname, msg);
			exit(rc);
		}
		d->v[id] = v;
	}
	if (td_design_check(d, msg, sizeof(msg)) != 0) {
		fprintf(stderr, "%s: %s: %s\n", progname, source, msg);
		exit(TD_EX_DATAERR);
	}
}

/* Output that cannot be written ends the run: quietly on a closed pipe. */
static int
finish_output(void)
{
	if (fflush(stdout) == 0 && !ferror(stdout))
		return 0;
	if (errno != EPIPE)
		fprintf(stderr, "%s: cannot write output: %s\n", progname,
		    strerror(errno));
	return TD_EX_IOERR;
}

/* The units results are shown in: --units, else the thesis's units for
 * machine-readable output (so its names and units are the documented
 * ones) and the preset's own units for people. */
static void
show_units(const struct options *o, struct td_design *d)
{
	if (o->units_set)
		d->units = o->units;
	else if (o->format == TD_FMT_CSV || o->format == TD_FMT_JSON)
		d->units = TD_UNITS_US;
}

/* --write: saves the design in --units, else in the preset's own units.
 * Returns the exit code. */
static int
write_design(const struct options *o, const struct td_design *shown,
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
		fprintf(stderr, "%s: %s", progname, err.msg);
		return err.code;
	}
	return 0;
}

static int
run_batch(const struct options *o)
{
	struct td_design d;
	struct td_results r;
	char source[TD_PATH_MAX];
	enum td_units file_units;
	int rc;

	load_design(o, &d, source, sizeof(source));
	file_units = d.units;
	td_compute(&d, &r);
	show_units(o, &d);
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
	rc = finish_output();
	return rc ? rc : write_design(o, &d, file_units);
}

static int
write_row_fixed(const struct td_design *d, const struct td_results *r,
    const unsigned char *have, char (*fixed)[TD_NUM_BUF])
{
	char row[TD_CSV_ROW_MAX];
	size_t n = td_csv_row_fixed(row, d, r, have, fixed);
	return fwrite(row, 1, n, stdout) == n ? 0 : -1;
}

static int
write_row(const struct td_design *d, const struct td_results *r,
    const unsigned char *have)
{
	return write_row_fixed(d, r, have, NULL);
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
		write_row(&d, &r, NULL);
		return 0;
	}
	for (char *m = msg, *nl; m; m = nl ? nl + 1 : NULL) {
		nl = strchr(m, '\n');
		fprintf(stderr, "%s:%ld: %.*s\n", fname, lineno,
		    nl ? (int)(nl - m) : (int)strlen(m), m);
	}
	write_row(&d, NULL, have);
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
	const char *fname = strcmp(o->table, "-") == 0 ? "<stdin>" : o->table;
	FILE *in;
	char *line = NULL;
	size_t cap = 0;
	ssize_t len;
	long lineno = 0;
	int errors = 0, rc;

	load_design(o, &base, source, sizeof(source));
	base.units = o->units;
	if (strcmp(o->table, "-") == 0) {
		in = stdin;
	} else {
		struct stat st;
		in = fopen(o->table, "r");
		if (!in) {
			fprintf(stderr, "%s: %s: cannot open: %s\n", progname,
			    o->table, strerror(errno));
			return TD_EX_NOINPUT;
		}
		if (fstat(fileno(in), &st) == 0 && S_ISDIR(st.st_mode)) {
			fprintf(stderr, "%s: %s: is a directory, not a CSV file\n",
			    progname, o->table);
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
		    progname, fname);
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
		fprintf(stderr, "%s: %s: read error: %s\n", progname, fname,
		    strerror(errno));
		errors++;
	}
	free(line);
	if (in != stdin)
		fclose(in);
	rc = finish_output();
	if (rc)
		return rc;
	return errors ? TD_EX_DATAERR : 0;
}

static int
run_sweep(const struct options *o)
{
	struct td_design base, d;
	struct td_results r;
	struct td_sweep sw;
	char source[TD_PATH_MAX], msg[512];
	char fixed[TD_NPARAM][TD_NUM_BUF];
	int errors = 0, rc;

	if (td_arg_sweep(o->sweep, &sw, msg, sizeof(msg)) != 0)
		usage_error("%s", msg);
	load_design(o, &base, source, sizeof(source));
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
			fprintf(stderr, "%s: --sweep row %llu: %s\n", progname,
			    i + 1, msg);
			write_row(&d, NULL, have);
			errors++;
		} else {
			td_compute(&d, &r);
			write_row_fixed(&d, &r, NULL, fixed);
		}
		if (ferror(stdout))
			break;
	}
	rc = finish_output();
	if (rc)
		return rc;
	return errors ? TD_EX_DATAERR : 0;
}

static int
run_sensitivity(const struct options *o)
{
	struct td_design d;
	struct td_results r;
	struct td_sens_row rows[TD_SENS_MAX_ROWS];
	char source[TD_PATH_MAX];
	int n;

	load_design(o, &d, source, sizeof(source));
	td_compute(&d, &r);
	show_units(o, &d);
	n = td_sens_table(&d, &r, o->step_pct, rows);
	if (o->format == TD_FMT_CSV)
		td_sens_csv(stdout, rows, n);
	else if (o->format == TD_FMT_JSON)
		td_sens_json(stdout, &d, rows, n, o->step_pct);
	else
		td_sens_text(stdout, &d, rows, n, o->step_pct);
	return finish_output();
}

static int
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
		usage_error("%s", msg);
	}
	if (td_arg_target(o->target, &t, msg, sizeof(msg)) != 0)
		usage_error("%s", msg);
	load_design(o, &d, source, sizeof(source));
	file_units = d.units;
	td_target_text(&t, tt, sizeof(tt));
	switch (td_solve(&d, id, &t, &sol)) {
	case TD_SOLVE_UNREACHABLE:
	case TD_SOLVE_NO_EFFECT:
		fprintf(stderr, "%s: %s\n", progname, sol.msg);
		return TD_EX_FAIL;
	default:
		break;
	}
	old = d.v[id];
	d.v[id] = sol.value;
	td_compute(&d, &r);
	show_units(o, &d);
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
	rc = finish_output();
	return rc ? rc : write_design(o, &d, file_units);
}

/* --locus FROM:TO:N: the eigenvalues over speed, one row each. */
static int
run_locus(const struct options *o)
{
	struct td_design d;
	struct td_sweep sw;
	char source[TD_PATH_MAX], msg[512];
	int errors = 0;

	if (td_arg_locus(o->locus, &sw, msg, sizeof(msg)) != 0)
		usage_error("%s", msg);
	load_design(o, &d, source, sizeof(source));
	fputs("speed_mph,mode,real,imag,frequency_hz,damping_ratio\n", stdout);
	for (unsigned long long i = 0; i < sw.n && !ferror(stdout); i++) {
		double mph = td_sweep_value(&sw, i);
		struct td_mode m[4];
		char sp[TD_NUM_BUF];
		int n = td_modes(&d, mph / TD_MPH_PER_INS, m);
		td_num_format(mph, sp);
		if (n < 0) {
			fprintf(stderr, "%s: --locus: the eigenvalues at %s mph could "
			    "not be computed\n", progname, sp);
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
		int rc = finish_output();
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
		fprintf(stderr, "%s: --plot: path too long\n", progname);
		return TD_EX_CANTCREAT;
	}
	f = open_memstream(&buf, &len);
	if (!f) {
		fprintf(stderr, "%s: out of memory\n", progname);
		return TD_EX_SOFTWARE;
	}
	td_plot_svg(f, p);
	fclose(f);
	rc = td_atomic_write(path, buf, len, &err);
	free(buf);
	if (rc != 0) {
		fprintf(stderr, "%s: %s", progname, err.msg);
		return err.code;
	}
	printf("%s\n", path);
	return 0;
}

/* --plot DIR: the damping plot and one result against one input. */
static int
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
		usage_error("%s", msg);
	}
	if (field < 0 || td_rfields[field].is_text)
		usage_error("--plot-output: '%s' is not a numeric result (such as "
		    "vertical_hz, roll_hz, roll_center_in, hunting_mph)", out);
	load_design(o, &d, source, sizeof(source));
	td_compute(&d, &r);
	if (o->units_set)
		d.units = o->units;
	if (td_mkdirs(o->plot_dir) != 0) {
		fprintf(stderr, "%s: %s: cannot create the folder: %s\n", progname,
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
	return finish_output();
}

static int
run_compare(const struct options *o)
{
	struct options oa = *o, ob = *o;
	struct td_design a, b;
	char sa[TD_PATH_MAX], sb[TD_PATH_MAX];

	ob.preset = o->preset2;
	load_design(&oa, &a, sa, sizeof(sa));
	load_design(&ob, &b, sb, sizeof(sb));
	show_units(o, &a);
	show_units(o, &b);
	td_compare_report(stdout, o->format, &a, sa, &b, sb);
	return finish_output();
}

int
main(int argc, char **argv)
{
	struct options o;

	parse_options(argc, argv, &o);
	if (o.mode != MODE_EDITOR) {
		static char outbuf[1 << 16];
		/* A closed pipe shows as EPIPE and ends the run quietly. */
		signal(SIGPIPE, SIG_IGN);
		setvbuf(stdout, outbuf, _IOFBF, sizeof(outbuf));
	}
	switch (o.mode) {
	case MODE_BATCH:
		return run_batch(&o);
	case MODE_TABLE:
		return run_table(&o);
	case MODE_SWEEP:
		return run_sweep(&o);
	case MODE_SENS:
		return run_sensitivity(&o);
	case MODE_SOLVE:
		return run_solve(&o);
	case MODE_COMPARE:
		return run_compare(&o);
	case MODE_LOCUS:
		return run_locus(&o);
	case MODE_PLOT:
		return run_plot(&o);
	case MODE_SELFTEST: {
		int fails = td_self_test(stdout);
		int rc = finish_output();
		return rc ? rc : (fails ? TD_EX_FAIL : 0);
	}
	default: {
		struct td_design d;
		char source[TD_PATH_MAX];
		struct td_tui_options to = { 0 };
		if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
			fprintf(stderr, "%s: the editor needs a terminal on standard "
			    "input and output;\nuse '%s --batch' for a report "
			    "without one.\n", progname, progname);
			return TD_EX_USAGE;
		}
		load_design(&o, &d, source, sizeof(source));
		to.path = o.preset ? source : NULL;
		to.no_color = o.no_color;
		to.no_mouse = o.no_mouse;
		to.modified = o.nsets > 0;
		return td_tui_run(&d, &to);
	}
	}
}
