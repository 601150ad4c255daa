/* Unit tests of the editor without a terminal (cmocka): the line editor,
 * the undo stack, the key table and the key dispatcher with its file
 * actions, the design limits, the sensitivity panel, goal seeking, the
 * reference design, the report, recovery files, the plot panel and
 * units. */
#include <locale.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "td_editor.h"
#include "td_lineedit.h"
#include "td_num.h"
#include "td_preset.h"
#include "td_report.h"
#include "td_undo.h"

static char tmpdir[256];

static int
setup_tmp(void **state)
{
	char xdg[300];

	(void)state;
	snprintf(tmpdir, sizeof(tmpdir), "/tmp/td-editor-XXXXXX");
	if (!mkdtemp(tmpdir))
		return -1;
	snprintf(xdg, sizeof(xdg), "%s/data", tmpdir);
	setenv("XDG_DATA_HOME", xdg, 1);
	return 0;
}

static int
teardown_tmp(void **state)
{
	char cmd[300];

	(void)state;
	snprintf(cmd, sizeof(cmd), "rm -rf '%s'", tmpdir);
	return system(cmd) == 0 ? 0 : -1;
}

static void
le_text(const struct td_lineedit *le, char *buf)
{
	assert_true(td_le_text(le, buf, 256) >= 0);
}

/* ---- line editor ---- */

static void
test_le_keys(void **state)
{
	struct td_lineedit le;
	char t[256];

	(void)state;
	td_le_set(&le, "2550");
	assert_int_equal(le.len, 4);
	assert_int_equal(le.cur, 4);
	td_le_apply(&le, TD_LE_LEFT);
	td_le_apply(&le, TD_LE_LEFT);
	assert_int_equal(td_le_insert(&le, L'9'), 0);
	le_text(&le, t);
	assert_string_equal(t, "25950");
	assert_int_equal(le.cur, 3);
	assert_int_equal(td_le_apply(&le, TD_LE_BACKSPACE), 1);
	le_text(&le, t);
	assert_string_equal(t, "2550");
	assert_int_equal(td_le_apply(&le, TD_LE_DELETE), 1);
	le_text(&le, t);
	assert_string_equal(t, "250");
	td_le_apply(&le, TD_LE_HOME);
	assert_int_equal(le.cur, 0);
	assert_int_equal(td_le_apply(&le, TD_LE_BACKSPACE), 0);
	assert_int_equal(td_le_apply(&le, TD_LE_LEFT), 0);
	assert_int_equal(le.cur, 0);
	td_le_apply(&le, TD_LE_END);
	assert_int_equal(le.cur, 3);
	assert_int_equal(td_le_apply(&le, TD_LE_DELETE), 0);
	td_le_apply(&le, TD_LE_RIGHT);
	assert_int_equal(le.cur, 3);
	/* Ctrl-U: from the start to the cursor, as in a shell. */
	td_le_apply(&le, TD_LE_LEFT);
	assert_int_equal(td_le_apply(&le, TD_LE_KILL), 1);
	le_text(&le, t);
	assert_string_equal(t, "0");
	assert_int_equal(le.cur, 0);
	assert_int_equal(td_le_apply(&le, TD_LE_KILL), 0);
	/* Control characters are not text. */
	assert_int_equal(td_le_insert(&le, L'\t'), -1);
	assert_int_equal(td_le_insert(&le, 0x1b), -1);
	le_text(&le, t);
	assert_string_equal(t, "0");
}

static void
test_le_wide(void **state)
{
	struct td_lineedit le;
	char t[256];

	(void)state;
	if (!setlocale(LC_CTYPE, "C.UTF-8"))
		skip();
	/* a, CJK (2 columns), e with a combining acute (0 columns), b. */
	td_le_set(&le, "a\xe6\xbc\xa2" "e\xcc\x81" "b");
	assert_int_equal(le.len, 5);
	assert_int_equal(td_le_width(&le, 0, le.len), 5);
	assert_int_equal(td_le_width(&le, 1, 2), 2);
	td_le_apply(&le, TD_LE_HOME);
	td_le_apply(&le, TD_LE_RIGHT);
	td_le_apply(&le, TD_LE_RIGHT);
	assert_int_equal(le.cur, 2);
	assert_int_equal(td_le_width(&le, 0, le.cur), 3);
	/* Backspace removes the whole wide character. */
	td_le_apply(&le, TD_LE_BACKSPACE);
	le_text(&le, t);
	assert_string_equal(t, "ae\xcc\x81" "b");
	assert_int_equal(td_le_insert(&le, 0x25B2), 0);
	le_text(&le, t);
	assert_string_equal(t, "a\xe2\x96\xb2" "e\xcc\x81" "b");
	/* A byte that is not UTF-8 becomes U+FFFD, the rest is kept. */
	td_le_set(&le, "1\xff" "2");
	assert_int_equal(le.len, 3);
	assert_true(le.buf[1] == 0xFFFD);
	assert_true(le.buf[2] == L'2');
	/* Scrolling keeps the cursor (and its cell) inside the field. */
	td_le_set(&le, "\xe6\xbc\xa2\xe6\xbc\xa2\xe6\xbc\xa2\xe6\xbc\xa2");
	assert_int_equal(td_le_scroll(&le, 5, 0), 2);
	assert_true(td_le_width(&le, 2, le.cur) + 1 <= 5);
	td_le_apply(&le, TD_LE_HOME);
	assert_int_equal(td_le_scroll(&le, 5, 2), 0);
	{
		char part[64];
		td_le_set(&le, "abcdef");
		assert_int_equal(td_le_text_from(&le, 4, part, sizeof(part)), 2);
		assert_string_equal(part, "ef");
		/* Too small a buffer is reported, never overrun. */
		assert_int_equal(td_le_text(&le, part, 4), -1);
		assert_string_equal(part, "abc");
	}
	setlocale(LC_CTYPE, "C");
}

static void
test_le_full(void **state)
{
	struct td_lineedit le;

	(void)state;
	td_le_clear(&le);
	for (int i = 0; i < TD_LE_MAX; i++)
		assert_int_equal(td_le_insert(&le, L'7'), 0);
	assert_int_equal(td_le_insert(&le, L'7'), -1);
	assert_int_equal(le.len, TD_LE_MAX);
	assert_true(le.buf[TD_LE_MAX] == L'\0');
}

/* ---- undo ---- */

static void
test_undo_stack(void **state)
{
	struct td_undo u;
	const struct td_undo_step *s;

	(void)state;
	td_undo_init(&u);
	assert_null(td_undo_back(&u));
	assert_null(td_undo_forward(&u));
	assert_int_equal(td_undo_push(&u, 3, 1.0, 2.0), 0);
	assert_int_equal(td_undo_push(&u, 4, 5.0, 6.0), 0);
	s = td_undo_back(&u);
	assert_int_equal(s->id, 4);
	assert_true(s->before == 5.0);
	s = td_undo_forward(&u);
	assert_int_equal(s->id, 4);
	assert_true(s->after == 6.0);
	td_undo_back(&u);
	/* A new edit drops what was undone. */
	assert_int_equal(td_undo_push(&u, 7, 8.0, 9.0), 0);
	assert_int_equal(td_undo_can_redo(&u), 0);
	assert_int_equal(td_undo_can_undo(&u), 2);
	assert_int_equal(td_undo_back(&u)->id, 7);
	assert_int_equal(td_undo_back(&u)->id, 3);
	assert_null(td_undo_back(&u));
	td_undo_clear(&u);
	assert_int_equal(td_undo_can_undo(&u) + td_undo_can_redo(&u), 0);
	td_undo_free(&u);
}

static void
test_undo_many(void **state)
{
	struct td_undo u;

	(void)state;
	td_undo_init(&u);
	for (int i = 0; i < 10000; i++)
		assert_int_equal(td_undo_push(&u, i % TD_NPARAM, i, i + 1), 0);
	assert_true(u.cap < 2 * 10000 + 64);
	for (int i = 9999; i >= 0; i--) {
		const struct td_undo_step *s = td_undo_back(&u);
		assert_non_null(s);
		assert_true(s->before == i);
	}
	assert_null(td_undo_back(&u));
	for (int i = 0; i < 10000; i++)
		assert_true(td_undo_forward(&u)->after == i + 1);
	assert_null(td_undo_forward(&u));
	td_undo_free(&u);
}

