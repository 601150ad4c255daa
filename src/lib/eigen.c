/* The 4x4 state matrix of Eq. 19-20 and its eigenvalues (GSL), an
 * independent check on the Routh-Hurwitz critical speed. */
#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>

#include "td_eig.h"
#include "td_physics.h"
#include "td_primary.h"

#define V(d, p) ((d)->v[TD_P_##p])

void
td_state_matrix(const struct td_design *d, double v, double m[4][4])
{
	struct td_truck t;
	double bigA, bigB;

	td_truck_terms(d, &t);
	bigA = 4 * t.f + v * V(d, LATERAL_DAMPING);
	bigB = 4 * t.f * (t.a * t.a + t.b * t.b) + v * V(d, YAW_DAMPING);

	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			m[i][j] = 0;
	m[0][2] = 1;
	m[1][3] = 1;
	/* M_t y'' = -(A/V) y' - K_Y y + 4F theta */
	m[2][0] = -V(d, LATERAL_SPRING_RATE) * t.imt;
	m[2][1] = 4 * t.f * t.imt;
	m[2][2] = -bigA * t.imt / v;
	/* I_t theta'' = -(B/V) theta' - K_theta theta - 4F (a lambda / r) y */
	m[3][0] = -4 * t.f * t.kappa * t.iit;
	m[3][1] = -V(d, YAW_SPRING_RATE) * t.iit;
	m[3][3] = -bigB * t.iit / v;
}

/* At low speed the creep terms 4F/V make the state matrix stiff: two
 * eigenvalues grow as 1/V (the creep modes) and two shrink as V (the
 * slow modes), and a dense solver loses the small ones in the rounding of
 * the large ones (at 1e-6 mph it found a positive real part the model
 * does not have; near 1e-300 mph 1/V overflows).  Below TD_EIG_SCALED_V
 * the four roots of the characteristic polynomial
 *   (M l^2 + (A/V) l + K_y)(I l^2 + (B/V) l + K_theta) + 16 F^2 kappa = 0
 * are found in scaled variables, with no 1/V: the slow ones as l = V mu,
 *   S(mu) = (M V^2 mu^2 + A mu + K_y)(I V^2 mu^2 + B mu + K_theta)
 *           + 16 F^2 kappa = 0,
 * by Newton's method from the roots of its limit V -> 0 (a quadratic),
 * and the fast ones as l = nu / V from the quadratic that is left when the
 * slow pair is divided out (the sum and the product of the four roots):
 *   nu^2 + (c3 + V^2 (mu1 + mu2)) nu + c0 / (mu1 mu2) = 0,
 * c3 = (M B + I A) / (M I), c0 = (K_y K_theta + 16 F^2 kappa) / (M I). */
#define TD_EIG_SCALED_V (1.0 / TD_MPH_PER_INS) /* 1 mph */

struct scaled {
	double complex lam[4];
	/* the first row of the system over 4F: |theta / y| = |r1| / 4F, as
	 * numerator and denominator (no overflow for a fast root) */
	double r1num[4], r1den[4];
};

/* a x^2 + b x + c = 0 without cancellation; complex roots as a pair */
static void
quadratic(double a, double complex b, double complex c, double complex x[2])
{
	double complex s = csqrt(b * b - 4 * a * c), q;

	q = creal(conj(b) * s) >= 0 ? -(b + s) / 2 : -(b - s) / 2;
	x[0] = q / a;
	x[1] = q != 0 ? c / q : 0;
}

