/* The reports of a tolerance study: text, JSON and the CSV sample
 * stream. */
#include <math.h>
#include <string.h>

#include "td_cases.h"
#include "td_csv.h"
#include "td_num.h"
#include "td_tolerance.h"

/* The shares outside the bands, in report order. */
enum { SH_VERT_LOW, SH_VERT_HIGH, SH_ROLL_LOW, SH_ROLL_HIGH, SH_ROLL_UNSTABLE,
	SH_MARGIN_LOW, NSHARE };
static const char *const share_key[NSHARE] = {
	"vertical_low", "vertical_high", "roll_low", "roll_high", "roll_unstable",
	"margin_low"
};

static long
share(const struct td_tol_stats *st, int k)
{
	const long c[NSHARE] = { st->vertical_low, st->vertical_high, st->roll_low,
		st->roll_high, st->roll_unstable, st->margin_low };
	return c[k];
}

static double
pct(long count, long of)
{
	return of > 0 ? 100.0 * (double)count / (double)of : 0;
}

static void
case_name(const struct td_design *base, long k, char *buf, size_t size)
{
	if (base->cases.nlines)
		td_case_name(base, k, buf, size);
	else
		snprintf(buf, size, "nominal");
}

/* A statistic for the text table: the value in units u, or a word. */
static void
q_text(char *buf, size_t size, double q, int s, enum td_units u)
{
	int f = td_spread_field[s];

	if (q == -INFINITY)
		snprintf(buf, size, "%s", f == TD_RF_ROLL_HZ ? "unstable" : "none");
	else if (q == INFINITY)
		snprintf(buf, size, "stable");
	else
		snprintf(buf, size, "%.3f", td_to_units(q, td_rfields[f].dim, u));
}

static void
text_case(FILE *f, const struct td_design *d, const struct td_tol_stats *st)
{
	enum td_units u = d->units;
	char label[64];

	fprintf(f, "%-28s", "result");
	for (int q = 0; q < TD_NQ; q++)
		fprintf(f, " %9s", q == 0 || q == TD_NQ - 1 ? td_q_name[q] :
		    q == TD_Q_P1 ? "P1" : q == TD_Q_P5 ? "P5" : q == TD_Q_P50 ? "P50" :
		    q == TD_Q_P95 ? "P95" : "P99");
	fputc('\n', f);
	for (int s = 0; s < TD_NSPREAD; s++) {
		const struct td_spread_stat *x = &st->stat[s];
		int fld = td_spread_field[s];
		const char *unit = td_rfield_unit(fld, u);
		snprintf(label, sizeof(label), "%s%s%s%s", td_rfield_name(fld, u),
		    unit[0] ? " (" : "", unit, unit[0] ? ")" : "");
		fprintf(f, "%-28s", label);
		for (int q = 0; q < TD_NQ && st->valid > 0; q++) {
			char cell[32];
			q_text(cell, sizeof(cell), x->q[q], s, u);
			fprintf(f, " %9s", cell);
		}
		if (x->none_below + x->none_above)
			fprintf(f, "  %ld %s", x->none_below + x->none_above,
			    td_spread_none(s));
		fputc('\n', f);
	}
	fprintf(f, "Outside, of %ld valid sample%s:\n", st->valid,
	    st->valid == 1 ? "" : "s");
	snprintf(label, sizeof(label), "vertical band %.2f-%.2f Hz",
	    d->lim[TD_L_VERTICAL_HZ_MIN], d->lim[TD_L_VERTICAL_HZ_MAX]);
	fprintf(f, "  %-30s %7.2f %%  (low %.2f %%, high %.2f %%)\n", label,
	    pct(st->vertical_low + st->vertical_high, st->valid),
	    pct(st->vertical_low, st->valid), pct(st->vertical_high, st->valid));
	snprintf(label, sizeof(label), "roll band %.2f-%.2f Hz",
	    d->lim[TD_L_ROLL_HZ_MIN], d->lim[TD_L_ROLL_HZ_MAX]);
	fprintf(f, "  %-30s %7.2f %%  (low %.2f %%, high %.2f %%, unstable "
	    "%.2f %%)\n", label,
	    pct(st->roll_low + st->roll_high + st->roll_unstable, st->valid),
	    pct(st->roll_low, st->valid), pct(st->roll_high, st->valid),
	    pct(st->roll_unstable, st->valid));
	snprintf(label, sizeof(label), "hunting margin below %.2f",
	    d->lim[TD_L_REQUIRED_MARGIN]);
	fprintf(f, "  %-30s %7.2f %%\n", label, pct(st->margin_low, st->valid));
	fprintf(f, "  %-30s %7.2f %%\n", "unstable in roll",
	    pct(st->roll_unstable, st->valid));
	if (st->invalid)
		fprintf(f, "Invalid samples: %ld of %ld (%.2f %%), not in the "
		    "statistics; the first, sample %ld: %s\n", st->invalid,
		    st->samples, pct(st->invalid, st->samples), st->first_invalid + 1,
		    st->invalid_why);
	else
		fprintf(f, "Invalid samples: none\n");
}

