/* CSV columns: choosing them by name, the header, and the row writer
 * that --table, --sweep and --format csv share. */
#include <stdio.h>
#include <string.h>

#include "td_columns.h"
#include "td_error.h"

static size_t td_csv_row_fixed(char *buf, const struct td_design *d,
    const struct td_results *r, const unsigned char *have_input,
    char (*fixed)[32]);

void
td_columns_all_with(struct td_columns *c, int primary)
{
	/* the primary suspension's four inputs are the last columns */
	c->n = primary ? TD_NCOLUMN : TD_NCOLUMN - TD_NPRIMARY_COL;
	for (int i = 0; i < c->n; i++)
		c->col[i] = (unsigned char)i;
}

/* The input of a column, or -1 for a result. */
static int
input_of(int col)
{
	return col < TD_NPARAM ? col : col >= TD_NPARAM + TD_NRFIELD ?
	    col - TD_NRFIELD : -1;
}

/* The column of a name, or -1. */
static int
column_of(const char *name, size_t len)
{
	int id = td_input_findn(name, len);

	if (id >= 0)
		return id < TD_NPARAM ? id : id + TD_NRFIELD;
	for (int f = 0; f < TD_NRFIELD; f++)
		for (int u = 0; u < 2; u++) {
			const char *s = td_rfield_name(f, u ? TD_UNITS_SI : TD_UNITS_US);
			if (strlen(s) == len && memcmp(s, name, len) == 0)
				return TD_NPARAM + f;
		}
	return -1;
}

int
td_columns_parse(struct td_columns *c, const char *list, char *msg,
    size_t size)
{
	unsigned char seen[TD_NCOLUMN] = { 0 };
	const char *p = list;

	c->n = 0;
	for (;;) {
		const char *q = strchr(p, ','), *b = p;
		const char *e = q ? q : p + strlen(p);
		char name[200];
		int col;

		while (b < e && (*b == ' ' || *b == '\t'))
			b++;
		while (e > b && (e[-1] == ' ' || e[-1] == '\t'))
			e--;
		td_safe_text(name, sizeof(name), b, (size_t)(e - b), 40);
		if (b == e) {
			snprintf(msg, size, "--columns: an empty name in '%s'; give input "
			    "keys and result names separated by commas", list);
			return -1;
		}
		col = column_of(b, (size_t)(e - b));
		if (col < 0) {
			const char *hint = td_param_suggest(name);
			size_t n = (size_t)snprintf(msg, size, "--columns: unknown column "
			    "'%s'%s%s%s; columns are the input keys and the results", name,
			    hint ? " (did you mean '" : "", hint ? hint : "", hint ? "'?)" : "");
			for (int f = 0; f < TD_NRFIELD && n < size; f++)
				n += (size_t)snprintf(msg + n, size - n, "%s%s", f ? ", " : " ",
				    td_rfields[f].name);
			if (n < size)
				snprintf(msg + n, size - n, " (or their SI names)");
			return -1;
		}
		if (seen[col]) {
			snprintf(msg, size, "--columns: column '%s' is named twice", name);
			return -1;
		}
		seen[col] = 1;
		c->col[c->n++] = (unsigned char)col;
		if (!q)
			return 0;
		p = q + 1;
	}
}

size_t
td_columns_header(const struct td_columns *c, enum td_units u, char *buf,
    size_t size)
{
	size_t n = 0;

	for (int k = 0; k < c->n; k++) {
		int col = c->col[k], in = input_of(col), w;
		char sep = k + 1 < c->n ? ',' : '\n';
		if (in >= 0 && u == TD_UNITS_SI && td_dim_factor(td_params[in].dim) != 1)
			w = snprintf(buf + n, size - n, "%s (%s)%c", td_params[in].key,
			    td_dim_unit(td_params[in].dim, u), sep);
		else
			w = snprintf(buf + n, size - n, "%s%c", in >= 0 ?
			    td_params[in].key : td_rfield_name(col - TD_NPARAM, u), sep);
		if (w < 0 || (size_t)w >= size - n)
			return 0;
		n += (size_t)w;
	}
	return n;
}

/* A short text (a name, a status): copied byte by byte, cheaper than a
 * call for a few bytes. */
static size_t
put_str(char *buf, const char *s)
{
	size_t l = 0;
	for (; s[l]; l++)
		buf[l] = s[l];
	return l;
}

