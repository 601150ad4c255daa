/* Values for people: the fewest significant digits that still do the job.
 *
 * A solver's answer carries 17 digits of which a designer needs a few.
 * td_round_fewest() finds the shortest decimal near a value that a
 * caller's test still accepts (every constraint met, the objective close
 * enough, a goal still reached). */
#ifndef TD_ROUND_H
#define TD_ROUND_H

#include <stddef.h>

#define TD_ROUND_MAX_DIGITS 17

/* Non-zero when the value v is acceptable. */
typedef int (*td_round_ok)(double v, void *ctx);

/* x rounded to digits significant digits (1 to 17), to the nearest (dir
 * 0), or to the neighbouring decimal of that length below (dir -1) or
 * above (dir +1) the nearest.  The result is the double nearest to the
 * short decimal, so it prints and reads back as that decimal. */
double td_round_sig(double x, int digits, int dir);

/* The significant digits of the shortest decimal that reads back as x
 * (1 for 0). */
int td_round_digits(double x);

/* x rounded to digits significant digits, as td_num_format() writes it
 * (plain decimal notation, "12000000", "0.0001"); buf holds TD_NUM_BUF
 * bytes.  Returns the length. */
size_t td_round_format(double x, int digits, char *buf);

/* The value with the fewest significant digits, 1 to max_digits, that
 * ok() accepts: at each length the nearest decimal is tried first, then
 * its neighbour on the other side of x (so a value just inside a limit can
 * round the safe way).  Returns the digits used and *out; or 0, with *out
 * = x, when no decimal of at most max_digits digits is accepted. */
int td_round_fewest(double x, int max_digits, td_round_ok ok, void *ctx,
    double *out);

#endif
