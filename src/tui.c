/* Placeholder until the editor lands: shows the report. */
#include <stdio.h>

#include "td_physics.h"
#include "td_report.h"
#include "td_tui.h"

int
td_tui_run(struct td_design *d, const struct td_tui_options *o)
{
	struct td_results r;

	td_compute(d, &r);
	td_report_text(stdout, d, &r, o->path ? o->path : "built-in");
	return 0;
}
