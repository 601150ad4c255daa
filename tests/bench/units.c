/* make bench: what a unit costs when a value is read.  A bare number and
 * a value in the key's own unit never read the unit database; the first
 * other unit reads it once (timed apart), later ones parse in UDUNITS. */
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "td_params.h"

static double
now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* The median of 5 timings of n parses of text, in ns per parse. */
static double
ns_per_parse(const char *text, int n)
{
	double t[5], v;
	char msg[256];
	size_t len = strlen(text);

	for (int r = 0; r < 5; r++) {
		double t0 = now();
		for (int i = 0; i < n; i++)
			if (td_param_parse(TD_P_LATERAL_SPRING_RATE, text, len, &v, msg,
			    sizeof(msg)) != 0)
				return -1;
		t[r] = (now() - t0) / n * 1e9;
	}
	for (int i = 0; i < 5; i++)
		for (int j = i + 1; j < 5; j++)
			if (t[j] < t[i]) {
				double x = t[i];
				t[i] = t[j];
				t[j] = x;
			}
	return t[2];
}

int
main(void)
{
	double v, t0, first;
	char msg[256];

	printf("reading a value of lateral_spring_rate (median of 5):\n");
	printf("  bare number '2066':            %8.0f ns\n",
	    ns_per_parse("2066", 1000000));
	printf("  own unit '361.8 N/mm/truck':   %8.0f ns\n",
	    ns_per_parse("361.8 N/mm/truck", 1000000));
	t0 = now();
	if (td_param_parse(TD_P_LATERAL_SPRING_RATE, "630 kN/m", 8, &v, msg,
	    sizeof(msg)) != 0) {
		printf("  '630 kN/m': %s\n", msg);
		return 1;
	}
	first = now() - t0;
	printf("  first other unit '630 kN/m':   %8.2f ms (reads the unit database)\n",
	    first * 1e3);
	printf("  later '630 kN/m':              %8.0f ns\n",
	    ns_per_parse("630 kN/m", 20000));
	return 0;
}
