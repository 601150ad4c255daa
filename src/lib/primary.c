/* The six-degree-of-freedom truck of BOGIE.md: its characteristic
 * polynomial, Routh's test on it and the unstable speed bands. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_human.h"
#include "td_num.h"

#include "td_physics.h"
#include "td_primary.h"

#define V(d, p) ((d)->v[TD_P_##p])

int
td_primary_terms(const struct td_design *d, const struct td_primary_spec *s,
    struct td_primary_terms *t)
{
	struct td_truck tr;
	double wt = V(d, TRUCK_WEIGHT), wu = V(d, UNSPRUNG_WEIGHT);
	double rho = V(d, TRUCK_YAW_RADIUS);

	td_truck_terms(d, &tr);
	t->f = tr.f;         /* per contact: the thesis's 4F is four wheels */
	t->a = tr.a;
	t->b = tr.b;
	t->r = tr.r;
	t->lambda = V(d, CONING_RATIO);
	t->mw = wu * 0.5 / TD_G;
	t->iw = t->mw * s->yaw_radius * s->yaw_radius;
	t->mf = (wt - wu) / TD_G;
	t->jf = wt / TD_G * rho * rho - 2 * t->iw - 2 * t->mw * t->b * t->b;
	t->kpy = s->kpy;
	t->kpx = s->kpx;
	t->d1 = s->spacing * 0.5;
	t->ky = V(d, LATERAL_SPRING_RATE);
	t->kth = V(d, YAW_SPRING_RATE);
	t->dy = V(d, LATERAL_DAMPING);
	t->dth = V(d, YAW_DAMPING);
	return t->jf > 0 && t->mf > 0 ? 0 : -1;
}

int
td_primary_spec_of(const struct td_design *d, struct td_primary_spec *s)
{
	if (!td_input_present(d, TD_P_PRIMARY_LATERAL_RATE) ||
	    !td_input_present(d, TD_P_PRIMARY_LONGITUDINAL_RATE))
		return 0;
	s->kpy = V(d, PRIMARY_LATERAL_RATE);
	s->kpx = V(d, PRIMARY_LONGITUDINAL_RATE);
	s->spacing = td_input_present(d, TD_P_PRIMARY_SPACING) ?
	    V(d, PRIMARY_SPACING) : V(d, TRACK_GAUGE);
	s->yaw_radius = td_input_present(d, TD_P_WHEELSET_YAW_RADIUS) ?
	    V(d, WHEELSET_YAW_RADIUS) : V(d, TRACK_GAUGE) * 0.5;
	return 1;
}

int
td_primary_split_check(const struct td_design *d, char *msg, size_t size)
{
	struct td_primary_spec s;
	struct td_primary_terms t;
	char a[TD_NUM_BUF], b[TD_NUM_BUF];
	double need;

	if (!td_primary_spec_of(d, &s) || td_primary_terms(d, &s, &t) == 0)
		return 0;
	/* I_t = (W_t/g) rho_t^2 must exceed 2 I_w + 2 m_w b^2 */
	need = sqrt((2 * t.iw + 2 * t.mw * t.b * t.b) * TD_G / V(d, TRUCK_WEIGHT));
	td_num_short(V(d, TRUCK_YAW_RADIUS), a);
	/* rounded up, so that the radius named is enough */
	td_num_short(ceil(need * 1000) / 1000, b);
	snprintf(msg, size, "the mass split leaves the frame no yaw inertia "
	    "(I_f <= 0): raise truck_yaw_radius = %s above %s in, or lower "
	    "wheelset_yaw_radius, wheel_base or unsprung_weight", a, b);
	return -1;
}

double
td_primary_frame_inertia(const struct td_design *d,
    const struct td_primary_spec *s)
{
	struct td_primary_terms t;

	td_primary_terms(d, s, &t);
	return t.jf;
}

/* A polynomial in s (degree ns) and u (degree nu). */
struct bp {
	int ns, nu;
	double c[13][7];
};

static void
bp_zero(struct bp *p)
{
	memset(p, 0, sizeof(*p));
}

