/* Unit tests of the design map (cmocka): contour lines against the
 * model at their ends, a known contour crossing, the broken regions at
 * every node, the refinement's economy, the SVG and the text. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "td_map.h"
#include "td_report.h"

static struct td_map map;

static double
hunting_at(const struct td_design *d, int xid, double x, int yid, double y)
{
	struct td_design e = *d;
	struct td_results r;

	e.v[xid] = x;
	e.v[yid] = y;
	td_compute(&e, &r);
	return r.hunting_status == TD_HUNT_CRITICAL ? r.hunting_mph : INFINITY;
}

/* Table 1: truck weight 11000 to 12500 lb, lateral rate 2000 to 5000
 * lb/in, the hunting speed on a 121 x 121 grid. */
static void
test_map_contours(void **state)
{
	struct td_design d;
	char msg[256];
	double step, y90 = NAN;

	(void)state;
	td_design_default(&d);
	td_map_init(&map);
	assert_int_equal(td_map_compute(&map, &d, NULL, TD_P_TRUCK_WEIGHT, 11000,
	    12500, TD_P_LATERAL_SPRING_RATE, 2000, 5000, TD_RF_HUNTING_MPH, 121,
	    121, msg, sizeof(msg)), 0);
	assert_true(map.nlevels >= 4);
	/* round levels: a whole number of steps of 1, 2 or 5 times a power
	 * of ten */
	step = map.level[1] - map.level[0];
	{
		double m = step / pow(10, floor(log10(step)));
		assert_true(fabs(m - 1) < 1e-9 || fabs(m - 2) < 1e-9 ||
		    fabs(m - 5) < 1e-9);
	}
	for (int k = 0; k < map.nlevels; k++)
		assert_true(fabs(map.level[k] / step - round(map.level[k] / step)) < 1e-9);
	/* every end of every contour piece lies on its level */
	for (int i = 0; i < map.nlines; i++) {
		const struct td_map_line *l = &map.line[i];
		if (l->is_boundary)
			continue;
		assert_true(l->nseg > 0);
		for (int k = 0; k < l->nseg; k++) {
			const struct td_map_seg *s = &map.seg[l->first + k];
			assert_true(fabs(hunting_at(&d, TD_P_TRUCK_WEIGHT, s->x0,
			    TD_P_LATERAL_SPRING_RATE, s->y0) - l->level) < 0.002);
			assert_true(fabs(hunting_at(&d, TD_P_TRUCK_WEIGHT, s->x1,
			    TD_P_LATERAL_SPRING_RATE, s->y1) - l->level) < 0.002);
			/* the 90 mph line where it crosses 11500 lb (a grid line) */
			if (l->level == 90 && s->x0 == 11500)
				y90 = s->y0;
			if (l->level == 90 && s->x1 == 11500)
				y90 = s->y1;
		}
		if (l->level == 90)
			assert_string_equal(l->label, "90 mph");
	}
	/* the lightest change of the thesis's study: 3581 lb/in at 11500 lb */
	assert_true(fabs(y90 - 3580.9) < 1);
	assert_true(map.has_current && map.cur_x == 12000 && map.cur_y == 2066);
	assert_string_equal(map.xlabel, "truck_weight (lb/truck)");
	td_map_free(&map);
}

/* The bits of the constraints broken at one node, computed directly. */
static unsigned
broken_direct(const struct td_design *d, const struct td_map *m, int i, int j)
{
	struct td_design e = *d;
	struct td_results r;
	double g[TD_OPT_MAX_CONS];
	unsigned bits = 0;

	e.v[m->xid] = i == m->nx - 1 ? m->xhi :
	    m->xlo + (m->xhi - m->xlo) * i / (m->nx - 1);
	e.v[m->yid] = j == m->ny - 1 ? m->yhi :
	    m->ylo + (m->yhi - m->ylo) * j / (m->ny - 1);
	td_compute(&e, &r);
	td_opt_violations(&e, &r, m->cons, m->ncons, g);
	for (int k = 0; k < m->ncons; k++)
		if (g[k] > 0)
			bits |= 1u << k;
	return bits;
}

