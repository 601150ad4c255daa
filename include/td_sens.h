/* Sensitivity of the outputs to each input (the thesis's Table 2). */
#ifndef TD_SENS_H
#define TD_SENS_H

#include "td_physics.h"

enum td_output { TD_OUT_VERTICAL, TD_OUT_ROLL, TD_OUT_HUNTING, TD_NOUT };

/* The value of an output; returns 0 when it does not exist (roll
 * unstable, no critical speed). */
int td_output_value(const struct td_results *r, int out, double *v);

struct td_sens_cell {
	int valid;       /* pct is meaningful */
	double pct;      /* percent change from the base design */
	const char *why; /* when not valid: why the output does not exist */
};

/* Percent change of each output when input id is set to value, all other
 * inputs held.  Returns 0, or -1 when the changed design is not valid
 * (msg says why). */
int td_sensitivity_at(const struct td_design *base,
    const struct td_results *rb, int id, double value,
    struct td_sens_cell cells[TD_NOUT], char *msg, size_t size);

#endif
