/* Fuzz target: write then read.  Any input the preset reader accepts is
 * written with td_preset_format and read again; the 18 values and the
 * design limits (bit for bit), the name and the description must come
 * back identical, and a second write must give the same text. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "td_error.h"
#include "td_params.h"
#include "td_preset.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* td_preset_save formats into a buffer of this size. */
#define SAVE_TEXT_MAX 16384

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static char text[SAVE_TEXT_MAX], again[SAVE_TEXT_MAX];
	struct td_design a, b;
	struct td_error err;
	int n, m;

	if (size > TD_PRESET_MAX_BYTES ||
	    td_preset_parse((const char *)data, size, "in.truck", &a, &err) != 0)
		return 0;
	n = td_preset_format(&a, text, sizeof(text));
	if (n <= 0 || (size_t)n >= sizeof(text) || strlen(text) != (size_t)n)
		abort(); /* a design that was read could not be saved */
	if (td_preset_parse(text, (size_t)n, "out.truck", &b, &err) != 0)
		abort(); /* what was written does not read back */
	if (memcmp(a.v, b.v, sizeof(a.v)) != 0 ||
	    memcmp(a.lim, b.lim, sizeof(a.lim)) != 0)
		abort();
	if (strcmp(a.name, b.name) != 0 ||
	    strcmp(a.description, b.description) != 0)
		abort();
	m = td_preset_format(&b, again, sizeof(again));
	if (m != n || memcmp(text, again, (size_t)n) != 0)
		abort();
	return 0;
}
