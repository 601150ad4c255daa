/* The command line's table: the modes (one cmd_*.c each) and the
 * options, each declared once.  From them come getopt_long's table,
 * --help, the check that a mode takes an option, the mode-conflict
 * message, and cli_walk() for a completion script.  A new mode is a new
 * cmd_*.c and a line in MODES below. */
#include <getopt.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_cli.h"
#include "td_error.h"
#include "td_paths.h"

#include "cli.h"
#include "config.h"

/* The modes, in the order of --help and of the mode-conflict message. */
#define MODES(X) \
	X(editor) \
	X(batch) \
	X(table) \
	X(sweep) \
	X(sensitivity) \
	X(solve) \
	X(optimize) \
	X(compare) \
	X(locus) \
	X(plot) \
	X(selftest)

#define DECLARE(n) extern const struct cli_mode cmd_##n;
MODES(DECLARE)
#define ENTRY(n) &cmd_##n,
const struct cli_mode *const cli_modes[] = { MODES(ENTRY) };
const size_t cli_nmodes = sizeof(cli_modes) / sizeof(cli_modes[0]);

/* ---- how each option is read ---- */

static void
read_set(struct options *o, const char *arg)
{
	if (o->nsets == MAX_SETS)
		cli_usage_error("too many --set options (at most %s)", "256");
	o->sets[o->nsets++] = arg;
}

static void
read_format(struct options *o, const char *arg)
{
	if (strcmp(arg, "text") == 0)
		o->format = TD_FMT_TEXT;
	else if (strcmp(arg, "csv") == 0)
		o->format = TD_FMT_CSV;
	else if (strcmp(arg, "json") == 0)
		o->format = TD_FMT_JSON;
	else if (strcmp(arg, "markdown") == 0)
		o->format = TD_FMT_MARKDOWN;
	else
		cli_usage_error("unknown format '%s' (use text, csv, json or "
		    "markdown)", arg);
	o->format_set = 1;
}

static void
read_step(struct options *o, const char *arg)
{
	if (td_num_parse(arg, strlen(arg), &o->step_pct) != TD_NUM_OK ||
	    !(o->step_pct > 0 && o->step_pct < 100))
		cli_usage_error("--step takes a percentage greater than 0 and "
		    "less than 100, got '%s'", arg);
}

static void
read_units(struct options *o, const char *arg)
{
	if (td_units_parse(arg, strlen(arg), &o->units) != 0)
		cli_usage_error("--units takes si or us, got '%s'", arg);
	o->units_set = 1;
}

/* --vary and --require are read when the mode runs, once --units is
 * known; here they are only kept. */
static void
read_vary(struct options *o, const char *arg)
{
	if (o->nvaries == MAX_VARIES)
		cli_usage_error("too many --vary options (at most %d)", MAX_VARIES);
	o->varies[o->nvaries++] = arg;
}

static void
read_require(struct options *o, const char *arg)
{
	if (o->nrequires == MAX_REQUIRES)
		cli_usage_error("too many --require options (at most %d)",
		    MAX_REQUIRES);
	o->requires[o->nrequires++] = arg;
}

static void print_help(void);

static void
read_help(struct options *o, const char *arg)
{
	(void)o;
	(void)arg;
	print_help();
	exit(fflush(stdout) == 0 ? 0 : TD_EX_IOERR);
}

static void
read_version(struct options *o, const char *arg)
{
	(void)o;
	(void)arg;
	printf("truckdyn %s\n", TD_VERSION);
	exit(fflush(stdout) == 0 ? 0 : TD_EX_IOERR);
}

