/* Reports of the design tools: the sensitivity table, the comparison of
 * two designs and the Markdown design report. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "td_num.h"
#include "td_physics.h"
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

void
td_sens_text(FILE *f, const struct td_design *d, const struct td_sens_row *rows,
    int n, double step_pct)
{
	int levers[LEVERS], nl = td_sens_levers(rows, n, levers, LEVERS);

	fprintf(f, "Sensitivity of %s: each input changed by %g %%, the others "
	    "held\n(level valves: each other count)\n\n",
	    d->name[0] ? d->name : "the design", step_pct);
	fprintf(f, "%-3s %-24s %7s %10s %10s %10s  %s\n", "#", "input", "change",
	    "vertical", "roll", "hunting", "note");
	for (int i = 0; i < n; i++) {
		const struct td_param *p = &td_params[rows[i].id];
		char c[TD_NOUT][24];
		int star = 0;
		for (int k = 0; k < nl; k++)
			star |= levers[k] == rows[i].id;
		for (int o = 0; o < TD_NOUT; o++)
			pct_cell(c[o], sizeof(c[o]), &rows[i].cell[o]);
		fprintf(f, "%2d%c %-24s %7s %10s %10s %10s  %s\n", p->item,
		    star ? '*' : ' ', p->key, rows[i].change, c[0], c[1], c[2],
		    rows[i].note);
	}
	fprintf(f, "\n* the %d strongest levers on the hunting speed:", nl);
	for (int k = 0; k < nl; k++)
		fprintf(f, "%s %s", k ? "," : "", td_params[levers[k]].key);
	fprintf(f, "\n");
}

void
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
		/* notes hold ';' and ':' but never '"' or ',' except in
		 * messages: quote them always */
		fputs(",\"", f);
		for (const char *s = rows[i].note; *s; s++) {
			if (*s == '"')
				fputc('"', f);
			fputc(*s, f);
		}
		fputs("\"\n", f);
	}
}

void
td_sens_json(FILE *f, const struct td_design *d, const struct td_sens_row *rows,
    int n, double step_pct)
{
	static const char *const keys[TD_NOUT] = {
		"vertical_pct", "roll_pct", "hunting_pct"
	};
	int levers[LEVERS], nl = td_sens_levers(rows, n, levers, LEVERS);

	fputs("{\"name\": ", f);
	td_json_string(f, d->name);
	fputs(", ", f);
	td_json_num(f, "step_pct", step_pct, 1, ",\n \"rows\": [");
	for (int i = 0; i < n; i++) {
		fprintf(f, "%s\n  {\"key\": \"%s\", \"change\": \"%s\", ",
		    i ? "," : "", td_params[rows[i].id].key, rows[i].change);
		td_json_num(f, "value", rows[i].value, 1, ", ");
		for (int o = 0; o < TD_NOUT; o++)
			td_json_num(f, keys[o], rows[i].cell[o].pct,
			    rows[i].cell[o].valid, ", ");
		fputs("\"note\": ", f);
		td_json_string(f, rows[i].note);
		fputs("}", f);
	}
	fputs("],\n \"hunting_levers\": [", f);
	for (int k = 0; k < nl; k++)
		fprintf(f, "%s\"%s\"", k ? ", " : "", td_params[levers[k]].key);
	fputs("]}\n", f);
}

/* ---- comparison ---- */

static double
pct_change(double a, double b)
{
	return a != 0 ? 100.0 * (b - a) / fabs(a) : NAN;
}

/* A result's band or status word for the comparison. */
static const char *
field_state(const struct td_results *r, int field)
{
	switch (field) {
	case TD_RF_VERTICAL_HZ:
		return td_band_name(r->vertical_band);
	case TD_RF_ROLL_HZ:
		return td_band_name(r->roll_band);
	case TD_RF_HUNTING_MPH:
		return td_hunt_status_name(r->hunting_status);
	case TD_RF_HUNTING_MARGIN:
		return td_band_name(r->margin_band);
	default:
		return "";
	}
}

static void
num_or(char *buf, double v, int exists, const char *none)
{
	if (exists)
		td_num_format(v, buf);
	else
		snprintf(buf, TD_NUM_BUF, "%s", none);
}

