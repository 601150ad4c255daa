/* The editor's file actions: open (the preset picker), save, save as,
 * the questions before overwriting or quitting, what follows them, and
 * the Markdown report. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "td_editor.h"
#include "td_error.h"
#include "td_preset.h"
#include "td_report.h"

#define MAX_PICKS 256

void
td_file_id_read(const char *path, struct td_file_id *id)
{
	struct stat st;

	memset(id, 0, sizeof(*id));
	if (stat(path, &st) != 0)
		return;
	id->known = 1;
	id->dev = st.st_dev;
	id->ino = st.st_ino;
	id->size = st.st_size;
	id->mtime = st.st_mtim;
}

int
td_file_id_changed(const char *path, const struct td_file_id *id)
{
	struct td_file_id now;

	td_file_id_read(path, &now);
	if (!now.known)
		return 0; /* gone: nothing to overwrite */
	if (!id->known)
		return 1; /* appeared since */
	return now.dev != id->dev || now.ino != id->ino ||
	    now.size != id->size || now.mtime.tv_sec != id->mtime.tv_sec ||
	    now.mtime.tv_nsec != id->mtime.tv_nsec;
}

/* The first line of a library error, for the one-line message. */
static void
error_msg(struct td_editor *ed, const struct td_error *err)
{
	size_t n = strcspn(err->msg, "\n");

	if (err->count > 1)
		td_editor_msg(ed, 1, "%.*s (and %d more problems)", (int)n,
		    err->msg, err->count - 1);
	else
		td_editor_msg(ed, 1, "%.*s", (int)n, err->msg);
}

static void
ask(struct td_editor *ed, enum td_ask_kind kind, const char *path)
{
	ed->mode = TD_ED_ASK;
	ed->ask = kind;
	snprintf(ed->ask_path, sizeof(ed->ask_path), "%s", path);
	switch (kind) {
	case TD_ASK_SAVE_CHANGES:
		snprintf(ed->ask_text, sizeof(ed->ask_text),
		    "Save changes to %s? (y)es (n)o (c)ancel", path);
		break;
	case TD_ASK_OVERWRITE:
		snprintf(ed->ask_text, sizeof(ed->ask_text),
		    "%s %s; overwrite it? (y)es (n)o", path,
		    strcmp(path, ed->path) == 0 ?
		    "changed on disk since it was read" : "exists");
		break;
	case TD_ASK_RESTORE: /* asked by td_editor_offer_recovery */
		break;
	}
}

static void
apply_open(struct td_editor *ed)
{
	ed->d = ed->pend_design;
	ed->saved = ed->d;
	ed->saved_known = 1;
	td_compute(&ed->d, &ed->r);
	memcpy(ed->path, ed->pend_path, sizeof(ed->path));
	ed->fid = ed->pend_fid;
	td_undo_clear(&ed->undo);
	ed->row = ed->top = 0;
	ed->mode = TD_ED_TABLE;
	ed->pending = TD_PEND_NONE;
	td_editor_close_picker(ed);
	td_editor_msg(ed, 0, "Opened %s", ed->path);
}

/* After a save or a "no": carry on with what was asked for. */
static void
run_pending(struct td_editor *ed)
{
	enum td_pending p = ed->pending;

	ed->pending = TD_PEND_NONE;
	ed->mode = TD_ED_TABLE;
	if (p == TD_PEND_QUIT)
		ed->quit = 1;
	else if (p == TD_PEND_OPEN) {
		ed->pending = p;
		apply_open(ed);
	}
}

