/* --table and --sweep: rows in batches through an ordered pipeline.
 *
 * The calling thread reads (or, for a sweep, numbers) the rows into
 * batches and writes the batches out in their order; workers compute
 * them.  There are 2 jobs + 2 batches, so memory is bounded; with one
 * job the calling thread does everything. */
#include <errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "td_csv.h"
#include "td_error.h"
#include "td_stream.h"
#include "td_table.h"

#include "num_fast.h"

#define TABLE_ROWS 128      /* table rows a batch */
#define TABLE_BYTES 16384   /* input bytes a batch, beyond one record */
#define SWEEP_ROWS 512      /* sweep rows a batch */
#define MAX_JOBS 64

struct buf {
	char *p;
	size_t len, cap;
};

struct rec {
	size_t off, len;
	long line;
};

enum { FREE, FILLED, BUSY, DONE };

struct batch {
	int state;
	struct buf in;                /* table: the records, NUL-terminated */
	struct rec rec[TABLE_ROWS];
	int nrec;
	long too_long;                /* table: a record too long at this line */
	int open_quote;
	unsigned long long first;     /* sweep: rows first .. first + count */
	unsigned count;
	struct buf out, err;
	int errors;
	int oom;
};

struct pipe {
	pthread_mutex_t mu;
	pthread_cond_t work, done;
	struct batch *slot;
	unsigned nslot;
	unsigned long filled, next_work;
	int quit;
	void *ctx;
	void (*compute)(void *ctx, struct batch *b);
};

static int
reserve(struct buf *b, size_t more)
{
	size_t cap = b->cap ? b->cap : 8192;
	char *p;

	if (b->cap - b->len >= more)
		return 0;
	while (cap - b->len < more)
		cap *= 2;
	p = realloc(b->p, cap);
	if (!p)
		return -1;
	b->p = p;
	b->cap = cap;
	return 0;
}

