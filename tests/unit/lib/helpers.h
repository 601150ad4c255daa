/* What the library tests share: one pseudo-random sequence for the whole
 * program (xorshift) and random designs drawn from it. */
#ifndef TD_TEST_HELPERS_H
#define TD_TEST_HELPERS_H

#include <stdint.h>

#include "td_params.h"

extern uint64_t rng;

double uniform(void);
/* A design with every input scaled at random by x0.5 to x2. */
void random_design(struct td_design *d);

#endif
