/* Unit tests: the rigid-frame truck, a flexible primary suspension in the
 * hunting model (six degrees of freedom, BOGIE.md), against a second
 * computation of its own: the 12x12 state matrix written here from the
 * equations of motion, its eigenvalues by GSL (each rightmost root
 * polished on the determinant in long double), and bisection on the
 * largest real part. */
#include <complex.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <gsl/gsl_eigen.h>

#include "td_physics.h"
#include "td_primary.h"

/* The second-order model M q'' + C q' + K q = 0, q = (y1, psi1, y2,
 * psi2, y_f, psi_f), in the thesis's units, straight from BOGIE.md. */
struct ref {
	double m[6], c[6][6], k[6][6];
};

static void
ref_model(const struct td_design *d, const struct td_primary_spec *s,
    double v, struct ref *r)
{
	double g = 386, wt = d->v[TD_P_TRUCK_WEIGHT], wu = d->v[TD_P_UNSPRUNG_WEIGHT];
	double mw = wu / 2 / g, mf = (wt - wu) / g;
	double iw = mw * s->yaw_radius * s->yaw_radius;
	double b = d->v[TD_P_WHEEL_BASE] / 2, rt = d->v[TD_P_TRUCK_YAW_RADIUS];
	double jf = wt / g * rt * rt - 2 * iw - 2 * mw * b * b;
	double a = d->v[TD_P_TRACK_GAUGE] / 2, rr = d->v[TD_P_WHEEL_DIAMETER] / 2;
	double lam = d->v[TD_P_CONING_RATIO];
	double wa = (d->v[TD_P_CAR_WEIGHT] + 2 * (wt - wu)) / 4;
	double f = 3500 * sqrt(2 * rr * wa), d1 = s->spacing / 2;
	double ky = 2 * s->kpy, kx = 2 * s->kpx * d1 * d1;

	memset(r, 0, sizeof(*r));
	r->m[0] = r->m[2] = mw;
	r->m[1] = r->m[3] = iw;
	r->m[4] = mf;
	r->m[5] = jf;
	for (int i = 0; i < 2; i++) {
		double x = i ? -b : b;
		int y = 2 * i, p = 2 * i + 1;
		/* m_w y_i'' = -2k_py (y_i - y_f - x_i psi_f) - 2F (y_i'/V - psi_i) */
		r->k[y][y] += ky;
		r->k[y][4] -= ky;
		r->k[y][5] -= ky * x;
		r->c[y][y] += 2 * f / v;
		r->k[y][p] -= 2 * f;
		/* I_w psi_i'' = -2k_px d1^2 (psi_i - psi_f) - 2F a (a psi_i'/V +
		 * lambda y_i / r) */
		r->k[p][p] += kx;
		r->k[p][5] -= kx;
		r->c[p][p] += 2 * f * a * a / v;
		r->k[p][y] += 2 * f * a * lam / rr;
		/* the frame: the reactions */
		r->k[4][y] -= ky;
		r->k[4][4] += ky;
		r->k[4][5] += ky * x;
		r->k[5][y] -= ky * x;
		r->k[5][4] += ky * x;
		r->k[5][5] += ky * x * x + kx;
		r->k[5][p] -= kx;
	}
	r->k[4][4] += d->v[TD_P_LATERAL_SPRING_RATE];
	r->c[4][4] += d->v[TD_P_LATERAL_DAMPING];
	r->k[5][5] += d->v[TD_P_YAW_SPRING_RATE];
	r->c[5][5] += d->v[TD_P_YAW_DAMPING];
}

/* The Newton step -f/f' for f(l) = det(l^2 M + l C + K), n x n, in long
 * double: f'/f = tr(A^-1 A'), A' = 2 l M + C, by elimination with
 * pivoting on [A | A']. */
