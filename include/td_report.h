/* Reports of a design and its results: text (Table 1 layout), JSON, CSV. */
#ifndef TD_REPORT_H
#define TD_REPORT_H

#include <stdio.h>

#include "td_params.h"
#include "td_physics.h"

/* The results as named fields: the CSV columns after the 18 inputs and
 * the members of "results" in JSON, in this order.
 * X(id, name, SI name, kind, unit, dimension) with kind N (number, may be
 * null), S (text) or B (the unstable speed bands: a list of [from, to]
 * pairs in JSON, to null when the band has no upper edge; one text cell
 * in CSV, td_bands_cell). */
#define TD_RESULT_FIELDS(X) \
	X(VERTICAL_HZ, "vertical_hz", "vertical_hz", N, "Hz", FREQ) \
	X(ROLL_HZ, "roll_hz", "roll_hz", N, "Hz", FREQ) \
	X(ROLL_CENTER_IN, "roll_center_in", "roll_center_mm", N, "in", LENGTH) \
	X(HUNTING_MPH, "hunting_mph", "hunting_kmh", N, "mph", SPEED) \
	X(ROLL_STATUS, "roll_status", "roll_status", S, "", NONE) \
	X(HUNTING_STATUS, "hunting_status", "hunting_status", S, "", NONE) \
	X(VERTICAL_BAND, "vertical_band", "vertical_band", S, "", NONE) \
	X(ROLL_BAND, "roll_band", "roll_band", S, "", NONE) \
	X(HUNTING_MARGIN, "hunting_margin", "hunting_margin", N, "", NONE) \
	X(MARGIN_STATUS, "margin_status", "margin_status", S, "", NONE) \
	X(ONSET_HZ, "onset_hz", "onset_hz", N, "Hz", FREQ) \
	X(WAVELENGTH_FT, "wavelength_ft", "wavelength_m", N, "ft", FEET) \
	X(RESTABILIZE_MPH, "restabilize_mph", "restabilize_kmh", N, "mph", SPEED) \
	X(KINEMATIC_WAVELENGTH_FT, "kinematic_wavelength_ft", "kinematic_wavelength_m", N, "ft", FEET) \
	X(DAMPED_VERTICAL_HZ, "damped_vertical_hz", "damped_vertical_hz", N, "Hz", FREQ) \
	X(VERTICAL_DAMPING_RATIO, "vertical_damping_ratio", "vertical_damping_ratio", N, "", NONE) \
	X(VERTICAL_DAMPING_BASIS, "vertical_damping_basis", "vertical_damping_basis", S, "", NONE) \
	X(UNSTABLE_BANDS, "unstable_bands", "unstable_bands", B, "mph", SPEED)

enum td_rfield {
#define TD_X_ENUM(id, name, si, kind, unit, dim) TD_RF_##id,
	TD_RESULT_FIELDS(TD_X_ENUM)
#undef TD_X_ENUM
	TD_NRFIELD
};

struct td_rfield_info {
	const char *name;
	const char *si_name;
	const char *unit;
	int is_text;   /* not a number: kinds S and B */
	int is_bands;  /* kind B */
	enum td_dim dim;
};
extern const struct td_rfield_info td_rfields[TD_NRFIELD];

/* The value of a field: 1 and *v for a number, 2 and *s for text, 0 when
 * the number does not exist (null in JSON, an empty CSV cell); 3 for the
 * bands (td_unstable_band). */
#define TD_FIELD_BANDS 3
int td_result_field(const struct td_results *r, int f, double *v,
    const char **s);
/* The same in units u (hunting_kmh in km/h, ...). */
int td_result_field_in(const struct td_results *r, int f, enum td_units u,
    double *v, const char **s);
/* Every field at once, in units u: for rows of CSV. */
struct td_field_value {
	double v;
	const char *s;
	int kind;   /* as td_result_field returns */
};
void td_result_fields(const struct td_results *r, enum td_units u,
    struct td_field_value out[TD_NRFIELD]);
/* The field's name and unit in units u. */
const char *td_rfield_name(int f, enum td_units u);
const char *td_rfield_unit(int f, enum td_units u);

/* The result field of that (US customary) name, or -1. */
int td_result_findn(const char *name, size_t len);

/* Non-zero when name is one of the result columns. */
int td_is_result_column(const char *name, size_t len);

/* Every report below shows the design in its units (d->units): the
 * inputs, the limits and the results; JSON says which in "units", and an
 * SI CSV header names each input's unit ("car_weight (kg)") and uses the
 * SI result names.
 * source names where the design came from ("built-in", a path). */
void td_report_text(FILE *f, const struct td_design *d,
    const struct td_results *r, const char *source);
/* extra, when not NULL, is one more member ("key": value) written
 * last in the object. */
void td_report_json(FILE *f, const struct td_design *d,
    const struct td_results *r, const char *extra);
/* The hunting model of a design in words, for reports: "rigid-frame
 * truck: primary 15000 lb/in lateral, ..." or "thesis's 2-DOF truck
 * (rigid primary)", in the design's units. */
void td_hunting_model_words(const struct td_design *d, char *buf,
    size_t size);
/* "Hunting model: ..." and a newline, for the text reports of the tools
 * that step a design (cases, tolerances, sensitivity). */
