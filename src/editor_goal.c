/* The goal-seek dialog (g): one input, one output, a condition and a
 * target; the library's td_solve() finds the value and the dialog shows
 * the solved design before Enter applies it as one undoable edit.  A
 * panel with a mode of its own: it takes the table's place and the keys
 * while it is open.  tui_goal.c draws it. */
#include <stdio.h>
#include <string.h>

#include "td_editor.h"
#include "td_num.h"
#include "td_report.h"

const int td_goal_outputs[TD_GOAL_NOUT] = {
	TD_RF_VERTICAL_HZ, TD_RF_ROLL_HZ, TD_RF_HUNTING_MPH, TD_RF_ROLL_CENTER_IN,
	TD_RF_HUNTING_MARGIN,
};

/* Solves for the fields as they are; the screen shows the outcome. */
static void
goal_update(struct td_editor *ed)
{
	struct td_goal *g = &ed->goal;
	char text[TD_LE_MAX * 4 + 1];
	double v;
	int n = td_le_text(&g->text, text, sizeof(text));

	g->have_target = 0;
	g->solved = 0;
	g->why[0] = '\0';
	memset(&g->s, 0, sizeof(g->s));
	if (n == 0) {
		snprintf(g->why, sizeof(g->why), "Type the target value");
		return;
	}
	if (n < 0 || td_num_parse(text, (size_t)n, &v) != TD_NUM_OK) {
		snprintf(g->why, sizeof(g->why), "'%.60s' is not a number",
		    n < 0 ? "" : text);
		return;
	}
	g->t.field = td_goal_outputs[g->output];
	g->t.op = g->op;
	g->t.value = v;
	g->have_target = 1;
	td_solve(&ed->d, g->input, &g->t, &g->s);
	if (g->s.status == TD_SOLVE_OK || g->s.status == TD_SOLVE_ALREADY) {
		g->d = ed->d;
		g->d.v[g->input] = g->s.value;
		td_compute(&g->d, &g->r);
		g->solved = 1;
	}
}

static void
goal_open(struct td_editor *ed)
{
	struct td_goal *g = &ed->goal;

	/* The input and output chosen last time stay; the selected row,
	 * when it is an input, is the one to change. */
	if (ed->row < TD_NPARAM)
		g->input = ed->row;
	g->field = TD_GF_TARGET;
	g->text_first = 0;
	ed->mode = TD_ED_GOAL;
	ed->msg[0] = '\0';
	ed->msg_error = 0;
	goal_update(ed);
}

/* Left/Right on a choice: the previous or next one, wrapping. */
static void
goal_choose(struct td_goal *g, int dir)
{
	switch (g->field) {
	case TD_GF_INPUT:
		g->input = (g->input + dir + TD_NPARAM) % TD_NPARAM;
		break;
	case TD_GF_OUTPUT:
		g->output = (g->output + dir + TD_GOAL_NOUT) % TD_GOAL_NOUT;
		break;
	default:
		g->op = (enum td_target_op)(((int)g->op + dir + 3) % 3);
		break;
	}
}

static void
goal_apply(struct td_editor *ed)
{
	struct td_goal *g = &ed->goal;
	char tt[128];

	if (!g->have_target) {
		td_editor_msg(ed, 1, "%s", g->why);
		return;
	}
	if (!g->solved) {
		td_editor_msg(ed, 1, "Nothing to apply: %s", g->s.msg);
		return;
	}
	td_target_text(&g->t, tt, sizeof(tt));
	ed->mode = TD_ED_TABLE;
	ed->row = g->input;
	ed->msg[0] = '\0';
	ed->msg_error = 0;
	if (g->s.status == TD_SOLVE_ALREADY) {
		td_editor_msg(ed, 0, "The design already meets %s; nothing "
		    "changed", tt);
		return;
	}
	td_editor_set_row(ed, g->input, g->s.value);
	if (!ed->msg_error) {
		char num[TD_NUM_BUF];
		td_num_format(g->s.value, num);
		td_editor_msg(ed, 0, "Goal %s: %s = %s (u undoes it)", tt,
		    td_params[g->input].key, num);
	}
}

static int
goal_key(struct td_editor *ed, enum td_action a, int key)
{
	struct td_goal *g = &ed->goal;
	int r;

	switch (a) {
	case TD_A_CANCEL:
		ed->mode = TD_ED_TABLE;
		td_editor_msg(ed, 0, "Goal seek closed; the design is unchanged");
		return TD_F_HANDLED | TD_F_REDRAW;
	case TD_A_COMMIT:
		goal_apply(ed);
		return TD_F_HANDLED | TD_F_REDRAW;
	case TD_A_NEXT_FIELD:
		g->field = (enum td_goal_field)((g->field + 1) % TD_GF_COUNT);
		return TD_F_HANDLED | TD_F_REDRAW;
	case TD_A_PREV_FIELD:
		g->field = (enum td_goal_field)((g->field + TD_GF_COUNT - 1) %
		    TD_GF_COUNT);
		return TD_F_HANDLED | TD_F_REDRAW;
	case TD_A_LE_LEFT:
	case TD_A_LE_RIGHT:
		if (g->field != TD_GF_TARGET) {
			goal_choose(g, a == TD_A_LE_RIGHT ? 1 : -1);
			goal_update(ed);
			return TD_F_HANDLED | TD_F_REDRAW;
		}
		break;
	default:
		break;
	}
	r = td_editor_field_key(&g->text, a, key);
	if (r < 0)
		return 0;
	/* Typing goes to the target, wherever the focus was. */
	g->field = TD_GF_TARGET;
	if (r > 0)
		goal_update(ed);
	return TD_F_HANDLED | TD_F_REDRAW;
}

static void
goal_init(struct td_editor *ed)
{
	ed->goal.output = 2; /* hunting_mph */
	ed->goal.op = TD_TGT_GE;
}

/* g opens the dialog; then it has every key until Enter or Esc. */
static int
goal_keys(struct td_editor *ed, enum td_action a, int key)
{
	if (ed->mode == TD_ED_GOAL)
		return goal_key(ed, a, key);
	if (a != TD_A_GOAL)
		return 0;
	goal_open(ed);
	return TD_F_HANDLED | TD_F_REDRAW;
}

const struct td_panel td_panel_goal = {
	.name = "goal seek",
	.toggle = TD_A_GOAL,
	.mode = TD_ED_GOAL,
	.ctx = TD_CTX_GOAL,
	.help = "Goal seek (g); Left and Right change the input, output or "
	    "condition",
	.init = goal_init,
	.key = goal_keys,
};
