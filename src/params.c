#include <math.h>
#include <stdio.h>
#include <string.h>

#include "td_num.h"
#include "td_params.h"

const struct td_param td_params[TD_NPARAM] = {
#define TD_X_ROW(id, item_, key_, label_, sym, unit_, def_, kind_, lo, hi) \
	[TD_P_##id] = { .key = key_, .label = label_, .symbol = sym, .unit = unit_, \
	    .item = item_, .kind = kind_, .def = def_, .min = lo, .max = hi },
	TD_PARAMS(TD_X_ROW)
#undef TD_X_ROW
};

const struct td_limit td_limits[TD_NLIMIT] = {
#define TD_X_ROW(id, key_, label_, unit_, def_, lo, hi) \
	[TD_L_##id] = { .key = key_, .label = label_, .unit = unit_, \
	    .def = def_, .min = lo, .max = hi },
	TD_LIMITS(TD_X_ROW)
#undef TD_X_ROW
};

void
td_design_default(struct td_design *d)
{
	memset(d, 0, sizeof(*d));
	for (int i = 0; i < TD_NPARAM; i++)
		d->v[i] = td_params[i].def;
	for (int i = 0; i < TD_NLIMIT; i++)
		d->lim[i] = td_limits[i].def;
	snprintf(d->name, sizeof(d->name), "Table 1 lightweight truck");
	snprintf(d->description, sizeof(d->description),
	    "Typical lightweight transit truck: Table 1 of Platner (1976), the thesis's reference design");
}

int
td_param_findn(const char *key, size_t len)
{
	for (int i = 0; i < TD_NPARAM; i++)
		if (strlen(td_params[i].key) == len &&
		    memcmp(td_params[i].key, key, len) == 0)
			return i;
	return -1;
}

int
td_limit_findn(const char *key, size_t len)
{
	for (int i = 0; i < TD_NLIMIT; i++)
		if (strlen(td_limits[i].key) == len &&
		    memcmp(td_limits[i].key, key, len) == 0)
			return i;
	return -1;
}

int
td_limits_default(const struct td_design *d)
{
	for (int i = 0; i < TD_NLIMIT; i++)
		if (d->lim[i] != td_limits[i].def)
			return 0;
	return 1;
}

int
td_limit_check(int id, double value, char *msg, size_t size)
{
	const struct td_limit *l = &td_limits[id];
	char given[TD_NUM_BUF], hi[TD_NUM_BUF];

	if (isfinite(value) && value > l->min && value <= l->max)
		return 0;
	td_num_format(value, given);
	td_num_format(l->max, hi);
	snprintf(msg, size, "%s = %s is out of range; allowed: greater than 0, "
	    "up to %s %s", l->key, given, hi, l->unit);
	return -1;
}

int
td_limit_parse(int id, const char *text, size_t len, double *out, char *msg,
    size_t size)
{
	enum td_num_status st = td_num_parse(text, len, out);

	if (st != TD_NUM_OK) {
		snprintf(msg, size, "%s = '%.*s': %s; allowed: greater than 0",
		    td_limits[id].key, (int)(len < 40 ? len : 40), text,
		    td_num_strerror(st));
		return -1;
	}
	return td_limit_check(id, *out, msg, size);
}

int
td_param_find(const char *key)
{
	return td_param_findn(key, strlen(key));
}

/* Levenshtein distance, capped: keys are short. */
static size_t
edit_distance(const char *a, const char *b)
{
	size_t la = strlen(a), lb = strlen(b);
	size_t row[64];

	if (la > 63 || lb > 63)
		return (size_t)-1;
	for (size_t j = 0; j <= lb; j++)
		row[j] = j;
	for (size_t i = 1; i <= la; i++) {
		size_t diag = row[0];
		row[0] = i;
		for (size_t j = 1; j <= lb; j++) {
			size_t up = row[j];
			size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
			size_t best = diag + cost;
			if (row[j] + 1 < best)
				best = row[j] + 1;
			if (row[j - 1] + 1 < best)
				best = row[j - 1] + 1;
			row[j] = best;
			diag = up;
		}
	}
	return row[lb];
}

const char *
td_param_suggest(const char *key)
{
	const char *best = NULL;
	size_t best_d = (size_t)-1;
	size_t len = strlen(key);

	for (int i = 0; i < TD_NPARAM; i++) {
		const char *k = td_params[i].key;
		size_t d = edit_distance(key, k);
		/* A prefix of a key ("lateral_spring") is a good guess too. */
		if (len >= 3 && strncmp(k, key, len) == 0)
			d = d < 2 ? d : 2;
		if (d < best_d) {
			best_d = d;
			best = k;
		}
	}
	/* Suggest only when at most about a third of the key differs. */
	if (best && best_d <= 2 + len / 3)
		return best;
	return NULL;
}

