/* Two designs side by side (td_report.h): the inputs and limits that
 * differ and every numeric result, with the change and the band or
 * status of each, as text, CSV, JSON or Markdown. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "td_cases.h"
#include "td_human.h"
#include "td_num.h"
#include "td_physics.h"
#include "td_report.h"
#include "td_units.h"

/* One line of the comparison: an input or limit that differs, or a
 * numeric result. */
struct cmp_row {
	int result;            /* 0: an input or a limit */
	int limit;
	const char *key, *unit;
	double a, b;
	int has_a, has_b;
	const char *state_a, *state_b;
	int hunting;           /* the state is the hunting status */
};

#define CMP_MAX (TD_NPARAM + TD_NLIMIT + TD_NRFIELD + 4)

struct cmp {
	enum td_units u;
	struct td_results ra, rb;
	struct cmp_row row[CMP_MAX];
	int n, ndiff;
	/* the load cases: how many each has, whether they are the same */
	long cases_a, cases_b;
	int cases_same;
	char sum_a[256], sum_b[256];
};

/* The load cases in words, for people; "" when neither design has any. */
static void
cases_words(const struct cmp *c, char *buf, size_t size)
{
	buf[0] = '\0';
	if (c->cases_a == 0 && c->cases_b == 0)
		return;
	if (c->cases_same)
		snprintf(buf, size, "Load cases: the same in both, %s; the results "
		    "are of each design alone (--cases runs the cases)", c->sum_a);
	else
		snprintf(buf, size, "Load cases differ: A has %s, B has %s; the "
		    "results are of each design alone (--cases runs the cases)",
		    c->sum_a, c->sum_b);
}

static double
pct_change(double a, double b)
{
	return a != 0 ? 100.0 * (b - a) / fabs(a) : NAN;
}

/* A result's band or status word, as JSON and CSV write it. */
static const char *
field_state(const struct td_results *r, int field)
{
	switch (field) {
	case TD_RF_VERTICAL_HZ:
		return td_band_name(r->vertical_band);
	case TD_RF_ROLL_HZ:
		return td_band_name(r->roll_band);
	case TD_RF_HUNTING_MPH:
		return td_hunt_status_name(r->hunting_status);
	case TD_RF_HUNTING_MARGIN:
		return td_band_name(r->margin_band);
	default:
		return "";
	}
}

/* The same for people: the hunting status is no alarm. */
static const char *
state_words(const struct cmp_row *w, const char *state)
{
	if (!w->hunting)
		return state;
	return strcmp(state, "critical") == 0 ? "has a critical speed" :
	    "stable at all speeds";
}

/* After the hunting speed, when either design is a rigid-frame truck:
 * what the thesis's rigid-primary assumption gives for each (its hunting
 * speed when that is its model), so that the cost of the assumption
 * shows on both sides. */
static void
rigid_row(struct cmp *c, enum td_units u)
{
	struct cmp_row *w = &c->row[c->n];
	const struct td_results *r[2] = { &c->ra, &c->rb };
	double v[2];
	int has[2];

	for (int k = 0; k < 2; k++) {
		int prim = r[k]->model == TD_MODEL_PRIMARY;
		has[k] = (prim ? r[k]->rigid_status : r[k]->hunting_status) ==
		    TD_HUNT_CRITICAL;
		v[k] = td_to_units(prim ? r[k]->rigid_hunting_mph :
		    r[k]->hunting_mph, TD_DIM_SPEED, u);
	}
	memset(w, 0, sizeof(*w));
	w->result = 1;
	w->key = u == TD_UNITS_SI ? "rigid_primary_hunting_kmh" :
	    "rigid_primary_hunting_mph";
	w->unit = td_rfield_unit(TD_RF_HUNTING_MPH, u);
	w->a = v[0];
	w->b = v[1];
	w->has_a = has[0];
	w->has_b = has[1];
	w->state_a = w->state_b = "";
	c->n++;
}

