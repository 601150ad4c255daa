/* Replays fuzz inputs without libFuzzer: calls a target's
 * LLVMFuzzerInitialize (when it has one) and LLVMFuzzerTestOneInput on
 * each file named, or on each file in each folder named.  Built with the
 * ordinary compiler, so that `make check` replays the regression inputs
 * without clang; a failure aborts, as it does under the fuzzer.
 * Prints how many inputs ran. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv) __attribute__((weak));

static long ran;

static void
replay_file(const char *path)
{
	FILE *f = fopen(path, "rb");
	uint8_t *buf = NULL;
	size_t len = 0, cap = 0, n;

	if (!f) {
		perror(path);
		exit(1);
	}
	do {
		if (len == cap) {
			uint8_t *nb;
			cap = cap ? cap * 2 : 4096;
			nb = realloc(buf, cap);
			if (!nb) {
				fprintf(stderr, "%s: out of memory\n", path);
				exit(1);
			}
			buf = nb;
		}
		n = fread(buf + len, 1, cap - len, f);
		len += n;
	} while (n > 0);
	if (ferror(f)) {
		perror(path);
		exit(1);
	}
	fclose(f);
	/* An exact-size copy, as libFuzzer gives, so a sanitizer build sees
	 * reads past the end. */
	{
		uint8_t *exact = malloc(len ? len : 1);
		if (!exact) {
			fprintf(stderr, "%s: out of memory\n", path);
			exit(1);
		}
		memcpy(exact, buf, len);
		free(buf);
		LLVMFuzzerTestOneInput(exact, len);
		free(exact);
	}
	ran++;
}

static int
cmp_names(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

static void
replay_dir(const char *dir)
{
	DIR *dp = opendir(dir);
	struct dirent *e;
	char **names = NULL;
	size_t n = 0, cap = 0;

	if (!dp) {
		perror(dir);
		exit(1);
	}
	while ((e = readdir(dp))) {
		if (e->d_name[0] == '.')
			continue;
		if (n == cap) {
			char **nn;
			cap = cap ? cap * 2 : 64;
			nn = realloc(names, cap * sizeof(*names));
			if (!nn)
				exit(1);
			names = nn;
		}
		names[n] = malloc(strlen(dir) + strlen(e->d_name) + 2);
		if (!names[n])
			exit(1);
		sprintf(names[n++], "%s/%s", dir, e->d_name);
	}
	closedir(dp);
	qsort(names, n, sizeof(*names), cmp_names);
	for (size_t i = 0; i < n; i++) {
		struct stat st;
		if (stat(names[i], &st) == 0 && S_ISREG(st.st_mode))
			replay_file(names[i]);
		free(names[i]);
	}
	free(names);
}

int
main(int argc, char **argv)
{
	char **paths = calloc((size_t)argc, sizeof(*paths));

	if (!paths)
		return 1;
	/* Absolute paths first: a target may change folder when it starts. */
	for (int i = 1; i < argc; i++)
		if (!(paths[i] = realpath(argv[i], NULL))) {
			perror(argv[i]);
			return 1;
		}
	if (LLVMFuzzerInitialize)
		LLVMFuzzerInitialize(&argc, &argv);
	for (int i = 1; i < argc; i++) {
		struct stat st;
		if (stat(paths[i], &st) != 0) {
			perror(paths[i]);
			return 1;
		}
		if (S_ISDIR(st.st_mode))
			replay_dir(paths[i]);
		else
			replay_file(paths[i]);
		free(paths[i]);
	}
	free(paths);
	printf("%s: %ld inputs replayed\n", argv[0], ran);
	return 0;
}
