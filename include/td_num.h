/* Numbers in preset files, CSV and JSON: always the C locale's notation,
 * whatever the user's locale. */
#ifndef TD_NUM_H
#define TD_NUM_H

#include <stddef.h>
#include <stdint.h>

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
 * allowed; anything else (hex, nan, inf, units, commas) is not.  The
 * result is the one strtod gives in the C locale, bit for bit (negative
 * zero reads as zero): a mantissa of up to 2^53 with a power of ten of
 * at most 22 is converted exactly by one multiplication or division
 * (Clinger's fast path), anything else by strtod. */
enum td_num_status td_num_parse(const char *s, size_t len, double *out);
/* A short phrase for a status ("not a number"), for messages. */
const char *td_num_strerror(enum td_num_status st);

/* A number as it was written, when it has at most 15 significant digits
 * and a power of ten of at most 22: (neg ? -1 : 1) * w * 10^e.  Its text
 * by td_num_format_dec is td_num_format of its value, without the work
 * of finding the digits: --table echoes its inputs this way.  When canon
 * is set, the text read, text[0..len), was that text already ("0.5", not
 * ".5", "+0.5", "0.50" or "5e-1"), and is copied while it lasts. */
struct td_num_dec {
	uint64_t w;
	int e;
	int neg;
	int ok;    /* 0: not kept (too many digits, or not read) */
	int canon;
	const char *text;
	size_t len;
};
/* td_num_parse, also keeping the decimal in *dec when it is short. */
enum td_num_status td_num_parse_dec(const char *s, size_t len, double *out,
    struct td_num_dec *dec);
/* The text of a kept decimal (dec->ok), as td_num_format writes its
 * value; buf holds TD_NUM_BUF bytes.  Returns the length.  With canon,
 * the text it was read from must still be there. */
size_t td_num_format_dec(const struct td_num_dec *dec, char *buf);

/* Writes the shortest decimal that reads back as exactly the same double
 * (17 significant digits at most), the closest to it when several are
 * that short: plain notation from 1e-4 to below 1e17, else d.ddde+XX
 * as printf's %g writes it.  buf holds TD_NUM_BUF bytes (NUL-terminated).
 * Returns the length. */
size_t td_num_format(double x, char *buf);

#endif
