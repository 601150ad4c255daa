/* Setting up an optimisation problem: the objective, the inputs that
 * vary and the requirements, from their text (td_optimize.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "td_args.h"
#include "td_error.h"
#include "td_num.h"
#include "td_optimize.h"
#include "td_report.h"

void
td_opt_problem_init(struct td_opt_problem *p)
{
	memset(p, 0, sizeof(*p));
	p->obj.kind = TD_OPT_RESULT;
	p->obj.id = TD_RF_HUNTING_MPH;
	p->obj.sense = TD_OPT_MAX;
}

/* The numeric result named name[0..len), US or SI name, or -1. */
static int
numeric_field(const char *name, size_t len)
{
	for (int i = 0; i < TD_NRFIELD; i++) {
		const struct td_rfield_info *f = &td_rfields[i];
		if (f->is_text)
			continue;
		if ((strlen(f->name) == len && memcmp(f->name, name, len) == 0) ||
		    (strlen(f->si_name) == len && memcmp(f->si_name, name, len) == 0))
			return i;
	}
	return -1;
}

static void
result_names(char *buf, size_t size)
{
	size_t n = 0;

	buf[0] = '\0';
	for (int i = 0; i < TD_NRFIELD && n < size; i++)
		if (!td_rfields[i].is_text)
			n += (size_t)snprintf(buf + n, size - n, "%s%s", n ? ", " : "",
			    td_rfields[i].name);
}

int
td_opt_parse_objective(const char *arg, struct td_opt_objective *o,
    char *msg, size_t size)
{
	const char *eq = strchr(arg, '=');
	size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
	int id;

	/* an input, the optional ones too (td_opt_check asks that one of
	 * those be varied) */
	if ((id = td_input_findn(arg, len)) >= 0) {
		o->kind = TD_OPT_INPUT;
		o->id = id;
		o->sense = TD_OPT_MIN;
	} else if ((id = numeric_field(arg, len)) >= 0) {
		o->kind = TD_OPT_RESULT;
		o->id = id;
		o->sense = TD_OPT_MAX;
	} else {
		char names[512], key[64];
		const char *near;
		result_names(names, sizeof(names));
		snprintf(key, sizeof(key), "%.*s", (int)(len < 60 ? len : 60), arg);
		near = td_param_suggest(key);
		snprintf(msg, size, "--optimize: unknown objective '%s'%s%s%s (use a "
		    "result, %s, or an input key)", key, near ? " (did you mean " : "",
		    near ? near : "", near ? "?)" : "", names);
		return TD_ST_USAGE;
	}
	if (!eq)
		return 0;
	if (strcmp(eq + 1, "max") == 0) {
		o->sense = TD_OPT_MAX;
	} else if (strcmp(eq + 1, "min") == 0) {
		o->sense = TD_OPT_MIN;
	} else {
		snprintf(msg, size, "--optimize: '%.40s' after '%.*s=' is not max or "
		    "min", eq + 1, (int)(len < 60 ? len : 60), arg);
		return TD_ST_USAGE;
	}
	return 0;
}

int
td_opt_can_vary(int id)
{
	/* the side bearers' inputs give the yaw values (Eq. 21-22) that the
	 * optimiser varies directly */
	return id >= 0 && id < TD_NINPUT && id != TD_P_SIDEBEARER_STIFFNESS &&
	    id != TD_P_SIDEBEARER_DAMPING && id != TD_P_SIDEBEARER_SPACING;
}

