/* Load cases evaluated: every case, the worst case of each result against
 * its band, the verdict, and the reports. */
#include <stdlib.h>
#include <string.h>

#include "td_cases.h"
#include "td_csv.h"
#include "td_num.h"

static const struct {
	const char *label, *key;
} worst_names[TD_NWORST] = {
	[TD_W_VERTICAL_LOW] = { "lowest vertical frequency", "vertical_hz_min" },
	[TD_W_VERTICAL_HIGH] = { "highest vertical frequency", "vertical_hz_max" },
	[TD_W_ROLL_LOW] = { "lowest roll frequency", "roll_hz_min" },
	[TD_W_ROLL_HIGH] = { "highest roll frequency", "roll_hz_max" },
	[TD_W_ROLL_UNSTABLE] = { "unstable in roll", "roll_unstable" },
	[TD_W_HUNTING_LOW] = { "lowest hunting speed", "hunting_mph_min" },
	[TD_W_MARGIN_LOW] = { "lowest hunting margin", "hunting_margin_min" },
};

/* What each worst entry is called ("lowest vertical frequency") and its
 * JSON key ("vertical_hz_min"). */
static const char *
td_worst_label(int w)
{
	return worst_names[w].label;
}

static const char *
td_worst_key(int w)
{
	return worst_names[w].key;
}

void
td_case_run_init(struct td_case_run *run)
{
	memset(run, 0, sizeof(*run));
}

void
td_case_run_free(struct td_case_run *run)
{
	free(run->res);
	td_case_run_init(run);
}

/* Keeps case k when its value is below (sign 1) or above (sign -1) the
 * worst so far. */
static void
keep(struct td_worst *w, long k, double v, int sign, enum td_band band)
{
	if (w->index < 0 || (sign > 0 ? v < w->value : v > w->value)) {
		w->index = k;
		w->value = v;
		w->band = band;
	}
}

int
td_cases_run(const struct td_design *base, struct td_case_run *run)
{
	long n = td_cases_count(&base->cases);
	struct td_design d;

	if (n == 0)
		n = 1;
	if (n > run->cap) {
		struct td_case_result *res = realloc(run->res, sizeof(*res) * (size_t)n);
		if (!res)
			return -1;
		run->res = res;
		run->cap = n;
	}
	run->n = n;
	run->nviolate = 0;
	run->ninvalid = 0;
	for (int w = 0; w < TD_NWORST; w++) {
		run->worst[w].index = -1;
		run->worst[w].value = 0;
		run->worst[w].band = TD_BAND_OK;
	}
	for (long k = 0; k < n; k++) {
		struct td_case_result *c = &run->res[k];
		const struct td_results *r = &c->r;
		if (base->cases.nlines)
			td_case_design(base, k, &d);
		else
			d = *base;
		c->violates = 0;
		c->why[0] = '\0';
		c->valid = td_design_check(&d, c->why, sizeof(c->why)) == 0;
		if (!c->valid) {
			memset(&c->r, 0, sizeof(c->r));
			run->ninvalid++;
			continue;
		}
		td_compute(&d, &c->r);
		c->violates = r->vertical_band != TD_BAND_OK ||
		    r->roll_band != TD_BAND_OK || r->margin_band != TD_BAND_OK;
		run->nviolate += c->violates;
		keep(&run->worst[TD_W_VERTICAL_LOW], k, r->vertical_hz, 1,
		    r->vertical_band);
		keep(&run->worst[TD_W_VERTICAL_HIGH], k, r->vertical_hz, -1,
		    r->vertical_band);
		if (r->roll_status == TD_ROLL_OK) {
			keep(&run->worst[TD_W_ROLL_LOW], k, r->roll_hz, 1, r->roll_band);
			keep(&run->worst[TD_W_ROLL_HIGH], k, r->roll_hz, -1, r->roll_band);
		} else {
			struct td_worst *w = &run->worst[TD_W_ROLL_UNSTABLE];
			if (w->index < 0)
				w->index = k;
			w->value++;
			w->band = TD_BAND_UNSTABLE;
		}
		if (r->hunting_status == TD_HUNT_CRITICAL) {
			keep(&run->worst[TD_W_HUNTING_LOW], k, r->hunting_mph, 1,
			    r->margin_band);
			keep(&run->worst[TD_W_MARGIN_LOW], k, r->hunting_margin, 1,
			    r->margin_band);
		}
	}
	run->pass = run->nviolate == 0 && run->ninvalid == 0;
	return 0;
}

/* Of two worst cases of a band, the one nearer its edge or further out. */
static const struct td_worst *
nearer(const struct td_worst *low, const struct td_worst *high, double lo,
    double hi)
{
	if (low->index < 0 || high->index < 0)
		return low->index < 0 ? high : low;
	return low->value - lo <= hi - high->value ? low : high;
}

