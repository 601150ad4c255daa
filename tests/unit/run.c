/* main() of a unit-test program: the tests the topic files registered
 * (unit.h), in the order of the files' names, run as one cmocka group. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "unit.h"

static struct unit_group *groups;

void
unit_register(struct unit_group *g)
{
	struct unit_group **at = &groups;

	while (*at && strcmp((*at)->file, g->file) < 0)
		at = &(*at)->next;
	g->next = *at;
	*at = g;
}

int
main(void)
{
	struct CMUnitTest *all;
	size_t n = 0, k = 0;
	int rc;

	for (const struct unit_group *g = groups; g; g = g->next)
		n += g->n;
	if (n == 0 || !(all = calloc(n, sizeof(*all)))) {
		fprintf(stderr, "no tests registered, or out of memory\n");
		return 1;
	}
	for (const struct unit_group *g = groups; g; g = g->next)
		for (size_t i = 0; i < g->n; i++)
			all[k++] = g->tests[i];
	rc = _cmocka_run_group_tests(UNIT_NAME, all, n, NULL, NULL);
	free(all);
	return rc;
}