/* Range limits are round numbers: 1e12 reads better than 13 digits. */
static void
format_limit(double x, char *buf)
{
	if (x >= 1e6 && x == pow(10, round(log10(x))))
		snprintf(buf, TD_NUM_BUF, "1e%d", (int)round(log10(x)));
	else
		td_num_format(x, buf);
}

void
td_param_range(int id, char *buf, size_t size)
{
	const struct td_param *p = &td_params[id];
	char hi[TD_NUM_BUF];

	format_limit(p->max, hi);
	switch (p->kind) {
	case TD_INT:
		snprintf(buf, size, "%g, %g or %g", p->min, p->min + 1, p->max);
		break;
	case TD_GE0:
		snprintf(buf, size, "0 to %s %s", hi, p->unit);
		break;
	default:
		snprintf(buf, size, "greater than 0, up to %s %s", hi, p->unit);
		break;
	}
}

int
td_param_check(int id, double value, char *msg, size_t size)
{
	const struct td_param *p = &td_params[id];
	char range[128], given[TD_NUM_BUF];
	int ok;

	if (!isfinite(value)) {
		ok = 0;
	} else {
		switch (p->kind) {
		case TD_INT:
			ok = value >= p->min && value <= p->max &&
			    value == floor(value);
			break;
		case TD_GE0:
			ok = value >= 0 && value <= p->max;
			break;
		default:
			ok = value > 0 && value <= p->max;
			break;
		}
	}
	if (ok)
		return 0;
	td_num_format(value, given);
	td_param_range(id, range, sizeof(range));
	snprintf(msg, size, "%s = %s is out of range; allowed: %s",
	    p->key, given, range);
	return -1;
}

int
td_design_check(const struct td_design *d, char *msg, size_t size)
{
	static const int bands[][2] = {
		{ TD_L_VERTICAL_HZ_MIN, TD_L_VERTICAL_HZ_MAX },
		{ TD_L_ROLL_HZ_MIN, TD_L_ROLL_HZ_MAX },
	};

	for (int i = 0; i < TD_NPARAM; i++)
		if (td_param_check(i, d->v[i], msg, size) != 0)
			return -1;
	for (int i = 0; i < TD_NLIMIT; i++)
		if (td_limit_check(i, d->lim[i], msg, size) != 0)
			return -1;
	for (size_t b = 0; b < sizeof(bands) / sizeof(bands[0]); b++) {
		int lo = bands[b][0], hi = bands[b][1];
		if (!(d->lim[lo] < d->lim[hi])) {
			char a[TD_NUM_BUF], c[TD_NUM_BUF];
			td_num_format(d->lim[lo], a);
			td_num_format(d->lim[hi], c);
			snprintf(msg, size, "%s = %s must be less than %s = %s",
			    td_limits[lo].key, a, td_limits[hi].key, c);
			return -1;
		}
	}
	if (!(d->v[TD_P_UNSPRUNG_WEIGHT] < d->v[TD_P_TRUCK_WEIGHT])) {
		char u[TD_NUM_BUF], t[TD_NUM_BUF];
		td_num_format(d->v[TD_P_UNSPRUNG_WEIGHT], u);
		td_num_format(d->v[TD_P_TRUCK_WEIGHT], t);
		snprintf(msg, size,
		    "unsprung_weight = %s must be less than truck_weight = %s",
		    u, t);
		return -1;
	}
	return 0;
}

int
td_param_parse(int id, const char *text, size_t len, double *out, char *msg,
    size_t size)
{
	enum td_num_status st = td_num_parse(text, len, out);

	if (st != TD_NUM_OK) {
		char range[128], shown[44];
		size_t n = len < 40 ? len : 40;
		for (size_t i = 0; i < n; i++) {
			unsigned char c = (unsigned char)text[i];
			shown[i] = (c >= 0x20 && c < 0x7f) ? (char)c : '?';
		}
		strcpy(shown + n, len > n ? "..." : "");
		td_param_range(id, range, sizeof(range));
		snprintf(msg, size, "%s = '%s': %s; allowed: %s",
		    td_params[id].key, shown, td_num_strerror(st), range);
		return -1;
	}
	return td_param_check(id, *out, msg, size);
}
