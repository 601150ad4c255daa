/* Unit tests of the editor without a terminal: recovery files. */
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

static const struct CMUnitTest tests[] = {
	cmocka_unit_test_setup_teardown(test_recovery, setup_tmp, teardown_tmp),
};
UNIT_TESTS(tests)