static int
scaled_roots(const struct td_design *d, double v, struct scaled *sc)
{
	struct td_truck t;
	double ky = V(d, LATERAL_SPRING_RATE), kt = V(d, YAW_SPRING_RATE);
	double a, b, c, v2 = v * v;
	double complex mu[2] = { 0, 0 }, nu[2], q[2];

	td_truck_terms(d, &t);
	a = 4 * t.f + v * V(d, LATERAL_DAMPING);
	b = 4 * t.f * (t.a * t.a + t.b * t.b) + v * V(d, YAW_DAMPING);
	c = 16 * t.f * t.f * t.kappa;
	/* S's limit: (A mu + K_y)(B mu + K_theta) + c */
	quadratic(a * b, a * kt + b * ky, ky * kt + c, q);
	for (int k = 0; k < 2; k++) {
		double complex m = q[k];
		int it;
		if (k == 1 && cimag(mu[0]) != 0) {
			mu[1] = conj(mu[0]); /* a pair: the conjugate */
			break;
		}
		for (it = 0; it < 100; it++) {
			double complex p1 = t.mt * v2 * m * m + a * m + ky;
			double complex p2 = t.it * v2 * m * m + b * m + kt;
			double complex ds = (2 * t.mt * v2 * m + a) * p2 +
			    p1 * (2 * t.it * v2 * m + b);
			double complex step = ds != 0 ? (p1 * p2 + c) / ds : 0;
			m -= step;
			if (!(cabs(step) > 4 * DBL_EPSILON * cabs(m)))
				break;
		}
		if (it == 100 || !isfinite(creal(m)) || !isfinite(cimag(m)))
			return -1;
		/* a root found twice is not two roots */
		if (k == 1 && cabs(m - mu[0]) <= 1e-6 * cabs(m))
			return -1;
		/* a real pair stays real: Newton from a real start is real */
		mu[k] = m;
	}
	quadratic(1, (t.mt * b + t.it * a) / (t.mt * t.it) + v2 * (mu[0] + mu[1]),
	    (ky * kt + c) / (t.mt * t.it) / (mu[0] * mu[1]), nu);
	for (int k = 0; k < 2; k++) {
		double complex m = mu[k], n = nu[k];
		sc->lam[k] = v * m;
		sc->lam[2 + k] = n / v;
		sc->r1num[k] = cabs(t.mt * v2 * m * m + a * m + ky);
		sc->r1den[k] = 4 * t.f;
		sc->r1num[2 + k] = cabs(t.mt * n * n + a * n + v2 * ky);
		sc->r1den[2 + k] = 4 * t.f * v2;
	}
	for (int k = 0; k < 4; k++)
		if (!isfinite(creal(sc->lam[k])) || !isfinite(cimag(sc->lam[k])))
			return -1;
	return 0;
}

static int
cmp_ev(const void *pa, const void *pb)
{
	const double complex *x = pa, *y = pb;
	if (cimag(*x) != cimag(*y))
		return cimag(*x) < cimag(*y) ? -1 : 1;
	if (creal(*x) != creal(*y))
		return creal(*x) < creal(*y) ? -1 : 1;
	return 0;
}

int
td_eigenvalues(const struct td_design *d, double v, double complex ev[4])
{
	double m[4][4];

	if (!(v > 0))
		return -1;
	if (v < TD_EIG_SCALED_V) {
		struct scaled sc;
		/* (a root Newton's method cannot separate: the dense solver) */
		if (scaled_roots(d, v, &sc) == 0) {
			for (int i = 0; i < 4; i++)
				ev[i] = sc.lam[i];
			qsort(ev, 4, sizeof(ev[0]), cmp_ev);
			return 0;
		}
	}
	td_state_matrix(d, v, m);
	if (td_eig_values(&m[0][0], 4, ev) != 0)
		return -1;
	qsort(ev, 4, sizeof(ev[0]), cmp_ev);
	return 0;
}

const char *
td_mode_name(enum td_mode_kind k)
{
	static const char *const names[] = { "hunting", "lateral", "yaw" };
	return names[k];
}

/* The least damped oscillatory mode is the hunting mode; then hunting
 * first, lateral, yaw: a stable order for output. */
static void
name_hunting(struct td_mode *modes, int n)
{
	int hunt = -1;

	for (int i = 0; i < n; i++)
		if (modes[i].oscillatory &&
		    (hunt < 0 || modes[i].damping_ratio < modes[hunt].damping_ratio))
			hunt = i;
	if (hunt >= 0)
		modes[hunt].kind = TD_MODE_HUNTING;
	for (int i = 1; i < n; i++)
		for (int j = i; j > 0 && modes[j].kind < modes[j - 1].kind; j--) {
			struct td_mode tmp = modes[j];
			modes[j] = modes[j - 1];
			modes[j - 1] = tmp;
		}
}

/* td_modes below TD_EIG_SCALED_V: lateral or yaw by |y| against
 * |theta| b, from the first row of the system. */
static int
scaled_modes(const struct td_design *d, double v, struct td_mode *modes)
{
	struct scaled sc;
	struct td_truck t;
	int n = 0;

	if (scaled_roots(d, v, &sc) != 0)
		return -1;
	td_truck_terms(d, &t);
	for (int i = 0; i < 4; i++) {
		double re = creal(sc.lam[i]), im = cimag(sc.lam[i]);
		double mag = cabs(sc.lam[i]);
		if (im < 0)
			continue; /* the conjugate of a pair already listed */
		modes[n].re = re;
		modes[n].im = im;
		modes[n].frequency_hz = im / (2 * TD_PI);
		modes[n].damping_ratio = mag > 0 ? -re / mag : 0;
		modes[n].oscillatory = im > 0;
		modes[n].kind = sc.r1num[i] * t.b <= sc.r1den[i] ? TD_MODE_LATERAL :
		    TD_MODE_YAW;
		n++;
	}
	name_hunting(modes, n);
	return n;
}

