/* The full-screen editor: a client of the library.
 *
 * td_tui_run() is what main() calls.  The rest is shared by the screen
 * files (src/tui*.c), the headless screen tests, the benchmark and the
 * self-test; none of it needs <curses.h> to be included.  The screen
 * files call downwards only: tui.c (the terminal) -> tui_draw.c (the
 * frame) -> tui_panels.c -> the panels (tui_sens.c, tui_plot.c,
 * tui_goal.c), tui_table.c and tui_screens.c -> tui_results.c ->
 * tui_text.c. */
#ifndef TD_TUI_H
#define TD_TUI_H

#include <stddef.h>

#include "td_cases.h"
#include "td_params.h"
#include "td_physics.h"
#include "td_units.h"

struct td_tui_options {
	const char *path; /* the file the design came from; NULL: built-in */
	int no_color;
	int no_mouse;
	int modified;     /* start marked modified (--set was given) */
};

/* Whether a terminal type serves the editor (tui_term.c). */
enum { TD_TERM_OK, TD_TERM_UNKNOWN, TD_TERM_NO_CURSOR };
int td_tui_term_check(const char *type);

/* Runs the editor on d until the user quits.  Returns a status (enum
 * td_status); *signo is the signal that ended it (SIGTERM, SIGHUP, ...),
 * or 0 when the user quit. */
int td_tui_run(struct td_design *d, const struct td_tui_options *o,
    int *signo);

/* Below this the "terminal too small" screen is shown. */
#define TD_TUI_MIN_COLS 60
#define TD_TUI_MIN_LINES 16

struct td_editor;

/* How the screen looks: chosen once at start. */
struct td_tui_look {
	int utf8;  /* markers and rules in UTF-8, else ASCII */
	int color; /* colour pairs, else bold/reverse */
	int mouse;
};

/* Roles of text on screen; tui_draw.c maps them to attributes. */
enum td_role {
	TD_R_NORMAL, TD_R_TITLE, TD_R_HEADER, TD_R_SELECTED, TD_R_BAND,
	TD_R_OK, TD_R_ERROR, TD_R_PREVIEW, TD_R_KEY, TD_R_EDIT, TD_R_QUESTION,
	TD_R_LEVER, TD_R_LEVER_SEL, TD_R_WORST, TD_R_COUNT
};

/* ---- text on the screen (tui_text.c) ---- */

/* Sets up colour pairs (after the screen is open) and the look. */
void td_tui_theme(const struct td_tui_look *lk);
int td_tui_utf8(void);
/* Text in a cell range, clipped to width columns (never past the
 * screen); pad fills the rest with blanks.  Returns columns used. */
int td_tui_put(int y, int x, int width, const char *s, enum td_role role,
    int pad);
/* A text field from character first on, in width columns: the text in
 * role, its selected part (what typing replaces) shown selected, the
 * rest padded when pad.  Returns the columns used. */
struct td_lineedit;
int td_tui_field(int y, int x, int width, const struct td_lineedit *le,
    size_t first, enum td_role role, int pad);
/* The bytes of s that make its next line of at most w columns (UTF-8
 * continuation bytes take none): cut at the last space when the rest
 * does not fit, or in a word longer than the line. */
size_t td_tui_cut(const char *s, int w);
/* Text wrapped at spaces into lines y.. y1-1 of a pane; returns the
 * next free line. */
int td_tui_wrap(int y, int y1, int x, int w, const char *s,
    enum td_role role);
/* A result for people: three decimals, or when that is longer than 12
 * columns, rounded to 12 (td_num_fit); buf holds TD_NUM_BUF bytes. */
void td_tui_fixed3(double v, char *buf);
/* Display columns of UTF-8 text. */
int td_tui_cols(const char *s);
/* A vertical rule in column x, lines y0..y1-1. */
void td_tui_rule(int x, int y0, int y1);
/* Where the terminal cursor belongs after td_tui_draw(), or -1. */
void td_tui_cursor(int *y, int *x);
void td_tui_set_cursor(int y, int x);
/* Starts a frame: no cursor yet.  td_tui_frame() counts the frames, so
 * that a panel can tell whether it was drawn in the last one. */
void td_tui_frame_begin(void);
unsigned long td_tui_frame(void);

/* ---- the results column (tui_results.c) ---- */

/* Where results go, and what they are compared with. */
struct td_tui_pane {
	int x, w, y, y1;   /* text from column x, w wide, lines y..y1-1 */
	enum td_units units;          /* shown in */
	const struct td_design *d;
	const struct td_results *r;
	const struct td_results *ref; /* NULL: no change shown */
	const char *ref_word;         /* "reference", "now" */
	/* d's load cases evaluated: the worst case of each result is shown
	 * beside it; NULL when d has none */
	const struct td_case_run *cases;
};
/* A heading, then the results: in full with blank lines when they fit,
 * else in full without them, else one line each (compact 1, or 2 for
 * the four main ones only).  p->y ends below the last line. */
void td_tui_results(struct td_tui_pane *p, const char *head,
    enum td_role hrole, int compact);

/* ---- the input table and the info line (tui_table.c) ---- */

