/* The editor without a terminal: the input table and the design limits
 * below it, value editing with a live preview, level-valve stepping,
 * undo, the reference design, the sensitivity panel's table and the help
 * screen's state.  The file actions are in editor_files.c, recovery files
 * in editor_recover.c, the goal-seek dialog in editor_goal.c, the plot
 * panel in editor_plot.c and the bindings in editor_keys.c. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <wctype.h>

#include "td_editor.h"
#include "td_num.h"

void
td_editor_msg(struct td_editor *ed, int error, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(ed->msg, sizeof(ed->msg), fmt, ap);
	va_end(ap);
	ed->msg_error = error;
}

void
td_editor_init(struct td_editor *ed, const struct td_design *d,
    const char *path, int modified)
{
	memset(ed, 0, sizeof(*ed));
	ed->d = *d;
	td_compute(&ed->d, &ed->r);
	ed->saved = *d;
	ed->saved_known = !modified;
	if (path) {
		snprintf(ed->path, sizeof(ed->path), "%s", path);
		td_file_id_read(path, &ed->fid);
	}
	td_undo_init(&ed->undo);
	ed->mode = TD_ED_TABLE;
	ed->page = 10;
	ed->sens.sort = -1;
	ed->sens.step = TD_SENS_STEP_DEFAULT;
	ed->goal.output = 2; /* hunting_mph */
	ed->goal.op = TD_TGT_GE;
	ed->plot.output = 3; /* hunting_mph */
}

void
td_editor_free(struct td_editor *ed)
{
	td_undo_free(&ed->undo);
	td_editor_close_picker(ed);
}

int
td_editor_modified(const struct td_editor *ed)
{
	return !ed->saved_known || ed->d.units != ed->saved.units ||
	    memcmp(ed->d.v, ed->saved.v, sizeof(ed->d.v)) != 0 ||
	    memcmp(ed->d.lim, ed->saved.lim, sizeof(ed->d.lim)) != 0;
}

double
td_row_value(const struct td_design *d, int row)
{
	return row < TD_NPARAM ? d->v[row] : d->lim[row - TD_NPARAM];
}

static enum td_dim
row_dim(int row)
{
	return row < TD_NPARAM ? td_params[row].dim :
	    td_limits[row - TD_NPARAM].dim;
}

double
td_row_value_in(const struct td_design *d, int row)
{
	return td_to_units(td_row_value(d, row), row_dim(row), d->units);
}

const char *
td_row_unit(int row, enum td_units u)
{
	if (row < TD_NPARAM)
		return td_param_unit(row, u);
	return u == TD_UNITS_SI ? td_limits[row - TD_NPARAM].si_unit :
	    td_limits[row - TD_NPARAM].unit;
}

void
td_row_format(const struct td_design *d, int row, char *buf)
{
	td_format_in(td_row_value(d, row), row_dim(row), d->units, buf);
}

static double *
row_slot(struct td_design *d, int row)
{
	return row < TD_NPARAM ? &d->v[row] : &d->lim[row - TD_NPARAM];
}

static const char *
row_key(int row)
{
	return row < TD_NPARAM ? td_params[row].key :
	    td_limits[row - TD_NPARAM].key;
}

int
td_editor_ref_differs(const struct td_editor *ed, int row)
{
	double a, b;

	if (!ed->has_ref)
		return 0;
	a = td_row_value(&ed->d, row);
	b = td_row_value(&ed->ref, row);
	return memcmp(&a, &b, sizeof(a)) != 0;
}

const char *
td_editor_filename(const struct td_editor *ed)
{
	return ed->path[0] ? ed->path : "built-in";
}

static int
showing_preview(const struct td_editor *ed)
{
	double a, b;

	if (ed->mode != TD_ED_EDIT || !ed->preview_ok)
		return 0;
	a = td_row_value(&ed->pd, ed->row);
	b = td_row_value(&ed->d, ed->row);
	return memcmp(&a, &b, sizeof(a)) != 0;
}

const struct td_results *
td_editor_results(const struct td_editor *ed, int *preview)
{
	int p = showing_preview(ed);

	if (preview)
		*preview = p;
	return p ? &ed->pr : &ed->r;
}

const struct td_design *
td_editor_shown(const struct td_editor *ed)
{
	return showing_preview(ed) ? &ed->pd : &ed->d;
}

int
td_editor_ctx(const struct td_editor *ed)
{
	switch (ed->mode) {
	case TD_ED_EDIT:
		return TD_CTX_EDIT;
	case TD_ED_PROMPT:
		return TD_CTX_PROMPT;
	case TD_ED_ASK:
		return TD_CTX_ASK;
	case TD_ED_PICKER:
		return TD_CTX_PICKER;
	case TD_ED_HELP:
		return TD_CTX_HELP;
	case TD_ED_GOAL:
		return TD_CTX_GOAL;
	default:
		return TD_CTX_TABLE;
	}
}

