/* The six-degree-of-freedom truck of BOGIE.md: its terms, its
 * characteristic polynomial and its results (the bands are searched in
 * primary_bands.c). */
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
