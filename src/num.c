#include <ctype.h>
#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_num.h"

#define NUM_TEXT_MAX 400

static int
is_blank(int c)
{
	return c == ' ' || c == '\t';
}

/* Replaces the C decimal point by the locale's, for strtod and back. */
static void
swap_point(char *s, char from, char to)
{
	if (from == to)
		return;
	for (; *s; s++)
		if (*s == from)
			*s = to;
}

static char
locale_point(void)
{
	const char *p = localeconv()->decimal_point;
	return p && p[0] && !p[1] ? p[0] : '.';
}

enum td_num_status
td_num_parse(const char *s, size_t len, double *out)
{
	char buf[NUM_TEXT_MAX + 1];
	size_t b = 0, e = len, i, digits = 0;
	double v;

	while (b < e && is_blank((unsigned char)s[b]))
		b++;
	while (e > b && is_blank((unsigned char)s[e - 1]))
		e--;
	if (b == e)
		return TD_NUM_EMPTY;

	i = b;
	if (s[i] == '+' || s[i] == '-')
		i++;
	if (i < e && (s[i] == 'n' || s[i] == 'N' || s[i] == 'i' || s[i] == 'I')) {
		/* Name the case plainly instead of "not a number". */
		char w[4] = { 0 };
		for (size_t k = 0; k < 3 && i + k < e; k++)
			w[k] = (char)tolower((unsigned char)s[i + k]);
		if (strcmp(w, "nan") == 0 || strcmp(w, "inf") == 0)
			return TD_NUM_NONFINITE;
		return TD_NUM_BAD;
	}
	while (i < e && isdigit((unsigned char)s[i]))
		i++, digits++;
	if (i < e && s[i] == '.') {
		i++;
		while (i < e && isdigit((unsigned char)s[i]))
			i++, digits++;
	}
	if (digits == 0)
		return TD_NUM_BAD;
	if (i < e && (s[i] == 'e' || s[i] == 'E')) {
		size_t x = 0;
		i++;
		if (i < e && (s[i] == '+' || s[i] == '-'))
			i++;
		while (i < e && isdigit((unsigned char)s[i]))
			i++, x++;
		if (x == 0)
			return TD_NUM_BAD;
	}
	if (i != e)
		return TD_NUM_BAD;
	if (e - b > NUM_TEXT_MAX)
		return TD_NUM_TOOLONG;

	memcpy(buf, s + b, e - b);
	buf[e - b] = '\0';
	swap_point(buf, '.', locale_point());
	errno = 0;
	v = strtod(buf, NULL);
	if (errno == ERANGE)
		return fabs(v) > 1.0 ? TD_NUM_OVERFLOW : TD_NUM_UNDERFLOW;
	if (!isfinite(v))
		return TD_NUM_OVERFLOW;
	*out = v == 0.0 ? 0.0 : v; /* no negative zero */
	return TD_NUM_OK;
}

const char *
td_num_strerror(enum td_num_status st)
{
	switch (st) {
	case TD_NUM_OK:
		return "ok";
	case TD_NUM_EMPTY:
		return "empty value";
	case TD_NUM_BAD:
		return "not a decimal number";
	case TD_NUM_NONFINITE:
		return "NaN and infinity are not allowed";
	case TD_NUM_OVERFLOW:
		return "number too large";
	case TD_NUM_UNDERFLOW:
		return "number too small to represent";
	case TD_NUM_TOOLONG:
		return "number too long";
	}
	return "bad number";
}

static const double pow10tab[] = {
	1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
	1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22
};

/* Writes n with k digits after the point; drops trailing fraction zeros. */
static size_t
emit(char *buf, int neg, uint64_t n, int k)
{
	char dig[24];
	int nd = 0;
	size_t len = 0;

	while (k > 0 && n % 10 == 0) {
		n /= 10;
		k--;
	}
	do {
		dig[nd++] = (char)('0' + n % 10);
		n /= 10;
	} while (n);
	if (neg)
		buf[len++] = '-';
	if (nd <= k) {
		buf[len++] = '0';
		buf[len++] = '.';
		for (int z = 0; z < k - nd; z++)
			buf[len++] = '0';
		while (nd > 0)
			buf[len++] = dig[--nd];
	} else {
		while (nd > 0) {
			if (nd == k)
				buf[len++] = '.';
			buf[len++] = dig[--nd];
		}
	}
	buf[len] = '\0';
	return len;
}

/* Outside the plain range: exponent notation, fewest digits that read back. */
static size_t
format_slow(double x, char *buf)
{
	char point = locale_point();
	for (int prec = 1; prec <= 17; prec++) {
		char tmp[TD_NUM_BUF];
		snprintf(buf, TD_NUM_BUF, "%.*g", prec, x);
		memcpy(tmp, buf, TD_NUM_BUF);
		if (prec < 17 && strtod(tmp, NULL) != x)
			continue;
		swap_point(buf, point, '.');
		return strlen(buf);
	}
	return strlen(buf);
}

size_t
td_num_format(double x, char *buf)
{
	double a = fabs(x);
	int neg = x < 0;

	if (x == 0.0)
		return (size_t)snprintf(buf, TD_NUM_BUF, "0");
	if (!isfinite(x))
		return (size_t)snprintf(buf, TD_NUM_BUF, "%s",
		    isnan(x) ? "nan" : (neg ? "-inf" : "inf"));
	if (a < 1e-4 || a >= 1e17) /* where %g too would use an exponent */
		return format_slow(x, buf);

	/* Fewest fraction digits k such that n / 10^k == a.  Both n and 10^k
	 * are exact doubles, and division and strtod both round correctly, so
	 * the text "n * 10^-k" reads back as exactly a. */
	for (int k = 0; k <= 22; k++) {
		double y = a * pow10tab[k];
		double n;
		if (y >= 9007199254740992.0) /* 2^53 */
			break;
		n = nearbyint(y);
		if (n / pow10tab[k] == a)
			return emit(buf, neg, (uint64_t)n, k);
	}

	/* Otherwise 17 significant digits, correctly rounded: the product
	 * a * 10^k is exact as hi + lo, and hi >= 2^53 is an integer. */
	{
		int k = 16 - (int)floor(log10(a));
		for (;;) {
			double hi, lo;
			int64_t n;
			if (k < 0 || k > 22)
				return format_slow(x, buf);
			hi = a * pow10tab[k];
			lo = fma(a, pow10tab[k], -hi);
			if (hi < 1e16) {
				k++;
				continue;
			}
			if (hi >= 1e17) {
				k--;
				continue;
			}
			n = (int64_t)hi + (int64_t)llround(lo);
			return emit(buf, neg, (uint64_t)n, k);
		}
	}
}
