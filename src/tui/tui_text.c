/* Text on the screen: the roles of text and their attributes (colour, or
 * bold and reverse without it), text put in a cell range and clipped to
 * it (so no window of zero or negative size ever exists), wrapped text,
 * rules, and where the cursor goes.  Every other screen file draws with
 * these. */
#include <curses.h>
#include <stdio.h>
#include <string.h>
#include <wchar.h>

#include "td_human.h"
#include "td_lineedit.h"
#include "td_tui.h"

/* Each role: colour (or -1 for none), attributes with colour, and the
 * attributes on a monochrome terminal or under NO_COLOR. */
static const struct {
	short fg;
	attr_t color_attr;
	attr_t mono_attr;
} roles[TD_R_COUNT] = {
	[TD_R_NORMAL] = { -1, A_NORMAL, A_NORMAL },
	[TD_R_TITLE] = { COLOR_CYAN, A_REVERSE | A_BOLD, A_REVERSE | A_BOLD },
	[TD_R_HEADER] = { -1, A_BOLD, A_BOLD },
	[TD_R_SELECTED] = { -1, A_REVERSE, A_REVERSE },
	[TD_R_BAND] = { COLOR_RED, A_BOLD, A_BOLD | A_REVERSE },
	[TD_R_OK] = { COLOR_GREEN, A_NORMAL, A_NORMAL },
	[TD_R_ERROR] = { COLOR_RED, A_BOLD, A_BOLD },
	[TD_R_PREVIEW] = { COLOR_YELLOW, A_BOLD, A_BOLD | A_UNDERLINE },
	[TD_R_KEY] = { COLOR_CYAN, A_REVERSE, A_REVERSE },
	[TD_R_EDIT] = { -1, A_UNDERLINE | A_BOLD, A_UNDERLINE | A_BOLD },
	[TD_R_QUESTION] = { COLOR_YELLOW, A_BOLD, A_BOLD | A_REVERSE },
	[TD_R_LEVER] = { -1, A_BOLD, A_BOLD },
	[TD_R_LEVER_SEL] = { -1, A_BOLD | A_REVERSE, A_BOLD | A_REVERSE },
	/* the worst load case of a result, out of its band */
	[TD_R_WORST] = { COLOR_RED, A_BOLD | A_REVERSE, A_BOLD | A_REVERSE },
};

static struct td_tui_look look;
static attr_t role_attr[TD_R_COUNT];
static int cursor_y = -1, cursor_x = -1;
static unsigned long frame;

int
td_tui_utf8(void)
{
	return look.utf8;
}

void
td_tui_theme(const struct td_tui_look *lk)
{
	look = *lk;
	if (look.color && has_colors() && start_color() != ERR) {
		use_default_colors();
		for (int i = 0; i < TD_R_COUNT; i++) {
			role_attr[i] = roles[i].color_attr;
			if (roles[i].fg >= 0 && init_pair((short)i, roles[i].fg,
			    -1) != ERR)
				role_attr[i] |= COLOR_PAIR(i);
		}
		return;
	}
	look.color = 0;
	for (int i = 0; i < TD_R_COUNT; i++)
		role_attr[i] = roles[i].mono_attr;
}

void
td_tui_cursor(int *y, int *x)
{
	*y = cursor_y;
	*x = cursor_x;
}

void
td_tui_set_cursor(int y, int x)
{
	cursor_y = y;
	cursor_x = x;
}