/* ---- the key table ---- */

static void
test_keytable(void **state)
{
	static const int ctxs[] = { TD_CTX_TABLE, TD_CTX_EDIT, TD_CTX_PICKER,
		TD_CTX_ASK, TD_CTX_PROMPT, TD_CTX_HELP, TD_CTX_GOAL };

	(void)state;
	assert_true(td_nkeytable > 20);
	for (size_t i = 0; i < td_nkeytable; i++) {
		const struct td_keybind *b = &td_keytable[i];
		assert_non_null(b->names);
		assert_non_null(b->help);
		assert_true(b->keys[0] != 0);
		assert_true((b->bar == NULL) == (b->barkey == NULL));
		/* No binding is hidden by an earlier one for the same key. */
		for (size_t c = 0; c < sizeof(ctxs) / sizeof(ctxs[0]); c++) {
			if (!(b->ctx & ctxs[c]))
				continue;
			for (int k = 0; k < 4 && b->keys[k]; k++)
				assert_int_equal(td_keytable_lookup(ctxs[c], b->keys[k]),
				    b->action);
		}
	}
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, TD_CTRL('s')), TD_A_SAVE);
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, TD_K_F2), TD_A_SAVE);
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, 'q'), TD_A_QUIT);
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, TD_CTRL('c')), TD_A_QUIT);
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, TD_CTRL('r')), TD_A_REDO);
	assert_int_equal(td_keytable_lookup(TD_CTX_EDIT, 'q'), TD_A_NONE);
	assert_int_equal(td_keytable_lookup(TD_CTX_EDIT, TD_CTRL('g')), TD_A_CANCEL);
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, TD_CTRL('z')), TD_A_SUSPEND);
	/* g is goal seek; the first input is Home alone. */
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, 'g'), TD_A_GOAL);
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, TD_K_HOME), TD_A_FIRST);
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, 't'), TD_A_SENS);
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, 'T'), TD_A_SENS_SORT);
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, 'r'), TD_A_REF);
	assert_int_equal(td_keytable_lookup(TD_CTX_TABLE, 'w'), TD_A_REPORT);
	assert_int_equal(td_keytable_lookup(TD_CTX_GOAL, TD_K_ESC), TD_A_CANCEL);
	assert_int_equal(td_keytable_lookup(TD_CTX_GOAL, TD_K_TAB), TD_A_NEXT_FIELD);
	assert_int_equal(td_keytable_lookup(TD_CTX_GOAL, TD_K_BTAB), TD_A_PREV_FIELD);
	assert_int_equal(td_keytable_lookup(TD_CTX_GOAL, 'q'), TD_A_NONE);
}

/* ---- the dispatcher ---- */

static int
keys(struct td_editor *ed, const char *s)
{
	int f = 0;

	for (; *s; s++)
		f |= td_editor_key(ed, *s == '\n' ? TD_K_ENTER : (unsigned char)*s);
	return f;
}

static void
go_row(struct td_editor *ed, int row)
{
	td_editor_key(ed, TD_K_HOME);
	for (int i = 0; i < row; i++)
		td_editor_key(ed, TD_K_DOWN);
	assert_int_equal(ed->row, row);
}

static void
fmt3(double v, char *buf)
{
	snprintf(buf, 32, "%.3f", v);
}

static void
test_edit_commit(void **state)
{
	struct td_editor ed;
	struct td_design d;
	char b[32];

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	assert_int_equal(ed.row, 0);
	assert_false(td_editor_modified(&ed));
	fmt3(ed.r.hunting_mph, b);
	assert_string_equal(b, "67.437");

	/* Row 15, 3600, Enter: 88.220 mph. */
	go_row(&ed, 14);
	keys(&ed, "3600");
	assert_int_equal(ed.mode, TD_ED_EDIT);
	{
		int preview;
		const struct td_results *r = td_editor_results(&ed, &preview);
		assert_true(preview);
		fmt3(r->hunting_mph, b);
		assert_string_equal(b, "88.220");
		/* Nothing is committed before Enter. */
		assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	}
	keys(&ed, "\n");
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 3600);
	fmt3(ed.r.hunting_mph, b);
	assert_string_equal(b, "88.220");
	assert_true(td_editor_modified(&ed));

	/* Enter keeps the old text for editing. */
	go_row(&ed, 12);
	keys(&ed, "\n");
	{
		char t[64];
		td_le_text(&ed.le, t, sizeof(t));
		assert_string_equal(t, "2550");
	}
	td_editor_key(&ed, TD_CTRL('u'));
	keys(&ed, "4000\n");
	fmt3(ed.r.vertical_hz, b);
	assert_string_equal(b, "1.476");
	assert_int_equal(ed.r.vertical_band, TD_BAND_HIGH);
	td_editor_free(&ed);
}

static void
test_edit_invalid(void **state)
{
	struct td_editor ed;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	go_row(&ed, 14);
	keys(&ed, "12x");
	assert_int_equal(ed.mode, TD_ED_EDIT);
	assert_true(ed.msg_error);
	assert_non_null(strstr(ed.msg, "lateral_spring_rate"));
	assert_non_null(strstr(ed.msg, "allowed"));
	/* The outputs keep the last valid state. */
	{
		int preview;
		assert_ptr_equal(td_editor_results(&ed, &preview), &ed.r);
		assert_false(preview);
	}
	keys(&ed, "\n");
	assert_int_equal(ed.mode, TD_ED_EDIT); /* refused */
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	/* Backspace makes it valid again; Esc still restores the old one. */
	td_editor_key(&ed, TD_K_BACKSPACE);
	assert_false(ed.msg_error);
	assert_int_equal(td_editor_key(&ed, TD_K_ESC) & TD_F_REDRAW, TD_F_REDRAW);
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	assert_false(td_editor_modified(&ed));

	/* Out of range, and the rule joining two inputs. */
	go_row(&ed, 0);
	keys(&ed, "-5");
	assert_non_null(strstr(ed.msg, "car_weight"));
	td_editor_key(&ed, TD_CTRL('g'));
	go_row(&ed, 2);
	keys(&ed, "20000\n");
	assert_int_equal(ed.mode, TD_ED_EDIT);
	assert_non_null(strstr(ed.msg, "must be less than truck_weight"));
	td_editor_key(&ed, TD_K_ESC);
	assert_true(ed.d.v[TD_P_UNSPRUNG_WEIGHT] == 4000);
	td_editor_free(&ed);
}

static void
test_valves_and_undo(void **state)
{
	struct td_editor ed;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	go_row(&ed, TD_P_LEVEL_VALVES);
	td_editor_key(&ed, TD_K_RIGHT);
	assert_true(ed.d.v[TD_P_LEVEL_VALVES] == 4);
	td_editor_key(&ed, '+');
	assert_true(ed.d.v[TD_P_LEVEL_VALVES] == 4);
	td_editor_key(&ed, TD_K_LEFT);
	td_editor_key(&ed, '-');
	assert_true(ed.d.v[TD_P_LEVEL_VALVES] == 2);
	td_editor_key(&ed, '-');
	assert_true(ed.d.v[TD_P_LEVEL_VALVES] == 2);
	assert_int_equal(ed.mode, TD_ED_TABLE);
	/* Typed, a value that is not 2, 3 or 4 is refused. */
	keys(&ed, "\n");
	td_editor_key(&ed, TD_CTRL('u'));
	keys(&ed, "5\n");
	assert_int_equal(ed.mode, TD_ED_EDIT);
	td_editor_key(&ed, TD_K_ESC);
	/* '-' elsewhere starts a value, replacing the old one. */
	go_row(&ed, 0);
	keys(&ed, "-");
	assert_int_equal(ed.mode, TD_ED_EDIT);
	td_editor_key(&ed, TD_K_ESC);
	keys(&ed, "9");
	{
		char t[16];
		td_le_text(&ed.le, t, sizeof(t));
		assert_string_equal(t, "9");
	}
	keys(&ed, "0000\n");
	assert_true(ed.d.v[TD_P_CAR_WEIGHT] == 90000);

	/* Three steps back: the loaded state, not modified. */
	keys(&ed, "u");
	assert_true(ed.d.v[TD_P_CAR_WEIGHT] == 71820);
	keys(&ed, "u");
	assert_true(ed.d.v[TD_P_LEVEL_VALVES] == 3);
	assert_int_equal(ed.row, TD_P_LEVEL_VALVES);
	keys(&ed, "u");
	assert_true(ed.d.v[TD_P_LEVEL_VALVES] == 4);
	keys(&ed, "u");
	assert_true(ed.d.v[TD_P_LEVEL_VALVES] == 3);
	assert_false(td_editor_modified(&ed));
	keys(&ed, "u");
	assert_string_equal(ed.msg, "Nothing to undo");
	td_editor_key(&ed, TD_CTRL('r'));
	assert_true(ed.d.v[TD_P_LEVEL_VALVES] == 4);
	td_editor_key(&ed, TD_CTRL('r'));
	td_editor_key(&ed, TD_CTRL('r'));
	td_editor_key(&ed, TD_CTRL('r'));
	assert_true(ed.d.v[TD_P_CAR_WEIGHT] == 90000);
	assert_true(ed.d.v[TD_P_LEVEL_VALVES] == 2);
	td_editor_key(&ed, TD_CTRL('r'));
	assert_string_equal(ed.msg, "Nothing to redo");
	td_editor_free(&ed);
}

