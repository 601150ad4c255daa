/* Numbers in preset files, CSV and JSON: always the C locale's notation,
 * whatever the user's locale. */
#ifndef TD_NUM_H
#define TD_NUM_H

#include <stddef.h>

#define TD_NUM_BUF 32

enum td_num_status {
	TD_NUM_OK = 0,
	TD_NUM_EMPTY,    /* nothing but white space */
	TD_NUM_BAD,      /* not a decimal number, or text after it */
	TD_NUM_NONFINITE,/* nan, inf */
	TD_NUM_OVERFLOW, /* magnitude too large for a double */
	TD_NUM_UNDERFLOW,/* non-zero but too small for a double */
	TD_NUM_TOOLONG   /* more characters than any sensible number */
};

/* Parses s[0..len) as a decimal number: optional sign, digits with an
 * optional point, optional exponent.  Leading and trailing blanks are
 * allowed; anything else (hex, nan, inf, units, commas) is not. */
enum td_num_status td_num_parse(const char *s, size_t len, double *out);
/* A short phrase for a status ("not a number"), for messages. */
const char *td_num_strerror(enum td_num_status st);

/* Writes the shortest decimal form that reads back as exactly the same
 * double (17 significant digits at most).  buf holds TD_NUM_BUF bytes.
 * Returns the length. */
size_t td_num_format(double x, char *buf);

#endif