static int
do_save(struct td_editor *ed, const char *target)
{
	char path[TD_PATH_MAX], udir[TD_PATH_MAX];
	struct td_error err;

	snprintf(path, sizeof(path), "%s", target);
	ed->mode = TD_ED_TABLE;
	/* The user's preset folder is created on first use. */
	if (td_user_preset_dir(udir, sizeof(udir)) == 0) {
		size_t ul = strlen(udir);
		if (strncmp(path, udir, ul) == 0 && path[ul] == '/' &&
		    !strchr(path + ul + 1, '/') && td_mkdirs(udir) != 0) {
			td_editor_msg(ed, 1, "%s: cannot create the folder",
			    udir);
			ed->pending = TD_PEND_NONE;
			return -1;
		}
	}
	if (td_preset_save(path, &ed->d, &err) != 0) {
		error_msg(ed, &err);
		ed->pending = TD_PEND_NONE;
		return -1;
	}
	memcpy(ed->path, path, sizeof(ed->path));
	td_file_id_read(path, &ed->fid);
	ed->saved = ed->d;
	ed->saved_known = 1;
	td_editor_msg(ed, 0, "Saved %s", path);
	run_pending(ed);
	return 0;
}

/* Saves, asking first when that would overwrite something unexpected. */
static void
try_save(struct td_editor *ed, const char *path)
{
	struct td_file_id none = { 0 };
	const struct td_file_id *known = strcmp(path, ed->path) == 0 ?
	    &ed->fid : &none;

	if (td_file_id_changed(path, known))
		ask(ed, TD_ASK_OVERWRITE, path);
	else
		do_save(ed, path);
}

void
td_editor_save(struct td_editor *ed)
{
	if (!ed->path[0]) {
		td_editor_save_as(ed);
		td_editor_msg(ed, 0, "The built-in design has no file yet: "
		    "type a path");
		return;
	}
	try_save(ed, ed->path);
}

void
td_editor_save_as(struct td_editor *ed)
{
	char def[TD_PATH_MAX * 2];
	const char *base = strrchr(ed->path, '/');

	base = base ? base + 1 : ed->path;
	if (td_user_preset_dir(def, TD_PATH_MAX) == 0) {
		size_t l = strlen(def);
		snprintf(def + l, sizeof(def) - l, "/%s", base);
	} else {
		snprintf(def, sizeof(def), "%s", ed->path);
	}
	ed->mode = TD_ED_PROMPT;
	ed->prompt_kind = TD_PROMPT_SAVE_AS;
	ed->prompt_label = "Save as: ";
	ed->prompt_first = 0;
	td_le_set(&ed->prompt, def);
	ed->msg[0] = '\0';
	ed->msg_error = 0;
}

int
td_editor_key_prompt(struct td_editor *ed, enum td_action a, int key)
{
	char path[TD_PATH_MAX];
	int n;

	switch (a) {
	case TD_A_CANCEL:
		ed->mode = TD_ED_TABLE;
		ed->pending = TD_PEND_NONE;
		td_editor_msg(ed, 0, "Not saved");
		return TD_F_HANDLED | TD_F_REDRAW;
	case TD_A_COMMIT:
		n = td_le_text(&ed->prompt, path, sizeof(path));
		if (n <= 0 || path[n - 1] == '/') {
			td_editor_msg(ed, 1, n < 0 ? "the path is too long" :
			    "type a file name to save to");
			return TD_F_HANDLED | TD_F_REDRAW;
		}
		try_save(ed, path);
		return TD_F_HANDLED | TD_F_REDRAW;
	default:
		n = td_editor_field_key(&ed->prompt, a, key);
		return n < 0 ? 0 : TD_F_HANDLED | TD_F_REDRAW;
	}
}

void
td_editor_quit(struct td_editor *ed)
{
	if (!td_editor_modified(ed)) {
		ed->quit = 1;
		return;
	}
	ed->pending = TD_PEND_QUIT;
	ask(ed, TD_ASK_SAVE_CHANGES, td_editor_filename(ed));
}

