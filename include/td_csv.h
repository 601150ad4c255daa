/* Splitting one CSV line into cells (RFC 4180 quoting, no line breaks
 * inside a cell). */
#ifndef TD_CSV_H
#define TD_CSV_H

#include <stddef.h>

struct td_cell {
	const char *p;
	size_t len;
};

#define TD_CSV_MAX_CELLS 64

/* Splits line[0..len) (without its line end) into at most max cells.
 * Quoted cells are unquoted in place.  Returns the number of cells, max + 1
 * when there are more, or -1 when a quote is unbalanced. */
int td_csv_split(char *line, size_t len, struct td_cell *cells, int max);

#endif
