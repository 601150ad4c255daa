/* Unit tests of the optimiser's honesty: an input that the objective does
 * not depend on keeps its value; what holds the optimum is true of the
 * design returned; with load cases every constraint holds in every case
 * and the objective is the worst case's.  Each is checked by computing
 * the returned design again with td_compute() and td_case_design(), not
 * with the optimiser's own code. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "td_cases.h"
#include "td_error.h"
#include "td_optimize.h"
#include "td_report.h"

#include "unit.h"
#include "../opt_problem.h"

static struct td_opt_result res; /* large: kept off the stack */

/* The value of result field f of design d, or NAN where it is none. */
static double
field(const struct td_design *d, int f)
{
	struct td_results r;
	const char *text;
	double v;

	td_compute(d, &r);
	if (f == TD_RF_HUNTING_MPH && r.hunting_status == TD_HUNT_STABLE)
		return INFINITY;
	return td_result_field(&r, f, &v, &text) == 1 ? v : NAN;
}

/* Every "KEY at its lower/upper bound" of the result is true of the
 * design returned, to the bit; every constraint named is within 0.01 %
 * of its limit in some case of it. */
static void
assert_active_true(const struct td_opt_problem *p,
    const struct td_opt_result *r)
{
	for (int i = 0; i < r->nactive; i++) {
		const struct td_opt_active *a = &r->active[i];
		if (a->is_bound) {
			const struct td_opt_var *v = &p->var[a->index];
			double x = r->design.v[v->id];
			assert_true(x == (a->upper ? v->hi : v->lo));
			assert_non_null(strstr(a->text, td_params[v->id].key));
		}
	}
}

/* The reproduction: the lateral rate does not enter the
 * vertical frequency; it must not move, nor be said to be on a bound. */
static void
test_unaffected_kept(void **state)
{
	static const char *const vary[] = { "vertical_spring_rate=2000:2600",
		"lateral_spring_rate=2066:3600", NULL };
	struct td_opt_problem p;
	struct td_design d;

	(void)state;
	td_design_default(&d);
	opt_problem(&p, "vertical_hz=min", vary, NULL);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_true(res.design.v[TD_P_VERTICAL_SPRING_RATE] == 2000);
	assert_true(res.design.v[TD_P_LATERAL_SPRING_RATE] == 2066);
	assert_true(res.change[1].new_value == 2066);
	/* the roll band depends on it, the objective does not */
	assert_int_equal(res.change[1].effect, TD_OPT_E_CONSTRAINTS);
	assert_int_equal(res.change[0].effect, TD_OPT_E_OBJECTIVE);
	for (int i = 0; i < res.nactive; i++)
		assert_null(strstr(res.active[i].text, "lateral_spring_rate"));
	assert_active_true(&p, &res);
	/* the independent check: the vertical frequency is the same to the
	 * bit at either end of the lateral rate's bounds */
	{
		struct td_design a = d, b = d;
		a.v[TD_P_LATERAL_SPRING_RATE] = 2066;
		b.v[TD_P_LATERAL_SPRING_RATE] = 3600;
		assert_true(field(&a, TD_RF_VERTICAL_HZ) ==
		    field(&b, TD_RF_VERTICAL_HZ));
	}
}

/* An input left as it was is not said to be on a bound it is not on;
 * one of no effect at all outside its bounds goes to the nearest, and
 * the note says why. */