const struct td_worst *
td_case_worst(const struct td_case_run *run, const struct td_design *d,
    int field)
{
	const struct td_worst *w = run->worst;
	const double *lim = d->lim;

	switch (field) {
	case TD_RF_VERTICAL_HZ:
		return nearer(&w[TD_W_VERTICAL_LOW], &w[TD_W_VERTICAL_HIGH],
		    lim[TD_L_VERTICAL_HZ_MIN], lim[TD_L_VERTICAL_HZ_MAX]);
	case TD_RF_ROLL_HZ:
		if (w[TD_W_ROLL_UNSTABLE].index >= 0)
			return &w[TD_W_ROLL_UNSTABLE];
		return nearer(&w[TD_W_ROLL_LOW], &w[TD_W_ROLL_HIGH],
		    lim[TD_L_ROLL_HZ_MIN], lim[TD_L_ROLL_HZ_MAX]);
	case TD_RF_HUNTING_MPH:
		return &w[TD_W_HUNTING_LOW];
	case TD_RF_HUNTING_MARGIN:
		return &w[TD_W_MARGIN_LOW];
	default:
		return NULL;
	}
}

/* ---- reports ---- */

/* A result for the case table: the value and its band marker. */
static void
cell(char *buf, size_t size, double v, int exists, enum td_band band,
    const char *none)
{
	if (!exists)
		snprintf(buf, size, "%s", none);
	else if (band == TD_BAND_OK)
		snprintf(buf, size, "%.3f", v);
	else
		snprintf(buf, size, "%.3f %s", v, td_band_words(band));
}

/* The width of a value column of the case table. */
static int
key_width(int id)
{
	int w = (int)strlen(td_params[id].key);
	return w < 10 ? 10 : w;
}

void
td_cases_text(FILE *f, const struct td_design *base,
    const struct td_case_run *run)
{
	const struct td_cases *c = &base->cases;
	enum td_units u = base->units;
	const char *su = td_dim_unit(TD_DIM_SPEED, u);
	double spd = td_to_units(1, TD_DIM_SPEED, u);
	char name[TD_CASE_NAME_MAX];

	fprintf(f, "%s: %ld load case%s", base->name[0] ? base->name :
	    "(unnamed design)", run->n, run->n == 1 ? "" : "s");
	for (int i = 0; i < c->nlines; i++)
		fprintf(f, "%s%s x %d", i ? ", " : " (", td_params[c->line[i].id].key,
		    c->line[i].n);
	fprintf(f, "%s\n", c->nlines ? ")" : "");
	td_hunting_model_line(f, base);
	fputc('\n', f);
	/* the case number, each line's value, the results, the name */
	fprintf(f, "%5s", "case");
	for (int i = 0; i < c->nlines; i++)
		fprintf(f, "  %*s", key_width(c->line[i].id), td_params[c->line[i].id].key);
	fprintf(f, "  %-12s %-12s %-16s %-10s  %s\n", "vertical Hz", "roll Hz",
	    "hunting", "margin", "name");
	for (long k = 0; k < run->n; k++) {
		const struct td_case_result *cr = &run->res[k];
		const struct td_results *r = &cr->r;
		struct td_design d;
		char v[32], ro[32], h[32], m[32];
		if (c->nlines) {
			td_case_name(base, k, name, sizeof(name));
			td_case_design(base, k, &d);
		} else {
			snprintf(name, sizeof(name), "nominal");
			d = *base;
		}
		fprintf(f, "%5ld", k + 1);
		for (int i = 0; i < c->nlines; i++) {
			char val[64];
			td_case_value(d.v[c->line[i].id], c->line[i].id, u, val, sizeof(val));
			fprintf(f, "  %*s", key_width(c->line[i].id), val);
		}
		if (!cr->valid) {
			fprintf(f, "  invalid: %s  %s\n", cr->why, name);
			continue;
		}
		cell(v, sizeof(v), r->vertical_hz, 1, r->vertical_band, "");
		cell(ro, sizeof(ro), r->roll_hz, r->roll_status == TD_ROLL_OK,
		    r->roll_band, "UNSTABLE");
		if (r->hunting_status == TD_HUNT_CRITICAL)
			snprintf(h, sizeof(h), "%.3f %s", r->hunting_mph * spd, su);
		else
			snprintf(h, sizeof(h), "stable");
		cell(m, sizeof(m), r->hunting_margin,
		    r->hunting_status == TD_HUNT_CRITICAL, r->margin_band, "none");
		fprintf(f, "  %-12s %-12s %-16s %-10s  %s\n", v, ro, h, m, name);
	}
	fputs("\nWorst cases\n", f);
	for (int w = 0; w < TD_NWORST; w++) {
		const struct td_worst *x = &run->worst[w];
		char val[48];
		if (x->index < 0) {
			fprintf(f, "  %-28s %s\n", td_worst_label(w),
			    w == TD_W_ROLL_UNSTABLE ? "none: every case is stable in roll" :
			    w >= TD_W_HUNTING_LOW ? "none: stable at every speed in every case" :
			    w >= TD_W_ROLL_LOW ? "none: no case is stable in roll" :
			    "none: no valid case");
			continue;
		}
		if (c->nlines)
			td_case_name(base, x->index, name, sizeof(name));
		else
			snprintf(name, sizeof(name), "nominal");
		if (w == TD_W_ROLL_UNSTABLE)
			snprintf(val, sizeof(val), "%.0f case%s", x->value,
			    x->value == 1 ? "" : "s");
		else if (w == TD_W_HUNTING_LOW)
			snprintf(val, sizeof(val), "%.3f %s", x->value * spd, su);
		else
			snprintf(val, sizeof(val), "%.3f%s", x->value,
			    w == TD_W_MARGIN_LOW ? "" : " Hz");
		fprintf(f, "  %-28s %-14s %-9s case %ld: %s\n", td_worst_label(w), val,
		    td_band_words(x->band), x->index + 1, name);
	}
	if (run->pass)
		fprintf(f, "\nVerdict: pass: every case holds its bands and the "
		    "required margin\n");
	else
		fprintf(f, "\nVerdict: FAIL: %ld of %ld case%s violate%s a band or the "
		    "margin; %ld %s invalid\n", run->nviolate, run->n,
		    run->n == 1 ? "" : "s", run->nviolate == 1 ? "s" : "",
		    run->ninvalid, run->ninvalid == 1 ? "is" : "are");
}

