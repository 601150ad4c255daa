#include "td_csv.h"

int
td_csv_split(char *line, size_t len, struct td_cell *cells, int max)
{
	size_t i = 0;
	int n = 0;

	for (;;) {
		char *start = line + i;
		size_t out = i;

		if (n == max)
			return max + 1;
		if (i < len && line[i] == '"') {
			/* Quoted: "" stands for one quote; unquote in place. */
			i++;
			start = line + out;
			for (;;) {
				if (i >= len)
					return -1;
				if (line[i] == '"') {
					if (i + 1 < len && line[i + 1] == '"') {
						line[out++] = '"';
						i += 2;
						continue;
					}
					i++;
					break;
				}
				line[out++] = line[i++];
			}
			cells[n].p = start;
			cells[n].len = (size_t)(line + out - start);
			if (i < len && line[i] != ',')
				return -1;
		} else {
			while (i < len && line[i] != ',') {
				if (line[i] == '"')
					return -1;
				i++;
			}
			cells[n].p = start;
			cells[n].len = (size_t)(line + i - start);
		}
		n++;
		if (i >= len)
			return n;
		i++; /* the comma */
	}
}
