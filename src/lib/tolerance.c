/* Tolerances: the draws, the samples evaluated on every core, and their
 * statistics (the spec is read in tolerance_args.c). */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_rng.h>

#include "td_cases.h"
#include "td_error.h"
#include "td_num.h"
#include "td_primary.h"
#include "td_spread.h"
#include "td_tolerance.h"

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF /* see spread.c */
#endif

const int td_spread_field[TD_NSPREAD] = {
#define TD_X_ROW(f) [TD_S_##f] = TD_RF_##f,
	TD_SPREAD_FIELDS(TD_X_ROW)
#undef TD_X_ROW
};
const double td_q_prob[TD_NQ] = { 0, 0.01, 0.05, 0.5, 0.95, 0.99, 1 };
const char *const td_q_name[TD_NQ] = {
	"min", "p1", "p5", "p50", "p95", "p99", "max"
};

const char *
td_spread_none(int s)
{
	switch (td_spread_field[s]) {
	case TD_RF_ROLL_HZ:
		return "unstable in roll";
	case TD_RF_DAMPED_VERTICAL_HZ:
		return "no oscillation";
	case TD_RF_HUNTING_MPH:
	case TD_RF_HUNTING_MARGIN:
		return "stable at every speed";
	default:
		return NULL;
	}
}

void
td_tol_result_init(struct td_tol_result *res)
{
	memset(res, 0, sizeof(*res));
}

void
td_tol_result_free(struct td_tol_result *res)
{
	free(res->stats);
	free(res->work);
	td_tol_result_init(res);
}

/* ---- the run ---- */

/* Samples come in blocks of BLOCK, each drawn from its own generator
 * seeded from the seed and the block's number: the blocks can be drawn
 * and evaluated on any thread, in any order, and give the same samples. */
#define BLOCK 16384
#define MAX_THREADS 8

/* One thread's block of samples and what it counts over it. */
struct block {
	const struct td_design *base;
	const struct td_tol_spec *spec;
	double *work;              /* TD_NSPREAD arrays of spec->samples, or
	                            * NULL: no statistics, only the counts */
	int all_invalid;           /* the case itself fails validation */
	long first, n;             /* samples first .. first + n - 1 */
	/* the thread's own */
	gsl_rng *rng;
	double *factor;            /* BLOCK x spec->n perturbation factors */
	unsigned char *valid;      /* BLOCK */
	struct td_results *res;    /* BLOCK, when a callback wants them */
	struct td_design *w;
	/* the counts */
	long invalid, first_invalid;
	char why[256];
	long vertical_low, vertical_high, roll_low, roll_high, roll_unstable;
	long margin_low;
};

/* The seed of block b: the two mixed (SplitMix64's finaliser), so that
 * neighbouring blocks start far apart. */
static unsigned long
block_seed(unsigned long seed, long b)
{
	unsigned long long z = ((unsigned long long)seed << 32) ^
	    (unsigned long long)b;
	z += 0x9e3779b97f4a7c15ULL;
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	z ^= z >> 31;
	return (unsigned long)(z & 0xffffffffUL);
}

/* The perturbation factors of the block's samples, in order: for each
 * sample, one draw for each tolerance in the order given. */
static void
draw(struct block *b)
{
	const struct td_tol_spec *spec = b->spec;
	double spare = NAN;

	gsl_rng_set(b->rng, block_seed(spec->seed, b->first / BLOCK));
	for (long s = 0; s < b->n; s++)
		for (int t = 0; t < spec->n; t++) {
			const struct td_tolerance *tol = &spec->tol[t];
			double z = tol->kind == TD_SPREAD_UNIFORM ?
			    2 * td_rng_uniform(b->rng) - 1 :
			    td_rng_normal(b->rng, &spare);
			b->factor[(size_t)s * (size_t)spec->n + (size_t)t] =
			    1 + tol->pct / 100 * z;
		}
}

/* Sample s of the block: the case design with its perturbations. */
static void
sample_design(const struct block *b, long s, struct td_design *w)
{
	const double *f = b->factor + (size_t)s * (size_t)b->spec->n;

	memcpy(w->v, b->base->v, sizeof(w->v));
	memcpy(w->has, b->base->has, sizeof(w->has));
	for (int t = 0; t < b->spec->n; t++) {
		int id = b->spec->tol[t].id;
		td_design_set(w, id, b->base->v[id] * f[t]);
	}
}

