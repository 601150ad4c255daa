/* Entry points shared by the command line, the editor and the self-test. */
#ifndef TD_CLI_H
#define TD_CLI_H

#include "td_params.h"

#ifndef TD_VERSION
#define TD_VERSION "1.0.0"
#endif

/* Built-in reference checks; prints a line per check.  Returns the
 * number of failures. */
int td_self_test(FILE *out);

#endif