int
td_tui_put(int y, int x, int width, const char *s, enum td_role role,
    int pad)
{
	wchar_t buf[512];
	mbstate_t st;
	size_t left = strlen(s), n = 0;
	int used = 0, cut = 0;

	if (y < 0 || y >= LINES || x < 0 || x >= COLS || width <= 0)
		return 0;
	if (width > COLS - x)
		width = COLS - x;
	memset(&st, 0, sizeof(st));
	while (left > 0 && n < sizeof(buf) / sizeof(buf[0]) - 2) {
		wchar_t wc;
		size_t k;
		int w;
		/* Printable ASCII, most of the screen, needs no conversion. */
		if ((unsigned char)*s >= 0x20 && (unsigned char)*s < 0x7f) {
			if (used + 1 > width) {
				cut = 1;
				break;
			}
			buf[n++] = (wchar_t)*s++;
			used++;
			left--;
			continue;
		}
		k = mbrtowc(&wc, s, left, &st);
		if (k == (size_t)-1 || k == (size_t)-2) {
			wc = L'?';
			k = 1;
			memset(&st, 0, sizeof(st));
		} else if (k == 0) {
			break;
		}
		w = wcwidth(wc);
		if (w < 0)
			wc = L'?', w = 1;
		if (used + w > width) {
			cut = 1;
			break;
		}
		buf[n++] = wc;
		used += w;
		s += k;
		left -= k;
	}
	if (cut && width > 0) {
		/* Mark the cut with an ellipsis in the last column. */
		while (n > 0 && used + 1 > width) {
			int w = wcwidth(buf[--n]);
			used -= w > 0 ? w : 1;
		}
		buf[n++] = look.utf8 ? L'\x2026' : L'~';
		used++;
	}
	while (pad && used < width && n < sizeof(buf) / sizeof(buf[0]) - 1) {
		buf[n++] = L' ';
		used++;
	}
	buf[n] = L'\0';
	attrset(role_attr[role]);
	mvaddnwstr(y, x, buf, (int)n);
	attrset(A_NORMAL);
	return used;
}

void
td_tui_fixed3(double v, char *buf)
{
	if (snprintf(buf, TD_NUM_BUF, "%.3f", v) > 12)
		td_num_fit(v, 12, buf);
}

int
td_tui_cols(const char *s)
{
	int n = 0;

	for (; *s; s++)
		n += ((unsigned char)*s & 0xc0) != 0x80;
	return n;
}

void
td_tui_frame_begin(void)
{
	cursor_y = cursor_x = -1;
	frame++;
}

unsigned long
td_tui_frame(void)
{
	return frame;
}

void
td_tui_rule(int x, int y0, int y1)
{
	for (int y = y0; y < y1; y++)
		td_tui_put(y, x, 1, look.utf8 ? "\xe2\x94\x82" : "|",
		    TD_R_NORMAL, 0);
}

size_t
td_tui_cut(const char *s, int w)
{
	size_t len = strlen(s), cut = len, cols = 0, i;

	for (i = 0; i < len; i++)
		if (((unsigned char)s[i] & 0xc0) != 0x80 && cols++ == (size_t)w)
			break;
	if (i < len) {
		cut = i;
		while (cut > 0 && s[cut] != ' ')
			cut--;
		if (cut == 0)
			cut = i;
	}
	return cut;
}

int
td_tui_wrap(int y, int y1, int x, int w, const char *s, enum td_role role)
{
	char line[512];

	while (*s && y < y1 && w > 0) {
		size_t cut = td_tui_cut(s, w);
		if (cut >= sizeof(line))
			cut = sizeof(line) - 1;
		snprintf(line, sizeof(line), "%.*s", (int)cut, s);
		td_tui_put(y++, x, w, line, role, 0);
		s += cut;
		while (*s == ' ')
			s++;
	}
	return y;
}

int
td_tui_field(int y, int x, int width, const struct td_lineedit *le,
    size_t first, enum td_role role, int pad)
{
	char text[TD_LE_MAX * 4 + 1];
	size_t from = le->sel && le->sel_from > first ? le->sel_from : first;
	int used = 0;

	if (!le->sel || from > first) {
		/* The part before the selection, or all of it. */
		struct td_lineedit head = *le;
		head.len = le->sel ? from : le->len;
		head.buf[head.len] = L'\0';
		td_le_text_from(&head, first, text, sizeof(text));
		used = td_tui_put(y, x, width, text, role, 0);
	}
	if (le->sel) {
		td_le_text_from(le, from, text, sizeof(text));
		used += td_tui_put(y, x + used, width - used, text,
		    TD_R_SELECTED, 0);
	}
	if (pad && used < width)
		td_tui_put(y, x + used, width - used, "", role, 1);
	return used;
}
