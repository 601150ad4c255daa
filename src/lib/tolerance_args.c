/* Tolerances: the spec read from the command line (--tolerance,
 * --samples, --seed) and checked, and its words for reports. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_args.h"
#include "td_error.h"
#include "td_num.h"
#include "td_spread.h"
#include "td_tolerance.h"

void
td_tol_init(struct td_tol_spec *s)
{
	memset(s, 0, sizeof(*s));
	s->samples = TD_TOL_SAMPLES_DEFAULT;
	s->seed = TD_TOL_SEED_DEFAULT;
}

int
td_tol_arg(struct td_tol_spec *s, const char *arg, char *msg, size_t size)
{
	const char *eq = strchr(arg, '='), *p, *end;
	struct td_tolerance t;
	size_t len;
	int k;

	if (!eq || eq == arg) {
		snprintf(msg, size, "--tolerance expects KEY=+-PCT or KEY=~PCT, got "
		    "'%.80s'", arg);
		return TD_ST_USAGE;
	}
	t.id = td_input_findn(arg, (size_t)(eq - arg));
	if (t.id < 0) {
		td_unknown_key_msg("--tolerance: ", arg, (size_t)(eq - arg), msg, size);
		return TD_ST_USAGE;
	}
	if (td_params[t.id].kind == TD_INT) {
		snprintf(msg, size, "--tolerance: %s is a count and has no "
		    "tolerance", td_params[t.id].key);
		return TD_ST_USAGE;
	}
	p = eq + 1;
	if (strncmp(p, "+-", 2) == 0 || strncmp(p, "\xc2\xb1", 2) == 0) {
		t.kind = TD_SPREAD_UNIFORM;
		p += 2;
	} else if (strncmp(p, "+/-", 3) == 0) {
		t.kind = TD_SPREAD_UNIFORM;
		p += 3;
	} else if (*p == '~') {
		t.kind = TD_SPREAD_NORMAL;
		p++;
	} else {
		snprintf(msg, size, "--tolerance %s: expected +-PCT (uniform) or ~PCT "
		    "(normal, sigma = PCT), got '%.40s'", td_params[t.id].key, p);
		return TD_ST_USAGE;
	}
	len = strlen(p);
	end = p + len;
	if (len && end[-1] == '%')
		end--;
	while (end > p && end[-1] == ' ')
		end--;
	if (td_num_parse(p, (size_t)(end - p), &t.pct) != TD_NUM_OK ||
	    !(t.pct > 0 && t.pct <= TD_TOL_PCT_MAX)) {
		snprintf(msg, size, "--tolerance %s: PCT must be a number greater "
		    "than 0 and at most %g, got '%.40s'", td_params[t.id].key,
		    TD_TOL_PCT_MAX, p);
		return TD_ST_DATA;
	}
	for (k = 0; k < s->n && s->tol[k].id != t.id; k++)
		;
	s->tol[k] = t;
	if (k == s->n)
		s->n++;
	return 0;
}

/* A whole number from lo to hi. */
static int
whole(const char *arg, const char *opt, long lo, long hi, long *out,
    char *msg, size_t size)
{
	char *end;
	long v;

	errno = 0;
	v = strtol(arg, &end, 10);
	if (*arg < '0' || *arg > '9' || *end || errno || v < lo || v > hi) {
		snprintf(msg, size, "%s must be a whole number from %ld to %ld, got "
		    "'%.40s'", opt, lo, hi, arg);
		return TD_ST_USAGE;
	}
	*out = v;
	return 0;
}

int
td_tol_samples_arg(struct td_tol_spec *s, const char *arg, char *msg,
    size_t size)
{
	return whole(arg, "--samples", 1, TD_TOL_SAMPLES_MAX, &s->samples, msg,
	    size);
}

int
td_tol_work_check(const struct td_tol_spec *s, long ncases, char *msg,
    size_t size)
{
	long long n = ncases > 1 ? ncases : 1;

	if (n * (long long)s->samples <= TD_TOL_WORK_MAX)
		return 0;
	snprintf(msg, size, "--tolerance: %ld cases x %ld samples is %lld "
	    "designs, more than the %lld one study evaluates; use at most "
	    "--samples %lld, or fewer cases", (long)n, s->samples,
	    n * (long long)s->samples, (long long)TD_TOL_WORK_MAX,
	    (long long)TD_TOL_WORK_MAX / n);
	return TD_ST_USAGE;
}

int
td_tol_seed_arg(struct td_tol_spec *s, const char *arg, char *msg, size_t size)
{
	long v;
	int rc = whole(arg, "--seed", 1, 4294967295L, &v, msg, size);

	if (rc == 0)
		s->seed = (unsigned long)v;
	return rc;
}

void
td_tol_describe(const struct td_tolerance *t, char *buf, size_t size)
{
	char num[TD_NUM_BUF];

	td_num_format(t->pct, num);
	snprintf(buf, size, "%s %s%s %% (%s)", td_params[t->id].key,
	    t->kind == TD_SPREAD_UNIFORM ? "±" : "σ ", num,
	    t->kind == TD_SPREAD_UNIFORM ? "uniform" : "normal");
}
