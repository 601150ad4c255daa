/* The editor's panels on the screen: for each, where it goes below the
 * width of a column of its own, its smallest size, the lines it needs,
 * and its draw functions.  The layout (tui_draw.c) walks this table; a
 * new panel is a row here, beside its editor_*.c and tui_*.c. */
#include "td_editor.h"
#include "td_plot.h"
#include "td_tui.h"

const struct td_tui_panel td_tui_panels[] = {
	/* Table 2: a heading of two lines, six rows and a footer. */
	{ &td_panel_sens, TD_TUI_UNDER_RESULTS, 12, 2, 3 + 6,
	  td_tui_draw_sens, NULL },
	/* The plot: a title and the plot's text. */
	{ &td_panel_plot, TD_TUI_UNDER_TABLE, 1, 1, 1 + TD_PLOT_TEXT_MIN_H,
	  td_tui_draw_plot, NULL },
	{ &td_panel_goal, TD_TUI_UNDER_TABLE, 12, 1, 0,
	  td_tui_draw_goal, td_tui_goal_results },
};

const size_t td_tui_npanels = sizeof(td_tui_panels) /
    sizeof(td_tui_panels[0]);
