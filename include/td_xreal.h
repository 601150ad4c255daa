/* td_xreal: IEEE binary128, the extended type of the exact unit
 * conversions (113 bits, computed in software by GCC's and Clang's
 * __float128, so the same on every machine and under valgrind), read and
 * written by GCC's libquadmath. */
#ifndef TD_XREAL_H
#define TD_XREAL_H

#include <stddef.h>

typedef __float128 td_xreal;

#if defined(__has_include)
#if __has_include(<quadmath.h>)
#include <quadmath.h>
#define TD_HAVE_QUADMATH_H 1
#endif
#endif
#ifndef TD_HAVE_QUADMATH_H
/* Clang does not see GCC's own include folder: libquadmath's two calls. */
__float128 strtoflt128(const char *s, char **end);
int quadmath_snprintf(char *s, size_t size, const char *format, ...);
#endif

#endif
