/* Where presets live: ./presets, the user's folder and the installed one. */
#ifndef TD_PATHS_H
#define TD_PATHS_H

#include <stddef.h>
#include <sys/types.h>

#define TD_PATH_MAX 4096
#define TD_PRESET_SUFFIX ".truck"

/* $XDG_DATA_HOME/truckdyn/presets, or ~/.local/share/truckdyn/presets.
 * Returns 0, or -1 when neither XDG_DATA_HOME nor HOME is set. */
int td_user_preset_dir(char *buf, size_t size);
/* $XDG_STATE_HOME/truckdyn, or ~/.local/state/truckdyn. */
int td_user_state_dir(char *buf, size_t size);
/* The installed preset folder, fixed at build time. */
const char *td_system_preset_dir(void);

/* The folders searched for a bare preset name, in order: ./presets, the
 * user's folder, the installed folder beside the binary
 * (BINDIR/../share/truckdyn/presets) and the configured one (the last two
 * listed once when they are the same).  Returns how many were written. */
#define TD_PRESET_DIRS_MAX 4
int td_preset_dirs(char dirs[][TD_PATH_MAX], int max);

/* Turns a PRESET argument into a path: "built-in" as it is, a path to an
 * existing file as it is, else NAME or NAME.truck in each preset folder,
 * else "built-in:NAME" for a shipped preset (td_builtin.h).  Returns 0,
 * or -1 with the folders searched, the nearest shipped name and the list
 * of shipped presets in why. */
int td_preset_resolve(const char *arg, char *out, size_t size, char *why,
    size_t why_size);

/* Creates a folder and its parents (mode 0755, or mode).  Returns 0 or
 * -1/errno.  Existing folders keep their mode. */
int td_mkdirs(const char *path);
int td_mkdirs_mode(const char *path, mode_t mode);

#endif
