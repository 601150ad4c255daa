/* The main screen: title, input table, outputs, message line, key bar.
 * Everything is drawn on stdscr and clipped to it, so no window of zero
 * or negative size ever exists. */
#include <curses.h>
#include <stdio.h>
#include <string.h>
#include <wchar.h>

#include "td_editor.h"
#include "td_num.h"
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
};

static struct td_tui_look look;
static attr_t role_attr[TD_R_COUNT];
static int cursor_y = -1, cursor_x = -1;

/* The layout of the main screen for the current size. */
struct layout {
	int lw;      /* input table width, from column 0 */
	int rx, rw;  /* outputs pane */
	int vw, uw, labw; /* value, unit and label columns */
	int ty, th;  /* table rows: first screen row and how many */
	int info_y, msg_y, bar_y;
};
static struct layout lay;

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
		size_t k = mbrtowc(&wc, s, left, &st);
		int w;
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

static void
compute_layout(struct td_editor *ed)
{
	lay.rw = COLS * 3 / 10 > 28 ? COLS * 3 / 10 : 28;
	lay.lw = COLS - lay.rw - 1;
	lay.rx = lay.lw + 1;
	lay.vw = lay.lw >= 70 ? 14 : 10;
	lay.uw = lay.lw - 4 - 28 - 1 - lay.vw - 1;
	if (lay.uw > 19)
		lay.uw = 19;
	if (lay.uw < 8) {
		lay.uw = lay.lw - 4 - 16 - 1 - lay.vw - 1;
		lay.uw = lay.uw > 8 ? 8 : lay.uw < 0 ? 0 : lay.uw;
	}
	lay.labw = lay.lw - 4 - lay.vw - 1 - (lay.uw ? lay.uw + 1 : 0);
	if (lay.labw > 28)
		lay.labw = 28;
	lay.ty = 2;
	lay.th = LINES - 5;
	lay.info_y = LINES - 3;
	lay.msg_y = LINES - 2;
	lay.bar_y = LINES - 1;

	ed->page = lay.th;
	if (ed->row < ed->top)
		ed->top = ed->row;
	if (ed->row >= ed->top + lay.th)
		ed->top = ed->row - lay.th + 1;
	if (ed->top > TD_NPARAM - lay.th)
		ed->top = TD_NPARAM - lay.th;
	if (ed->top < 0)
		ed->top = 0;
}

static void
draw_title(const struct td_editor *ed)
{
	const char *dash = look.utf8 ? " \xe2\x80\x94 " : " - ";
	const char *mark = td_editor_modified(ed) ? " [modified]" : "";
	char buf[TD_PATH_MAX + TD_NAME_MAX + 64];
	int ml = (int)strlen(mark), used;

	snprintf(buf, sizeof(buf), " truckdyn%s%s%s%s", dash,
	    ed->d.name[0] ? ed->d.name : "(unnamed design)", dash,
	    ed->path[0] ? ed->path : "built-in");
	used = td_tui_put(0, 0, COLS - ml, buf, TD_R_TITLE, 0);
	used += td_tui_put(0, used, ml, mark, TD_R_TITLE, 0);
	td_tui_put(0, used, COLS - used, "", TD_R_TITLE, 1);
}

static void
draw_row(struct td_editor *ed, int i, int y)
{
	const struct td_param *p = &td_params[i];
	int sel = i == ed->row;
	enum td_role role = sel ? TD_R_SELECTED : TD_R_NORMAL;
	char buf[64], num[TD_NUM_BUF];
	int vx = 4 + lay.labw + 1;

	snprintf(buf, sizeof(buf), "%2d.", p->item);
	td_tui_put(y, 0, 4, buf, role, 1);
	td_tui_put(y, 4, lay.labw + 1, p->label, role, 1);
	if (sel && ed->mode == TD_ED_EDIT) {
		/* The field: typed text, scrolled to keep the cursor shown. */
		char text[TD_LE_MAX * 4 + 1];
		size_t first = td_le_scroll(&ed->le, lay.vw, ed->le_first);
		ed->le_first = first;
		td_le_text_from(&ed->le, first, text, sizeof(text));
		td_tui_put(y, vx, lay.vw, text, TD_R_EDIT, 1);
		cursor_y = y;
		cursor_x = vx + td_le_width(&ed->le, first, ed->le.cur);
	} else {
		int w;
		td_num_format(ed->d.v[i], num);
		w = (int)strlen(num);
		if (w < lay.vw)
			td_tui_put(y, vx, lay.vw - w, "", role, 1);
		td_tui_put(y, vx + (w < lay.vw ? lay.vw - w : 0),
		    w < lay.vw ? w : lay.vw, num, role, 0);
	}
	if (lay.uw) {
		td_tui_put(y, vx + lay.vw, 1, "", role, 1);
		td_tui_put(y, vx + lay.vw + 1, lay.uw, p->unit, role, 1);
	}
	/* Spare room up to the separator stays in the row's colour. */
	{
		int end = vx + lay.vw + (lay.uw ? lay.uw + 1 : 0);
		if (end < lay.lw)
			td_tui_put(y, end, lay.lw - end, "", role, 1);
	}
}