/* Four valves: the roll frequency passes 0.65 Hz as the lateral rate
 * grows; a requirement of 90 mph; at the editor's resolution. */
static void
regions_case(struct td_design *d, struct td_opt_problem *p, int nx, int ny)
{
	char msg[256];

	td_design_default(d);
	d->v[TD_P_LEVEL_VALVES] = 4;
	td_opt_problem_init(p);
	p->req[p->nreq++] = (struct td_target){ TD_RF_HUNTING_MPH, TD_TGT_GE, 90 };
	assert_int_equal(td_map_compute(&map, d, p, TD_P_TRUCK_WEIGHT, 9000, 13000,
	    TD_P_LATERAL_SPRING_RATE, 1500, 12000, TD_RF_HUNTING_MPH, nx, ny, msg,
	    sizeof(msg)), 0);
}

/* An optimum for the drawings: 11000 lb, 3500 lb/in. */
static void
set_optimum(const struct td_design *d)
{
	struct td_design opt = *d;

	opt.v[TD_P_TRUCK_WEIGHT] = 11000;
	opt.v[TD_P_LATERAL_SPRING_RATE] = 3500;
	td_map_set_optimum(&map, &opt);
}

static void
test_map_regions(void **state)
{
	struct td_design d;
	struct td_opt_problem p;
	int roll_line = -1, req_line = -1, roll_cons = -1, req_cons = -1;

	(void)state;
	td_map_init(&map);
	regions_case(&d, &p, 221, 149);
	/* every node, computed or filled in, classified as the model says */
	for (int j = 0; j < map.ny; j++)
		for (int i = 0; i < map.nx; i++)
			assert_int_equal(map.broken[j * map.nx + i],
			    broken_direct(&d, &map, i, j));
	/* the refinement computed only a part of the grid */
	assert_true(map.evaluations < map.nx * map.ny / 3);
	for (int k = 0; k < map.ncons; k++) {
		if (map.cons[k].kind == TD_OPT_C_REQUIRE)
			req_cons = k;
		if (map.cons[k].field == TD_RF_ROLL_HZ && map.cons[k].op == TD_TGT_LE)
			roll_cons = k;
	}
	assert_true(req_cons >= 0 && roll_cons >= 0);
	/* known points: Table 1 is too slow; the design example's rate with
	 * four valves breaks the roll band, not the requirement */
	assert_true(td_map_broken_at(&map, 12000, 2066) & 1u << req_cons);
	assert_false(td_map_broken_at(&map, 12000, 2066) & 1u << roll_cons);
	assert_true(td_map_broken_at(&map, 11500, 8000) & 1u << roll_cons);
	assert_false(td_map_broken_at(&map, 11500, 8000) & 1u << req_cons);
	assert_int_equal(td_map_broken_at(&map, 11000, 3400), 0);
	/* the boundaries, named, each piece on its limit */
	for (int i = 0; i < map.nlines; i++) {
		const struct td_map_line *l = &map.line[i];
		if (!l->is_boundary)
			continue;
		if (l->cons == roll_cons) {
			roll_line = i;
			assert_string_equal(l->label, "roll band 0.65 Hz");
		}
		if (l->cons == req_cons) {
			req_line = i;
			assert_string_equal(l->label, "hunting_mph >= 90 mph");
		}
		for (int k = 0; k < l->nseg; k++) {
			const struct td_map_seg *s = &map.seg[l->first + k];
			struct td_design e = d;
			struct td_results r;
			e.v[TD_P_TRUCK_WEIGHT] = s->x0;
			e.v[TD_P_LATERAL_SPRING_RATE] = s->y0;
			td_compute(&e, &r);
			if (l->cons == roll_cons)
				assert_true(fabs(r.roll_hz - 0.65) < 1e-3);
			if (l->cons == req_cons)
				assert_true(fabs(r.hunting_mph - 90) < 0.1);
		}
	}
	assert_true(roll_line >= 0 && req_line >= 0);
	td_map_free(&map);
}

