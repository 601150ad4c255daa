/* Reports of the design tools: the sensitivity table, the comparison of
 * two designs and the Markdown design report. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_csv.h"
#include "td_error.h"
#include "td_human.h"
#include "td_num.h"
#include "td_physics.h"
#include "td_primary.h"
#include "td_report.h"
#include "td_sens.h"
#include "td_units.h"

#define LEVERS 5

static void
pct_cell(char *buf, size_t size, const struct td_sens_cell *c)
{
	if (c->valid)
		snprintf(buf, size, "%+.2f%%", c->pct);
	else
		snprintf(buf, size, "-");
}

/* The hunting model as a Markdown paragraph. */
static void
td_hunting_model_md(FILE *f, const struct td_design *d)
{
	char words[256];

	td_hunting_model_words(d, words, sizeof(words));
	fputs("Hunting model: ", f);
	td_md_text(f, words);
	fputs(".\n\n", f);
}

static void
sens_text(FILE *f, const struct td_design *d, const struct td_sens_row *rows,
    int n, double step_pct, const char *source)
{
	int levers[LEVERS], nl = td_sens_levers(rows, n, levers, LEVERS);
	int kw = 24;

	/* the key column as wide as its longest key (a primary input's) */
	for (int i = 0; i < n; i++)
		if ((int)strlen(td_params[rows[i].id].key) > kw)
			kw = (int)strlen(td_params[rows[i].id].key);
	fprintf(f, "Sensitivity of %s: each input changed by %g %%, the others "
	    "held\n(level valves: each other count)\n",
	    d->name[0] ? d->name : "the design", step_pct);
	if (source)
		fprintf(f, "Source: %s\n", source);
	td_hunting_model_line(f, d);
	fputc('\n', f);
	fprintf(f, "%-3s %-*s %7s %10s %10s %10s  %s\n", "#", kw, "input",
	    "change", "vertical", "roll", "hunting", "note");
	for (int i = 0; i < n; i++) {
		const struct td_param *p = &td_params[rows[i].id];
		char c[TD_NOUT][24];
		int star = 0;
		for (int k = 0; k < nl; k++)
			star |= levers[k] == rows[i].id;
		for (int o = 0; o < TD_NOUT; o++)
			pct_cell(c[o], sizeof(c[o]), &rows[i].cell[o]);
		char tag[16];
		if (p->item)
			snprintf(tag, sizeof(tag), "%2d", p->item);
		else
			snprintf(tag, sizeof(tag), "O%d", rows[i].id - TD_NPARAM + 1);
		/* the note after two blanks, when there is one */
		fprintf(f, "%s%c %-*s %7s %10s %10s %10s%s%s\n", tag,
		    star ? '*' : ' ', kw, p->key, rows[i].change, c[0], c[1], c[2],
		    rows[i].note[0] ? "  " : "", rows[i].note);
	}
	fprintf(f, "\n* the %d strongest levers on the hunting speed:", nl);
	for (int k = 0; k < nl; k++)
		fprintf(f, "%s %s", k ? "," : "", td_params[levers[k]].key);
	fprintf(f, "\n");
}

void
td_sens_text(FILE *f, const struct td_design *d, const struct td_sens_row *rows,
    int n, double step_pct)
{
	sens_text(f, d, rows, n, step_pct, NULL);
}

static void
td_sens_csv(FILE *f, const struct td_sens_row *rows, int n)
{
	fputs("key,change,vertical_pct,roll_pct,hunting_pct,note\n", f);
	for (int i = 0; i < n; i++) {
		fprintf(f, "%s,%s", td_params[rows[i].id].key, rows[i].change);
		for (int o = 0; o < TD_NOUT; o++) {
			char num[TD_NUM_BUF] = "";
			if (rows[i].cell[o].valid)
				td_num_format(rows[i].cell[o].pct, num);
			fprintf(f, ",%s", num);
		}
		/* notes hold ';', ':' and messages: a text cell */
		fputc(',', f);
		td_csv_text(f, rows[i].note);
		fputc('\n', f);
	}
}