/* A value typed with a unit suffix, rounded to 12 significant digits in
 * the design's units, as td_design_set_units() rounds: "711.2 mm" in a
 * US design is 28 in, not 28.000000000000004. */
static double
round_typed(const struct td_design *d, int row, double v)
{
	char buf[40];
	double r;
	int n = snprintf(buf, sizeof(buf), "%.12g",
	    td_to_units(v, row_dim(row), d->units));
	if (n <= 0 || (size_t)n >= sizeof(buf) ||
	    td_num_parse(buf, (size_t)n, &r) != TD_NUM_OK)
		return v;
	r = td_from_units(r, row_dim(row), d->units);
	return r > 0 || v <= 0 ? r : v;
}

/* Checks the text being typed; a valid value is previewed at once. */
static void
update_preview(struct td_editor *ed)
{
	char text[TD_LE_MAX * 4 + 1];
	double v;
	int n = td_le_text(&ed->le, text, sizeof(text));

	ed->preview_ok = 0;
	ed->msg[0] = '\0';
	ed->msg_error = 0;
	if (n < 0) {
		td_editor_msg(ed, 1, "%s: the text is too long",
		    row_key(ed->row));
		return;
	}
	if ((ed->row < TD_NPARAM ?
	    td_param_parse_in(ed->row, text, (size_t)n, ed->d.units, &v,
	    ed->msg, sizeof(ed->msg)) :
	    td_limit_parse_in(ed->row - TD_NPARAM, text, (size_t)n,
	    ed->d.units, &v, ed->msg, sizeof(ed->msg))) != 0) {
		ed->msg_error = 1;
		return;
	}
	/* Any letter: a unit suffix (or an exponent, which has few digits
	 * as typed and comes through the rounding unchanged). */
	for (int i = 0; i < n; i++)
		if ((text[i] >= 'a' && text[i] <= 'z') ||
		    (text[i] >= 'A' && text[i] <= 'Z')) {
			v = round_typed(&ed->d, ed->row, v);
			break;
		}
	ed->pd = ed->d;
	*row_slot(&ed->pd, ed->row) = v;
	if (td_design_check(&ed->pd, ed->msg, sizeof(ed->msg)) != 0) {
		ed->msg_error = 1;
		return;
	}
	td_compute(&ed->pd, &ed->pr);
	ed->preview_ok = 1;
}

static void
start_edit(struct td_editor *ed, int first)
{
	ed->mode = TD_ED_EDIT;
	ed->le_first = 0;
	if (first) {
		td_le_clear(&ed->le);
		td_le_insert(&ed->le, (wchar_t)first);
	} else {
		char num[TD_NUM_BUF];
		td_row_format(&ed->d, ed->row, num);
		td_le_set(&ed->le, num);
	}
	update_preview(ed);
}

/* Replaces one committed value (an input or a limit), recording the
 * step for undo; the caller has checked the design it makes. */
void
td_editor_set_row(struct td_editor *ed, int row, double v)
{
	double *slot = row_slot(&ed->d, row), old = *slot;

	if (memcmp(&old, &v, sizeof(v)) == 0)
		return;
	if (td_undo_push(&ed->undo, row, old, v) != 0)
		td_editor_msg(ed, 1, "out of memory: this edit cannot be undone");
	*slot = v;
	td_compute(&ed->d, &ed->r);
	if (!ed->msg_error) {
		char num[TD_NUM_BUF];
		td_row_format(&ed->d, row, num);
		td_editor_msg(ed, 0, "%s = %s", row_key(row), num);
	}
}

static void
commit(struct td_editor *ed)
{
	if (!ed->preview_ok) {
		/* Enter is refused; the reason stays on the message line. */
		if (!ed->msg[0])
			td_editor_msg(ed, 1, "%s: not a valid value",
			    row_key(ed->row));
		return;
	}
	ed->mode = TD_ED_TABLE;
	ed->msg[0] = '\0';
	ed->msg_error = 0;
	td_editor_set_row(ed, ed->row, td_row_value(&ed->pd, ed->row));
}

static void
step_valves(struct td_editor *ed, int dir)
{
	const struct td_param *p = &td_params[TD_P_LEVEL_VALVES];
	double v = ed->d.v[TD_P_LEVEL_VALVES] + dir;

	if (v < p->min || v > p->max) {
		td_editor_msg(ed, 0, "%s: %g, %g or %g", p->key, p->min,
		    p->min + 1, p->max);
		return;
	}
	td_editor_set_row(ed, TD_P_LEVEL_VALVES, v);
}