int
td_opt_parse_vary(const char *arg, enum td_units bare, struct td_opt_var *v,
    char *msg, size_t size)
{
	const char *eq = strchr(arg, '=');
	char why[512], lo[TD_ARG_END], hi[TD_ARG_END];
	int id, rc;

	if (!eq || eq == arg || !strchr(eq + 1, ':')) {
		snprintf(msg, size, "--vary expects KEY=LO:HI, got '%.80s'", arg);
		return TD_ST_USAGE;
	}
	id = td_input_findn(arg, (size_t)(eq - arg));
	if (id < 0) {
		td_unknown_key_msg("--vary: ", arg, (size_t)(eq - arg), msg, size);
		return TD_ST_USAGE;
	}
	if (!td_opt_can_vary(id)) {
		snprintf(msg, size, "--vary: '%s' is a side-bearer input: vary "
		    "yaw_spring_rate or yaw_damping (Eq. 21-22) instead",
		    td_params[id].key);
		return TD_ST_USAGE;
	}
	v->id = id;
	if ((rc = td_arg_range_ends(eq + 1, strlen(eq + 1), lo, hi, why,
	    sizeof(why))) != 0) {
		char a[128], w2[512];
		td_safe_text(a, sizeof(a), arg, strlen(arg), 80);
		/* a unit of the wrong dimension after LO is said first */
		if (rc == -2 && td_param_parse_in(id, lo, strlen(lo), bare, &v->lo,
		    w2, sizeof(w2)) != 0)
			snprintf(msg, size, "--vary: %s", w2);
		else
			snprintf(msg, size, "--vary %s: %s, in '%s'",
			    td_params[id].key, why, a);
		return TD_ST_USAGE;
	}
	/* HI first: a unit after it, of the wrong dimension, is named as
	 * typed */
	if (td_param_parse_in(id, hi, strlen(hi), bare, &v->hi, why,
	    sizeof(why)) != 0) {
		snprintf(msg, size, "--vary: %s", why);
		return TD_ST_USAGE;
	}
	if (td_param_parse_in(id, lo, strlen(lo), bare, &v->lo, why,
	    sizeof(why)) != 0) {
		snprintf(msg, size, "--vary: %s", why);
		return TD_ST_USAGE;
	}
	if (!(v->lo < v->hi)) {
		enum td_dim dim = td_params[id].dim;
		double a = td_to_units(v->lo, dim, bare), b = td_to_units(v->hi,
		    dim, bare);
		td_msg_value(a, b, b, lo);
		td_msg_value(b, a, a, hi);
		snprintf(msg, size, "--vary %s: the lower bound %s %s must be less "
		    "than the upper bound %s %s", td_params[id].key, lo,
		    td_param_unit(id, bare), hi, td_param_unit(id, bare));
		return TD_ST_USAGE;
	}
	return 0;
}

int
td_opt_parse_require(const char *arg, struct td_target *t, char *msg,
    size_t size)
{
	const char *op = strpbrk(arg, "<>=");

	if (!op || op == arg || op[0] == '=' || op[1] != '=') {
		snprintf(msg, size, "--require expects RESULT>=VALUE or "
		    "RESULT<=VALUE, got '%.80s'", arg);
		return TD_ST_USAGE;
	}
	return td_arg_target_opt("--require", arg, t, msg, size);
}

int
td_opt_add_var(struct td_opt_problem *p, const struct td_opt_var *v,
    char *msg, size_t size)
{
	for (int i = 0; i < p->nvar; i++)
		if (p->var[i].id == v->id) {
			p->var[i] = *v;
			return 0;
		}
	if (p->nvar >= TD_NPARAM || !td_opt_can_vary(v->id)) {
		snprintf(msg, size, "--vary: not a design input");
		return TD_ST_USAGE;
	}
	p->var[p->nvar++] = *v;
	return 0;
}

int
td_opt_add_require(struct td_opt_problem *p, const struct td_target *t,
    char *msg, size_t size)
{
	if (p->nreq >= TD_OPT_MAX_REQ) {
		snprintf(msg, size, "--require: at most %d requirements",
		    TD_OPT_MAX_REQ);
		return TD_ST_USAGE;
	}
	p->req[p->nreq++] = *t;
	return 0;
}

