/* --optimize OBJECTIVE: the design study as one command.  The inputs of
 * --vary change within their bounds, the bands of [limits] and each
 * --require are the constraints (td_optimize.h); the output gives each
 * varied input old -> new, the objective old -> new, what holds the
 * optimum where it is, then the report of the optimised design, and
 * --write saves it.  No feasible design: exit 1, the constraints that
 * cannot be met and the least-violating design. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "td_error.h"
#include "td_num.h"
#include "td_optimize.h"
#include "td_paths.h"
#include "td_report.h"
#include "td_round.h"

#include "cli.h"

/* The design's name, saying what was done to it, cut at a whole UTF-8
 * character when it does not fit. */
static void
rename_design(struct td_design *d, const char *what)
{
	char name[TD_NAME_MAX];
	size_t keep, wl = strlen(what);

	keep = strlen(d->name);
	if (keep + wl + 4 >= sizeof(name)) {
		keep = sizeof(name) - wl - 4; /* what is at most 128 bytes */
		while (keep > 0 && ((unsigned char)d->name[keep] & 0xc0) == 0x80)
			keep--;
	}
	snprintf(name, sizeof(name), "%.*s%s(%s)", (int)keep, d->name,
	    keep ? " " : "", what);
	snprintf(d->name, sizeof(d->name), "%s", name);
}

/* The value of input id in the units shown: for people (text and
 * Markdown) at most six significant digits, as the optimiser rounds its
 * answer; for machines (JSON) the digits that read back exactly. */
static void
input_text(const struct td_design *shown, int id, double v, char *buf)
{
	td_round_format(td_to_units(v, td_params[id].dim, shown->units), 6, buf);
}

static void
input_exact(const struct td_design *shown, int id, double v, char *buf)
{
	td_format_in(v, td_params[id].dim, shown->units, buf);
}

/* The objective's name, and its value before and after, as reports show
 * them; each buffer holds OBJ_TEXT bytes. */
#define OBJ_TEXT 96
static void
objective_texts(const struct td_opt_problem *p, const struct td_opt_result *res,
    enum td_units u, char *obj, char *from, char *to)
{
	td_opt_objective_text(&p->obj, u, obj, OBJ_TEXT);
	td_opt_value_report(&p->obj, res->obj_old, u, from, OBJ_TEXT);
	td_opt_value_report(&p->obj, res->obj_new, u, to, OBJ_TEXT);
}

/* Each varied input old -> new, the objective, and what holds it. */
static void
print_text(const struct td_opt_problem *p, const struct td_opt_result *res,
    const struct td_design *shown)
{
	enum td_units u = shown->units;
	char obj[OBJ_TEXT], from[OBJ_TEXT], to[OBJ_TEXT];

	objective_texts(p, res, u, obj, from, to);
	if (res->status == TD_OPT_OK && res->ncases) {
		char a[TD_OPT_TEXT], b[TD_OPT_TEXT];
		td_opt_case_text(shown, res->case_old, a, sizeof(a));
		td_opt_case_text(&res->design, res->case_new, b, sizeof(b));
		printf("Optimum of %s over %ld load cases, the worst of them: %s "
		    "(%s) -> %s (%s)\n\n", obj, res->ncases, from, a, to, b);
	} else if (res->status == TD_OPT_OK) {
		printf("Optimum of %s: %s -> %s\n\n", obj, from, to);
	} else {
		printf("No design within the bounds meets every constraint:\n");
		for (int i = 0; i < res->nunmet; i++)
			printf("  %s\n", res->unmet[i].text);
		if (res->ncases)
			printf("\nThe least-violating design within the bounds (%s, the "
			    "worst of %ld load cases: %s -> %s):\n\n", obj, res->ncases,
			    from, to);
		else
			printf("\nThe least-violating design within the bounds (%s: %s "
			    "-> %s):\n\n", obj, from, to);
	}
	for (int i = 0; i < res->nchange; i++) {
		const struct td_opt_change *c = &res->change[i];
		char a[TD_NUM_BUF], b[TD_NUM_BUF], pct[32] = "";
		input_text(shown, c->id, c->old_value, a);
		input_text(shown, c->id, c->new_value, b);
		const char *note = td_opt_change_note(c);
		if (c->new_value == c->old_value)
			snprintf(pct, sizeof(pct), "unchanged");
		else if (c->old_value != 0)
			snprintf(pct, sizeof(pct), "%+.2f%%", 100 *
			    (c->new_value - c->old_value) / c->old_value);
		printf("  %-24s %10s -> %s %s%s%s%s%s%s\n", td_params[c->id].key, a,
		    b, td_param_unit(c->id, u), pct[0] || note ? " (" : "", pct,
		    pct[0] && note ? ": " : "", note ? note : "",
		    pct[0] || note ? ")" : "");
	}
	if (res->status == TD_OPT_OK) {
		printf("\nWhat holds the optimum there:\n");
		if (res->nactive == 0)
			printf("  nothing: no bound and no constraint is reached\n");
		for (int i = 0; i < res->nactive; i++)
			printf("  %s\n", res->active[i].text);
		if (res->ncases)
			printf("\nEvery constraint holds in each of the %ld load cases "
			    "([cases]).\n", res->ncases);
	}
	printf("\n");
}

