/* --plot DIR: SVG plots of the damping against speed and of one result
 * against one input, each written atomically. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_args.h"
#include "td_error.h"
#include "td_paths.h"
#include "td_plot.h"
#include "td_preset.h"

#include "cli.h"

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
		fprintf(stderr, "%s: --plot: path too long\n", cli_progname);
		return TD_EX_CANTCREAT;
	}
	f = open_memstream(&buf, &len);
	if (!f) {
		fprintf(stderr, "%s: out of memory\n", cli_progname);
		return TD_EX_SOFTWARE;
	}
	td_plot_svg(f, p);
	fclose(f);
	rc = td_atomic_write(path, buf, len, &err);
	free(buf);
	if (rc != 0) {
		fprintf(stderr, "%s: %s", cli_progname, err.msg);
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

	/* an SI name (hunting_kmh) as well */
	for (int i = 0; field < 0 && i < TD_NRFIELD; i++)
		if (strcmp(td_rfields[i].si_name, out) == 0)
			field = i;
	if (id < 0) {
		char msg[512];
		td_unknown_key_msg("--plot-input: ", in, strlen(in), msg, sizeof(msg));
		cli_usage_error("%s", msg);
	}
	if (field < 0 || td_rfields[field].is_text)
		cli_usage_error("--plot-output: '%s' is not a numeric result (such as "
		    "vertical_hz, roll_hz, roll_center_in, hunting_mph)",
		    cli_shown(out));
	cli_load_design(o, &d, source, sizeof(source));
	td_compute(&d, &r);
	if (o->units_set)
		d.units = o->units;
	if (td_mkdirs(o->arg) != 0) {
		fprintf(stderr, "%s: %s: cannot create the folder: %s\n", cli_progname,
		    cli_shown(o->arg), strerror(errno));
		return TD_EX_CANTCREAT;
	}
	td_plot_damping(&d, &r, 241, &p);
	if ((rc = write_plot(o->arg, "damping", &p)) != 0)
		return rc;
	td_plot_output(&d, id, field, 241, &p);
	snprintf(name, sizeof(name), "%s-vs-%s", td_rfield_name(field, d.units),
	    in);
	if ((rc = write_plot(o->arg, name, &p)) != 0)
		return rc;
	return cli_finish_output();
}

const struct cli_mode cmd_plot = {
	.name = "plot",
	.arg = "DIR",
	.takes = CLI_DESIGN | CLI_OPT(CLI_O_PLOT_INPUT) |
	    CLI_OPT(CLI_O_PLOT_OUTPUT),
	.writes = "SVG files",
	.presets = 1,
	.usage = "--plot DIR [--plot-input KEY] [--plot-output RESULT] [PRESET]",
	.help = "SVG plots: damping against speed, and\nRESULT against KEY (in km/h with --units si)",
	.run = run_plot,
};
