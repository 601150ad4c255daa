/* The main screen's frame: the title, the input table with the design
 * limits, the results column, the info, message and key bar lines, and
 * the layout that gives the panel shown (tui_panels.c) its rectangle.
 * Values are shown in the design's units (US customary or SI).  The
 * other screens are in tui_screens.c. */
#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "td_editor.h"
#include "td_num.h"
#include "td_tui.h"

static enum td_units units; /* of the design shown, set on each draw */

/* Where a panel is drawn. */
enum at {
	AT_NONE,          /* no panel */
	AT_TABLE,         /* a panel with a mode, in the table's place */
	AT_BESIDE,        /* right of the results (px, pw) */
	AT_UNDER_TABLE,   /* under a shorter table (lines py..info_y-1) */
	AT_UNDER_RESULTS  /* under one-line results */
};

/* The layout of the main screen for the current size. */
struct layout {
	int lw;      /* input table width, from column 0 */
	int rx, rw;  /* results column */
	int vw, uw, labw; /* value, unit and label columns */
	int ty, th;  /* table rows: first screen row and how many */
	int info_y, msg_y, bar_y;
	const struct td_tui_panel *panel; /* the panel shown, or NULL */
	enum at at;
	int px, pw;
	int py;
};
static struct layout lay;

/* The table's columns for a table lw wide. */
static void
table_columns(void)
{
	lay.vw = lay.lw >= 70 ? 14 : 10;
	lay.uw = lay.lw - 4 - 28 - 1 - lay.vw - 1;
	if (lay.uw > 19)
		lay.uw = 19;
	if (lay.uw < 8) {
		lay.uw = lay.lw - 4 - 16 - 1 - lay.vw - 1;
		lay.uw = lay.uw > 8 ? 8 : lay.uw < 5 ? 0 : lay.uw;
	}
	lay.labw = lay.lw - 4 - lay.vw - 1 - (lay.uw ? lay.uw + 1 : 0);
	if (lay.labw > 28)
		lay.labw = 28;
}

/* The panel to show: the one whose mode the editor is in, else the side
 * panel that is open. */
static const struct td_tui_panel *
shown_panel(struct td_editor *ed)
{
	const struct td_panel *m = td_editor_mode_panel(ed);

	for (size_t i = 0; i < td_tui_npanels; i++) {
		const struct td_tui_panel *tp = td_tui_panels[i];
		if (m ? tp->panel == m : tp->panel->mode == TD_ED_TABLE &&
		    *tp->panel->open(ed))
			return tp;
	}
	return NULL;
}

static void
compute_layout(struct td_editor *ed)
{
	const struct td_tui_panel *tp = shown_panel(ed);

	lay.panel = tp;
	lay.at = AT_NONE;
	lay.rw = COLS * 3 / 10 > 28 ? COLS * 3 / 10 : 28;
	lay.lw = COLS - lay.rw - 1;
	if (tp && tp->panel->mode != TD_ED_TABLE) {
		lay.at = AT_TABLE;
	} else if (tp && COLS >= TD_TUI_WIDE_COLS) {
		/* Wide: table | results | the panel. */
		lay.at = AT_BESIDE;
		lay.rw = 30;
		lay.pw = 42 + (COLS - TD_TUI_WIDE_COLS) / 2;
		lay.lw = COLS - lay.rw - lay.pw - 2;
		lay.px = lay.lw + 1 + lay.rw + 1;
	} else if (tp && tp->narrow == TD_TUI_UNDER_TABLE) {
		lay.at = AT_UNDER_TABLE;
	} else if (tp) {
		/* Narrow: a slimmer table, the panel under one-line results. */
		lay.at = AT_UNDER_RESULTS;
		lay.lw = COLS - 44;
		lay.lw = lay.lw > 36 ? 36 : lay.lw < 29 ? 29 : lay.lw;
		lay.rw = COLS - lay.lw - 1;
	}
	lay.rx = lay.lw + 1;
	table_columns();
	lay.ty = 2;
	lay.th = LINES - 5;
	lay.info_y = LINES - 3;
	lay.msg_y = LINES - 2;
	lay.bar_y = LINES - 1;
	if (lay.at == AT_UNDER_TABLE) {
		/* The panel under a shorter table gets the lines it needs,
		 * the table at least two rows. */
		int avail = lay.info_y - 1, rows = avail / 3;
		if (rows > avail - 1 - tp->want_h)
			rows = avail - 1 - tp->want_h;
		if (rows < 2)
			rows = 2;
		lay.th = rows;
		lay.py = lay.ty + rows;
	}

	ed->page = lay.th;
	if (ed->row < ed->top)
		ed->top = ed->row;
	if (ed->row >= ed->top + lay.th)
		ed->top = ed->row - lay.th + 1;
	if (ed->top > TD_NROWS - lay.th)
		ed->top = TD_NROWS - lay.th;
	if (ed->top < 0)
		ed->top = 0;
}

