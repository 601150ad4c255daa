/* The screens other than the main one: help, the preset picker and
 * "terminal too small".  Each has its draw function (the frame adds the
 * key bar); their keys are handled by the editor (editor.c,
 * editor_files.c). */
#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "td_editor.h"
#include "td_tui.h"

/* Help groups, in the order shown, the panels with a mode of their own
 * where the entry of context 0 is; a binding belongs to the first group
 * whose contexts it matches exactly, else to the one of its lowest
 * context. */
static const struct {
	int ctx;
	const char *title;
} groups[] = {
	{ TD_CTX_TABLE, "The table of inputs and design limits" },
	{ TD_CTX_FIELD, "Typing a value, a path or a target" },
	{ TD_CTX_EDIT, "Typing a value (Esc and Ctrl-G also cancel a prompt)" },
	{ TD_CTX_PROMPT, "At a prompt (save as, Table 2 step)" },
	{ 0, NULL },
	{ TD_CTX_PICKER, "The preset picker (o, F3)" },
	{ TD_CTX_ASK, "Questions (save changes, overwrite, restore)" },
	{ TD_CTX_HELP, "This help" },
	{ TD_CTX_ALL, "Everywhere" },
};
#define NFIXED (int)(sizeof(groups) / sizeof(groups[0]))

static int
ngroups(void)
{
	int n = NFIXED - 1;

	for (size_t i = 0; i < TD_NPANELS; i++)
		n += td_panels[i]->mode != TD_ED_TABLE;
	return n;
}

/* The context of help group g, its title and, for a dialog's group, its
 * panel: the fixed groups, with the dialogs' in place of the entry of
 * context 0. */
static int
group(int g, const char **title, const struct td_panel **dialog)
{
	int k;

	*dialog = NULL;
	for (k = 0; groups[k].ctx; k++)
		if (k == g) {
			*title = groups[k].title;
			return groups[k].ctx;
		}
	g -= k;
	for (size_t i = 0; i < TD_NPANELS; i++)
		if (td_panels[i]->mode != TD_ED_TABLE && g-- == 0) {
			*title = td_panels[i]->help;
			*dialog = td_panels[i];
			return TD_CTX_DIALOG;
		}
	*title = groups[k + 1 + g].title;
	return groups[k + 1 + g].ctx;
}

/* The group of a binding of contexts ctx, owned by panel owner (NULL:
 * the key table's own). */
static int
group_of(int ctx, const struct td_panel *owner)
{
	int n = ngroups();
	const char *title;
	const struct td_panel *dialog;

	for (int g = 0; g < n; g++)
		if (group(g, &title, &dialog) == ctx &&
		    (ctx != TD_CTX_DIALOG || dialog == owner))
			return g;
	for (int g = 0; g < n; g++)
		if (group(g, &title, &dialog) == (ctx & -ctx) &&
		    (ctx != TD_CTX_DIALOG || dialog == owner))
			return g;
	return n - 1;
}

/* The help text: each group's title, then its keys, a key's help
 * wrapped under itself when it does not fit the width. */
#define HELP_LINES 600
#define HELP_KEYW 22
static struct {
	char text[160];
	int header;
} help_lines[HELP_LINES];

static int
help_add(int n, const char *text, int header)
{
	if (n < HELP_LINES) {
		snprintf(help_lines[n].text, sizeof(help_lines[n].text), "%s", text);
		help_lines[n].header = header;
	}
	return n + 1;
}

/* One key and its help, in lines of at most w columns. */
static int
help_key(int n, const char *names, const char *what, int w)
{
	char line[160];
	int room = w - 2 - HELP_KEYW - 1, first = 1;

	if (room < 20)
		room = 20;
	while (*what || first) {
		size_t cut = td_tui_cut(what, room);
		snprintf(line, sizeof(line), "  %-*s %.*s", HELP_KEYW,
		    first ? names : "", (int)cut, what);
		n = help_add(n, line, 0);
		what += cut;
		while (*what == ' ')
			what++;
		first = 0;
	}
	return n;
}

/* A paragraph wrapped at spaces into lines of at most w columns, indented
 * by two (UTF-8 continuation bytes take no column). */
static int
help_para(int n, const char *s, int w)
{
	char line[160];
	int room = w - 2 < 20 ? 20 : w - 2;

	if (room > (int)sizeof(line) - 4)
		room = (int)sizeof(line) - 4;
	while (*s) {
		size_t cut = td_tui_cut(s, room);
		snprintf(line, sizeof(line), "  %.*s", (int)cut, s);
		n = help_add(n, line, 0);
		s += cut;
		while (*s == ' ')
			s++;
	}
	return n;
}

/* The help starts with how the editor is used, then the keys. */
static const char *const howto[] = {
	"A design study: move to an input (Up, Down; / finds one by key, label "
	"or symbol, : goes to one) and type its value; the results follow as "
	"it is typed, Enter commits it and u undoes it. g finds the value of "
	"one input that meets a target (hunting >= 90 mph); O varies several "
	"inputs for the best design within bounds and requirements.",
	"Units: U switches between US customary and SI. A value may be typed "
	"with its unit (32.5 t, 450 N/mm) in either.",
	"Load cases: C shows the cases panel; c on an input types its values "
	"(71820, 85000 # empty, crush), ~ its tolerance; the results column "
	"then shows the worst case of each result.",
	"Files: F2 saves, S saves as (the file name selected: a name typed saves "
	"beside the file), F3 opens a preset, w writes a Markdown report. "
	"In this help / searches, n and N find again.",
};