/* The text of input i: given, kept from reading, or formatted. */
static size_t
put_input(char *buf, const struct td_design *d, int i,
    const struct td_row_text *known)
{
	if (known) {
		if (known->text[i])
			return put_str(buf, known->text[i]);
		/* a number as read is its own shortest text in the thesis's
		 * units, and in SI where the unit is the same */
		if (known->dec[i].ok && (d->units == TD_UNITS_US ||
		    td_dim_factor(td_params[i].dim) == 1))
			return td_num_format_dec(&known->dec[i], buf);
	}
	return td_csv_input(buf, d, i);
}

size_t
td_columns_row(const struct td_columns *c, char *buf,
    const struct td_design *d, const struct td_results *r,
    const unsigned char *have_input, const struct td_row_text *known)
{
	return td_columns_row_from(c, 0, buf, d, r, have_input, known);
}

size_t
td_columns_row_from(const struct td_columns *c, int k0, char *buf,
    const struct td_design *d, const struct td_results *r,
    const unsigned char *have_input, const struct td_row_text *known)
{
	struct td_field_value fv[TD_NRFIELD];
	size_t n = 0;

	if (r)
		td_result_fields(r, d->units, fv);
	for (int k = k0; k < c->n; k++) {
		int col = c->col[k];
		if (col < TD_NPARAM) {
			if (r || !have_input || have_input[col])
				n += put_input(buf + n, d, col, known);
		} else if (col >= TD_NPARAM + TD_NRFIELD) {
			/* (one not given is never in effect: no call for it) */
			int in = col - TD_NRFIELD;
			if (d->has[in - TD_NPARAM] && td_input_in_effect(d, in))
				n += td_csv_input(buf + n, d, in);
		} else {
			int rf = col - TD_NPARAM;
			const struct td_field_value *f = &fv[rf];
			if (!r) {
				if (td_rfields[rf].is_text && !td_rfields[rf].is_bands)
					n += put_str(buf + n, "error");
			} else if (f->kind == 2) {
				n += put_str(buf + n, f->s);
			} else if (f->kind == 1) {
				n += td_num_format(f->v, buf + n);
			} else if (f->kind == TD_FIELD_BANDS) {
				n += td_bands_cell(buf + n, r, d->units);
			}
		}
		buf[n++] = ',';
	}
	if (n == 0)
		buf[n++] = ',';
	buf[n - 1] = '\n';
	buf[n] = '\0';
	return n;
}

/* ---- the whole row: --format csv, and the tests ---- */

/* A rigid-frame design, or one that gives a primary rate (an error,
 * but its row keeps what was given). */
static int
has_primary(const struct td_design *d)
{
	return td_input_present(d, TD_P_PRIMARY_LATERAL_RATE) ||
	    td_input_present(d, TD_P_PRIMARY_LONGITUDINAL_RATE);
}

void
td_csv_header(FILE *f, const struct td_design *d)
{
	struct td_columns c;
	char line[2048];
	size_t n;

	td_columns_all_with(&c, has_primary(d));
	n = td_columns_header(&c, d->units, line, sizeof(line));
	fwrite(line, 1, n, f);
}

size_t
td_csv_input(char *buf, const struct td_design *d, int i)
{
	if (d->units == TD_UNITS_US)
		return td_num_format(d->v[i], buf);
	/* an SI decimal that reads back as this value */
	td_format_in(d->v[i], td_params[i].dim, d->units, buf);
	return strlen(buf);
}

size_t
td_csv_row(char *buf, const struct td_design *d, const struct td_results *r,
    const unsigned char *have_input)
{
	return td_csv_row_fixed(buf, d, r, have_input, NULL);
}

/* The same, with the text of some inputs given (fixed[i][0] != '\0'):
 * --sweep formats the inputs it holds constant once, not on every row. */
static size_t
td_csv_row_fixed(char *buf, const struct td_design *d,
    const struct td_results *r, const unsigned char *have_input,
    char (*fixed)[32])
{
	struct td_columns c;
	struct td_row_text known;

	td_columns_all_with(&c, has_primary(d));
	for (int i = 0; i < TD_NPARAM; i++) {
		known.text[i] = fixed && fixed[i][0] ? fixed[i] : NULL;
		known.dec[i].ok = 0;
	}
	return td_columns_row(&c, buf, d, r, have_input, &known);
}