/* The panel shown, in its rectangle when that is not below its size. */
static void
draw_panel(struct td_editor *ed, int y, int x, int h, int w)
{
	struct td_rect r = { y, x, h, w };

	if (w >= lay.panel->min_w && h >= lay.panel->min_h)
		lay.panel->draw(ed, &r);
}

static void
draw_title(const struct td_editor *ed)
{
	const char *dash = td_tui_utf8() ? " \xe2\x80\x94 " : " - ";
	const char *mark = td_editor_modified(ed) ? " [modified]" : "";
	const char *un = ed->d.units == TD_UNITS_SI ? "  SI units " :
	    "  US units ";
	char buf[TD_PATH_MAX + TD_NAME_MAX + 64];
	int ml = (int)strlen(mark), ul = (int)strlen(un), used;

	snprintf(buf, sizeof(buf), " truckdyn%s%s%s%s", dash,
	    ed->d.name[0] ? ed->d.name : "(unnamed design)", dash,
	    ed->path[0] ? ed->path : "built-in");
	used = td_tui_put(0, 0, COLS - ml - ul, buf, TD_R_TITLE, 0);
	used += td_tui_put(0, used, ml, mark, TD_R_TITLE, 0);
	/* The units stay at the right end. */
	td_tui_put(0, used, COLS - used - ul, "", TD_R_TITLE, 1);
	td_tui_put(0, COLS - ul, ul, un, TD_R_TITLE, 0);
}

static void
row_text(int i, const char **label, const char **unit, int *item)
{
	if (i < TD_NINPUT) {
		*label = td_params[i].label;
		*unit = td_row_unit(i, units);
		*item = i < TD_NPARAM ? td_params[i].item : 100 + i - TD_NPARAM + 1;
	} else {
		*label = td_limits[i - TD_NINPUT].label;
		*unit = td_row_unit(i, units);
		*item = -(i - TD_NINPUT + 1);
	}
}

