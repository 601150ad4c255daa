/* The editor without a terminal: the input table, value editing with a
 * live preview, level-valve stepping, undo and the help screen's state.
 * The file actions are in editor_files.c, the bindings in editor_keys.c. */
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
	return !ed->saved_known ||
	    memcmp(ed->d.v, ed->saved.v, sizeof(ed->d.v)) != 0;
}

const char *
td_editor_filename(const struct td_editor *ed)
{
	return ed->path[0] ? ed->path : "built-in";
}

static int
showing_preview(const struct td_editor *ed)
{
	return ed->mode == TD_ED_EDIT && ed->preview_ok &&
	    memcmp(&ed->pd.v[ed->row], &ed->d.v[ed->row], sizeof(double)) != 0;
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
	default:
		return TD_CTX_TABLE;
	}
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
		    td_params[ed->row].key);
		return;
	}
	if (td_param_parse(ed->row, text, (size_t)n, &v, ed->msg,
	    sizeof(ed->msg)) != 0) {
		ed->msg_error = 1;
		return;
	}
	ed->pd = ed->d;
	ed->pd.v[ed->row] = v;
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
		td_num_format(ed->d.v[ed->row], num);
		td_le_set(&ed->le, num);
	}
	update_preview(ed);
}

/* Replaces one committed value, recording the step for undo. */
static void
set_value(struct td_editor *ed, int id, double v)
{
	double old = ed->d.v[id];
	char num[TD_NUM_BUF];

	if (memcmp(&old, &v, sizeof(v)) == 0)
		return;
	if (td_undo_push(&ed->undo, id, old, v) != 0)
		td_editor_msg(ed, 1, "out of memory: this edit cannot be undone");
	ed->d.v[id] = v;
	td_compute(&ed->d, &ed->r);
	if (!ed->msg_error) {
		td_num_format(v, num);
		td_editor_msg(ed, 0, "%s = %s", td_params[id].key, num);
	}
}

static void
commit(struct td_editor *ed)
{
	if (!ed->preview_ok) {
		/* Enter is refused; the reason stays on the message line. */
		if (!ed->msg[0])
			td_editor_msg(ed, 1, "%s: not a valid value",
			    td_params[ed->row].key);
		return;
	}
	ed->mode = TD_ED_TABLE;
	ed->msg[0] = '\0';
	ed->msg_error = 0;
	set_value(ed, ed->row, ed->pd.v[ed->row]);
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
	set_value(ed, TD_P_LEVEL_VALVES, v);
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
	ed->d.v[s->id] = redo ? s->after : s->before;
	ed->row = s->id;
	td_compute(&ed->d, &ed->r);
	td_num_format(ed->d.v[s->id], num);
	td_editor_msg(ed, 0, "%s: %s = %s", redo ? "Redo" : "Undo",
	    td_params[s->id].key, num);
}

static void
move_row(struct td_editor *ed, int to)
{
	if (to < 0)
		to = 0;
	if (to >= TD_NPARAM)
		to = TD_NPARAM - 1;
	ed->row = to;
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
		move_row(ed, TD_NPARAM - 1);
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
		f = td_editor_key_prompt(ed, a, key);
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
	if (ed->mode != TD_ED_TABLE || row < 0 || row >= TD_NPARAM)
		return 0;
	ed->row = row;
	ed->msg[0] = '\0';
	return TD_F_HANDLED | TD_F_REDRAW;
}