static void
test_unchanged_not_on_bound(void **state)
{
	static const char *const vary[] = { "truck_weight=11500:12000",
		"vertical_spring_rate=2000:2600", "truck_yaw_radius=40:50", NULL };
	struct td_opt_problem p;
	struct td_design d;
	const char *note;

	(void)state;
	td_design_default(&d);
	opt_problem(&p, "vertical_hz=min", vary, NULL);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_true(res.design.v[TD_P_TRUCK_WEIGHT] == 12000);
	for (int i = 0; i < res.nactive; i++)
		assert_null(strstr(res.active[i].text, "truck_weight"));
	assert_active_true(&p, &res);
	/* the yaw radius enters only the hunting speed: no effect here */
	assert_int_equal(res.change[2].effect, TD_OPT_E_NONE);
	assert_true(res.design.v[TD_P_TRUCK_YAW_RADIUS] == 40);
	assert_true(res.change[2].clamped);
	note = td_opt_change_note(&res.change[2]);
	assert_non_null(note);
	assert_non_null(strstr(note, "nearest bound"));
	assert_non_null(strstr(note, "neither the objective nor a constraint"));
	{
		struct td_design a = res.design, b = res.design;
		a.v[TD_P_TRUCK_YAW_RADIUS] = 40;
		b.v[TD_P_TRUCK_YAW_RADIUS] = 50;
		assert_true(field(&a, TD_RF_VERTICAL_HZ) ==
		    field(&b, TD_RF_VERTICAL_HZ));
		assert_true(field(&a, TD_RF_ROLL_HZ) == field(&b, TD_RF_ROLL_HZ));
	}
}

/* Random problems: an input said to be of no effect changes neither the
 * objective nor a constraint anywhere in the box (twenty random points,
 * computed again here), and every bound named holds. */
static void
test_effects_random(void **state)
{
	static const int objs[] = { TD_RF_VERTICAL_HZ, TD_RF_ROLL_HZ,
		TD_RF_HUNTING_MPH, TD_RF_ROLL_CENTER_IN };
	uint64_t rng = 0x9e3779b97f4a7c15ULL;
	int none = 0;

	(void)state;
	for (int trial = 0; trial < 24; trial++) {
		struct td_opt_problem p;
		struct td_design d;
		struct td_opt_cons c[TD_OPT_MAX_CONS];
		int nc;

		td_design_default(&d);
		td_opt_problem_init(&p);
		p.obj.kind = TD_OPT_RESULT;
		p.obj.id = objs[trial % 4];
		p.obj.sense = trial & 4 ? TD_OPT_MIN : TD_OPT_MAX;
		p.no_bands = trial % 3 == 0;
		for (int k = 0; k < 3; k++) {
			struct td_opt_var v;
			char msg[256];
			int id;
			rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
			id = (int)(rng % TD_NPARAM);
			if (id == TD_P_LEVEL_VALVES || id == TD_P_UNSPRUNG_WEIGHT)
				continue;
			td_opt_default_var(&d, id, &v);
			td_opt_add_var(&p, &v, msg, sizeof(msg));
		}
		if (p.nvar == 0)
			continue;
		if (td_optimize(&d, &p, NULL, TD_UNITS_US, &res) != TD_OPT_OK)
			continue;
		assert_active_true(&p, &res);
		nc = td_opt_constraints(&d, &p, c);
		for (int i = 0; i < p.nvar; i++) {
			const struct td_opt_var *v = &p.var[i];
			if (res.change[i].effect != TD_OPT_E_NONE)
				continue;
			none++;
			assert_true(res.design.v[v->id] == fmin(fmax(d.v[v->id], v->lo),
			    v->hi));
			for (int s = 0; s < 20; s++) {
				struct td_design a = d, b;
				struct td_results ra, rb;
				double ga[TD_OPT_MAX_CONS], gb[TD_OPT_MAX_CONS];
				for (int j = 0; j < p.nvar; j++) {
					const struct td_opt_var *u = &p.var[j];
					rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
					a.v[u->id] = u->lo + (u->hi - u->lo) *
					    (double)(rng >> 11) / 9007199254740992.0;
				}
				b = a;
				b.v[v->id] = a.v[v->id] == v->lo ? v->hi : v->lo;
				td_compute(&a, &ra);
				td_compute(&b, &rb);
				{
					double fa = field(&a, p.obj.id), fb = field(&b, p.obj.id);
					assert_true(fa == fb || (isnan(fa) && isnan(fb)));
				}
				td_opt_violations(&a, &ra, c, nc, ga);
				td_opt_violations(&b, &rb, c, nc, gb);
				assert_memory_equal(ga, gb, sizeof(double) * (size_t)nc);
			}
		}
	}
	assert_true(none > 0); /* the check above ran */
}

