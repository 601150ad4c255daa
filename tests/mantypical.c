/* Prints the typical ranges of truckdyn-preset(5), troff-escaped, from
 * the table in td_typical.h: the test that keeps the man page in step
 * with the table, and the source of those lines. */
#include <stdio.h>
#include <string.h>

#include "td_typical.h"

static void
troff(const char *s)
{
	for (; *s; s++) {
		if (strncmp(s, "\xc2\xb7", 2) == 0) { /* middle dot */
			fputs("\\(pc", stdout);
			s++;
			continue;
		}
		if (*s == '-' || *s == '\\')
			putchar('\\');
		putchar(*s);
	}
}

int
main(void)
{
	for (int i = 0; i < TD_NINPUT; i++) {
		char us[128], si[128];
		td_typical_range(i, TD_UNITS_US, us, sizeof(us));
		td_typical_range(i, TD_UNITS_SI, si, sizeof(si));
		printf(".TP\n.B %s\n", td_params[i].key);
		troff(us);
		if (strcmp(us, si) != 0) {
			fputs(" (", stdout);
			troff(si);
			putchar(')');
		}
		fputs(": ", stdout);
		troff(td_typical[i].source);
		fputs(".\n", stdout);
	}
	return 0;
}