static long double complex
newton_step(int n, const double *m, const double *c, const double *k,
    long double complex l)
{
	long double complex a[6][12], tr = 0;

	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			a[i][j] = l * l * m[i * n + j] + l * c[i * n + j] + k[i * n + j];
			a[i][n + j] = 2 * l * m[i * n + j] + c[i * n + j];
		}
	for (int col = 0; col < n; col++) {
		int p = col;
		for (int i = col + 1; i < n; i++)
			if (cabsl(a[i][col]) > cabsl(a[p][col]))
				p = i;
		for (int j = 0; j < 2 * n; j++) {
			long double complex t = a[col][j];
			a[col][j] = a[p][j];
			a[p][j] = t;
		}
		if (a[col][col] == 0)
			return 0;
		for (int i = 0; i < n; i++) {
			long double complex f;
			if (i == col)
				continue;
			f = a[i][col] / a[col][col];
			for (int j = col; j < 2 * n; j++)
				a[i][j] -= f * a[col][j];
		}
	}
	for (int i = 0; i < n; i++)
		tr += a[i][n + i] / a[i][i];
	return tr != 0 ? -1 / tr : 0;
}

/* A root of the determinant near l0, by Newton's method. */
static double complex
polish(int n, const double *m, const double *c, const double *k,
    double complex l0)
{
	long double complex l = l0;

	for (int it = 0; it < 60; it++) {
		long double complex dl = newton_step(n, m, c, k, l);
		l += dl;
		if (cabsl(dl) <= 1e-18L * (1 + cabsl(l)))
			break;
	}
	if (!(cabs((double complex)l - l0) < 1e-4 * (1 + cabs(l0))))
		fail_msg("polish of %g%+gi went to %g%+gi", creal(l0), cimag(l0),
		    creal((double complex)l), cimag((double complex)l));
	return (double complex)l;
}

/* The twelve eigenvalues by GSL; returns them in ev[]. */
static void
ref_eigen(const struct ref *r, double complex ev[12])
{
	gsl_matrix *a = gsl_matrix_calloc(12, 12);
	gsl_vector_complex *e = gsl_vector_complex_alloc(12);
	gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc(12);

	for (int i = 0; i < 6; i++) {
		gsl_matrix_set(a, i, 6 + i, 1);
		for (int j = 0; j < 6; j++) {
			gsl_matrix_set(a, 6 + i, j, -r->k[i][j] / r->m[i]);
			gsl_matrix_set(a, 6 + i, 6 + j, -r->c[i][j] / r->m[i]);
		}
	}
	gsl_eigen_nonsymm_params(0, 1, w);
	assert_int_equal(gsl_eigen_nonsymm(a, e, w), 0);
	for (int i = 0; i < 12; i++) {
		gsl_complex z = gsl_vector_complex_get(e, i);
		ev[i] = GSL_REAL(z) + I * GSL_IMAG(z);
	}
	gsl_matrix_free(a);
	gsl_vector_complex_free(e);
	gsl_eigen_nonsymm_free(w);
}

/* The rightmost eigenvalue at speed v, polished by Newton's method on
 * the determinant. */
static double complex
ref_rightmost(const struct td_design *d, const struct td_primary_spec *s,
    double v)
{
	struct ref r;
	double complex ev[12];
	double mm[6][6] = { { 0 } };
	int best = 0;

	ref_model(d, s, v, &r);
	ref_eigen(&r, ev);
	for (int i = 1; i < 12; i++)
		if (creal(ev[i]) > creal(ev[best]))
			best = i;
	for (int i = 0; i < 6; i++)
		mm[i][i] = r.m[i];
	return polish(6, &mm[0][0], &r.c[0][0], &r.k[0][0], ev[best]);
}

static int
ref_unstable_count(const struct td_design *d, const struct td_primary_spec *s,
    double v)
{
	struct ref r;
	double complex ev[12];
	int n = 0;

	ref_model(d, s, v, &r);
	ref_eigen(&r, ev);
	for (int i = 0; i < 12; i++)
		n += creal(ev[i]) > 0;
	return n;
}

/* The edge in (lo, hi) by bisection on the rightmost real part, with
 * its frequency (Hz). */
static double
ref_edge(const struct td_design *d, const struct td_primary_spec *s,
    double lo, double hi, double *hz)
{
	int rising = creal(ref_rightmost(d, s, lo)) < 0;

	assert_true(rising == (creal(ref_rightmost(d, s, hi)) > 0));
	for (int i = 0; i < 80; i++) {
		double mid = 0.5 * (lo + hi);
		if ((creal(ref_rightmost(d, s, mid)) > 0) == rising)
			hi = mid;
		else
			lo = mid;
	}
	*hz = fabs(cimag(ref_rightmost(d, s, hi))) / (2 * TD_PI);
	return 0.5 * (lo + hi);
}

