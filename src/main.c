/* The command line: option parsing, the base design and the choice of
 * mode; the modes are in cli_run.c and cli_tools.c.  The editor is
 * started from here too. */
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
#include "td_builtin.h"
#include "td_cli.h"
#include "td_error.h"
#include "td_num.h"
#include "td_paths.h"
#include "td_preset.h"
#include "td_tui.h"

#include "cli.h"
#include "config.h"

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
	    "      --units si|us       show (and take bare numbers) in SI or US units\n"
	    "      --no-color          editor: no colours (also NO_COLOR)\n"
	    "  -M, --no-mouse          editor: do not use the mouse\n"
	    "  -h, --help              show this help\n"
	    "  -V, --version           show the version\n"
	    "\n"
	    "PRESET is a path, or a name looked up in ./presets, the user's preset\n"
	    "folder and %s.\n"
	    "Exit status: 0 ok, 1 self-test failure or unreachable target, 64 usage,\n"
	    "65 bad data, 66 missing input, 73 cannot create output, 74 I/O error.\n"
	    "See truckdyn(1) and truckdyn-preset(5).\n", td_system_preset_dir());
}

static void
set_mode(struct options *o, enum mode m, const char *name)
{
	if (o->mode_set && o->mode != m)
		cli_usage_error("%s cannot be combined with another mode "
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
				cli_usage_error("too many --set options (at most %s)", "256");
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
				cli_usage_error("unknown format '%s' (use text, csv, json or "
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
				cli_usage_error("--step takes a percentage greater than 0 and "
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
				cli_usage_error("--units takes si or us, got '%s'", optarg);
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
			cli_usage_error("option '%s' needs an argument", argv[optind - 1]);
			break;
		default:
			cli_usage_error("unknown option '%s'", argv[optind - 1]);
		}
	}
	if (optind < argc)
		o->preset = argv[optind++];
	if (o->mode == MODE_COMPARE) {
		if (optind >= argc)
			cli_usage_error("%s needs two presets, A and B", "--compare");
		o->preset2 = argv[optind++];
	}
	if (optind < argc)
		cli_usage_error("unexpected argument '%s' (only one PRESET)", argv[optind]);
	if (o->step_pct == 0)
		o->step_pct = 10;
	else if (o->mode != MODE_SENS)
		cli_usage_error("%s goes with --sensitivity", "--step");
	if (o->mode == MODE_SOLVE && !o->target)
		cli_usage_error("--solve %s needs --target OUTPUT=VALUE, >=VALUE or <=VALUE",
		    o->solve_key);
	if ((o->plot_input || o->plot_output) && o->mode != MODE_PLOT)
		cli_usage_error("%s goes with --plot", o->plot_input ? "--plot-input" :
		    "--plot-output");
	if (o->mode == MODE_PLOT && o->format_set)
		cli_usage_error("%s writes SVG files; --format does not apply", "--plot");
	if (o->target && o->mode != MODE_SOLVE)
		cli_usage_error("%s goes with --solve", "--target");
	if (o->format == TD_FMT_MARKDOWN && o->mode != MODE_BATCH)
		cli_usage_error("%s is a format of --batch only", "markdown");

	if (o->mode == MODE_SELFTEST && (o->preset || o->nsets || o->write))
		cli_usage_error("%s takes no PRESET, --set or --write", "--self-test");
	if ((o->mode == MODE_TABLE || o->mode == MODE_SWEEP ||
	    o->mode == MODE_LOCUS) && o->format_set && o->format != TD_FMT_CSV)
		cli_usage_error("%s writes CSV only", o->mode == MODE_TABLE ?
		    "--table" : o->mode == MODE_SWEEP ? "--sweep" : "--locus");
	if (o->write && o->mode != MODE_BATCH && o->mode != MODE_SOLVE)
		cli_usage_error("%s goes with --batch or --solve", "--write");
	if (o->format_set && o->mode == MODE_EDITOR)
		cli_usage_error("%s goes with --batch", "--format");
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
		d->v[id] = v;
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
		int rc = cli_finish_output();
		return rc ? rc : (fails ? TD_EX_FAIL : 0);
	}
	default: {
		struct td_design d;
		char source[TD_PATH_MAX];
		struct td_tui_options to = { 0 };
		if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
			fprintf(stderr, "%s: the editor needs a terminal on standard "
			    "input and output;\nuse '%s --batch' for a report "
			    "without one.\n", cli_progname, cli_progname);
			return TD_EX_USAGE;
		}
		cli_load_design(&o, &d, source, sizeof(source));
		/* a design built into the binary has no file to save to */
		to.path = o.preset && !td_is_builtin_source(source) ? source : NULL;
		to.no_color = o.no_color;
		to.no_mouse = o.no_mouse;
		to.modified = o.nsets > 0 || (o.units_set && o.units != d.units);
		/* --units: the editor shows the design in those units and saves
		 * it so, as its units key would */
		if (o.units_set)
			td_design_set_units(&d, o.units);
		return td_tui_run(&d, &to);
	}
	}
}