int
td_editor_key_ask(struct td_editor *ed, enum td_action a)
{
	switch (a) {
	case TD_A_YES:
		if (ed->ask == TD_ASK_OVERWRITE) {
			char path[TD_PATH_MAX];
			memcpy(path, ed->ask_path, sizeof(path));
			do_save(ed, path);
		} else {
			ed->mode = TD_ED_TABLE;
			td_editor_save(ed);
		}
		break;
	case TD_A_NO:
		if (ed->ask == TD_ASK_SAVE_CHANGES) {
			run_pending(ed);
			break;
		}
		/* FALLTHROUGH */
	case TD_A_CANCEL:
		ed->mode = TD_ED_TABLE;
		td_editor_msg(ed, 0, ed->ask == TD_ASK_OVERWRITE ? "Not saved" :
		    ed->pending == TD_PEND_QUIT ? "Not quitting" : "Cancelled");
		ed->pending = TD_PEND_NONE;
		td_editor_close_picker(ed);
		break;
	default:
		return 0;
	}
	return TD_F_HANDLED | TD_F_REDRAW;
}

static int
cmp_pick(const void *a, const void *b)
{
	return strcmp(((const struct td_pick *)a)->path,
	    ((const struct td_pick *)b)->path);
}

static void
scan_dir(struct td_editor *ed, const char *dir)
{
	DIR *dp = opendir(dir);
	struct dirent *e;
	int first = ed->npicks;

	if (!dp)
		return;
	while ((e = readdir(dp)) && ed->npicks < MAX_PICKS) {
		struct td_pick *p = &ed->picks[ed->npicks];
		struct td_design d;
		struct td_error err;
		size_t l = strlen(e->d_name), sl = strlen(TD_PRESET_SUFFIX);
		if (e->d_name[0] == '.' || l <= sl ||
		    strcmp(e->d_name + l - sl, TD_PRESET_SUFFIX) != 0)
			continue;
		if ((size_t)snprintf(p->path, sizeof(p->path), "%s/%s", dir,
		    e->d_name) >= sizeof(p->path))
			continue;
		if (td_preset_load(p->path, &d, &err) == 0) {
			p->bad = 0;
			memcpy(p->name, d.name, sizeof(p->name));
			memcpy(p->description, d.description,
			    sizeof(p->description));
		} else {
			size_t n = strcspn(err.msg, "\n");
			p->bad = 1;
			p->name[0] = '\0';
			snprintf(p->description, sizeof(p->description),
			    "(does not load: %.*s)", (int)n, err.msg);
		}
		ed->npicks++;
	}
	closedir(dp);
	qsort(ed->picks + first, (size_t)(ed->npicks - first),
	    sizeof(*ed->picks), cmp_pick);
}

void
td_editor_close_picker(struct td_editor *ed)
{
	free(ed->picks);
	ed->picks = NULL;
	ed->npicks = ed->pick_sel = ed->pick_top = 0;
}

void
td_editor_open(struct td_editor *ed)
{
	char dirs[3][TD_PATH_MAX];
	int nd = td_preset_dirs(dirs, 3);

	td_editor_close_picker(ed);
	ed->picks = calloc(MAX_PICKS, sizeof(*ed->picks));
	if (!ed->picks) {
		td_editor_msg(ed, 1, "out of memory");
		return;
	}
	for (int i = 0; i < nd; i++) {
		/* The same folder reached twice (an installed tree run from
		 * its own share folder) is listed once. */
		int dup = 0;
		struct stat a, b;
		for (int j = 0; j < i && !dup; j++)
			dup = stat(dirs[i], &a) == 0 && stat(dirs[j], &b) == 0 &&
			    a.st_dev == b.st_dev && a.st_ino == b.st_ino;
		if (!dup)
			scan_dir(ed, dirs[i]);
	}
	td_le_clear(&ed->pick_path);
	ed->pick_first = 0;
	ed->mode = TD_ED_PICKER;
	td_editor_msg(ed, 0, ed->npicks ? "Choose a preset, or type a path" :
	    "No presets found: type a path");
}

static void
open_path(struct td_editor *ed, const char *path)
{
	struct td_error err;

	/* Read into the side so that a bad file changes nothing. */
	if (td_preset_load(path, &ed->pend_design, &err) != 0) {
		error_msg(ed, &err);
		return;
	}
	snprintf(ed->pend_path, sizeof(ed->pend_path), "%s", path);
	td_file_id_read(ed->pend_path, &ed->pend_fid);
	ed->pending = TD_PEND_OPEN;
	if (td_editor_modified(ed))
		ask(ed, TD_ASK_SAVE_CHANGES, td_editor_filename(ed));
	else
		apply_open(ed);
}

