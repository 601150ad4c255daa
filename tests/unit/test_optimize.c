/* Unit tests of the optimiser (cmocka): the thesis's design study, the
 * lightest change, an infeasible requirement, a problem with two local
 * optima, random problems against a brute-force grid, rounding, the
 * level-valve count and a truck stable at all speeds. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "td_error.h"
#include "td_optimize.h"
#include "td_report.h"
#include "td_round.h"
#include "opt_problem.h"

static uint64_t rng = 0x2545f4914f6cdd1dULL;

static double
uniform(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}

static struct td_opt_result res; /* large: kept off the stack */

static int
has_active(const struct td_opt_result *r, const char *text)
{
	for (int i = 0; i < r->nactive; i++)
		if (strcmp(r->active[i].text, text) == 0)
			return 1;
	return 0;
}

/* Every constraint of p met by the result, every input within bounds. */
static void
assert_feasible(const struct td_design *base, const struct td_opt_problem *p,
    const struct td_opt_result *r)
{
	struct td_opt_cons c[TD_OPT_MAX_CONS];
	double g[TD_OPT_MAX_CONS];
	struct td_results rr;
	char msg[256];
	int n = td_opt_constraints(base, p, c);

	assert_int_equal(td_design_check(&r->design, msg, sizeof(msg)), 0);
	td_compute(&r->design, &rr);
	assert_int_equal(td_opt_violations(&r->design, &rr, c, n, g), 0);
	for (int i = 0; i < p->nvar; i++) {
		double x = r->design.v[p->var[i].id];
		assert_true(x >= p->var[i].lo && x <= p->var[i].hi);
	}
	for (int i = 0; i < TD_NPARAM; i++) {
		int varied = 0;
		for (int k = 0; k < p->nvar; k++)
			varied |= p->var[k].id == i;
		if (!varied)
			assert_true(r->design.v[i] == base->v[i]);
	}
}

/* ---- the reference cases of the design study ---- */

static void
test_thesis_study(void **state)
{
	static const char *const vary[] = { "truck_weight=11500:12000",
		"lateral_spring_rate=2066:3600", NULL };
	struct td_opt_problem p;
	struct td_design d;
	char text[128];

	(void)state;
	td_design_default(&d);
	opt_problem(&p, "hunting_mph", vary, NULL);
	assert_int_equal(p.obj.sense, TD_OPT_MAX);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_true(res.design.v[TD_P_TRUCK_WEIGHT] == 11500);
	assert_true(res.design.v[TD_P_LATERAL_SPRING_RATE] == 3600);
	assert_int_equal(res.obj_new.kind, TD_OPT_NUMBER);
	assert_true(fabs(res.obj_new.v - 90.238) < 5e-4);
	assert_true(fabs(res.obj_old.v - 67.437) < 5e-4);
	assert_true(has_active(&res, "truck_weight at its lower bound 11500 lb/truck"));
	assert_true(has_active(&res,
	    "lateral_spring_rate at its upper bound 3600 lb/in/truck"));
	assert_int_equal(res.nactive, 2);
	assert_int_equal(res.nchange, 2);
	assert_true(res.change[0].old_value == 12000);
	assert_true(res.change[0].new_value == 11500);
	td_opt_value_text(&p.obj, res.obj_new, TD_UNITS_US, text, sizeof(text));
	assert_string_equal(text, "90.2378 mph");
	assert_feasible(&d, &p, &res);
	/* the same in SI: the words carry the units shown */
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_SI, &res), TD_OPT_OK);
	assert_true(has_active(&res, "truck_weight at its lower bound 5216.31 kg/truck"));
}