#define AT(field) offsetof(struct options, field)
const struct cli_option cli_options[CLI_NOPT] = {
	[CLI_O_SET] = { "set", NULL, 's', "KEY=VALUE",
	  "override one input (repeatable)", 0, read_set, 0 },
	[CLI_O_FORMAT] = { "format", NULL, 'f', "FMT",
	  "text, csv, json; markdown for --batch, --optimize", 0, read_format,
	  0 },
	[CLI_O_WRITE] = { "write", NULL, 'w', "FILE",
	  "also save the design (--batch, --solve, --optimize)", 0, NULL,
	  AT(write) },
	[CLI_O_STEP] = { "step", NULL, 0, "PCT",
	  "--sensitivity step, percent (default 10)", 0, read_step, 0 },
	[CLI_O_UNITS] = { "units", NULL, 0, "si|us",
	  "show (and take bare numbers) in SI or US units", 1, read_units,
	  0 },
	[CLI_O_TARGET] = { "target", NULL, 0, "OUTPUT=VALUE|>=VALUE|<=VALUE",
	  NULL, 0, NULL, AT(target) },
	[CLI_O_PLOT_INPUT] = { "plot-input", NULL, 0, "KEY", NULL, 0, NULL,
	  AT(plot_input) },
	[CLI_O_PLOT_OUTPUT] = { "plot-output", NULL, 0, "RESULT", NULL, 0, NULL,
	  AT(plot_output) },
	[CLI_O_NO_COLOR] = { "no-color", "no-colour", 0, NULL,
	  "editor: no colours (also NO_COLOR)", 1, NULL, AT(no_color) },
	[CLI_O_NO_MOUSE] = { "no-mouse", NULL, 'M', NULL,
	  "editor: do not use the mouse", 1, NULL, AT(no_mouse) },
	[CLI_O_HELP] = { "help", NULL, 'h', NULL, "show this help", 1,
	  read_help, 0 },
	[CLI_O_VERSION] = { "version", NULL, 'V', NULL, "show the version", 1,
	  read_version, 0 },
	[CLI_O_VARY] = { "vary", NULL, 0, "KEY=LO:HI",
	  "an input --optimize may change (repeatable)", 0, read_vary, 0 },
	[CLI_O_REQUIRE] = { "require", NULL, 0, "RESULT>=V",
	  "one more constraint (or <=V; repeatable)", 0, read_require, 0 },
	[CLI_O_NO_BANDS] = { "no-bands", NULL, 0, NULL,
	  "--optimize: the bands of [limits] are no constraints", 0, NULL,
	  AT(no_bands) },
	[CLI_O_PLOT_MAP] = { "plot-map", NULL, 0, "X,Y[,R]",
	  "--plot: also the design map of R over inputs X, Y", 0, NULL,
	  AT(plot_map) },
};

/* An option read with no function of its own: its argument stored in a
 * const char *, or, without one, 1 in an int. */
static void
store(struct options *o, const struct cli_option *opt, const char *arg)
{
	static const int one = 1;

	if (opt->arg)
		memcpy((char *)o + opt->at, &arg, sizeof(arg));
	else
		memcpy((char *)o + opt->at, &one, sizeof(one));
}

int
cli_mode_takes(const struct cli_mode *m, enum cli_opt opt)
{
	return cli_options[opt].any_mode || (m->takes & CLI_OPT(opt)) != 0;
}

void
cli_walk(void (*fn)(const struct cli_mode *m, const struct cli_option *opt,
    void *arg), void *arg)
{
	for (size_t i = 0; i < cli_nmodes; i++) {
		fn(cli_modes[i], NULL, arg);
		for (int k = 0; k < CLI_NOPT; k++)
			if (cli_mode_takes(cli_modes[i], (enum cli_opt)k))
				fn(cli_modes[i], &cli_options[k], arg);
	}
}

/* ---- the list of modes in a message ---- */

struct pick {
	enum cli_opt opt;    /* CLI_NOPT: every mode with a name */
	int format;          /* >= 0: only the modes that write it */
	const struct cli_mode *m[32];
	size_t n;
};

static void
pick_mode(const struct cli_mode *m, const struct cli_option *opt, void *arg)
{
	struct pick *p = arg;

	if (!m->name || p->n == sizeof(p->m) / sizeof(p->m[0]))
		return;
	if (p->opt == CLI_NOPT ? opt != NULL : opt != &cli_options[p->opt])
		return;
	if (p->format >= 0 && !(m->formats & CLI_FMT(p->format)))
		return;
	p->m[p->n++] = m;
}