static void
undo_redo(struct td_editor *ed, int redo)
{
	const struct td_undo_step *s = redo ? td_undo_forward(&ed->undo) :
	    td_undo_back(&ed->undo);
	char num[TD_NUM_BUF];

	if (!s) {
		td_editor_msg(ed, 0, redo ? "Nothing to redo" :
		    "Nothing to undo");
		return;
	}
	if (s->id == TD_UNDO_UNITS) {
		enum td_units u = (enum td_units)(redo ? s->after : s->before);
		td_design_set_units(&ed->d, u);
		td_compute(&ed->d, &ed->r);
		td_editor_msg(ed, 0, "%s: units %s", redo ? "Redo" : "Undo",
		    u == TD_UNITS_SI ? "SI" : "US customary");
		return;
	}
	*row_slot(&ed->d, s->id) = redo ? s->after : s->before;
	ed->row = s->id;
	td_compute(&ed->d, &ed->r);
	td_row_format(&ed->d, s->id, num);
	td_editor_msg(ed, 0, "%s: %s = %s", redo ? "Redo" : "Undo",
	    row_key(s->id), num);
}

static void
move_row(struct td_editor *ed, int to)
{
	if (to < 0)
		to = 0;
	if (to >= TD_NROWS)
		to = TD_NROWS - 1;
	ed->row = to;
}

/* U: the units the design is shown and saved in, as one undoable edit.
 * The values are rounded to 12 significant digits in the new units. */
static void
toggle_units(struct td_editor *ed)
{
	enum td_units old = ed->d.units, u = old == TD_UNITS_SI ?
	    TD_UNITS_US : TD_UNITS_SI;

	if (td_undo_push(&ed->undo, TD_UNDO_UNITS, old, u) != 0)
		td_editor_msg(ed, 1, "out of memory: this edit cannot be undone");
	td_design_set_units(&ed->d, u);
	td_compute(&ed->d, &ed->r);
	if (!ed->msg_error)
		td_editor_msg(ed, 0, "Units: %s; saving writes them (u undoes)",
		    u == TD_UNITS_SI ? "SI" : "US customary");
}

/* r: marks the design as the reference, or clears the reference. */
static void
toggle_ref(struct td_editor *ed)
{
	if (ed->has_ref) {
		ed->has_ref = 0;
		td_editor_msg(ed, 0, "Reference cleared");
		return;
	}
	ed->has_ref = 1;
	ed->ref = ed->d;
	ed->ref_r = ed->r;
	td_editor_msg(ed, 0, "Reference set: the outputs show their change "
	    "from this design; r again clears it");
}

static const char *const sort_names[] = { "thesis order", "vertical",
	"roll", "hunting" };

static void
sens_key(struct td_editor *ed, enum td_action a)
{
	char num[TD_NUM_BUF];

	switch (a) {
	case TD_A_SENS:
		ed->sens.open = !ed->sens.open;
		if (ed->sens.open)
			ed->plot.open = 0;
		ed->sens.top = 0;
		ed->sens.top_for = ed->row;
		if (ed->sens.open)
			td_editor_msg(ed, 0, "Table 2: T sorts, %% sets the step");
		break;
	case TD_A_SENS_SORT:
		ed->sens.sort = ed->sens.sort + 1 < TD_NOUT ? ed->sens.sort + 1 :
		    -1;
		ed->sens.open = 1;
		ed->plot.open = 0;
		ed->sens.top = 0;
		ed->sens.top_for = ed->row;
		td_editor_msg(ed, 0, "Table 2 sorted by %s%s",
		    sort_names[ed->sens.sort + 1],
		    ed->sens.sort < 0 ? "" : " (largest effect first)");
		break;
	default: /* TD_A_SENS_STEP */
		td_num_format(ed->sens.step, num);
		ed->mode = TD_ED_PROMPT;
		ed->prompt_kind = TD_PROMPT_STEP;
		ed->prompt_label = "Table 2 step, %: ";
		ed->prompt_first = 0;
		td_le_set(&ed->prompt, num);
		ed->sens.open = 1;
		ed->plot.open = 0;
		break;
	}
}

