/* The numbers of a tolerance study: random draws that are the same on
 * every machine, and quantiles without a full sort.
 *
 * The random numbers come from GSL's Mersenne Twister (gsl_rng_mt19937),
 * whose 32-bit outputs are the same everywhere.  A uniform draw joins two
 * of them into 53 bits; a normal draw uses Marsaglia's polar method with a
 * logarithm computed here from IEEE 754 arithmetic alone (the C library's
 * log may differ by an ulp from one system to the next; +, -, *, / and
 * sqrt may not).  So the same seed gives the same draws, bit for bit, on
 * any machine with IEEE 754 doubles. */
#ifndef TD_SPREAD_H
#define TD_SPREAD_H

#include <stddef.h>

#include <gsl/gsl_rng.h>

/* A uniform draw in [0, 1) with 53 random bits. */
double td_rng_uniform(gsl_rng *r);

/* Standard normal draws, two at a time by the polar method; *spare
 * holds the second for the next call (start it at NAN). */
double td_rng_normal(gsl_rng *r, double *spare);

/* The natural logarithm of x > 0 (a normal, finite double) from frexp
 * and a series in f/(2 + f), f = m - 1: within an ulp of log(), and the
 * same on every IEEE 754 machine. */
double td_log_portable(double x);

/* Quantiles of a[0..n) (n >= 1, no NaN), which is reordered: for each of
 * the nq (at most 32) probabilities p[] in [0, 1], increasing, the value at rank p (n - 1)
 * interpolated linearly between the neighbouring order statistics (the
 * common definition of R's type 7, numpy's default).  Finds each by
 * selection, not a full sort.  Infinite values rank at the ends; a
 * quantile that touches one is that infinity. */
void td_quantiles(double *a, size_t n, const double *p, int nq, double *q);

#endif