static void
draw_table(struct td_editor *ed)
{
	char head[128];

	snprintf(head, sizeof(head), "%-*s%*s", 4 + lay.labw + 1, "  # Input",
	    lay.vw, "Value");
	td_tui_put(1, 0, lay.lw, head, TD_R_HEADER, 1);
	if (lay.uw)
		td_tui_put(1, 4 + lay.labw + 1 + lay.vw + 1, lay.uw, "Unit",
		    TD_R_HEADER, 0);
	for (int k = 0; k < lay.th && ed->top + k < TD_NPARAM; k++)
		draw_row(ed, ed->top + k, lay.ty + k);
	for (int y = 1; y < lay.info_y; y++)
		td_tui_put(y, lay.lw, 1, look.utf8 ? "\xe2\x94\x82" : "|",
		    TD_R_NORMAL, 0);
}

/* One output line: text in a role, then plain text after it. */
static int
out_line(int y, const char *value, enum td_role role, const char *rest)
{
	int used;

	if (y >= lay.info_y)
		return y;
	used = td_tui_put(y, lay.rx + 1, lay.rw - 1, value, role, 0);
	if (rest && rest[0])
		td_tui_put(y, lay.rx + 1 + used, lay.rw - 1 - used, rest,
		    TD_R_NORMAL, 0);
	return y + 1;
}

static const char *
marker(enum td_band b)
{
	if (b == TD_BAND_HIGH)
		return look.utf8 ? " \xe2\x96\xb2" : " HIGH";
	if (b == TD_BAND_LOW)
		return look.utf8 ? " \xe2\x96\xbc" : " LOW";
	return "";
}

static int
band_value(int y, double v, const char *unit, enum td_band b, double lo,
    double hi)
{
	char val[64], band[48];
	const char *dash = look.utf8 ? "\xe2\x80\x93" : "-";

	snprintf(val, sizeof(val), "%.3f %s%s", v, unit, marker(b));
	snprintf(band, sizeof(band), " (%.2f%s%.2f)", lo, dash, hi);
	return out_line(y, val, b == TD_BAND_OK ? TD_R_OK : TD_R_BAND, band);
}

static void
draw_outputs(const struct td_editor *ed)
{
	int preview, y = 1;
	const struct td_results *r = td_editor_results(ed, &preview);
	int gap = lay.info_y - 1 >= 15; /* room for blank lines between */
	char val[64];

	y = out_line(y, preview ? "Results (preview)" : "Results",
	    preview ? TD_R_PREVIEW : TD_R_HEADER, NULL);
	y += gap;
	y = out_line(y, "Vertical natural frequency", TD_R_NORMAL, NULL);
	y = band_value(y, r->vertical_hz, "Hz", r->vertical_band,
	    TD_VERTICAL_HZ_MIN, TD_VERTICAL_HZ_MAX);
	y += gap;
	y = out_line(y, "Roll natural frequency", TD_R_NORMAL, NULL);
	if (r->roll_status == TD_ROLL_OK)
		y = band_value(y, r->roll_hz, "Hz", r->roll_band,
		    TD_ROLL_HZ_MIN, TD_ROLL_HZ_MAX);
	else
		y = out_line(y, "unstable in roll", TD_R_BAND, NULL);
	y += gap;
	y = out_line(y, "Distance to roll centre", TD_R_NORMAL, NULL);
	snprintf(val, sizeof(val), "%.3f in", r->roll_center_in);
	y = out_line(y, val, TD_R_NORMAL, NULL);
	y += gap;
	y = out_line(y, "Hunting speed", TD_R_NORMAL, NULL);
	if (r->hunting_status == TD_HUNT_CRITICAL) {
		snprintf(val, sizeof(val), "%.3f mph", r->hunting_mph);
		y = out_line(y, val, TD_R_NORMAL, NULL);
		y = out_line(y, "linear critical speed", TD_R_NORMAL, NULL);
		if (r->has_restabilize) {
			snprintf(val, sizeof(val), "stable again above %.3f mph",
			    r->restabilize_mph);
			out_line(y, val, TD_R_NORMAL, NULL);
		}
	} else {
		out_line(y, look.utf8 ? "none \xe2\x80\x94 stable at all speeds" :
		    "none - stable at all speeds", TD_R_OK, NULL);
	}
}

