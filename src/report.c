#include <string.h>

#include "td_num.h"
#include "td_report.h"

#define VERSION_NOTE "the linear critical speed of the uncoupled 2-DOF truck model (thesis Eq. 19-24)"

int
td_is_result_column(const char *name, size_t len)
{
	static const char *const cols[] = {
#define TD_X_NAME(c) #c,
		TD_RESULT_COLUMNS(TD_X_NAME)
#undef TD_X_NAME
	};
	for (size_t i = 0; i < sizeof(cols) / sizeof(cols[0]); i++)
		if (strlen(cols[i]) == len && memcmp(cols[i], name, len) == 0)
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
	    td_band_words(r->vertical_band), TD_VERTICAL_HZ_MIN,
	    TD_VERTICAL_HZ_MAX);
	if (r->roll_status == TD_ROLL_OK)
		fprintf(f, " 2. %-44s %14.3f  %s (%.2f-%.2f Hz)\n",
		    "Roll natural frequency (Hz)", r->roll_hz,
		    td_band_words(r->roll_band), TD_ROLL_HZ_MIN, TD_ROLL_HZ_MAX);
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
			fprintf(f, "    %-44s %14.3f  unstable between the two speeds\n",
			    "Stable again above (mph)", r->restabilize_mph);
	} else {
		fprintf(f, " 4. %-44s %14s  %s\n", "Hunting speed (mph)", "none",
		    "stable at all speeds (linear model)");
	}
	fprintf(f, "\nThe hunting speed is " VERSION_NOTE ".\n");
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

static void
json_num(FILE *f, const char *key, double v, int exists, const char *sep)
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
td_report_json(FILE *f, const struct td_design *d, const struct td_results *r)
{
	int roll_ok = r->roll_status == TD_ROLL_OK;
	int crit = r->hunting_status == TD_HUNT_CRITICAL;

	fputs("{\"name\": ", f);
	td_json_string(f, d->name);
	fputs(", \"description\": ", f);
	td_json_string(f, d->description);
	fputs(",\n \"inputs\": {", f);
	for (int i = 0; i < TD_NPARAM; i++)
		json_num(f, td_params[i].key, d->v[i], 1,
		    i + 1 < TD_NPARAM ? ", " : "");
	fputs("},\n \"results\": {", f);
	json_num(f, "vertical_hz", r->vertical_hz, 1, ", ");
	json_num(f, "roll_hz", r->roll_hz, roll_ok, ", ");
	json_num(f, "roll_center_in", r->roll_center_in, 1, ", ");
	json_num(f, "hunting_mph", r->hunting_mph, crit, ", ");
	fprintf(f, "\"roll_status\": \"%s\", \"hunting_status\": \"%s\", "
	    "\"vertical_band\": \"%s\", \"roll_band\": \"%s\"}}\n",
	    td_roll_status_name(r->roll_status),
	    td_hunt_status_name(r->hunting_status),
	    td_band_name(r->vertical_band), td_band_name(r->roll_band));
}

void
td_csv_header(FILE *f)
{
	char line[1024];
	size_t n = 0;

	for (int i = 0; i < TD_NPARAM; i++)
		n += (size_t)snprintf(line + n, sizeof(line) - n, "%s,",
		    td_params[i].key);
#define TD_X_HDR(c) #c ","
	n += (size_t)snprintf(line + n, sizeof(line) - n, "%s",
	    TD_RESULT_COLUMNS(TD_X_HDR));
#undef TD_X_HDR
	line[n - 1] = '\n';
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
	if (!r) {
		n = put_str(buf, n, ",,,,error,error,error,error\n");
		buf[n] = '\0';
		return n;
	}
	n = put_num(buf, n, r->vertical_hz);
	buf[n++] = ',';
	if (r->roll_status == TD_ROLL_OK)
		n = put_num(buf, n, r->roll_hz);
	buf[n++] = ',';
	n = put_num(buf, n, r->roll_center_in);
	buf[n++] = ',';
	if (r->hunting_status == TD_HUNT_CRITICAL)
		n = put_num(buf, n, r->hunting_mph);
	buf[n++] = ',';
	n = put_str(buf, n, td_roll_status_name(r->roll_status));
	buf[n++] = ',';
	n = put_str(buf, n, td_hunt_status_name(r->hunting_status));
	buf[n++] = ',';
	n = put_str(buf, n, td_band_name(r->vertical_band));
	buf[n++] = ',';
	n = put_str(buf, n, td_band_name(r->roll_band));
	buf[n++] = '\n';
	buf[n] = '\0';
	return n;
}
