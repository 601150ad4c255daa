/* Fuzz target: the number reader against strtod, and the writer.
 * The input is read as a number by td_num_parse and compared, status and
 * bits, with strtod in the C locale under the same grammar (a decimal,
 * no hex, nan or inf; blanks around).  Its first 8 bytes, as a double,
 * are written by td_num_format: the text must read back bit for bit, and
 * no decimal of one digit fewer may. */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_num.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define TEXT_MAX 400

static int
blank(char c)
{
	return c == ' ' || c == '\t';
}

/* The status td_num_parse must give, and the value when OK. */
static enum td_num_status
expected(const char *s, size_t len, double *v)
{
	size_t b = 0, e = len, i;
	char *end, *copy;

	while (b < e && blank(s[b]))
		b++;
	while (e > b && blank(s[e - 1]))
		e--;
	if (b == e)
		return TD_NUM_EMPTY;
	i = b + (s[b] == '+' || s[b] == '-');
	if (i < e && s[i] && strchr("nNiI", s[i])) {
		if (e - i >= 3 && ((s[i] | 0x20) == 'n' ? (s[i + 1] | 0x20) == 'a' &&
		    (s[i + 2] | 0x20) == 'n' : (s[i] | 0x20) == 'i' &&
		    (s[i + 1] | 0x20) == 'n' && (s[i + 2] | 0x20) == 'f'))
			return TD_NUM_NONFINITE;
		return TD_NUM_BAD;
	}
	/* strtod's decimal grammar, without what it takes beyond ours */
	if (i == e || !(s[i] == '.' || (s[i] >= '0' && s[i] <= '9')))
		return TD_NUM_BAD;
	for (size_t k = b; k < e; k++)
		if (!strchr("0123456789.eE+-", s[k]) || !s[k])
			return TD_NUM_BAD;
	copy = malloc(e - b + 1);
	if (!copy)
		abort();
	memcpy(copy, s + b, e - b);
	copy[e - b] = '\0';
	errno = 0;
	*v = strtod(copy, &end);
	{
		int full = end == copy + (e - b), err = errno;
		free(copy);
		if (!full)
			return TD_NUM_BAD;
		if (e - b > TEXT_MAX)
			return TD_NUM_TOOLONG;
		if (err == ERANGE)
			return fabs(*v) > 1 ? TD_NUM_OVERFLOW : TD_NUM_UNDERFLOW;
	}
	if (*v == 0)
		*v = 0;
	return TD_NUM_OK;
}

static void
check_parse(const char *s, size_t len)
{
	double got = 0, want = 0;
	enum td_num_status st = td_num_parse(s, len, &got);

	if (st != expected(s, len, &want))
		abort();
	if (st == TD_NUM_OK && memcmp(&got, &want, sizeof(got)) != 0)
		abort();
}

static void
check_format(double x)
{
	char buf[TD_NUM_BUF], dig[TD_NUM_BUF], t[64];
	size_t n = td_num_format(x, buf), nd = 0;
	double back;
	int e = 0, point = 0;

	if (n == 0 || n >= TD_NUM_BUF || buf[n] != '\0')
		abort();
	if (!isfinite(x))
		return;
	if (strtod(buf, NULL) != x)
		abort();
	/* the reader refuses subnormals as too small */
	switch (td_num_parse(buf, n, &back)) {
	case TD_NUM_OK:
		if (back != x)
			abort();
		break;
	case TD_NUM_UNDERFLOW:
		if (fabs(x) >= DBL_MIN)
			abort();
		break;
	default:
		abort();
	}
	/* the digits and the power of ten of the last one */
	for (const char *p = buf; *p && *p != 'e'; p++) {
		if (*p == '.') {
			point = 1;
		} else if (*p >= '0' && *p <= '9') {
			if (nd || *p != '0')
				dig[nd++] = *p;
			e -= point;
		}
	}
	if (strchr(buf, 'e'))
		e += atoi(strchr(buf, 'e') + 1);
	while (nd > 1 && dig[nd - 1] == '0')
		nd--, e++;
	dig[nd] = '\0';
	if (nd > 1) {
		unsigned long long trunc = strtoull(dig, NULL, 10) / 10;
		for (unsigned up = 0; up < 2; up++) {
			snprintf(t, sizeof(t), "%s%llue%d", x < 0 ? "-" : "", trunc + up, e + 1);
			if (strtod(t, NULL) == x)
				abort(); /* not the shortest */
		}
	}
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	check_parse((const char *)data, size);
	if (size >= sizeof(double)) {
		double x;
		memcpy(&x, data, sizeof(x));
		check_format(x);
	}
	return 0;
}
