/* What the editor tests share (helpers.c). */
#ifndef TD_TEST_HELPERS_H
#define TD_TEST_HELPERS_H

#include "td_editor.h"
#include "td_lineedit.h"

/* The test's folder; setup_tmp makes it and points XDG_DATA_HOME into
 * it, teardown_tmp removes it (cmocka fixtures). */
extern char tmpdir[256];
int setup_tmp(void **state);
int teardown_tmp(void **state);
/* The text of a line editor, asserted to fit 256 bytes. */
void le_text(const struct td_lineedit *le, char *buf);
/* Types s ('\n' is Enter); returns the flags of all its keys. */
int keys(struct td_editor *ed, const char *s);
/* Moves the selection to row, from the first. */
void go_row(struct td_editor *ed, int row);
/* v with three decimals, as the screen shows it; buf holds 32 bytes. */
void fmt3(double v, char *buf);
void write_file(const char *path, const char *text);
/* Types a path character by character. */
void type_path(struct td_editor *ed, const char *p);
/* The file's text (at most 64 KiB), to be freed. */
char *slurp(const char *path);

#endif