void
td_tol_text(FILE *f, const struct td_design *base,
    const struct td_tol_spec *spec, const struct td_tol_result *res)
{
	char name[TD_CASE_NAME_MAX], desc[128];
	struct td_design d = *base;

	fprintf(f, "%s: tolerances\n", base->name[0] ? base->name :
	    "(unnamed design)");
	for (int t = 0; t < spec->n; t++) {
		td_tol_describe(&spec->tol[t], desc, sizeof(desc));
		fprintf(f, "  %s\n", desc);
	}
	fprintf(f, "%ld sample%s from seed %lu (GSL mt19937)%s\n", spec->samples,
	    spec->samples == 1 ? "" : "s", spec->seed,
	    res->ncases > 1 ? "; every case sees the same draws" : "");
	td_hunting_model_line(f, base);
	for (long k = 0; k < res->ncases; k++) {
		if (base->cases.nlines) {
			td_case_design(base, k, &d);
			case_name(base, k, name, sizeof(name));
			fprintf(f, "\nCase %ld of %ld: %s\n", k + 1, res->ncases, name);
		} else {
			fputc('\n', f);
		}
		text_case(f, &d, &res->stats[k]);
	}
}

void
td_tol_json(FILE *f, const struct td_design *base,
    const struct td_tol_spec *spec, const struct td_tol_result *res)
{
	enum td_units u = base->units;
	char name[TD_CASE_NAME_MAX];

	fputs("{\"name\": ", f);
	td_json_string(f, base->name);
	fprintf(f, ", \"units\": \"%s\", \"samples\": %ld, \"seed\": %lu, "
	    "\"generator\": \"mt19937\", \"hunting_model\": ", td_units_name(u),
	    spec->samples, spec->seed);
	td_hunting_model_json(f, base, NULL);
	fputs(",\n \"tolerances\": [", f);
	for (int t = 0; t < spec->n; t++) {
		fprintf(f, "%s{\"key\": \"%s\", \"spread\": \"%s\", ", t ? ", " : "",
		    td_params[spec->tol[t].id].key,
		    spec->tol[t].kind == TD_SPREAD_UNIFORM ? "uniform" : "normal");
		td_json_num(f, "pct", spec->tol[t].pct, 1, "}");
	}
	fputs("],\n \"cases\": [", f);
	for (long k = 0; k < res->ncases; k++) {
		const struct td_tol_stats *st = &res->stats[k];
		case_name(base, k, name, sizeof(name));
		fprintf(f, "%s\n  {\"case\": %ld, \"name\": ", k ? "," : "", k + 1);
		td_json_string(f, name);
		fprintf(f, ", \"valid\": %ld, \"invalid\": %ld, \"first_invalid\": ",
		    st->valid, st->invalid);
		if (st->invalid) {
			fprintf(f, "{\"sample\": %ld, \"error\": ", st->first_invalid + 1);
			td_json_string(f, st->invalid_why);
			fputs("}", f);
		} else {
			fputs("null", f);
		}
		fputs(",\n   \"results\": {", f);
		for (int s = 0; s < TD_NSPREAD; s++) {
			const struct td_spread_stat *x = &st->stat[s];
			int fld = td_spread_field[s];
			fprintf(f, "%s\"%s\": {", s ? ", " : "", td_rfield_name(fld, u));
			for (int q = 0; q < TD_NQ; q++)
				td_json_num(f, td_q_name[q],
				    td_to_units(x->q[q], td_rfields[fld].dim, u),
				    st->valid > 0 && isfinite(x->q[q]), ", ");
			fprintf(f, "\"count\": %ld, \"none_below\": %ld, \"none_above\": "
			    "%ld}", x->n, x->none_below, x->none_above);
		}
		fputs("},\n   \"outside\": {", f);
		for (int h = 0; h < NSHARE; h++) {
			fprintf(f, "%s\"%s\": {\"count\": %ld, ", h ? ", " : "",
			    share_key[h], share(st, h));
			td_json_num(f, "share", st->valid ? (double)share(st, h) /
			    (double)st->valid : 0, 1, "}");
		}
		fputs("}}", f);
	}
	fputs("]}\n", f);
}

/* ---- the CSV sample stream ---- */

struct csv_ctx {
	FILE *f;
	const struct td_design *base;
	long last_case;
	char name[2 * TD_CASE_NAME_MAX + 4];
};

static int
csv_sample(void *arg, long k, long sample, const struct td_design *d,
    const struct td_results *r, const char *why)
{
	struct csv_ctx *c = arg;
	char row[TD_CSV_ROW_MAX];
	size_t n;

	(void)why;
	if (c->base->cases.nlines) {
		if (k != c->last_case) {
			char plain[TD_CASE_NAME_MAX];
			td_case_name(c->base, k, plain, sizeof(plain));
			td_csv_text_buf(c->name, sizeof(c->name), plain);
			c->last_case = k;
		}
		fprintf(c->f, "%ld,%s,", k + 1, c->name);
	}
	fprintf(c->f, "%ld,", sample + 1);
	n = td_csv_row(row, d, r, NULL);
	return fwrite(row, 1, n, c->f) == n ? 0 : 1;
}

int
td_tol_csv(FILE *f, const struct td_design *base, const struct td_tol_spec *spec,
    int nthreads, struct td_tol_result *res, char *msg, size_t size)
{
	struct csv_ctx c = { f, base, -1, "" };
	int rc;

	if (base->cases.nlines)
		fputs("case,case_name,", f);
	fputs("sample,", f);
	td_csv_header(f, base);
	rc = td_tol_run_stream(base, spec, nthreads, res, csv_sample, &c, 0, msg,
	    size);
	if (rc == 1)
		snprintf(msg, size, "cannot write the samples");
	return rc;
}