static void
test_undo_ten_thousand(void **state)
{
	struct td_editor ed;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	go_row(&ed, TD_P_LEVEL_VALVES);
	for (int i = 0; i < 10000; i++)
		td_editor_key(&ed, i % 2 ? TD_K_LEFT : TD_K_RIGHT);
	assert_int_equal(td_undo_can_undo(&ed.undo), 10000);
	for (int i = 0; i < 10000; i++)
		td_editor_key(&ed, 'u');
	assert_true(ed.d.v[TD_P_LEVEL_VALVES] == 3);
	assert_false(td_editor_modified(&ed));
	td_editor_free(&ed);
}

static void
test_quit(void **state)
{
	struct td_editor ed;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	assert_true(td_editor_key(&ed, 'q') & TD_F_QUIT);
	td_editor_free(&ed);

	td_editor_init(&ed, &d, NULL, 0);
	assert_true(td_editor_key(&ed, TD_CTRL('c')) & TD_F_QUIT);
	td_editor_free(&ed);

	/* --set: modified from the start. */
	td_editor_init(&ed, &d, NULL, 1);
	assert_true(td_editor_modified(&ed));
	assert_false(td_editor_key(&ed, TD_K_F10) & TD_F_QUIT);
	assert_int_equal(ed.mode, TD_ED_ASK);
	assert_string_equal(ed.ask_text,
	    "Save changes to built-in? (y)es (n)o (c)ancel");
	assert_false(td_editor_key(&ed, 'c') & TD_F_QUIT);
	assert_int_equal(ed.mode, TD_ED_TABLE);
	td_editor_key(&ed, 'q');
	td_editor_key(&ed, TD_K_ESC);
	assert_int_equal(ed.mode, TD_ED_TABLE);
	/* Ctrl-C while typing a value cancels it and asks too. */
	keys(&ed, "12");
	assert_false(td_editor_key(&ed, TD_CTRL('c')) & TD_F_QUIT);
	assert_int_equal(ed.mode, TD_ED_ASK);
	assert_true(ed.d.v[0] == 71820);
	assert_true(td_editor_key(&ed, 'n') & TD_F_QUIT);
	td_editor_free(&ed);
}

static void
test_help(void **state)
{
	struct td_editor ed;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	td_editor_key(&ed, '?');
	assert_int_equal(ed.mode, TD_ED_HELP);
	td_editor_key(&ed, TD_K_DOWN);
	assert_int_equal(ed.help_top, 1);
	td_editor_key(&ed, TD_K_UP);
	td_editor_key(&ed, TD_K_UP);
	assert_int_equal(ed.help_top, 0);
	/* q closes the help; it does not quit. */
	assert_false(td_editor_key(&ed, 'q') & TD_F_QUIT);
	assert_int_equal(ed.mode, TD_ED_TABLE);
	td_editor_key(&ed, TD_K_F1);
	assert_int_equal(ed.mode, TD_ED_HELP);
	td_editor_key(&ed, 'x');
	assert_int_equal(ed.mode, TD_ED_TABLE);
	td_editor_free(&ed);
}

static void
write_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	assert_int_equal(fclose(f), 0);
}

static void
test_save(void **state)
{
	struct td_editor ed;
	struct td_design d, back;
	struct td_error err;
	char path[400];

	(void)state;
	snprintf(path, sizeof(path), "%s/a.truck", tmpdir);
	td_design_default(&d);
	assert_int_equal(td_preset_save(path, &d, &err), 0);
	td_editor_init(&ed, &d, path, 0);
	go_row(&ed, 14);
	keys(&ed, "3600\n");
	assert_true(td_editor_modified(&ed));
	td_editor_key(&ed, TD_CTRL('s'));
	assert_false(ed.msg_error);
	assert_false(td_editor_modified(&ed));
	assert_int_equal(td_preset_load(path, &back, &err), 0);
	assert_true(back.v[TD_P_LATERAL_SPRING_RATE] == 3600);

	/* Changed on disk since: ask; "no" keeps it modified. */
	keys(&ed, "4000\n");
	/* Another program replaces the file (a new inode). */
	{
		struct td_design other = d;
		other.v[TD_P_CAR_WEIGHT] = 70000;
		assert_int_equal(td_preset_save(path, &other, &err), 0);
	}
	td_editor_key(&ed, 's');
	assert_int_equal(ed.mode, TD_ED_ASK);
	assert_non_null(strstr(ed.ask_text, "changed on disk"));
	td_editor_key(&ed, 'n');
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_true(td_editor_modified(&ed));
	assert_int_equal(td_preset_load(path, &back, &err), 0);
	assert_true(back.v[TD_P_CAR_WEIGHT] == 70000);
	td_editor_key(&ed, TD_K_F2);
	td_editor_key(&ed, 'y');
	assert_false(td_editor_modified(&ed));
	assert_int_equal(td_preset_load(path, &back, &err), 0);
	assert_true(back.v[TD_P_LATERAL_SPRING_RATE] == 4000);
	/* Saved by us: no question the next time. */
	keys(&ed, "5000\n");
	td_editor_key(&ed, 's');
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_false(td_editor_modified(&ed));

	/* A failed save keeps the design modified and says why. */
	snprintf(ed.path, sizeof(ed.path), "%s/no/such/dir/a.truck", tmpdir);
	keys(&ed, "6000\n");
	td_editor_key(&ed, 's');
	assert_true(ed.msg_error);
	assert_non_null(strstr(ed.msg, "no/such/dir/a.truck"));
	assert_true(td_editor_modified(&ed));
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 6000);
	td_editor_free(&ed);
}

static void
test_save_builtin(void **state)
{
	struct td_editor ed;
	struct td_design d, back;
	struct td_error err;
	char udir[400], want[500], t[600];
	struct stat st;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 1);
	assert_int_equal(td_user_preset_dir(udir, sizeof(udir)), 0);
	assert_int_not_equal(stat(udir, &st), 0);
	/* q asks, y has no file to save to, so a path is asked for. */
	td_editor_key(&ed, 'q');
	assert_false(td_editor_key(&ed, 'y') & TD_F_QUIT);
	assert_int_equal(ed.mode, TD_ED_PROMPT);
	td_le_text(&ed.prompt, t, sizeof(t));
	snprintf(want, sizeof(want), "%s/", udir);
	assert_string_equal(t, want);
	/* A folder is not a file name. */
	td_editor_key(&ed, TD_K_ENTER);
	assert_int_equal(ed.mode, TD_ED_PROMPT);
	assert_true(ed.msg_error);
	keys(&ed, "mine.truck");
	/* The folder is created; the quit asked for goes ahead. */
	assert_true(td_editor_key(&ed, TD_K_ENTER) & TD_F_QUIT);
	snprintf(want, sizeof(want), "%s/mine.truck", udir);
	assert_string_equal(ed.path, want);
	assert_int_equal(td_preset_load(want, &back, &err), 0);
	td_editor_free(&ed);

	/* Save as onto an existing file asks first. */
	td_editor_init(&ed, &d, NULL, 0);
	td_editor_key(&ed, 'S');
	keys(&ed, "mine.truck");
	td_editor_key(&ed, TD_K_ENTER);
	assert_int_equal(ed.mode, TD_ED_ASK);
	assert_non_null(strstr(ed.ask_text, "exists"));
	td_editor_key(&ed, 'n');
	assert_string_equal(ed.path, "");
	/* Esc at the prompt saves nothing. */
	td_editor_key(&ed, 'S');
	td_editor_key(&ed, TD_K_ESC);
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_string_equal(ed.path, "");
	td_editor_free(&ed);
}