static void
collect(struct cmp *c, const struct td_design *a, const struct td_design *b)
{
	enum td_units u = a->units;

	c->u = u;
	c->n = c->ndiff = 0;
	c->cases_a = td_cases_count(&a->cases);
	c->cases_b = td_cases_count(&b->cases);
	c->cases_same = td_cases_equal(&a->cases, &b->cases);
	td_cases_summary(&a->cases, c->sum_a, sizeof(c->sum_a));
	td_cases_summary(&b->cases, c->sum_b, sizeof(c->sum_b));
	td_compute(a, &c->ra);
	td_compute(b, &c->rb);
	for (int pass = 0; pass < 2; pass++) {
		int count = pass ? TD_NLIMIT : TD_NPARAM;
		for (int i = 0; i < count; i++) {
			struct cmp_row *w = &c->row[c->n];
			enum td_dim dim = pass ? td_limits[i].dim : td_params[i].dim;
			memset(w, 0, sizeof(*w));
			w->a = td_to_units(pass ? a->lim[i] : a->v[i], dim, u);
			w->b = td_to_units(pass ? b->lim[i] : b->v[i], dim, u);
			if (w->a == w->b)
				continue;
			w->limit = pass;
			w->key = pass ? td_limit_name(i, u) : td_params[i].key;
			w->unit = pass ? (u == TD_UNITS_SI ? td_limits[i].si_unit :
			    td_limits[i].unit) : td_param_unit(i, u);
			w->has_a = w->has_b = 1;
			c->n++;
			c->ndiff++;
		}
		/* after the 18: the optional inputs (the vertical damper, the
		 * side bearers, the rigid-frame truck's primary), where one side
		 * has one (absent on the other: none) */
		for (int i = TD_NPARAM; !pass && i < TD_NINPUT; i++) {
			struct cmp_row *w = &c->row[c->n];
			int ha = td_input_present(a, i), hb = td_input_present(b, i);
			memset(w, 0, sizeof(*w));
			w->a = td_to_units(a->v[i], td_params[i].dim, u);
			w->b = td_to_units(b->v[i], td_params[i].dim, u);
			if ((!ha && !hb) || (ha && hb && w->a == w->b))
				continue;
			w->key = td_params[i].key;
			w->unit = td_param_unit(i, u);
			w->has_a = ha;
			w->has_b = hb;
			c->n++;
			c->ndiff++;
		}
	}
	for (int i = 0; i < TD_NRFIELD; i++) {
		struct cmp_row *w = &c->row[c->n];
		const char *ta, *tb;
		if (td_rfields[i].is_text)
			continue;
		memset(w, 0, sizeof(*w));
		w->result = 1;
		w->key = td_rfield_name(i, u);
		w->unit = td_rfield_unit(i, u);
		w->has_a = td_result_field_in(&c->ra, i, u, &w->a, &ta) == 1;
		w->has_b = td_result_field_in(&c->rb, i, u, &w->b, &tb) == 1;
		w->state_a = field_state(&c->ra, i);
		w->state_b = field_state(&c->rb, i);
		w->hunting = i == TD_RF_HUNTING_MPH;
		c->n++;
		if (i == TD_RF_HUNTING_MPH && (c->ra.model == TD_MODEL_PRIMARY ||
		    c->rb.model == TD_MODEL_PRIMARY))
			rigid_row(c, u);
	}
}

/* A design in the comparison's units, for the words of its model. */
static void
in_units(const struct td_design *d, enum td_units u, struct td_design *t)
{
	*t = *d;
	t->units = u;
}

static void
json_side(FILE *f, const char *which, const struct td_design *d,
    const struct td_origin *o, const struct cmp *c,
    const struct td_results *r)
{
	struct td_design t;

	in_units(d, c->u, &t);
	fprintf(f, "\n \"%s\": {\"name\": ", which);
	td_json_string(f, d->name);
	fputs(", ", f);
	td_origin_json(f, o, d);
	fputs(", \"hunting_model\": ", f);
	td_hunting_model_json(f, &t, r);
	fputs("},", f);
}

static void
write_json(FILE *f, const struct cmp *c, const struct td_design *a,
    const struct td_origin *oa, const struct td_design *b,
    const struct td_origin *ob)
{
	int first = 1;

	fprintf(f, "{\"units\": \"%s\",", td_units_name(c->u));
	json_side(f, "a", a, oa, c, &c->ra);
	json_side(f, "b", b, ob, c, &c->rb);
	fputs("\n \"inputs\": [", f);
	for (int i = 0; i < c->n; i++) {
		const struct cmp_row *w = &c->row[i];
		int both = w->has_a && w->has_b;
		double pc = both ? pct_change(w->a, w->b) : NAN;
		if (i == c->ndiff) {
			fputs("],\n \"results\": [", f);
			first = 1;
		}
		fprintf(f, "%s\n  {\"%s\": \"%s\", ", first ? "" : ",",
		    w->result ? "name" : "key", w->key);
		td_json_num(f, "a", w->a, w->has_a, ", ");
		td_json_num(f, "b", w->b, w->has_b, ", ");
		td_json_num(f, "delta", w->b - w->a, both, ", ");
		td_json_num(f, "pct", pc, both && !isnan(pc), w->result ? ", " : "}");
		if (w->result)
			fprintf(f, "\"a_state\": \"%s\", \"b_state\": \"%s\"}",
			    w->state_a, w->state_b);
		first = 0;
	}
	if (c->ndiff == c->n)
		fputs("],\n \"results\": [", f);
	fprintf(f, "],\n \"cases\": {\"a\": %ld, \"b\": %ld, \"same\": %s}}\n",
	    c->cases_a, c->cases_b, c->cases_same ? "true" : "false");
}