void
td_compare_report(FILE *f, enum td_format fmt, const struct td_design *a,
    const char *src_a, const struct td_design *b, const char *src_b)
{
	struct td_results ra, rb;
	enum td_units u = a->units;
	int first = 1, ndiff = 0;

	td_compute(a, &ra);
	td_compute(b, &rb);
	if (fmt == TD_FMT_JSON) {
		fprintf(f, "{\"units\": \"%s\",\n \"a\": {\"name\": ",
		    td_units_name(u));
		td_json_string(f, a->name);
		fputs(", \"source\": ", f);
		td_json_string(f, src_a);
		fputs("},\n \"b\": {\"name\": ", f);
		td_json_string(f, b->name);
		fputs(", \"source\": ", f);
		td_json_string(f, src_b);
		fputs("},\n \"inputs\": [", f);
	} else if (fmt == TD_FMT_CSV) {
		fputs("kind,key,a,b,delta,pct,a_state,b_state\n", f);
	} else {
		fprintf(f, "A: %s (%s)\nB: %s (%s)\n\nInputs that differ%29s%16s%10s\n",
		    a->name[0] ? a->name : "unnamed", src_a,
		    b->name[0] ? b->name : "unnamed", src_b, "A", "B", "change");
	}

	for (int pass = 0; pass < 2; pass++) {
		int count = pass ? TD_NLIMIT : TD_NPARAM;
		for (int i = 0; i < count; i++) {
			enum td_dim dim = pass ? td_limits[i].dim : td_params[i].dim;
			double va = td_to_units(pass ? a->lim[i] : a->v[i], dim, u);
			double vb = td_to_units(pass ? b->lim[i] : b->v[i], dim, u);
			const char *key = pass ? td_limit_name(i, u) : td_params[i].key;
			const char *unit = pass ? (u == TD_UNITS_SI ? td_limits[i].si_unit :
			    td_limits[i].unit) : td_param_unit(i, u);
			char na[TD_NUM_BUF], nb[TD_NUM_BUF], nd[TD_NUM_BUF];
			double pc = pct_change(va, vb);
			if (va == vb)
				continue;
			ndiff++;
			td_num_format(va, na);
			td_num_format(vb, nb);
			td_num_format(vb - va, nd);
			if (fmt == TD_FMT_JSON) {
				fprintf(f, "%s\n  {\"key\": \"%s\", ", first ? "" : ",", key);
				td_json_num(f, "a", va, 1, ", ");
				td_json_num(f, "b", vb, 1, ", ");
				td_json_num(f, "delta", vb - va, 1, ", ");
				td_json_num(f, "pct", pc, !isnan(pc), "}");
			} else if (fmt == TD_FMT_CSV) {
				fprintf(f, "%s,%s,%s,%s,%s,", pass ? "limit" : "input",
				    key, na, nb, nd);
				if (!isnan(pc)) {
					char np[TD_NUM_BUF];
					td_num_format(pc, np);
					fputs(np, f);
				}
				fputs(",,\n", f);
			} else {
				char pcs[24] = "";
				if (!isnan(pc))
					snprintf(pcs, sizeof(pcs), "%+.2f%%", pc);
				fprintf(f, "  %-28s %14s -> %-14s %10s  %s\n", key, na, nb,
				    pcs, unit);
			}
			first = 0;
		}
	}
	if (fmt == TD_FMT_TEXT && ndiff == 0)
		fputs("  (none: the inputs and limits are the same)\n", f);

	if (fmt == TD_FMT_JSON)
		fputs("],\n \"results\": [", f);
	else if (fmt == TD_FMT_TEXT)
		fprintf(f, "\nResults%38s%14s%12s%10s  state A -> B\n", "A", "B",
		    "change", "%");
	first = 1;
	for (int i = 0; i < TD_NRFIELD; i++) {
		const char *ta, *tb;
		double va, vb;
		int ka = td_result_field_in(&ra, i, u, &va, &ta);
		int kb = td_result_field_in(&rb, i, u, &vb, &tb);
		const char *fname = td_rfield_name(i, u);
		int both = ka == 1 && kb == 1;
		double pc = both ? pct_change(va, vb) : NAN;
		char na[TD_NUM_BUF], nb[TD_NUM_BUF];
		if (td_rfields[i].is_text)
			continue;
		if (fmt == TD_FMT_JSON) {
			fprintf(f, "%s\n  {\"name\": \"%s\", ", first ? "" : ",", fname);
			td_json_num(f, "a", va, ka == 1, ", ");
			td_json_num(f, "b", vb, kb == 1, ", ");
			td_json_num(f, "delta", vb - va, both, ", ");
			td_json_num(f, "pct", pc, both && !isnan(pc), ", ");
			fprintf(f, "\"a_state\": \"%s\", \"b_state\": \"%s\"}",
			    field_state(&ra, i), field_state(&rb, i));
		} else if (fmt == TD_FMT_CSV) {
			num_or(na, va, ka == 1, "");
			num_or(nb, vb, kb == 1, "");
			fprintf(f, "result,%s,%s,%s,", fname, na, nb);
			if (both) {
				char nd[TD_NUM_BUF];
				td_num_format(vb - va, nd);
				fputs(nd, f);
			}
			fputc(',', f);
			if (both && !isnan(pc)) {
				char np[TD_NUM_BUF];
				td_num_format(pc, np);
				fputs(np, f);
			}
			fprintf(f, ",%s,%s\n", field_state(&ra, i), field_state(&rb, i));
		} else {
			char sa[24], sb[24], sd[24] = "", sp[24] = "", lab[64];
			if (ka == 1)
				snprintf(sa, sizeof(sa), "%.3f", va);
			else
				snprintf(sa, sizeof(sa), "none");
			if (kb == 1)
				snprintf(sb, sizeof(sb), "%.3f", vb);
			else
				snprintf(sb, sizeof(sb), "none");
			if (both) {
				snprintf(sd, sizeof(sd), "%+.3f", vb - va);
				if (!isnan(pc))
					snprintf(sp, sizeof(sp), "%+.2f%%", pc);
			}
			snprintf(lab, sizeof(lab), "%s%s%s%s", fname,
			    td_rfield_unit(i, u)[0] ? " (" : "", td_rfield_unit(i, u),
			    td_rfield_unit(i, u)[0] ? ")" : "");
			fprintf(f, "  %-32s %11s %13s %11s %10s  %s%s%s\n", lab, sa, sb,
			    sd, sp, field_state(&ra, i),
			    field_state(&ra, i)[0] ? " -> " : "", field_state(&rb, i));
		}
		first = 0;
	}
	if (fmt == TD_FMT_JSON)
		fputs("]}\n", f);
}