/* The "optimize" member of the JSON report, into buf. */
static void
json_extra(FILE *f, const struct td_opt_problem *p,
    const struct td_opt_result *res, const struct td_design *shown)
{
	const struct td_opt_objective *o = &p->obj;
	enum td_units u = shown->units;
	const char *name = o->kind == TD_OPT_INPUT ? td_params[o->id].key :
	    td_rfield_name(o->id, u);
	enum td_dim dim = o->kind == TD_OPT_INPUT ? td_params[o->id].dim :
	    td_rfields[o->id].dim;
	char num[TD_NUM_BUF];

	fprintf(f, "\"optimize\": {\"status\": \"%s\", \"objective\": ",
	    res->status == TD_OPT_OK ? "optimal" : "infeasible");
	td_json_string(f, name);
	fprintf(f, ", \"sense\": \"%s\", ", o->sense == TD_OPT_MAX ? "max" :
	    "min");
	td_json_num(f, "old_value", td_to_units(res->obj_old.v, dim, u),
	    res->obj_old.kind == TD_OPT_NUMBER, ", ");
	td_json_num(f, "value", td_to_units(res->obj_new.v, dim, u),
	    res->obj_new.kind == TD_OPT_NUMBER, ",\n  \"inputs\": {");
	for (int i = 0; i < res->nchange; i++) {
		input_exact(shown, res->change[i].id, res->change[i].new_value, num);
		fprintf(f, "%s\"%s\": %s", i ? ", " : "",
		    td_params[res->change[i].id].key, num);
	}
	fputs("},\n  \"active\": [", f);
	for (int i = 0; i < res->nactive; i++) {
		fputs(i ? ", " : "", f);
		td_json_string(f, res->active[i].text);
	}
	fputs("], \"unmet\": [", f);
	for (int i = 0; i < res->nunmet; i++) {
		fputs(i ? ", " : "", f);
		td_json_string(f, res->unmet[i].text);
	}
	/* what each input affects, and why an input the objective does not
	 * decide has its value */
	fputs("],\n  \"effects\": {", f);
	for (int i = 0; i < res->nchange; i++) {
		const struct td_opt_change *c = &res->change[i];
		fprintf(f, "%s\"%s\": \"%s\"", i ? ", " : "", td_params[c->id].key,
		    c->effect == TD_OPT_E_OBJECTIVE ? "objective" :
		    c->effect == TD_OPT_E_CONSTRAINTS ? "constraints" : "none");
	}
	fputs("}, \"notes\": {", f);
	for (int i = 0, n = 0; i < res->nchange; i++) {
		const char *note = td_opt_change_note(&res->change[i]);
		if (!note)
			continue;
		fprintf(f, "%s\"%s\": ", n++ ? ", " : "",
		    td_params[res->change[i].id].key);
		td_json_string(f, note);
	}
	/* the load cases: every constraint in each, the objective the
	 * worst case's (1-based; null without cases) */
	fprintf(f, "},\n  \"cases\": %ld, \"worst_case_old\": ", res->ncases);
	if (res->case_old >= 0)
		fprintf(f, "%ld", res->case_old + 1);
	else
		fputs("null", f);
	fputs(", \"worst_case\": ", f);
	if (res->case_new >= 0)
		fprintf(f, "%ld", res->case_new + 1);
	else
		fputs("null", f);
	fputs("}", f);
}