static void
draw_row(struct td_editor *ed, int i, int y)
{
	int sel = i == ed->row;
	enum td_role role = sel ? TD_R_SELECTED : TD_R_NORMAL;
	char buf[64];
	const char *label, *unit;
	int vx = 4 + lay.labw + 1, item;

	row_text(i, &label, &unit, &item);
	if (item > 100)
		snprintf(buf, sizeof(buf), "O%d.", item - 100);
	else if (item > 0)
		snprintf(buf, sizeof(buf), "%2d.", item);
	else
		snprintf(buf, sizeof(buf), "L%d.", -item);
	if (i < TD_NINPUT && td_input_derived(&ed->d, i))
		label = i == TD_P_YAW_SPRING_RATE ? "Yaw spring rate (derived)" :
		    "Yaw damper (derived)";
	td_tui_put(y, 0, 4, buf, role, 1);
	/* An input that differs from the reference design is marked. */
	if (td_editor_ref_differs(ed, i))
		td_tui_put(y, 3, 1, td_tui_utf8() ? "\xe2\x80\xa2" : "*", role, 0);
	td_tui_put(y, 4, lay.labw + 1, label, role, 1);
	if (sel && ed->mode == TD_ED_EDIT) {
		/* The field: typed text, scrolled to keep the cursor shown. */
		char text[TD_LE_MAX * 4 + 1];
		size_t first = td_le_scroll(&ed->le, lay.vw, ed->le_first);
		ed->le_first = first;
		td_le_text_from(&ed->le, first, text, sizeof(text));
		td_tui_put(y, vx, lay.vw, text, TD_R_EDIT, 1);
		td_tui_set_cursor(y, vx + td_le_width(&ed->le, first,
		    ed->le.cur));
	} else {
		char num[TD_NUM_BUF];
		int w;
		td_row_format(&ed->d, i, num);
		w = (int)strlen(num);
		/* an optional input not given: a dash */
		if (i < TD_NINPUT && !td_input_present(&ed->d, i)) {
			snprintf(num, sizeof(num), "%s", td_tui_utf8() ?
			    "\xe2\x80\x93" : "-");
			w = 1;
		}
		if (w < lay.vw)
			td_tui_put(y, vx, lay.vw - w, "", role, 1);
		td_tui_put(y, vx + (w < lay.vw ? lay.vw - w : 0),
		    w < lay.vw ? w : lay.vw, num, role, 0);
	}
	if (lay.uw) {
		td_tui_put(y, vx + lay.vw, 1, "", role, 1);
		td_tui_put(y, vx + lay.vw + 1, lay.uw, unit, role, 1);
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
	for (int k = 0; k < lay.th && ed->top + k < TD_NROWS; k++)
		draw_row(ed, ed->top + k, lay.ty + k);
}

static void
draw_results(struct td_editor *ed)
{
	int preview;
	const struct td_results *r = td_editor_results(ed, &preview);
	struct td_tui_pane p;
	char head[64];

	p.x = lay.rx + 1;
	p.w = lay.rw - 1;
	p.y = 1;
	p.y1 = lay.info_y;
	p.units = units;
	p.d = td_editor_shown(ed);
	p.r = r;
	p.ref = ed->has_ref ? &ed->ref_r : NULL;
	p.ref_word = "reference";
	p.cases = td_editor_cases(ed);
	snprintf(head, sizeof(head), "%s%s", preview ? "Results (preview)" :
	    "Results", ed->has_ref ? (td_tui_utf8() ? ", \xce\x94 from reference" :
	    ", change from reference") : "");
	if (lay.at == AT_UNDER_RESULTS) {
		/* One line a result, then the panel below them; the roll
		 * centre and onset go when the panel would get fewer lines
		 * than it needs. */
		int brief = lay.info_y - 1 - 7 < lay.panel->want_h;
		td_tui_results(&p, head, preview ? TD_R_PREVIEW : TD_R_HEADER,
		    brief ? 2 : 1);
		draw_panel(ed, p.y, p.x, lay.info_y - p.y, p.w);
		return;
	}
	td_tui_results(&p, head, preview ? TD_R_PREVIEW : TD_R_HEADER, 0);
	if (lay.at == AT_BESIDE) {
		td_tui_rule(lay.px - 1, 1, lay.info_y);
		draw_panel(ed, 1, lay.px + 1, lay.info_y - 1, lay.pw - 1);
	}
}

static void
draw_info(const struct td_editor *ed)
{
	char buf[512], ref[TD_NUM_BUF + 16] = "";
	int row = ed->mode == TD_ED_GOAL ? ed->goal.input : ed->row;

	/* The reference value comes first, so that it is not cut off. */
	if (td_editor_ref_differs(ed, row)) {
		char num[TD_NUM_BUF];
		struct td_design rd = ed->ref;
		rd.units = units;
		td_row_format(&rd, row, num);
		snprintf(ref, sizeof(ref), ", reference %s", num);
	}
	if (row < TD_NINPUT) {
		const struct td_param *p = &td_params[row];
		const char *unit = td_row_unit(row, units);
		char range[192];
		if (p->kind == TD_INT || units == TD_UNITS_US)
			td_param_range(row, range, sizeof(range));
		else
			snprintf(range, sizeof(range), "%s up to %.4g %s",
			    p->kind == TD_GE0 ? "0 or more," : "greater than 0,",
			    td_to_units(p->max, p->dim, units), unit);
		if (td_row_state(&ed->d, row))
			snprintf(range, sizeof(range), "%s", td_row_state(&ed->d, row));
		else if (row >= TD_NPARAM)
			snprintf(range + strlen(range), sizeof(range) - strlen(range),
			    "; x removes it");
		snprintf(buf, sizeof(buf), " %s%s (%s, %s): %s", p->key, ref,
		    p->symbol, unit, range);
	} else {
		const struct td_limit *l = &td_limits[row - TD_NINPUT];
		const char *unit = td_row_unit(row, units);
		char lo[TD_NUM_BUF], hi[TD_NUM_BUF];
		td_format_in(l->min, l->dim, units, lo);
		td_format_in(l->max, l->dim, units, hi);
		snprintf(buf, sizeof(buf), " %s%s (design limit, %s): greater "
		    "than %s, up to %s %s", td_limit_name(row - TD_NINPUT, units),
		    ref, unit, lo, hi, unit);
	}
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
		td_tui_set_cursor(lay.msg_y, lx + td_le_width(&ed->prompt, first,
		    ed->prompt.cur));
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

static int
bar_width(const struct td_keybind *b)
{
	return (int)(strlen(b->barkey) + 1 + strlen(b->bar) + 2);
}

/* The labels of the context, in table order; when they do not fit, those
 * of the highest barprio go first, the last of them first. */
static void
draw_keybar(const struct td_editor *ed, int y)
{
	int ctx = td_editor_ctx(ed), x = 0, total = 0;
	unsigned char drop[256];

	memset(drop, 0, sizeof(drop));
	for (size_t i = 0; i < td_nkeytable && i < sizeof(drop); i++) {
		const struct td_keybind *b = &td_keytable[i];
		if (b->bar && (b->ctx & ctx))
			total += bar_width(b);
	}
	total -= 2;
	while (total > COLS) {
		size_t pick = td_nkeytable;
		for (size_t i = 0; i < td_nkeytable && i < sizeof(drop); i++) {
			const struct td_keybind *b = &td_keytable[i];
			if (!b->bar || !(b->ctx & ctx) || drop[i] || b->barprio <= 0)
				continue;
			if (pick == td_nkeytable ||
			    b->barprio >= td_keytable[pick].barprio)
				pick = i;
		}
		if (pick == td_nkeytable)
			break;
		drop[pick] = 1;
		total -= bar_width(&td_keytable[pick]);
	}
	for (size_t i = 0; i < td_nkeytable && x < COLS; i++) {
		const struct td_keybind *b = &td_keytable[i];
		if (!b->bar || !(b->ctx & ctx) || (i < sizeof(drop) && drop[i]))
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
	td_tui_frame_begin();
	units = ed->d.units;
	erase();
	if (COLS < TD_TUI_MIN_COLS || LINES < TD_TUI_MIN_LINES) {
		td_tui_draw_small(ed);
		return;
	}
	compute_layout(ed);
	draw_title(ed);
	if (ed->mode == TD_ED_HELP || ed->mode == TD_ED_PICKER) {
		if (ed->mode == TD_ED_HELP)
			td_tui_draw_help(ed);
		else
			td_tui_draw_picker(ed);
		draw_keybar(ed, lay.bar_y);
		return;
	}
	if (lay.at == AT_TABLE) {
		struct td_rect rr = { 1, lay.rx, lay.info_y - 1, lay.rw };
		draw_panel(ed, 1, 0, lay.info_y - 1, lay.lw);
		td_tui_rule(lay.lw, 1, lay.info_y);
		if (lay.panel->results)
			lay.panel->results(ed, &rr);
		else
			draw_results(ed);
	} else {
		draw_table(ed);
		if (lay.at == AT_UNDER_TABLE)
			draw_panel(ed, lay.py, 0, lay.info_y - lay.py, lay.lw);
		td_tui_rule(lay.lw, 1, lay.info_y);
		draw_results(ed);
	}
	draw_info(ed);
	draw_message(ed);
	draw_keybar(ed, lay.bar_y);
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