static void
draw_info(const struct td_editor *ed)
{
	const struct td_param *p = &td_params[ed->row];
	char range[128], buf[320];

	td_param_range(ed->row, range, sizeof(range));
	snprintf(buf, sizeof(buf), " %s (%s, %s): %s", p->key, p->symbol,
	    p->unit, range);
	td_tui_put(lay.info_y, 0, COLS, buf, TD_R_NORMAL, 1);
}

/* The message line: a question, a prompt with its field, or a message. */
static void
draw_message(struct td_editor *ed)
{
	if (ed->mode == TD_ED_ASK) {
		td_tui_put(lay.msg_y, 0, COLS, ed->ask_text, TD_R_QUESTION, 0);
	} else if (ed->mode == TD_ED_PROMPT) {
		char text[TD_LE_MAX * 4 + 1];
		int lx = td_tui_put(lay.msg_y, 0, COLS, ed->prompt_label,
		    TD_R_QUESTION, 0);
		int fw = COLS - lx - 1;
		size_t first = td_le_scroll(&ed->prompt, fw, ed->prompt_first);
		ed->prompt_first = first;
		td_le_text_from(&ed->prompt, first, text, sizeof(text));
		td_tui_put(lay.msg_y, lx, fw, text, TD_R_NORMAL, 0);
		cursor_y = lay.msg_y;
		cursor_x = lx + td_le_width(&ed->prompt, first, ed->prompt.cur);
		/* The message, if any, goes where the info line was. */
		if (ed->msg[0])
			td_tui_put(lay.info_y, 0, COLS, ed->msg, ed->msg_error ?
			    TD_R_ERROR : TD_R_NORMAL, 1);
		return;
	} else if (ed->msg[0]) {
		td_tui_put(lay.msg_y, 0, COLS, ed->msg, ed->msg_error ?
		    TD_R_ERROR : TD_R_NORMAL, 0);
	}
}

void
td_tui_draw_keybar(const struct td_editor *ed, int y)
{
	int ctx = td_editor_ctx(ed), x = 0;

	for (size_t i = 0; i < td_nkeytable && x < COLS; i++) {
		const struct td_keybind *b = &td_keytable[i];
		if (!b->bar || !(b->ctx & ctx))
			continue;
		if (x > 0)
			x += td_tui_put(y, x, COLS - x, "  ", TD_R_NORMAL, 0);
		x += td_tui_put(y, x, COLS - x, b->barkey, TD_R_KEY, 0);
		x += td_tui_put(y, x, COLS - x, " ", TD_R_NORMAL, 0);
		x += td_tui_put(y, x, COLS - x, b->bar, TD_R_NORMAL, 0);
	}
}

void
td_tui_draw(struct td_editor *ed)
{
	cursor_y = cursor_x = -1;
	erase();
	if (COLS < TD_TUI_MIN_COLS || LINES < TD_TUI_MIN_LINES) {
		td_tui_draw_small(ed);
		return;
	}
	compute_layout(ed);
	draw_title(ed);
	if (ed->mode == TD_ED_HELP) {
		td_tui_draw_help(ed);
		return;
	}
	if (ed->mode == TD_ED_PICKER) {
		td_tui_draw_picker(ed);
		td_tui_draw_keybar(ed, lay.bar_y);
		return;
	}
	draw_table(ed);
	draw_outputs(ed);
	draw_info(ed);
	draw_message(ed);
	td_tui_draw_keybar(ed, lay.bar_y);
}

int
td_tui_click(struct td_editor *ed, int y, int x)
{
	if (COLS < TD_TUI_MIN_COLS || LINES < TD_TUI_MIN_LINES)
		return 0;
	if (ed->mode == TD_ED_TABLE && x < lay.lw && y >= lay.ty &&
	    y < lay.ty + lay.th)
		return td_editor_select(ed, ed->top + y - lay.ty);
	if (ed->mode == TD_ED_PICKER && y >= 2 && y < LINES - 4)
		return td_editor_pick_select(ed, ed->pick_top + y - 2);
	return 0;
}
