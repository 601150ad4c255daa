/* The rigid-frame truck: the thesis's truck with a flexible primary
 * suspension (BOGIE.md).  The frame and two wheelsets, each with lateral
 * and yaw freedom: six degrees of freedom, a 12x12 first-order system.
 *
 * The hunting speed is found on the characteristic polynomial of degree
 * 12 in the eigenvalue, whose coefficients are polynomials of degree 6 in
 * the speed (each row times V), by Routh's test: the number of
 * roots in the right half plane at a speed is exact, with no eigenvalue
 * computed.  Units as the thesis (lb, in, s). */
#ifndef TD_PRIMARY_H
#define TD_PRIMARY_H

#include <complex.h>
#include <stddef.h>

#include "td_params.h"

/* The band search: from TD_PRIMARY_FLOOR_MPH to TD_PRIMARY_TOP_MPH on a
 * geometric grid of TD_PRIMARY_GRID points a decade, looked at more
 * finely where a narrower band may hide, each change in the number of
 * unstable roots pinned by bisection to the last bit. */
#define TD_PRIMARY_FLOOR_MPH 0.5
#define TD_PRIMARY_TOP_MPH 1000.0
#define TD_PRIMARY_GRID 20
/* Band edges, at most: more than the search can meet in practice. */
#define TD_PRIMARY_MAX_EDGES 8

/* The primary suspension of a design: both rates per axle box (lb/in),
 * the lateral spacing of a wheelset's two boxes (2 d_1, in) and the yaw
 * radius of gyration of one wheelset (in). */
struct td_primary_spec {
	double kpy, kpx, spacing, yaw_radius;
};

/* The primary suspension of design d: 1 and *s when it has both rates
 * (the spacing and the radius default to the gauge and half of it), else
 * 0: the thesis's 2-DOF truck. */
int td_primary_spec_of(const struct td_design *d, struct td_primary_spec *s);
/* The rule td_design_check adds for the rigid-frame truck: the mass
 * split must leave the frame a yaw inertia (I_f > 0).  Returns 0, or -1
 * with a message that names the inputs to change. */
int td_primary_split_check(const struct td_design *d, char *msg, size_t size);
/* The rigid-frame truck's hunting results into r (the 2-DOF ones already
 * there are kept as the rigid-primary comparison): td_compute's part. */
struct td_results;
int td_primary_compute(const struct td_design *d, struct td_results *r);

/* The masses and rates of the model, per BOGIE.md, in the thesis's
 * units. */
struct td_primary_terms {
	double mw, iw;      /* one wheelset: mass, yaw inertia */
	double mf, jf;      /* the frame: mass, yaw inertia I_f */
	double kpy, kpx;    /* primary rates, per axle box */
	double d1;          /* half the lateral spacing of the boxes */
	double f;           /* creep coefficient, per contact */
	double a, b, r, lambda;
	double ky, kth, dy, dth; /* secondary, per truck */
};

/* The model, made once per design. */
struct td_primary {
	/* q[i][j]: coefficient of (s/ws)^i u^j of the characteristic
	 * polynomial with each row times u = V / vscale */
	double q[13][7];
	double ws;      /* eigenvalue scale, 1/s */
	double vscale;  /* speed scale, in/s */
};

/* The terms of the model; returns 0, or -1 when the frame is left no yaw
 * inertia (I_f <= 0). */
int td_primary_terms(const struct td_design *d,
    const struct td_primary_spec *s, struct td_primary_terms *t);
/* The frame's yaw inertia I_f = I_t - 2 I_w - 2 m_w b^2 (lb in s^2). */
double td_primary_frame_inertia(const struct td_design *d,
    const struct td_primary_spec *s);

/* Builds the model; returns 0, or -1 as td_primary_terms. */
int td_primary_model(const struct td_design *d,
    const struct td_primary_spec *s, struct td_primary *m);
/* The characteristic polynomial at speed v (in/s, > 0): c[i] is the
 * coefficient of (s/ws)^i, up to a positive factor. */
void td_primary_poly(const struct td_primary *m, double v_ins, double c[13]);
/* The number of roots in the right half plane at speed v (in/s, > 0),
 * by Routh's test; -1 when a zero in the first column leaves it
 * undecided (at a boundary). */
int td_primary_unstable(const struct td_primary *m, double v_ins);

/* The unstable bands between the floor and the top of the search:
 * edges[] in in/s, increasing, alternately the lower and the upper edge
 * of a band; an odd count leaves the last band open at the top.
 * *onset_w is the frequency (rad/s) at the first edge.  *below is 1 when
 * the truck is already unstable at the floor (then edges[0] is the
 * floor).  Returns the number of edges. */
int td_primary_bands(const struct td_primary *m, double edges[], int max,
    double *onset_w, int *below);


/* One mode of the six-degree-of-freedom truck: an eigenvalue (1/s) and
 * the body that carries most of its kinetic energy. */
/* TD_BODY_WHEELSETS: the two wheelsets alike (within 10 %), together
 * more than the frame. */
enum td_body { TD_BODY_LEADING, TD_BODY_TRAILING, TD_BODY_FRAME,
	TD_BODY_WHEELSETS };
struct td_primary_mode {
	double complex ev;
	enum td_body body;
	double share;   /* that body's (bodies') part of the kinetic energy */
};
/* All twelve roots at speed v (in/s, > 0), sorted by real part, the
 * least damped last.  Returns 12, or -1 when the eigen solver failed or
 * the split is invalid. */
int td_primary_modes(const struct td_design *d,
    const struct td_primary_spec *s, double v_ins,
    struct td_primary_mode modes[12]);
const char *td_body_name(enum td_body b);
/* The smallest damping ratio of the twelve roots at speed v (negative
 * when unstable), eigenvalues only; NAN when they cannot be found. */
double td_primary_least_damping(const struct td_design *d,
    const struct td_primary_spec *s, double v_ins);
/* The same at n speeds v[] (in/s, > 0) into zeta[] (NAN where the
 * roots cannot be found), from the model's characteristic polynomial:
 * its twelve roots by GSL's companion matrix, the model made once for
 * the many speeds of a plot. */
void td_primary_damping_curve(const struct td_primary *m, const double *v,
    int n, double *zeta);

#endif
