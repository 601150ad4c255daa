/* Helpers of the unit tests of bands, cases and tolerances (included
 * after cmocka.h). */
#ifndef TD_ROBUST_TEST_H
#define TD_ROBUST_TEST_H

#include <stdio.h>
#include <string.h>

#include "td_preset.h"

/* REPORT(buf, call) runs call with f_ a FILE writing into a new buffer
 * buf (free it). */
#define REPORT(buf, call) do { \
	size_t len_; \
	FILE *f_ = open_memstream(&(buf), &len_); \
	assert_non_null(f_); \
	call; \
	fclose(f_); \
} while (0)

/* A preset made of some text and extra, parsed. */
typedef int (*parse_fn)(const char *extra, struct td_design *d,
    struct td_error *err);

/* The preset fails with msg among its messages. */
static inline void
expect_parse_error(parse_fn parse, const char *extra, const char *msg)
{
	struct td_design d;
	struct td_error err;

	assert_int_equal(parse(extra, &d, &err), -1);
	if (!strstr(err.msg, msg))
		fail_msg("expected '%s' in: %s", msg, err.msg);
}

#endif
