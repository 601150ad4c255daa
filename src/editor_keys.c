/* The key table: the dispatcher, the key bar and the help screen all
 * read it, so a binding is changed in one place. */
#include "td_editor.h"

#define ALL (TD_CTX_TABLE | TD_CTX_EDIT | TD_CTX_PICKER | TD_CTX_ASK | \
	TD_CTX_PROMPT | TD_CTX_HELP)
#define FIELD (TD_CTX_EDIT | TD_CTX_PROMPT | TD_CTX_PICKER)

const struct td_keybind td_keytable[] = {
	/* The input table. */
	{ { TD_K_UP, 'k' }, "Up, k", NULL, NULL, "previous input", TD_A_UP, TD_CTX_TABLE },
	{ { TD_K_DOWN, 'j' }, "Down, j", NULL, NULL, "next input", TD_A_DOWN, TD_CTX_TABLE },
	{ { TD_K_PGUP }, "PgUp", NULL, NULL, "a page up", TD_A_PGUP, TD_CTX_TABLE },
	{ { TD_K_PGDN }, "PgDn", NULL, NULL, "a page down", TD_A_PGDN, TD_CTX_TABLE },
	{ { TD_K_HOME, 'g' }, "Home, g", NULL, NULL, "first input", TD_A_FIRST, TD_CTX_TABLE },
	{ { TD_K_END, 'G' }, "End, G", NULL, NULL, "last input", TD_A_LAST, TD_CTX_TABLE },
	{ { TD_K_ENTER }, "Enter", "Enter", "Edit",
	  "edit the value (typing a digit, . or - replaces it)", TD_A_EDIT, TD_CTX_TABLE },
	{ { TD_K_LEFT, '-' }, "Left, -", NULL, NULL,
	  "level valves: one fewer (2, 3 or 4)", TD_A_STEP_DOWN, TD_CTX_TABLE },
	{ { TD_K_RIGHT, '+' }, "Right, +", NULL, NULL,
	  "level valves: one more (2, 3 or 4)", TD_A_STEP_UP, TD_CTX_TABLE },
	{ { 'u' }, "u", "u", "Undo", "undo the last edit", TD_A_UNDO, TD_CTX_TABLE },
	{ { TD_CTRL('r') }, "Ctrl-R", "^R", "Redo", "redo what was undone", TD_A_REDO, TD_CTX_TABLE },
	{ { TD_K_F2, TD_CTRL('s'), 's' }, "F2, Ctrl-S, s", "F2", "Save",
	  "save to the current file", TD_A_SAVE, TD_CTX_TABLE },
	{ { 'S' }, "S", "S", "Save as", "save to another file", TD_A_SAVE_AS, TD_CTX_TABLE },
	{ { TD_K_F3, 'o' }, "F3, o", "F3", "Open", "open a preset", TD_A_OPEN, TD_CTX_TABLE },
	{ { TD_K_F1, '?' }, "F1, ?", "F1", "Help", "this help", TD_A_HELP, TD_CTX_TABLE },
	{ { TD_K_F10, 'q', TD_CTRL('c') }, "F10, q, Ctrl-C", "F10", "Quit",
	  "quit (asks first when there are unsaved changes)", TD_A_QUIT, TD_CTX_TABLE },

	/* Typing a value, a path in the picker or at a prompt. */
	{ { TD_K_LEFT }, "Left", NULL, NULL, "cursor left", TD_A_LE_LEFT, FIELD },
	{ { TD_K_RIGHT }, "Right", NULL, NULL, "cursor right", TD_A_LE_RIGHT, FIELD },
	{ { TD_K_HOME, TD_CTRL('a') }, "Home, Ctrl-A", NULL, NULL, "start of the text",
	  TD_A_LE_HOME, FIELD },
	{ { TD_K_END, TD_CTRL('e') }, "End, Ctrl-E", NULL, NULL, "end of the text",
	  TD_A_LE_END, FIELD },
	{ { TD_K_BACKSPACE }, "Backspace", NULL, NULL, "delete the character before the cursor",
	  TD_A_LE_BACKSPACE, FIELD },
	{ { TD_K_DELETE, TD_CTRL('d') }, "Delete, Ctrl-D", NULL, NULL,
	  "delete the character under the cursor", TD_A_LE_DELETE, FIELD },
	{ { TD_CTRL('u') }, "Ctrl-U", "^U", "Clear", "delete from the start to the cursor",
	  TD_A_LE_KILL, FIELD },
	{ { TD_K_ENTER }, "Enter", "Enter", "Commit",
	  "commit the value (refused while it is not valid)", TD_A_COMMIT, TD_CTX_EDIT },
	{ { TD_K_ENTER }, "Enter", "Enter", "OK", "use the path", TD_A_COMMIT, TD_CTX_PROMPT },
	{ { TD_K_ESC, TD_CTRL('g') }, "Esc, Ctrl-G", "Esc", "Cancel",
	  "cancel and keep the old value", TD_A_CANCEL, TD_CTX_EDIT | TD_CTX_PROMPT },
	{ { TD_CTRL('c') }, "Ctrl-C", NULL, NULL, "cancel the edit and quit",
	  TD_A_QUIT, TD_CTX_EDIT },

	/* The preset picker. */
	{ { TD_K_UP }, "Up", NULL, NULL, "previous preset", TD_A_UP, TD_CTX_PICKER },
	{ { TD_K_DOWN }, "Down", NULL, NULL, "next preset", TD_A_DOWN, TD_CTX_PICKER },
	{ { TD_K_PGUP }, "PgUp", NULL, NULL, "a page up", TD_A_PGUP, TD_CTX_PICKER },
	{ { TD_K_PGDN }, "PgDn", NULL, NULL, "a page down", TD_A_PGDN, TD_CTX_PICKER },
	{ { TD_K_ENTER }, "Enter", "Enter", "Open",
	  "open the typed path, or else the chosen preset", TD_A_PICK_OPEN, TD_CTX_PICKER },
	{ { TD_K_ESC, TD_CTRL('g'), TD_CTRL('c') }, "Esc, Ctrl-G, Ctrl-C", "Esc", "Cancel",
	  "close the picker", TD_A_CLOSE, TD_CTX_PICKER },

	/* Questions on the message line. */
	{ { 'y', 'Y' }, "y", "y", "Yes", "yes", TD_A_YES, TD_CTX_ASK },
	{ { 'n', 'N' }, "n", "n", "No", "no", TD_A_NO, TD_CTX_ASK },
	{ { 'c', 'C', TD_K_ESC, TD_CTRL('c') }, "c, Esc, Ctrl-C", "c", "Cancel",
	  "cancel: back to the editor", TD_A_CANCEL, TD_CTX_ASK },

	/* The help screen. */
	{ { TD_K_UP, 'k' }, "Up, k", NULL, NULL, "scroll up", TD_A_UP, TD_CTX_HELP },
	{ { TD_K_DOWN, 'j' }, "Down, j", NULL, NULL, "scroll down", TD_A_DOWN, TD_CTX_HELP },
	{ { TD_K_PGUP }, "PgUp", NULL, NULL, "a page up", TD_A_PGUP, TD_CTX_HELP },
	{ { TD_K_PGDN, ' ' }, "PgDn, Space", NULL, NULL, "a page down", TD_A_PGDN, TD_CTX_HELP },
	{ { TD_K_ESC, 'q', '?', TD_K_F1 }, "Esc, q, ?, F1", "q", "Close",
	  "close the help (any other key does too)", TD_A_CLOSE, TD_CTX_HELP },

	/* Everywhere. */
	{ { TD_CTRL('l') }, "Ctrl-L", NULL, NULL, "redraw the screen", TD_A_REPAINT, ALL },
	{ { TD_CTRL('z') }, "Ctrl-Z", NULL, NULL, "suspend (fg resumes)", TD_A_SUSPEND, ALL },
};

const size_t td_nkeytable = sizeof(td_keytable) / sizeof(td_keytable[0]);

enum td_action
td_keytable_lookup(int ctx, int key)
{
	for (size_t i = 0; i < td_nkeytable; i++) {
		const struct td_keybind *b = &td_keytable[i];
		if (!(b->ctx & ctx))
			continue;
		for (int k = 0; k < 4 && b->keys[k]; k++)
			if (b->keys[k] == key)
				return b->action;
	}
	return TD_A_NONE;
}
