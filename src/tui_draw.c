/* The main screen: title, input table with the design limits, outputs
 * (with their change from a reference design), the sensitivity panel,
 * the plot panel, the goal-seek screen, message line, key bar.  Values
 * are shown in the design's units (US customary or SI).
 * Everything is drawn on stdscr and clipped to it, so no window of zero
 * or negative size ever exists. */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <wchar.h>

#include "td_editor.h"
#include "td_num.h"
#include "td_report.h"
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
};

static struct td_tui_look look;
static enum td_units units; /* of the design shown, set on each draw */
static attr_t role_attr[TD_R_COUNT];
static int cursor_y = -1, cursor_x = -1;

/* The layout of the main screen for the current size. */
struct layout {
	int lw;      /* input table width, from column 0 */
	int rx, rw;  /* outputs pane */
	int vw, uw, labw; /* value, unit and label columns */
	int ty, th;  /* table rows: first screen row and how many */
	int info_y, msg_y, bar_y;
	/* The sensitivity panel: 0 closed, 1 under compact outputs in the
	 * outputs pane, 2 in a pane of its own right of the outputs. */
	int panel;
	int px, pw;
	/* The plot panel: 0 closed, 1 under the table (lines ply..ply1-1,
	 * the table's width), 2 in a pane right of the outputs (px, pw). */
	int plot;
	int ply, ply1;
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

static void
compute_layout(struct td_editor *ed)
{
	int panel = ed->sens.open && ed->mode != TD_ED_GOAL;
	int plot = ed->plot.open && ed->mode != TD_ED_GOAL;

	lay.panel = 0;
	lay.plot = 0;
	lay.rw = COLS * 3 / 10 > 28 ? COLS * 3 / 10 : 28;
	lay.lw = COLS - lay.rw - 1;
	if ((plot || panel) && COLS >= 120) {
		/* Wide: table | outputs | the plot or Table 2. */
		if (plot)
			lay.plot = 2;
		else
			lay.panel = 2;
		lay.rw = 30;
		lay.pw = 42 + (COLS - 120) / 2;
		lay.lw = COLS - lay.rw - lay.pw - 2;
		lay.px = lay.lw + 1 + lay.rw + 1;
	} else if (plot) {
		lay.plot = 1;
	} else if (panel) {
		/* Narrow: a slimmer table, Table 2 under compact outputs. */
		lay.panel = 1;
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
	if (lay.plot == 1) {
		/* Narrow: the plot under a shorter table, at least a title
		 * and TD_PLOT_TEXT_MIN_H lines of it, at least two rows. */
		int avail = lay.info_y - 1, rows = avail / 3;
		if (rows > avail - 2 - TD_PLOT_TEXT_MIN_H)
			rows = avail - 2 - TD_PLOT_TEXT_MIN_H;
		if (rows < 2)
			rows = 2;
		lay.th = rows;
		lay.ply = lay.ty + rows;
		lay.ply1 = lay.info_y;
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

static void
draw_title(const struct td_editor *ed)
{
	const char *dash = look.utf8 ? " \xe2\x80\x94 " : " - ";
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
	if (i < TD_NPARAM) {
		*label = td_params[i].label;
		*unit = td_row_unit(i, units);
		*item = td_params[i].item;
	} else {
		*label = td_limits[i - TD_NPARAM].label;
		*unit = td_row_unit(i, units);
		*item = -(i - TD_NPARAM + 1);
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
	if (item > 0)
		snprintf(buf, sizeof(buf), "%2d.", item);
	else
		snprintf(buf, sizeof(buf), "L%d.", -item);
	td_tui_put(y, 0, 4, buf, role, 1);
	/* An input that differs from the reference design is marked. */
	if (td_editor_ref_differs(ed, i))
		td_tui_put(y, 3, 1, look.utf8 ? "\xe2\x80\xa2" : "*", role, 0);
	td_tui_put(y, 4, lay.labw + 1, label, role, 1);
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
		char num[TD_NUM_BUF];
		int w;
		td_row_format(&ed->d, i, num);
		w = (int)strlen(num);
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
rule(int x)
{
	for (int y = 1; y < lay.info_y; y++)
		td_tui_put(y, x, 1, look.utf8 ? "\xe2\x94\x82" : "|",
		    TD_R_NORMAL, 0);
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

/* ---- the outputs ---- */

/* Where the outputs go, and what they are compared with. */
struct pane {
	int x, w, y, y1;   /* text from column x, w wide, lines y..y1-1 */
	const struct td_design *d;
	const struct td_results *r;
	const struct td_results *ref; /* NULL: no change shown */
	const char *ref_word;         /* "reference", "now" */
};

/* One output line: text in a role, then plain text after it. */
static void
out_line(struct pane *p, const char *value, enum td_role role,
    const char *rest)
{
	int used;

	if (p->y >= p->y1)
		return;
	used = td_tui_put(p->y, p->x, p->w, value, role, 0);
	if (rest && rest[0])
		td_tui_put(p->y, p->x + used, p->w - used, rest, TD_R_NORMAL, 0);
	p->y++;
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

/* The outputs in the order shown; each has a value or not. */
enum { O_VERT, O_ROLL, O_CENTER, O_HUNT, O_MARGIN, O_ONSET, O_COUNT };

/* The value of output o in the units shown. */
static int
out_value(const struct td_results *r, int o, double *v)
{
	int crit = r->hunting_status == TD_HUNT_CRITICAL;

	switch (o) {
	case O_VERT:
		*v = r->vertical_hz;
		return 1;
	case O_ROLL:
		*v = r->roll_hz;
		return r->roll_status == TD_ROLL_OK;
	case O_CENTER:
		*v = td_to_units(r->roll_center_in, TD_DIM_LENGTH, units);
		return 1;
	case O_HUNT:
		*v = td_to_units(r->hunting_mph, TD_DIM_SPEED, units);
		return crit;
	case O_MARGIN:
		*v = r->hunting_margin;
		return crit;
	default:
		*v = r->onset_hz;
		return crit;
	}
}

static const enum td_dim out_dim[O_COUNT] = { TD_DIM_FREQ, TD_DIM_FREQ,
	TD_DIM_LENGTH, TD_DIM_SPEED, TD_DIM_NONE, TD_DIM_FREQ };

static const char *
out_unit(int o)
{
	return out_dim[o] == TD_DIM_NONE ? "" : td_dim_unit(out_dim[o], units);
}

/* The change of output o from the comparison results: "+0.012 Hz
 * (+1.02 %)", or only the percentage when brief. */
static void
delta_text(const struct pane *p, int o, int brief, char *buf, size_t size)
{
	const char *d = look.utf8 ? "\xce\x94" : (brief ? "d" : "vs ref");
	double a, b;
	int ha = out_value(p->ref, o, &a), hb = out_value(p->r, o, &b);

	if (!ha || !hb) {
		snprintf(buf, size, "%s%sn/a (%s: %s)", d, brief ? "" : " ",
		    p->ref_word, ha ? "a value" : "none");
		if (brief)
			snprintf(buf, size, "%sn/a", d);
		return;
	}
	if (brief) {
		if (a != 0)
			snprintf(buf, size, "%s%+.2f%%", d, 100 * (b - a) / a);
		else
			snprintf(buf, size, "%s%+.3g", d, b - a);
		return;
	}
	if (a != 0)
		snprintf(buf, size, "%s %+.3f%s%s (%+.2f %%)", d, b - a,
		    out_unit(o)[0] ? " " : "", out_unit(o), 100 * (b - a) / a);
	else
		snprintf(buf, size, "%s %+.3f%s%s", d, b - a,
		    out_unit(o)[0] ? " " : "", out_unit(o));
}

static void
band_text(const struct td_design *d, int o, char *buf, size_t size)
{
	const char *dash = look.utf8 ? "\xe2\x80\x93" : "-";

	if (o == O_VERT)
		snprintf(buf, size, " (%.2f%s%.2f)", d->lim[TD_L_VERTICAL_HZ_MIN],
		    dash, d->lim[TD_L_VERTICAL_HZ_MAX]);
	else if (o == O_ROLL)
		snprintf(buf, size, " (%.2f%s%.2f)", d->lim[TD_L_ROLL_HZ_MIN],
		    dash, d->lim[TD_L_ROLL_HZ_MAX]);
	else if (o == O_MARGIN)
		snprintf(buf, size, " (%s%.2f, %.4g %s)", look.utf8 ?
		    "\xe2\x89\xa5" : ">=", d->lim[TD_L_REQUIRED_MARGIN],
		    td_to_units(d->lim[TD_L_MAX_SPEED_MPH], TD_DIM_SPEED, units),
		    td_dim_unit(TD_DIM_SPEED, units));
	else
		buf[0] = '\0';
}

/* The value of output o with its marker and role. */
static enum td_role
value_text(const struct td_results *r, int o, char *buf, size_t size)
{
	const char *stable = look.utf8 ? "none \xe2\x80\x94 stable at all speeds" :
	    "none - stable at all speeds";
	double v;

	if (!out_value(r, o, &v)) {
		if (o == O_ROLL) {
			snprintf(buf, size, "unstable in roll");
			return TD_R_BAND;
		}
		snprintf(buf, size, "%s", o == O_HUNT ? stable : "none (stable)");
		return TD_R_OK;
	}
	switch (o) {
	case O_VERT:
		snprintf(buf, size, "%.3f Hz%s", v, marker(r->vertical_band));
		return r->vertical_band == TD_BAND_OK ? TD_R_OK : TD_R_BAND;
	case O_ROLL:
		snprintf(buf, size, "%.3f Hz%s", v, marker(r->roll_band));
		return r->roll_band == TD_BAND_OK ? TD_R_OK : TD_R_BAND;
	case O_MARGIN:
		snprintf(buf, size, "%.3f%s", v, marker(r->margin_band));
		return r->margin_band == TD_BAND_OK ? TD_R_OK : TD_R_BAND;
	default:
		snprintf(buf, size, "%.3f %s", v, out_unit(o));
		return TD_R_NORMAL;
	}
}

static const char *const out_label[O_COUNT] = {
	"Vertical natural frequency", "Roll natural frequency",
	"Distance to roll centre", "Hunting speed", "Hunting margin",
	"Hunting frequency at onset"
};
static const char *const out_short[O_COUNT] = {
	"Vert", "Roll", "R.ctr", "Hunt", "Margin", "Onset"
};

/* Lines the full layout needs, gaps not counted; onset: with the line
 * of the hunting frequency at onset. */
static int
full_lines(const struct pane *p, int onset)
{
	/* heading, five blocks, "linear critical speed", the onset */
	int n = 1 + 2 * 5 + 1 + onset;

	if (p->r->hunting_status == TD_HUNT_CRITICAL && p->r->has_restabilize)
		n++;
	if (p->ref)
		n += 5;
	return n;
}

/* Label, value and band lines for each output, blank lines between when
 * there is room; the onset frequency goes with the hunting speed. */
static void
draw_full(struct pane *p, int gap, int onset)
{
	static const int blocks[] = { O_VERT, O_ROLL, O_CENTER, O_HUNT, O_MARGIN };
	char val[96], rest[64];

	for (size_t b = 0; b < sizeof(blocks) / sizeof(blocks[0]); b++) {
		int o = blocks[b];
		enum td_role role;
		double v;
		p->y += gap;
		out_line(p, out_label[o], TD_R_NORMAL, NULL);
		role = value_text(p->r, o, val, sizeof(val));
		band_text(p->d, o, rest, sizeof(rest));
		if (o == O_ROLL && p->r->roll_status != TD_ROLL_OK)
			rest[0] = '\0';
		if (o == O_MARGIN && !out_value(p->r, o, &v))
			rest[0] = '\0';
		out_line(p, val, role, rest);
		if (o == O_HUNT && out_value(p->r, o, &v)) {
			out_line(p, "linear critical speed", TD_R_NORMAL, NULL);
			if (p->r->has_restabilize) {
				snprintf(val, sizeof(val), "stable again above %.3f %s",
				    td_to_units(p->r->restabilize_mph, TD_DIM_SPEED,
				    units), td_dim_unit(TD_DIM_SPEED, units));
				out_line(p, val, TD_R_NORMAL, NULL);
			}
			snprintf(val, sizeof(val), "onset at %.3f Hz", p->r->onset_hz);
			if (onset)
				out_line(p, val, TD_R_NORMAL, NULL);
		}
		if (p->ref) {
			delta_text(p, o, 0, val, sizeof(val));
			out_line(p, val, TD_R_NORMAL, NULL);
		}
	}
}

/* One line an output: for narrow panes and short screens. */
static void
draw_compact(struct pane *p, int brief)
{
	static const int all[] = { O_VERT, O_ROLL, O_CENTER, O_HUNT, O_MARGIN,
		O_ONSET };
	static const int few[] = { O_VERT, O_ROLL, O_HUNT, O_MARGIN };
	const int *list = brief ? few : all;
	int n = brief ? 4 : 6;

	for (int k = 0; k < n; k++) {
		int o = list[k], used;
		char lab[16], val[96], rest[64];
		enum td_role role;
		double v;
		if (p->y >= p->y1)
			return;
		snprintf(lab, sizeof(lab), "%-7s", out_short[o]);
		used = td_tui_put(p->y, p->x, p->w, lab, TD_R_NORMAL, 0);
		role = value_text(p->r, o, val, sizeof(val));
		if (!out_value(p->r, o, &v) && o != O_ROLL)
			snprintf(val, sizeof(val), o == O_HUNT ?
			    "none (stable)" : "none");
		if (p->ref)
			delta_text(p, o, 1, rest + 1, sizeof(rest) - 1), rest[0] = ' ';
		else
			band_text(p->d, o, rest, sizeof(rest));
		if (o == O_MARGIN && !out_value(p->r, o, &v) && !p->ref)
			rest[0] = '\0';
		used += td_tui_put(p->y, p->x + used, p->w - used, val, role, 0);
		td_tui_put(p->y, p->x + used, p->w - used, rest, TD_R_NORMAL, 0);
		p->y++;
	}
}

/* The outputs pane: the full layout when it fits, else one line each. */
static void
draw_results(struct pane *p, const char *head, enum td_role hrole, int compact)
{
	int room = p->y1 - p->y;

	out_line(p, head, hrole, NULL);
	if (!compact && full_lines(p, 1) <= room)
		draw_full(p, full_lines(p, 1) + 6 <= room, 1);
	else if (!compact && full_lines(p, 0) <= room)
		draw_full(p, 0, 0);
	else
		draw_compact(p, compact > 1);
}

/* ---- the sensitivity panel ---- */

static void
pct_cell(const struct td_sens_cell *c, char *buf, size_t size)
{
	const char *up = look.utf8 ? "\xe2\x86\x91" : "^";
	const char *dn = look.utf8 ? "\xe2\x86\x93" : "v";
	char num[16];
	double a;

	if (!c->valid) {
		const char *w = !c->why ? "n/a" : strstr(c->why, "base") ? "(base)" :
		    strstr(c->why, "invalid") ? "invalid" :
		    strstr(c->why, "unstable") ? "unstab" :
		    strstr(c->why, "stable") ? "stable" : "n/a";
		snprintf(buf, size, "%7s", w);
		return;
	}
	a = fabs(c->pct);
	if (a == 0)
		snprintf(num, sizeof(num), "0.00");
	else if (a < 99.995)
		snprintf(num, sizeof(num), "%+.2f", c->pct);
	else if (a < 999.95)
		snprintf(num, sizeof(num), "%+.1f", c->pct);
	else if (a < 99999.5)
		snprintf(num, sizeof(num), "%+.0f", c->pct);
	else
		snprintf(num, sizeof(num), "%+.0e", c->pct);
	snprintf(buf, size, "%*s%s", 6, num, c->pct > 0 ? up : c->pct < 0 ?
	    dn : " ");
}

static int
is_lever(const struct td_sens_panel *sp, int id)
{
	for (int k = 0; k < sp->nlevers; k++)
		if (sp->levers[k] == id)
			return 1;
	return 0;
}

/* The outputs shown as columns, most wanted first when few fit. */
static int
panel_columns(const struct td_sens_panel *sp, int n, int *cols)
{
	static const int pri[] = { TD_OUT_HUNTING, TD_OUT_VERTICAL, TD_OUT_ROLL };
	int k = 0;

	if (n >= TD_NOUT) {
		for (int o = 0; o < TD_NOUT; o++)
			cols[o] = o;
		return TD_NOUT;
	}
	if (sp->sort >= 0)
		cols[k++] = sp->sort;
	for (int i = 0; i < 3 && k < n; i++)
		if (pri[i] != sp->sort)
			cols[k++] = pri[i];
	return k;
}

static void
draw_panel(struct td_editor *ed, int x, int y0, int y1, int w)
{
	static const char *const heads[TD_NOUT] = { "Vert", "Roll", "Hunt" };
	static const char *const sorts[] = { "thesis order", "vertical",
		"roll", "hunting" };
	struct td_sens_panel *sp = &ed->sens;
	int n = td_editor_sens(ed), h = y1 - y0 - 3, cols[TD_NOUT], nc, namew;
	int sel = ed->row, i0 = -1, i1 = -1, y;
	char buf[512], cell[48];
	size_t len;

	if (w < 12 || y1 - y0 < 2)
		return;
	nc = (w - 15) / 8;
	nc = panel_columns(sp, nc < 1 ? 1 : nc > 3 ? 3 : nc, cols);
	namew = w - 8 - 8 * nc;
	if (namew < 5)
		namew = 5;

	snprintf(buf, sizeof(buf), "Table 2: %s%g %%, %s", look.utf8 ?
	    "\xc2\xb1" : "+-", sp->step, sorts[sp->sort + 1]);
	td_tui_put(y0, x, w, buf, TD_R_HEADER, 1);
	len = (size_t)snprintf(buf, sizeof(buf), " %-*.*s %-6s", namew, namew,
	    "Input", "Change");
	for (int c = 0; c < nc && len < sizeof(buf); c++)
		len += (size_t)snprintf(buf + len, sizeof(buf) - len, " %7s",
		    heads[cols[c]]);
	td_tui_put(y0 + 1, x, w, buf, TD_R_HEADER, 1);

	/* Bring the selected input's rows into view when the selection
	 * moves (not while it stays, so a fresh sort shows its top). */
	for (int i = 0; i < n; i++)
		if (sp->rows[i].id == sel) {
			if (i0 < 0)
				i0 = i;
			i1 = i;
		}
	if (h < 1)
		h = 0;
	if (i0 >= 0 && sel != sp->top_for) {
		sp->top_for = sel;
		if (i1 >= sp->top + h)
			sp->top = i1 - h + 1;
		if (i0 < sp->top)
			sp->top = i0;
	}
	if (sp->top > n - h)
		sp->top = n - h;
	if (sp->top < 0)
		sp->top = 0;

	for (y = 0; y < h && sp->top + y < n; y++) {
		const struct td_sens_row *row = &sp->rows[sp->top + y];
		const struct td_param *p = &td_params[row->id];
		int lever = is_lever(sp, row->id), on = row->id == sel;
		enum td_role role = lever ? (on ? TD_R_LEVER_SEL : TD_R_LEVER) :
		    on ? TD_R_SELECTED : TD_R_NORMAL;
		char name[64];
		if (namew >= 20)
			snprintf(name, sizeof(name), "%2d. %s", p->item, p->label);
		else
			snprintf(name, sizeof(name), "%2d %s", p->item, p->symbol);
		len = (size_t)snprintf(buf, sizeof(buf), "%s%-*.*s %-6s",
		    lever ? "*" : " ", namew, namew, name, row->change);
		for (int c = 0; c < nc && len < sizeof(buf); c++) {
			pct_cell(&row->cell[cols[c]], cell, sizeof(cell));
			len += (size_t)snprintf(buf + len, sizeof(buf) - len, " %s",
			    cell);
		}
		if (row->note[0] && len < sizeof(buf))
			snprintf(buf + len, sizeof(buf) - len, "  %s", row->note);
		td_tui_put(y0 + 2 + y, x, w, buf, role, 1);
	}

	/* The footer: why the selected input's cells are empty, else what
	 * the marks mean. */
	len = 0;
	buf[0] = '\0';
	for (int i = 0; i < n; i++) {
		const struct td_sens_row *row = &sp->rows[i];
		if (row->id != sel || !row->note[0] || len >= sizeof(buf))
			continue;
		len += (size_t)snprintf(buf + len, sizeof(buf) - len, "%s%s %s: %s",
		    len ? "; " : "", td_params[sel].symbol, row->change, row->note);
	}
	if (!buf[0])
		snprintf(buf, sizeof(buf), "* bold: the %d strongest hunting levers",
		    sp->nlevers);
	td_tui_put(y1 - 1, x, w, buf, TD_R_NORMAL, 1);
}

/* ---- the plot panel ---- */

#define PLOT_MAXW 500
#define PLOT_TALL 24
static char plot_buf[PLOT_TALL * (PLOT_MAXW * 3 + 1) + 1];
static int plot_geo[4] = { -1, -1, 0, 0 };

void
td_tui_plot_geometry(int *y, int *x, int *w, int *h)
{
	*y = plot_geo[0];
	*x = plot_geo[1];
	*w = plot_geo[2];
	*h = plot_geo[3];
}

/* The modes view: the eigenvalues at a speed and the hunting figures. */
static void
draw_modes(struct td_editor *ed, int x, int y, int y1, int w)
{
	const struct td_results *r = td_editor_results(ed, NULL);
	const char *su = td_dim_unit(TD_DIM_SPEED, units);
	const char *fu = td_dim_unit(TD_DIM_FEET, units);
	const char *pm = look.utf8 ? "\xc2\xb1" : "+-";
	int wide = w >= 51, n;
	struct td_mode m[4];
	char buf[192];

	snprintf(buf, sizeof(buf), "Modes at %.4g %s ([ ] change the speed)",
	    td_to_units(td_editor_plot_speed(ed), TD_DIM_SPEED, units), su);
	td_tui_put(y++, x, w, buf, TD_R_HEADER, 1);
	n = td_editor_modes(ed, m);
	if (n < 0) {
		td_tui_put(y, x, w, "no modes: the eigen solver failed",
		    TD_R_ERROR, 0);
		return;
	}
	if (y < y1)
		td_tui_put(y++, x, w, wide ?
		    "Mode     Eigenvalue (1/s)  f (Hz) Damping" :
		    "Mode    f (Hz) Damping", TD_R_HEADER, 0);
	for (int i = 0; i < n && y < y1; i++) {
		char f[16], ev[48];
		if (m[i].oscillatory) {
			snprintf(f, sizeof(f), "%6.3f", m[i].frequency_hz);
			snprintf(ev, sizeof(ev), "%.4g %s %.4gi", m[i].re, pm,
			    m[i].im);
		} else {
			snprintf(f, sizeof(f), "%6s", "-");
			snprintf(ev, sizeof(ev), "%.4g", m[i].re);
		}
		if (wide)
			snprintf(buf, sizeof(buf), "%-8s %-17s %s %7.4f%s",
			    td_mode_name(m[i].kind), ev, f, m[i].damping_ratio,
			    m[i].damping_ratio < 0 ? " unstable" : "");
		else
			snprintf(buf, sizeof(buf), "%-8s%s %7.4f%s",
			    td_mode_name(m[i].kind), f, m[i].damping_ratio,
			    m[i].damping_ratio < 0 ? " unstable" : "");
		td_tui_put(y++, x, w, buf, m[i].damping_ratio < 0 ? TD_R_BAND :
		    TD_R_NORMAL, 0);
	}
	if (r->hunting_status == TD_HUNT_CRITICAL) {
		snprintf(buf, sizeof(buf), "Onset %.3f Hz at %.3f %s",
		    r->onset_hz, td_to_units(r->hunting_mph, TD_DIM_SPEED, units),
		    su);
		if (y < y1)
			td_tui_put(y++, x, w, buf, TD_R_NORMAL, 0);
		snprintf(buf, sizeof(buf), "Hunting wavelength %.2f %s",
		    td_to_units(r->wavelength_ft, TD_DIM_FEET, units), fu);
		if (y < y1)
			td_tui_put(y++, x, w, buf, TD_R_NORMAL, 0);
	} else if (y < y1) {
		td_tui_put(y++, x, w, "Stable at all speeds", TD_R_OK, 0);
	}
	if (r->has_kinematic && y < y1) {
		snprintf(buf, sizeof(buf), "Kinematic wavelength %.2f %s",
		    td_to_units(r->kinematic_wavelength_ft, TD_DIM_FEET, units),
		    fu);
		td_tui_put(y++, x, w, buf, TD_R_NORMAL, 0);
	}
	if (r->hunting_status == TD_HUNT_CRITICAL && r->has_restabilize &&
	    y < y1) {
		snprintf(buf, sizeof(buf), "Stable again above %.3f %s",
		    td_to_units(r->restabilize_mph, TD_DIM_SPEED, units), su);
		td_tui_put(y, x, w, buf, TD_R_NORMAL, 0);
	}
}

/* The plot panel in lines y0..y1-1 from column x, w wide: a title (the
 * y axis label), then the plot as text, or the modes. */
static void
draw_plot_panel(struct td_editor *ed, int x, int y0, int y1, int w)
{
	int h = y1 - y0 - 1;
	const struct td_plot *p;
	char title[192];
	size_t len;
	const char *line;

	plot_geo[0] = plot_geo[1] = -1;
	if (w > PLOT_MAXW)
		w = PLOT_MAXW;
	/* Taller than this, a plot this narrow reads no better and costs
	 * more to draw on every keystroke. */
	if (h > PLOT_TALL)
		h = PLOT_TALL;
	if (w < 1 || h < 0)
		return;
	if (ed->plot.view == TD_PV_MODES) {
		draw_modes(ed, x, y0, y1, w);
		return;
	}
	if (w < TD_PLOT_TEXT_MIN_W || h < TD_PLOT_TEXT_MIN_H) {
		td_tui_put(y0, x, w, "Plot", TD_R_HEADER, 1);
		td_tui_put(y0 + 1, x, w, "too small for the plot", TD_R_NORMAL, 0);
		return;
	}
	/* About one point a braille column: two a cell of the plot area,
	 * which td_plot_text leaves after 10 columns of y labels. */
	p = td_editor_plot(ed, 2 * (w - 10));
	if (ed->plot.view == TD_PV_DAMPING)
		snprintf(title, sizeof(title), "%s of the least damped mode",
		    p->ylabel);
	else
		snprintf(title, sizeof(title), "%s against %s", p->ylabel,
		    td_params[td_editor_plot_input(ed)].key);
	td_tui_put(y0, x, w, title, TD_R_HEADER, 1);
	len = td_plot_text(p, w, h, look.utf8, plot_buf, sizeof(plot_buf));
	if (len == 0) {
		td_tui_put(y0 + 1, x, w, "no values to plot", TD_R_NORMAL, 0);
		return;
	}
	line = plot_buf;
	for (int k = 0; k < h && *line; k++) {
		const char *nl = strchr(line, '\n');
		char row[PLOT_MAXW * 3 + 1];
		size_t n = nl ? (size_t)(nl - line) : strlen(line);
		if (n >= sizeof(row))
			n = sizeof(row) - 1;
		memcpy(row, line, n);
		row[n] = '\0';
		td_tui_put(y0 + 1 + k, x, w, row, TD_R_NORMAL, 0);
		line = nl ? nl + 1 : line + n;
	}
	plot_geo[0] = y0 + 1;
	plot_geo[1] = x;
	plot_geo[2] = w;
	plot_geo[3] = h;
}

static void
draw_outputs(struct td_editor *ed)
{
	int preview;
	const struct td_results *r = td_editor_results(ed, &preview);
	struct pane p;
	char head[64];

	p.x = lay.rx + 1;
	p.w = lay.rw - 1;
	p.y = 1;
	p.y1 = lay.info_y;
	p.d = td_editor_shown(ed);
	p.r = r;
	p.ref = ed->has_ref ? &ed->ref_r : NULL;
	p.ref_word = "reference";
	snprintf(head, sizeof(head), "%s%s", preview ? "Results (preview)" :
	    "Results", ed->has_ref ? (look.utf8 ? ", \xce\x94 from reference" :
	    ", change from reference") : "");
	if (lay.panel == 1) {
		/* Compact outputs, then the panel below them; the roll
		 * centre and onset go when the panel would be too short. */
		int brief = lay.info_y - 1 - 7 < 3 + 6;
		draw_results(&p, head, preview ? TD_R_PREVIEW : TD_R_HEADER,
		    brief ? 2 : 1);
		draw_panel(ed, p.x, p.y, lay.info_y, p.w);
		return;
	}
	draw_results(&p, head, preview ? TD_R_PREVIEW : TD_R_HEADER, 0);
	if (lay.plot == 2) {
		rule(lay.px - 1);
		draw_plot_panel(ed, lay.px + 1, 1, lay.info_y, lay.pw - 1);
	}
	if (lay.panel == 2) {
		rule(lay.px - 1);
		draw_panel(ed, lay.px + 1, 1, lay.info_y, lay.pw - 1);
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
	if (row < TD_NPARAM) {
		const struct td_param *p = &td_params[row];
		const char *unit = td_row_unit(row, units);
		char range[128];
		if (p->kind == TD_INT || units == TD_UNITS_US)
			td_param_range(row, range, sizeof(range));
		else
			snprintf(range, sizeof(range), "%s up to %.4g %s",
			    p->kind == TD_GE0 ? "0 or more," : "greater than 0,",
			    td_to_units(p->max, p->dim, units), unit);
		snprintf(buf, sizeof(buf), " %s%s (%s, %s): %s", p->key, ref,
		    p->symbol, unit, range);
	} else {
		const struct td_limit *l = &td_limits[row - TD_NPARAM];
		const char *unit = td_row_unit(row, units);
		char lo[TD_NUM_BUF], hi[TD_NUM_BUF];
		td_format_in(l->min, l->dim, units, lo);
		td_format_in(l->max, l->dim, units, hi);
		snprintf(buf, sizeof(buf), " %s%s (design limit, %s): greater "
		    "than %s, up to %s %s", td_limit_name(row - TD_NPARAM, units),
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

static int
bar_width(const struct td_keybind *b)
{
	return (int)(strlen(b->barkey) + 1 + strlen(b->bar) + 2);
}

/* The labels of the context, in table order; when they do not fit, those
 * of the highest barprio go first, the last of them first. */
void
td_tui_draw_keybar(const struct td_editor *ed, int y)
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

/* The goal dialog takes the table's place; the outputs pane shows the
 * design it would make, with its change from the design as it is. */
static void
draw_goal_screen(struct td_editor *ed)
{
	struct td_goal *g = &ed->goal;
	struct pane p;

	td_tui_draw_goal(ed, 0, 1, lay.info_y, lay.lw);
	rule(lay.lw);
	p.x = lay.rx + 1;
	p.w = lay.rw - 1;
	p.y = 1;
	p.y1 = lay.info_y;
	p.ref_word = "now";
	if (g->solved && g->s.status == TD_SOLVE_OK) {
		p.d = &g->d;
		p.r = &g->r;
		p.ref = &ed->r;
		draw_results(&p, look.utf8 ? "If applied (\xce\x94 from now)" :
		    "If applied (change from now)", TD_R_PREVIEW, 0);
	} else {
		p.d = &ed->d;
		p.r = &ed->r;
		p.ref = NULL;
		draw_results(&p, "Results (as they are)", TD_R_HEADER, 0);
	}
}

void
td_tui_draw(struct td_editor *ed)
{
	cursor_y = cursor_x = -1;
	plot_geo[0] = plot_geo[1] = -1;
	units = ed->d.units;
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
	if (ed->mode == TD_ED_GOAL) {
		draw_goal_screen(ed);
	} else {
		draw_table(ed);
		if (lay.plot == 1)
			draw_plot_panel(ed, 0, lay.ply, lay.ply1, lay.lw);
		rule(lay.lw);
		draw_outputs(ed);
	}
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
