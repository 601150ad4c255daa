/* Fuzz target: designs drawn across the whole allowed range.  Each input
 * takes two bytes (a position in its range, on a logarithmic scale) and
 * one bit that asks for 0 where 0 is allowed, then the optional inputs
 * likewise (when the input is long enough); the results, modes,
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
	/* the optional inputs, when the input is long enough: two bytes of
	 * position each, then a byte of presence bits and zero bits */
	if (size >= 2 * TD_NPARAM + 3 + 2 * TD_NOPT + 1) {
		const uint8_t *o = data + 2 * TD_NPARAM + 3;
		double u[TD_NOPT];
		int zero[TD_NOPT];
		for (int k = 0; k < TD_NOPT; k++) {
			unsigned raw = (unsigned)o[2 * k] << 8 | o[2 * k + 1];
			int bits = o[2 * TD_NOPT];
			u[k] = (bits >> k) & 1 ? raw / 65535.0 : -1;
			zero[k] = (bits >> (k + 4)) & 1;
		}
		finite_optionals(&d, u, zero);
	}
	if (finite_check(&d, 1, why, sizeof(why)) != 0) {
		fprintf(stderr, "fuzz_design: %s\n", why);
		abort();
	}
	return 0;
}
