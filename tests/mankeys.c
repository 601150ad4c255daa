/* Prints the editor's key table as the rows of the key table in
 * truckdyn(1), troff-escaped: the test that keeps the man page in step
 * with the table, and the source of those rows. */
#include <stdio.h>

#include "td_editor.h"

static void
troff(const char *s)
{
	for (; *s; s++) {
		if (*s == '-' || *s == '\\')
			putchar('\\');
		putchar(*s);
	}
}

int
main(void)
{
	for (size_t i = 0; i < td_nkeytable; i++) {
		const struct td_keybind *k = &td_keytable[i];
		if (!(k->ctx & TD_CTX_TABLE) || !k->names || !k->help)
			continue;
		troff(k->names);
		putchar('\t');
		troff(k->help);
		putchar('\n');
	}
	return 0;
}
