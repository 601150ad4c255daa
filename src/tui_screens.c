/* The screens other than the main one: help, the preset picker, the
 * goal-seek dialog and "terminal too small".  Each has its draw function; their keys are
 * handled by the editor (editor.c, editor_files.c). */
#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "td_editor.h"
#include "td_num.h"
#include "td_report.h"
#include "td_tui.h"

/* Help groups, in the order shown; a binding belongs to the first group
 * whose contexts it matches exactly, else to the one of its lowest
 * context. */
static const struct {
	int ctx;
	const char *title;
} groups[] = {
	{ TD_CTX_TABLE, "The table of inputs and design limits" },
	{ TD_CTX_EDIT | TD_CTX_PROMPT | TD_CTX_PICKER | TD_CTX_GOAL,
	  "Typing a value, a path or a target" },
	{ TD_CTX_EDIT, "Typing a value (Esc and Ctrl-G also cancel a prompt)" },
	{ TD_CTX_PROMPT, "At a prompt (save as, Table 2 step)" },
	{ TD_CTX_GOAL, "Goal seek (g); Left and Right change the input, output "
	  "or condition" },
	{ TD_CTX_PICKER, "The preset picker (o, F3)" },
	{ TD_CTX_ASK, "Questions (save changes, overwrite, restore)" },
	{ TD_CTX_HELP, "This help" },
	{ TD_CTX_TABLE | TD_CTX_EDIT | TD_CTX_PICKER | TD_CTX_ASK |
	  TD_CTX_PROMPT | TD_CTX_HELP | TD_CTX_GOAL, "Everywhere" },
};
#define NGROUPS (int)(sizeof(groups) / sizeof(groups[0]))

static int
group_of(int ctx)
{
	for (int g = 0; g < NGROUPS; g++)
		if (groups[g].ctx == ctx)
			return g;
	for (int g = 0; g < NGROUPS; g++)
		if (groups[g].ctx == (ctx & -ctx))
			return g;
	return NGROUPS - 1;
}

/* Line n of the help text; returns 0 past the end. */
static int
help_line(int n, char *buf, size_t size, int *header, const char *mouse)
{
	int line = 0;

	for (int g = 0; g < NGROUPS; g++) {
		if (line++ == n) {
			snprintf(buf, size, "%s", groups[g].title);
			*header = 1;
			return 1;
		}
		for (size_t i = 0; i < td_nkeytable; i++) {
			const struct td_keybind *b = &td_keytable[i];
			if (group_of(b->ctx) != g)
				continue;
			if (line++ == n) {
				snprintf(buf, size, "  %-22s %s", b->names, b->help);
				*header = 0;
				return 1;
			}
		}
		if (g == 0 && line++ == n) {
			snprintf(buf, size, "  %-22s %s", "Mouse click", mouse);
			*header = 0;
			return 1;
		}
		if (line++ == n) {
			buf[0] = '\0';
			*header = 0;
			return 1;
		}
	}
	return 0;
}

void
td_tui_draw_help(struct td_editor *ed)
{
	char buf[256];
	int header, total = 0, avail = LINES - 3;
	const char *mouse = "select a row (off with -M, --no-mouse)";

	while (help_line(total, buf, sizeof(buf), &header, mouse))
		total++;
	if (ed->help_top > total - avail)
		ed->help_top = total - avail > 0 ? total - avail : 0;
	ed->page = avail;
	td_tui_put(1, 0, COLS, "Keys", TD_R_HEADER, 1);
	for (int k = 0; k < avail; k++) {
		if (!help_line(ed->help_top + k, buf, sizeof(buf), &header, mouse))
			break;
		td_tui_put(2 + k, 1, COLS - 1, buf,
		    header ? TD_R_HEADER : TD_R_NORMAL, 0);
	}
	td_tui_draw_keybar(ed, LINES - 1);
}