static void
test_map_svg(void **state)
{
	struct td_design d;
	struct td_opt_problem p;
	char path[] = "/tmp/truckdyn-map-XXXXXX", cmd[300], *text;
	FILE *f;
	long n;
	int fd;

	(void)state;
	td_map_init(&map);
	regions_case(&d, &p, 121, 81);
	set_optimum(&d);
	fd = mkstemp(path);
	assert_true(fd >= 0);
	f = fdopen(fd, "w+");
	assert_non_null(f);
	td_map_svg(f, &map);
	assert_int_equal(fflush(f), 0);
	n = ftell(f);
	assert_true(n > 1000);
	text = malloc((size_t)n + 1);
	assert_non_null(text);
	rewind(f);
	assert_int_equal(fread(text, 1, (size_t)n, f), (size_t)n);
	text[n] = '\0';
	fclose(f);
	assert_non_null(strstr(text, "<svg xmlns=\"http://www.w3.org/2000/svg\""));
	assert_non_null(strstr(text, "roll band 0.65 Hz"));
	assert_non_null(strstr(text, "hunting_mph &gt;= 90 mph"));
	assert_non_null(strstr(text, ">100 mph</text>"));
	assert_non_null(strstr(text, "url(#hatch)"));
	assert_non_null(strstr(text, ">optimum</text>"));
	free(text);
	snprintf(cmd, sizeof(cmd), "xmllint --noout %s", path);
	assert_int_equal(system(cmd), 0);
	unlink(path);
	td_map_free(&map);
}

/* Column count of a UTF-8 line (every character here is one column). */
static int
columns(const char *s, size_t len)
{
	int n = 0;
	for (size_t i = 0; i < len; i++)
		n += ((unsigned char)s[i] & 0xc0) != 0x80;
	return n;
}

static void
test_map_text(void **state)
{
	static char out[120 * 40 * 3 + 64];
	struct td_design d;
	struct td_opt_problem p;
	struct td_map_cell cells[110 * 37];
	int cur = 0, optimum = 0, hatched = 0;

	(void)state;
	td_map_init(&map);
	regions_case(&d, &p, 221, 149);
	set_optimum(&d);
	for (int utf8 = 0; utf8 < 2; utf8++) {
		size_t len = td_map_text(&map, 120, 40, utf8, out, sizeof(out));
		int lines = 0;
		const char *s = out;
		assert_true(len > 0);
		assert_int_equal(strlen(out), len);
		while (*s) {
			const char *e = strchr(s, '\n');
			assert_non_null(e);
			assert_int_equal(columns(s, (size_t)(e - s)), 120);
			lines++;
			s = e + 1;
		}
		assert_int_equal(lines, 40);
		assert_non_null(strstr(out, "truck_weight (lb/truck)"));
		assert_non_null(strstr(out, "roll band 0.65 Hz"));
		if (!utf8) {
			assert_non_null(strchr(out, '/'));
			assert_non_null(strchr(out, '#'));
		} else {
			assert_non_null(strstr(out, "\u2591"));
		}
	}
	/* the cells: the current design and the optimum where they belong */
	td_map_cells(&map, 110, 37, cells);
	for (int r = 0; r < 37; r++)
		for (int c = 0; c < 110; c++) {
			const struct td_map_cell *k = &cells[r * 110 + c];
			if (k->mark == TD_MAP_CURRENT) {
				cur++;
				/* 12000 lb is 3/4 across, 2066 lb/in near the bottom */
				assert_true(abs(c - 82) <= 1);
				assert_true(r >= 34);
			}
			if (k->mark == TD_MAP_OPTIMUM) {
				optimum++;
				assert_true(abs(c - 55) <= 1);
			}
			hatched += k->broken;
		}
	assert_int_equal(cur, 1);
	assert_int_equal(optimum, 1);
	/* most of this map breaks the roll band or the requirement, not all */
	assert_true(hatched > 110 * 37 / 2 && hatched < 110 * 37 - 50);
	assert_int_equal(td_map_text(&map, 20, 40, 0, out, sizeof(out)), 0);
	assert_int_equal(td_map_text(&map, 120, 40, 1, out, 100), 0);
	td_map_free(&map);
}