static void
sens_json(FILE *f, const struct td_design *d, const struct td_sens_row *rows,
    int n, double step_pct, const struct td_origin *o)
{
	static const char *const keys[TD_NOUT] = {
		"vertical_pct", "roll_pct", "hunting_pct"
	};
	int levers[LEVERS], nl = td_sens_levers(rows, n, levers, LEVERS);

	fputs("{\"name\": ", f);
	td_json_string(f, d->name);
	fputs(", ", f);
	if (o) {
		td_origin_json(f, o, d);
		fputs(", ", f);
	}
	fputs("\"hunting_model\": ", f);
	td_hunting_model_json(f, d, NULL);
	fputs(", ", f);
	td_json_num(f, "step_pct", step_pct, 1, ",\n \"rows\": [");
	for (int i = 0; i < n; i++) {
		fprintf(f, "%s\n  {\"key\": \"%s\", \"change\": \"%s\", ",
		    i ? "," : "", td_params[rows[i].id].key, rows[i].change);
		td_json_num(f, "value", rows[i].value, 1, ", ");
		for (int k = 0; k < TD_NOUT; k++)
			td_json_num(f, keys[k], rows[i].cell[k].pct,
			    rows[i].cell[k].valid, ", ");
		fputs("\"note\": ", f);
		td_json_string(f, rows[i].note);
		fputs("}", f);
	}
	fputs("],\n \"hunting_levers\": [", f);
	for (int k = 0; k < nl; k++)
		fprintf(f, "%s\"%s\"", k ? ", " : "", td_params[levers[k]].key);
	fputs("]}\n", f);
}

/* The Markdown table of the sensitivity rows, the levers in bold. */
static void
td_sens_markdown_table(FILE *f, const struct td_sens_row *rows, int n)
{
	int levers[LEVERS], nl = td_sens_levers(rows, n, levers, LEVERS);

	fputs("| Input | Change | Vertical | Roll | Hunting | Note |\n"
	    "|---|---|---:|---:|---:|---|\n", f);
	for (int i = 0; i < n; i++) {
		int star = 0;
		char c[TD_NOUT][24];
		for (int k = 0; k < nl; k++)
			star |= levers[k] == rows[i].id;
		for (int o = 0; o < TD_NOUT; o++)
			pct_cell(c[o], sizeof(c[o]), &rows[i].cell[o]);
		fprintf(f, "| %s`%s`%s | %s | %s | %s | %s | ", star ? "**" : "",
		    td_params[rows[i].id].key, star ? "**" : "", rows[i].change,
		    c[0], c[1], c[2]);
		td_md_text(f, rows[i].note);
		fputs(" |\n", f);
	}
}

/* The sensitivity table as a Markdown report of its own. */
static void
sens_markdown(FILE *f, const struct td_design *d,
    const struct td_sens_row *rows, int n, double step_pct, const char *source)
{
	int levers[LEVERS], nl = td_sens_levers(rows, n, levers, LEVERS);

	fputs("# Sensitivity of ", f);
	td_md_text(f, d->name[0] ? d->name : "the design");
	fputs("\n\nSource: ", f);
	td_md_text(f, source);
	fputs(".\n\n", f);
	td_hunting_model_md(f, d);
	fprintf(f, "Percentage change of each result when one input is "
	    "changed by %g %%, the others held (level valves: each other "
	    "count). Bold: the %d strongest levers on the hunting speed.\n\n",
	    step_pct, nl);
	td_sens_markdown_table(f, rows, n);
}

void
td_sens_report(FILE *f, enum td_format fmt, const struct td_design *d,
    const struct td_sens_row *rows, int n, double step_pct,
    const struct td_origin *o)
{
	char src[TD_ORIGIN_MAX] = "";

	if (o)
		td_origin_text(o, d, src, sizeof(src));
	switch (fmt) {
	case TD_FMT_CSV:
		td_sens_csv(f, rows, n);
		break;
	case TD_FMT_JSON:
		sens_json(f, d, rows, n, step_pct, o);
		break;
	case TD_FMT_MARKDOWN:
		sens_markdown(f, d, rows, n, step_pct, o ? src : "not given");
		break;
	default:
		sens_text(f, d, rows, n, step_pct, o ? src : NULL);
		break;
	}
}

/* ---- Markdown design report ---- */