/* ---- Markdown design report ---- */

static void
md_text(FILE *f, const char *s)
{
	/* keep a name from breaking a table or starting markup */
	for (; *s; s++) {
		if (strchr("|\\*_`[]<>#", *s))
			fputc('\\', f);
		fputc(*s, f);
	}
}

void
td_report_markdown(FILE *f, const struct td_design *d, const struct td_results *r,
    const char *source)
{
	struct td_sens_row rows[TD_SENS_MAX_ROWS];
	int n = td_sens_table(d, r, 10, rows);
	int levers[LEVERS], nl = td_sens_levers(rows, n, levers, LEVERS);
	char num[TD_NUM_BUF];

	fputs("# ", f);
	md_text(f, d->name[0] ? d->name : "Truck design");
	fputs("\n\n", f);
	if (d->description[0]) {
		md_text(f, d->description);
		fputs("\n\n", f);
	}
	fputs("Source: ", f);
	md_text(f, source);
	fputs(".\n\n## Design data\n\n", f);
	fputs("| # | Input | Key | Value | Unit |\n|---:|---|---|---:|---|\n", f);
	for (int i = 0; i < TD_NINPUT; i++) {
		const struct td_param *p = &td_params[i];
		char item[8] = "";
		if (!td_input_in_effect(d, i))
			continue;
		if (d->units == TD_UNITS_US || td_dim_factor(p->dim) == 1)
			td_num_format(d->v[i], num);
		else
			snprintf(num, sizeof(num), "%.7g",
			    td_to_units(d->v[i], p->dim, d->units));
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
	} else {
		fprintf(f, "| Hunting speed (mph) | none | above %g mph | stable at "
		    "all speeds |\n", d->lim[TD_L_MAX_SPEED_MPH]);
	}
	if (r->has_kinematic)
		fprintf(f, "| Kinematic wavelength, rigid truck (ft) | %.3f | | |\n",
		    r->kinematic_wavelength_ft);

	fputs("\n## Sensitivity\n\nPercentage change of each result when one "
	    "input is changed by 10 %, the others held (level valves: each "
	    "other count). Bold: the five strongest levers on the hunting "
	    "speed.\n\n| Input | Change | Vertical | Roll | Hunting | Note |\n"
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
		md_text(f, rows[i].note);
		fputs(" |\n", f);
	}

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
}