static void
test_map_errors_and_axes(void **state)
{
	struct td_design d;
	struct td_opt_problem p;
	char msg[256];
	int xid, yid;
	double xlo, xhi, ylo, yhi;

	(void)state;
	td_design_default(&d);
	td_map_init(&map);
	assert_int_equal(td_map_compute(&map, &d, NULL, TD_P_TRUCK_WEIGHT, 1, 2,
	    TD_P_TRUCK_WEIGHT, 1, 2, TD_RF_HUNTING_MPH, 10, 10, msg, sizeof(msg)), -1);
	assert_int_equal(td_map_compute(&map, &d, NULL, TD_P_LEVEL_VALVES, 2, 4,
	    TD_P_TRUCK_WEIGHT, 1, 2, TD_RF_HUNTING_MPH, 10, 10, msg, sizeof(msg)), -1);
	assert_int_equal(td_map_compute(&map, &d, NULL, TD_P_CAR_WEIGHT, 2, 1,
	    TD_P_TRUCK_WEIGHT, 1, 2, TD_RF_HUNTING_MPH, 10, 10, msg, sizeof(msg)), -1);
	assert_non_null(strstr(msg, "lower to a higher"));
	assert_int_equal(td_map_compute(&map, &d, NULL, TD_P_CAR_WEIGHT, -5, 1,
	    TD_P_TRUCK_WEIGHT, 1, 2, TD_RF_HUNTING_MPH, 10, 10, msg, sizeof(msg)), -1);
	assert_non_null(strstr(msg, "car_weight"));
	assert_int_equal(td_map_compute(&map, &d, NULL, TD_P_CAR_WEIGHT, 1, 2,
	    TD_P_TRUCK_WEIGHT, 1, 2, TD_RF_ROLL_STATUS, 10, 10, msg, sizeof(msg)), -1);
	assert_int_equal(td_map_compute(&map, &d, NULL, TD_P_CAR_WEIGHT, 1, 2,
	    TD_P_TRUCK_WEIGHT, 1, 2, TD_RF_HUNTING_MPH, 1, 10, msg, sizeof(msg)), -1);
	/* where the unsprung weight reaches the truck weight: the rule is a
	 * region, and the map says so rather than failing */
	assert_int_equal(td_map_compute(&map, &d, NULL, TD_P_TRUCK_WEIGHT, 3000,
	    6000, TD_P_UNSPRUNG_WEIGHT, 2000, 5000, TD_RF_HUNTING_MPH, 31, 31, msg,
	    sizeof(msg)), 0);
	assert_true(td_map_broken_at(&map, 3000, 5000) != 0);
	td_map_free(&map);
	/* the default axes */
	td_map_default_axes(&d, NULL, &xid, &xlo, &xhi, &yid, &ylo, &yhi);
	assert_int_equal(xid, TD_P_TRUCK_WEIGHT);
	assert_int_equal(yid, TD_P_LATERAL_SPRING_RATE);
	assert_true(fabs(xlo - 9600) < 1e-9 && fabs(xhi - 14400) < 1e-9);
	td_opt_problem_init(&p);
	p.var[p.nvar++] = (struct td_opt_var){ TD_P_LEVEL_VALVES, 2, 4 };
	p.var[p.nvar++] = (struct td_opt_var){ TD_P_LATERAL_SPRING_RATE, 2066, 3600 };
	td_map_default_axes(&d, &p, &xid, &xlo, &xhi, &yid, &ylo, &yhi);
	assert_int_equal(xid, TD_P_LATERAL_SPRING_RATE);
	assert_true(xlo == 2066 && xhi == 3600);
	assert_int_equal(yid, TD_P_TRUCK_WEIGHT);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_map_contours),
		cmocka_unit_test(test_map_regions),
		cmocka_unit_test(test_map_svg),
		cmocka_unit_test(test_map_text),
		cmocka_unit_test(test_map_errors_and_axes),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