int
td_modes(const struct td_design *d, double v, struct td_mode *modes)
{
	double m[4][4];
	double complex ev[4], vec[16];
	struct td_truck t;
	int n = 0;

	if (!(v > 0))
		return -1;
	td_truck_terms(d, &t);
	if (v < TD_EIG_SCALED_V && (n = scaled_modes(d, v, modes)) > 0)
		return n;
	n = 0;
	td_state_matrix(d, v, m);
	if (td_eig_vectors(&m[0][0], 4, ev, vec) != 0)
		return -1;
	for (int i = 0; i < 4; i++) {
		double re = creal(ev[i]), im = cimag(ev[i]), mag;
		double y, th;
		if (im < 0)
			continue; /* the conjugate of a pair already listed */
		mag = hypot(re, im);
		y = cabs(vec[0 * 4 + i]);
		th = cabs(vec[1 * 4 + i]) * t.b;
		modes[n].re = re;
		modes[n].im = im;
		modes[n].frequency_hz = im / (2 * TD_PI);
		modes[n].damping_ratio = mag > 0 ? -re / mag : 0;
		modes[n].oscillatory = im > 0;
		modes[n].kind = y >= th ? TD_MODE_LATERAL : TD_MODE_YAW;
		n++;
	}
	name_hunting(modes, n);
	return n;
}

/* The least damping ratio of the 2-DOF truck from the roots of its
 * characteristic polynomial, det(s^2 I + s C + K) of the state matrix's
 * blocks (a quartic whose companion matrix is already in Hessenberg form:
 * the plot's damping curve asks for it at every point, and this is about
 * a third of the eigen solver's work); NAN when the solver fails.  The
 * eigenvalues of td_modes check it (tests/unit/lib/70-stability.c). */
static double
least_damping_quartic(const struct td_design *d, double v)
{
	double m[4][4], c[5], r[8], z = INFINITY;
	double c11, c22, k11, k12, k21, k22;
	gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(5);
	gsl_error_handler_t *old;
	int rc;

	if (!w)
		return NAN;
	td_state_matrix(d, v, m);
	c11 = -m[2][2];
	c22 = -m[3][3];
	k11 = -m[2][0];
	k12 = -m[2][1];
	k21 = -m[3][0];
	k22 = -m[3][1];
	c[0] = k11 * k22 - k12 * k21;
	c[1] = c11 * k22 + c22 * k11;
	c[2] = k11 + k22 + c11 * c22;
	c[3] = c11 + c22;
	c[4] = 1;
	old = gsl_set_error_handler_off();
	rc = gsl_poly_complex_solve(c, 5, w, r);
	gsl_set_error_handler(old);
	gsl_poly_complex_workspace_free(w);
	if (rc != 0)
		return NAN;
	for (size_t i = 0; i < 4; i++) {
		/* The companion matrix's QR is backward stable for the matrix,
		 * not for coefficients of such different sizes: Newton's method
		 * on the quartic itself, in long double, polishes each root to
		 * the accuracy of its coefficients. */
		long double complex x = r[2 * i] + I * r[2 * i + 1];
		double mag, zi;
		for (int it = 0; it < 3; it++) {
			long double complex p = 1, dp = 0;
			for (int k = 3; k >= 0; k--) {
				dp = dp * x + p;
				p = p * x + c[k];
			}
			if (dp == 0)
				break;
			x -= p / dp;
		}
		mag = hypot((double)creall(x), (double)cimagl(x));
		zi = mag > 0 ? -(double)creall(x) / mag : 0;
		if (zi < z)
			z = zi;
	}
	return z;
}

double
td_least_damping(const struct td_design *d, double v)
{
	struct td_mode modes[4];
	struct td_primary_spec s;
	int n;
	double z = INFINITY;

	/* the rigid-frame truck: every one of its twelve roots */
	if (td_primary_spec_of(d, &s))
		return td_primary_least_damping(d, &s, v);
	/* above the creep speeds the eigenvalues alone serve; below, the
	 * scaled roots of td_modes */
	if (v >= TD_EIG_SCALED_V)
		return least_damping_quartic(d, v);
	n = td_modes(d, v, modes);
	for (int i = 0; i < n; i++)
		if (modes[i].damping_ratio < z)
			z = modes[i].damping_ratio;
	return n > 0 ? z : NAN;
}