static void
csv_num(FILE *f, double v, int exists)
{
	fputc(',', f);
	if (exists && !isnan(v)) {
		char num[TD_NUM_BUF];
		td_num_format(v, num);
		fputs(num, f);
	}
}

static const char *
model_name(const struct td_results *r)
{
	return r->model == TD_MODEL_PRIMARY ? "rigid-frame" : "thesis";
}

/* The hunting model of each side in words. */
static void
model_words(const struct cmp *c, const struct td_design *d, char *buf,
    size_t size)
{
	struct td_design t;

	in_units(d, c->u, &t);
	td_hunting_model_words(&t, buf, size);
}

static void
write_csv(FILE *f, const struct cmp *c)
{
	fputs("kind,key,a,b,delta,pct,a_state,b_state\n", f);
	for (int i = 0; i < c->n; i++) {
		const struct cmp_row *w = &c->row[i];
		int both = w->has_a && w->has_b;
		fprintf(f, "%s,%s", w->result ? "result" : w->limit ? "limit" :
		    "input", w->key);
		csv_num(f, w->a, w->has_a);
		csv_num(f, w->b, w->has_b);
		csv_num(f, w->b - w->a, both);
		csv_num(f, both ? pct_change(w->a, w->b) : NAN, both);
		fprintf(f, ",%s,%s\n", w->result ? w->state_a : "",
		    w->result ? w->state_b : "");
	}
	fprintf(f, "model,hunting_model,%s,%s,,,,\n", model_name(&c->ra),
	    model_name(&c->rb));
	/* the counts of load cases, and same or different */
	if (c->cases_a || c->cases_b) {
		const char *st = c->cases_same ? "same" : "different";
		fprintf(f, "cases,load_cases,%ld,%ld,%ld,,%s,%s\n", c->cases_a,
		    c->cases_b, c->cases_b - c->cases_a, st, st);
	}
}

/* The cells of a row for people: A, B, the change and the percentage. */
struct cmp_cells {
	char a[TD_NUM_BUF], b[TD_NUM_BUF], d[TD_NUM_BUF + 1], p[24];
};

static void
cells(const struct cmp_row *w, int width, struct cmp_cells *t)
{
	int both = w->has_a && w->has_b, dec = w->result ? 3 : -1;
	double pc = both ? pct_change(w->a, w->b) : NAN;

	snprintf(t->a, sizeof(t->a), "none");
	snprintf(t->b, sizeof(t->b), "none");
	t->d[0] = t->p[0] = '\0';
	if (w->has_a)
		td_num_column(w->a, dec, width, t->a);
	if (w->has_b)
		td_num_column(w->b, dec, width, t->b);
	if (both) {
		double delta = w->b - w->a;
		t->d[0] = delta < 0 ? '-' : '+';
		td_num_column(fabs(delta), dec, width - 1, t->d + 1);
		if (!isnan(pc))
			snprintf(t->p, sizeof(t->p), "%+.2f%%", pc);
	}
}

static void
write_text(FILE *f, const struct cmp *c, const struct td_design *a,
    const char *sa, const struct td_design *b, const char *sb)
{
	fprintf(f, "A: %s (%s)\nB: %s (%s)\n\nInputs that differ%29s%16s%10s\n",
	    a->name[0] ? a->name : "unnamed", sa,
	    b->name[0] ? b->name : "unnamed", sb, "A", "B", "change");
	if (c->ndiff == 0)
		fputs("  (none: the inputs and limits are the same)\n", f);
	for (int i = 0; i < c->n; i++) {
		const struct cmp_row *w = &c->row[i];
		struct cmp_cells t = { "", "", "", "" };
		char lab[64], line[640];
		size_t len;
		if (i == c->ndiff) {
			cases_words(c, line, sizeof(line));
			if (line[0])
				fprintf(f, "\n%s\n", line);
			fprintf(f, "\nResults%38s%14s%12s%10s  state A -> B\n", "A",
			    "B", "change", "%");
		}
		if (!w->result) {
			cells(w, 14, &t);
			fprintf(f, "  %-28s %14s -> %-14s %10s  %s\n", w->key, t.a,
			    t.b, t.p, w->unit);
			continue;
		}
		cells(w, 11, &t);
		snprintf(lab, sizeof(lab), "%s%s%s%s", w->key, w->unit[0] ? " (" :
		    "", w->unit, w->unit[0] ? ")" : "");
		len = (size_t)snprintf(line, sizeof(line), "  %-32s %11s %13s %11s "
		    "%10s  %s%s%s", lab, t.a, t.b, t.d, t.p,
		    state_words(w, w->state_a), w->state_a[0] ? " -> " : "",
		    state_words(w, w->state_b));
		/* no blanks at the end of a line without a state */
		while (len > 0 && line[len - 1] == ' ')
			line[--len] = '\0';
		fprintf(f, "%s\n", line);
	}
	fputs("\nHunting model\n", f);
	for (int k = 0; k < 2; k++) {
		char words[256];
		model_words(c, k ? b : a, words, sizeof(words));
		fprintf(f, "  %s: %s\n", k ? "B" : "A", words);
	}
}