static void
type_path(struct td_editor *ed, const char *p)
{
	for (; *p; p++)
		td_editor_key(ed, (unsigned char)*p);
}

static void
test_open(void **state)
{
	struct td_editor ed;
	struct td_design d;
	char bad[400], good[400];
	int found = 0;

	(void)state;
	snprintf(bad, sizeof(bad), "%s/bad.truck", tmpdir);
	snprintf(good, sizeof(good), "%s/good.truck", tmpdir);
	write_file(bad, "name = bad\ncar_weight = heavy\n");
	td_design_default(&d);
	{
		struct td_design g = d;
		struct td_error err;
		snprintf(g.name, sizeof(g.name), "good one");
		snprintf(g.description, sizeof(g.description), "a test truck");
		g.v[TD_P_CAR_WEIGHT] = 80000;
		assert_int_equal(td_preset_save(good, &g, &err), 0);
	}
	td_editor_init(&ed, &d, NULL, 0);
	td_editor_key(&ed, 'o');
	assert_int_equal(ed.mode, TD_ED_PICKER);
	/* The shipped presets of ./presets, with their descriptions. */
	for (int i = 0; i < ed.npicks; i++)
		if (strcmp(ed.picks[i].path, "presets/lightweight.truck") == 0) {
			found = 1;
			assert_false(ed.picks[i].bad);
			assert_non_null(strstr(ed.picks[i].description, "Table 1"));
		}
	assert_true(found);

	/* A bad file: the design is untouched, FILE:LINE shown. */
	type_path(&ed, bad);
	td_editor_key(&ed, TD_K_ENTER);
	assert_int_equal(ed.mode, TD_ED_PICKER);
	assert_true(ed.msg_error);
	{
		char want[500];
		snprintf(want, sizeof(want), "%s:2", bad);
		assert_non_null(strstr(ed.msg, want));
	}
	assert_true(ed.d.v[0] == 71820);
	assert_string_equal(ed.path, "");

	td_editor_key(&ed, TD_CTRL('u'));
	type_path(&ed, good);
	td_editor_key(&ed, TD_K_ENTER);
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_string_equal(ed.path, good);
	assert_string_equal(ed.d.name, "good one");
	assert_true(ed.d.v[0] == 80000);
	assert_false(td_editor_modified(&ed));
	assert_null(ed.picks);

	/* Unsaved changes: asked first; cancel keeps everything. */
	keys(&ed, "90000\n");
	td_editor_key(&ed, TD_K_F3);
	td_editor_key(&ed, TD_K_ENTER); /* the first preset listed */
	assert_int_equal(ed.mode, TD_ED_ASK);
	td_editor_key(&ed, 'c');
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_string_equal(ed.path, good);
	assert_true(ed.d.v[0] == 90000);
	/* "no" discards them and opens. */
	td_editor_key(&ed, 'o');
	td_editor_key(&ed, TD_K_ENTER);
	td_editor_key(&ed, 'n');
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_string_not_equal(ed.path, good);
	assert_int_equal(td_undo_can_undo(&ed.undo), 0);
	td_editor_free(&ed);
}

/* ---- the design limits, rows 19 to 24 ---- */

static void
test_limits(void **state)
{
	struct td_editor ed;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	/* End goes to the last limit, Home back to the first input. */
	td_editor_key(&ed, TD_K_END);
	assert_int_equal(ed.row, TD_NROWS - 1);
	td_editor_key(&ed, TD_K_HOME);
	assert_int_equal(ed.row, 0);

	/* Row 13 = 4000: 1.476 Hz, above the 1.2 Hz band... */
	go_row(&ed, TD_P_VERTICAL_SPRING_RATE);
	keys(&ed, "4000\n");
	assert_int_equal(ed.r.vertical_band, TD_BAND_HIGH);
	/* ...until the upper limit is raised to 1.5 Hz. */
	go_row(&ed, TD_ROW_LIMIT(TD_L_VERTICAL_HZ_MAX));
	keys(&ed, "\n");
	{
		char t[64];
		td_le_text(&ed.le, t, sizeof(t));
		assert_string_equal(t, "1.2");
	}
	td_editor_key(&ed, TD_CTRL('u'));
	keys(&ed, "1.5");
	{
		int preview;
		const struct td_results *r = td_editor_results(&ed, &preview);
		assert_true(preview);
		assert_int_equal(r->vertical_band, TD_BAND_OK);
	}
	keys(&ed, "\n");
	assert_true(ed.d.lim[TD_L_VERTICAL_HZ_MAX] == 1.5);
	assert_int_equal(ed.r.vertical_band, TD_BAND_OK);
	assert_string_equal(ed.msg, "vertical_hz_max = 1.5");

	/* Refused: an upper limit below the lower one, and out of range. */
	keys(&ed, "0.5\n");
	assert_int_equal(ed.mode, TD_ED_EDIT);
	assert_true(ed.msg_error);
	assert_non_null(strstr(ed.msg, "must be less than vertical_hz_max"));
	td_editor_key(&ed, TD_K_ESC);
	go_row(&ed, TD_ROW_LIMIT(TD_L_MAX_SPEED_MPH));
	keys(&ed, "-3");
	assert_true(ed.msg_error);
	assert_non_null(strstr(ed.msg, "max_speed_mph"));
	td_editor_key(&ed, TD_K_ESC);
	/* The hunting margin follows the maximum speed. */
	keys(&ed, "60\n");
	assert_true(ed.d.lim[TD_L_MAX_SPEED_MPH] == 60);
	assert_true(ed.r.hunting_margin > 1.1);
	assert_int_equal(ed.r.margin_band, TD_BAND_OK);

	/* Undo covers limits; back at the loaded state nothing is modified. */
	assert_true(td_editor_modified(&ed));
	keys(&ed, "u");
	assert_true(ed.d.lim[TD_L_MAX_SPEED_MPH] == 80);
	assert_int_equal(ed.row, TD_ROW_LIMIT(TD_L_MAX_SPEED_MPH));
	assert_int_equal(ed.r.margin_band, TD_BAND_LOW);
	keys(&ed, "u");
	assert_true(ed.d.lim[TD_L_VERTICAL_HZ_MAX] == 1.2);
	assert_int_equal(ed.r.vertical_band, TD_BAND_HIGH);
	keys(&ed, "u");
	assert_false(td_editor_modified(&ed));
	td_editor_key(&ed, TD_CTRL('r'));
	td_editor_key(&ed, TD_CTRL('r'));
	assert_true(ed.d.lim[TD_L_VERTICAL_HZ_MAX] == 1.5);
	/* A limit alone makes the design modified. */
	keys(&ed, "u");
	assert_true(td_editor_modified(&ed));
	td_editor_free(&ed);
}

/* ---- the sensitivity panel ---- */

