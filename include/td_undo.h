/* Undo and redo of edits to a design.
 *
 * A step records one input's value before and after an edit; 24 bytes a
 * step, so ten thousand steps cost a quarter of a megabyte and undoing
 * one is constant time.  An edit of several values at once (an optimum
 * applied) is several steps joined: undone and redone together.  Loading
 * another design starts a new history. */
#ifndef TD_UNDO_H
#define TD_UNDO_H

#include <stddef.h>

struct td_undo_step {
	int id;        /* the input, enum td_param_id */
	int joined;    /* part of the same edit as the step before it */
	double before;
	double after;
};

struct td_undo {
	struct td_undo_step *steps;
	size_t len;  /* steps recorded (done and undone) */
	size_t pos;  /* steps done: steps[0..pos) can be undone */
	size_t cap;
};

void td_undo_init(struct td_undo *u);
void td_undo_free(struct td_undo *u);
/* Forgets every step (after loading another design). */
void td_undo_clear(struct td_undo *u);
/* Records an edit; the steps that were undone are dropped, as in every
 * editor.  Returns 0, or -1 when out of memory (nothing recorded). */
int td_undo_push(struct td_undo *u, int id, double before, double after);
/* The same for one more value of the edit whose step was recorded last
 * (joined to it). */
int td_undo_push_joined(struct td_undo *u, int id, double before,
    double after);
/* The steps of the edit the next td_undo_back() calls revert (redo 0),
 * or the next td_undo_forward() calls apply again (redo 1): 0 when there
 * is none. */
size_t td_undo_edit_steps(const struct td_undo *u, int redo);
/* The step to revert, moving back one; NULL at the start of history. */
const struct td_undo_step *td_undo_back(struct td_undo *u);
/* The step to apply again, moving forward one; NULL when none. */
const struct td_undo_step *td_undo_forward(struct td_undo *u);
size_t td_undo_can_undo(const struct td_undo *u);
size_t td_undo_can_redo(const struct td_undo *u);

#endif
