#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_args.h"
#include "td_error.h"
#include "td_num.h"

#define TD_SWEEP_MAX_N 1000000000000ULL

void
td_unknown_key_msg(const char *what, const char *key, size_t len, char *msg,
    size_t size)
{
	char k[64];
	const char *hint;

	snprintf(k, sizeof(k), "%.*s", (int)(len < 60 ? len : 60), key);
	hint = td_param_suggest(k);
	if (hint)
		snprintf(msg, size, "%sunknown key '%s'; did you mean '%s'?", what,
		    k, hint);
	else
		snprintf(msg, size, "%sunknown key '%s'", what, k);
}

int
td_arg_set(const char *arg, int *id, double *value, char *msg, size_t size)
{
	return td_arg_set_in(arg, TD_UNITS_US, id, value, msg, size);
}

int
td_arg_set_in(const char *arg, enum td_units bare, int *id, double *value,
    char *msg, size_t size)
{
	const char *eq = strchr(arg, '=');
	char why[400];

	if (!eq || eq == arg) {
		snprintf(msg, size, "--set expects KEY=VALUE, got '%.80s'", arg);
		return TD_EX_USAGE;
	}
	*id = td_input_findn(arg, (size_t)(eq - arg));
	if (*id < 0) {
		td_unknown_key_msg("--set: ", arg, (size_t)(eq - arg), msg, size);
		return TD_EX_USAGE;
	}
	if (td_param_parse_in(*id, eq + 1, strlen(eq + 1), bare, value, why,
	    sizeof(why)) != 0) {
		snprintf(msg, size, "--set %s", why);
		return TD_EX_DATAERR;
	}
	return 0;
}

/* FROM:TO:N of --sweep and --locus; opt names the option in messages,
 * form is the whole expected form. */
static int
parse_range(const char *range, const char *arg, const char *opt,
    const char *form, struct td_sweep *sw, char *msg, size_t size)
{
	const char *c1 = strchr(range, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
	const char *np;
	char *end;

	if (!c2 || strchr(c2 + 1, ':')) {
		snprintf(msg, size, "%s expects %s, got '%.80s'", opt, form, arg);
		return TD_EX_USAGE;
	}
	if (td_num_parse(range, (size_t)(c1 - range), &sw->from) != TD_NUM_OK) {
		snprintf(msg, size, "%s: FROM is not a number in '%.80s'", opt, arg);
		return TD_EX_USAGE;
	}
	if (td_num_parse(c1 + 1, (size_t)(c2 - c1 - 1), &sw->to) != TD_NUM_OK) {
		snprintf(msg, size, "%s: TO is not a number in '%.80s'", opt, arg);
		return TD_EX_USAGE;
	}
	np = c2 + 1;
	errno = 0;
	sw->n = strtoull(np, &end, 10);
	if (*np < '0' || *np > '9' || *end || errno || sw->n < 1 ||
	    sw->n > TD_SWEEP_MAX_N) {
		snprintf(msg, size, "%s: N must be a whole number from 1 to "
		    "%llu in '%.80s'", opt, TD_SWEEP_MAX_N, arg);
		return TD_EX_USAGE;
	}
	if (sw->n == 1 && sw->from != sw->to) {
		snprintf(msg, size, "%s: N = 1 needs FROM equal to TO in '%.80s'",
		    opt, arg);
		return TD_EX_USAGE;
	}
	return 0;
}

int
td_arg_sweep(const char *arg, struct td_sweep *sw, char *msg, size_t size)
{
	const char *eq = strchr(arg, '=');

	if (!eq) {
		snprintf(msg, size, "--sweep expects KEY=FROM:TO:N, got '%.80s'", arg);
		return TD_EX_USAGE;
	}
	sw->id = td_param_findn(arg, (size_t)(eq - arg));
	if (sw->id < 0) {
		td_unknown_key_msg("--sweep: ", arg, (size_t)(eq - arg), msg, size);
		return TD_EX_USAGE;
	}
	return parse_range(eq + 1, arg, "--sweep", "KEY=FROM:TO:N", sw, msg, size);
}

int
td_arg_locus(const char *arg, struct td_sweep *sw, char *msg, size_t size)
{
	int rc = parse_range(arg, arg, "--locus", "FROM:TO:N (speeds in mph)", sw,
	    msg, size);

	sw->id = -1;
	if (rc)
		return rc;
	if (!(sw->from > 0 && sw->to > 0 && sw->from <= TD_LOCUS_MAX_MPH &&
	    sw->to <= TD_LOCUS_MAX_MPH)) {
		snprintf(msg, size, "--locus: speeds must be greater than 0 and at "
		    "most %g mph, got '%.80s'", TD_LOCUS_MAX_MPH, arg);
		return TD_EX_USAGE;
	}
	return 0;
}

double
td_sweep_value(const struct td_sweep *sw, unsigned long long i)
{
	double t, half;

	if (sw->n == 1 || i == 0)
		return sw->from;
	if (i + 1 >= sw->n)
		return sw->to;
	t = (double)i / (double)(sw->n - 1);
	if (isfinite(sw->to - sw->from))
		return sw->from + (sw->to - sw->from) * t;
	/* FROM and TO far apart on both sides of zero: their difference
	 * overflows, half of it does not. */
	half = sw->to / 2 - sw->from / 2;
	return (sw->from + half * t) + half * t;
}
