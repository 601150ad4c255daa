/* The eigenvalues of a small real matrix by GSL (td_eig.h). */
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include "td_eig.h"

static double complex
cx(gsl_complex z)
{
	return GSL_REAL(z) + I * GSL_IMAG(z);
}

int
td_eig_values(double *a, size_t n, double complex *ev)
{
	gsl_matrix_view mv = gsl_matrix_view_array(a, n, n);
	gsl_vector_complex *eval = gsl_vector_complex_alloc(n);
	gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc(n);
	int rc = -1;

	if (eval && w) {
		gsl_error_handler_t *old;
		gsl_eigen_nonsymm_params(0, 1, w);
		old = gsl_set_error_handler_off();
		rc = gsl_eigen_nonsymm(&mv.matrix, eval, w) == 0 ? 0 : -1;
		gsl_set_error_handler(old);
		for (size_t i = 0; rc == 0 && i < n; i++)
			ev[i] = cx(gsl_vector_complex_get(eval, i));
	}
	gsl_vector_complex_free(eval);
	gsl_eigen_nonsymm_free(w);
	return rc;
}

int
td_eig_vectors(double *a, size_t n, double complex *ev, double complex *vec)
{
	gsl_matrix_view mv = gsl_matrix_view_array(a, n, n);
	gsl_vector_complex *eval = gsl_vector_complex_alloc(n);
	gsl_matrix_complex *evec = gsl_matrix_complex_alloc(n, n);
	gsl_eigen_nonsymmv_workspace *w = gsl_eigen_nonsymmv_alloc(n);
	int rc = -1;

	if (eval && evec && w) {
		gsl_error_handler_t *old = gsl_set_error_handler_off();
		rc = gsl_eigen_nonsymmv(&mv.matrix, eval, evec, w) == 0 ? 0 : -1;
		gsl_set_error_handler(old);
		for (size_t i = 0; rc == 0 && i < n; i++) {
			ev[i] = cx(gsl_vector_complex_get(eval, i));
			for (size_t r = 0; r < n; r++)
				vec[r * n + i] = cx(gsl_matrix_complex_get(evec, r, i));
		}
	}
	gsl_vector_complex_free(eval);
	gsl_matrix_complex_free(evec);
	gsl_eigen_nonsymmv_free(w);
	return rc;
}