static void
test_lightest_change(void **state)
{
	static const char *const vary[] = { "lateral_spring_rate=2066:8000",
		"truck_weight=11500:12000", NULL };
	static const char *const req[] = { "hunting_mph>=90", NULL };
	struct td_opt_problem p;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	opt_problem(&p, "lateral_spring_rate=min", vary, req);
	assert_int_equal(p.obj.kind, TD_OPT_INPUT);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_true(res.design.v[TD_P_TRUCK_WEIGHT] == 11500);
	assert_true(fabs(res.design.v[TD_P_LATERAL_SPRING_RATE] - 3581) <= 1);
	assert_true(fabs(res.change[0].exact - 3581) < 1);
	assert_true(res.results.hunting_mph >= 90);
	assert_true(has_active(&res, "hunting speed at its required minimum 90 mph"));
	assert_true(has_active(&res, "truck_weight at its lower bound 11500 lb/truck"));
	assert_feasible(&d, &p, &res);
	/* one lb/in less breaks the requirement: the optimum is where it is */
	{
		struct td_design e = res.design;
		struct td_results r;
		e.v[TD_P_LATERAL_SPRING_RATE] -= 1;
		td_compute(&e, &r);
		assert_true(r.hunting_mph < 90);
	}
}

static void
test_infeasible_roll(void **state)
{
	static const char *const vary[] = { "lateral_spring_rate=2066:20000",
		NULL };
	static const char *const req[] = { "roll_hz>=0.7", NULL };
	struct td_opt_problem p;
	struct td_design d, e;
	double top = 0;

	(void)state;
	td_design_default(&d);
	assert_true(d.v[TD_P_LEVEL_VALVES] == 3);
	opt_problem(&p, "hunting_mph", vary, req);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res),
	    TD_OPT_INFEASIBLE);
	assert_int_equal(res.nunmet, 1);
	assert_int_equal(res.unmet[0].cons.kind, TD_OPT_C_REQUIRE);
	assert_int_equal(res.unmet[0].cons.field, TD_RF_ROLL_HZ);
	assert_int_equal(res.unmet[0].reached.kind, TD_OPT_NUMBER);
	/* the reachable maximum, against a fine scan of the range */
	e = d;
	for (double k = 2066; k <= 20000; k += 1) {
		double hz, rc;
		e.v[TD_P_LATERAL_SPRING_RATE] = k;
		if (td_roll(&e, &hz, &rc) == TD_ROLL_OK && hz > top)
			top = hz;
	}
	assert_true(fabs(top - 0.636) < 0.001);
	assert_true(res.unmet[0].reached.v <= top);
	assert_true(res.unmet[0].reached.v > top * (1 - 1e-4));
	assert_non_null(strstr(res.msg, "roll_hz >= 0.7 Hz (required) cannot be met"));
	assert_non_null(strstr(res.msg, "reaches roll_hz 0.63"));
}

/* Minimising the roll frequency over the lateral rate: it rises to a
 * peak near 8 800 lb/in and falls again, so each end of the range is a
 * local minimum.  Started at the upper one, the optimiser must find the
 * lower one, which is lower. */