static void
spec_of(struct td_primary_spec *s, double k, const struct td_design *d)
{
	s->kpy = k;
	s->kpx = k;
	s->spacing = d->v[TD_P_TRACK_GAUGE];
	s->yaw_radius = d->v[TD_P_TRACK_GAUGE] / 2;
}

static double
round3(double x)
{
	return round(x * 1000) / 1000;
}

/* The hunting speed of the model against the eigenvalues: to 1e-9, and
 * the figure of the issue and BOGIE.md to the printed digits. */
static void
check_speed(double rho_t, double k, double mph, double hz)
{
	struct td_design d;
	struct td_primary_spec s;
	struct td_primary m;
	double e[TD_PRIMARY_MAX_EDGES], w, ref, ref_hz, v;
	int below, n;

	td_design_default(&d);
	d.v[TD_P_TRUCK_YAW_RADIUS] = rho_t;
	spec_of(&s, k, &d);
	assert_int_equal(td_primary_model(&d, &s, &m), 0);
	n = td_primary_bands(&m, e, TD_PRIMARY_MAX_EDGES, &w, &below);
	assert_true(n >= 1);
	assert_false(below);
	v = e[0];
	ref = ref_edge(&d, &s, v * 0.98, v * 1.02, &ref_hz);
	if (!(fabs(v - ref) <= 1e-9 * ref))
		fail_msg("k = %g: %.12g in/s against %.12g by eigenvalues", k, v, ref);
	if (!(fabs(w / (2 * TD_PI) - ref_hz) <= 1e-6 * ref_hz))
		fail_msg("k = %g: onset %.9g Hz against %.9g", k, w / (2 * TD_PI), ref_hz);
	assert_true(round3(v * TD_MPH_PER_INS) == mph);
	if (hz > 0)
		assert_true(round3(w / (2 * TD_PI)) == hz);
}

static void
test_issue_checks(void **state)
{
	(void)state;
	check_speed(30, 15000, 165.245, 4.488);
	check_speed(30, 1e5, 320.751, 0);
	check_speed(30, 1e7, 74.545, 0);
	check_speed(30, 1e11, 67.438, 0);
}

static void
test_bogie_facts(void **state)
{
	(void)state;
	check_speed(30, 1e4, 138.814, 0);
	check_speed(30, 1e6, 122.807, 0);
	/* a truck yaw radius of 36 in */
	check_speed(36, 15000, 155.600, 4.256);
}

/* As both rates grow the hunting speed tends to the thesis's, the
 * difference falling as about 1/k: 1.1e-3 at 1e9, 1.1e-5 at 1e11. */
static void
test_rigid_limit(void **state)
{
	struct td_design d;
	struct td_results r;
	double k[] = { 1e9, 1e11 }, rel[] = { 1.1e-3, 1.1e-5 };

	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	for (int i = 0; i < 2; i++) {
		struct td_primary_spec s;
		struct td_primary m;
		double e[TD_PRIMARY_MAX_EDGES], w, x;
		int below;
		spec_of(&s, k[i], &d);
		assert_int_equal(td_primary_model(&d, &s, &m), 0);
		assert_int_equal(td_primary_bands(&m, e, TD_PRIMARY_MAX_EDGES,
		    &w, &below), 1);
		x = e[0] / r.hunting_ins - 1;
		assert_true(x > 0);
		assert_true(fabs(x - rel[i]) < 0.05e-3 * (i ? 0.01 : 1));
	}
}

/* The model with the primary made rigid, y_i = y_f + x_i psi_f and
 * psi_i = psi_f (q = T (y_f, psi_f)), and the equations summed over the
 * truck (T^T): the thesis's 2-DOF truck, Eq. 19-20, and its hunting
 * speed, 67.437 mph for Table 1. */
