/* The presets shipped with truckdyn, built into the binary, so that
 * every preset name works from any folder, installed or not.
 *
 * A PRESET argument of "built-in" names the built-in Table 1 design; a
 * shipped preset's name that no file on disk answers resolves to the
 * copy inside the binary, written "built-in:NAME" where a path would
 * stand (td_preset_resolve), and td_preset_load reads it from there. */
#ifndef TD_BUILTIN_H
#define TD_BUILTIN_H

#include <stddef.h>

struct td_embedded {
	const char *name;  /* "lightweight" */
	const char *text;  /* the file, byte for byte */
	size_t len;
};

/* Generated at build time from the files of presets/ (src/embed.sh). */
extern const struct td_embedded td_embedded[];
extern const int td_nembedded;

#define TD_BUILTIN_NAME "built-in"

/* The embedded preset of that name ("lightweight" or
 * "lightweight.truck"), or NULL. */
const struct td_embedded *td_embedded_find(const char *name);
/* Non-zero for "built-in" and "built-in:NAME": a design that is not a
 * file on disk, which a save must ask a path for. */
int td_is_builtin_source(const char *path);

#endif