static void
test_two_local_optima(void **state)
{
	static const char *const vary[] = { "lateral_spring_rate=2066:200000",
		NULL };
	struct td_opt_problem p;
	struct td_design d;
	double f_lo, f_hi, f_in, hz, rc;

	(void)state;
	td_design_default(&d);
	d.v[TD_P_LATERAL_SPRING_RATE] = 200000;
	opt_problem(&p, "roll_hz=min", vary, NULL);
	/* the case has the two optima claimed */
	{
		struct td_design e = d;
		e.v[TD_P_LATERAL_SPRING_RATE] = 2066;
		td_roll(&e, &f_lo, &rc);
		e.v[TD_P_LATERAL_SPRING_RATE] = 200000;
		td_roll(&e, &f_hi, &rc);
		e.v[TD_P_LATERAL_SPRING_RATE] = 190000;
		td_roll(&e, &f_in, &rc);
		assert_true(f_in > f_hi); /* a local minimum at the upper end */
		assert_true(f_lo < f_hi); /* the global one at the lower end */
	}
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_true(res.design.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	td_roll(&res.design, &hz, &rc);
	assert_true(fabs(hz - f_lo) < 1e-12);
	assert_true(has_active(&res,
	    "lateral_spring_rate at its lower bound 2066 lb/in/truck"));
}

/* ---- random problems against a brute-force grid ---- */

struct oracle {
	struct td_design d;
	struct td_opt_problem p;
};

static void
random_problem(struct oracle *o, int nvar)
{
	static const struct td_opt_objective objs[] = {
		{ TD_OPT_RESULT, TD_RF_HUNTING_MPH, TD_OPT_MAX },
		{ TD_OPT_RESULT, TD_RF_HUNTING_MPH, TD_OPT_MIN },
		{ TD_OPT_RESULT, TD_RF_ROLL_HZ, TD_OPT_MAX },
		{ TD_OPT_RESULT, TD_RF_ROLL_HZ, TD_OPT_MIN },
		{ TD_OPT_RESULT, TD_RF_VERTICAL_HZ, TD_OPT_MAX },
		{ TD_OPT_RESULT, TD_RF_ROLL_CENTER_IN, TD_OPT_MIN },
		{ TD_OPT_RESULT, TD_RF_ONSET_HZ, TD_OPT_MAX },
		{ TD_OPT_RESULT, TD_RF_HUNTING_MARGIN, TD_OPT_MAX },
		{ TD_OPT_INPUT, 0, TD_OPT_MIN }, /* the first varied input */
	};
	struct td_results r;
	int n = (int)(sizeof(objs) / sizeof(objs[0])), k = (int)(uniform() * n);

	td_design_default(&o->d);
	for (int i = 0; i < TD_NPARAM; i++)
		o->d.v[i] *= exp(log(1.5) * (2 * uniform() - 1));
	o->d.v[TD_P_LEVEL_VALVES] = 2 + (int)(uniform() * 3);
	if (!(o->d.v[TD_P_UNSPRUNG_WEIGHT] < o->d.v[TD_P_TRUCK_WEIGHT]))
		o->d.v[TD_P_UNSPRUNG_WEIGHT] = o->d.v[TD_P_TRUCK_WEIGHT] / 3;
	td_opt_problem_init(&o->p);
	while (o->p.nvar < nvar) {
		int id = (int)(uniform() * TD_NPARAM), dup = 0;
		double x = o->d.v[id];
		for (int i = 0; i < o->p.nvar; i++)
			dup |= o->p.var[i].id == id;
		if (dup || id == TD_P_LEVEL_VALVES)
			continue;
		/* wide boxes (up to x5 either way), where the roll frequency
		 * and the critical speed rise and fall again; the design
		 * anywhere inside */
		struct td_opt_var v = { id, x * exp(-log(5.0) * uniform()),
			x * exp(log(5.0) * uniform()) };
		if (!(v.hi > v.lo * 1.01))
			continue;
		o->d.v[id] = v.lo + (v.hi - v.lo) * uniform();
		o->p.var[o->p.nvar++] = v;
	}
	if (!(o->d.v[TD_P_UNSPRUNG_WEIGHT] < o->d.v[TD_P_TRUCK_WEIGHT]))
		o->d.v[TD_P_UNSPRUNG_WEIGHT] = o->d.v[TD_P_TRUCK_WEIGHT] / 3;
	o->p.obj = objs[k];
	if (k == n - 1)
		o->p.obj.id = o->p.var[0].id;
	o->p.no_bands = uniform() < 0.3;
	td_compute(&o->d, &r);
	/* sometimes a requirement: a little more than the design has */
	if (uniform() < 0.5 && r.hunting_status == TD_HUNT_CRITICAL)
		o->p.req[o->p.nreq++] = (struct td_target){ TD_RF_HUNTING_MPH,
		    TD_TGT_GE, r.hunting_mph * (1 + 0.1 * uniform()) };
}

/* The best value on an n-point grid along each varied input. */
static int
grid_best(const struct oracle *o, int n, struct td_opt_value *best)
{
	struct td_opt_cons c[TD_OPT_MAX_CONS];
	int nc = td_opt_constraints(&o->d, &o->p, c), nv = o->p.nvar, total = 1;
	int found = 0;

	for (int i = 0; i < nv; i++)
		total *= n;
	for (int q = 0; q < total; q++) {
		struct td_design e = o->d;
		struct td_results r;
		struct td_opt_value v;
		double g[TD_OPT_MAX_CONS];
		char msg[256];
		int rest = q;
		for (int i = 0; i < nv; i++) {
			const struct td_opt_var *x = &o->p.var[i];
			e.v[x->id] = x->lo + (x->hi - x->lo) * (rest % n) / (n - 1);
			rest /= n;
		}
		if (td_design_check(&e, msg, sizeof(msg)) != 0)
			continue;
		td_compute(&e, &r);
		if (td_opt_violations(&e, &r, c, nc, g) != 0)
			continue;
		v = td_opt_objective_value(&o->p.obj, &e, &r);
		if (!found || td_opt_better(&o->p.obj, v, *best))
			*best = v;
		found = 1;
	}
	return found;
}

static void
oracle_cases(int nvar, int ncase, int n)
{
	static struct oracle o;
	int feasible = 0;

	for (int c = 0; c < ncase; c++) {
		struct td_opt_value gb;
		random_problem(&o, nvar);
		if (!grid_best(&o, n, &gb)) {
			/* the grid found nothing: the optimiser may find a sliver */
			if (td_optimize(&o.d, &o.p, NULL, TD_UNITS_US, &res) == TD_OPT_OK)
				assert_feasible(&o.d, &o.p, &res);
			continue;
		}
		feasible++;
		assert_int_equal(td_optimize(&o.d, &o.p, NULL, TD_UNITS_US, &res),
		    TD_OPT_OK);
		assert_feasible(&o.d, &o.p, &res);
		if (res.obj_new.kind == TD_OPT_NUMBER && gb.kind == TD_OPT_NUMBER) {
			/* at least the grid's best, less what rounding may give up */
			double tol = 1e-4 * fabs(gb.v) + 1e-12;
			if (o.p.obj.sense == TD_OPT_MAX)
				assert_true(res.obj_new.v >= gb.v - tol);
			else
				assert_true(res.obj_new.v <= gb.v + tol);
		} else {
			assert_false(td_opt_better(&o.p.obj, gb, res.obj_new));
		}
	}
	/* most random problems have an answer: the comparison is real */
	assert_true(feasible >= ncase / 3);
}

static void
test_oracle_two_inputs(void **state)
{
	(void)state;
	oracle_cases(2, 60, 81);
}

static void
test_oracle_three_inputs(void **state)
{
	(void)state;
	oracle_cases(3, 25, 25);
}

/* ---- rounding ---- */

static int
at_least(double v, void *ctx)
{
	return v >= *(const double *)ctx;
}

/* ctx: the lowest and the highest value accepted */
static int
in_window(double v, void *ctx)
{
	const double *w = ctx;
	return v >= w[0] && v <= w[1];
}

static int
always(double v, void *ctx)
{
	(void)v;
	(void)ctx;
	return 1;
}

static void
test_round_fewest(void **state)
{
	double lim = 3580.9, lim2[2] = { 3580.9, 3585 }, out;

	(void)state;
	assert_true(td_round_sig(3580.8997, 4, 0) == 3581);
	assert_true(td_round_sig(3580.8997, 4, -1) == 3580);
	assert_true(td_round_sig(9.996, 3, 0) == 10);
	assert_true(td_round_sig(-0.012345, 2, 0) == -0.012);
	assert_true(td_round_sig(1e-7 * 1.2345, 3, 0) == 1.23e-7);
	assert_true(td_round_sig(0, 3, 0) == 0);
	assert_true(td_round_sig(1000, 1, 0) == 1000);
	/* the neighbour on the safe side when the nearest breaks the test */
	assert_int_equal(td_round_fewest(3580.94, 6, in_window, lim2, &out), 4);
	assert_true(out == 3581);
	lim2[0] = 3580.91;
	lim2[1] = 3580.915;
	assert_int_equal(td_round_fewest(3580.912, 6, in_window, lim2, &out), 6);
	assert_true(out == 3580.91);
	lim2[0] = 3580.9125;
	lim2[1] = 3580.92;
	assert_int_equal(td_round_fewest(3580.912, 6, in_window, lim2, &out), 6);
	assert_true(out == 3580.92);
	assert_int_equal(td_round_fewest(3580.94, 6, at_least, &lim, &out), 1);
	assert_true(out == 4000);
	assert_int_equal(td_round_fewest(0.123456789, 6, always, NULL, &out), 1);
	assert_true(out == 0.1);
	/* nothing short enough: the value itself */
	lim2[0] = 1.0000001;
	lim2[1] = 1.0000002;
	assert_int_equal(td_round_fewest(1.00000015, 6, in_window, lim2, &out), 0);
	assert_true(out == 1.00000015);
	assert_int_equal(td_round_digits(11500), 3);
	assert_int_equal(td_round_digits(1693.9), 5);
}

/* Each rounded input of an optimum is as short as it can be: with the
 * inputs before it rounded and those after it exact (the order they are
 * rounded in), one digit fewer, either way, leaves a bound, breaks a
 * constraint or moves the objective more than 0.01 %. */
static void
test_rounding_minimal(void **state)
{
	static const char *const vary[] = { "lateral_spring_rate=2066:8000",
		"yaw_spring_rate=300000:900000", "truck_yaw_radius=25:35", NULL };
	static const char *const req[] = { "hunting_mph>=85", NULL };
	struct td_opt_problem p;
	struct td_opt_cons c[TD_OPT_MAX_CONS];
	struct td_design d, exact;
	struct td_results r;
	struct td_opt_value target;
	int nc, rounded = 0;

	(void)state;
	td_design_default(&d);
	opt_problem(&p, "lateral_spring_rate=min", vary, req);
	nc = td_opt_constraints(&d, &p, c);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_feasible(&d, &p, &res);
	exact = res.design;
	for (int i = 0; i < res.nchange; i++)
		exact.v[res.change[i].id] = res.change[i].exact;
	td_compute(&exact, &r);
	target = td_opt_objective_value(&p.obj, &exact, &r);
	for (int i = 0; i < res.nchange; i++) {
		const struct td_opt_change *ch = &res.change[i];
		struct td_design e = exact;
		int k = ch->digits;
		for (int j = 0; j < i; j++)
			e.v[res.change[j].id] = res.change[j].new_value;
		if (ch->new_value == ch->old_value || k <= 1)
			continue;
		rounded++;
		assert_true(td_round_digits(ch->new_value) <= k);
		for (int dir = 0; dir < 2; dir++) {
			struct td_opt_value v;
			double g[TD_OPT_MAX_CONS], x = td_round_sig(ch->exact, k - 1, 0);
			if (dir)
				x = td_round_sig(ch->exact, k - 1, x < ch->exact ? 1 : -1);
			e.v[ch->id] = x;
			td_compute(&e, &r);
			v = td_opt_objective_value(&p.obj, &e, &r);
			assert_true(x < p.var[i].lo || x > p.var[i].hi ||
			    td_opt_violations(&e, &r, c, nc, g) > 0 ||
			    fabs(v.v - target.v) > 1e-4 * fabs(target.v));
		}
	}
	assert_true(rounded >= 1);
	/* the objective stays within 0.01 % of the optimum before rounding */
	assert_true(fabs(res.obj_new.v - target.v) <= 1e-4 * fabs(target.v));
}

/* ---- level valves, stability at all speeds, set-up ---- */

static void
test_level_valves(void **state)
{
	static const char *const vary[] = { "level_valves=2:4", NULL };
	static const char *const vary2[] = { "level_valves=2:4",
		"lateral_spring_rate=2066:3600", NULL };
	struct td_opt_problem p;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	/* roll as high as the band allows: four valves give 0.58 Hz */
	opt_problem(&p, "roll_hz", vary, NULL);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_true(res.design.v[TD_P_LEVEL_VALVES] == 4);
	assert_true(has_active(&res, "level_valves at its upper bound 4"));
	/* the count does not move the hunting speed: it stays as it was */
	opt_problem(&p, "hunting_mph", vary, NULL);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_true(res.design.v[TD_P_LEVEL_VALVES] == 3);
	/* with the lateral rate: four valves and 3600 lb/in break the roll
	 * band (0.654 Hz), so the rate stops where roll reaches 0.65 Hz */
	opt_problem(&p, "roll_hz", vary2, NULL);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_true(res.design.v[TD_P_LEVEL_VALVES] == 4);
	assert_true(res.results.roll_hz <= 0.65);
	assert_true(res.results.roll_hz > 0.65 * (1 - 1e-4));
	assert_true(has_active(&res, "roll frequency at its upper band 0.65 Hz"));
	assert_feasible(&d, &p, &res);
	{
		char msg[256];
		struct td_opt_var v;
		assert_int_equal(td_opt_parse_vary("level_valves=2:5", TD_UNITS_US, &v,
		    msg, sizeof(msg)), TD_ST_USAGE);
		assert_int_equal(td_opt_parse_vary("level_valves=2.5:4", TD_UNITS_US,
		    &v, msg, sizeof(msg)), TD_ST_USAGE);
	}
}

/* Lateral damping 20 000 lb-sec/in and yaw damping 2e7 in-lb-sec/rad make
 * the Table 1 truck stable at all speeds. */
static void
test_stable_at_all_speeds(void **state)
{
	static const char *const vary[] = { "lateral_damping=413:20000",
		"yaw_damping=761000:20000000", NULL };
	static const char *const stiff[] = { "yaw_damping=20000000:30000000", NULL };
	static const char *const ge[] = { "hunting_mph>=1000000", NULL };
	static const char *const le[] = { "hunting_mph<=1000", NULL };
	struct td_opt_problem p;
	struct td_design d;
	char text[128];

	(void)state;
	td_design_default(&d);
	opt_problem(&p, "hunting_mph", vary, NULL);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_int_equal(res.results.hunting_status, TD_HUNT_STABLE);
	assert_int_equal(res.obj_new.kind, TD_OPT_UNBOUNDED);
	td_opt_value_text(&p.obj, res.obj_new, TD_UNITS_US, text, sizeof(text));
	assert_string_equal(text, "stable at all speeds");
	p.obj.id = TD_RF_HUNTING_MARGIN;
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_int_equal(res.obj_new.kind, TD_OPT_UNBOUNDED);
	/* stable at all speeds meets any minimum ... */
	d.v[TD_P_LATERAL_DAMPING] = 20000;
	d.v[TD_P_YAW_DAMPING] = 2e7;
	opt_problem(&p, "yaw_damping", stiff, ge);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_int_equal(res.results.hunting_status, TD_HUNT_STABLE);
	assert_true(res.design.v[TD_P_YAW_DAMPING] == 2e7);
	assert_feasible(&d, &p, &res);
	/* ... and breaks any maximum */
	opt_problem(&p, "yaw_damping", stiff, le);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res),
	    TD_OPT_INFEASIBLE);
	assert_int_equal(res.unmet[0].reached.kind, TD_OPT_UNBOUNDED);
	assert_non_null(strstr(res.msg, "reaches hunting_mph stable at all speeds"));
	/* the least yaw damping that reaches 1000 mph: the critical speed
	 * runs away continuously, so it is a design that still hunts */
	d.v[TD_P_YAW_DAMPING] = 761000;
	opt_problem(&p, "yaw_damping", vary, (const char *const[]){ "hunting_mph>=1000",
	    NULL });
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_int_equal(res.results.hunting_status, TD_HUNT_CRITICAL);
	assert_true(res.results.hunting_mph >= 1000);
	assert_true(has_active(&res, "hunting speed at its required minimum 1000 mph"));
	assert_feasible(&d, &p, &res);
}

