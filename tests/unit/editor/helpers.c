/* What the editor tests share: a temporary folder as XDG_DATA_HOME,
 * keys typed into the editor, and files written and read back. */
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

char tmpdir[256];

int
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

int
teardown_tmp(void **state)
{
	char cmd[300];

	(void)state;
	snprintf(cmd, sizeof(cmd), "rm -rf '%s'", tmpdir);
	return system(cmd) == 0 ? 0 : -1;
}

void
le_text(const struct td_lineedit *le, char *buf)
{
	assert_true(td_le_text(le, buf, 256) >= 0);
}

int
keys(struct td_editor *ed, const char *s)
{
	int f = 0;

	for (; *s; s++)
		f |= td_editor_key(ed, *s == '\n' ? TD_K_ENTER : (unsigned char)*s);
	return f;
}

void
go_row(struct td_editor *ed, int row)
{
	td_editor_key(ed, TD_K_HOME);
	for (int i = 0; i < row; i++)
		td_editor_key(ed, TD_K_DOWN);
	assert_int_equal(ed->row, row);
}

void
fmt3(double v, char *buf)
{
	snprintf(buf, 32, "%.3f", v);
}

void
write_file(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	assert_int_equal(fclose(f), 0);
}

void
type_path(struct td_editor *ed, const char *p)
{
	for (; *p; p++)
		td_editor_key(ed, (unsigned char)*p);
}

char *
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