void
td_opt_default_var(const struct td_design *d, int id, struct td_opt_var *v)
{
	const struct td_param *prm = &td_params[id];
	double x = td_input_value_in_effect(d, id);

	v->id = id;
	if (prm->kind == TD_INT) {
		v->lo = prm->min;
		v->hi = prm->max;
	} else if (x > 0) {
		v->lo = 0.8 * x;
		v->hi = fmin(1.2 * x, prm->max);
	} else {
		v->lo = 0;
		v->hi = 0.2 * prm->def;
	}
}

int
td_opt_check(const struct td_opt_problem *p, char *msg, size_t size)
{
	const struct td_opt_objective *o = &p->obj;
	char why[512];

	if ((o->kind == TD_OPT_INPUT && (o->id < 0 || o->id >= TD_NINPUT)) ||
	    (o->kind == TD_OPT_RESULT && (o->id < 0 || o->id >= TD_NRFIELD ||
	    td_rfields[o->id].is_text)) ||
	    (o->kind != TD_OPT_INPUT && o->kind != TD_OPT_RESULT) ||
	    (o->sense != TD_OPT_MIN && o->sense != TD_OPT_MAX)) {
		snprintf(msg, size, "the objective is not a numeric result or an "
		    "input");
		return TD_ST_USAGE;
	}
	if (p->nvar < 1 || p->nvar > TD_NPARAM) {
		snprintf(msg, size, "nothing to optimise: vary at least one input "
		    "(KEY=LO:HI)");
		return TD_ST_USAGE;
	}
	if (o->kind == TD_OPT_INPUT && o->id >= TD_NPARAM) {
		int varied = 0;
		for (int i = 0; i < p->nvar; i++)
			varied |= p->var[i].id == o->id;
		if (!varied) {
			snprintf(msg, size, "the objective %s is an optional input: "
			    "vary it too, to optimise it", td_params[o->id].key);
			return TD_ST_USAGE;
		}
	}
	for (int i = 0; i < p->nvar; i++) {
		const struct td_opt_var *v = &p->var[i];
		if (!td_opt_can_vary(v->id)) {
			snprintf(msg, size, "varied input %d is not a design input", i + 1);
			return TD_ST_USAGE;
		}
		for (int j = 0; j < i; j++)
			if (p->var[j].id == v->id) {
				snprintf(msg, size, "%s is varied twice",
				    td_params[v->id].key);
				return TD_ST_USAGE;
			}
		if (td_param_check(v->id, v->lo, why, sizeof(why)) != 0 ||
		    td_param_check(v->id, v->hi, why, sizeof(why)) != 0) {
			snprintf(msg, size, "bound of %s: %s", td_params[v->id].key, why);
			return TD_ST_USAGE;
		}
		if (!(v->lo < v->hi)) {
			snprintf(msg, size, "%s: the lower bound must be less than the "
			    "upper bound", td_params[v->id].key);
			return TD_ST_USAGE;
		}
	}
	if (p->nreq < 0 || p->nreq > TD_OPT_MAX_REQ) {
		snprintf(msg, size, "at most %d requirements", TD_OPT_MAX_REQ);
		return TD_ST_USAGE;
	}
	for (int i = 0; i < p->nreq; i++) {
		const struct td_target *t = &p->req[i];
		if (t->field < 0 || t->field >= TD_NRFIELD ||
		    td_rfields[t->field].is_text ||
		    (t->op != TD_TGT_GE && t->op != TD_TGT_LE) || !isfinite(t->value)) {
			snprintf(msg, size, "requirement %d is not RESULT>=VALUE or "
			    "RESULT<=VALUE", i + 1);
			return TD_ST_USAGE;
		}
	}
	return 0;
}

void
td_opt_objective_text(const struct td_opt_objective *o, enum td_units u,
    char *buf, size_t size)
{
	snprintf(buf, size, "%s=%s", o->kind == TD_OPT_INPUT ?
	    td_params[o->id].key : td_rfield_name(o->id, u),
	    o->sense == TD_OPT_MAX ? "max" : "min");
}
