/* Fuzz target: designs drawn across the whole allowed range.  Each input
 * takes two bytes (a position in its range, on a logarithmic scale) and
 * one bit that asks for 0 where 0 is allowed; the results, modes,
 * sensitivity table and reports of every valid design must be finite
 * (tests/unit/finite_check.h). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "../unit/finite_check.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct td_design d;
	char why[256];

	if (size < 2 * TD_NPARAM + 3)
		return 0;
	td_design_default(&d);
	for (int i = 0; i < TD_NPARAM; i++) {
		unsigned raw = (unsigned)data[2 * i] << 8 | data[2 * i + 1];
		int zero = (data[2 * TD_NPARAM + i / 8] >> (i % 8)) & 1;
		d.v[i] = finite_value(i, raw / 65535.0, zero);
	}
	if (finite_check(&d, 1, why, sizeof(why)) != 0) {
		fprintf(stderr, "fuzz_design: %s\n", why);
		abort();
	}
	return 0;
}