/* "--a, --b or --c": the modes picked, the last two joined by last. */
static void
join(const struct pick *p, const char *last, char *buf, size_t size)
{
	size_t len = 0;

	buf[0] = '\0';
	for (size_t i = 0; i < p->n && len < size; i++) {
		int k = snprintf(buf + len, size - len, "%s--%s", i == 0 ? "" :
		    i + 1 == p->n ? last : ", ", p->m[i]->name);
		if (k < 0)
			break;
		len += (size_t)k;
	}
}

void
cli_option_modes(enum cli_opt opt, int f, char *buf, size_t size)
{
	struct pick p = { opt, f, { NULL }, 0 };

	cli_walk(pick_mode, &p);
	join(&p, " or ", buf, size);
}

/* ---- --help ---- */

static void
print_help(void)
{
	printf("Usage: truckdyn [OPTIONS] [PRESET]\n"
	    "Dynamic and stability characteristics of a rail transit truck:\n"
	    "vertical and roll frequencies and the hunting critical speed.\n"
	    "\n");
	for (size_t i = 0; i < cli_nmodes; i++) {
		const struct cli_mode *m = cli_modes[i];
		const char *h = m->help;
		char usage[128];
		int n = snprintf(usage, sizeof(usage), "truckdyn %s", m->usage);
		/* The help beside a short usage, else on the next lines. */
		if (n <= 28)
			printf("  %-30s", usage);
		else
			printf("  %s\n%32s", usage, "");
		for (;;) {
			size_t len = strcspn(h, "\n");
			printf("%.*s\n", (int)len, h);
			if (!h[len])
				break;
			h += len + 1;
			printf("%32s", "");
		}
	}
	printf("\nOptions:\n");
	for (int k = 0; k < CLI_NOPT; k++) {
		const struct cli_option *opt = &cli_options[k];
		char name[64];
		if (!opt->help)
			continue;
		snprintf(name, sizeof(name), "--%s%s%s", opt->name,
		    opt->arg ? " " : "", opt->arg ? opt->arg : "");
		if (opt->letter)
			printf("  -%c, %-20s%s\n", opt->letter, name, opt->help);
		else
			printf("      %-20s%s\n", name, opt->help);
	}
	printf("\n"
	    "PRESET is a path, or a name looked up in ./presets, the user's preset\n"
	    "folder and %s.\n"
	    "Exit status: 0 ok, 1 self-test failure, unreachable target or no feasible\n"
	    "design, 64 usage, 65 bad data, 66 missing input, 73 cannot create\n"
	    "output, 74 I/O error.\n"
	    "See truckdyn(1) and truckdyn-preset(5).\n", td_system_preset_dir());
}

/* ---- reading the command line ---- */

static void
set_mode(struct options *o, const struct cli_mode *m)
{
	if (o->mode_set && o->mode != m) {
		struct pick p = { CLI_NOPT, -1, { NULL }, 0 };
		char all[512];
		cli_walk(pick_mode, &p);
		join(&p, ", ", all, sizeof(all));
		cli_usage_error("--%s cannot be combined with another mode (%s)",
		    m->name, all);
	}
	o->mode = m;
	o->mode_set = 1;
}

/* The table of getopt_long and its short options, from the modes and the
 * options: a long option's value is its letter, or 256 + its mode's
 * index, or 512 + its option's. */
