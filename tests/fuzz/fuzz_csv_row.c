/* Fuzz target: the CSV path of --table.  The input is a CSV file: its
 * first non-empty line is the header, each later line a row.  They go
 * through td_table_header and td_table_row, as src/main.c's run_table
 * does, and each row is written with td_csv_row; td_csv_split is also
 * checked on its own. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "td_csv.h"
#include "td_params.h"
#include "td_physics.h"
#include "td_report.h"
#include "td_table.h"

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
row(const struct td_table *t, const struct td_design *base, char *line,
    size_t len)
{
	struct td_cell cells[TD_CSV_MAX_CELLS];
	struct td_design d;
	struct td_results r;
	unsigned char have[TD_NPARAM];
	char msg[2048], *copy = malloc(len ? len : 1);
	int n;

	if (!copy)
		abort();
	memcpy(copy, line, len);
	n = td_csv_split(copy, len, cells, TD_CSV_MAX_CELLS);
	check_split(copy, len, cells, n, TD_CSV_MAX_CELLS);
	free(copy);

	if (td_table_row(t, base, line, len, &d, &r, have, msg, sizeof(msg)) != 0) {
		if (!memchr(msg, '\0', sizeof(msg)) || msg[0] == '\0')
			abort();
		check_row(&d, NULL, have);
		return;
	}
	{
		char why[512];
		if (td_design_check(&d, why, sizeof(why)) != 0)
			abort(); /* a row accepted with a design that fails */
	}
	check_results(&r);
	check_row(&d, &r, NULL);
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
	struct td_table t;
	char *line, msg[512];
	size_t len;
	int rc;

	td_design_default(&base);
	do {
		line = next_line(&p, end, &len);
		if (line && len == 0)
			free(line);
	} while (line && len == 0);
	if (!line)
		return 0;
	rc = td_table_header(&t, line, len, TD_UNITS_US, msg, sizeof(msg));
	free(line);
	if (rc != 0) {
		if (!memchr(msg, '\0', sizeof(msg)) || msg[0] == '\0')
			abort();
		return 0;
	}
	for (int c = 0; c < t.ncol; c++)
		if (t.col_id[c] >= TD_NPARAM)
			abort();
	while ((line = next_line(&p, end, &len))) {
		if (len > 0)
			row(&t, &base, line, len);
		free(line);
	}
	return 0;
}
