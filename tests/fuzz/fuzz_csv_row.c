/* Fuzz target: the CSV path of --table.  The input is a CSV file: its
 * first non-empty line is the header, each later line a row.  The header
 * and the rows go through the same library calls, in the same order, as
 * src/main.c's run_table and table_row: td_csv_split, td_param_findn,
 * td_is_result_column, td_param_parse on each cell, td_design_check,
 * td_compute and td_csv_row. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "td_csv.h"
#include "td_params.h"
#include "td_physics.h"
#include "td_report.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Every cell lies inside the line; the count is as documented. */
static void
check_split(const char *line, size_t len, const struct td_cell *cells, int n,
    int max)
{
	if (n < -1 || n > max + 1)
		abort();
	for (int c = 0; c < n && c < max; c++)
		if (cells[c].p < line || cells[c].p + cells[c].len > line + len)
			abort();
}

/* The row written for a design: one line, inside its buffer. */
static void
check_row(const struct td_design *d, const struct td_results *r,
    const unsigned char *have)
{
	char row[TD_CSV_ROW_MAX];
	size_t n = td_csv_row(row, d, r, have);

	if (n == 0 || n >= sizeof(row) || row[n - 1] != '\n' ||
	    memchr(row, '\n', n - 1))
		abort();
}

static void
check_results(const struct td_results *r)
{
	if (!isfinite(r->vertical_hz) || r->vertical_hz <= 0)
		abort();
	if (r->roll_status == TD_ROLL_OK && !isfinite(r->roll_hz))
		abort();
	if (r->hunting_status == TD_HUNT_CRITICAL &&
	    (!isfinite(r->hunting_mph) || r->hunting_mph <= 0))
		abort();
}

static void
row(const struct td_design *base, const int *col_id, int ncol, char *line,
    size_t len)
{
	struct td_cell cells[TD_CSV_MAX_CELLS];
	struct td_design d = *base;
	struct td_results r;
	unsigned char have[TD_NPARAM];
	char msg[512];
	int n = td_csv_split(line, len, cells, TD_CSV_MAX_CELLS);
	int bad = 0;

	check_split(line, len, cells, n, TD_CSV_MAX_CELLS);
	memset(have, 1, sizeof(have));
	if (n < 0 || n != ncol) {
		for (int c = 0; c < ncol; c++)
			if (col_id[c] >= 0)
				have[col_id[c]] = 0;
		check_row(&d, NULL, have);
		return;
	}
	for (int c = 0; c < ncol; c++) {
		int id = col_id[c];
		double v;
		if (id < 0)
			continue;
		if (td_param_parse(id, cells[c].p, cells[c].len, &v, msg,
		    sizeof(msg)) != 0) {
			if (!memchr(msg, '\0', sizeof(msg)))
				abort();
			have[id] = 0;
			bad = 1;
			continue;
		}
		if (td_param_check(id, v, msg, sizeof(msg)) != 0)
			abort(); /* parse accepted what check refuses */
		d.v[id] = v;
	}
	if (!bad && td_design_check(&d, msg, sizeof(msg)) != 0)
		bad = 1;
	if (bad) {
		check_row(&d, NULL, have);
		return;
	}
	td_compute(&d, &r);
	check_results(&r);
	check_row(&d, &r, NULL);
}

/* The header: input keys, result columns ignored.  Returns the number of
 * columns, or -1 when run_table refuses the header. */
static int
header(char *h, size_t hl, int *col_id)
{
	struct td_cell cells[TD_CSV_MAX_CELLS];
	int seen[TD_NPARAM] = { 0 };
	int ncol;

	if (hl >= 3 && memcmp(h, "\xef\xbb\xbf", 3) == 0)
		h += 3, hl -= 3;
	ncol = td_csv_split(h, hl, cells, TD_CSV_MAX_CELLS);
	check_split(h, hl, cells, ncol, TD_CSV_MAX_CELLS);
	if (ncol < 0 || ncol > TD_CSV_MAX_CELLS)
		return -1;
	for (int c = 0; c < ncol; c++) {
		const char *p = cells[c].p;
		size_t l = cells[c].len;
		while (l && (*p == ' ' || *p == '\t'))
			p++, l--;
		while (l && (p[l - 1] == ' ' || p[l - 1] == '\t'))
			l--;
		col_id[c] = td_param_findn(p, l);
		if (col_id[c] >= TD_NPARAM)
			abort();
		if (col_id[c] >= 0 && !seen[col_id[c]]) {
			seen[col_id[c]] = c + 1;
			continue;
		}
		if (col_id[c] < 0 && td_is_result_column(p, l))
			continue;
		return -1;
	}
	return ncol;
}

/* The next line without its end, copied to a buffer of its own size so
 * that ASan sees any read past it. */
static char *
next_line(const uint8_t **p, const uint8_t *end, size_t *len)
{
	const uint8_t *b = *p, *e;
	char *line;

	if (b >= end)
		return NULL;
	e = memchr(b, '\n', (size_t)(end - b));
	*p = e ? e + 1 : end;
	if (!e)
		e = end;
	while (e > b && (e[-1] == '\n' || e[-1] == '\r'))
		e--;
	*len = (size_t)(e - b);
	line = malloc(*len ? *len : 1);
	if (!line)
		abort();
	memcpy(line, b, *len);
	return line;
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const uint8_t *p = data, *end = data + size;
	struct td_design base;
	int col_id[TD_CSV_MAX_CELLS];
	char *line;
	size_t len;
	int ncol;

	td_design_default(&base);
	do {
		line = next_line(&p, end, &len);
		if (line && len == 0)
			free(line);
	} while (line && len == 0);
	if (!line)
		return 0;
	ncol = header(line, len, col_id);
	free(line);
	if (ncol < 0)
		return 0;
	while ((line = next_line(&p, end, &len))) {
		if (len > 0)
			row(&base, col_id, ncol, line, len);
		free(line);
	}
	return 0;
}