/* z = x y; z is neither x nor y, and is zero beyond its degree. */
static void
bp_mul(const struct bp *x, const struct bp *y, struct bp *z)
{
	int ns = x->ns + y->ns, nu = x->nu + y->nu;

	for (int i = 0; i <= ns; i++)
		for (int j = 0; j <= nu; j++)
			z->c[i][j] = 0;
	for (int i = 0; i <= x->ns; i++)
		for (int j = 0; j <= x->nu; j++) {
			double c = x->c[i][j];
			if (c == 0)
				continue;
			for (int k = 0; k <= y->ns; k++)
				for (int l = 0; l <= y->nu; l++)
					z->c[i + k][j + l] += c * y->c[k][l];
		}
	if (ns < z->ns || nu < z->nu)
		for (int i = 0; i <= z->ns; i++)
			for (int j = 0; j <= z->nu; j++)
				if (i > ns || j > nu)
					z->c[i][j] = 0;
	z->ns = ns;
	z->nu = nu;
}

/* x += f y */
static void
bp_axpy(struct bp *x, double f, const struct bp *y)
{
	if (y->ns > x->ns)
		x->ns = y->ns;
	if (y->nu > x->nu)
		x->nu = y->nu;
	for (int i = 0; i <= y->ns; i++)
		for (int j = 0; j <= y->nu; j++)
			x->c[i][j] += f * y->c[i][j];
}

/* a s^2 + b s + c, each times u^e. */
static void
bp_quad(struct bp *p, double a, double b, double c, int ea, int eb, int ec)
{
	bp_zero(p);
	p->c[2][ea] = a;
	p->c[1][eb] = b;
	p->c[0][ec] = c;
	p->ns = 2;
	p->nu = ea > eb ? (ea > ec ? ea : ec) : (eb > ec ? eb : ec);
}

static void
bp_const(struct bp *p, double c, int e)
{
	bp_zero(p);
	p->c[0][e] = c;
	p->nu = e;
}

/* 2x2 matrices of them. */
typedef struct bp bm[2][2];

static void
bm_det(bm x, struct bp *z)
{
	struct bp t;

	bp_zero(&t);
	bp_mul(&x[0][0], &x[1][1], z);
	bp_mul(&x[0][1], &x[1][0], &t);
	bp_axpy(z, -1, &t);
}

/* z = x adj(y) w, z distinct from the others. */
static void
bm_mul_adj_mul(bm x, bm y, bm w, bm z)
{
	bm t;
	struct bp p;

	memset(t, 0, sizeof(t));
	bp_zero(&p);
	/* t = x adj(y): adj(y) = [y11 -y01; -y10 y00] */
	for (int i = 0; i < 2; i++) {
		bp_mul(&x[i][0], &y[1][1], &t[i][0]);
		bp_mul(&x[i][1], &y[1][0], &p);
		bp_axpy(&t[i][0], -1, &p);
		bp_mul(&x[i][1], &y[0][0], &t[i][1]);
		bp_mul(&x[i][0], &y[0][1], &p);
		bp_axpy(&t[i][1], -1, &p);
	}
	for (int i = 0; i < 2; i++)
		for (int j = 0; j < 2; j++) {
			bp_mul(&t[i][0], &w[0][j], &z[i][j]);
			bp_mul(&t[i][1], &w[1][j], &p);
			bp_axpy(&z[i][j], 1, &p);
		}
}

/* tr(adj(x) y) = x11 y00 + x00 y11 - x01 y10 - x10 y01 */
static void
bm_trace_adj_mul(bm x, bm y, struct bp *z)
{
	struct bp p;

	bp_zero(&p);
	bp_mul(&x[1][1], &y[0][0], z);
	bp_mul(&x[0][0], &y[1][1], &p);
	bp_axpy(z, 1, &p);
	bp_mul(&x[0][1], &y[1][0], &p);
	bp_axpy(z, -1, &p);
	bp_mul(&x[1][0], &y[0][1], &p);
	bp_axpy(z, -1, &p);
}