/* The step typed at its prompt: 0 < step < 100. */
int
td_editor_key_step(struct td_editor *ed, enum td_action a, int key)
{
	char text[TD_LE_MAX * 4 + 1];
	double v;
	int n;

	switch (a) {
	case TD_A_CANCEL:
		ed->mode = TD_ED_TABLE;
		td_editor_msg(ed, 0, "Step kept at %g %%", ed->sens.step);
		return TD_F_HANDLED | TD_F_REDRAW;
	case TD_A_COMMIT:
		n = td_le_text(&ed->prompt, text, sizeof(text));
		if (n <= 0 || td_num_parse(text, (size_t)n, &v) != TD_NUM_OK ||
		    !(v > 0 && v < 100)) {
			td_editor_msg(ed, 1, "the step is a percentage greater "
			    "than 0 and less than 100, such as 10 or 2.5");
			return TD_F_HANDLED | TD_F_REDRAW;
		}
		ed->sens.step = v;
		ed->mode = TD_ED_TABLE;
		td_editor_msg(ed, 0, "Table 2 step: %g %%", v);
		return TD_F_HANDLED | TD_F_REDRAW;
	default:
		n = td_editor_field_key(&ed->prompt, a, key);
		return n < 0 ? 0 : TD_F_HANDLED | TD_F_REDRAW;
	}
}

int
td_editor_sens(struct td_editor *ed)
{
	struct td_sens_panel *p = &ed->sens;
	const struct td_design *d = td_editor_shown(ed);

	if (p->valid && p->of_sort == p->sort && p->of_step == p->step &&
	    memcmp(p->of.v, d->v, sizeof(d->v)) == 0 &&
	    memcmp(p->of.lim, d->lim, sizeof(d->lim)) == 0)
		return p->n;
	p->n = td_sens_table(d, td_editor_results(ed, NULL), p->step, p->rows);
	p->nlevers = td_sens_levers(p->rows, p->n, p->levers, TD_SENS_LEVERS);
	if (p->sort >= 0)
		td_sens_sort(p->rows, p->n, p->sort);
	p->of = *d;
	p->of_sort = p->sort;
	p->of_step = p->step;
	p->valid = 1;
	return p->n;
}

static int
key_table(struct td_editor *ed, enum td_action a, int key)
{
	int page = ed->page > 1 ? ed->page - 1 : 1;

	ed->msg[0] = '\0';
	ed->msg_error = 0;
	/* '-' steps the valves; on any other row it starts a value. */
	if (a == TD_A_STEP_DOWN && key == '-' && ed->row != TD_P_LEVEL_VALVES)
		a = TD_A_NONE;
	switch (a) {
	case TD_A_UP:
		move_row(ed, ed->row - 1);
		break;
	case TD_A_DOWN:
		move_row(ed, ed->row + 1);
		break;
	case TD_A_PGUP:
		move_row(ed, ed->row - page);
		break;
	case TD_A_PGDN:
		move_row(ed, ed->row + page);
		break;
	case TD_A_FIRST:
		move_row(ed, 0);
		break;
	case TD_A_LAST:
		move_row(ed, TD_NROWS - 1);
		break;
	case TD_A_EDIT:
		start_edit(ed, 0);
		break;
	case TD_A_STEP_DOWN:
	case TD_A_STEP_UP:
		if (ed->row == TD_P_LEVEL_VALVES)
			step_valves(ed, a == TD_A_STEP_UP ? 1 : -1);
		else
			td_editor_msg(ed, 0, "Left/Right and +/- step the level "
			    "valves; Enter edits this value");
		break;
	case TD_A_UNDO:
	case TD_A_REDO:
		undo_redo(ed, a == TD_A_REDO);
		break;
	case TD_A_SAVE:
		td_editor_save(ed);
		break;
	case TD_A_SAVE_AS:
		td_editor_save_as(ed);
		break;
	case TD_A_OPEN:
		td_editor_open(ed);
		break;
	case TD_A_QUIT:
		td_editor_quit(ed);
		break;
	case TD_A_HELP:
		ed->help_back = ed->mode;
		ed->help_top = 0;
		ed->mode = TD_ED_HELP;
		break;
	case TD_A_SENS:
	case TD_A_SENS_SORT:
	case TD_A_SENS_STEP:
		sens_key(ed, a);
		break;
	case TD_A_GOAL:
		td_editor_goal_open(ed);
		break;
	case TD_A_REF:
		toggle_ref(ed);
		break;
	case TD_A_REPORT:
		td_editor_report(ed);
		break;
	case TD_A_PLOT:
	case TD_A_PLOT_VIEW:
	case TD_A_PLOT_NEXT_OUT:
	case TD_A_PLOT_PREV_OUT:
	case TD_A_PLOT_FASTER:
	case TD_A_PLOT_SLOWER:
		td_editor_plot_key(ed, a);
		break;
	case TD_A_UNITS:
		toggle_units(ed);
		break;
	default:
		if (key > 0 && key < 0x80 && strchr(TD_EDIT_START_CHARS, key))
			start_edit(ed, key);
		else
			return TD_F_REDRAW;
	}
	return TD_F_HANDLED | TD_F_REDRAW;
}

