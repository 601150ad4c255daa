/* An optimisation problem made from the texts the command line takes
 * (--optimize OBJECTIVE, --vary, --require), each asserted to read: shared
 * by the optimiser's tests (test_optimize.c) and its honesty tests
 * (lib/75-optimize-effects.c).  The caller includes cmocka.h first. */
#ifndef TD_OPT_PROBLEM_H
#define TD_OPT_PROBLEM_H

#include "td_optimize.h"
#include "td_units.h"

/* obj may be NULL (no objective yet); vary and req end with NULL, or
 * are NULL. */
static void
opt_problem(struct td_opt_problem *p, const char *obj,
    const char *const *vary, const char *const *req)
{
	char msg[512];

	td_opt_problem_init(p);
	if (obj)
		assert_int_equal(td_opt_parse_objective(obj, &p->obj, msg,
		    sizeof(msg)), 0);
	for (; vary && *vary; vary++) {
		struct td_opt_var v;
		assert_int_equal(td_opt_parse_vary(*vary, TD_UNITS_US, &v, msg,
		    sizeof(msg)), 0);
		assert_int_equal(td_opt_add_var(p, &v, msg, sizeof(msg)), 0);
	}
	for (; req && *req; req++) {
		struct td_target t;
		assert_int_equal(td_opt_parse_require(*req, &t, msg, sizeof(msg)), 0);
		assert_int_equal(td_opt_add_require(p, &t, msg, sizeof(msg)), 0);
	}
}

#endif