static void
test_seventeen_inputs(void **state)
{
	struct td_opt_problem p;
	struct td_design d;
	struct td_opt_value best = { TD_OPT_NONE, 0 };
	struct td_opt_cons c[TD_OPT_MAX_CONS];
	int nc;

	(void)state;
	td_design_default(&d);
	td_opt_problem_init(&p);
	for (int i = 0; i < TD_NPARAM; i++)
		if (i != TD_P_LEVEL_VALVES) {
			struct td_opt_var v;
			td_opt_default_var(&d, i, &v);
			assert_true(v.lo < v.hi);
			p.var[p.nvar++] = v;
		}
	assert_int_equal(p.nvar, 17);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_feasible(&d, &p, &res);
	/* no better than 20 000 random designs within the bounds */
	nc = td_opt_constraints(&d, &p, c);
	for (int s = 0; s < 20000; s++) {
		struct td_design e = d;
		struct td_results r;
		double g[TD_OPT_MAX_CONS];
		char msg[256];
		for (int i = 0; i < p.nvar; i++)
			e.v[p.var[i].id] = p.var[i].lo + (p.var[i].hi - p.var[i].lo) *
			    (uniform() < 0.3 ? (uniform() < 0.5 ? 0 : 1) : uniform());
		if (td_design_check(&e, msg, sizeof(msg)) != 0)
			continue;
		td_compute(&e, &r);
		if (td_opt_violations(&e, &r, c, nc, g) == 0) {
			struct td_opt_value v = td_opt_objective_value(&p.obj, &e, &r);
			if (td_opt_better(&p.obj, v, best))
				best = v;
		}
	}
	assert_int_equal(best.kind, TD_OPT_NUMBER);
	assert_true(res.obj_new.v >= best.v * (1 - 1e-4));
}