void
td_tui_draw_picker(struct td_editor *ed)
{
	int list_y = 2, list_h = LINES - 6, namew = COLS / 3;
	char text[TD_LE_MAX * 4 + 1];
	int lx, fw;
	size_t first;

	if (namew > 28)
		namew = 28;
	td_tui_put(1, 0, COLS, "Open a preset", TD_R_HEADER, 1);
	if (ed->pick_sel < ed->pick_top)
		ed->pick_top = ed->pick_sel;
	if (ed->pick_sel >= ed->pick_top + list_h)
		ed->pick_top = ed->pick_sel - list_h + 1;
	ed->page = list_h;
	for (int k = 0; k < list_h && ed->pick_top + k < ed->npicks; k++) {
		const struct td_pick *p = &ed->picks[ed->pick_top + k];
		const char *base = strrchr(p->path, '/');
		enum td_role role = ed->pick_top + k == ed->pick_sel &&
		    ed->pick_path.len == 0 ? TD_R_SELECTED : TD_R_NORMAL;
		int y = list_y + k;
		td_tui_put(y, 0, namew + 2, "", role, 1);
		td_tui_put(y, 1, namew, base ? base + 1 : p->path, role, 0);
		td_tui_put(y, namew + 2, COLS - namew - 2, p->description,
		    p->bad ? TD_R_ERROR : role, 1);
	}
	if (ed->npicks > 0)
		td_tui_put(LINES - 4, 0, COLS, ed->picks[ed->pick_sel].path,
		    TD_R_NORMAL, 1);
	lx = td_tui_put(LINES - 3, 0, COLS, "Path: ", TD_R_QUESTION, 0);
	fw = COLS - lx - 1;
	first = td_le_scroll(&ed->pick_path, fw, ed->pick_first);
	ed->pick_first = first;
	td_le_text_from(&ed->pick_path, first, text, sizeof(text));
	td_tui_put(LINES - 3, lx, fw, text, TD_R_EDIT, 1);
	if (ed->msg[0])
		td_tui_put(LINES - 2, 0, COLS, ed->msg, ed->msg_error ?
		    TD_R_ERROR : TD_R_NORMAL, 0);
	/* The cursor stays in the path field: typing goes there. */
	td_tui_set_cursor(LINES - 3, lx + td_le_width(&ed->pick_path, first,
	    ed->pick_path.cur));
}

void
td_tui_draw_small(const struct td_editor *ed)
{
	char buf[128];
	int y = 0;

	if (LINES < 1 || COLS < 1)
		return;
	td_tui_put(y++, 0, COLS, "Terminal too small", TD_R_ERROR, 0);
	snprintf(buf, sizeof(buf), "%dx%d; needs %dx%d", COLS, LINES,
	    TD_TUI_MIN_COLS, TD_TUI_MIN_LINES);
	td_tui_put(y++, 0, COLS, buf, TD_R_NORMAL, 0);
	td_tui_put(y++, 0, COLS, "Enlarge it to go on", TD_R_NORMAL, 0);
	if (td_editor_modified(ed))
		td_tui_put(y, 0, COLS, "(unsaved changes kept)", TD_R_NORMAL, 0);
	else
		td_tui_put(y, 0, COLS, "Ctrl-C quits", TD_R_NORMAL, 0);
}

int
td_tui_wrap(int y, int y1, int x, int w, const char *s, enum td_role role)
{
	char line[512];

	while (*s && y < y1 && w > 0) {
		size_t len = strlen(s), cut = len, cols = 0, i;
		/* Up to w columns (UTF-8 continuation bytes take none), cut
		 * at the last space when the rest does not fit. */
		for (i = 0; i < len; i++) {
			if (((unsigned char)s[i] & 0xc0) != 0x80 && cols++ == (size_t)w)
				break;
		}
		if (i < len) {
			cut = i;
			while (cut > 0 && s[cut] != ' ')
				cut--;
			if (cut == 0)
				cut = i;
		}
		if (cut >= sizeof(line))
			cut = sizeof(line) - 1;
		memcpy(line, s, cut);
		line[cut] = '\0';
		td_tui_put(y++, x, w, line, role, 0);
		s += cut;
		while (*s == ' ')
			s++;
	}
	return y;
}

