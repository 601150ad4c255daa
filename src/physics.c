/* Vertical bounce (Eq. 4), roll (Eq. 7-11 and the level-valve rule) and
 * the hunting critical speed (Eq. 16-26). */
#include <math.h>

#include "td_physics.h"
#include "td_poly.h"

#define V(d, p) ((d)->v[TD_P_##p])

double
td_vertical_hz(const struct td_design *d)
{
	double mc = V(d, CAR_WEIGHT) / TD_G;
	/* K_V is one of four springs: (1/2pi) sqrt(4 K_V / M_c). */
	return sqrt(V(d, VERTICAL_SPRING_RATE) / mc) / TD_PI;
}

enum td_roll_status
td_roll(const struct td_design *d, double *hz, double *center_in)
{
	double kv = V(d, VERTICAL_SPRING_RATE), kr = V(d, ROLL_SPRING_RATE);
	double ky = V(d, LATERAL_SPRING_RATE), h = V(d, CG_TO_LATERAL_SPRING);
	double wc = V(d, CAR_WEIGHT), rho = V(d, CAR_ROLL_RADIUS);
	double ls = V(d, VERTICAL_SPRING_SPACING) / 2;
	double mc = wc / TD_G;
	double k1, k2, r, ra, num;

	/* One centred valve per truck interconnects its air springs (roll
	 * rate); independent valves give the vertical rate. */
	switch ((int)V(d, LEVEL_VALVES)) {
	case 2:
		k1 = kr;
		k2 = kr;
		break;
	case 3:
		k1 = kr;
		k2 = kv;
		break;
	default:
		k1 = kv;
		k2 = kv;
		break;
	}
	r = ((k1 + k2) * ls * ls + ky * h * h) / (ky * h);
	ra = r - h;
	*center_in = r;
	num = 2 * (k1 + k2) * ls * ls + 2 * ky * ra * ra - wc * r;
	if (!(num > 0))
		return TD_ROLL_UNSTABLE;
	*hz = sqrt(num / (mc * (r * r + rho * rho))) / (2 * TD_PI);
	return TD_ROLL_OK;
}

/* The model's coefficients in per-unit-mass form: Eq. 19 divided by M_t
 * and Eq. 20 by I_t.  This keeps magnitudes moderate over the whole valid
 * range of the inputs. */
struct hunt_model {
	double alpha, dy;   /* A / M_t = alpha + dy V */
	double beta, dth;   /* B / I_t = beta + dth V */
	double ky, kth;     /* K_Y / M_t, K_theta / I_t */
	double f1, f2;      /* 4F / M_t, 4F (a lambda / r) / I_t */
};

void
td_truck_terms(const struct td_design *d, struct td_truck *t)
{
	/* Weight on one axle: the car on four axles plus the sprung part of
	 * two trucks. */
	double wa = (V(d, CAR_WEIGHT) +
	    2 * (V(d, TRUCK_WEIGHT) - V(d, UNSPRUNG_WEIGHT))) / 4;

	t->f = 3500 * sqrt(V(d, WHEEL_DIAMETER) * wa);
	t->mt = V(d, TRUCK_WEIGHT) / TD_G;
	t->it = t->mt * V(d, TRUCK_YAW_RADIUS) * V(d, TRUCK_YAW_RADIUS);
	t->a = V(d, TRACK_GAUGE) / 2;
	t->b = V(d, WHEEL_BASE) / 2;
	t->r = V(d, WHEEL_DIAMETER) / 2;
	t->kappa = t->a * V(d, CONING_RATIO) / t->r;
}

static void
hunt_model(const struct td_design *d, struct hunt_model *m)
{
	struct td_truck t;

	td_truck_terms(d, &t);
	m->alpha = 4 * t.f / t.mt;
	m->dy = V(d, LATERAL_DAMPING) / t.mt;
	m->beta = 4 * t.f * (t.a * t.a + t.b * t.b) / t.it;
	m->dth = V(d, YAW_DAMPING) / t.it;
	m->ky = V(d, LATERAL_SPRING_RATE) / t.mt;
	m->kth = V(d, YAW_SPRING_RATE) / t.it;
	m->f1 = 4 * t.f / t.mt;
	m->f2 = 4 * t.f * t.kappa / t.it;
}

/* Products of polynomials of degree <= 4 given as c[0..4]. */
static void
pmul(const double *p, int dp, const double *q, int dq, double *out)
{
	double t[5] = { 0 };
	for (int i = 0; i <= dp; i++)
		for (int j = 0; j <= dq; j++)
			t[i + j] += p[i] * q[j];
	for (int i = 0; i <= dp + dq; i++)
		out[i] = t[i];
}