static void
print_markdown(const struct td_opt_problem *p, const struct td_opt_result *res,
    const struct td_design *shown)
{
	enum td_units u = shown->units;
	char obj[OBJ_TEXT], from[OBJ_TEXT], to[OBJ_TEXT];

	objective_texts(p, res, u, obj, from, to);
	printf("\n## Optimisation\n\n");
	if (res->status == TD_OPT_OK && res->ncases) {
		char a[TD_OPT_TEXT], b[TD_OPT_TEXT];
		td_opt_case_text(shown, res->case_old, a, sizeof(a));
		td_opt_case_text(&res->design, res->case_new, b, sizeof(b));
		printf("The optimum of `%s` over %ld load cases, the worst of them: "
		    "%s (%s) → %s (%s); every constraint holds in each case.\n\n",
		    obj, res->ncases, from, a, to, b);
	} else if (res->status == TD_OPT_OK)
		printf("The optimum of `%s`: %s → %s.\n\n", obj, from, to);
	else
		printf("No design within the bounds meets every constraint; this "
		    "is the least-violating one (`%s`: %s → %s).\n\n", obj, from, to);
	printf("| Input | Old | New | Unit |\n|---|---:|---:|---|\n");
	for (int i = 0; i < res->nchange; i++) {
		const struct td_opt_change *c = &res->change[i];
		char a[TD_NUM_BUF], b[TD_NUM_BUF];
		input_text(shown, c->id, c->old_value, a);
		input_text(shown, c->id, c->new_value, b);
		printf("| `%s` | %s | %s | %s |\n", td_params[c->id].key, a, b,
		    td_param_unit(c->id, u));
	}
	for (int i = 0, n = 0; i < res->nchange; i++) {
		const char *note = td_opt_change_note(&res->change[i]);
		if (note)
			printf("%s- `%s`: %s\n", n++ ? "" : "\n",
			    td_params[res->change[i].id].key, note);
	}
	printf("\n%s\n\n", res->status == TD_OPT_OK ?
	    "What holds the optimum there:" : "The constraints that cannot be met:");
	if (res->status == TD_OPT_OK && res->nactive == 0)
		printf("- nothing: no bound and no constraint is reached\n");
	for (int i = 0; i < res->nactive + res->nunmet; i++) {
		fputs("- ", stdout);
		td_md_text(stdout, i < res->nactive ? res->active[i].text :
		    res->unmet[i - res->nactive].text);
		fputc('\n', stdout);
	}
}