/* Appends a message to the batch's messages. */
static void add_msg(struct batch *b, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
static void
add_msg(struct batch *b, const char *fmt, ...)
{
	va_list ap;
	int n;

	va_start(ap, fmt);
	n = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (n < 0 || reserve(&b->err, (size_t)n + 1) != 0) {
		b->oom = 1;
		return;
	}
	va_start(ap, fmt);
	vsnprintf(b->err.p + b->err.len, (size_t)n + 1, fmt, ap);
	va_end(ap);
	b->err.len += (size_t)n;
}

int
td_stream_cores(void)
{
	long n = sysconf(_SC_NPROCESSORS_ONLN);
	return n < 1 ? 1 : n > MAX_JOBS ? MAX_JOBS : (int)n;
}

static void *
worker(void *arg)
{
	struct pipe *p = arg;

	pthread_mutex_lock(&p->mu);
	for (;;) {
		struct batch *b;
		while (!p->quit && p->next_work == p->filled)
			pthread_cond_wait(&p->work, &p->mu);
		if (p->quit)
			break;
		b = &p->slot[p->next_work++ % p->nslot];
		b->state = BUSY;
		pthread_mutex_unlock(&p->mu);
		p->compute(p->ctx, b);
		pthread_mutex_lock(&p->mu);
		b->state = DONE;
		pthread_cond_broadcast(&p->done);
	}
	pthread_mutex_unlock(&p->mu);
	return NULL;
}

/* Waits for the oldest batch not written and writes it, the lock held
 * but let go while writing.  Returns emit's answer. */
static int
write_oldest(struct pipe *p, unsigned long *written, void *ctx,
    int (*emit)(void *, struct batch *))
{
	struct batch *w = &p->slot[*written % p->nslot];
	int stop;

	while (w->state != DONE)
		pthread_cond_wait(&p->done, &p->mu);
	pthread_mutex_unlock(&p->mu);
	stop = emit(ctx, w);
	pthread_mutex_lock(&p->mu);
	w->state = FREE;
	(*written)++;
	return stop;
}

/* Fills batches with fill (0: no more), computes them with compute and
 * writes them in order with emit (non-zero: stop). */
static void
run_pipe(int jobs, void *ctx, int (*fill)(void *, struct batch *),
    void (*compute)(void *, struct batch *), int (*emit)(void *, struct batch *))
{
	struct pipe p;
	pthread_t tid[MAX_JOBS];
	int started = 0, stop = 0;

	memset(&p, 0, sizeof(p));
	p.ctx = ctx;
	p.compute = compute;
	if (jobs <= 0)
		jobs = td_stream_cores();
	if (jobs > MAX_JOBS)
		jobs = MAX_JOBS;
	p.nslot = jobs > 1 ? 2 * (unsigned)jobs + 2 : 1;
	p.slot = calloc(p.nslot, sizeof(*p.slot));
	if (!p.slot) {
		p.nslot = 1;
		p.slot = calloc(1, sizeof(*p.slot));
		if (!p.slot)
			return;
		jobs = 1;
	}
	pthread_mutex_init(&p.mu, NULL);
	pthread_cond_init(&p.work, NULL);
	pthread_cond_init(&p.done, NULL);
	for (; jobs > 1 && started < jobs; started++)
		if (pthread_create(&tid[started], NULL, worker, &p) != 0)
			break;

	if (started == 0) {
		/* one job: no threads, no locks */
		while (!stop && fill(ctx, &p.slot[0])) {
			compute(ctx, &p.slot[0]);
			stop = emit(ctx, &p.slot[0]);
		}
	} else {
		unsigned long written = 0;
		pthread_mutex_lock(&p.mu);
		for (;;) {
			struct batch *b = &p.slot[p.filled % p.nslot];
			int more;
			/* a slot is free once the batch it held is written, and
			 * that is always the oldest batch not written */
			while (!stop && b->state != FREE)
				stop = write_oldest(&p, &written, ctx, emit);
			if (stop)
				break;
			pthread_mutex_unlock(&p.mu);
			more = fill(ctx, b);
			pthread_mutex_lock(&p.mu);
			if (!more) {
				/* the batches still out, in order */
				while (written < p.filled)
					if (write_oldest(&p, &written, ctx, emit))
						break;
				break;
			}
			b->state = FILLED;
			p.filled++;
			pthread_cond_signal(&p.work);
		}
		p.quit = 1;
		pthread_cond_broadcast(&p.work);
		pthread_mutex_unlock(&p.mu);
		for (int i = 0; i < started; i++)
			pthread_join(tid[i], NULL);
	}
	for (unsigned i = 0; i < p.nslot; i++) {
		free(p.slot[i].in.p);
		free(p.slot[i].out.p);
		free(p.slot[i].err.p);
	}
	free(p.slot);
	pthread_cond_destroy(&p.work);
	pthread_cond_destroy(&p.done);
	pthread_mutex_destroy(&p.mu);
}

/* Writes a batch's rows and messages.  Returns non-zero to stop: the
 * output failed, or memory ran out. */
static int
emit_batch(const struct td_stream *s, struct batch *b, int *errors)
{
	*errors += b->errors;
	if (b->out.len)
		fwrite(b->out.p, 1, b->out.len, s->out);
	if (b->err.len)
		fwrite(b->err.p, 1, b->err.len, s->err);
	if (b->oom) {
		fprintf(s->err, "%s: out of memory\n", s->progname);
		(*errors)++;
		return 1;
	}
	return ferror(s->out) != 0;
}

/* Room for one more row, or the batch is marked out of memory. */
static char *
row_space(struct batch *b)
{
	if (reserve(&b->out, TD_CSV_ROW_MAX) != 0) {
		b->oom = 1;
		return NULL;
	}
	return b->out.p + b->out.len;
}

/* ---- --table ---- */

struct table_ctx {
	const struct td_stream *s;
	struct td_columns cols;
	struct td_table t;
	struct td_csv_reader rd;
	char base_text[TD_NPARAM][TD_NUM_BUF];
	int fast;       /* every input column in the thesis's units */
	int verbatim;   /* the table is the 18 inputs in order, as the output
	                 * begins: a row of canonical numbers is copied */
	int done;
	int errors;
};

/* The common row: every input cell a plain number, nothing else in the
 * row.  Reads them into d and dec; 0 when the row needs td_table_row,
 * 1 when it does not, 2 when every number was written as td_num_format
 * writes it. */
static int
fast_row(const struct td_table *t, const char *line, size_t len,
    struct td_design *d, struct td_num_dec *dec)
{
	const char *p = line, *end = line + len;
	int canon = 1;

	for (int c = 0; c < t->ncol; c++) {
		int id = t->col_id[c];
		const char *q = p;
		if (id >= 0) {
			double v;
			/* records end in a NUL: no bounds to check */
			q = td_num_scan_plain(p, &v, &dec[id]);
			if (!q) {
				size_t n = td_num_scan_in(p, NULL, 0, &v, &dec[id]);
				if (n == 0)
					return 0;
				q = p + n;
			}
			d->v[id] = v;
			canon &= dec[id].canon;
		} else {
			for (; q < end && *q != ','; q++)
				if (*q == '"')
					return 0;
		}
		if (c + 1 < t->ncol) {
			if (q == end || *q != ',')
				return 0;
			p = q + 1;
		} else if (q != end) {
			return 0;
		}
	}
	return 1 + canon;
}

static void
table_compute(void *arg, struct batch *b)
{
	struct table_ctx *x = arg;
	const struct td_stream *s = x->s;
	struct td_design d = *s->base;
	struct td_row_text known;
	char msg[2048];

	b->out.len = b->err.len = 0;
	b->errors = 0;
	for (int i = 0; i < TD_NPARAM; i++) {
		known.text[i] = x->base_text[i][0] ? x->base_text[i] : NULL;
		known.dec[i].ok = 0;
	}
	for (int k = 0; k < b->nrec && !b->oom; k++) {
		char *line = b->in.p + b->rec[k].off, *row = row_space(b);
		size_t len = b->rec[k].len;
		struct td_results r;
		unsigned char have[TD_NPARAM];
		int fast;

		if (!row)
			break;
		fast = x->fast ? fast_row(&x->t, line, len, &d, known.dec) : 0;

		if (fast && td_design_check(&d, msg, sizeof(msg)) == 0) {
			td_compute(&d, &r);
			if (fast == 2 && x->verbatim) {
				/* the inputs as they are, then the results */
				memcpy(row, line, len);
				row[len] = ',';
				b->out.len += len + 1 + td_columns_row_from(&x->cols, TD_NPARAM,
				    row + len + 1, &d, &r, NULL, &known);
			} else {
				b->out.len += td_columns_row(&x->cols, row, &d, &r, NULL, &known);
			}
			continue;
		}
		/* anything else: the general reader, and its messages */
		for (int c = 0; c < x->t.ncol; c++)
			if (x->t.col_id[c] >= 0)
				known.dec[x->t.col_id[c]].ok = 0;
		if (td_table_row(&x->t, s->base, line, len, &d, &r, have, msg,
		    sizeof(msg)) == 0) {
			b->out.len += td_columns_row(&x->cols, row, &d, &r, NULL, &known);
			continue;
		}
		for (char *m = msg, *nl; m; m = nl ? nl + 1 : NULL) {
			nl = strchr(m, '\n');
			add_msg(b, "%s:%ld: %.*s\n", s->name, b->rec[k].line,
			    nl ? (int)(nl - m) : (int)strlen(m), m);
		}
		b->errors++;
		b->out.len += td_columns_row(&x->cols, row, &d, NULL, have, &known);
	}
}

static int
table_fill(void *arg, struct batch *b)
{
	struct table_ctx *x = arg;

	b->nrec = 0;
	b->in.len = 0;
	b->too_long = 0;
	while (!x->done && b->nrec < TABLE_ROWS && b->in.len < TABLE_BYTES) {
		char *rec;
		size_t len;
		long line;
		int rc = td_csv_next(&x->rd, &rec, &len, &line, &b->open_quote);
		if (rc <= 0) {
			x->done = 1;
			if (rc < 0)
				b->too_long = line;
			break;
		}
		if (reserve(&b->in, len + 1) != 0) {
			x->done = 1;
			b->oom = 1;
			break;
		}
		memcpy(b->in.p + b->in.len, rec, len + 1);
		b->rec[b->nrec].off = b->in.len;
		b->rec[b->nrec].len = len;
		b->rec[b->nrec].line = line;
		b->nrec++;
		b->in.len += len + 1;
	}
	return b->nrec > 0 || b->too_long || b->oom;
}

static void
too_long(const struct td_stream *s, long line, int open_quote)
{
	if (open_quote)
		fprintf(s->err, "%s:%ld: a quoted cell is not closed within %d bytes; "
		    "reading stops here\n", s->name, line, TD_CSV_LINE_MAX);
	else
		fprintf(s->err, "%s:%ld: line longer than %d bytes; reading stops here\n",
		    s->name, line, TD_CSV_LINE_MAX);
}

static int
table_emit(void *arg, struct batch *b)
{
	struct table_ctx *x = arg;
	int stop = emit_batch(x->s, b, &x->errors);

	if (b->too_long && !stop) {
		too_long(x->s, b->too_long, b->open_quote);
		x->errors++;
	}
	return stop;
}

int
td_stream_table(const struct td_stream *s, FILE *in)
{
	struct table_ctx x;
	char *rec, msg[512], head[2048];
	size_t len, hl;
	long line;
	int open_quote = 0, rc;

	memset(&x, 0, sizeof(x));
	x.s = s;
	if (s->cols)
		x.cols = *s->cols;
	else
		td_columns_all(&x.cols);
	if (td_csv_reader_init(&x.rd, in) != 0) {
		fprintf(s->err, "%s: out of memory\n", s->progname);
		return TD_EX_DATAERR;
	}
	/* The header: input keys in any order; result columns are ignored
	 * so that output can be fed back in. */
	rc = td_csv_next(&x.rd, &rec, &len, &line, &open_quote);
	if (rc <= 0) {
		if (rc < 0)
			too_long(s, line, open_quote);
		else
			fprintf(s->err, "%s: %s: empty: expected a header line of input "
			    "keys\n", s->progname, s->name);
		td_csv_reader_free(&x.rd);
		return TD_EX_DATAERR;
	}
	if (td_table_header(&x.t, rec, len, s->base->units, msg, sizeof(msg)) != 0) {
		fprintf(s->err, "%s:%ld: %s\n", s->name, line, msg);
		td_csv_reader_free(&x.rd);
		return TD_EX_DATAERR;
	}
	/* inputs not in the table are the base's on every row */
	for (int i = 0; i < TD_NPARAM; i++)
		td_csv_input(x.base_text[i], s->base, i);
	x.fast = 1;
	for (int c = 0; c < x.t.ncol; c++)
		if (x.t.col_id[c] >= 0) {
			x.base_text[x.t.col_id[c]][0] = '\0';
			if (x.t.col_units[c] != TD_UNITS_US)
				x.fast = 0;
		}
	x.verbatim = x.fast && x.t.ncol == TD_NPARAM && x.cols.n > TD_NPARAM &&
	    (s->base->units == TD_UNITS_US);
	for (int c = 0; x.verbatim && c < TD_NPARAM; c++)
		x.verbatim = x.t.col_id[c] == c && x.cols.col[c] == c;
	hl = td_columns_header(&x.cols, s->base->units, head, sizeof(head));
	fwrite(head, 1, hl, s->out);

	run_pipe(s->jobs, &x, table_fill, table_compute, table_emit);
	if (x.rd.error && !ferror(s->out)) {
		fprintf(s->err, "%s: %s: read error: %s\n", s->progname, s->name,
		    strerror(x.rd.error));
		x.errors++;
	}
	td_csv_reader_free(&x.rd);
	return x.errors ? TD_EX_DATAERR : 0;
}

/* ---- --sweep ---- */

struct sweep_ctx {
	const struct td_stream *s;
	const struct td_sweep *sw;
	struct td_columns cols;
	char base_text[TD_NPARAM][TD_NUM_BUF];
	/* when the output begins with the 18 inputs in order: the text of
	 * those before the swept one and of those after it, commas and all */
	int segments;
	char before[TD_NPARAM * TD_NUM_BUF], after[TD_NPARAM * TD_NUM_BUF];
	size_t before_len, after_len;
	unsigned long long next;
	int errors;
};

static int
sweep_fill(void *arg, struct batch *b)
{
	struct sweep_ctx *x = arg;
	unsigned long long left = x->sw->n - x->next;

	if (x->next >= x->sw->n)
		return 0;
	b->first = x->next;
	b->count = left < SWEEP_ROWS ? (unsigned)left : SWEEP_ROWS;
	x->next += b->count;
	return 1;
}

static void
sweep_compute(void *arg, struct batch *b)
{
	struct sweep_ctx *x = arg;
	const struct td_stream *s = x->s;
	int id = x->sw->id;
	int weights = id == TD_P_TRUCK_WEIGHT || id == TD_P_UNSPRUNG_WEIGHT;
	struct td_design d = *s->base;
	struct td_row_text known;
	char msg[512];

	b->out.len = b->err.len = 0;
	b->errors = 0;
	for (int i = 0; i < TD_NPARAM; i++) {
		known.text[i] = i == id ? NULL : x->base_text[i];
		known.dec[i].ok = 0;
	}
	for (unsigned k = 0; k < b->count && !b->oom; k++) {
		unsigned long long i = b->first + k;
		char *row = row_space(b);
		struct td_results r;
		int bad_value;

		if (!row)
			break;
		d.v[id] = td_from_units(td_sweep_value(x->sw, i), td_params[id].dim,
		    s->base->units);
		/* the base design is valid: only the swept input and the rule
		 * joining the two weights can fail */
		bad_value = td_param_check(id, d.v[id], msg, sizeof(msg)) != 0;
		if (bad_value || (weights && td_design_check(&d, msg, sizeof(msg)) != 0)) {
			unsigned char have[TD_NPARAM];
			memset(have, 1, sizeof(have));
			have[id] = !bad_value;
			add_msg(b, "%s: --sweep row %llu: %s\n", s->progname, i + 1, msg);
			b->errors++;
			b->out.len += td_columns_row(&x->cols, row, &d, NULL, have, &known);
		} else if (x->segments) {
			size_t n = x->before_len;
			td_compute(&d, &r);
			memcpy(row, x->before, n);
			n += td_csv_input(row + n, &d, id);
			row[n++] = ',';
			memcpy(row + n, x->after, x->after_len);
			n += x->after_len;
			b->out.len += n + td_columns_row_from(&x->cols, TD_NPARAM, row + n, &d,
			    &r, NULL, &known);
		} else {
			td_compute(&d, &r);
			b->out.len += td_columns_row(&x->cols, row, &d, &r, NULL, &known);
		}
	}
}

static int
sweep_emit(void *arg, struct batch *b)
{
	struct sweep_ctx *x = arg;
	return emit_batch(x->s, b, &x->errors);
}

int
td_stream_sweep(const struct td_stream *s, const struct td_sweep *sw)
{
	struct sweep_ctx x;
	char head[2048];
	size_t hl;

	memset(&x, 0, sizeof(x));
	x.s = s;
	x.sw = sw;
	if (s->cols)
		x.cols = *s->cols;
	else
		td_columns_all(&x.cols);
	/* every input but the swept one is the same on each row */
	x.segments = x.cols.n > TD_NPARAM;
	for (int i = 0; i < TD_NPARAM; i++) {
		size_t l = td_csv_input(x.base_text[i], s->base, i);
		char *seg = i < sw->id ? x.before : x.after;
		size_t *seg_len = i < sw->id ? &x.before_len : &x.after_len;
		x.segments &= x.cols.col[i] == i;
		if (i == sw->id)
			continue;
		memcpy(seg + *seg_len, x.base_text[i], l);
		seg[*seg_len + l] = ',';
		*seg_len += l + 1;
	}
	hl = td_columns_header(&x.cols, s->base->units, head, sizeof(head));
	fwrite(head, 1, hl, s->out);
	run_pipe(s->jobs, &x, sweep_fill, sweep_compute, sweep_emit);
	return x.errors ? TD_EX_DATAERR : 0;
}