void
td_hunting_poly(const struct td_design *d, double c[5], double *vscale)
{
	struct hunt_model m;
	double s, big = 0;
	double A[2], B[2], T1[2], T2[2], AB[3], T1s[3], D[3], N[5], T1T2[3];
	double t3, g;

	hunt_model(d, &m);
	/* Speed unit: where the speed-dependent damping of Eq. 19 matches its
	 * creep term, or the thesis's starting guess when there is no damper. */
	s = m.dy > 0 ? m.alpha / m.dy : 1200.0;
	if (m.dth > 0 && m.beta / m.dth < s)
		s = m.beta / m.dth;
	if (!(s > 0) || !isfinite(s))
		s = 1200.0;
	*vscale = s;

	/* With V = s u: A = alpha + dy s u, etc. */
	A[0] = m.alpha;
	A[1] = m.dy * s;
	B[0] = m.beta;
	B[1] = m.dth * s;
	T1[0] = A[0] + B[0];
	T1[1] = A[1] + B[1];
	T2[0] = A[0] * m.kth + B[0] * m.ky;
	T2[1] = A[1] * m.kth + B[1] * m.ky;
	t3 = m.kth - m.ky;
	g = m.f1 * m.f2;

	pmul(A, 1, B, 1, AB);
	pmul(T1, 1, T1, 1, T1s);
	for (int i = 0; i < 3; i++)
		D[i] = g * T1s[i] - AB[i] * t3 * t3;
	pmul(T1, 1, T2, 1, T1T2);
	pmul(AB, 2, T1T2, 2, N);
	/* P(u) = s^2 u^2 D(u) - N(u) */
	c[0] = -N[0];
	c[1] = -N[1];
	c[2] = s * s * D[0] - N[2];
	c[3] = s * s * D[1] - N[3];
	c[4] = s * s * D[2] - N[4];
	for (int i = 0; i < 5; i++)
		if (fabs(c[i]) > big)
			big = fabs(c[i]);
	if (big > 0)
		for (int i = 0; i < 5; i++)
			c[i] /= big;
}

int
td_hunting_roots(const struct td_design *d, double roots_ins[4])
{
	double c[5], s, bound;
	int n;

	td_hunting_poly(d, c, &s);
	bound = td_poly_root_bound(c, 4);
	if (!(bound > 0))
		return 0;
	n = td_poly_roots(c, 4, 0.0, bound * 1.0000001, roots_ins);
	for (int i = 0; i < n; i++)
		roots_ins[i] *= s;
	return n;
}

/* X(V) = RHS of Eq. 24 - V^2, as the listing computes it. */
static double
thesis_x(const struct td_design *d, const struct td_truck *t, double v)
{
	double kth = V(d, YAW_SPRING_RATE), ky = V(d, LATERAL_SPRING_RATE);
	double t3 = t->mt * kth - t->it * ky;
	double a1 = 4 * t->f + v * V(d, LATERAL_DAMPING);
	double b1 = 4 * t->f * (t->a * t->a + t->b * t->b) +
	    v * V(d, YAW_DAMPING);
	double t1 = a1 * t->it + b1 * t->mt;
	double t2 = a1 * kth + b1 * ky;

	return a1 * b1 * t1 * t2 /
	    (t1 * t1 * t->kappa * (4 * t->f) * (4 * t->f) -
	    a1 * b1 * t3 * t3) - v * v;
}

int
td_thesis_newton(const struct td_design *d, double *v_ins)
{
	struct td_truck t;
	double v = 1200.0;

	td_truck_terms(d, &t);
	for (int cnt = 0; cnt < 50; cnt++) {
		double y1 = (thesis_x(d, &t, v + 1) - thesis_x(d, &t, v - 1)) / 2;
		double v1 = v - thesis_x(d, &t, v) / y1;
		if (fabs(v1 - v) <= 0.01) {
			*v_ins = v1;
			return 0;
		}
		v = v1;
	}
	*v_ins = v;
	return -1;
}

enum td_band
td_band_of(double value, double lo, double hi)
{
	if (value < lo)
		return TD_BAND_LOW;
	if (value > hi)
		return TD_BAND_HIGH;
	return TD_BAND_OK;
}

void
td_compute(const struct td_design *d, struct td_results *r)
{
	double roots[4];
	int n;

	r->vertical_hz = td_vertical_hz(d);
	r->vertical_band = td_band_of(r->vertical_hz, TD_VERTICAL_HZ_MIN,
	    TD_VERTICAL_HZ_MAX);

	r->roll_hz = 0;
	r->roll_status = td_roll(d, &r->roll_hz, &r->roll_center_in);
	r->roll_band = r->roll_status == TD_ROLL_OK ?
	    td_band_of(r->roll_hz, TD_ROLL_HZ_MIN, TD_ROLL_HZ_MAX) :
	    TD_BAND_UNSTABLE;

	n = td_hunting_roots(d, roots);
	r->has_restabilize = n >= 2;
	r->restabilize_mph = n >= 2 ? roots[1] * TD_MPH_PER_INS : 0;
	if (n >= 1) {
		r->hunting_status = TD_HUNT_CRITICAL;
		r->hunting_ins = roots[0];
		r->hunting_mph = roots[0] * TD_MPH_PER_INS;
	} else {
		r->hunting_status = TD_HUNT_STABLE;
		r->hunting_ins = 0;
		r->hunting_mph = 0;
	}
}

const char *
td_band_name(enum td_band b)
{
	static const char *const names[] = { "ok", "low", "high", "unstable" };
	return names[b];
}

const char *
td_roll_status_name(enum td_roll_status s)
{
	return s == TD_ROLL_OK ? "ok" : "unstable";
}

const char *
td_hunt_status_name(enum td_hunt_status s)
{
	return s == TD_HUNT_CRITICAL ? "critical" : "stable";
}