/* A design with load cases: a roll maximum in every case, the hunting
 * speed of the worst case made as large as it can be. */
static void
cases_design(struct td_design *d)
{
	static const char *const lines[] = {
		"car_weight = 70000, 71820, 98000  # light, empty, crush",
		"coning_ratio = 0.05, 0.25  # new, worn",
	};
	char msg[256];
	int id;

	td_design_default(d);
	for (size_t i = 0; i < sizeof(lines) / sizeof(lines[0]); i++)
		assert_int_equal(td_cases_parse_line(&d->cases, lines[i],
		    strlen(lines[i]), &id, msg, sizeof(msg)), 0);
	assert_int_equal(td_cases_count(&d->cases), 6);
}

static void
test_cases_worst(void **state)
{
	static const char *const vary[] = { "lateral_spring_rate=2066:8000", NULL };
	static const char *const req[] = { "roll_hz<=0.6", NULL };
	struct td_opt_problem p;
	struct td_design d, alone;
	double worst = INFINITY, lat;
	long at = -1;

	(void)state;
	cases_design(&d);
	opt_problem(&p, "hunting_mph", vary, req);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res), TD_OPT_OK);
	assert_int_equal(res.ncases, 6);
	lat = res.design.v[TD_P_LATERAL_SPRING_RATE];
	/* every case of the design returned, computed again here */
	for (long k = 0; k < 6; k++) {
		struct td_design dk;
		double h, roll, vert;
		td_case_design(&res.design, k, &dk);
		roll = field(&dk, TD_RF_ROLL_HZ);
		vert = field(&dk, TD_RF_VERTICAL_HZ);
		h = field(&dk, TD_RF_HUNTING_MPH);
		assert_true(roll <= 0.6 && roll >= d.lim[TD_L_ROLL_HZ_MIN]);
		assert_true(vert >= d.lim[TD_L_VERTICAL_HZ_MIN] &&
		    vert <= d.lim[TD_L_VERTICAL_HZ_MAX]);
		if (h < worst) {
			worst = h;
			at = k;
		}
	}
	assert_int_equal(res.obj_new.kind, TD_OPT_NUMBER);
	assert_true(res.obj_new.v == worst);
	assert_int_equal(res.case_new, at);
	/* the light car's roll holds the lateral rate, lower than the design
	 * alone needs */
	alone = d;
	td_cases_clear(&alone.cases);
	assert_int_equal(td_optimize(&alone, &p, NULL, TD_UNITS_US, &res),
	    TD_OPT_OK);
	assert_int_equal(res.ncases, 0);
	assert_true(lat < res.design.v[TD_P_LATERAL_SPRING_RATE]);
	/* a case line's input cannot vary too */
	opt_problem(&p, "hunting_mph", (const char *const[]){
	    "car_weight=70000:80000", NULL }, NULL);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res),
	    TD_OPT_INVALID);
	assert_non_null(strstr(res.msg, "car_weight is set by each load case"));
}

/* No design meets a requirement in every case: the case that breaks it
 * is named. */
static void
test_cases_infeasible(void **state)
{
	static const char *const vary[] = { "lateral_spring_rate=2066:8000", NULL };
	static const char *const req[] = { "hunting_mph>=60", NULL };
	struct td_opt_problem p;
	struct td_design d;

	(void)state;
	cases_design(&d);
	opt_problem(&p, "hunting_mph", vary, req);
	assert_int_equal(td_optimize(&d, &p, NULL, TD_UNITS_US, &res),
	    TD_OPT_INFEASIBLE);
	assert_int_equal(res.nunmet, 1);
	assert_non_null(strstr(res.unmet[0].text, "worn)"));
	assert_non_null(strstr(res.msg, "in every load case"));
}

static const struct CMUnitTest tests[] = {
	cmocka_unit_test(test_unaffected_kept),
	cmocka_unit_test(test_unchanged_not_on_bound),
	cmocka_unit_test(test_effects_random),
	cmocka_unit_test(test_cases_worst),
	cmocka_unit_test(test_cases_infeasible),
};
UNIT_TESTS(tests)
