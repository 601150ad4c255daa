#include <math.h>

#include "td_poly.h"

double
td_poly_eval(const double *c, int deg, double x)
{
	double y = c[deg];
	for (int i = deg - 1; i >= 0; i--)
		y = y * x + c[i];
	return y;
}

static int
true_degree(const double *c, int deg)
{
	while (deg > 0 && c[deg] == 0.0)
		deg--;
	return deg;
}

double
td_poly_root_bound(const double *c, int deg)
{
	double m = 0;

	deg = true_degree(c, deg);
	if (deg == 0)
		return 0;
	for (int i = 0; i < deg; i++) {
		double r = fabs(c[i] / c[deg]);
		if (r > m)
			m = r;
	}
	return 1 + m;
}

/* The one root of a polynomial that is monotone on [a, b] with
 * fa = p(a) and fb = p(b) of opposite signs.  Newton steps are taken
 * only while they stay inside the shrinking bracket. */
static double
bracketed_root(const double *c, const double *dc, int deg, double a,
    double b, double fa)
{
	double x = 0.5 * (a + b);

	for (int it = 0; it < 200; it++) {
		double f = td_poly_eval(c, deg, x);
		double df = td_poly_eval(dc, deg - 1, x);
		double nx;

		if (f == 0)
			return x;
		if ((f < 0) == (fa < 0)) {
			a = x;
			fa = f;
		} else {
			b = x;
		}
		nx = df != 0 ? x - f / df : a;
		if (!(nx > a && nx < b))
			nx = 0.5 * (a + b);
		if (nx == x || b - a <= 4e-16 * fabs(nx))
			return nx;
		/* When Newton barely moves, its next step is below rounding. */
		if (fabs(nx - x) <= 1e-15 * fabs(nx)) {
			double fn = td_poly_eval(c, deg, nx);
			if (fn == 0 || (fn < 0) != (f < 0) || fabs(fn) >= fabs(f))
				return nx;
		}
		x = nx;
	}
	return x;
}

int
td_poly_roots(const double *c, int deg, double lo, double hi, double *roots)
{
	double dc[TD_POLY_MAXDEG];
	double cut[TD_POLY_MAXDEG + 1];
	int ncut, nroot = 0;
	double a, fa;

	deg = true_degree(c, deg);
	if (deg <= 0 || !(lo < hi))
		return 0;
	if (deg == 1) {
		double x = -c[0] / c[1];
		if (x > lo && x < hi)
			roots[nroot++] = x;
		return nroot;
	}

	for (int i = 1; i <= deg; i++)
		dc[i - 1] = i * c[i];
	/* Turning points split (lo, hi) into monotone pieces. */
	ncut = td_poly_roots(dc, deg - 1, lo, hi, cut);
	cut[ncut++] = hi;

	/* Walk the pieces keeping the sign of the last non-zero value, so a
	 * root that falls exactly on a turning point (an odd multiple root)
	 * still counts as a crossing. */
	a = lo;
	fa = td_poly_eval(c, deg, a);
	{
		double pending = NAN;
		for (int i = 0; i < ncut; i++) {
			double b = cut[i];
			double fb = td_poly_eval(c, deg, b);
			if (fb == 0 && i < ncut - 1) {
				if (fa != 0 && isnan(pending))
					pending = b;
				a = b;
				continue;
			}
			if (fa != 0 && fb != 0 && (fa < 0) != (fb < 0)) {
				if (!isnan(pending))
					roots[nroot++] = pending;
				else
					roots[nroot++] = bracketed_root(c, dc,
					    deg, a, b, td_poly_eval(c, deg, a));
			}
			pending = NAN;
			if (fb != 0 || fa == 0)
				fa = fb;
			a = b;
		}
	}
	return nroot;
}
