/* Unit tests of the editor without a terminal: the undo stack. */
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

#include "helpers.h"
#include "unit.h"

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

static const struct CMUnitTest tests[] = {
	cmocka_unit_test(test_undo_stack),
	cmocka_unit_test(test_undo_many),
};
UNIT_TESTS(tests)