static void
md_side(FILE *f, const char *which, const struct td_design *d, const char *s)
{
	fprintf(f, "%s: **", which);
	td_md_text(f, d->name[0] ? d->name : "unnamed");
	fputs("** (", f);
	td_md_text(f, s);
	fputs(")\n", f);
}

static void
write_markdown(FILE *f, const struct cmp *c, const struct td_design *a,
    const char *sa, const struct td_design *b, const char *sb)
{
	fputs("# Comparison\n\n", f);
	md_side(f, "- A", a, sa);
	md_side(f, "- B", b, sb);
	fputs("\n## Inputs that differ\n\n", f);
	if (c->ndiff == 0)
		fputs("None: the inputs and limits are the same.\n", f);
	else
		fputs("| Input | A | B | Change | Unit |\n"
		    "|---|---:|---:|---:|---|\n", f);
	for (int i = 0; i < c->n; i++) {
		const struct cmp_row *w = &c->row[i];
		struct cmp_cells t = { "", "", "", "" };
		if (i == c->ndiff) {
			char words[640];
			cases_words(c, words, sizeof(words));
			if (words[0]) {
				fputs("\n", f);
				td_md_text(f, words);
				fputs("\n", f);
			}
			fputs("\n## Results\n\n| Result | A | B | Change | % | "
			    "State A → B |\n|---|---:|---:|---:|---:|---|\n", f);
		}
		cells(w, TD_NUM_BUF - 2, &t);
		if (!w->result) {
			fprintf(f, "| `%s` | %s | %s | %s | %s |\n", w->key, t.a,
			    t.b, t.p, w->unit);
			continue;
		}
		fprintf(f, "| `%s`%s%s%s | %s | %s | %s | %s | %s%s%s |\n", w->key,
		    w->unit[0] ? " (" : "", w->unit, w->unit[0] ? ")" : "", t.a,
		    t.b, t.d, t.p, state_words(w, w->state_a),
		    w->state_a[0] ? " → " : "", state_words(w, w->state_b));
	}
	fputs("\n## Hunting model\n\n", f);
	for (int k = 0; k < 2; k++) {
		char words[256];
		model_words(c, k ? b : a, words, sizeof(words));
		fputs(k ? "- B: " : "- A: ", f);
		td_md_text(f, words);
		fputs("\n", f);
	}
}

void
td_compare_report_from(FILE *f, enum td_format fmt, const struct td_design *a,
    const struct td_origin *oa, const struct td_design *b,
    const struct td_origin *ob)
{
	struct cmp c;
	char sa[TD_ORIGIN_MAX], sb[TD_ORIGIN_MAX];

	collect(&c, a, b);
	td_origin_text(oa, a, sa, sizeof(sa));
	td_origin_text(ob, b, sb, sizeof(sb));
	switch (fmt) {
	case TD_FMT_JSON:
		write_json(f, &c, a, oa, b, ob);
		break;
	case TD_FMT_CSV:
		write_csv(f, &c);
		break;
	case TD_FMT_MARKDOWN:
		write_markdown(f, &c, a, sa, b, sb);
		break;
	default:
		write_text(f, &c, a, sa, b, sb);
		break;
	}
}

void
td_compare_report(FILE *f, enum td_format fmt, const struct td_design *a,
    const char *src_a, const struct td_design *b, const char *src_b)
{
	struct td_origin oa, ob;

	td_origin_init(&oa, src_a);
	td_origin_init(&ob, src_b);
	td_compare_report_from(f, fmt, a, &oa, b, &ob);
}