void
td_cases_csv(FILE *f, const struct td_design *base,
    const struct td_case_run *run)
{
	char name[TD_CASE_NAME_MAX], row[TD_CSV_ROW_MAX];

	fputs("case,case_name,", f);
	td_csv_header(f, base);
	for (long k = 0; k < run->n; k++) {
		struct td_design d;
		const struct td_case_result *cr = &run->res[k];
		size_t len;
		if (base->cases.nlines) {
			td_case_design(base, k, &d);
			td_case_name(base, k, name, sizeof(name));
		} else {
			d = *base;
			snprintf(name, sizeof(name), "nominal");
		}
		fprintf(f, "%ld,", k + 1);
		/* a name holds ", " between its parts, and labels: a text cell */
		td_csv_text(f, name);
		fputc(',', f);
		len = td_csv_row(row, &d, cr->valid ? &cr->r : NULL, NULL);
		fwrite(row, 1, len, f);
	}
}

void
td_cases_json(FILE *f, const struct td_design *base,
    const struct td_case_run *run)
{
	const struct td_cases *c = &base->cases;
	enum td_units u = base->units;
	char name[TD_CASE_NAME_MAX];

	fputs("{\"name\": ", f);
	td_json_string(f, base->name);
	fprintf(f, ", \"units\": \"%s\", \"hunting_model\": ", td_units_name(u));
	td_hunting_model_json(f, base, NULL);
	fputs(",\n \"cases\": [", f);
	for (long k = 0; k < run->n; k++) {
		const struct td_case_result *cr = &run->res[k];
		struct td_design d;
		if (c->nlines) {
			td_case_design(base, k, &d);
			td_case_name(base, k, name, sizeof(name));
		} else {
			d = *base;
			snprintf(name, sizeof(name), "nominal");
		}
		fprintf(f, "%s\n  {\"case\": %ld, \"name\": ", k ? "," : "", k + 1);
		td_json_string(f, name);
		fputs(", \"inputs\": {", f);
		for (int i = 0; i < c->nlines; i++) {
			char num[TD_NUM_BUF];
			int id = c->line[i].id;
			td_format_in(d.v[id], td_params[id].dim, u, num);
			fprintf(f, "%s\"%s\": %s", i ? ", " : "", td_params[id].key, num);
		}
		fputs("}, ", f);
		if (cr->valid) {
			fprintf(f, "\"valid\": true, \"violates\": %s, \"results\": ",
			    cr->violates ? "true" : "false");
			td_json_results(f, &cr->r, u);
		} else {
			fputs("\"valid\": false, \"error\": ", f);
			td_json_string(f, cr->why);
		}
		fputs("}", f);
	}
	fputs("],\n \"worst\": {", f);
	for (int w = 0; w < TD_NWORST; w++) {
		const struct td_worst *x = &run->worst[w];
		double v = w == TD_W_HUNTING_LOW ?
		    td_to_units(x->value, TD_DIM_SPEED, u) : x->value;
		const char *key = w == TD_W_HUNTING_LOW && u == TD_UNITS_SI ?
		    "hunting_kmh_min" : td_worst_key(w);
		fprintf(f, "%s\n  \"%s\": ", w ? "," : "", key);
		if (x->index < 0) {
			fputs("null", f);
			continue;
		}
		if (c->nlines)
			td_case_name(base, x->index, name, sizeof(name));
		else
			snprintf(name, sizeof(name), "nominal");
		fprintf(f, "{\"case\": %ld, \"name\": ", x->index + 1);
		td_json_string(f, name);
		if (w == TD_W_ROLL_UNSTABLE)
			fprintf(f, ", \"count\": %.0f}", x->value);
		else {
			fputs(", ", f);
			td_json_num(f, "value", v, 1, ", ");
			fprintf(f, "\"band\": \"%s\"}", td_band_name(x->band));
		}
	}
	fprintf(f, "},\n \"violations\": %ld, \"invalid\": %ld, \"verdict\": \"%s\"}\n",
	    run->nviolate, run->ninvalid, run->pass ? "pass" : "fail");
}