static double
spread_value(const struct td_results *r, int s)
{
	double v;
	const char *text;
	int f = td_spread_field[s];

	if (td_result_field(r, f, &v, &text) == 1)
		return v;
	return f == TD_RF_HUNTING_MPH || f == TD_RF_HUNTING_MARGIN ?
	    INFINITY : -INFINITY;
}

/* td_design_check() of a sample whose base passed it: only what the
 * perturbations can break (their own ranges, the unsprung weight below
 * the truck weight, the rules of the optional inputs) can fail.  The
 * tests check that both agree. */
static int
sample_valid(const struct td_tol_spec *spec, const struct td_design *w)
{
	char msg[8];
	int joint = 0, optional = 0;

	for (int t = 0; t < spec->n; t++) {
		int id = spec->tol[t].id;
		if (td_param_check(id, w->v[id], msg, 0) != 0)
			return 0;
		joint |= id == TD_P_UNSPRUNG_WEIGHT || id == TD_P_TRUCK_WEIGHT;
		optional |= id >= TD_NPARAM;
	}
	if (joint && !(w->v[TD_P_UNSPRUNG_WEIGHT] < w->v[TD_P_TRUCK_WEIGHT]))
		return 0;
	/* a rigid-frame truck's mass split, which most inputs move */
	if (td_primary_split_check(w, msg, 0) != 0)
		return 0;
	return !optional || td_optional_check(w, msg, 0, NULL) == 0;
}

static void *
evaluate(void *arg)
{
	struct block *b = arg;
	long total = b->spec->samples;

	draw(b);
	*b->w = *b->base;
	for (long s = 0; s < b->n; s++) {
		long i = b->first + s;
		struct td_results r;
		sample_design(b, s, b->w);
		if (b->all_invalid || !sample_valid(b->spec, b->w)) {
			b->valid[s] = 0;
			if (b->invalid++ == 0) {
				b->first_invalid = i;
				(void)td_design_check(b->w, b->why, sizeof(b->why));
			}
			for (int k = 0; b->work && k < TD_NSPREAD; k++)
				b->work[(size_t)k * (size_t)total + (size_t)i] = NAN;
			continue;
		}
		b->valid[s] = 1;
		td_compute(b->w, &r);
		if (b->res)
			b->res[s] = r;
		for (int k = 0; b->work && k < TD_NSPREAD; k++)
			b->work[(size_t)k * (size_t)total + (size_t)i] =
			    spread_value(&r, k);
		b->vertical_low += r.vertical_band == TD_BAND_LOW;
		b->vertical_high += r.vertical_band == TD_BAND_HIGH;
		b->roll_low += r.roll_band == TD_BAND_LOW;
		b->roll_high += r.roll_band == TD_BAND_HIGH;
		b->roll_unstable += r.roll_band == TD_BAND_UNSTABLE;
		b->margin_low += r.margin_band == TD_BAND_LOW;
	}
	return NULL;
}

static int
thread_count(int nthreads)
{
	long n = nthreads > 0 ? nthreads : sysconf(_SC_NPROCESSORS_ONLN);
	return n < 1 ? 1 : n > MAX_THREADS ? MAX_THREADS : (int)n;
}

/* Adds a block's counts to st; blocks come in sample order, so that the
 * first invalid sample is the first. */
static void
merge(const struct block *b, struct td_tol_stats *st)
{
	if (b->invalid && st->first_invalid < 0) {
		st->first_invalid = b->first_invalid;
		memcpy(st->invalid_why, b->why, sizeof(b->why));
	}
	st->invalid += b->invalid;
	st->vertical_low += b->vertical_low;
	st->vertical_high += b->vertical_high;
	st->roll_low += b->roll_low;
	st->roll_high += b->roll_high;
	st->roll_unstable += b->roll_unstable;
	st->margin_low += b->margin_low;
}

/* Statistics over the values of one result, NaN (invalid) dropped. */
struct stat_job {
	double *a;
	long n;
	struct td_spread_stat *out;
};

