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

/* Writes n with k digits after the point; drops trailing fraction zeros.
 * Digits go two at a time: this runs for every number of a CSV row. */
static size_t
emit(char *buf, int neg, uint64_t n, int k)
{
	static const char pairs[] =
	    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
	    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
	    "8081828384858687888990919293949596979899";
	char dig[24], *p = dig + sizeof(dig);
	size_t len = 0;
	int nd;

	while (k > 0 && n % 10 == 0) {
		n /= 10;
		k--;
	}
	while (n >= 100) {
		unsigned r = (unsigned)(n % 100);
		n /= 100;
		p -= 2;
		memcpy(p, pairs + (size_t)2 * r, 2);
	}
	if (n >= 10) {
		p -= 2;
		memcpy(p, pairs + 2 * n, 2);
	} else {
		*--p = (char)('0' + n);
	}
	nd = (int)(dig + sizeof(dig) - p);
	if (neg)
		buf[len++] = '-';
	if (nd <= k) {
		buf[len++] = '0';
		buf[len++] = '.';
		memset(buf + len, '0', (size_t)(k - nd));
		len += (size_t)(k - nd);
		memcpy(buf + len, p, (size_t)nd);
		len += (size_t)nd;
	} else {
		memcpy(buf + len, p, (size_t)(nd - k));
		len += (size_t)(nd - k);
		if (k > 0) {
			buf[len++] = '.';
			memcpy(buf + len, p + nd - k, (size_t)k);
			len += (size_t)k;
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

/* (whole + frac) / unit rounded to the nearest integer, where whole +
 * frac is an exact product (frac the small remainder): rounding the
 * exact value once, never a rounded one again. */
static uint64_t
round_digits(uint64_t whole, double frac, uint64_t unit)
{
	/* whole is a multiple of up to 16 above 2^53, so frac can exceed a
	 * unit of the last digit: carry it first, then round what is left */
	uint64_t q, rem;
	double t, carry;

	if (unit == 1)
		return (uint64_t)((int64_t)whole + (int64_t)llround(frac));
	/* one digit dropped is the common case: a constant divisor is cheap */
	if (unit == 10) {
		q = whole / 10;
		rem = whole - q * 10;
	} else {
		q = whole / unit;
		rem = whole - q * unit;
	}
	t = (double)rem + frac;
	carry = floor(t / (double)unit);
	q = (uint64_t)((int64_t)q + (int64_t)carry);
	t -= carry * (double)unit;
	if (t > (double)unit / 2 || (t == (double)unit / 2 && (q & 1)))
		q++;
	return q;
}

/* Writes a (>= 1e-4, < 1e17) with the fewest significant digits that
 * read back: the exact decimal expansion rounded to 16 or 17 digits, or
 * to fewer when those still read back. */
static size_t
format_digits(double a, int neg, char *buf)
{
	static const uint64_t p10[] = {
		1, 10, 100, 1000, 10000, 100000, 1000000, 10000000,
		100000000, 1000000000, 10000000000ULL, 100000000000ULL,
		1000000000000ULL, 10000000000000ULL, 100000000000000ULL,
		1000000000000000ULL, 10000000000000000ULL
	};
	int e2, k, lo_len, hi_len, ok_len;
	uint64_t whole = 0;
	double frac = 0;

	/* The decimal exponent from the binary one; the loop corrects it.
	 * The product a * 10^k is exact as hi + lo (fma), and hi >= 1e16 >
	 * 2^53 is an integer: n17 is correctly rounded, and 17 digits always
	 * read back. */
	frexp(a, &e2);
	k = 16 - (int)floor((e2 - 1) * 0.30102999566398119521);
	for (;;) {
		double hi, lo;
		if (k < 0 || k > 22)
			return 0;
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
		whole = (uint64_t)hi;
		frac = lo;
		break;
	}
	/* Shorter roundings of those digits: len digits with k - (17 - len)
	 * fraction digits read back when n / 10^that == a, a test that is
	 * exact only while n < 2^53, else the text is read back.  Fewer
	 * digits fail before more do, so bisect.  Most results need 16 or
	 * 17 digits: look there first. */
	lo_len = 1;
	hi_len = 17;
	ok_len = 17;
	for (int probe = 0; lo_len < hi_len; probe++) {
		static const int first[] = { 16, 15 };
		int len = probe < 2 ? first[probe] : (lo_len + hi_len) / 2;
		int drop, kl;
		uint64_t n;
		if (len < lo_len || len >= hi_len)
			len = (lo_len + hi_len) / 2;
		drop = 17 - len;
		kl = k - drop;
		n = round_digits(whole, frac, p10[drop]);
		if (kl < 0 || kl > 22 || n >= 9007199254740992ULL) {
			/* beyond the exact test (only 16 digits with a leading
			 * 9007 or more): read the text back */
			char t[TD_NUM_BUF];
			double back;
			size_t tl = emit(t, 0, n, kl < 0 ? 0 : kl);
			hi_len = len;
			if (kl >= 0 && td_num_parse(t, tl, &back) == TD_NUM_OK &&
			    back == a)
				ok_len = len;
		} else if ((double)n / pow10tab[kl] == a) {
			hi_len = len;
			ok_len = len;
		} else {
			lo_len = len + 1;
		}
	}
	{
		int drop = 17 - ok_len;
		return emit(buf, neg, round_digits(whole, frac, p10[drop]), k - drop);
	}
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

	/* Values with few decimals (most inputs): the fewest fraction digits
	 * k such that n / 10^k == a.  n and 10^k are exact doubles, and
	 * division and strtod both round correctly, so "n * 10^-k" reads
	 * back as exactly a. */
	{
		/* a quick filter first: with at most 3 decimals, a * 1000 is an
		 * integer to within rounding; most results are not */
		double y3 = a * 1000;
		if (fabs(y3 - nearbyint(y3)) > y3 * 1e-12)
			goto digits;
	}
	for (int k = 0; k <= 3; k++) {
		double y = a * pow10tab[k], n;
		if (y >= 9007199254740992.0) /* 2^53 */
			break;
		n = nearbyint(y);
		if (n / pow10tab[k] == a)
			return emit(buf, neg, (uint64_t)n, k);
	}
digits:
	{
		size_t n = format_digits(a, neg, buf);
		return n ? n : format_slow(x, buf);
	}
}