static void
test_rigid_reduction(void **state)
{
	struct td_design d;
	struct td_results r;
	struct td_primary_spec s;
	double t[6][2] = { { 0 } }, lo, hi;

	(void)state;
	td_design_default(&d);
	td_compute(&d, &r);
	spec_of(&s, 15000, &d);
	t[0][0] = t[2][0] = t[4][0] = 1;
	t[0][1] = d.v[TD_P_WHEEL_BASE] / 2;
	t[2][1] = -d.v[TD_P_WHEEL_BASE] / 2;
	t[1][1] = t[3][1] = t[5][1] = 1;
	lo = 1000;
	hi = 1400;
	for (int it = 0; it < 100; it++) {
		double v = 0.5 * (lo + hi), mr[2][2] = { { 0 } }, cr[2][2] = { { 0 } };
		double kr[2][2] = { { 0 } }, a[4][4], tm[4][4], re = -1e300;
		double complex l0 = 0;
		struct ref rf;
		gsl_matrix_view mv;
		gsl_vector_complex *e = gsl_vector_complex_alloc(4);
		gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc(4);
		ref_model(&d, &s, v, &rf);
		for (int i = 0; i < 2; i++)
			for (int j = 0; j < 2; j++)
				for (int p = 0; p < 6; p++) {
					mr[i][j] += t[p][i] * rf.m[p] * t[p][j];
					for (int q = 0; q < 6; q++) {
						cr[i][j] += t[p][i] * rf.c[p][q] * t[q][j];
						kr[i][j] += t[p][i] * rf.k[p][q] * t[q][j];
					}
				}
		/* the primary's forces are internal: nothing of them is left */
		assert_true(mr[0][1] == 0 && mr[1][0] == 0);
		/* the reduced model is Eq. 19-20 as the library writes it */
		td_state_matrix(&d, v, tm);
		memset(a, 0, sizeof(a));
		a[0][2] = a[1][3] = 1;
		for (int i = 0; i < 2; i++)
			for (int j = 0; j < 2; j++) {
				a[2 + i][j] = -kr[i][j] / mr[i][i];
				a[2 + i][2 + j] = -cr[i][j] / mr[i][i];
			}
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++)
				assert_true(fabs(a[i][j] - tm[i][j]) <=
				    1e-12 * (fabs(tm[i][j]) + 1e-300));
		mv = gsl_matrix_view_array(&a[0][0], 4, 4);
		assert_int_equal(gsl_eigen_nonsymm(&mv.matrix, e, w), 0);
		for (int i = 0; i < 4; i++) {
			gsl_complex z = gsl_vector_complex_get(e, i);
			if (GSL_REAL(z) > re) {
				re = GSL_REAL(z);
				l0 = GSL_REAL(z) + I * GSL_IMAG(z);
			}
		}
		re = creal(polish(2, &mr[0][0], &cr[0][0], &kr[0][0], l0));
		gsl_vector_complex_free(e);
		gsl_eigen_nonsymm_free(w);
		if (re > 0)
			hi = v;
		else
			lo = v;
	}
	assert_true(round3(hi * TD_MPH_PER_INS) == 67.437);
	if (!(fabs(hi - r.hunting_ins) <= 1e-9 * hi))
		fail_msg("%.12g against %.12g", hi, r.hunting_ins);
}

/* Routh's count of the roots in the right half plane is the
 * eigenvalues' count, at every speed of a wide grid, for designs across
 * the typical ranges: every root counted, not one pair. */
static void
test_count_every_root(void **state)
{
	static const double ks[] = { 3000, 1e4, 15000, 4e4, 1e5, 1e6, 1e7 };
	unsigned seed = 7;
	int seen4 = 0;

	(void)state;
	for (int n = 0; n < 60; n++) {
		struct td_design d;
		struct td_primary_spec s;
		struct td_primary m;
		td_design_default(&d);
		d.v[TD_P_TRUCK_YAW_RADIUS] = 34 + 8 * (rand_r(&seed) / (double)RAND_MAX);
		d.v[TD_P_CONING_RATIO] = 0.02 + 0.2 * (rand_r(&seed) / (double)RAND_MAX);
		d.v[TD_P_YAW_DAMPING] *= 0.1 + 3 * (rand_r(&seed) / (double)RAND_MAX);
		spec_of(&s, ks[n % 7], &d);
		s.kpx *= 0.2 + 3 * (rand_r(&seed) / (double)RAND_MAX);
		assert_int_equal(td_primary_model(&d, &s, &m), 0);
		for (double mph = 1; mph < 1000; mph *= 1.3) {
			double v = mph / TD_MPH_PER_INS;
			int a = td_primary_unstable(&m, v);
			int b = ref_unstable_count(&d, &s, v);
			if (a != b)
				fail_msg("design %d at %g mph: Routh %d, eigenvalues %d",
				    n, mph, a, b);
			seen4 |= a >= 4;
		}
	}
	/* a second pair crosses above the onset in some of them */
	assert_true(seen4);
}