/* One field of the dialog: its label, then the choice between arrows. */
static void
goal_choice(int y, int x, int w, const char *label, const char *value,
    int focus)
{
	char buf[160];
	int used;

	used = td_tui_put(y, x, w, label, TD_R_NORMAL, 0);
	snprintf(buf, sizeof(buf), "%s %s %s", td_tui_utf8() ? "\xe2\x97\x80" :
	    "<", value, td_tui_utf8() ? "\xe2\x96\xb6" : ">");
	td_tui_put(y, x + used, w - used, buf, focus ? TD_R_SELECTED :
	    TD_R_NORMAL, 0);
}

void
td_tui_draw_goal(struct td_editor *ed, int x, int y0, int y1, int w)
{
	static const char *const opw[] = { "= (exactly)", ">= (at least)",
		"<= (at most)" };
	struct td_goal *g = &ed->goal;
	const struct td_param *p = &td_params[g->input];
	char buf[700], num[TD_NUM_BUF], text[TD_LE_MAX * 4 + 1], tt[128];
	int y = y0, used, fw, room;
	size_t first;

	x++;
	w -= 2;
	if (w < 10)
		return;
	td_tui_put(y++, x, w, "Goal seek", TD_R_HEADER, 0);
	y++;
	snprintf(buf, sizeof(buf), "%d. %s", p->item, p->label);
	goal_choice(y++, x, w, "Input      ", buf, g->field == TD_GF_INPUT);
	goal_choice(y++, x, w, "Output     ",
	    td_rfields[td_goal_outputs[g->output]].name,
	    g->field == TD_GF_OUTPUT);
	goal_choice(y++, x, w, "Condition  ", opw[g->op], g->field == TD_GF_OP);
	used = td_tui_put(y, x, w, "Target     ", TD_R_NORMAL, 0);
	room = w - used;
	fw = room > 16 ? 16 : room;
	first = td_le_scroll(&g->text, fw, g->text_first);
	g->text_first = first;
	td_le_text_from(&g->text, first, text, sizeof(text));
	td_tui_put(y, x + used, fw, text, g->field == TD_GF_TARGET ? TD_R_EDIT :
	    TD_R_SELECTED, 1);
	if (g->field == TD_GF_TARGET && y < y1)
		td_tui_set_cursor(y, x + used + td_le_width(&g->text, first,
		    g->text.cur));
	if (room > fw && td_rfields[td_goal_outputs[g->output]].unit[0])
		td_tui_put(y, x + used + fw + 1, room - fw - 1,
		    td_rfields[td_goal_outputs[g->output]].unit, TD_R_NORMAL, 0);
	y += 2;

	if (!g->have_target) {
		td_tui_wrap(y, y1, x, w, g->why, TD_R_NORMAL);
		return;
	}
	td_target_text(&g->t, tt, sizeof(tt));
	switch (g->s.status) {
	case TD_SOLVE_OK:
		/* Six digits to read; the full value is what is applied. */
		snprintf(buf, sizeof(buf), "%s = %.6g %s", p->key, g->s.value,
		    p->unit);
		y = td_tui_wrap(y, y1, x, w, buf, TD_R_PREVIEW);
		td_num_format(ed->d.v[g->input], num);
		snprintf(buf, sizeof(buf), "meets %s (now %s). Enter applies it "
		    "as one edit; u undoes it.", tt, num);
		td_tui_wrap(y, y1, x, w, buf, TD_R_NORMAL);
		break;
	case TD_SOLVE_ALREADY:
		snprintf(buf, sizeof(buf), "Already met: the design meets %s as it "
		    "is; nothing to change.", tt);
		td_tui_wrap(y, y1, x, w, buf, TD_R_OK);
		break;
	case TD_SOLVE_UNREACHABLE:
		y = td_tui_wrap(y, y1, x, w, "Unreachable:", TD_R_ERROR);
		td_tui_wrap(y, y1, x, w, g->s.msg, TD_R_NORMAL);
		break;
	default:
		y = td_tui_wrap(y, y1, x, w, "No effect:", TD_R_ERROR);
		td_tui_wrap(y, y1, x, w, g->s.msg, TD_R_NORMAL);
		break;
	}
}
