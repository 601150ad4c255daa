/* Units: the thesis's US customary units, in which truckdyn computes,
 * and SI, in which it can read, show and write every value.
 *
 * Conversions are exact by definition: 1 in = 25.4 mm, 1 lb = 0.45359237
 * kg (a weight becomes a mass), 1 lbf = 4.4482216152605 N, 1 mph =
 * 1.609344 km/h.  The model's g = 386 in/s^2 stays as it is, so results do
 * not depend on the units chosen. */
#ifndef TD_UNITS_H
#define TD_UNITS_H

#include <stddef.h>

enum td_units { TD_UNITS_US, TD_UNITS_SI };

enum td_dim {
	TD_DIM_NONE,      /* a count or a pure number */
	TD_DIM_RATIO,     /* in/in */
	TD_DIM_WEIGHT,    /* lb  -> kg */
	TD_DIM_LENGTH,    /* in  -> mm */
	TD_DIM_LIN_STIFF, /* lb/in -> N/mm */
	TD_DIM_ROT_STIFF, /* in-lb/rad -> N*m/rad */
	TD_DIM_LIN_DAMP,  /* lb-sec/in -> N*s/mm */
	TD_DIM_ROT_DAMP,  /* in-lb-sec/rad -> N*m*s/rad */
	TD_DIM_SPEED,     /* mph -> km/h */
	TD_DIM_FREQ,      /* Hz */
	TD_DIM_FEET,      /* ft  -> m */
	TD_NDIM
};

#define TD_LBF_N 4.4482216152605
#define TD_LB_KG 0.45359237
#define TD_IN_MM 25.4

/* SI value = US value * factor. */
double td_dim_factor(enum td_dim dim);
/* The unit's name: "lb", "N/mm", ... */
const char *td_dim_unit(enum td_dim dim, enum td_units u);
/* What the dimension is called in messages: "a weight", "a length". */
const char *td_dim_what(enum td_dim dim);

double td_to_units(double us, enum td_dim dim, enum td_units u);
double td_from_units(double v, enum td_dim dim, enum td_units u);

/* Recognises a unit suffix (blanks, '*', '-' and U+00B7 between parts
 * are ignored: N*m/rad, N·m/rad and Nm/rad are the same).  Returns 0 and
 * *dim, *u when known, else -1. */
int td_unit_lookup(const char *s, size_t len, enum td_dim *dim,
    enum td_units *u);

/* The shortest decimal text of the value us (thesis units) in units u
 * that reads back, converted, as exactly us.  buf holds 32 bytes.
 * Returns 1 when such a text exists; else writes the nearest and returns
 * 0 (a value computed in US units may fall between SI decimals). */
int td_format_in(double us, enum td_dim dim, enum td_units u, char *buf);

/* "us" or "si". */
const char *td_units_name(enum td_units u);
int td_units_parse(const char *s, size_t len, enum td_units *u);

#endif
