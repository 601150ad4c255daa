/* --table: a CSV header of input keys, then one design a row. */
#ifndef TD_TABLE_H
#define TD_TABLE_H

#include <stddef.h>

#include "td_csv.h"
#include "td_params.h"
#include "td_physics.h"

struct td_table {
	int ncol;
	int col_id[TD_CSV_MAX_CELLS];             /* input, or -1: ignored */
	enum td_units col_units[TD_CSV_MAX_CELLS]; /* of bare numbers */
};

/* Reads the header: input keys in any order and any subset, each
 * optionally with its unit ("car_weight (kg)"); the result columns of
 * truckdyn's own output are ignored so that output can be read back.  A
 * UTF-8 byte-order mark is skipped.  Bare numbers are in units bare
 * unless a column names its unit.  The line is modified.  Returns 0, or -1
 * with the reason in msg. */
int td_table_header(struct td_table *t, char *line, size_t len,
    enum td_units bare, char *msg, size_t size);

/* One data row: *d is base with the row's inputs.  Returns 0 with *r
 * computed; or -1 with every problem in msg (one per line, without a line
 * end after the last) and have[i] = 0 for each input that could not be
 * read.  The line is modified. */
int td_table_row(const struct td_table *t, const struct td_design *base,
    char *line, size_t len, struct td_design *d, struct td_results *r,
    unsigned char have[TD_NPARAM], char *msg, size_t size);

#endif
