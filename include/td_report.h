/* Reports of a design and its results: text (Table 1 layout), JSON, CSV. */
#ifndef TD_REPORT_H
#define TD_REPORT_H

#include <stdio.h>

#include "td_params.h"
#include "td_physics.h"

/* The result columns of CSV output, after the 18 inputs, and the keys of
 * "results" in JSON. */
#define TD_RESULT_COLUMNS(X) \
	X(vertical_hz) X(roll_hz) X(roll_center_in) X(hunting_mph) \
	X(roll_status) X(hunting_status) X(vertical_band) X(roll_band)

/* Non-zero when name is one of the result columns. */
int td_is_result_column(const char *name, size_t len);

/* source names where the design came from ("built-in", a path). */
void td_report_text(FILE *f, const struct td_design *d,
    const struct td_results *r, const char *source);
void td_report_json(FILE *f, const struct td_design *d,
    const struct td_results *r);
/* JSON string literal with every required escape; s is UTF-8. */
void td_json_string(FILE *f, const char *s);

void td_csv_header(FILE *f);
/* One CSV line (with '\n') into buf; r == NULL writes an error row: the
 * inputs that are known (have_input[i] != 0), empty results and the status
 * "error".  Returns the length; buf holds TD_CSV_ROW_MAX bytes. */
#define TD_CSV_ROW_MAX 2048
size_t td_csv_row(char *buf, const struct td_design *d,
    const struct td_results *r, const unsigned char *have_input);

/* Values in words for text output. */
const char *td_band_words(enum td_band b);

#endif
