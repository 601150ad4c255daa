#include <string.h>

#include "td_num.h"
#include "td_report.h"

#define MODEL_NOTE "the linear critical speed of the uncoupled 2-DOF truck model (thesis Eq. 19-24)"

const struct td_rfield_info td_rfields[TD_NRFIELD] = {
#define TD_X_ROW(id, name_, si, kind, unit_) \
	[TD_RF_##id] = { .name = name_, .si_name = si, .unit = unit_, \
	    .is_text = #kind[0] == 'S' },
	TD_RESULT_FIELDS(TD_X_ROW)
#undef TD_X_ROW
};

int
td_result_field(const struct td_results *r, int f, double *v, const char **s)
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
	}
	return 0;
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

void
td_report_text(FILE *f, const struct td_design *d, const struct td_results *r,
    const char *source)
{
	char num[TD_NUM_BUF], label[96];

	fprintf(f, "%s\n", d->name[0] ? d->name : "(unnamed design)");
	if (d->description[0])
		fprintf(f, "%s\n", d->description);
	fprintf(f, "Source: %s\n\n", source);

	fprintf(f, "DESIGN DATA%51s\n", "VALUE");
	for (int i = 0; i < TD_NPARAM; i++) {
		const struct td_param *p = &td_params[i];
		snprintf(label, sizeof(label), "%s (%s)", p->label, p->unit);
		td_num_format(d->v[i], num);
		fprintf(f, "%2d. %-44s %14s  %s\n", p->item, label, num, p->key);
	}

	fprintf(f, "\nPROGRAM CALCULATIONS%42s  BAND\n", "VALUE");
	fprintf(f, " 1. %-44s %14.3f  %s (%.2f-%.2f Hz)\n",
	    "Vertical natural frequency (Hz)", r->vertical_hz,
	    td_band_words(r->vertical_band), d->lim[TD_L_VERTICAL_HZ_MIN],
	    d->lim[TD_L_VERTICAL_HZ_MAX]);
	if (r->roll_status == TD_ROLL_OK)
		fprintf(f, " 2. %-44s %14.3f  %s (%.2f-%.2f Hz)\n",
		    "Roll natural frequency (Hz)", r->roll_hz,
		    td_band_words(r->roll_band), d->lim[TD_L_ROLL_HZ_MIN],
		    d->lim[TD_L_ROLL_HZ_MAX]);
	else
		fprintf(f, " 2. %-44s %14s  %s\n",
		    "Roll natural frequency (Hz)", "none",
		    "UNSTABLE: unstable in roll (no positive roll stiffness)");
	fprintf(f, " 3. %-44s %14.3f\n", "Distance, car C.G. to roll centre (in)",
	    r->roll_center_in);
	if (r->hunting_status == TD_HUNT_CRITICAL) {
		fprintf(f, " 4. %-44s %14.3f  linear critical speed\n",
		    "Hunting speed (mph)", r->hunting_mph);
		if (r->has_restabilize)
			fprintf(f, "    %-44s %14.3f  unstable from %.3f to %.3f mph\n",
			    "Stable again above (mph)", r->restabilize_mph,
			    r->hunting_mph, r->restabilize_mph);
		snprintf(label, sizeof(label), "Hunting margin (speed / %g mph)",
		    d->lim[TD_L_MAX_SPEED_MPH]);
		fprintf(f, " 5. %-44s %14.3f  %s (required %.2f)\n", label,
		    r->hunting_margin, td_band_words(r->margin_band),
		    d->lim[TD_L_REQUIRED_MARGIN]);
		fprintf(f, " 6. %-44s %14.3f\n", "Hunting frequency at onset (Hz)",
		    r->onset_hz);
		fprintf(f, " 7. %-44s %14.3f\n", "Hunting wavelength at onset (ft)",
		    r->wavelength_ft);
	} else {
		fprintf(f, " 4. %-44s %14s  %s\n", "Hunting speed (mph)", "none",
		    "stable at all speeds (linear model)");
		fprintf(f, " 5. %-44s %14s  ok\n", "Hunting margin", "none");
	}
	if (r->has_kinematic)
		fprintf(f, " 8. %-44s %14.3f\n", "Kinematic wavelength, rigid truck (ft)",
		    r->kinematic_wavelength_ft);
	fprintf(f, "\nThe hunting speed is " MODEL_NOTE ".\n");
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
			if (*p < 0x20 || *p == 0x7f)
				fprintf(f, "\\u%04x", *p);
			else
				fputc(*p, f);
		}
	}
	fputc('"', f);
}

