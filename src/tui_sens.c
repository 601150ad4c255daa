/* The sensitivity panel on the screen: the thesis's Table 2 for the
 * design shown, as many output columns as fit, the strongest hunting
 * levers in bold.  Its state and keys are in editor_sens.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "td_editor.h"
#include "td_tui.h"

static void
pct_cell(const struct td_sens_cell *c, char *buf, size_t size)
{
	const char *up = td_tui_utf8() ? "\xe2\x86\x91" : "^";
	const char *dn = td_tui_utf8() ? "\xe2\x86\x93" : "v";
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

/* Table 2 in r: a heading, a row of column names, the rows (the selected
 * input's kept in view) and a footer. */
static void
draw_sens(struct td_editor *ed, const struct td_rect *r)
{
	static const char *const heads[TD_NOUT] = { "Vert", "Roll", "Hunt" };
	static const char *const sorts[] = { "thesis order", "vertical",
		"roll", "hunting" };
	int x = r->x, y0 = r->y, y1 = r->y + r->h, w = r->w;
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

	snprintf(buf, sizeof(buf), "Table 2: %s%g %%, %s", td_tui_utf8() ?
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

/* Beside the results when wide, else under one-line results; it wants a
 * heading of two lines, six rows and a footer. */
const struct td_tui_panel td_tui_panel_sens = {
	.panel = &td_panel_sens,
	.narrow = TD_TUI_UNDER_RESULTS,
	.min_w = 12,
	.min_h = 2,
	.want_h = 3 + 6,
	.draw = draw_sens,
};
