/* --self-test: the built-in reference checks (selftest.c). */
#include <stdio.h>

#include "td_cli.h"
#include "td_error.h"

#include "cli.h"

static void
check_selftest(const struct options *o)
{
	if (o->preset || o->nsets || o->write)
		cli_usage_error("%s takes no PRESET, --set or --write",
		    "--self-test");
}

static int
run_selftest(const struct options *o)
{
	int fails = td_self_test(stdout), rc = cli_finish_output();

	(void)o;
	return rc ? rc : (fails ? TD_EX_FAIL : 0);
}

/* --format is taken and has no effect, as --units. */
const struct cli_mode cmd_selftest = {
	.name = "self-test",
	.takes = CLI_OPT(CLI_O_FORMAT),
	.formats = CLI_FMT_TEXT_CSV_JSON,
	.usage = "--self-test",
	.help = "built-in reference checks",
	.check = check_selftest,
	.run = run_selftest,
};