int
td_editor_field_key(struct td_lineedit *le, enum td_action a, int key)
{
	static const struct {
		enum td_action a;
		enum td_le_op op;
	} ops[] = {
		{ TD_A_LE_LEFT, TD_LE_LEFT }, { TD_A_LE_RIGHT, TD_LE_RIGHT },
		{ TD_A_LE_HOME, TD_LE_HOME }, { TD_A_LE_END, TD_LE_END },
		{ TD_A_LE_BACKSPACE, TD_LE_BACKSPACE },
		{ TD_A_LE_DELETE, TD_LE_DELETE }, { TD_A_LE_KILL, TD_LE_KILL },
	};

	for (size_t i = 0; i < sizeof(ops) / sizeof(ops[0]); i++)
		if (ops[i].a == a)
			return td_le_apply(le, ops[i].op);
	if (a == TD_A_NONE && key >= 0x20 && key < 0x110000 &&
	    key != 0x7f && iswprint((wint_t)key))
		return td_le_insert(le, (wchar_t)key) == 0 ? 1 : 0;
	return -1;
}

static int
key_edit(struct td_editor *ed, enum td_action a, int key)
{
	int r;

	switch (a) {
	case TD_A_COMMIT:
		commit(ed);
		return TD_F_HANDLED | TD_F_REDRAW;
	case TD_A_CANCEL:
		ed->mode = TD_ED_TABLE;
		ed->msg[0] = '\0';
		ed->msg_error = 0;
		return TD_F_HANDLED | TD_F_REDRAW;
	case TD_A_QUIT:
		ed->mode = TD_ED_TABLE;
		ed->msg[0] = '\0';
		td_editor_quit(ed);
		return TD_F_HANDLED | TD_F_REDRAW;
	default:
		break;
	}
	r = td_editor_field_key(&ed->le, a, key);
	if (r < 0)
		return 0;
	if (r > 0)
		update_preview(ed);
	else if (a == TD_A_NONE)
		td_editor_msg(ed, 1, "the field is full");
	return TD_F_HANDLED | TD_F_REDRAW;
}

static int
key_help(struct td_editor *ed, enum td_action a)
{
	int page = ed->page > 1 ? ed->page - 1 : 1;

	switch (a) {
	case TD_A_UP:
		ed->help_top--;
		break;
	case TD_A_DOWN:
		ed->help_top++;
		break;
	case TD_A_PGUP:
		ed->help_top -= page;
		break;
	case TD_A_PGDN:
		ed->help_top += page;
		break;
	default:
		/* Any other key closes, as in ncdu. */
		ed->mode = ed->help_back;
		break;
	}
	/* The screen clamps the bottom; the top is clamped here. */
	if (ed->help_top < 0)
		ed->help_top = 0;
	return TD_F_HANDLED | TD_F_REDRAW;
}

int
td_editor_key(struct td_editor *ed, int key)
{
	enum td_action a = td_keytable_lookup(td_editor_ctx(ed), key);
	int f;

	if (a == TD_A_SUSPEND)
		return TD_F_HANDLED | TD_F_SUSPEND | TD_F_REDRAW;
	if (a == TD_A_REPAINT)
		return TD_F_HANDLED | TD_F_REPAINT | TD_F_REDRAW;
	switch (ed->mode) {
	case TD_ED_EDIT:
		f = key_edit(ed, a, key);
		break;
	case TD_ED_PROMPT:
		f = ed->prompt_kind == TD_PROMPT_STEP ?
		    td_editor_key_step(ed, a, key) :
		    td_editor_key_prompt(ed, a, key);
		break;
	case TD_ED_GOAL:
		f = td_editor_key_goal(ed, a, key);
		break;
	case TD_ED_ASK:
		f = td_editor_key_ask(ed, a);
		break;
	case TD_ED_PICKER:
		f = td_editor_key_picker(ed, a, key);
		break;
	case TD_ED_HELP:
		f = key_help(ed, a);
		break;
	default:
		f = key_table(ed, a, key);
		break;
	}
	return f | (ed->quit ? TD_F_QUIT : 0);
}

int
td_editor_select(struct td_editor *ed, int row)
{
	if (ed->mode != TD_ED_TABLE || row < 0 || row >= TD_NROWS)
		return 0;
	ed->row = row;
	ed->msg[0] = '\0';
	return TD_F_HANDLED | TD_F_REDRAW;
}