void
td_md_text(FILE *f, const char *s)
{
	/* a control character in a path never reaches the terminal */
	char *safe = td_safe_dup(s);
	const char *p = safe ? safe : "(out of memory)";

	/* At the start, what would make a list, a heading or a rule of a
	 * line: - + = and the . or ) after digits ("1. "). */
	if (*p == '-' || *p == '+' || *p == '=') {
		fputc('\\', f);
	} else if (*p >= '0' && *p <= '9') {
		while (*p >= '0' && *p <= '9')
			fputc(*p++, f);
		if (*p == '.' || *p == ')')
			fputc('\\', f);
	}
	/* Anywhere, what would break a table (|) or start markup: emphasis,
	 * code, links, HTML and entities (&), strikethrough (~). */
	for (; *p; p++) {
		if (strchr("|\\*_`[]<>#&~", *p))
			fputc('\\', f);
		fputc(*p, f);
	}
	free(safe);
}

void
td_report_markdown(FILE *f, const struct td_design *d, const struct td_results *r,
    const char *source)
{
	struct td_sens_row rows[TD_SENS_MAX_ROWS];
	int n = td_sens_table(d, r, 10, rows);
	char num[TD_NUM_BUF];

	fputs("# ", f);
	td_md_text(f, d->name[0] ? d->name : "Truck design");
	fputs("\n\n", f);
	if (d->description[0]) {
		td_md_text(f, d->description);
		fputs("\n\n", f);
	}
	fputs("Source: ", f);
	td_md_text(f, source);
	fputs(".\n\n## Design data\n\n", f);
	fputs("| # | Input | Key | Value | Unit |\n|---:|---|---|---:|---|\n", f);
	for (int i = 0; i < TD_NINPUT; i++) {
		const struct td_param *p = &td_params[i];
		char item[8] = "";
		if (!td_input_in_effect(d, i))
			continue;
		td_num_column(td_to_units(d->v[i], p->dim, d->units), -1,
		    TD_NUM_BUF - 1, num);
		if (p->item)
			snprintf(item, sizeof(item), "%d", p->item);
		fprintf(f, "| %s | %s%s%s | `%s` | %s | %s |\n", item, p->label,
		    td_input_derived(d, i) ? ", derived: " : "",
		    td_input_derived(d, i) ? td_input_derived_how(i) : "", p->key,
		    num, td_param_unit(i, d->units));
	}

	fputs("\n## Results\n\n| Result | Value | Limits | State |\n|---|---:|---|---|\n", f);
	fprintf(f, "| Vertical natural frequency (Hz) | %.3f | %g–%g Hz | %s |\n",
	    r->vertical_hz, d->lim[TD_L_VERTICAL_HZ_MIN],
	    d->lim[TD_L_VERTICAL_HZ_MAX], td_band_name(r->vertical_band));
	if (r->vertical_oscillates)
		fprintf(f, "| Damped vertical frequency (Hz) | %.3f | | %s, "
		    "damping ratio %.3f |\n", r->damped_vertical_hz,
		    r->vertical_zeta_assumed ? "assumed (Eq. 3)" : "Eq. 2",
		    r->vertical_zeta);
	else
		fprintf(f, "| Damped vertical frequency (Hz) | none | | no "
		    "oscillation: damping ratio %.3f, at or above critical |\n",
		    r->vertical_zeta);
	if (r->roll_status == TD_ROLL_OK)
		fprintf(f, "| Roll natural frequency (Hz) | %.3f | %g–%g Hz | %s |\n",
		    r->roll_hz, d->lim[TD_L_ROLL_HZ_MIN], d->lim[TD_L_ROLL_HZ_MAX],
		    td_band_name(r->roll_band));
	else
		fprintf(f, "| Roll natural frequency (Hz) | none | %g–%g Hz | "
		    "unstable in roll |\n", d->lim[TD_L_ROLL_HZ_MIN],
		    d->lim[TD_L_ROLL_HZ_MAX]);
	fprintf(f, "| Distance, car C.G. to roll centre (%s) | %.3f | | |\n",
	    td_dim_unit(TD_DIM_LENGTH, d->units),
	    td_to_units(r->roll_center_in, TD_DIM_LENGTH, d->units));
	if (r->hunting_status == TD_HUNT_CRITICAL) {
		const char *su = td_dim_unit(TD_DIM_SPEED, d->units);
		fprintf(f, "| Hunting speed, linear critical speed (%s) | %.3f | "
		    "above %g %s | %s |\n", su,
		    td_to_units(r->hunting_mph, TD_DIM_SPEED, d->units),
		    td_to_units(d->lim[TD_L_MAX_SPEED_MPH], TD_DIM_SPEED, d->units), su,
		    r->margin_band == TD_BAND_OK ? "ok" : "low");
		if (r->model == TD_MODEL_PRIMARY && r->rigid_status == TD_HUNT_CRITICAL)
			fprintf(f, "| With a rigid primary, the thesis's 2-DOF truck (%s) "
			    "| %.3f | | same design |\n", su,
			    td_to_units(r->rigid_hunting_mph, TD_DIM_SPEED, d->units));
		else if (r->model == TD_MODEL_PRIMARY)
			fprintf(f, "| With a rigid primary, the thesis's 2-DOF truck (%s) "
			    "| none | | stable at all speeds |\n", su);
		fprintf(f, "| Hunting margin (critical / maximum speed) | %.3f | "
		    "at least %g | %s |\n", r->hunting_margin,
		    d->lim[TD_L_REQUIRED_MARGIN], td_band_name(r->margin_band));
		fprintf(f, "| Hunting frequency at onset (Hz) | %.3f | | |\n",
		    r->onset_hz);
		fprintf(f, "| Hunting wavelength at onset (ft) | %.3f | | |\n",
		    r->wavelength_ft);
		for (int k = 0; k < td_unstable_bands(r); k++) {
			double from, to;
			int closed = td_unstable_band(r, k, &from, &to);
			if (k > 0)
				fprintf(f, "| Unstable again above (mph) | %.3f | | "
				    "unstable band |\n", from);
			if (closed)
				fprintf(f, "| Stable again above (mph) | %.3f | | unstable "
				    "band |\n", to);
		}
	} else if (r->model == TD_MODEL_PRIMARY) {
		fprintf(f, "| Hunting speed (mph) | none | above %g mph | stable at "
		    "every speed searched (to %g mph) |\n",
		    d->lim[TD_L_MAX_SPEED_MPH], r->band_top_mph);
	} else {
		fprintf(f, "| Hunting speed (mph) | none | above %g mph | stable at "
		    "all speeds |\n", d->lim[TD_L_MAX_SPEED_MPH]);
	}
	if (r->has_kinematic)
		fprintf(f, "| Kinematic wavelength, rigid truck (ft) | %.3f | | |\n",
		    r->kinematic_wavelength_ft);
	if (r->model == TD_MODEL_PRIMARY) {
		char words[256];
		td_hunting_model_words(d, words, sizeof(words));
		fputs("\nHunting model: the ", f);
		td_md_text(f, words);
		fprintf(f, " (frame and two wheelsets, 6 DOF, all 12 roots counted; "
		    "bands searched from %g to %g mph).\n", TD_PRIMARY_FLOOR_MPH,
		    r->band_top_mph);
	}

	fputs("\n## Sensitivity\n\nPercentage change of each result when one "
	    "input is changed by 10 %, the others held (level valves: each "
	    "other count). Bold: the five strongest levers on the hunting "
	    "speed.\n\n", f);
	td_sens_markdown_table(f, rows, n);

	fputs("\n## Model\n\nThe equations are those of D. K. Platner's 1976 thesis "
	    "(g = 386 in/s²): the vertical frequency of the car on four springs, "
	    "the roll frequency with the spring rates set by the number of level "
	    "valves, and the hunting speed as the linear (Hopf) critical speed of "
	    "the uncoupled two-degree-of-freedom truck model of Eq. 19–20, the "
	    "smallest positive root of its Routh–Hurwitz quartic. The model is "
	    "linear, the truck is uncoupled from the carbody, damping is "
	    "neglected in the carbody modes and the wheels are cones with no "
	    "flange contact; its hunting speed is a design figure, not a "
	    "prediction of the speed at which a real truck hunts.\n", f);
	if (r->model == TD_MODEL_PRIMARY)
		fputs("\nThis design has a primary suspension: its hunting speed is "
		    "instead the linear critical speed of the rigid-frame truck, the "
		    "frame and two wheelsets each with lateral and yaw freedom on the "
		    "primary springs (six degrees of freedom), with the thesis's creep "
		    "coefficient and secondary suspension and a fixed carbody; the "
		    "thesis's figure for the same design, the primary made rigid, is "
		    "given beside it.\n", f);
}