static void *
stat_one(void *arg)
{
	struct stat_job *j = arg;
	long m = 0;

	for (long i = 0; i < j->n; i++)
		if (!isnan(j->a[i]))
			j->a[m++] = j->a[i];
	j->out->none_below = j->out->none_above = 0;
	for (long i = 0; i < m; i++) {
		j->out->none_below += j->a[i] == -INFINITY;
		j->out->none_above += j->a[i] == INFINITY;
	}
	j->out->n = m - j->out->none_below - j->out->none_above;
	if (m > 0)
		td_quantiles(j->a, (size_t)m, td_q_prob, TD_NQ, j->out->q);
	else
		for (int q = 0; q < TD_NQ; q++)
			j->out->q[q] = 0;
	return NULL;
}

static void
statistics(double *work, long n, int nt, struct td_tol_stats *st)
{
	struct stat_job jobs[TD_NSPREAD];
	pthread_t tid[TD_NSPREAD];
	int started[TD_NSPREAD] = { 0 };

	for (int k = 0; k < TD_NSPREAD; k++) {
		jobs[k].a = work + (size_t)k * (size_t)n;
		jobs[k].n = n;
		jobs[k].out = &st->stat[k];
	}
	/* one result a thread, the calling thread taking its share */
	for (int k = 0; k < TD_NSPREAD; k++)
		if (nt > 1 && k % nt != 0 && n >= 4096)
			started[k] = pthread_create(&tid[k], NULL, stat_one, &jobs[k]) == 0;
	for (int k = 0; k < TD_NSPREAD; k++)
		if (!started[k])
			stat_one(&jobs[k]);
	for (int k = 0; k < TD_NSPREAD; k++)
		if (started[k])
			pthread_join(tid[k], NULL);
}

/* A tolerance on an input the design lacks cannot be drawn. */
static int
spec_check(const struct td_design *base, const struct td_tol_spec *spec,
    char *msg, size_t size)
{
	if (spec->n == 0) {
		snprintf(msg, size, "no tolerance given");
		return -1;
	}
	for (int t = 0; t < spec->n; t++)
		if (!td_input_present(base, spec->tol[t].id)) {
			snprintf(msg, size, "--tolerance %s: the design has no %s",
			    td_params[spec->tol[t].id].key,
			    td_params[spec->tol[t].id].key);
			return -1;
		}
	return 0;
}

static int
reserve(struct td_tol_result *res, long ncases, long samples, int stats)
{
	if (ncases > res->cap) {
		struct td_tol_stats *s = realloc(res->stats, sizeof(*s) * (size_t)ncases);
		if (!s)
			return -1;
		res->stats = s;
		res->cap = ncases;
	}
	if (stats && samples * TD_NSPREAD > res->work_cap) {
		double *w = realloc(res->work, sizeof(*w) * (size_t)samples * TD_NSPREAD);
		if (!w)
			return -1;
		res->work = w;
		res->work_cap = samples * TD_NSPREAD;
	}
	return 0;
}

/* The threads' own buffers. */
static int
blocks_alloc(struct block *b, int nt, const struct td_tol_spec *spec, int fn)
{
	for (int t = 0; t < nt; t++) {
		b[t].rng = gsl_rng_alloc(gsl_rng_mt19937);
		b[t].factor = malloc(sizeof(double) * BLOCK * (size_t)spec->n);
		b[t].valid = malloc(BLOCK);
		b[t].w = malloc(sizeof(*b[t].w));
		b[t].res = fn ? malloc(sizeof(*b[t].res) * BLOCK) : NULL;
		if (!b[t].rng || !b[t].factor || !b[t].valid || !b[t].w ||
		    (fn && !b[t].res))
			return -1;
	}
	return 0;
}

static void
blocks_free(struct block *b, int nt)
{
	for (int t = 0; t < nt; t++) {
		if (b[t].rng)
			gsl_rng_free(b[t].rng);
		free(b[t].factor);
		free(b[t].valid);
		free(b[t].w);
		free(b[t].res);
	}
}

/* Evaluates blocks first, first + 1, ... (up to nt of them) at once, the
 * calling thread taking the first. */
