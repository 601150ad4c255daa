/* Fuzz target: the --set KEY=VALUE, --sweep KEY=FROM:TO:N, --locus
 * FROM:TO:N and --target OUTPUT=VALUE parsers.
 * The input, cut at its first NUL as an argv string would be, is given
 * to both.  A sweep that parses must give finite values from FROM to TO,
 * FROM and TO exactly at the ends, and never leave [min, max] of them.
 * Messages must stay inside the buffer whatever its size. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "td_args.h"
#include "td_error.h"
#include "td_params.h"
#include "td_report.h"
#include "td_solve.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define CANARY 0x5a

/* A message buffer of size bytes followed by a guard band. */
struct msgbuf {
	char m[1024];
	size_t size;
};

static void
msg_init(struct msgbuf *b, size_t size)
{
	memset(b->m, CANARY, sizeof(b->m));
	b->size = size;
}

static void
msg_check(const struct msgbuf *b, int must_have_text)
{
	if (!memchr(b->m, '\0', b->size))
		abort();
	for (size_t i = b->size; i < sizeof(b->m); i++)
		if ((unsigned char)b->m[i] != CANARY)
			abort();
	if (must_have_text && b->size > 1 && b->m[0] == '\0')
		abort();
}

static void
fuzz_set(const char *arg, size_t msize)
{
	struct msgbuf b;
	int id = -1, rc;
	double v = 0;
	char why[512];

	msg_init(&b, msize);
	rc = td_arg_set(arg, &id, &v, b.m, b.size);
	if (rc == 0) { /* any input: the 18 or an optional one */
		if (id < 0 || id >= TD_NINPUT || !isfinite(v))
			abort();
		if (td_param_check(id, v, why, sizeof(why)) != 0)
			abort();
		return;
	}
	if (rc != TD_ST_USAGE && rc != TD_ST_DATA)
		abort();
	msg_check(&b, 1);
}

static void
check_value(const struct td_sweep *sw, unsigned long long i)
{
	double lo = sw->from < sw->to ? sw->from : sw->to;
	double hi = sw->from < sw->to ? sw->to : sw->from;
	double v = td_sweep_value(sw, i);

	if (!isfinite(v) || v < lo || v > hi)
		abort();
}

static void
fuzz_sweep(const char *arg, size_t msize, const uint8_t *extra,
    size_t nextra)
{
	struct msgbuf b;
	struct td_sweep sw;
	int rc;

	msg_init(&b, msize);
	rc = td_arg_sweep(arg, &sw, b.m, b.size);
	if (rc != 0) {
		if (rc != TD_ST_USAGE && rc != TD_ST_DATA)
			abort();
		msg_check(&b, 1);
		return;
	}
	/* any input, the optional ones too (a rigid-frame truck's primary) */
	if (sw.id < 0 || sw.id >= TD_NINPUT || !isfinite(sw.from) ||
	    !isfinite(sw.to) || sw.n < 1)
		abort();
	if (sw.n == 1 && sw.from != sw.to)
		abort();
	if (td_sweep_value(&sw, 0) != sw.from ||
	    td_sweep_value(&sw, sw.n - 1) != sw.to)
		abort();
	/* The ends, their neighbours, the middle, and points the input picks. */
	{
		unsigned long long pts[] = { 1, 2, sw.n / 2, sw.n / 3,
		    sw.n > 2 ? sw.n - 2 : 0 };
		double prev = 0;
		for (size_t k = 0; k < sizeof(pts) / sizeof(pts[0]); k++)
			if (pts[k] < sw.n)
				check_value(&sw, pts[k]);
		for (size_t k = 0; k + 8 <= nextra && k < 64; k += 8) {
			unsigned long long i = 0;
			memcpy(&i, extra + k, 8);
			check_value(&sw, i % sw.n);
		}
		/* Monotonic from FROM to TO over the first steps. */
		for (unsigned long long i = 0; i < sw.n && i < 64; i++) {
			double v = td_sweep_value(&sw, i);
			if (i > 0 && (sw.from <= sw.to ? v < prev : v > prev))
				abort();
			prev = v;
		}
	}
}

/* A locus that parses has speeds in (0, TD_LOCUS_MAX_MPH]. */
static void
fuzz_locus(const char *arg, size_t msize)
{
	struct msgbuf b;
	struct td_sweep sw;
	int rc;

	msg_init(&b, msize);
	rc = td_arg_locus(arg, &sw, b.m, b.size);
	if (rc != 0) {
		if (rc != TD_ST_USAGE)
			abort();
		msg_check(&b, 1);
		return;
	}
	for (unsigned long long i = 0; i < sw.n && i < 16; i++) {
		double v = td_sweep_value(&sw, i);
		if (!(v > 0 && v <= TD_LOCUS_MAX_MPH))
			abort();
	}
}

/* A target that parses names a numeric result and a finite value. */
static void
fuzz_target(const char *arg, size_t msize)
{
	struct msgbuf b;
	struct td_target t;
	char text[160];
	int rc;

	msg_init(&b, msize);
	rc = td_arg_target(arg, &t, b.m, b.size);
	if (rc != 0) {
		if (rc != TD_ST_USAGE)
			abort();
		msg_check(&b, 1);
		return;
	}
	if (t.field < 0 || t.field >= TD_NRFIELD || td_rfields[t.field].is_text ||
	    !isfinite(t.value) || t.op > TD_TGT_LE)
		abort();
	td_target_text(&t, text, sizeof(text));
	if (!memchr(text, '\0', sizeof(text)))
		abort();
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const uint8_t *nul = memchr(data, '\0', size);
	size_t len = nul ? (size_t)(nul - data) : size;
	const uint8_t *extra = nul ? nul + 1 : data + size;
	size_t nextra = (size_t)(data + size - extra);
	/* Message buffer sizes: the one the program uses and a tight one. */
	size_t tight = nextra ? 1 + extra[0] % 96 : 7;
	char *arg = malloc(len + 1);

	if (!arg)
		abort();
	memcpy(arg, data, len);
	arg[len] = '\0';
	fuzz_set(arg, 512);
	fuzz_set(arg, tight);
	fuzz_sweep(arg, 512, extra, nextra);
	fuzz_sweep(arg, tight, extra, nextra);
	fuzz_locus(arg, 512);
	fuzz_locus(arg, tight);
	fuzz_target(arg, 512);
	fuzz_target(arg, tight);
	free(arg);
	return 0;
}