/* A design drawn from x0.3 to x3 of Table 1 in every input, with a
 * truck yaw radius of 30 to 45 in and a primary from 3000 to 3e6 lb/in;
 * 0 when its split is invalid. */
static int
draw(unsigned *seed, struct td_design *d, struct td_primary_spec *s)
{
	td_design_default(d);
	for (int i = 0; i < TD_NPARAM; i++)
		if (i != TD_P_LEVEL_VALVES)
			d->v[i] *= pow(10, rand_r(seed) / (double)RAND_MAX - 0.5);
	d->v[TD_P_TRUCK_YAW_RADIUS] = 30 + 15 * (rand_r(seed) / (double)RAND_MAX);
	spec_of(s, 3000 * pow(10, 3 * (rand_r(seed) / (double)RAND_MAX)), d);
	s->kpx *= pow(10, rand_r(seed) / (double)RAND_MAX - 0.5);
	return d->v[TD_P_UNSPRUNG_WEIGHT] < d->v[TD_P_TRUCK_WEIGHT] &&
	    td_primary_frame_inertia(d, s) > 0;
}

/* Every band edge found is an edge of the eigenvalues: stable just on one
 * side, unstable on the other, at the same speed to 1e-9; designs with
 * two and three bands among them. */
static void
test_band_edges(void **state)
{
	unsigned seed = 1;
	int closed = 0, three = 0;

	(void)state;
	for (int n = 0; n < 400; n++) {
		struct td_design d;
		struct td_primary_spec s;
		struct td_primary m;
		double e[TD_PRIMARY_MAX_EDGES], w;
		int below, ne;
		if (!draw(&seed, &d, &s))
			continue;
		assert_int_equal(td_primary_model(&d, &s, &m), 0);
		ne = td_primary_bands(&m, e, TD_PRIMARY_MAX_EDGES, &w, &below);
		if (below)
			continue;
		for (int i = 0; i < ne; i++) {
			double hz, ref = ref_edge(&d, &s, e[i] * 0.9999, e[i] * 1.0001, &hz);
			if (!(fabs(ref - e[i]) <= 1e-9 * ref))
				fail_msg("design %d edge %d: %.12g against %.12g", n, i,
				    e[i], ref);
			assert_int_equal(ref_unstable_count(&d, &s, e[i] * 0.9999) == 0,
			    i % 2 == 0);
			assert_int_equal(ref_unstable_count(&d, &s, e[i] * 1.0001) == 0,
			    i % 2 == 1);
		}
		closed += ne >= 2;
		three += ne >= 5;
	}
	assert_true(closed >= 10);
	assert_true(three >= 1);
}

/* The bands of a dense scan of Routh's count, 1000 speeds a decade:
 * edges[] as td_primary_bands gives them, each to within a step. */
static int
dense_bands(const struct td_primary *m, double edges[], int max)
{
	double v0 = TD_PRIMARY_FLOOR_MPH / TD_MPH_PER_INS;
	double top = TD_PRIMARY_TOP_MPH / TD_MPH_PER_INS;
	double step = pow(10, 1.0 / 1000);
	int n = 0, unstable = td_primary_unstable(m, v0) > 0;

	if (unstable)
		edges[n++] = v0;
	for (double v = v0 * step; v < top && n < max; v *= step) {
		int c = td_primary_unstable(m, v);
		if (c >= 0 && (c > 0) != unstable) {
			edges[n++] = v;
			unstable = c > 0;
		}
	}
	return n;
}

/* The search finds the bands and the stable windows narrower than its
 * grid's step of 10 %: those of a dense scan, on 2000 drawn designs, of
 * which more than five have such a narrow band or window (the grid
 * alone misses them). */
