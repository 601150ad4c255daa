#include <string.h>

#include "td_error.h"
#include "td_human.h"
#include "td_num.h"
#include "td_primary.h"
#include "td_report.h"

#define MODEL_NOTE "the linear critical speed of the uncoupled 2-DOF truck model (thesis Eq. 19-24)"

const struct td_rfield_info td_rfields[TD_NRFIELD] = {
#define TD_X_ROW(id, name_, si, kind, unit_, dim_) \
	[TD_RF_##id] = { .name = name_, .si_name = si, .unit = unit_, \
	    .is_text = #kind[0] != 'N', .is_bands = #kind[0] == 'B', \
	    .dim = TD_DIM_##dim_ },
	TD_RESULT_FIELDS(TD_X_ROW)
#undef TD_X_ROW
};

/* The one place that says what each field is; inlined with a constant f
 * into td_result_fields. */
static inline int
field_value(const struct td_results *r, int f, double *v, const char **s)
{
	int crit = r->hunting_status == TD_HUNT_CRITICAL;

	*v = 0;
	*s = NULL;
	switch (f) {
	case TD_RF_VERTICAL_HZ:
		*v = r->vertical_hz;
		return 1;
	case TD_RF_ROLL_HZ:
		*v = r->roll_hz;
		return r->roll_status == TD_ROLL_OK;
	case TD_RF_ROLL_CENTER_IN:
		*v = r->roll_center_in;
		return 1;
	case TD_RF_HUNTING_MPH:
		*v = r->hunting_mph;
		return crit;
	case TD_RF_ROLL_STATUS:
		*s = td_roll_status_name(r->roll_status);
		return 2;
	case TD_RF_HUNTING_STATUS:
		*s = td_hunt_status_name(r->hunting_status);
		return 2;
	case TD_RF_VERTICAL_BAND:
		*s = td_band_name(r->vertical_band);
		return 2;
	case TD_RF_ROLL_BAND:
		*s = td_band_name(r->roll_band);
		return 2;
	case TD_RF_HUNTING_MARGIN:
		*v = r->hunting_margin;
		return crit;
	case TD_RF_MARGIN_STATUS:
		*s = td_band_name(r->margin_band);
		return 2;
	case TD_RF_ONSET_HZ:
		*v = r->onset_hz;
		return crit;
	case TD_RF_WAVELENGTH_FT:
		*v = r->wavelength_ft;
		return crit;
	case TD_RF_RESTABILIZE_MPH:
		*v = r->restabilize_mph;
		return crit && r->has_restabilize;
	case TD_RF_KINEMATIC_WAVELENGTH_FT:
		*v = r->kinematic_wavelength_ft;
		return r->has_kinematic;
	case TD_RF_DAMPED_VERTICAL_HZ:
		*v = r->damped_vertical_hz;
		return r->vertical_oscillates;
	case TD_RF_VERTICAL_DAMPING_RATIO:
		*v = r->vertical_zeta;
		return 1;
	case TD_RF_VERTICAL_DAMPING_BASIS:
		*s = r->vertical_zeta_assumed ? "assumed" : "given";
		return 2;
	case TD_RF_UNSTABLE_BANDS:
		return TD_FIELD_BANDS;
	}
	return 0;
}

int
td_result_field(const struct td_results *r, int f, double *v, const char **s)
{
	return field_value(r, f, v, s);
}

void
td_result_fields(const struct td_results *r, enum td_units u,
    struct td_field_value out[TD_NRFIELD])
{
#define TD_X_FIELD(id, name_, si_, kind_, unit_, dim_) \
	out[TD_RF_##id].kind = field_value(r, TD_RF_##id, &out[TD_RF_##id].v, \
	    &out[TD_RF_##id].s);
	TD_RESULT_FIELDS(TD_X_FIELD)
#undef TD_X_FIELD
	if (u != TD_UNITS_US)
		for (int f = 0; f < TD_NRFIELD; f++)
			if (out[f].kind == 1)
				out[f].v = td_to_units(out[f].v, td_rfields[f].dim, u);
}

int
td_result_field_in(const struct td_results *r, int f, enum td_units u,
    double *v, const char **s)
{
	int k = td_result_field(r, f, v, s);
	if (k == 1 && u != TD_UNITS_US)
		*v = td_to_units(*v, td_rfields[f].dim, u);
	return k;
}

const char *
td_rfield_name(int f, enum td_units u)
{
	return u == TD_UNITS_SI ? td_rfields[f].si_name : td_rfields[f].name;
}

const char *
td_rfield_unit(int f, enum td_units u)
{
	return u == TD_UNITS_SI && td_rfields[f].dim != TD_DIM_NONE ?
	    td_dim_unit(td_rfields[f].dim, u) : td_rfields[f].unit;
}

int
td_result_findn(const char *name, size_t len)
{
	for (int i = 0; i < TD_NRFIELD; i++)
		if (strlen(td_rfields[i].name) == len &&
		    memcmp(td_rfields[i].name, name, len) == 0)
			return i;
	return -1;
}

int
td_is_result_column(const char *name, size_t len)
{
	/* the leading columns of the case and sample tables */
	static const char *const extra[] = { "case", "case_name", "sample" };

	for (size_t i = 0; i < sizeof(extra) / sizeof(extra[0]); i++)
		if (strlen(extra[i]) == len && memcmp(extra[i], name, len) == 0)
			return 1;
	for (int i = 0; i < TD_NRFIELD; i++)
		if ((strlen(td_rfields[i].name) == len &&
		    memcmp(td_rfields[i].name, name, len) == 0) ||
		    (strlen(td_rfields[i].si_name) == len &&
		    memcmp(td_rfields[i].si_name, name, len) == 0))
			return 1;
	return 0;
}

const char *
td_band_words(enum td_band b)
{
	switch (b) {
	case TD_BAND_OK:
		return "ok";
	case TD_BAND_LOW:
		return "LOW";
	case TD_BAND_HIGH:
		return "HIGH";
	case TD_BAND_UNSTABLE:
		return "UNSTABLE";
	}
	return "?";
}

/* An input for people: at most 7 significant digits, in units u. */
static void
show_value(double us, enum td_dim dim, enum td_units u, char *buf)
{
	td_num_column(td_to_units(us, dim, u), -1, 14, buf);
}

/* A result in the report's column: 3 decimals, at most 7 digits. */
static const char *
n3(char *buf, double x)
{
	td_num_column(x, 3, 14, buf);
	return buf;
}

/* Beside a rigid-frame truck's hunting speed: what the thesis's
 * rigid-primary assumption gives for the same design. */
static void
text_rigid(FILE *f, const struct td_results *r, enum td_units u)
{
	const char *spd_u = td_dim_unit(TD_DIM_SPEED, u);
	double spd = td_to_units(1, TD_DIM_SPEED, u);
	char label[96];

	if (r->model != TD_MODEL_PRIMARY)
		return;
	snprintf(label, sizeof(label), "With a rigid primary (%s)", spd_u);
	if (r->rigid_status == TD_HUNT_CRITICAL) {
		char b[TD_NUM_BUF];
		fprintf(f, "    %-44s %14s  the thesis's 2-DOF truck, same design\n",
		    label, n3(b, r->rigid_hunting_mph * spd));
	}
	else
		fprintf(f, "    %-44s %14s  the thesis's 2-DOF truck: stable at all "
		    "speeds\n", label, "none");
}

static int
td_hunting_model_primary(const struct td_design *d)
{
	struct td_primary_spec s;

	return td_primary_spec_of(d, &s);
}

void
td_hunting_model_line(FILE *f, const struct td_design *d)
{
	char words[256];

	td_hunting_model_words(d, words, sizeof(words));
	fprintf(f, "Hunting model: %s%s\n", words,
	    td_hunting_model_primary(d) ? " (6 DOF, all 12 roots counted)" : "");
}

void
td_hunting_model_words(const struct td_design *d, char *buf, size_t size)
{
	struct td_primary_spec s;
	char a[TD_NUM_BUF], b[TD_NUM_BUF], c[TD_NUM_BUF], e[TD_NUM_BUF];
	enum td_units u = d->units;
	const char *ku = td_dim_unit(TD_DIM_LIN_STIFF, u);
	const char *lu = td_dim_unit(TD_DIM_LENGTH, u);

	if (!td_primary_spec_of(d, &s)) {
		snprintf(buf, size, "thesis's 2-DOF truck (rigid primary)");
		return;
	}
	td_num_short(td_to_units(s.kpy, TD_DIM_LIN_STIFF, u), a);
	td_num_short(td_to_units(s.kpx, TD_DIM_LIN_STIFF, u), b);
	td_num_short(td_to_units(s.spacing, TD_DIM_LENGTH, u), c);
	td_num_short(td_to_units(s.yaw_radius, TD_DIM_LENGTH, u), e);
	snprintf(buf, size, "rigid-frame truck: primary %s %s lateral, %s %s "
	    "longitudinal per axle box, %s %s apart, wheelset yaw radius %s %s",
	    a, ku, b, ku, c, lu, e, lu);
}

/* The edges of the unstable bands after the critical speed: each band's
 * upper edge ("stable again above") and each later band's lower one. */
static void
text_bands(FILE *f, const struct td_results *r, enum td_units u)
{
	const char *spd_u = td_dim_unit(TD_DIM_SPEED, u);
	double spd = td_to_units(1, TD_DIM_SPEED, u);
	char label[96], b[TD_NUM_BUF];

	for (int k = 0; k < td_unstable_bands(r); k++) {
		double from, to;
		int closed = td_unstable_band(r, k, &from, &to);
		if (k > 0) {
			snprintf(label, sizeof(label), "Unstable again above (%s)", spd_u);
			if (closed)
				fprintf(f, "    %-44s %14s  unstable from %.3f to %.3f %s\n",
				    label, n3(b, from * spd), from * spd, to * spd, spd_u);
			else if (r->model == TD_MODEL_PRIMARY)
				fprintf(f, "    %-44s %14s  unstable up to the top of the "
				    "search, %g %s\n", label, n3(b, from * spd),
				    r->band_top_mph * spd, spd_u);
			else
				fprintf(f, "    %-44s %14s  unstable at every higher "
				    "speed\n", label, n3(b, from * spd));
		}
		if (closed) {
			snprintf(label, sizeof(label), "Stable again above (%s)", spd_u);
			fprintf(f, "    %-44s %14s  unstable from %.3f to %.3f %s\n",
			    label, n3(b, to * spd), from * spd, to * spd, spd_u);
		}
	}
}

void
td_report_text(FILE *f, const struct td_design *d, const struct td_results *r,
    const char *source)
{
	enum td_units u = d->units;
	const char *len_u = td_dim_unit(TD_DIM_LENGTH, u);
	const char *spd_u = td_dim_unit(TD_DIM_SPEED, u);
	const char *ft_u = td_dim_unit(TD_DIM_FEET, u);
	double spd = td_to_units(1, TD_DIM_SPEED, u);
	char num[TD_NUM_BUF], label[96], b[TD_NUM_BUF];

	fprintf(f, "%s\n", d->name[0] ? d->name : "(unnamed design)");
	if (d->description[0])
		fprintf(f, "%s\n", d->description);
	fputs("Source: ", f);
	td_put_safe(f, source);
	fputc('\n', f);
	if (u == TD_UNITS_SI)
		fprintf(f, "Units: SI (the model computes in the thesis's units; "
		    "weights are shown as masses)\n");
	fputc('\n', f);

	fprintf(f, "DESIGN DATA%51s\n", "VALUE");
	for (int i = 0; i < TD_NINPUT; i++) {
		const struct td_param *p = &td_params[i];
		char item[8] = "   ";
		if (!td_input_in_effect(d, i))
			continue;
		if (p->item)
			snprintf(item, sizeof(item), "%2d.", p->item);
		snprintf(label, sizeof(label), "%s (%s)", p->label, td_param_unit(i, u));
		show_value(d->v[i], p->dim, u, num);
		if (td_input_derived(d, i))
			fprintf(f, "%s %-44s %14s  %s, derived: %s\n", item, label, num,
			    p->key, td_input_derived_how(i));
		else
			fprintf(f, "%s %-44s %14s  %s\n", item, label, num, p->key);
	}

	fprintf(f, "\nPROGRAM CALCULATIONS%42s  BAND\n", "VALUE");
	fprintf(f, " 1. %-44s %14s  %s (%.2f-%.2f Hz)\n",
	    "Vertical natural frequency (Hz)", n3(b, r->vertical_hz),
	    td_band_words(r->vertical_band), d->lim[TD_L_VERTICAL_HZ_MIN],
	    d->lim[TD_L_VERTICAL_HZ_MAX]);
	if (r->vertical_zeta_assumed)
		fprintf(f, "    %-44s %14s  at 30 %% of critical damping "
		    "(assumed, Eq. 3)\n", "Damped vertical frequency (Hz)",
		    n3(b, r->damped_vertical_hz));
	else if (r->vertical_oscillates)
		fprintf(f, "    %-44s %14s  damping ratio %.3f (Eq. 2)\n",
		    "Damped vertical frequency (Hz)", n3(b, r->damped_vertical_hz),
		    r->vertical_zeta);
	else
		fprintf(f, "    %-44s %14s  no oscillation: damping ratio %.3f, "
		    "at or above critical\n", "Damped vertical frequency (Hz)",
		    "none", r->vertical_zeta);
	if (r->roll_status == TD_ROLL_OK)
		fprintf(f, " 2. %-44s %14s  %s (%.2f-%.2f Hz)\n",
		    "Roll natural frequency (Hz)", n3(b, r->roll_hz),
		    td_band_words(r->roll_band), d->lim[TD_L_ROLL_HZ_MIN],
		    d->lim[TD_L_ROLL_HZ_MAX]);
	else
		fprintf(f, " 2. %-44s %14s  %s\n",
		    "Roll natural frequency (Hz)", "none",
		    "UNSTABLE: unstable in roll (no positive roll stiffness)");
	snprintf(label, sizeof(label), "Distance, car C.G. to roll centre (%s)", len_u);
	fprintf(f, " 3. %-44s %14s\n", label,
	    n3(b, td_to_units(r->roll_center_in, TD_DIM_LENGTH, u)));
	snprintf(label, sizeof(label), "Hunting speed (%s)", spd_u);
	if (r->hunting_status == TD_HUNT_CRITICAL) {
		if (r->model == TD_MODEL_PRIMARY && r->hunting_below_floor)
			fprintf(f, " 4. %-44s %14s  unstable already at the floor of "
			    "the search (%g %s)\n", label, n3(b, r->hunting_mph * spd),
			    r->hunting_mph * spd, spd_u);
		else
			fprintf(f, " 4. %-44s %14s  linear critical speed%s\n", label,
			    n3(b, r->hunting_mph * spd),
			    r->model == TD_MODEL_PRIMARY ? ", rigid-frame truck" : "");
		text_rigid(f, r, u);
		text_bands(f, r, u);
		snprintf(label, sizeof(label), "Hunting margin (speed / %g %s)",
		    d->lim[TD_L_MAX_SPEED_MPH] * spd, spd_u);
		fprintf(f, " 5. %-44s %14s  %s (required %.2f)\n", label,
		    n3(b, r->hunting_margin), td_band_words(r->margin_band),
		    d->lim[TD_L_REQUIRED_MARGIN]);
		fprintf(f, " 6. %-44s %14s\n", "Hunting frequency at onset (Hz)",
		    n3(b, r->onset_hz));
		snprintf(label, sizeof(label), "Hunting wavelength at onset (%s)", ft_u);
		fprintf(f, " 7. %-44s %14s\n", label,
		    n3(b, td_to_units(r->wavelength_ft, TD_DIM_FEET, u)));
	} else if (r->model == TD_MODEL_PRIMARY) {
		char top[64];
		snprintf(top, sizeof(top), "stable at every speed searched (up to "
		    "%g %s)", r->band_top_mph * spd, spd_u);
		fprintf(f, " 4. %-44s %14s  %s\n", label, "none", top);
		text_rigid(f, r, u);
		fprintf(f, " 5. %-44s %14s  ok\n", "Hunting margin", "none");
	} else {
		fprintf(f, " 4. %-44s %14s  %s\n", label, "none",
		    "stable at all speeds (linear model)");
		fprintf(f, " 5. %-44s %14s  ok\n", "Hunting margin", "none");
	}
	if (r->has_kinematic) {
		snprintf(label, sizeof(label), "Kinematic wavelength, rigid truck (%s)",
		    ft_u);
		fprintf(f, " 8. %-44s %14s\n", label,
		    n3(b, td_to_units(r->kinematic_wavelength_ft, TD_DIM_FEET, u)));
	}
	if (r->model == TD_MODEL_PRIMARY) {
		char model[256];
		td_hunting_model_words(d, model, sizeof(model));
		fprintf(f, "\nThe hunting speed is the linear critical speed of the %s "
		    "(frame and two wheelsets, 6 DOF, all 12 roots counted; bands "
		    "searched from %g to %g %s).\n", model,
		    TD_PRIMARY_FLOOR_MPH * spd, r->band_top_mph * spd, spd_u);
	} else {
		fprintf(f, "\nThe hunting speed is " MODEL_NOTE ".\n");
	}
}

/* The length of the valid UTF-8 sequence at p (NUL-terminated), or 0. */
static size_t
utf8_len(const unsigned char *p)
{
	size_t n = p[0] < 0xc2 ? 0 : p[0] < 0xe0 ? 2 : p[0] < 0xf0 ? 3 :
	    p[0] <= 0xf4 ? 4 : 0;

	for (size_t k = 1; k < n; k++)
		if ((p[k] & 0xc0) != 0x80)
			return 0;
	if ((n == 3 && ((p[0] == 0xe0 && p[1] < 0xa0) ||
	    (p[0] == 0xed && p[1] >= 0xa0))) ||
	    (n == 4 && ((p[0] == 0xf0 && p[1] < 0x90) ||
	    (p[0] == 0xf4 && p[1] >= 0x90))))
		return 0;
	return n;
}

void
td_json_string(FILE *f, const char *s)
{
	fputc('"', f);
	for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
		switch (*p) {
		case '"':
			fputs("\\\"", f);
			break;
		case '\\':
			fputs("\\\\", f);
			break;
		case '\n':
			fputs("\\n", f);
			break;
		case '\r':
			fputs("\\r", f);
			break;
		case '\t':
			fputs("\\t", f);
			break;
		default:
			if (*p < 0x20 || *p == 0x7f) {
				fprintf(f, "\\u%04x", *p);
			} else if (*p >= 0x80) {
				/* a byte that is not UTF-8 (a path's) cannot be in
				 * JSON: U+FFFD stands for it */
				size_t n = utf8_len(p);
				if (n == 0) {
					fputs("\\ufffd", f);
				} else {
					fwrite(p, 1, n, f);
					p += n - 1;
				}
			} else {
				fputc(*p, f);
			}
		}
	}
	fputc('"', f);
}

void
td_json_num(FILE *f, const char *key, double v, int exists, const char *sep)
{
	if (exists) {
		char num[TD_NUM_BUF];
		td_num_format(v, num);
		fprintf(f, "\"%s\": %s%s", key, num, sep);
	} else {
		fprintf(f, "\"%s\": null%s", key, sep);
	}
}

void
td_json_results(FILE *f, const struct td_results *r, enum td_units u)
{
	fputc('{', f);
	for (int i = 0; i < TD_NRFIELD; i++) {
		const char *sep = i + 1 < TD_NRFIELD ? ", " : "";
		const char *name = td_rfield_name(i, u);
		const char *text;
		double v;
		int k = td_result_field_in(r, i, u, &v, &text);
		if (k == 2) {
			fprintf(f, "\"%s\": \"%s\"%s", name, text, sep);
		} else if (k == TD_FIELD_BANDS) {
			fprintf(f, "\"%s\": [", name);
			for (int b = 0; b < td_unstable_bands(r); b++) {
				double from, to;
				int closed = td_unstable_band(r, b, &from, &to);
				char n1[TD_NUM_BUF], n2[TD_NUM_BUF] = "null";
				td_num_format(td_to_units(from, TD_DIM_SPEED, u), n1);
				if (closed)
					td_num_format(td_to_units(to, TD_DIM_SPEED, u), n2);
				fprintf(f, "%s[%s, %s]", b ? ", " : "", n1, n2);
			}
			fprintf(f, "]%s", sep);
		} else {
			td_json_num(f, name, v, k == 1, sep);
		}
	}
	fputc('}', f);
}

void
td_hunting_model_json(FILE *f, const struct td_design *d,
    const struct td_results *r)
{
	enum td_units u = d->units;
	int si = u == TD_UNITS_SI, prim = td_hunting_model_primary(d);
	char words[256];

	td_hunting_model_words(d, words, sizeof(words));
	fprintf(f, "{\"name\": \"%s\", \"dof\": %d, "
	    "\"description\": ", prim ? "rigid-frame" : "thesis", prim ? 6 : 2);
	td_json_string(f, words);
	if (r && r->model == TD_MODEL_PRIMARY) {
		fputs(", ", f);
		td_json_num(f, si ? "rigid_primary_hunting_kmh" :
		    "rigid_primary_hunting_mph", td_to_units(r->rigid_hunting_mph,
		    TD_DIM_SPEED, u), r->rigid_status == TD_HUNT_CRITICAL, ", ");
		td_json_num(f, si ? "band_search_top_kmh" : "band_search_top_mph",
		    td_to_units(r->band_top_mph, TD_DIM_SPEED, u), 1, ", ");
		fprintf(f, "\"below_search_floor\": %s",
		    r->hunting_below_floor ? "true" : "false");
	}
	fputc('}', f);
}

void
td_report_json(FILE *f, const struct td_design *d, const struct td_results *r,
    const char *extra)
{
	fputs("{\"name\": ", f);
	td_json_string(f, d->name);
	fputs(", \"description\": ", f);
	td_json_string(f, d->description);
	fprintf(f, ", \"units\": \"%s\"", td_units_name(d->units));
	fputs(",\n \"inputs\": {", f);
	for (int i = 0; i < TD_NINPUT; i++) {
		char num[TD_NUM_BUF];
		if (!td_input_in_effect(d, i))
			continue;
		td_format_in(d->v[i], td_params[i].dim, d->units, num);
		fprintf(f, "%s\"%s\": %s", i ? ", " : "", td_params[i].key, num);
	}
	fputs("}", f);
	/* the inputs found from others, when any */
	for (int i = 0, n = 0; i < TD_NPARAM; i++)
		if (td_input_derived(d, i))
			fprintf(f, "%s\"%s\"", n++ ? ", " : ",\n \"derived\": [",
			    td_params[i].key);
	for (int i = 0; i < TD_NPARAM; i++)
		if (td_input_derived(d, i)) {
			fputs("]", f);
			break;
		}
	fputs(",\n \"limits\": {", f);
	for (int i = 0; i < TD_NLIMIT; i++)
		td_json_num(f, td_limit_name(i, d->units),
		    td_to_units(d->lim[i], td_limits[i].dim, d->units), 1,
		    i + 1 < TD_NLIMIT ? ", " : "");
	fputs("},\n \"results\": ", f);
	td_json_results(f, r, d->units);
	fputs(",\n \"hunting_model\": ", f);
	td_hunting_model_json(f, d, r);
	if (extra)
		fprintf(f, ",\n %s", extra);
	fputs("}\n", f);
}

static size_t
put_str(char *buf, size_t n, const char *s)
{
	size_t l = strlen(s);
	memcpy(buf + n, s, l + 1); /* with its NUL; the caller goes on after it */
	return n + l;
}

static size_t
put_num(char *buf, size_t n, double v)
{
	return n + td_num_format(v, buf + n);
}

size_t
td_bands_cell(char *buf, const struct td_results *r, enum td_units u)
{
	size_t n = 0;

	buf[0] = '\0';
	for (int b = 0; b < td_unstable_bands(r); b++) {
		double from, to;
		int closed = td_unstable_band(r, b, &from, &to);
		if (b)
			buf[n++] = ' ';
		n = put_num(buf, n, td_to_units(from, TD_DIM_SPEED, u));
		n = put_str(buf, n, "..");
		if (closed)
			n = put_num(buf, n, td_to_units(to, TD_DIM_SPEED, u));
	}
	buf[n] = '\0';
	return n;
}