static void
test_hint_and_invalid(void **state)
{
	static const char *const vary[] = { "truck_weight=11500:12000",
		"lateral_spring_rate=2066:3600", "yaw_spring_rate=400000:600000", NULL };
	static struct td_opt_result first;
	struct td_opt_problem p;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	opt_problem(&p, "hunting_mph", vary, NULL);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &first), TD_OPT_OK);
	/* a small change of the design, solved again from the last answer */
	d.v[TD_P_CAR_WEIGHT] = 72000;
	assert_int_equal(td_optimize(&d, &p, &first, TD_UNITS_US, &res), TD_OPT_OK);
	assert_true(res.obj_new.v < first.obj_new.v);
	assert_true(fabs(res.obj_new.v - first.obj_new.v) < 0.5);
	/* nothing varied; a design that is not valid */
	td_opt_problem_init(&p);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_INVALID);
	assert_non_null(strstr(res.msg, "vary at least one input"));
	opt_problem(&p, "hunting_mph", vary, NULL);
	d.v[TD_P_UNSPRUNG_WEIGHT] = 13000;
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_INVALID);
	assert_non_null(strstr(res.msg, "unsprung_weight"));
}

/* An optional input as the objective: taken when it is varied too (the
 * editor's form offers the primary rates), refused with the reason when
 * it is not; the optimum of the softest lateral primary is its bound. */