#define MAX_LONG ((size_t)2 * CLI_NOPT + 32)
static void
getopt_tables(struct option *lo, char *so, size_t sosize)
{
	size_t n = 0, k = 0;

	if (cli_nmodes + (size_t)2 * CLI_NOPT >= MAX_LONG) {
		fprintf(stderr, "%s: too many modes for the option table\n",
		    cli_progname);
		exit(TD_EX_SOFTWARE);
	}

	so[k++] = ':';
	for (size_t i = 0; i < cli_nmodes; i++) {
		const struct cli_mode *m = cli_modes[i];
		if (!m->name)
			continue;
		lo[n++] = (struct option){ m->name, m->arg ? required_argument :
		    no_argument, NULL, m->letter ? m->letter : 256 + (int)i };
		if (m->letter && k + 3 < sosize) {
			so[k++] = (char)m->letter;
			if (m->arg)
				so[k++] = ':';
		}
	}
	for (int i = 0; i < CLI_NOPT; i++) {
		const struct cli_option *opt = &cli_options[i];
		int val = opt->letter ? opt->letter : 512 + i;
		int has = opt->arg ? required_argument : no_argument;
		lo[n++] = (struct option){ opt->name, has, NULL, val };
		if (opt->alias)
			lo[n++] = (struct option){ opt->alias, has, NULL, val };
		if (opt->letter && k + 3 < sosize) {
			so[k++] = (char)opt->letter;
			if (opt->arg)
				so[k++] = ':';
		}
	}
	lo[n] = (struct option){ NULL, 0, NULL, 0 };
	so[k] = '\0';
}

/* The rules every mode follows, from its entry and the options'. */
static void
check_options(const struct options *o)
{
	const struct cli_mode *m = o->mode;
	char names[512];

	if (m->check)
		m->check(o);
	if (o->preset && m->presets == 0)
		cli_usage_error("--%s takes no PRESET", m->name);
	for (int k = 0; k < CLI_NOPT; k++) {
		if (!(o->given & CLI_OPT(k)) || cli_mode_takes(m, (enum cli_opt)k))
			continue;
		if (k == CLI_O_FORMAT && m->writes)
			cli_usage_error("--%s writes %s; --format does not apply",
			    m->name, m->writes);
		cli_option_modes((enum cli_opt)k, -1, names, sizeof(names));
		cli_usage_error("--%s goes with %s", cli_options[k].name, names);
	}
	if (o->format_set && !(m->formats & CLI_FMT(o->format))) {
		static const char *const fnames[] = { "text", "csv", "json",
			"markdown" };
		if (m->writes)
			cli_usage_error("--%s writes %s only", m->name, m->writes);
		cli_option_modes(CLI_O_FORMAT, (int)o->format, names,
		    sizeof(names));
		cli_usage_error("%s is a format of %s only", fnames[o->format],
		    names);
	}
}

void
cli_parse(int argc, char **argv, struct options *o)
{
	struct option lo[MAX_LONG];
	char so[64];
	int c;

	getopt_tables(lo, so, sizeof(so));
	memset(o, 0, sizeof(*o));
	/* the mode of no option, until one is given */
	for (size_t i = 0; i < cli_nmodes && !o->mode; i++)
		if (!cli_modes[i]->name)
			o->mode = cli_modes[i];
	opterr = 0;
	while ((c = getopt_long(argc, argv, so, lo, NULL)) != -1) {
		const struct cli_mode *m = NULL;
		int opt = -1;
		if (c == ':')
			cli_usage_error("option '%s' needs an argument",
			    argv[optind - 1]);
		if (c >= 512 && c < 512 + CLI_NOPT)
			opt = c - 512;
		else if (c >= 256 && c < 256 + (int)cli_nmodes)
			m = cli_modes[c - 256];
		for (size_t i = 0; c < 256 && i < cli_nmodes && !m; i++)
			if (cli_modes[i]->letter == c)
				m = cli_modes[i];
		for (int i = 0; c < 256 && i < CLI_NOPT && opt < 0 && !m; i++)
			if (cli_options[i].letter == c)
				opt = i;
		if (m) {
			set_mode(o, m);
			o->arg = optarg;
		} else if (opt >= 0) {
			o->given |= CLI_OPT(opt);
			if (cli_options[opt].read)
				cli_options[opt].read(o, optarg);
			else
				store(o, &cli_options[opt], optarg);
		} else {
			cli_usage_error("unknown option '%s'", argv[optind - 1]);
		}
	}
	if (optind < argc)
		o->preset = argv[optind++];
	if (o->mode->presets >= 2 && optind < argc)
		o->preset2 = argv[optind++];
	if (optind < argc)
		cli_usage_error("unexpected argument '%s' (only one PRESET)",
		    argv[optind]);
	check_options(o);
	if (o->step_pct == 0)
		o->step_pct = 10;
}