static int
help_build(int w)
{
	int n = 0, ng = ngroups();
	const char *title;
	const struct td_panel *dialog;

	n = help_add(n, "How to", 1);
	for (size_t i = 0; i < sizeof(howto) / sizeof(howto[0]); i++)
		n = help_para(n, howto[i], w);
	n = help_add(n, "", 0);
	for (int g = 0; g < ng; g++) {
		group(g, &title, &dialog);
		n = help_add(n, title, 1);
		for (size_t i = 0; i < td_nkeys(); i++) {
			const struct td_panel *owner;
			const struct td_keybind *b = td_key(i, &owner);
			if (b->names && group_of(b->ctx, owner) == g)
				n = help_key(n, b->names, b->help, w);
		}
		if (g == 0) {
			n = help_key(n, "Mouse click", "select a row, a preset, or the "
			    "key of a key-bar item (off with -M, --no-mouse)", w);
			n = help_key(n, "Mouse double click", "edit the row, open the "
			    "preset", w);
			n = help_key(n, "Mouse wheel", "scroll the table, the picker "
			    "or this help", w);
		}
		n = help_add(n, "", 0);
	}
	return n < HELP_LINES ? n : HELP_LINES;
}

static int
lower(int c)
{
	return c >= 'A' && c <= 'Z' ? c + ('a' - 'A') : c;
}

/* Whether line s has text t, without regard to ASCII case. */
static int
has_text(const char *s, const char *t)
{
	size_t tl = strlen(t);

	for (; *s; s++) {
		size_t i = 0;
		while (i < tl && s[i] && lower((unsigned char)s[i]) ==
		    lower((unsigned char)t[i]))
			i++;
		if (i == tl)
			return 1;
	}
	return 0;
}

/* The search asked for (ed->help_seek): the top line moves to the next
 * line that has the text, from the other end when none is left. */
static int found_line = -1;

static void
help_seek(struct td_editor *ed, int total)
{
	int dir = ed->help_seek == -1 ? -1 : 1;
	int from = ed->help_top + (ed->help_seek == 2 ? 1 : ed->help_seek == -1 ?
	    -1 : 0);

	ed->help_seek = 0;
	if (!ed->help_find[0]) {
		found_line = -1;
		ed->help_nomatch = 0;
		return;
	}
	for (int k = 0; k < total; k++) {
		int i = ((from + dir * k) % total + total) % total;
		if (has_text(help_lines[i].text, ed->help_find)) {
			ed->help_top = i;
			found_line = i;
			ed->help_nomatch = 0;
			return;
		}
	}
	found_line = -1;
	ed->help_nomatch = 1;
}

void
td_tui_draw_help(struct td_editor *ed)
{
	char pos[96];
	int search = ed->help_typing || ed->help_find[0];
	int total = help_build(COLS - 1), avail = LINES - 3 - search, last;

	if (total > HELP_LINES)
		total = HELP_LINES;
	if (ed->help_seek)
		help_seek(ed, total);
	if (!ed->help_find[0])
		found_line = -1;

	if (ed->help_top > total - avail)
		ed->help_top = total - avail > 0 ? total - avail : 0;
	ed->page = avail;
	last = ed->help_top + avail < total ? ed->help_top + avail : total;
	/* Where the view is, as less says it. */
	if (total <= avail)
		snprintf(pos, sizeof(pos), "all %d lines", total);
	else
		snprintf(pos, sizeof(pos), "lines %d%s%d of %d%s", ed->help_top + 1,
		    td_tui_utf8() ? "\xe2\x80\x93" : "-", last, total,
		    last == total ? " (end)" : td_tui_utf8() ?
		    ", \xe2\x96\xbc more" : ", v more");
	td_tui_put(1, 0, COLS, "Keys", TD_R_HEADER, 1);
	{
		int pl = 0;
		for (const char *c = pos; *c; c++)
			pl += ((unsigned char)*c & 0xc0) != 0x80;
		td_tui_put(1, COLS - pl - 1 > 5 ? COLS - pl - 1 : 5, COLS, pos,
		    TD_R_HEADER, 0);
	}
	for (int k = 0; k < avail && ed->help_top + k < total; k++)
		td_tui_put(2 + k, 1, COLS - 1, help_lines[ed->help_top + k].text,
		    ed->help_top + k == found_line ? TD_R_SELECTED :
		    help_lines[ed->help_top + k].header ? TD_R_HEADER : TD_R_NORMAL, 0);
	if (search) {
		char line[160];
		int y = LINES - 2;
		if (ed->help_typing) {
			snprintf(line, sizeof(line), "/%s", ed->help_find);
			td_tui_put(y, 0, COLS, line, TD_R_QUESTION, 1);
			td_tui_set_cursor(y, td_tui_cols(line));
		} else if (ed->help_nomatch) {
			snprintf(line, sizeof(line), "No line of the help has '%s'",
			    ed->help_find);
			td_tui_put(y, 0, COLS, line, TD_R_ERROR, 1);
		} else {
			snprintf(line, sizeof(line), "/%s: n finds the next line, N "
			    "the previous", ed->help_find);
			td_tui_put(y, 0, COLS, line, TD_R_NORMAL, 1);
		}
	}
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
