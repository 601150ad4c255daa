/* make bench: --table with only the thesis's four results as columns
 * (vertical_hz, roll_hz, roll_center_in, hunting_mph), through the
 * library's td_stream_table as the command line calls it, for as long as
 * --columns is not an option of the command line.
 *   bench-columns FILE >OUT */
#include <stdio.h>

#include "td_columns.h"
#include "td_stream.h"

int
main(int argc, char **argv)
{
	static char outbuf[1 << 16];
	struct td_design base;
	struct td_columns cols;
	char msg[512];
	FILE *in;
	int rc;

	if (argc != 2 || !(in = fopen(argv[1], "r"))) {
		fprintf(stderr, "usage: bench-columns FILE\n");
		return 64;
	}
	if (td_columns_parse(&cols, "vertical_hz,roll_hz,roll_center_in,hunting_mph",
	    msg, sizeof(msg)) != 0) {
		fprintf(stderr, "bench-columns: %s\n", msg);
		return 70;
	}
	setvbuf(stdout, outbuf, _IOFBF, sizeof(outbuf));
	td_design_default(&base);
	rc = td_stream_table(&(struct td_stream){ .progname = "bench-columns",
	    .name = argv[1], .base = &base, .cols = &cols, .out = stdout,
	    .err = stderr }, in);
	fclose(in);
	return fflush(stdout) == 0 ? rc : 74;
}