static void
test_sens_panel(void **state)
{
	struct td_editor ed;
	struct td_design d, p;
	struct td_results r;
	struct td_sens_row want[TD_SENS_MAX_ROWS];
	int n, ids[TD_SENS_LEVERS];

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	assert_false(ed.sens.open);
	keys(&ed, "t");
	assert_true(ed.sens.open);
	n = td_editor_sens(&ed);
	/* 17 inputs up and down, the level valves at 2 and 4. */
	assert_int_equal(n, 36);
	assert_int_equal(n, td_sens_table(&ed.d, &ed.r, 10, want));
	assert_int_equal(ed.sens.rows[0].id, 0);
	assert_string_equal(ed.sens.rows[0].change, "+10%");
	assert_true(ed.sens.rows[0].cell[TD_OUT_HUNTING].pct ==
	    want[0].cell[TD_OUT_HUNTING].pct);
	assert_int_equal(ed.sens.nlevers, 5);
	assert_int_equal(td_sens_levers(want, n, ids, 5), 5);
	assert_memory_equal(ed.sens.levers, ids, sizeof(ids));

	/* While a value is typed, the table is that of the preview. */
	go_row(&ed, TD_P_LATERAL_SPRING_RATE);
	keys(&ed, "3600");
	p = d;
	p.v[TD_P_LATERAL_SPRING_RATE] = 3600;
	td_compute(&p, &r);
	td_sens_table(&p, &r, 10, want);
	assert_int_equal(td_editor_sens(&ed), 36);
	for (int i = 0; i < 36; i++)
		for (int o = 0; o < TD_NOUT; o++) {
			assert_int_equal(ed.sens.rows[i].cell[o].valid, want[i].cell[o].valid);
			assert_true(ed.sens.rows[i].cell[o].pct == want[i].cell[o].pct);
		}
	/* Esc: back to the committed design's table. */
	td_editor_key(&ed, TD_K_ESC);
	td_sens_table(&d, &ed.r, 10, want);
	td_editor_sens(&ed);
	assert_true(ed.sens.rows[28].cell[TD_OUT_HUNTING].pct ==
	    want[28].cell[TD_OUT_HUNTING].pct);

	/* T: vertical, roll, hunting, then thesis order again. */
	keys(&ed, "T");
	assert_int_equal(ed.sens.sort, TD_OUT_VERTICAL);
	keys(&ed, "TT");
	assert_int_equal(ed.sens.sort, TD_OUT_HUNTING);
	n = td_editor_sens(&ed);
	for (int i = 1; i < n; i++)
		if (ed.sens.rows[i].cell[TD_OUT_HUNTING].valid)
			assert_true(fabs(ed.sens.rows[i - 1].cell[TD_OUT_HUNTING].pct) >=
			    fabs(ed.sens.rows[i].cell[TD_OUT_HUNTING].pct));
	/* The strongest lever is on top. */
	assert_int_equal(ed.sens.rows[0].id, ed.sens.levers[0]);
	assert_non_null(strstr(ed.msg, "hunting"));
	keys(&ed, "T");
	assert_int_equal(ed.sens.sort, -1);
	td_editor_sens(&ed);
	assert_int_equal(ed.sens.rows[0].id, 0);

	/* %: the step; out of range is refused at the prompt. */
	keys(&ed, "%");
	assert_int_equal(ed.mode, TD_ED_PROMPT);
	td_editor_key(&ed, TD_CTRL('u'));
	keys(&ed, "150\n");
	assert_int_equal(ed.mode, TD_ED_PROMPT);
	assert_true(ed.msg_error);
	td_editor_key(&ed, TD_CTRL('u'));
	keys(&ed, "2.5\n");
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_true(ed.sens.step == 2.5);
	td_editor_sens(&ed);
	assert_string_equal(ed.sens.rows[0].change, "+2.5%");
	assert_string_equal(ed.sens.rows[1].change, "-2.5%");
	keys(&ed, "%");
	td_editor_key(&ed, TD_K_ESC);
	assert_true(ed.sens.step == 2.5);

	/* An empty cell says why: zero coning has no critical speed. */
	go_row(&ed, TD_P_CONING_RATIO);
	keys(&ed, "0\n");
	n = td_editor_sens(&ed);
	for (int i = 0; i < n; i++) {
		const struct td_sens_row *row = &ed.sens.rows[i];
		if (row->id == TD_P_CAR_WEIGHT) {
			assert_false(row->cell[TD_OUT_HUNTING].valid);
			assert_non_null(strstr(row->note, "stable at all speeds"));
		}
	}
	keys(&ed, "t");
	assert_false(ed.sens.open);
	td_editor_free(&ed);
}

/* ---- goal seeking ---- */

static void
test_goal(void **state)
{
	struct td_editor ed;
	struct td_design d;
	double v;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	/* g on row 15: that input, hunting_mph >= the typed target. */
	go_row(&ed, TD_P_LATERAL_SPRING_RATE);
	keys(&ed, "g");
	assert_int_equal(ed.mode, TD_ED_GOAL);
	assert_int_equal(ed.goal.input, TD_P_LATERAL_SPRING_RATE);
	assert_int_equal(td_goal_outputs[ed.goal.output], TD_RF_HUNTING_MPH);
	assert_int_equal(ed.goal.op, TD_TGT_GE);
	assert_false(ed.goal.have_target);
	keys(&ed, "90");
	assert_true(ed.goal.have_target);
	assert_int_equal(ed.goal.s.status, TD_SOLVE_OK);
	assert_true(ed.goal.solved);
	/* The preview: the solved design's results, the design untouched. */
	assert_true(fabs(ed.goal.r.hunting_mph - 90) < 0.001);
	assert_true(ed.goal.r.roll_hz > ed.r.roll_hz);
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	v = ed.goal.s.value;
	/* Enter: one undoable edit. */
	keys(&ed, "\n");
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == v);
	assert_true(fabs(ed.r.hunting_mph - 90) < 0.001);
	assert_int_equal(td_undo_can_undo(&ed.undo), 1);
	assert_non_null(strstr(ed.msg, "hunting_mph >= 90"));
	keys(&ed, "u");
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	assert_false(td_editor_modified(&ed));
	td_editor_key(&ed, TD_CTRL('r'));
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == v);
	keys(&ed, "u");

	/* roll_hz = 0.65 by the lateral rate alone: unreachable, and Enter
	 * changes nothing.  Fields: Up from the target to the condition. */
	keys(&ed, "g");
	assert_int_equal(ed.goal.field, TD_GF_TARGET);
	td_editor_key(&ed, TD_K_UP);
	assert_int_equal(ed.goal.field, TD_GF_OP);
	td_editor_key(&ed, TD_K_LEFT); /* >= to = */
	assert_int_equal(ed.goal.op, TD_TGT_EQ);
	td_editor_key(&ed, TD_K_UP);
	td_editor_key(&ed, TD_K_LEFT); /* hunting_mph to roll_hz */
	assert_int_equal(td_goal_outputs[ed.goal.output], TD_RF_ROLL_HZ);
	td_editor_key(&ed, TD_K_TAB);
	td_editor_key(&ed, TD_K_TAB);
	assert_int_equal(ed.goal.field, TD_GF_TARGET);
	td_editor_key(&ed, TD_CTRL('u'));
	keys(&ed, "0.65");
	assert_int_equal(ed.goal.s.status, TD_SOLVE_UNREACHABLE);
	assert_false(ed.goal.solved);
	assert_non_null(strstr(ed.goal.s.msg, "cannot be reached"));
	keys(&ed, "\n");
	assert_int_equal(ed.mode, TD_ED_GOAL);
	assert_true(ed.msg_error);
	assert_non_null(strstr(ed.msg, "cannot be reached"));
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	/* A reachable roll target. */
	td_editor_key(&ed, TD_CTRL('u'));
	keys(&ed, "0.6");
	assert_int_equal(ed.goal.s.status, TD_SOLVE_OK);
	assert_true(fabs(ed.goal.r.roll_hz - 0.6) < 1e-6);

	/* Track gauge has no effect on the vertical frequency.  Home and End
	 * move in the target, the choices are left alone. */
	td_editor_key(&ed, TD_K_HOME);
	assert_int_equal(ed.goal.text.cur, 0);
	assert_int_equal(ed.goal.input, TD_P_LATERAL_SPRING_RATE);
	td_editor_key(&ed, TD_K_END);
	td_editor_key(&ed, TD_K_BTAB);
	td_editor_key(&ed, TD_K_BTAB);
	td_editor_key(&ed, TD_K_BTAB);
	assert_int_equal(ed.goal.field, TD_GF_INPUT);
	for (int i = TD_P_LATERAL_SPRING_RATE; i > TD_P_TRACK_GAUGE; i--)
		td_editor_key(&ed, TD_K_LEFT);
	assert_int_equal(ed.goal.input, TD_P_TRACK_GAUGE);
	td_editor_key(&ed, TD_K_DOWN);
	td_editor_key(&ed, TD_K_LEFT); /* roll_hz to vertical_hz */
	assert_int_equal(td_goal_outputs[ed.goal.output], TD_RF_VERTICAL_HZ);
	td_editor_key(&ed, TD_CTRL('u'));
	keys(&ed, "1.1");
	assert_int_equal(ed.goal.field, TD_GF_TARGET);
	assert_true(ed.goal.have_target);
	assert_true(ed.goal.t.value == 1.1);
	assert_int_equal(ed.goal.s.status, TD_SOLVE_NO_EFFECT);
	assert_non_null(strstr(ed.goal.s.msg, "does not depend on track_gauge"));
	/* Text that is not a number says so. */
	keys(&ed, "x");
	assert_false(ed.goal.have_target);
	assert_non_null(strstr(ed.goal.why, "not a number"));
	/* Esc: the design is unchanged. */
	td_editor_key(&ed, TD_K_ESC);
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_false(td_editor_modified(&ed));
	assert_int_equal(td_undo_can_undo(&ed.undo), 0);

	/* A target the design already meets changes nothing. */
	go_row(&ed, TD_P_YAW_DAMPING);
	keys(&ed, "g");
	td_editor_key(&ed, TD_K_END);
	td_editor_key(&ed, TD_CTRL('u'));
	td_editor_key(&ed, TD_K_UP);
	td_editor_key(&ed, TD_K_RIGHT); /* = to >= */
	td_editor_key(&ed, TD_K_UP);
	td_editor_key(&ed, TD_K_RIGHT); /* vertical_hz to roll_hz */
	td_editor_key(&ed, TD_K_RIGHT); /* to hunting_mph */
	keys(&ed, "60");
	assert_int_equal(ed.goal.s.status, TD_SOLVE_ALREADY);
	keys(&ed, "\n");
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_false(td_editor_modified(&ed));
	assert_non_null(strstr(ed.msg, "already meets"));
	td_editor_free(&ed);
}

