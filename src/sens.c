#include <stddef.h>

#include "td_sens.h"

int
td_output_value(const struct td_results *r, int out, double *v)
{
	switch (out) {
	case TD_OUT_VERTICAL:
		*v = r->vertical_hz;
		return 1;
	case TD_OUT_ROLL:
		*v = r->roll_hz;
		return r->roll_status == TD_ROLL_OK;
	default:
		*v = r->hunting_mph;
		return r->hunting_status == TD_HUNT_CRITICAL;
	}
}

static const char *
missing_why(int out)
{
	return out == TD_OUT_ROLL ? "unstable in roll" :
	    out == TD_OUT_HUNTING ? "stable at all speeds" : "no value";
}

int
td_sensitivity_at(const struct td_design *base, const struct td_results *rb,
    int id, double value, struct td_sens_cell cells[TD_NOUT], char *msg,
    size_t size)
{
	struct td_design d = *base;
	struct td_results r;

	d.v[id] = value;
	if (td_param_check(id, value, msg, size) != 0 ||
	    td_design_check(&d, msg, size) != 0)
		return -1;
	td_compute(&d, &r);
	for (int o = 0; o < TD_NOUT; o++) {
		double v0, v1;
		int h0 = td_output_value(rb, o, &v0);
		int h1 = td_output_value(&r, o, &v1);
		cells[o].valid = h0 && h1 && v0 != 0;
		cells[o].pct = cells[o].valid ? 100.0 * (v1 - v0) / v0 : 0;
		cells[o].why = cells[o].valid ? NULL :
		    missing_why(o);
		if (!h0 && h1)
			cells[o].why = o == TD_OUT_ROLL ?
			    "base design unstable in roll" :
			    "base design stable at all speeds";
	}
	return 0;
}
