#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "td_error.h"

void
td_error_clear(struct td_error *err)
{
	err->code = 0;
	err->count = 0;
	err->len = 0;
	err->msg[0] = '\0';
}

void
td_error_add(struct td_error *err, int code, const char *fmt, ...)
{
	static const char more[] = "(further errors not shown)\n";
	size_t room;
	va_list ap;
	int n;

	if (err->code == 0)
		err->code = code;
	err->count++;
	if (err->len + sizeof(more) >= sizeof(err->msg))
		return;
	room = sizeof(err->msg) - err->len - sizeof(more);
	va_start(ap, fmt);
	n = vsnprintf(err->msg + err->len, room, fmt, ap);
	va_end(ap);
	if (n < 0)
		n = 0;
	if ((size_t)n >= room - 1) {
		/* Cut: the note replaces the line that does not fit, and
		 * further lines are refused. */
		memcpy(err->msg + err->len, more, sizeof(more));
		err->len = sizeof(err->msg) - 1;
		return;
	}
	err->len += (size_t)n;
	err->msg[err->len++] = '\n';
	err->msg[err->len] = '\0';
}
