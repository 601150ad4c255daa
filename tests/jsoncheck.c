/* Test helper: reads JSON on stdin, fails unless it is one valid value,
 * and prints the members named on the command line ("results.roll_hz"),
 * one per line: numbers with %.17g, strings as they are, null as null. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jansson.h>

int
main(int argc, char **argv)
{
	json_error_t err;
	json_t *root = json_loadf(stdin, 0, &err);

	if (!root) {
		fprintf(stderr, "jsoncheck: line %d: %s\n", err.line, err.text);
		return 1;
	}
	for (int i = 1; i < argc; i++) {
		char path[256], *save = NULL;
		json_t *v = root;
		snprintf(path, sizeof(path), "%s", argv[i]);
		/* a.b.2.c: members by name, array elements by index */
		for (char *k = strtok_r(path, ".", &save); k && v;
		    k = strtok_r(NULL, ".", &save))
			v = json_is_array(v) ? json_array_get(v, strtoul(k, NULL, 10)) :
			    json_object_get(v, k);
		if (!v) {
			fprintf(stderr, "jsoncheck: no member %s\n", argv[i]);
			return 1;
		}
		if (json_is_number(v))
			printf("%.17g\n", json_number_value(v));
		else if (json_is_string(v))
			printf("%s\n", json_string_value(v));
		else if (json_is_null(v))
			printf("null\n");
		else if (json_is_array(v))
			printf("array %zu\n", json_array_size(v));
		else
			printf("%s\n", json_is_object(v) ? "object" : "other");
	}
	json_decref(root);
	return 0;
}