/*
 * The equations of BOGIE.md in the coordinates of the primary springs,
 * e_i = y_i - y_f - x_i psi_f and phi_i = psi_i - psi_f for each wheelset,
 * and (y_f, psi_f) for the frame; the frame's rows replaced by the whole
 * truck's (the frame's plus the wheelsets'), in which the primary forces
 * cancel.  Both changes have determinant 1.  A stiff primary then appears
 * only on the diagonal of the wheelsets' blocks, and no coefficient is a
 * small difference of large terms: as the rates grow the polynomial tends
 * to theirs times the thesis's 2-DOF one.  Every row is multiplied by
 * V = vscale u, so that each entry is a polynomial in s and u.  With
 * P = m_w V s^2 + 2F s, Q = I_w V s^2 + 2F a^2 s, kappa = 2F a lambda / r:
 *
 *   W_i = [ P + 2k_py V     -2F V             ]
 *         [ kappa V         Q + 2k_px d_1^2 V ]
 *   C_i = [ P               x_i P - 2F V      ]   (wheelset rows,
 *         [ kappa V         Q + x_i kappa V   ]    frame columns)
 *   R_i = [ P               -2F V             ]   (truck rows,
 *         [ x_i P + kappa V Q - 2F V x_i      ]    wheelset columns)
 *   F   = [ V(m_f s^2 + D_Y s + K_Y) + 2P   -4F V                     ]
 *         [ 2 kappa V       V(I_f s^2 + D_th s + K_th) + 2b^2 P + 2Q ]
 *
 *   [ W_1   0   C_1 ]          det M = w_1 w_2 det F + w_2 det R_1 det C_1
 *   [  0   W_2  C_2 ]                + w_1 det R_2 det C_2 + tr(adj H_1 H_2)
 *   [ R_1  R_2   F  ]                - w_2 tr(adj F H_1) - w_1 tr(adj F H_2)
 *
 * with w_i = det W_i and H_i = R_i adj(W_i) C_i: the Schur complement of
 * the wheelsets, multiplied out (det(X + Y) = det X + det Y + tr(adj X Y)
 * for 2x2 matrices), so that no polynomial is divided.  det M is u^6
 * times a positive multiple of the characteristic polynomial of the 12x12
 * system.
 */
int
td_primary_model(const struct td_design *d, const struct td_primary_spec *s,
    struct td_primary *m)
{
	struct td_primary_terms t;
	double vs = 1200.0, f2, kap, big = 0, ws, kx;
	static const struct bp zero;
	bm w[2], cc[2], rr[2], h[2], fm;
	struct bp det[2], detf = zero, sum = zero, p = zero, q = zero, r = zero;
	struct bp pp, qq;
	int rc = td_primary_terms(d, s, &t);

	if (rc != 0)
		return -1;
	m->vscale = vs;
	f2 = 2 * t.f;
	kap = 2 * t.f * t.a * t.lambda / t.r;
	kx = 2 * t.kpx * t.d1 * t.d1;
	bp_quad(&pp, t.mw * vs, f2, 0, 1, 0, 0);
	bp_quad(&qq, t.iw * vs, f2 * t.a * t.a, 0, 1, 0, 0);
	for (int i = 0; i < 2; i++) {
		double x = i == 0 ? t.b : -t.b;
		bp_quad(&w[i][0][0], t.mw * vs, f2, 2 * t.kpy * vs, 1, 0, 1);
		bp_const(&w[i][0][1], -f2 * vs, 1);
		bp_const(&w[i][1][0], kap * vs, 1);
		bp_quad(&w[i][1][1], t.iw * vs, f2 * t.a * t.a, kx * vs, 1, 0, 1);
		cc[i][0][0] = pp;
		bp_quad(&cc[i][0][1], x * t.mw * vs, x * f2, -f2 * vs, 1, 0, 1);
		bp_const(&cc[i][1][0], kap * vs, 1);
		bp_quad(&cc[i][1][1], t.iw * vs, f2 * t.a * t.a, x * kap * vs,
		    1, 0, 1);
		rr[i][0][0] = pp;
		bp_const(&rr[i][0][1], -f2 * vs, 1);
		bp_quad(&rr[i][1][0], x * t.mw * vs, x * f2, kap * vs, 1, 0, 1);
		bp_quad(&rr[i][1][1], t.iw * vs, f2 * t.a * t.a, -f2 * vs * x,
		    1, 0, 1);
		det[i] = zero;
		bm_det(w[i], &det[i]);
		memset(h[i], 0, sizeof(h[i]));
		bm_mul_adj_mul(rr[i], w[i], cc[i], h[i]);
	}
	bp_quad(&fm[0][0], t.mf * vs, t.dy * vs, t.ky * vs, 1, 1, 1);
	bp_axpy(&fm[0][0], 2, &pp);
	bp_const(&fm[0][1], -2 * f2 * vs, 1);
	bp_const(&fm[1][0], 2 * kap * vs, 1);
	bp_quad(&fm[1][1], t.jf * vs, t.dth * vs, t.kth * vs, 1, 1, 1);
	bp_axpy(&fm[1][1], 2 * t.b * t.b, &pp);
	bp_axpy(&fm[1][1], 2, &qq);
	bm_det(fm, &detf);