static void
round_of_blocks(struct block *b, int nt)
{
	pthread_t tid[MAX_THREADS];
	int started[MAX_THREADS] = { 0 };

	for (int t = 1; t < nt; t++)
		started[t] = pthread_create(&tid[t], NULL, evaluate, &b[t]) == 0;
	evaluate(&b[0]);
	for (int t = 1; t < nt; t++) {
		if (started[t])
			pthread_join(tid[t], NULL);
		else
			evaluate(&b[t]);
	}
}

/* td_tol_run; without stats, no quantiles and no memory a sample: what
 * streams the samples (td_tol_csv) runs in bounded memory. */
int
td_tol_run_stream(const struct td_design *base, const struct td_tol_spec *spec,
    int nthreads, struct td_tol_result *res, td_tol_sample_fn fn, void *ctx,
    int stats, char *msg, size_t size)
{
	long ncases = td_cases_count(&base->cases);
	long nblocks = (spec->samples + BLOCK - 1) / BLOCK;
	int nt = thread_count(nthreads), rc = 0;
	struct block b[MAX_THREADS];
	struct td_design *cd = malloc(sizeof(*cd));

	memset(b, 0, sizeof(b));

	if (spec_check(base, spec, msg, size) != 0) {
		free(cd);
		return -1;
	}
	if (ncases == 0)
		ncases = 1;
	if (nt > nblocks)
		nt = (int)nblocks;
	if (!cd || blocks_alloc(b, nt, spec, fn != NULL) != 0 ||
	    reserve(res, ncases, spec->samples, stats) != 0) {
		snprintf(msg, size, "out of memory for %ld samples", spec->samples);
		rc = -1;
		goto out;
	}
	res->ncases = ncases;
	for (long k = 0; k < ncases && rc == 0; k++) {
		struct td_tol_stats *st = &res->stats[k];
		char why[256];
		int case_invalid;
		if (base->cases.nlines)
			td_case_design(base, k, cd);
		else
			*cd = *base;
		memset(st, 0, sizeof(*st));
		st->samples = spec->samples;
		st->first_invalid = -1;
		/* a case that is invalid itself: so is every sample of it */
		case_invalid = td_design_check(cd, why, sizeof(why)) != 0;
		for (long first = 0; first < nblocks && rc == 0; first += nt) {
			int nb = nblocks - first < nt ? (int)(nblocks - first) : nt;
			for (int t = 0; t < nb; t++) {
				struct block *x = &b[t];
				x->base = cd;
				x->spec = spec;
				x->work = stats ? res->work : NULL;
				x->all_invalid = case_invalid;
				x->first = (first + t) * BLOCK;
				x->n = spec->samples - x->first < BLOCK ?
				    spec->samples - x->first : BLOCK;
				x->invalid = x->vertical_low = x->vertical_high = 0;
				x->roll_low = x->roll_high = x->roll_unstable = 0;
				x->margin_low = 0;
				x->first_invalid = -1;
			}
			round_of_blocks(b, nb);
			for (int t = 0; t < nb; t++)
				merge(&b[t], st);
			/* the samples, in order */
			for (int t = 0; fn && t < nb && rc == 0; t++)
				for (long s = 0; s < b[t].n && rc == 0; s++) {
					char swhy[256] = "";
					*b[t].w = *cd;
					sample_design(&b[t], s, b[t].w);
					if (!b[t].valid[s])
						(void)td_design_check(b[t].w, swhy, sizeof(swhy));
					rc = fn(ctx, k, b[t].first + s, b[t].w,
					    b[t].valid[s] ? &b[t].res[s] : NULL, swhy);
				}
		}
		st->valid = st->samples - st->invalid;
		if (stats)
			statistics(res->work, spec->samples, nt, st);
	}
out:
	blocks_free(b, nt);
	free(cd);
	return rc;
}

int
td_tol_run(const struct td_design *base, const struct td_tol_spec *spec,
    int nthreads, struct td_tol_result *res, td_tol_sample_fn fn, void *ctx,
    char *msg, size_t size)
{
	return td_tol_run_stream(base, spec, nthreads, res, fn, ctx, 1, msg,
	    size);
}
