#include <math.h>
#include <string.h>

#include "td_num.h"

#include "td_units.h"

static const struct {
	const char *us, *si, *what;
	double factor;
} dims[TD_NDIM] = {
	[TD_DIM_NONE] = { "", "", "a pure number", 1 },
	[TD_DIM_RATIO] = { "in/in", "mm/mm", "a ratio", 1 },
	[TD_DIM_WEIGHT] = { "lb", "kg", "a weight (or mass)", TD_LB_KG },
	[TD_DIM_LENGTH] = { "in", "mm", "a length", TD_IN_MM },
	[TD_DIM_LIN_STIFF] = { "lb/in", "N/mm", "a spring rate", TD_LBF_N / TD_IN_MM },
	[TD_DIM_ROT_STIFF] = { "in-lb/rad", "N·m/rad", "a torsional spring rate",
	    TD_LBF_N * TD_IN_MM / 1000 },
	[TD_DIM_LIN_DAMP] = { "lb-sec/in", "N·s/mm", "a damper constant",
	    TD_LBF_N / TD_IN_MM },
	[TD_DIM_ROT_DAMP] = { "in-lb-sec/rad", "N·m·s/rad",
	    "a torsional damper constant", TD_LBF_N * TD_IN_MM / 1000 },
	[TD_DIM_SPEED] = { "mph", "km/h", "a speed", 1.609344 },
	[TD_DIM_FREQ] = { "Hz", "Hz", "a frequency", 1 },
	[TD_DIM_FEET] = { "ft", "m", "a length", 0.3048 },
};

/* Spellings accepted on input, with separators already removed. */
static const struct {
	const char *name;
	enum td_dim dim;
	enum td_units u;
} spellings[] = {
	{ "lb", TD_DIM_WEIGHT, TD_UNITS_US }, { "lbs", TD_DIM_WEIGHT, TD_UNITS_US },
	{ "lbf", TD_DIM_WEIGHT, TD_UNITS_US }, { "kg", TD_DIM_WEIGHT, TD_UNITS_SI },
	{ "in", TD_DIM_LENGTH, TD_UNITS_US }, { "mm", TD_DIM_LENGTH, TD_UNITS_SI },
	{ "in/in", TD_DIM_RATIO, TD_UNITS_US }, { "mm/mm", TD_DIM_RATIO, TD_UNITS_SI },
	{ "lb/in", TD_DIM_LIN_STIFF, TD_UNITS_US },
	{ "lbf/in", TD_DIM_LIN_STIFF, TD_UNITS_US },
	{ "N/mm", TD_DIM_LIN_STIFF, TD_UNITS_SI },
	{ "inlb/rad", TD_DIM_ROT_STIFF, TD_UNITS_US },
	{ "lbin/rad", TD_DIM_ROT_STIFF, TD_UNITS_US },
	{ "inlbf/rad", TD_DIM_ROT_STIFF, TD_UNITS_US },
	{ "Nm/rad", TD_DIM_ROT_STIFF, TD_UNITS_SI },
	{ "lbsec/in", TD_DIM_LIN_DAMP, TD_UNITS_US },
	{ "lbs/in", TD_DIM_LIN_DAMP, TD_UNITS_US },
	{ "lbfs/in", TD_DIM_LIN_DAMP, TD_UNITS_US },
	{ "Ns/mm", TD_DIM_LIN_DAMP, TD_UNITS_SI },
	{ "inlbsec/rad", TD_DIM_ROT_DAMP, TD_UNITS_US },
	{ "inlbs/rad", TD_DIM_ROT_DAMP, TD_UNITS_US },
	{ "lbinsec/rad", TD_DIM_ROT_DAMP, TD_UNITS_US },
	{ "lbins/rad", TD_DIM_ROT_DAMP, TD_UNITS_US },
	{ "Nms/rad", TD_DIM_ROT_DAMP, TD_UNITS_SI },
	{ "mph", TD_DIM_SPEED, TD_UNITS_US }, { "km/h", TD_DIM_SPEED, TD_UNITS_SI },
	{ "kmh", TD_DIM_SPEED, TD_UNITS_SI }, { "Hz", TD_DIM_FREQ, TD_UNITS_US },
	{ "ft", TD_DIM_FEET, TD_UNITS_US }, { "m", TD_DIM_FEET, TD_UNITS_SI },
};

double
td_dim_factor(enum td_dim dim)
{
	return dims[dim].factor;
}

const char *
td_dim_unit(enum td_dim dim, enum td_units u)
{
	return u == TD_UNITS_SI ? dims[dim].si : dims[dim].us;
}

const char *
td_dim_what(enum td_dim dim)
{
	return dims[dim].what;
}

double
td_to_units(double us, enum td_dim dim, enum td_units u)
{
	return u == TD_UNITS_SI ? us * dims[dim].factor : us;
}

double
td_from_units(double v, enum td_dim dim, enum td_units u)
{
	return u == TD_UNITS_SI ? v / dims[dim].factor : v;
}

int
td_unit_lookup(const char *s, size_t len, enum td_dim *dim, enum td_units *u)
{
	char norm[32];
	size_t n = 0;

	for (size_t i = 0; i < len; i++) {
		unsigned char c = (unsigned char)s[i];
		if (c == ' ' || c == '\t' || c == '*' || c == '-')
			continue;
		if (c == 0xc2 && i + 1 < len && (unsigned char)s[i + 1] == 0xb7) {
			i++; /* U+00B7 MIDDLE DOT */
			continue;
		}
		if (n + 1 >= sizeof(norm))
			return -1;
		norm[n++] = (char)c;
	}
	norm[n] = '\0';
	for (size_t i = 0; i < sizeof(spellings) / sizeof(spellings[0]); i++)
		if (strcmp(spellings[i].name, norm) == 0) {
			*dim = spellings[i].dim;
			*u = spellings[i].u;
			return 0;
		}
	return -1;
}

const char *
td_units_name(enum td_units u)
{
	return u == TD_UNITS_SI ? "si" : "us";
}

int
td_units_parse(const char *s, size_t len, enum td_units *u)
{
	if (len == 2 && (memcmp(s, "si", 2) == 0 || memcmp(s, "SI", 2) == 0)) {
		*u = TD_UNITS_SI;
		return 0;
	}
	if (len == 2 && (memcmp(s, "us", 2) == 0 || memcmp(s, "US", 2) == 0)) {
		*u = TD_UNITS_US;
		return 0;
	}
	return -1;
}

int
td_format_in(double us, enum td_dim dim, enum td_units u, char *buf)
{
	double y0, y;
	size_t best = 0;
	char cand[TD_NUM_BUF];

	if (u == TD_UNITS_US || dims[dim].factor == 1) {
		td_num_format(us, buf);
		return 1;
	}
	/* The SI value nearest the exact product is within an ulp or two of
	 * y0; of the neighbours that convert back to us, take the shortest. */
	y0 = us * dims[dim].factor;
	td_num_format(y0, buf);
	y = y0;
	for (int k = 0; k < 4; k++)
		y = nextafter(y, -INFINITY);
	for (int k = -4; k <= 4; k++) {
		size_t len = td_num_format(y, cand);
		double back;
		y = nextafter(y, INFINITY);
		if (td_num_parse(cand, len, &back) != TD_NUM_OK ||
		    back / dims[dim].factor != us)
			continue;
		if (!best || len < best) {
			memcpy(buf, cand, len + 1);
			best = len;
		}
	}
	return best > 0;
}