/* ---- the reference design ---- */

static void
test_reference(void **state)
{
	struct td_editor ed;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	assert_false(ed.has_ref);
	keys(&ed, "r");
	assert_true(ed.has_ref);
	assert_true(ed.ref_r.hunting_mph == ed.r.hunting_mph);
	go_row(&ed, TD_P_LATERAL_SPRING_RATE);
	keys(&ed, "3600\n");
	go_row(&ed, TD_ROW_LIMIT(TD_L_MAX_SPEED_MPH));
	keys(&ed, "90\n");
	for (int i = 0; i < TD_NROWS; i++)
		assert_int_equal(td_editor_ref_differs(&ed, i),
		    i == TD_P_LATERAL_SPRING_RATE ||
		    i == TD_ROW_LIMIT(TD_L_MAX_SPEED_MPH));
	/* The reference keeps its own results. */
	assert_true(ed.ref.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	assert_true(ed.ref_r.hunting_mph < 67.5 && ed.r.hunting_mph > 88);
	keys(&ed, "r");
	assert_false(ed.has_ref);
	assert_false(td_editor_ref_differs(&ed, TD_P_LATERAL_SPRING_RATE));
	assert_string_equal(ed.msg, "Reference cleared");
	td_editor_free(&ed);
}

/* ---- the Markdown report ---- */

static char *
slurp(const char *path)
{
	FILE *f = fopen(path, "r");
	char *buf = calloc(1, 1 << 16);
	size_t n;

	assert_non_null(f);
	assert_non_null(buf);
	n = fread(buf, 1, (1 << 16) - 1, f);
	buf[n] = '\0';
	fclose(f);
	return buf;
}

static void
test_report(void **state)
{
	struct td_editor ed;
	struct td_design d;
	struct td_error err;
	char path[400], md[400], cwd[400], want[500];
	char *text;

	(void)state;
	snprintf(path, sizeof(path), "%s/a.truck", tmpdir);
	snprintf(md, sizeof(md), "%s/a.md", tmpdir);
	td_design_default(&d);
	assert_int_equal(td_preset_save(path, &d, &err), 0);
	td_editor_init(&ed, &d, path, 0);
	go_row(&ed, TD_P_LATERAL_SPRING_RATE);
	keys(&ed, "3600\n");
	keys(&ed, "w");
	assert_false(ed.msg_error);
	snprintf(want, sizeof(want), "Report written to %s", md);
	assert_string_equal(ed.msg, want);
	text = slurp(md);
	/* The committed design's numbers, in Markdown tables. */
	assert_non_null(strstr(text, "# Table 1 lightweight truck"));
	assert_non_null(strstr(text, "| 15 | Lateral spring rate | `lateral_spring_rate` | 3600 |"));
	assert_non_null(strstr(text, "| 88.220 |"));
	assert_non_null(strstr(text, "## Sensitivity"));
	free(text);
	/* Writing it does not save the design. */
	assert_true(td_editor_modified(&ed));
	/* No temporary file is left beside it. */
	{
		char cmd[600];
		snprintf(cmd, sizeof(cmd), "ls -a '%s' | grep -q '^\\.a\\.md\\.'",
		    tmpdir);
		assert_int_not_equal(system(cmd), 0);
	}
	td_editor_free(&ed);

	/* The built-in design: truckdyn-report.md in the current folder. */
	assert_non_null(getcwd(cwd, sizeof(cwd)));
	assert_int_equal(chdir(tmpdir), 0);
	td_editor_init(&ed, &d, NULL, 0);
	keys(&ed, "w");
	assert_false(ed.msg_error);
	assert_non_null(strstr(ed.msg, "/truckdyn-report.md"));
	text = slurp("truckdyn-report.md");
	assert_non_null(strstr(text, "| 67.437 |"));
	assert_non_null(strstr(text, "Source: built-in."));
	free(text);
	td_editor_free(&ed);
	assert_int_equal(chdir(cwd), 0);

	/* A folder that does not exist: the error, nothing else. */
	snprintf(path, sizeof(path), "%s/no/such/b.truck", tmpdir);
	td_editor_init(&ed, &d, path, 0);
	keys(&ed, "w");
	assert_true(ed.msg_error);
	assert_non_null(strstr(ed.msg, "no/such/b.md"));
	td_editor_free(&ed);
}

/* ---- recovery files ---- */

static void
test_recovery(void **state)
{
	struct td_editor ed;
	struct td_design d;
	struct td_error err;
	char path[400], other[400], rec[TD_PATH_MAX], rec2[TD_PATH_MAX];
	char where[TD_PATH_MAX], state_dir[400], text[600];
	struct stat st;

	(void)state;
	snprintf(state_dir, sizeof(state_dir), "%s/state", tmpdir);
	setenv("XDG_STATE_HOME", state_dir, 1);
	snprintf(path, sizeof(path), "%s/a.truck", tmpdir);
	snprintf(text, sizeof(text), "%s/sub", tmpdir);
	assert_int_equal(mkdir(text, 0755), 0);
	snprintf(other, sizeof(other), "%s/sub/a.truck", tmpdir);
	td_design_default(&d);
	assert_int_equal(td_preset_save(path, &d, &err), 0);
	assert_int_equal(td_preset_save(other, &d, &err), 0);

	/* Named after the absolute path: same base name, different files. */
	assert_int_equal(td_recovery_path(path, rec, sizeof(rec)), 0);
	assert_int_equal(td_recovery_path(other, rec2, sizeof(rec2)), 0);
	assert_string_not_equal(rec, rec2);
	snprintf(text, sizeof(text), "%s/truckdyn/a.truck-", state_dir);
	assert_memory_equal(rec, text, strlen(text));
	assert_non_null(strstr(rec, ".recover"));
	assert_int_equal(td_recovery_path(NULL, rec2, sizeof(rec2)), 0);
	snprintf(text, sizeof(text), "%s/truckdyn/built-in.recover", state_dir);
	assert_string_equal(rec2, text);

	/* Nothing unsaved: nothing written, nothing offered. */
	td_editor_init(&ed, &d, path, 0);
	assert_int_equal(td_editor_write_recovery(&ed, where, sizeof(where), &err), 0);
	assert_int_not_equal(stat(rec, &st), 0);
	go_row(&ed, TD_P_LATERAL_SPRING_RATE);
	keys(&ed, "3600\n");
	go_row(&ed, TD_ROW_LIMIT(TD_L_MAX_SPEED_MPH));
	keys(&ed, "90\n");
	/* The state folder is created. */
	assert_int_equal(td_editor_write_recovery(&ed, where, sizeof(where), &err), 1);
	assert_string_equal(where, rec);
	assert_int_equal(stat(rec, &st), 0);
	td_editor_free(&ed);

	/* The next start asks; y restores, as unsaved changes, and removes
	 * the file. */
	td_editor_init(&ed, &d, path, 0);
	assert_int_equal(td_editor_offer_recovery(&ed), 1);
	assert_int_equal(ed.mode, TD_ED_ASK);
	assert_memory_equal(ed.ask_text, "Restore unsaved changes from ", 29);
	assert_non_null(strstr(ed.ask_text, "? (y)es (n)o"));
	assert_false(td_editor_modified(&ed));
	keys(&ed, "y");
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 3600);
	assert_true(ed.d.lim[TD_L_MAX_SPEED_MPH] == 90);
	assert_true(fabs(ed.r.hunting_mph - 88.220) < 0.001);
	assert_true(td_editor_modified(&ed));
	assert_int_not_equal(stat(rec, &st), 0);
	assert_string_equal(ed.path, path);
	/* The file itself is untouched until saved. */
	{
		struct td_design back;
		assert_int_equal(td_preset_load(path, &back, &err), 0);
		assert_true(back.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	}
	assert_int_equal(td_editor_write_recovery(&ed, NULL, 0, &err), 1);
	td_editor_free(&ed);

	/* c keeps it for later; n discards it. */
	td_editor_init(&ed, &d, path, 0);
	assert_int_equal(td_editor_offer_recovery(&ed), 1);
	keys(&ed, "c");
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_int_equal(stat(rec, &st), 0);
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	td_editor_free(&ed);
	td_editor_init(&ed, &d, path, 0);
	assert_int_equal(td_editor_offer_recovery(&ed), 1);
	keys(&ed, "n");
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_true(ed.d.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	assert_false(td_editor_modified(&ed));
	assert_int_not_equal(stat(rec, &st), 0);
	assert_non_null(strstr(ed.msg, "Discarded"));
	/* Answered: not asked again. */
	assert_int_equal(td_editor_offer_recovery(&ed), 0);
	td_editor_free(&ed);

	/* The other a.truck and the built-in design have their own. */
	td_editor_init(&ed, &d, NULL, 1);
	assert_int_equal(td_editor_write_recovery(&ed, where, sizeof(where), &err), 1);
	assert_string_equal(where, rec2);
	td_editor_free(&ed);
	td_editor_init(&ed, &d, other, 0);
	assert_int_equal(td_editor_offer_recovery(&ed), 0);
	td_editor_free(&ed);
	td_editor_init(&ed, &d, NULL, 0);
	assert_int_equal(td_editor_offer_recovery(&ed), 1);
	keys(&ed, "y");
	assert_true(td_editor_modified(&ed));
	assert_int_not_equal(stat(rec2, &st), 0);
	td_editor_free(&ed);

	/* A recovery file that does not load is kept, and said so. */
	td_editor_init(&ed, &d, path, 1);
	assert_int_equal(td_editor_write_recovery(&ed, NULL, 0, &err), 1);
	td_editor_free(&ed);
	write_file(rec, "car_weight = heavy\n");
	td_editor_init(&ed, &d, path, 0);
	assert_int_equal(td_editor_offer_recovery(&ed), 0);
	assert_true(ed.msg_error);
	assert_non_null(strstr(ed.msg, "does not load"));
	assert_int_equal(stat(rec, &st), 0);
	td_editor_free(&ed);
	unsetenv("XDG_STATE_HOME");
}


/* ---- the plot panel ---- */

static void
test_plot_panel(void **state)
{
	struct td_editor ed;
	struct td_design d, p;
	struct td_results r;
	struct td_mode m[4];
	static struct td_plot want;
	const struct td_plot *got;
	long before;
	int n;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	assert_false(ed.plot.open);
	/* The plot panel and Table 2 share a pane: one at a time. */
	keys(&ed, "t");
	keys(&ed, "p");
	assert_true(ed.plot.open);
	assert_false(ed.sens.open);
	keys(&ed, "t");
	assert_false(ed.plot.open);
	keys(&ed, "p");
	assert_int_equal(ed.plot.view, TD_PV_DAMPING);

	/* The damping view: 0 to 1.5 times the critical speed, the
	 * critical and the maximum speed marked. */
	got = td_editor_plot(&ed, 62);
	assert_non_null(got);
	assert_int_equal(ed.plot.computed, 1);
	assert_int_equal(got->n, 62);
	assert_true(fabs(got->x[61] - 1.5 * ed.r.hunting_mph) < 1e-9);
	assert_int_equal(got->nv, 2);
	assert_true(got->vline[0].at == ed.r.hunting_mph);
	assert_string_equal(got->vline[0].label, "critical 67.4 mph");
	assert_true(got->vline[1].at == 80);
	td_plot_damping(&d, &ed.r, 62, &want);
	assert_memory_equal(got->y, want.y, sizeof(want.y));
	/* Nothing changed: not computed again; moving does not change it. */
	td_editor_plot(&ed, 62);
	td_editor_key(&ed, TD_K_DOWN);
	td_editor_plot(&ed, 62);
	assert_int_equal(ed.plot.computed, 1);
	/* Another size is another plot. */
	td_editor_plot(&ed, 40);
	assert_int_equal(ed.plot.computed, 2);

	/* While a value is typed, the plot is that of the preview. */
	go_row(&ed, TD_P_LATERAL_SPRING_RATE);
	keys(&ed, "3600");
	before = ed.plot.computed;
	got = td_editor_plot(&ed, 62);
	assert_int_equal(ed.plot.computed, before + 1);
	p = d;
	p.v[TD_P_LATERAL_SPRING_RATE] = 3600;
	td_compute(&p, &r);
	td_plot_damping(&p, &r, 62, &want);
	assert_memory_equal(got->y, want.y, sizeof(want.y));
	assert_true(got->vline[0].at == r.hunting_mph);
	td_editor_key(&ed, TD_K_ESC);

	/* The output view: hunting speed against the selected input. */
	keys(&ed, "P");
	assert_int_equal(ed.plot.view, TD_PV_OUTPUT);
	got = td_editor_plot(&ed, 62);
	td_plot_output(&d, TD_P_LATERAL_SPRING_RATE, TD_RF_HUNTING_MPH, 62,
	    &want);
	assert_memory_equal(got->y, want.y, sizeof(want.y));
	assert_true(got->has_mark);
	assert_true(got->mark_x == 2066);
	/* > and < choose the output; a limit row keeps the last input. */
	keys(&ed, ">");
	assert_int_equal(td_plot_outputs[ed.plot.output], TD_RF_HUNTING_MARGIN);
	keys(&ed, "<<");
	assert_int_equal(td_plot_outputs[ed.plot.output], TD_RF_ROLL_CENTER_IN);
	keys(&ed, "<<<");
	assert_int_equal(td_plot_outputs[ed.plot.output], TD_RF_ONSET_HZ);
	keys(&ed, ">>");
	assert_int_equal(td_plot_outputs[ed.plot.output], TD_RF_ROLL_HZ);
	go_row(&ed, TD_ROW_LIMIT(TD_L_MAX_SPEED_MPH));
	got = td_editor_plot(&ed, 62);
	assert_int_equal(td_editor_plot_input(&ed), TD_P_LATERAL_SPRING_RATE);
	td_plot_output(&d, TD_P_LATERAL_SPRING_RATE, TD_RF_ROLL_HZ, 62, &want);
	assert_memory_equal(got->y, want.y, sizeof(want.y));

	/* The modes view: at the maximum speed, [ and ] step it. */
	keys(&ed, "P");
	assert_int_equal(ed.plot.view, TD_PV_MODES);
	assert_null(td_editor_plot(&ed, 62));
	assert_true(td_editor_plot_speed(&ed) == 80);
	n = td_editor_modes(&ed, m);
	assert_true(n >= 2 && n <= 4);
	assert_int_equal(m[0].kind, TD_MODE_HUNTING);
	/* Above the critical speed the hunting mode is unstable. */
	assert_true(m[0].damping_ratio < 0);
	keys(&ed, "]");
	assert_true(td_editor_plot_speed(&ed) == 85);
	keys(&ed, "[[[[");
	assert_true(td_editor_plot_speed(&ed) == 65);
	n = td_editor_modes(&ed, m);
	assert_true(m[0].kind == TD_MODE_HUNTING && m[0].damping_ratio > 0);
	/* Never down to zero. */
	for (int i = 0; i < 30; i++)
		keys(&ed, "[");
	assert_true(td_editor_plot_speed(&ed) == 5);
	/* A view key opens a closed panel on its view. */
	keys(&ed, "p");
	assert_false(ed.plot.open);
	keys(&ed, ">");
	assert_true(ed.plot.open);
	assert_int_equal(ed.plot.view, TD_PV_OUTPUT);
	/* None of this changes the design. */
	assert_false(td_editor_modified(&ed));
	td_editor_free(&ed);
}

/* ---- units ---- */

static void
test_units(void **state)
{
	struct td_editor ed;
	struct td_design d, back;
	struct td_error err;
	char num[TD_NUM_BUF], path[400], *text;
	FILE *f;
	long len;

	(void)state;
	td_design_default(&d);
	td_editor_init(&ed, &d, NULL, 0);
	assert_int_equal(ed.d.units, TD_UNITS_US);
	td_row_format(&ed.d, TD_P_WHEEL_DIAMETER, num);
	assert_string_equal(num, "28");
	assert_string_equal(td_row_unit(TD_P_WHEEL_DIAMETER, ed.d.units), "in");

	/* U: SI, an undoable edit that marks the design modified. */
	keys(&ed, "U");
	assert_int_equal(ed.d.units, TD_UNITS_SI);
	assert_true(td_editor_modified(&ed));
	td_row_format(&ed.d, TD_P_WHEEL_DIAMETER, num);
	assert_string_equal(num, "711.2");
	assert_string_equal(td_row_unit(TD_P_WHEEL_DIAMETER, ed.d.units), "mm");
	assert_string_equal(td_row_unit(TD_ROW_LIMIT(TD_L_MAX_SPEED_MPH),
	    ed.d.units), "km/h");
	td_row_format(&ed.d, TD_ROW_LIMIT(TD_L_MAX_SPEED_MPH), num);
	assert_string_equal(num, "128.74752");
	/* The results do not depend on the units. */
	assert_true(fabs(ed.r.hunting_mph - 67.437) < 5e-4);
	keys(&ed, "u");
	assert_int_equal(ed.d.units, TD_UNITS_US);
	assert_false(td_editor_modified(&ed));
	assert_memory_equal(ed.d.v, d.v, sizeof(d.v));
	assert_memory_equal(ed.d.lim, d.lim, sizeof(d.lim));
	td_editor_key(&ed, TD_CTRL('r'));
	assert_int_equal(ed.d.units, TD_UNITS_SI);

	/* Typed values: bare numbers in the design's units. */
	go_row(&ed, TD_P_WHEEL_DIAMETER);
	keys(&ed, "\n");
	{
		char t[256];
		le_text(&ed.le, t);
		assert_string_equal(t, "711.2");
	}
	td_editor_key(&ed, TD_CTRL('u'));
	keys(&ed, "762\n");
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_true(fabs(ed.d.v[TD_P_WHEEL_DIAMETER] - 30) < 1e-12);
	/* A suffix is taken in either units. */
	keys(&ed, "30 in\n");
	assert_true(ed.d.v[TD_P_WHEEL_DIAMETER] == 30);
	/* A suffix of the wrong dimension is refused, saying why. */
	keys(&ed, "30 kg\n");
	assert_int_equal(ed.mode, TD_ED_EDIT);
	assert_true(ed.msg_error);
	assert_non_null(strstr(ed.msg, "kg"));
	td_editor_key(&ed, TD_K_ESC);
	/* Limits too: a bare speed is in km/h. */
	go_row(&ed, TD_ROW_LIMIT(TD_L_MAX_SPEED_MPH));
	keys(&ed, "160\n");
	assert_true(fabs(ed.d.lim[TD_L_MAX_SPEED_MPH] - 160 / 1.609344) < 1e-9);
	keys(&ed, "100 mph\n");
	assert_true(ed.d.lim[TD_L_MAX_SPEED_MPH] == 100);
	td_editor_free(&ed);

	/* In US units a suffix converts too. */
	td_editor_init(&ed, &d, NULL, 0);
	go_row(&ed, TD_P_WHEEL_DIAMETER);
	keys(&ed, "30\n");
	/* 711.2 / 25.4 is 28.000000000000004; rounded as typed, 28. */
	keys(&ed, "711.2 mm\n");
	assert_int_equal(ed.mode, TD_ED_TABLE);
	assert_true(ed.d.v[TD_P_WHEEL_DIAMETER] == 28);
	assert_string_equal(ed.msg, "wheel_diameter = 28");
	td_editor_free(&ed);

	/* Saving in SI writes SI; opening it shows SI. */
	snprintf(path, sizeof(path), "%s/si.truck", tmpdir);
	assert_int_equal(td_preset_save(path, &d, &err), 0);
	td_editor_init(&ed, &d, path, 0);
	keys(&ed, "U");
	td_editor_key(&ed, 's');
	assert_false(ed.msg_error);
	assert_false(td_editor_modified(&ed));
	td_editor_free(&ed);
	f = fopen(path, "r");
	assert_non_null(f);
	text = calloc(1, 65536);
	assert_non_null(text);
	len = (long)fread(text, 1, 65535, f);
	fclose(f);
	assert_true(len > 0);
	assert_non_null(strstr(text, "units = si"));
	assert_non_null(strstr(text, "wheel_diameter = 711.2 mm"));
	free(text);
	assert_int_equal(td_preset_load(path, &back, &err), 0);
	assert_int_equal(back.units, TD_UNITS_SI);
	td_editor_init(&ed, &back, path, 0);
	td_row_format(&ed.d, TD_P_WHEEL_DIAMETER, num);
	assert_string_equal(num, "711.2");
	assert_false(td_editor_modified(&ed));
	td_editor_free(&ed);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_le_keys),
		cmocka_unit_test(test_le_wide),
		cmocka_unit_test(test_le_full),
		cmocka_unit_test(test_undo_stack),
		cmocka_unit_test(test_undo_many),
		cmocka_unit_test(test_keytable),
		cmocka_unit_test(test_edit_commit),
		cmocka_unit_test(test_edit_invalid),
		cmocka_unit_test(test_valves_and_undo),
		cmocka_unit_test(test_undo_ten_thousand),
		cmocka_unit_test(test_quit),
		cmocka_unit_test(test_help),
		cmocka_unit_test_setup_teardown(test_save, setup_tmp, teardown_tmp),
		cmocka_unit_test_setup_teardown(test_save_builtin, setup_tmp, teardown_tmp),
		cmocka_unit_test_setup_teardown(test_open, setup_tmp, teardown_tmp),
		cmocka_unit_test(test_limits),
		cmocka_unit_test(test_sens_panel),
		cmocka_unit_test(test_goal),
		cmocka_unit_test(test_reference),
		cmocka_unit_test_setup_teardown(test_report, setup_tmp, teardown_tmp),
		cmocka_unit_test_setup_teardown(test_recovery, setup_tmp, teardown_tmp),
		cmocka_unit_test(test_plot_panel),
		cmocka_unit_test_setup_teardown(test_units, setup_tmp, teardown_tmp),
	};
	return cmocka_run_group_tests_name("truckdyn editor", tests, NULL, NULL);
}