void
td_json_num(FILE *f, const char *key, double v, int exists, const char *sep)
{
	char num[TD_NUM_BUF];
	if (exists) {
		td_num_format(v, num);
		fprintf(f, "\"%s\": %s%s", key, num, sep);
	} else {
		fprintf(f, "\"%s\": null%s", key, sep);
	}
}

void
td_report_json(FILE *f, const struct td_design *d, const struct td_results *r,
    const char *extra)
{
	fputs("{\"name\": ", f);
	td_json_string(f, d->name);
	fputs(", \"description\": ", f);
	td_json_string(f, d->description);
	fputs(",\n \"inputs\": {", f);
	for (int i = 0; i < TD_NPARAM; i++)
		td_json_num(f, td_params[i].key, d->v[i], 1,
		    i + 1 < TD_NPARAM ? ", " : "");
	fputs("},\n \"limits\": {", f);
	for (int i = 0; i < TD_NLIMIT; i++)
		td_json_num(f, td_limits[i].key, d->lim[i], 1,
		    i + 1 < TD_NLIMIT ? ", " : "");
	fputs("},\n \"results\": {", f);
	for (int i = 0; i < TD_NRFIELD; i++) {
		const char *sep = i + 1 < TD_NRFIELD ? ", " : "";
		const char *text;
		double v;
		int k = td_result_field(r, i, &v, &text);
		if (k == 2)
			fprintf(f, "\"%s\": \"%s\"%s", td_rfields[i].name, text, sep);
		else
			td_json_num(f, td_rfields[i].name, v, k == 1, sep);
	}
	fputs("}", f);
	if (extra)
		fprintf(f, ",\n %s", extra);
	fputs("}\n", f);
}

void
td_csv_header(FILE *f)
{
	char line[1024];
	size_t n = 0;

	for (int i = 0; i < TD_NPARAM; i++)
		n += (size_t)snprintf(line + n, sizeof(line) - n, "%s,",
		    td_params[i].key);
	for (int i = 0; i < TD_NRFIELD; i++)
		n += (size_t)snprintf(line + n, sizeof(line) - n, "%s%c",
		    td_rfields[i].name, i + 1 < TD_NRFIELD ? ',' : '\n');
	fwrite(line, 1, n, f);
}

static size_t
put_str(char *buf, size_t n, const char *s)
{
	size_t l = strlen(s);
	memcpy(buf + n, s, l);
	return n + l;
}

static size_t
put_num(char *buf, size_t n, double v)
{
	return n + td_num_format(v, buf + n);
}

size_t
td_csv_row(char *buf, const struct td_design *d, const struct td_results *r,
    const unsigned char *have_input)
{
	size_t n = 0;

	for (int i = 0; i < TD_NPARAM; i++) {
		if (r || !have_input || have_input[i])
			n = put_num(buf, n, d->v[i]);
		buf[n++] = ',';
	}
	for (int i = 0; i < TD_NRFIELD; i++) {
		const char *text;
		double v;
		int k = r ? td_result_field(r, i, &v, &text) : 0;
		if (!r && td_rfields[i].is_text)
			n = put_str(buf, n, "error");
		else if (k == 2)
			n = put_str(buf, n, text);
		else if (k == 1)
			n = put_num(buf, n, v);
		buf[n++] = i + 1 < TD_NRFIELD ? ',' : '\n';
	}
	buf[n] = '\0';
	return n;
}
