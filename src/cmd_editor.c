/* The full-screen editor on PRESET or the built-in design: the mode of
 * no option. */
#include <stdio.h>
#include <unistd.h>

#include "td_builtin.h"
#include "td_error.h"
#include "td_paths.h"
#include "td_tui.h"

#include "cli.h"

static int
run_editor(const struct options *o)
{
	struct td_design d;
	char source[TD_PATH_MAX];
	struct td_tui_options to = { 0 };

	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
		fprintf(stderr, "%s: the editor needs a terminal on standard "
		    "input and output;\nuse '%s --batch' for a report "
		    "without one.\n", cli_progname, cli_progname);
		return TD_EX_USAGE;
	}
	cli_load_design(o, &d, source, sizeof(source));
	/* a design built into the binary has no file to save to */
	to.path = o->preset && !td_is_builtin_source(source) ? source : NULL;
	to.no_color = o->no_color;
	to.no_mouse = o->no_mouse;
	to.modified = o->nsets > 0 || o->name || o->description ||
	    (o->units_set && o->units != d.units);
	/* --units: the editor shows the design in those units and saves
	 * it so, as its units key would */
	if (o->units_set)
		td_design_set_units(&d, o->units);
	return td_tui_run(&d, &to);
}

const struct cli_mode cmd_editor = {
	.takes = CLI_DESIGN,
	.presets = 1,
	.terminal = 1,
	.usage = "[PRESET]",
	.help = "full-screen editor (built-in Table 1 truck\nwhen no PRESET)",
	.run = run_editor,
};
