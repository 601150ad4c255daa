/* The rigid-frame truck's 12x12 state matrix and its modes (GSL): the
 * root locus, the plot's least damped mode, each root named by the body
 * that carries most of its kinetic energy. */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>

#include "td_eig.h"
#include "td_physics.h"
#include "td_primary.h"

/* The 12x12 state matrix x' = A x, x = (q, q'), q = (y1, psi1, y2, psi2,
 * y_f, psi_f), at speed v > 0 in/s; -1 when the split is invalid. */
static int
td_primary_state_matrix(const struct td_design *d,
    const struct td_primary_spec *s, double v, double a[12][12])
{
	struct td_primary_terms t;
	double k[6][6] = { { 0 } }, c[6][6] = { { 0 } }, m[6];
	double ky, kx, f;

	if (td_primary_terms(d, s, &t) != 0 || !(v > 0))
		return -1;
	ky = 2 * t.kpy;
	kx = 2 * t.kpx * t.d1 * t.d1;
	f = t.f;
	m[0] = m[2] = t.mw;
	m[1] = m[3] = t.iw;
	m[4] = t.mf;
	m[5] = t.jf;
	for (int i = 0; i < 2; i++) {
		double x = i ? -t.b : t.b;
		int y = 2 * i, p = 2 * i + 1;
		k[y][y] += ky;
		k[y][4] -= ky;
		k[y][5] -= ky * x;
		c[y][y] += 2 * f / v;
		k[y][p] -= 2 * f;
		k[p][p] += kx;
		k[p][5] -= kx;
		c[p][p] += 2 * f * t.a * t.a / v;
		k[p][y] += 2 * f * t.a * t.lambda / t.r;
		k[4][y] -= ky;
		k[4][4] += ky;
		k[4][5] += ky * x;
		k[5][y] -= ky * x;
		k[5][4] += ky * x;
		k[5][5] += ky * x * x + kx;
		k[5][p] -= kx;
	}
	k[4][4] += t.ky;
	c[4][4] += t.dy;
	k[5][5] += t.kth;
	c[5][5] += t.dth;
	for (int i = 0; i < 12; i++)
		for (int j = 0; j < 12; j++)
			a[i][j] = 0;
	for (int i = 0; i < 6; i++) {
		a[i][6 + i] = 1;
		for (int j = 0; j < 6; j++) {
			a[6 + i][j] = -k[i][j] / m[i];
			a[6 + i][6 + j] = -c[i][j] / m[i];
		}
	}
	return 0;
}

static int
cmp_mode(const void *pa, const void *pb)
{
	const struct td_primary_mode *x = pa, *y = pb;

	if (creal(x->ev) != creal(y->ev))
		return creal(x->ev) < creal(y->ev) ? -1 : 1;
	if (cimag(x->ev) != cimag(y->ev))
		return cimag(x->ev) < cimag(y->ev) ? -1 : 1;
	return 0;
}

int
td_primary_modes(const struct td_design *d, const struct td_primary_spec *s,
    double v, struct td_primary_mode modes[12])
{
	struct td_primary_terms t;
	double a[12][12], mass[6];
	double complex ev[12], vec[144];

	if (td_primary_state_matrix(d, s, v, a) != 0)
		return -1;
	td_primary_terms(d, s, &t);
	mass[0] = mass[2] = t.mw;
	mass[1] = mass[3] = t.iw;
	mass[4] = t.mf;
	mass[5] = t.jf;
	if (td_eig_vectors(&a[0][0], 12, ev, vec) != 0)
		return -1;
	for (int i = 0; i < 12; i++) {
		double e[3] = { 0, 0, 0 }, sum;
		int best = 0;
		/* kinetic energy of each body: the velocities are rows 6..11 */
		for (int q = 0; q < 6; q++) {
			double vq = cabs(vec[(6 + q) * 12 + i]);
			e[q < 2 ? 0 : q < 4 ? 1 : 2] += mass[q] * vq * vq;
		}
		sum = e[0] + e[1] + e[2];
		for (int b = 1; b < 3; b++)
			if (e[b] > e[best])
				best = b;
		modes[i].ev = ev[i];
		modes[i].body = (enum td_body)best;
		modes[i].share = sum > 0 ? e[best] / sum : 0;
		if (e[0] + e[1] > e[2] && fabs(e[0] - e[1]) <= 0.1 * (e[0] + e[1])) {
			modes[i].body = TD_BODY_WHEELSETS;
			modes[i].share = (e[0] + e[1]) / sum;
		}
	}
	qsort(modes, 12, sizeof(modes[0]), cmp_mode);
	return 12;
}

double
td_primary_least_damping(const struct td_design *d,
    const struct td_primary_spec *s, double v)
{
	double a[12][12], z = INFINITY;
	double complex ev[12];

	if (td_primary_state_matrix(d, s, v, a) != 0 ||
	    td_eig_values(&a[0][0], 12, ev) != 0)
		return NAN;
	for (int i = 0; i < 12; i++) {
		double mag = cabs(ev[i]);
		double zi = mag > 0 ? -creal(ev[i]) / mag : 0;
		if (zi < z)
			z = zi;
	}
	return z;
}

void
td_primary_damping_curve(const struct td_primary *m, const double *v, int n,
    double *zeta)
{
	gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(13);
	gsl_error_handler_t *old = gsl_set_error_handler_off();

	for (int k = 0; k < n; k++) {
		double c[13], z[24], best = INFINITY;
		td_primary_poly(m, v[k], c);
		zeta[k] = NAN;
		if (!w || !(c[12] != 0) || gsl_poly_complex_solve(c, 13, w, z) != 0)
			continue;
		/* the damping ratio does not depend on the eigenvalue's scale */
		for (size_t i = 0; i < 12; i++) {
			double mag = hypot(z[2 * i], z[2 * i + 1]);
			double zi = mag > 0 ? -z[2 * i] / mag : 0;
			if (zi < best)
				best = zi;
		}
		zeta[k] = best;
	}
	gsl_set_error_handler(old);
	gsl_poly_complex_workspace_free(w);
}

const char *
td_body_name(enum td_body b)
{
	static const char *const names[] = {
		"leading_wheelset", "trailing_wheelset", "frame", "wheelsets",
	};
	return names[b];
}