static void
test_optional_objective(void **state)
{
	static const char *const vary[] = {
		"primary_lateral_rate=5000:50000", NULL
	};
	static const char *const other[] = { "truck_weight=11000:12000", NULL };
	struct td_opt_problem p;
	struct td_design d;
	char msg[512];

	(void)state;
	td_design_default(&d);
	d.v[TD_P_TRUCK_YAW_RADIUS] = 36;
	td_design_set(&d, TD_P_PRIMARY_LATERAL_RATE, 15000);
	td_design_set(&d, TD_P_PRIMARY_LONGITUDINAL_RATE, 15000);
	opt_problem(&p, "primary_lateral_rate=min", other, NULL);
	assert_true(p.obj.kind == TD_OPT_INPUT &&
	    p.obj.id == TD_P_PRIMARY_LATERAL_RATE && p.obj.sense == TD_OPT_MIN);
	assert_int_equal(td_opt_check(&p, msg, sizeof(msg)), TD_ST_USAGE);
	assert_non_null(strstr(msg, "the objective primary_lateral_rate is an "
	    "optional input: vary it too"));
	opt_problem(&p, "primary_lateral_rate=min", vary, NULL);
	assert_int_equal(td_opt_check(&p, msg, sizeof(msg)), 0);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res),
	    TD_OPT_OK);
	assert_true(res.design.v[TD_P_PRIMARY_LATERAL_RATE] == 5000);
}