static int
run_optimize(const struct options *o)
{
	static struct td_opt_problem p;
	static struct td_opt_result res;
	struct td_design d;
	char source[TD_PATH_MAX], obj[96];
	enum td_units file_units;
	enum td_opt_status st;
	int rc;

	cli_opt_problem(o, o->arg, &p);
	cli_load_design(o, &d, source, sizeof(source));
	/* --case lines join the preset's cases, which the optimum holds */
	cli_apply_cases(o, &d);
	file_units = d.units;
	cli_show_units(o, &d);
	st = td_optimize(&d, &p, NULL, d.units, &res);
	if (st == TD_OPT_INVALID) {
		fprintf(stderr, "%s: --optimize: %s\n", cli_progname, res.msg);
		return TD_ST_DATA;
	}
	td_opt_objective_text(&p.obj, d.units, obj, sizeof(obj));
	res.design.units = d.units;
	if (st == TD_OPT_OK) {
		char what[128];
		snprintf(what, sizeof(what), "optimised: %s", obj);
		rename_design(&res.design, what);
	} else {
		rename_design(&res.design, "least-violating design");
	}
	switch (o->format) {
	case TD_FMT_JSON: {
		char *extra = NULL;
		size_t len = 0;
		FILE *f = open_memstream(&extra, &len);
		if (!f) {
			fprintf(stderr, "%s: out of memory\n", cli_progname);
			return TD_ST_INTERNAL;
		}
		json_extra(f, &p, &res, &d);
		fclose(f);
		td_report_json(stdout, &res.design, &res.results, extra);
		free(extra);
		break;
	}
	case TD_FMT_CSV: {
		char row[TD_CSV_ROW_MAX];
		size_t len = td_csv_row(row, &res.design, &res.results, NULL);
		td_csv_header(stdout, &res.design);
		fwrite(row, 1, len, stdout);
		break;
	}
	case TD_FMT_MARKDOWN:
		td_report_markdown(stdout, &res.design, &res.results, source);
		print_markdown(&p, &res, &d);
		break;
	default:
		print_text(&p, &res, &d);
		td_report_text(stdout, &res.design, &res.results, source);
		break;
	}
	rc = cli_finish_output();
	if (st != TD_OPT_OK) {
		fprintf(stderr, "%s: --optimize %s: %s\n", cli_progname, obj,
		    res.msg);
		return rc ? rc : TD_ST_FAIL;
	}
	return rc ? rc : cli_write_design(o, &res.design, file_units);
}

static void
check_optimize(const struct options *o)
{
	size_t len = strcspn(o->arg, "=");
	int id = td_input_findn(o->arg, len), varied = 0;

	if (o->nvaries == 0)
		cli_usage_error("--optimize %s needs at least one --vary KEY=LO:HI",
		    o->arg);
	/* an optional input as the objective exists only when it is varied */
	for (int i = 0; id >= TD_NPARAM && i < o->nvaries; i++)
		varied |= strncmp(o->varies[i], o->arg, len) == 0 &&
		    o->varies[i][len] == '=';
	if (id >= TD_NPARAM && !td_opt_can_vary(id))
		cli_usage_error("--optimize %s: %s is a side-bearer input, which "
		    "the optimiser does not vary; optimise yaw_spring_rate or "
		    "yaw_damping (Eq. 21-22) instead", o->arg, td_params[id].key);
	if (id >= TD_NPARAM && !varied)
		cli_usage_error("--optimize %s: %s is an optional input: vary it "
		    "(--vary %s=LO:HI) to optimise it", o->arg, td_params[id].key,
		    td_params[id].key);
}

const struct cli_mode cmd_optimize = {
	.name = "optimize",
	.arg = "OBJECTIVE",
	.takes = CLI_DESIGN | CLI_OPT(CLI_O_FORMAT) | CLI_OPT(CLI_O_WRITE) |
	    CLI_OPT(CLI_O_FORCE) |
	    CLI_OPT(CLI_O_VARY) | CLI_OPT(CLI_O_REQUIRE) |
	    CLI_OPT(CLI_O_NO_BANDS) | CLI_OPT(CLI_O_CASE),
	.formats = CLI_FMT_TEXT_CSV_JSON | CLI_FMT(TD_FMT_MARKDOWN),
	.presets = 1,
	.usage = "--optimize OBJECTIVE --vary KEY=LO:HI... [PRESET]",
	.help = "the best design within the bounds: OBJECTIVE\n"
	    "(a result or an input) as large (=max) or as\n"
	    "small (=min) as the bands and --require allow",
	.check = check_optimize,
	.run = run_optimize,
};
