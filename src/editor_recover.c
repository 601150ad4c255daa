/* Recovery files, like nano's .save files and vim's swap files: on
 * SIGHUP or SIGTERM with unsaved changes the screen code calls
 * td_editor_write_recovery() once the terminal is restored; the next
 * start on the same preset asks whether to restore them, and the file is
 * removed once the user has answered yes or no.
 *
 * The file lives in td_user_state_dir() and is named after the preset's
 * absolute path: its base name, then a hash of the whole path, so that
 * two presets of one name in different folders do not meet.  It is a
 * preset file itself, readable by td_preset_load. */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "td_editor.h"
#include "td_preset.h"

#define BUILTIN_NAME "built-in.recover"

/* FNV-1a, 64 bits: enough to keep the paths of one user apart. */
static uint64_t
hash(const char *s)
{
	uint64_t h = 0xcbf29ce484222325u;

	for (; *s; s++) {
		h ^= (unsigned char)*s;
		h *= 0x100000001b3u;
	}
	return h;
}

/* The absolute form of a path, resolved when the file exists. */
static int
absolute(const char *path, char *buf, size_t size)
{
	char cwd[TD_PATH_MAX], *real = realpath(path, NULL);
	int n;

	if (real) {
		n = snprintf(buf, size, "%s", real);
		free(real);
	} else if (path[0] == '/') {
		n = snprintf(buf, size, "%s", path);
	} else if (getcwd(cwd, sizeof(cwd))) {
		n = snprintf(buf, size, "%s/%s", cwd, path);
	} else {
		return -1;
	}
	return n < 0 || (size_t)n >= size ? -1 : 0;
}

int
td_recovery_path(const char *preset, char *buf, size_t size)
{
	char dir[TD_PATH_MAX], abs[TD_PATH_MAX];
	const char *base;
	int n;

	if (td_user_state_dir(dir, sizeof(dir)) != 0)
		return -1;
	if (!preset || !preset[0]) {
		n = snprintf(buf, size, "%s/%s", dir, BUILTIN_NAME);
		return n < 0 || (size_t)n >= size ? -1 : 0;
	}
	if (absolute(preset, abs, sizeof(abs)) != 0)
		return -1;
	base = strrchr(abs, '/');
	base = base ? base + 1 : abs;
	/* A name of at most 100 bytes of the base name keeps it legal. */
	n = snprintf(buf, size, "%s/%.100s-%016llx.recover", dir, base,
	    (unsigned long long)hash(abs));
	return n < 0 || (size_t)n >= size ? -1 : 0;
}

int
td_editor_write_recovery(const struct td_editor *ed, char *where,
    size_t size, struct td_error *err)
{
	char path[TD_PATH_MAX], dir[TD_PATH_MAX], text[20000], stamp[64];
	time_t now = time(NULL);
	struct tm tm;
	int n, m;

	td_error_clear(err);
	if (!td_editor_modified(ed))
		return 0;
	if (td_recovery_path(ed->path[0] ? ed->path : NULL, path,
	    sizeof(path)) != 0 || td_user_state_dir(dir, sizeof(dir)) != 0) {
		td_error_add(err, TD_EX_CANTCREAT, "no folder for a recovery "
		    "file: set XDG_STATE_HOME or HOME");
		return -1;
	}
	if (td_mkdirs(dir) != 0) {
		td_error_add(err, TD_EX_CANTCREAT, "%s: cannot create the "
		    "folder: %s", dir, strerror(errno));
		return -1;
	}
	if (!localtime_r(&now, &tm) ||
	    strftime(stamp, sizeof(stamp), "%Y-%m-%d %H:%M:%S", &tm) == 0)
		snprintf(stamp, sizeof(stamp), "%lld", (long long)now);
	/* The file it stands for goes in a comment unless that would break
	 * the line. */
	n = snprintf(text, sizeof(text), "# truckdyn recovery file, written "
	    "%s: the unsaved changes to %s\n", stamp,
	    !ed->path[0] ? "the built-in design" :
	    strchr(ed->path, '\n') ? "a preset" : ed->path);
	if (n < 0 || (size_t)n >= sizeof(text))
		n = 0;
	m = td_preset_format(&ed->d, text + n, sizeof(text) - (size_t)n);
	if (m < 0) {
		td_error_add(err, TD_EX_SOFTWARE, "%s: preset text too long", path);
		return -1;
	}
	if (td_atomic_write(path, text, (size_t)n + (size_t)m, err) != 0)
		return -1;
	if (where)
		snprintf(where, size, "%s", path);
	return 1;
}

static void
file_date(const char *path, char *buf, size_t size)
{
	struct stat st;
	struct tm tm;

	if (stat(path, &st) != 0 || !localtime_r(&st.st_mtime, &tm) ||
	    strftime(buf, size, "%Y-%m-%d %H:%M", &tm) == 0)
		snprintf(buf, size, "an earlier session");
}

int
td_editor_offer_recovery(struct td_editor *ed)
{
	struct td_error err;
	struct stat st;
	char date[64];

	ed->rec_path[0] = '\0';
	if (td_recovery_path(ed->path[0] ? ed->path : NULL, ed->rec_path,
	    sizeof(ed->rec_path)) != 0 || stat(ed->rec_path, &st) != 0) {
		ed->rec_path[0] = '\0';
		return 0;
	}
	if (td_preset_load(ed->rec_path, &ed->rec_design, &err) != 0) {
		size_t n = strcspn(err.msg, "\n");
		td_editor_msg(ed, 1, "A recovery file does not load and is kept: "
		    "%.*s", (int)n, err.msg);
		ed->rec_path[0] = '\0';
		return 0;
	}
	file_date(ed->rec_path, date, sizeof(date));
	ed->mode = TD_ED_ASK;
	ed->ask = TD_ASK_RESTORE;
	snprintf(ed->ask_path, sizeof(ed->ask_path), "%s", ed->rec_path);
	snprintf(ed->ask_text, sizeof(ed->ask_text),
	    "Restore unsaved changes from %s? (y)es (n)o", date);
	return 1;
}

int
td_editor_key_restore(struct td_editor *ed, enum td_action a)
{
	char date[64];

	if (a != TD_A_YES && a != TD_A_NO && a != TD_A_CANCEL)
		return 0;
	ed->mode = TD_ED_TABLE;
	file_date(ed->rec_path, date, sizeof(date));
	if (a == TD_A_CANCEL) {
		td_editor_msg(ed, 0, "Recovery file kept for the next start: %s",
		    ed->rec_path);
		return TD_F_HANDLED | TD_F_REDRAW;
	}
	if (a == TD_A_YES) {
		/* The recovered values, as unsaved changes to the file. */
		ed->d = ed->rec_design;
		td_compute(&ed->d, &ed->r);
		ed->saved_known = 0;
		td_undo_clear(&ed->undo);
		td_editor_msg(ed, 0, "Restored the unsaved changes of %s; "
		    "not saved yet", date);
	} else {
		td_editor_msg(ed, 0, "Discarded the unsaved changes of %s", date);
	}
	if (unlink(ed->rec_path) != 0 && errno != ENOENT)
		td_editor_msg(ed, 1, "%s: cannot remove the recovery file: %s",
		    ed->rec_path, strerror(errno));
	ed->rec_path[0] = '\0';
	return TD_F_HANDLED | TD_F_REDRAW;
}