static void
test_parse(void **state)
{
	struct td_opt_objective o;
	struct td_opt_var v;
	struct td_target t;
	char msg[512];

	(void)state;
	assert_int_equal(td_opt_parse_objective("hunting_kmh", &o, msg,
	    sizeof(msg)), 0);
	assert_true(o.kind == TD_OPT_RESULT && o.id == TD_RF_HUNTING_MPH &&
	    o.sense == TD_OPT_MAX);
	assert_int_equal(td_opt_parse_objective("truck_weight", &o, msg,
	    sizeof(msg)), 0);
	assert_true(o.kind == TD_OPT_INPUT && o.sense == TD_OPT_MIN);
	assert_int_equal(td_opt_parse_objective("roll_hz=min", &o, msg,
	    sizeof(msg)), 0);
	assert_true(o.sense == TD_OPT_MIN);
	assert_int_equal(td_opt_parse_objective("roll_status", &o, msg,
	    sizeof(msg)), TD_ST_USAGE);
	assert_int_equal(td_opt_parse_objective("truck_weigth=max", &o, msg,
	    sizeof(msg)), TD_ST_USAGE);
	assert_non_null(strstr(msg, "did you mean truck_weight?"));
	assert_int_equal(td_opt_parse_objective("hunting_mph=most", &o, msg,
	    sizeof(msg)), TD_ST_USAGE);
	/* bounds with their units */
	assert_int_equal(td_opt_parse_vary("truck_weight=5216.31 kg:12000 lb",
	    TD_UNITS_US, &v, msg, sizeof(msg)), 0);
	assert_true(fabs(v.lo - 11500) < 0.01 && v.hi == 12000);
	/* a unit after LO alone: HI bare would be in other units; refused */
	assert_int_equal(td_opt_parse_vary("truck_weight=5216.31 kg:12000",
	    TD_UNITS_US, &v, msg, sizeof(msg)), TD_ST_USAGE);
	assert_non_null(strstr(msg, "the unit 'kg' follows the lower end only"));
	/* one unit after HI is the unit of both ends */
	assert_int_equal(td_opt_parse_vary("truck_weight=5216:5443 kg",
	    TD_UNITS_US, &v, msg, sizeof(msg)), 0);
	assert_true(v.lo == 5216 / TD_LB_KG && v.hi == 5443 / TD_LB_KG);
	assert_int_equal(td_opt_parse_vary("truck_weight=5216:5443 in",
	    TD_UNITS_US, &v, msg, sizeof(msg)), TD_ST_USAGE);
	assert_non_null(strstr(msg, "'in' is a length, not a weight"));
	assert_int_equal(td_opt_parse_vary("truck_weight=12000:11500", TD_UNITS_US,
	    &v, msg, sizeof(msg)), TD_ST_USAGE);
	assert_non_null(strstr(msg, "must be less than"));
	assert_int_equal(td_opt_parse_vary("truck_weight=-1:11500", TD_UNITS_US,
	    &v, msg, sizeof(msg)), TD_ST_USAGE);
	assert_non_null(strstr(msg, "allowed"));
	assert_int_equal(td_opt_parse_vary("truck_weight=11500", TD_UNITS_US, &v,
	    msg, sizeof(msg)), TD_ST_USAGE);
	assert_int_equal(td_opt_parse_require("hunting_mph>=90", &t, msg,
	    sizeof(msg)), 0);
	assert_true(t.op == TD_TGT_GE && t.value == 90);
	assert_int_equal(td_opt_parse_require("hunting_mph=90", &t, msg,
	    sizeof(msg)), TD_ST_USAGE);
	assert_int_equal(td_opt_parse_require("rol_hz<=1", &t, msg, sizeof(msg)),
	    TD_ST_USAGE);
	assert_non_null(strstr(msg, "--require: unknown output"));
	td_opt_objective_text(&(struct td_opt_objective){ TD_OPT_RESULT,
	    TD_RF_HUNTING_MPH, TD_OPT_MAX }, TD_UNITS_SI, msg, sizeof(msg));
	assert_string_equal(msg, "hunting_kmh=max");
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_thesis_study),
		cmocka_unit_test(test_lightest_change),
		cmocka_unit_test(test_infeasible_roll),
		cmocka_unit_test(test_two_local_optima),
		cmocka_unit_test(test_oracle_two_inputs),
		cmocka_unit_test(test_oracle_three_inputs),
		cmocka_unit_test(test_round_fewest),
		cmocka_unit_test(test_rounding_minimal),
		cmocka_unit_test(test_level_valves),
		cmocka_unit_test(test_stable_at_all_speeds),
		cmocka_unit_test(test_seventeen_inputs),
		cmocka_unit_test(test_hint_and_invalid),
		cmocka_unit_test(test_optional_objective),
		cmocka_unit_test(test_parse),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