int
td_editor_pick_select(struct td_editor *ed, int i)
{
	if (ed->mode != TD_ED_PICKER || i < 0 || i >= ed->npicks)
		return 0;
	ed->pick_sel = i;
	return TD_F_HANDLED | TD_F_REDRAW;
}

int
td_editor_key_picker(struct td_editor *ed, enum td_action a, int key)
{
	char path[TD_PATH_MAX];
	int page = ed->page > 1 ? ed->page - 1 : 1, n;

	switch (a) {
	case TD_A_UP:
	case TD_A_DOWN:
	case TD_A_PGUP:
	case TD_A_PGDN:
		n = ed->pick_sel + (a == TD_A_UP ? -1 : a == TD_A_DOWN ? 1 :
		    a == TD_A_PGUP ? -page : page);
		if (n >= ed->npicks)
			n = ed->npicks - 1;
		ed->pick_sel = n < 0 ? 0 : n;
		break;
	case TD_A_CLOSE:
		ed->mode = TD_ED_TABLE;
		ed->msg[0] = '\0';
		ed->msg_error = 0;
		td_editor_close_picker(ed);
		break;
	case TD_A_PICK_OPEN:
		n = td_le_text(&ed->pick_path, path, sizeof(path));
		if (n < 0) {
			td_editor_msg(ed, 1, "the path is too long");
		} else if (n > 0) {
			open_path(ed, path);
		} else if (ed->npicks > 0) {
			memcpy(path, ed->picks[ed->pick_sel].path, sizeof(path));
			open_path(ed, path);
		} else {
			td_editor_msg(ed, 1, "type the path of a preset to open");
		}
		break;
	default:
		if (td_editor_field_key(&ed->pick_path, a, key) < 0)
			return 0;
		break;
	}
	return TD_F_HANDLED | TD_F_REDRAW;
}

int
td_editor_report_path(const struct td_editor *ed, char *buf, size_t size)
{
	size_t pl = strlen(ed->path), sl = strlen(TD_PRESET_SUFFIX);
	int n;

	if (!ed->path[0]) {
		char cwd[TD_PATH_MAX];
		if (!getcwd(cwd, sizeof(cwd)))
			n = snprintf(buf, size, "truckdyn-report.md");
		else
			n = snprintf(buf, size, "%s%struckdyn-report.md", cwd,
			    strcmp(cwd, "/") == 0 ? "" : "/");
	} else if (pl > sl && strcmp(ed->path + pl - sl, TD_PRESET_SUFFIX) == 0) {
		n = snprintf(buf, size, "%.*s.md", (int)(pl - sl), ed->path);
	} else {
		n = snprintf(buf, size, "%s.md", ed->path);
	}
	return n < 0 || (size_t)n >= size ? -1 : 0;
}

/* w: the report of the committed design, written as a whole or not at
 * all, like a preset. */
void
td_editor_report(struct td_editor *ed)
{
	char path[TD_PATH_MAX];
	struct td_error err;
	char *buf = NULL;
	size_t len = 0;
	FILE *f;

	if (td_editor_report_path(ed, path, sizeof(path)) != 0) {
		td_editor_msg(ed, 1, "the report's path is too long");
		return;
	}
	if (!(f = open_memstream(&buf, &len))) {
		td_editor_msg(ed, 1, "out of memory: no report written");
		return;
	}
	td_report_markdown(f, &ed->d, &ed->r, td_editor_filename(ed));
	if (fclose(f) != 0 || !buf) {
		free(buf);
		td_editor_msg(ed, 1, "out of memory: no report written");
		return;
	}
	if (td_atomic_write(path, buf, len, &err) != 0)
		error_msg(ed, &err);
	else
		td_editor_msg(ed, 0, "Report written to %s", path);
	free(buf);
}
