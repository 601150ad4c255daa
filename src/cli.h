/* The command line's own declarations, shared by main.c (options) and
 * the files of its modes (cli_run.c, cli_tools.c). */
#ifndef TD_CLI_PRIVATE_H
#define TD_CLI_PRIVATE_H

#include <stddef.h>

#include "td_num.h"
#include "td_params.h"
#include "td_physics.h"
#include "td_report.h"
#include "td_units.h"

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

extern const char *cli_progname;

/* Prints "truckdyn: MESSAGE" and a hint, and exits with 64. */
void cli_usage_error(const char *fmt, ...)
	__attribute__((format(printf, 1, 2), noreturn));
/* The base design: PRESET or the built-in truck, then --set; exits on
 * error with the documented code.  source names where it came from. */
void cli_load_design(const struct options *o, struct td_design *d,
    char *source, size_t size);
/* Flushes standard output: 0, or 74 (quietly on a closed pipe). */
int cli_finish_output(void);
/* Sets the units results are shown in (see main.c). */
void cli_show_units(const struct options *o, struct td_design *d);
/* --write, in --units or else the preset's own units. */
int cli_write_design(const struct options *o, const struct td_design *shown,
    enum td_units file_units);
/* The modes; each returns the exit code. */
int run_batch(const struct options *o);
int run_table(const struct options *o);
int run_sweep(const struct options *o);
int run_compare(const struct options *o);
int run_sensitivity(const struct options *o);
int run_solve(const struct options *o);
int run_locus(const struct options *o);
int run_plot(const struct options *o);

#endif
