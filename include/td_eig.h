/* The eigenvalues of a small real matrix by GSL, for the hunting models'
 * modes and root loci: one place that allocates GSL's workspaces, turns
 * its error handler off and frees them. */
#ifndef TD_EIG_H
#define TD_EIG_H

#include <complex.h>
#include <stddef.h>

/* The n eigenvalues of the real n x n matrix a (row-major, destroyed)
 * into ev[], in GSL's order, the matrix balanced first (the hunting
 * models' rows differ by orders of magnitude).  Returns 0, or -1 when
 * memory or the solver fails. */
int td_eig_values(double *a, size_t n, double complex *ev);
/* The same with the eigenvectors, unbalanced: vec[r * n + i] is row r of
 * the vector of ev[i]. */
int td_eig_vectors(double *a, size_t n, double complex *ev,
    double complex *vec);

#endif
