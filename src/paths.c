#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "td_paths.h"

#ifndef TD_PRESET_DIR
#define TD_PRESET_DIR "/usr/local/share/truckdyn/presets"
#endif

static int
xdg_dir(const char *var, const char *fallback, const char *leaf, char *buf,
    size_t size)
{
	const char *base = getenv(var);
	int n;

	if (base && base[0] == '/')
		n = snprintf(buf, size, "%s/truckdyn%s", base, leaf);
	else if ((base = getenv("HOME")) && base[0])
		n = snprintf(buf, size, "%s/%s/truckdyn%s", base, fallback, leaf);
	else
		return -1;
	return (n < 0 || (size_t)n >= size) ? -1 : 0;
}

int
td_user_preset_dir(char *buf, size_t size)
{
	return xdg_dir("XDG_DATA_HOME", ".local/share", "/presets", buf, size);
}

int
td_user_state_dir(char *buf, size_t size)
{
	return xdg_dir("XDG_STATE_HOME", ".local/state", "", buf, size);
}

const char *
td_system_preset_dir(void)
{
	return TD_PRESET_DIR;
}

int
td_preset_dirs(char dirs[][TD_PATH_MAX], int max)
{
	int n = 0;

	if (n < max)
		snprintf(dirs[n++], TD_PATH_MAX, "presets");
	if (n < max && td_user_preset_dir(dirs[n], TD_PATH_MAX) == 0)
		n++;
	if (n < max)
		snprintf(dirs[n++], TD_PATH_MAX, "%s", TD_PRESET_DIR);
	return n;
}

static int
is_file(const char *p)
{
	struct stat st;
	return stat(p, &st) == 0 && !S_ISDIR(st.st_mode);
}

int
td_preset_resolve(const char *arg, char *out, size_t size, char *why,
    size_t why_size)
{
	char dirs[3][TD_PATH_MAX];
	int nd;
	size_t w = 0;

	/* A path, or anything that exists, is taken as given; a directory
	 * is left for the reader to refuse with a clear message. */
	if (strlen(arg) >= size) {
		snprintf(why, why_size, "path too long (at most %zu bytes)",
		    size - 1);
		return -1;
	}
	if (strchr(arg, '/') || access(arg, F_OK) == 0) {
		snprintf(out, size, "%s", arg);
		return 0;
	}
	nd = td_preset_dirs(dirs, 3);
	for (int i = 0; i < nd; i++) {
		for (int suffix = 0; suffix < 2; suffix++) {
			int n = snprintf(out, size, "%s/%s%s", dirs[i], arg,
			    suffix ? TD_PRESET_SUFFIX : "");
			if (n > 0 && (size_t)n < size && is_file(out))
				return 0;
		}
	}
	w += (size_t)snprintf(why, why_size,
	    "no such file, and no preset named '%s' in", arg);
	for (int i = 0; i < nd && w < why_size; i++)
		w += (size_t)snprintf(why + w, why_size - w, "%s %s",
		    i ? "," : "", dirs[i]);
	return -1;
}

int
td_mkdirs(const char *path)
{
	char buf[TD_PATH_MAX];
	size_t len = strlen(path);

	if (len == 0 || len >= sizeof(buf)) {
		errno = ENAMETOOLONG;
		return -1;
	}
	memcpy(buf, path, len + 1);
	for (char *p = buf + 1; ; p++) {
		if (*p == '/' || *p == '\0') {
			char c = *p;
			*p = '\0';
			if (mkdir(buf, 0755) != 0 && errno != EEXIST)
				return -1;
			*p = c;
			if (c == '\0')
				break;
		}
	}
	return 0;
}
