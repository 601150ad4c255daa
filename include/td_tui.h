/* The full-screen editor: a client of the library. */
#ifndef TD_TUI_H
#define TD_TUI_H

#include "td_params.h"

struct td_tui_options {
	const char *path; /* the file the design came from; NULL: built-in */
	int no_color;
	int no_mouse;
	int modified;     /* start marked modified (--set was given) */
};

/* Runs the editor on d until the user quits.  Returns the exit code. */
int td_tui_run(struct td_design *d, const struct td_tui_options *o);

#endif
