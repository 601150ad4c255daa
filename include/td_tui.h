/* The full-screen editor: a client of the library.
 *
 * td_tui_run() is what main() calls.  The rest is shared by the screen
 * files (src/tui*.c), the headless screen tests, the benchmark and the
 * self-test; none of it needs <curses.h> to be included. */
#ifndef TD_TUI_H
#define TD_TUI_H

#include <stddef.h>

#include "td_params.h"

struct td_tui_options {
	const char *path; /* the file the design came from; NULL: built-in */
	int no_color;
	int no_mouse;
	int modified;     /* start marked modified (--set was given) */
};

/* Whether a terminal type serves the editor (tui_term.c). */
enum { TD_TERM_OK, TD_TERM_UNKNOWN, TD_TERM_NO_CURSOR };
int td_tui_term_check(const char *type);

/* Runs the editor on d until the user quits.  Returns the exit code:
 * 0, or 128 + the signal number after SIGTERM or SIGHUP. */
int td_tui_run(struct td_design *d, const struct td_tui_options *o);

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
	TD_R_LEVER, TD_R_LEVER_SEL, TD_R_COUNT
};

/* Sets up colour pairs (after the screen is open) and the look. */
void td_tui_theme(const struct td_tui_look *lk);
/* Draws the whole screen for the editor's state into stdscr (no
 * refresh); keeps ed->top and ed->page in step with the layout. */
void td_tui_draw(struct td_editor *ed);
/* Where the last td_tui_draw() put the plot panel's td_plot_text lines:
 * first line, column, width and height; y and x -1 when no plot was
 * drawn (closed, the modes view, or too small). */
void td_tui_plot_geometry(int *y, int *x, int *w, int *h);
/* Where the terminal cursor belongs after td_tui_draw(), or -1. */
void td_tui_cursor(int *y, int *x);
void td_tui_set_cursor(int y, int x);
/* A mouse click at a cell: selects a row or a preset. */
int td_tui_click(struct td_editor *ed, int y, int x);
/* Text in a cell range, clipped to width columns (never past the
 * screen); pad fills the rest with blanks.  Returns columns used. */
int td_tui_put(int y, int x, int width, const char *s, enum td_role role,
    int pad);
int td_tui_utf8(void);

/* The screens other than the main one (tui_screens.c). */
void td_tui_draw_help(struct td_editor *ed);
void td_tui_draw_picker(struct td_editor *ed);
void td_tui_draw_small(const struct td_editor *ed);
void td_tui_draw_keybar(const struct td_editor *ed, int y);
/* The goal-seek dialog in a pane (tui_screens.c). */
void td_tui_draw_goal(struct td_editor *ed, int x, int y0, int y1, int w);
/* Text wrapped at spaces into lines y.. y1-1 of a pane; returns the
 * next free line. */
int td_tui_wrap(int y, int y1, int x, int w, const char *s,
    enum td_role role);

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
