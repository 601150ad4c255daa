/* The rigid-frame truck's unstable speed bands: its characteristic
 * polynomial at a speed (made in primary.c), Routh's count of its roots
 * in the right half plane, and the search for every speed where that
 * changes. */
#include <math.h>
#include <stdlib.h>

#include "td_physics.h"
#include "td_primary.h"

void
td_primary_poly(const struct td_primary *m, double v, double c[13])
{
	double u = v / m->vscale;

	for (int i = 0; i <= 12; i++) {
		const double *q = m->q[i];
		c[i] = (((((q[6] * u + q[5]) * u + q[4]) * u + q[3]) * u + q[2]) *
		    u + q[1]) * u + q[0];
	}
}

/* The Routh array's first column, rows s^12 to s^0, into col[]; *aux
 * the second entry of the s^2 row.  Returns 0, or -1 at a zero in the
 * first column. */
static int
routh(const double c[13], double col[13], double *aux)
{
	/* three rows in turn: the two above and the new one */
	double buf[3][8], *r0 = buf[0], *r1 = buf[1], *nr = buf[2];
	int n0 = 7, n1 = 6;

	for (int k = 0; k < 7; k++) {
		r0[k] = c[12 - 2 * k];
		r1[k] = k < 6 ? c[11 - 2 * k] : 0;
	}
	r0[7] = r1[7] = r1[6] = 0;
	col[0] = r0[0];
	col[1] = r1[0];
	*aux = 0;
	for (int row = 2; row <= 12; row++) {
		double p = r1[0], f, *t;
		int nn = n0 - 1;
		if (!(p != 0) || !isfinite(p))
			return -1;
		f = r0[0] / p;
		for (int k = 0; k < nn; k++)
			nr[k] = r0[k + 1] - f * r1[k + 1];
		for (int k = nn; k < 8; k++)
			nr[k] = 0;
		t = r0;
		r0 = r1;
		r1 = nr;
		nr = t;
		n0 = n1;
		n1 = nn;
		col[row] = r1[0];
		if (row == 10)
			*aux = r1[1];
	}
	return isfinite(col[12]) && col[12] != 0 ? 0 : -1;
}

/* Routh's count at v, and the Hurwitz determinant of order 11 (the
 * product of the column from the s^11 row to the s^1 row) up to a
 * positive factor into *g: a polynomial in the speed that vanishes where
 * a pair of roots lies on the imaginary axis.  -1 (and *g = 0) when a
 * zero in the column leaves it undecided. */
static int
routh_count(const struct td_primary *m, double v, long double *g)
{
	double c[13], col[13], aux;
	int n = 0;

	td_primary_poly(m, v, c);
	if (routh(c, col, &aux) != 0) {
		if (g)
			*g = 0;
		return -1;
	}
	for (int k = 0; k < 12; k++)
		n += (col[k] > 0) != (col[k + 1] > 0);
	if (g) {
		long double p = 1;
		for (int k = 1; k <= 11; k++)
			p *= col[k];
		*g = p;
	}
	return n;
}

int
td_primary_unstable(const struct td_primary *m, double v)
{
	return routh_count(m, v, NULL);
}

/* At a speed where a pair of roots lies on the imaginary axis, its
 * frequency (rad/s) from the auxiliary polynomial of the Routh array;
 * 0 when there is none. */
static double
td_primary_crossing_omega(const struct td_primary *m, double v)
{
	double c[13], col[13], aux, w2;

	td_primary_poly(m, v, c);
	routh(c, col, &aux);
	/* the s^2 row, r s^2 + aux, holds the pair on the axis */
	w2 = col[10] != 0 ? aux / col[10] : 0;
	return w2 > 0 && isfinite(w2) ? sqrt(w2) * m->ws : 0;
}

/* The count at v, stepping off a boundary that leaves it undecided, and
 * the Hurwitz determinant there. */
static int
count_at(const struct td_primary *m, double v, long double *g)
{
	int n = routh_count(m, v, g);

	for (int k = 1; n < 0 && k < 8; k++)
		n = routh_count(m, v * (1 + k * 1e-14), g);
	if (n < 0 && g)
		*g = 0;
	return n < 0 ? 0 : n;
}

/* The edge in (lo, hi), where the truck is stable at lo exactly when
 * lo_stable and unstable at hi, or the other way round: the bracket is
 * kept by Routh's count, and shrunk by the Illinois form of regula falsi
 * on the Hurwitz determinant (a bisection every eighth step, or where
 * that gives no point inside), down to adjacent doubles.  Returns the
 * first speed on the unstable side. */
static double
edge(const struct td_primary *m, double lo, long double glo, double hi,
    long double ghi, int lo_stable)
{
	int side = 0;

	for (int i = 0; i < 200; i++) {
		double mid = 0.5 * (lo + hi), x = mid;
		long double gx;
		if (!(mid > lo && mid < hi))
			break;
		if (glo != 0 && ghi != 0 && (glo < 0) != (ghi < 0) && i % 8 != 7) {
			x = (double)(lo - glo * ((long double)hi - lo) / (ghi - glo));
			if (!(x > lo && x < hi))
				x = mid;
		}
		if ((count_at(m, x, &gx) == 0) == lo_stable) {
			lo = x;
			glo = gx;
			if (side == -1)
				ghi *= 0.5L;
			side = -1;
		} else {
			hi = x;
			ghi = gx;
			if (side == 1)
				glo *= 0.5L;
			side = 1;
		}
	}
	return lo_stable ? hi : lo;
}