static void
test_narrow_bands(void **state)
{
	unsigned seed = 11;
	int narrow = 0;

	(void)state;
	for (int n = 0; n < 2000; n++) {
		struct td_design d;
		struct td_primary_spec s;
		struct td_primary m;
		double e[TD_PRIMARY_MAX_EDGES], de[TD_PRIMARY_MAX_EDGES], w;
		int below, ne, nd;
		if (!draw(&seed, &d, &s))
			continue;
		assert_int_equal(td_primary_model(&d, &s, &m), 0);
		ne = td_primary_bands(&m, e, TD_PRIMARY_MAX_EDGES, &w, &below);
		nd = dense_bands(&m, de, TD_PRIMARY_MAX_EDGES);
		if (ne != nd)
			fail_msg("design %d: %d edges, the dense scan %d", n, ne, nd);
		for (int i = 0; i < ne; i++) {
			if (!(e[i] <= de[i] && e[i] >= de[i] / pow(10, 1.0 / 1000)))
				fail_msg("design %d edge %d: %.6g mph, the dense scan "
				    "%.6g", n, i, e[i] * TD_MPH_PER_INS,
				    de[i] * TD_MPH_PER_INS);
			if (i > 0 && e[i] < e[i - 1] * pow(10, 1.0 / TD_PRIMARY_GRID))
				narrow++;
		}
	}
	assert_true(narrow > 5);
}

/* With the mass split leaving the frame no yaw inertia the model is not
 * made: Table 1's 30 in keeps the frame 5.5 %, 27 in leaves it none. */
static void
test_frame_inertia(void **state)
{
	struct td_design d;
	struct td_primary_spec s;
	struct td_primary m;
	double it;

	(void)state;
	td_design_default(&d);
	spec_of(&s, 15000, &d);
	it = d.v[TD_P_TRUCK_WEIGHT] / 386 * 900;
	assert_true(fabs(td_primary_frame_inertia(&d, &s) / it - 0.055) < 0.001);
	d.v[TD_P_TRUCK_YAW_RADIUS] = 36;
	assert_true(fabs(td_primary_frame_inertia(&d, &s) /
	    (d.v[TD_P_TRUCK_WEIGHT] / 386 * 36 * 36) - 0.34) < 0.005);
	d.v[TD_P_TRUCK_YAW_RADIUS] = 29.15;
	assert_true(td_primary_frame_inertia(&d, &s) <= 0);
	assert_int_equal(td_primary_model(&d, &s, &m), -1);
	d.v[TD_P_TRUCK_YAW_RADIUS] = 29.17;
	assert_int_equal(td_primary_model(&d, &s, &m), 0);
}

/* The least damping ratio of the twelve roots, as the plot and the
 * editor's modes find it (the state matrix, and the polynomial's roots),
 * is the eigenvalues' of the matrix written here. */
static void
test_least_damping(void **state)
{
	struct td_design d;
	struct td_primary_spec s;
	struct td_primary m;
	double v[5] = { 300, 1500, 2700, 3500, 8000 }, z[5];

	(void)state;
	td_design_default(&d);
	d.v[TD_P_TRUCK_YAW_RADIUS] = 36;
	spec_of(&s, 15000, &d);
	assert_int_equal(td_primary_model(&d, &s, &m), 0);
	td_primary_damping_curve(&m, v, 5, z);
	for (int k = 0; k < 5; k++) {
		struct ref r;
		double complex ev[12];
		double want = INFINITY;
		ref_model(&d, &s, v[k], &r);
		ref_eigen(&r, ev);
		for (int i = 0; i < 12; i++)
			if (-creal(ev[i]) / cabs(ev[i]) < want)
				want = -creal(ev[i]) / cabs(ev[i]);
		if (!(fabs(z[k] - want) < 1e-6) ||
		    !(fabs(td_primary_least_damping(&d, &s, v[k]) - want) < 1e-9))
			fail_msg("at %g in/s: %.9g and %.9g against %.9g", v[k], z[k],
			    td_primary_least_damping(&d, &s, v[k]), want);
	}
	/* unstable above 155.600 mph (2738.55 in/s), stable below */
	assert_true(z[1] > 0 && z[3] < 0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_issue_checks),
		cmocka_unit_test(test_bogie_facts),
		cmocka_unit_test(test_rigid_limit),
		cmocka_unit_test(test_rigid_reduction),
		cmocka_unit_test(test_count_every_root),
		cmocka_unit_test(test_band_edges),
		cmocka_unit_test(test_narrow_bands),
		cmocka_unit_test(test_frame_inertia),
		cmocka_unit_test(test_least_damping),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
