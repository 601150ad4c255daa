/* The unit-test programs: each topic file ends with UNIT_TESTS(tests),
 * which registers its cmocka tests before main() runs.  main() (run.c)
 * runs the tests of all files as one group, the files in the order of
 * their names (hence the number in front), so that a new topic is one
 * new file and its tests run in a known order. */
#ifndef TD_UNIT_H
#define TD_UNIT_H

#include <stddef.h>

struct CMUnitTest;

struct unit_group {
	const char *file;
	const struct CMUnitTest *tests;
	size_t n;
	struct unit_group *next;
};

void unit_register(struct unit_group *g);

#define UNIT_TESTS(array) \
	static struct unit_group unit_group_ = { __FILE__, array, \
		sizeof(array) / sizeof((array)[0]), NULL }; \
	__attribute__((constructor)) static void \
	unit_register_(void) \
	{ \
		unit_register(&unit_group_); \
	}

#endif