	bp_mul(&det[0], &det[1], &p);
	bp_mul(&p, &detf, &sum);
	for (int i = 0; i < 2; i++) {
		bm_det(rr[i], &p);
		bm_det(cc[i], &q);
		bp_mul(&p, &q, &r);
		bp_mul(&r, &det[1 - i], &p);
		bp_axpy(&sum, 1, &p);
		/* tr(adj F H_i) */
		bm_trace_adj_mul(fm, h[i], &r);
		bp_mul(&r, &det[1 - i], &p);
		bp_axpy(&sum, -1, &p);
	}
	/* tr(adj H_1 H_2) */
	bm_trace_adj_mul(h[0], h[1], &p);
	bp_axpy(&sum, 1, &p);

	/* The eigenvalue scale: the geometric mean of the roots' magnitudes
	 * (the constant term and the leading one both go as u^6). */
	ws = sum.c[0][6] != 0 && sum.c[12][6] != 0 ?
	    pow(fabs(sum.c[0][6] / sum.c[12][6]), 1.0 / 12) : 1;
	if (!isfinite(ws) || !(ws > 0))
		ws = 1;
	m->ws = ws;
	for (int i = 0; i <= 12; i++) {
		double sc = pow(ws, i);
		for (int j = 0; j <= 6; j++) {
			m->q[i][j] = sum.c[i][j] * sc;
			if (fabs(m->q[i][j]) > big)
				big = fabs(m->q[i][j]);
		}
	}
	if (big > 0 && isfinite(big))
		for (int i = 0; i <= 12; i++)
			for (int j = 0; j <= 6; j++)
				m->q[i][j] /= big;
	return 0;
}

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

int
td_primary_compute(const struct td_design *d, struct td_results *r)
{
	struct td_primary_spec s;
	struct td_primary m;
	double e[TD_PRIMARY_MAX_EDGES], w;
	int below, n;

	if (!td_primary_spec_of(d, &s) || td_primary_model(d, &s, &m) != 0)
		return -1;
	r->model = TD_MODEL_PRIMARY;
	r->rigid_status = r->hunting_status;
	r->rigid_hunting_mph = r->hunting_mph;
	r->band_top_mph = TD_PRIMARY_TOP_MPH;
	n = td_primary_bands(&m, e, TD_PRIMARY_MAX_EDGES, &w, &below);
	r->hunting_below_floor = below;
	r->nroots = n;
	for (int i = 0; i < TD_PRIMARY_MAX_EDGES; i++)
		r->root_mph[i] = i < n ? e[i] * TD_MPH_PER_INS : 0;
	r->has_restabilize = n >= 2;
	r->restabilize_mph = n >= 2 ? r->root_mph[1] : 0;
	if (n >= 1) {
		r->hunting_status = TD_HUNT_CRITICAL;
		r->hunting_ins = e[0];
		r->hunting_mph = r->root_mph[0];
		r->onset_hz = w / (2 * TD_PI);
		r->wavelength_ft = r->onset_hz > 0 ? e[0] / 12 / r->onset_hz : 0;
	} else {
		r->hunting_status = TD_HUNT_STABLE;
		r->hunting_ins = 0;
		r->hunting_mph = 0;
		r->onset_hz = 0;
		r->wavelength_ft = 0;
	}
	r->hunting_margin = n >= 1 ? r->hunting_mph / d->lim[TD_L_MAX_SPEED_MPH] : 0;
	r->margin_band = (n >= 1 && r->hunting_margin < d->lim[TD_L_REQUIRED_MARGIN]) ?
	    TD_BAND_LOW : TD_BAND_OK;
	return 0;
}
