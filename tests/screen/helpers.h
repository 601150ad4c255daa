/* What the headless screen tests share (helpers.c): a screen opened on
 * /dev/null with the editor on the built-in design, keys fed through the
 * real translation, and the screen read back. */
#ifndef TD_SCREEN_HELPERS_H
#define TD_SCREEN_HELPERS_H

#include <stddef.h>

#include "td_editor.h"

/* The last dump, and the editor on screen. */
extern char screen[1 << 17];
extern struct td_editor ed;

/* A lines x cols screen with colour and UTF-8 or not; the editor on the
 * built-in design. */
void open_screen(int lines, int cols, int color, int utf8);
void close_screen(void);
/* Draws and dumps (with attribute lines when attrs); returns the dump. */
const char *shot(int attrs);
/* Row y of the last text-only dump. */
void row_of(int y, char *out, size_t size);
/* The attribute letter under the first cell of text on screen (needs a
 * dump with attributes). */
char attr_at(const char *text);
void feed_text(const char *s);
void feed_code(int code, int times);

#endif
