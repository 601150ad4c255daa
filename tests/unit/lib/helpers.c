/* The library tests' pseudo-random sequence and random designs. */
#include <math.h>
#include <stdint.h>

#include "td_physics.h"

#include "helpers.h"

uint64_t rng = 88172645463325252ULL;

double
uniform(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}

/* A design with every input scaled at random by x0.5 to x2. */
void
random_design(struct td_design *d)
{
	td_design_default(d);
	for (int p = 0; p < TD_NPARAM; p++)
		d->v[p] *= exp(log(2.0) * (2 * uniform() - 1));
	d->v[TD_P_LEVEL_VALVES] = 2 + (int)(uniform() * 3) % 3;
	if (!(d->v[TD_P_UNSPRUNG_WEIGHT] < d->v[TD_P_TRUCK_WEIGHT]))
		d->v[TD_P_UNSPRUNG_WEIGHT] = d->v[TD_P_TRUCK_WEIGHT] / 3;
}