/* The table's place and columns. */
struct td_tui_table {
	int w;            /* width, from column 0 */
	int y, h;         /* first screen row of the rows, rows shown */
	int labw, vw, uw; /* label, value and unit columns; uw 0: none */
	int short_units;  /* rates without their "/truck" or "/spring" */
};
/* The columns of a table at most avail columns wide: the label, value
 * and unit columns in full when they fit (the table is then no wider
 * than its content), else the rates' units in their short form, then a
 * narrower value column and shorter labels, then no unit column.  Sets
 * every field but y and h. */
void td_tui_table_fit(struct td_tui_table *t, int avail, enum td_units u);
/* The table's heading and rows from ed->top, and the marks of rows
 * above and below those shown (in column t->w, the rule's). */
void td_tui_draw_table(struct td_editor *ed, const struct td_tui_table *t);
/* The info line at line y: the selected row's key, symbol, unit (with
 * "per truck" or "per spring" when the table shows the short form) and
 * allowed range, after the mark ! and the warning of a value outside
 * its typical range. */
void td_tui_draw_info(const struct td_editor *ed, int y, int short_units);

/* ---- the main screen (tui_draw.c) and its panels ---- */

/* Draws the whole screen for the editor's state into stdscr (no
 * refresh); keeps ed->top and ed->page in step with the layout. */
void td_tui_draw(struct td_editor *ed);
/* A mouse click at a cell: selects a row or a preset, or acts as the key
 * of the key-bar item under it. */
int td_tui_click(struct td_editor *ed, int y, int x);
/* A mouse event of the terminal: a press of the first button (a second
 * on the same cell soon after starts an edit), or the wheel (dir -1 up,
 * 1 down).  now_ms: a monotonic time in milliseconds. */
#define TD_TUI_DOUBLE_MS 400
#define TD_TUI_WHEEL_ROWS 3
int td_tui_mouse(struct td_editor *ed, int y, int x, int wheel, long now_ms);

/* A rectangle of the screen: lines y..y+h-1, columns x..x+w-1. */
struct td_rect {
	int y, x, h, w;
};

/* At this width and more a side panel gets a column of its own right of
 * the results; below it goes where its row says. */
#define TD_TUI_WIDE_COLS 120
enum td_tui_place {
	TD_TUI_UNDER_TABLE,    /* a shorter table, the panel below it */
	TD_TUI_UNDER_RESULTS   /* a slimmer table, one line a result, the
	                        * panel below them */
};

/* An editor panel, its half on the screen (its other half, keys and
 * state, is its struct td_panel): each tui_<panel>.c defines one, and
 * tui_panels.c lists them.  The layout walks td_tui_panels: the panel
 * whose mode the editor is in takes the table's place; else the side
 * panel open is drawn beside the results or where .narrow says. */
struct td_tui_panel {
	const struct td_panel *panel;
	enum td_tui_place narrow;
	int min_w, min_h;  /* it is not drawn in a smaller rectangle */
	int want_h;        /* narrow: the lines it needs to show its content */
	int wide;          /* it wants the width (the plot): on a wide screen
	                    * under one-line results, right of a table that
	                    * gives up its long units, instead of beside the
	                    * full results */
	void (*draw)(struct td_editor *ed, const struct td_rect *r);
	/* A panel with a mode: the results column while it is open; NULL:
	 * the results of the design shown, as without it. */
	void (*results)(struct td_editor *ed, const struct td_rect *r);
};
extern const struct td_tui_panel *const td_tui_panels[]; /* tui_panels.c */
extern const size_t td_tui_npanels;

/* Where the last td_tui_draw() put the plot panel's td_plot_text lines:
 * first line, column, width and height; y and x -1 when no plot was
 * drawn (closed, the modes view, or too small). */
void td_tui_plot_geometry(int *y, int *x, int *w, int *h);

/* ---- the screens other than the main one (tui_screens.c) ---- */

void td_tui_draw_help(struct td_editor *ed);
void td_tui_draw_picker(struct td_editor *ed);
/* The recovery question at start: what it would restore (tui_recover.c). */
void td_tui_draw_recovery(struct td_editor *ed);
void td_tui_draw_small(const struct td_editor *ed);

/* A screen with no terminal: newterm() on /dev/null, lines x cols.
 * Returns 0, or -1 when no terminal description could be loaded. */
int td_tui_headless_open(int lines, int cols, const struct td_tui_look *lk);
void td_tui_headless_close(void);
/* Feeds a key as a terminal would deliver it (curses key code when
 * is_code, else a character) through the real translation. */
int td_tui_feed(struct td_editor *ed, int is_code, int key);
/* Writes the screen as text, one line per row; with attrs, each text
 * line is followed by a line of attribute letters: '.' plain, 'R'
 * reverse, 'X' bold and reverse, 'U' underline (bold or not), 'B' bold,
 * 'C' colour only.  Returns the length, or -1 when size is too small. */
int td_tui_dump(char *buf, size_t size, int attrs);
/* Renders the editor headless once and checks the screen. */
int td_tui_selftest(char *detail, size_t size);

#endif