/* A speed of the search: its count of unstable roots, its Hurwitz
 * determinant and that determinant's binary logarithm, roughly. */
struct pt {
	double v;
	long double g;
	double l;
	int n;
};

struct scan {
	const struct td_primary *m;
	double *edges;
	int max, n;
	double onset_w;
};

static struct pt
pt_at(const struct td_primary *m, double v)
{
	struct pt p;
	int e;
	long double f;

	p.v = v;
	p.n = count_at(m, v, &p.g);
	/* log2 |g| to within a tenth of a bit: enough to see a dip */
	f = frexpl(fabsl(p.g), &e);
	p.l = p.g != 0 ? e + 2 * (double)f - 2 : -1e4;
	return p;
}

/* A dip of |g| at b between a and c (equal steps in log v, one count on
 * all three): a second difference of log2 |g| above half a bit.  Two
 * roots of g between a and c (a pair of roots crossing into the right
 * half plane and back, or out and in again: a band narrower than the
 * step) add at least 2 log2 3 = 3.2 bits at the nearer point, however
 * close together they are; the smooth part of g adds little, and less
 * at every finer step.  Other roots of g close by can hide a dip, and
 * so the steps beside a crossing are looked at more finely too. */
#define TD_PRIMARY_KINK 0.5
static int
dip(const struct pt *a, const struct pt *b, const struct pt *c)
{
	return a->n == b->n && b->n == c->n &&
	    a->l - 2 * b->l + c->l > TD_PRIMARY_KINK;
}

static void
found(struct scan *sc, const struct pt *a, const struct pt *b)
{
	double e;

	if (sc->n >= sc->max)
		return;
	e = edge(sc->m, a->v, a->g, b->v, b->g, a->n == 0);
	if (sc->n == 0)
		sc->onset_w = td_primary_crossing_omega(sc->m, e);
	sc->edges[sc->n++] = e;
}

#define TD_PRIMARY_DEPTH 6
static void refine(struct scan *sc, const struct pt *a, const struct pt *b,
    int depth);

/* Between a and b, neighbours of the search, with left and right their
 * outer neighbours at the same step: a crossing pinned where the count
 * changes by one pair and the determinant by sign; a finer look where
 * more may hide.  At the grid's own step every change of the count and
 * its neighbours are looked at more finely. */
static void
span(struct scan *sc, const struct pt *left, const struct pt *a,
    const struct pt *b, const struct pt *right, int depth)
{
	int single = abs(a->n - b->n) == 2 && (a->g < 0) != (b->g < 0);
	int grid = depth == TD_PRIMARY_DEPTH;

	if (depth > 0 && ((a->n != b->n && (grid || !single)) ||
	    (grid && (left->n != a->n || right->n != b->n)) ||
	    dip(left, a, b) || dip(a, b, right))) {
		refine(sc, a, b, depth - 1);
		return;
	}
	if ((a->n == 0) != (b->n == 0))
		found(sc, a, b);
}

/* The finer look: TD_PRIMARY_SUB steps between a and b, and one more on
 * each side for the dips at a and b. */
#define TD_PRIMARY_SUB 4
static void
refine(struct scan *sc, const struct pt *a, const struct pt *b, int depth)
{
	struct pt p[TD_PRIMARY_SUB + 3];
	double r = pow(b->v / a->v, 1.0 / TD_PRIMARY_SUB);

	p[1] = *a;
	p[TD_PRIMARY_SUB + 1] = *b;
	for (int i = 0; i <= TD_PRIMARY_SUB + 2; i++)
		if (i != 1 && i != TD_PRIMARY_SUB + 1)
			p[i] = pt_at(sc->m, a->v * pow(r, i - 1));
	for (int i = 1; i <= TD_PRIMARY_SUB; i++)
		span(sc, &p[i - 1], &p[i], &p[i + 1], &p[i + 2], depth);
}

int
td_primary_bands(const struct td_primary *m, double edges[], int max,
    double *onset_w, int *below)
{
	double v0 = TD_PRIMARY_FLOOR_MPH / TD_MPH_PER_INS;
	double top = TD_PRIMARY_TOP_MPH / TD_MPH_PER_INS;
	/* equal steps of at most a TD_PRIMARY_GRID-th of a decade, ending
	 * on the top */
	int steps = (int)ceil(TD_PRIMARY_GRID * log10(top / v0) - 1e-9);
	double step = pow(top / v0, 1.0 / steps);
	struct scan sc = { m, edges, max, 0, 0 };
	struct pt p[4];

	/* p[0] to p[3]: four speeds in turn, the step p[1]-p[2] looked at;
	 * one step beyond each end of the search for the stencil */
	p[0] = pt_at(m, v0 / step);
	p[1] = pt_at(m, v0);
	p[2] = pt_at(m, v0 * step);
	*below = p[1].n > 0;
	if (*below && max > 0)
		edges[sc.n++] = v0;
	for (int k = 1; k <= steps; k++) {
		p[3] = pt_at(m, k == steps ? top * step : k + 1 == steps ? top :
		    v0 * pow(step, k + 1));
		span(&sc, &p[0], &p[1], &p[2], &p[3], TD_PRIMARY_DEPTH);
		p[0] = p[1];
		p[1] = p[2];
		p[2] = p[3];
	}
	*onset_w = sc.onset_w;
	return sc.n;
}