void td_hunting_model_line(FILE *f, const struct td_design *d);
/* The same as a JSON object: name ("thesis" or "rigid-frame"), dof,
 * description and, for the rigid-frame truck with its results r (r may
 * be NULL: a report of many designs), the rigid-primary hunting speed
 * and the top of the band search. */
void td_hunting_model_json(FILE *f, const struct td_design *d,
    const struct td_results *r);
/* JSON string literal with every required escape; s is UTF-8. */
void td_json_string(FILE *f, const char *s);
/* "key": number (or null when !exists), then sep. */
void td_json_num(FILE *f, const char *key, double v, int exists,
    const char *sep);

/* The unstable bands as one CSV cell, in units u: each band FROM..TO,
 * or FROM.. when it has no upper edge, separated by a space
 * ("2.234..140.431", "31.24..353.7 2063.19.."); empty when the truck is
 * stable at every speed.  Numbers read back exactly; no comma, quote or
 * leading sign, so a spreadsheet keeps it as text and --table passes it.
 * buf holds TD_BANDS_CELL_MAX bytes; returns the length. */
#define TD_BANDS_CELL_MAX (4 * TD_MAX_BANDS * 32)
size_t td_bands_cell(char *buf, const struct td_results *r, enum td_units u);
/* The "results" object of the JSON report (without a line end). */
void td_json_results(FILE *f, const struct td_results *r, enum td_units u);

/* The CSV header of design d's rows, in its units: the 18 inputs, the
 * result fields, then the optional inputs (last, so that the columns of
 * earlier versions keep their places; empty cells where a design lacks
 * one), the primary suspension's four only for a rigid-frame design, so
 * that its row read back by --table gives the same truck. */
void td_csv_header(FILE *f, const struct td_design *d);
/* One CSV line (with '\n') into buf; r == NULL writes an error row: the
 * inputs that are known (have_input[i] != 0), empty results and the status
 * "error".  Returns the length; buf holds TD_CSV_ROW_MAX bytes. */
#define TD_CSV_ROW_MAX 2048
size_t td_csv_row(char *buf, const struct td_design *d,
    const struct td_results *r, const unsigned char *have_input);
/* The text of input i as td_csv_row writes it. */
size_t td_csv_input(char *buf, const struct td_design *d, int i);

/* The sensitivity table (td_sens.h) as text. */
struct td_sens_row;
void td_sens_text(FILE *f, const struct td_design *d,
    const struct td_sens_row *rows, int n, double step_pct);

enum td_format { TD_FMT_TEXT, TD_FMT_CSV, TD_FMT_JSON, TD_FMT_MARKDOWN };

/* Where a design came from, for a report: its source (a path,
 * "built-in", "built-in:NAME") and the inputs changed after it was read,
 * in the order they were given (the command line's --set).  Text and
 * Markdown say "presets/lightweight.truck, with lateral_spring_rate=3600,
 * truck_weight=11500", each value as the report shows it (in the design's
 * units, at most 7 significant digits); JSON has "source" and
 * "overrides", an object of the values in full (origin.c). */
struct td_origin {
	const char *source;
	int n;
	int id[TD_NINPUT];
};
/* The longest text of an origin. */
#define TD_ORIGIN_MAX 8192
/* The origin of a design read from source and not changed. */
void td_origin_init(struct td_origin *o, const char *source);
/* Records that input id was changed (again: it keeps its place). */
void td_origin_add(struct td_origin *o, int id);
/* The text; returns its length (cut to fit size). */
size_t td_origin_text(const struct td_origin *o, const struct td_design *d,
    char *buf, size_t size);
/* "source": "...", "overrides": {"key": value, ...} (no braces around). */
void td_origin_json(FILE *f, const struct td_origin *o,
    const struct td_design *d);

/* Two designs side by side: the inputs and limits that differ, and every
 * result with its change and band states (compare.c), in any format; the
 * hunting state in words in text and Markdown ("has a critical speed"). */
void td_compare_report_from(FILE *f, enum td_format fmt,
    const struct td_design *a, const struct td_origin *oa,
    const struct td_design *b, const struct td_origin *ob);
/* The same, each design unchanged since it was read from its source. */
void td_compare_report(FILE *f, enum td_format fmt,
    const struct td_design *a, const char *src_a,
    const struct td_design *b, const char *src_b);

/* The sensitivity table in any format, with the design's origin (NULL:
 * none said): text and Markdown say it on a Source line, JSON in
 * "source" and "overrides". */
void td_sens_report(FILE *f, enum td_format fmt, const struct td_design *d,
    const struct td_sens_row *rows, int n, double step_pct,
    const struct td_origin *o);
/* Text for Markdown (a name, a description, a path, a note, in a cell or
 * a paragraph): a backslash before each of | \ * _ ` [ ] < > # & ~, and
 * before a - + or = at the start or the . or ) after leading digits, so
 * that the text shows as it is and starts no markup. */
void td_md_text(FILE *f, const char *s);

/* The design report in Markdown: inputs, results with bands and margin,
 * the sensitivity table at +-10 %, and the model's assumptions. */
void td_report_markdown(FILE *f, const struct td_design *d,
    const struct td_results *r, const char *source);

/* Values in words for text output. */
const char *td_band_words(enum td_band b);

#endif
