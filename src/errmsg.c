/* SPDX-License-Identifier: ISC */
/*
 * errmsg.c - one-line error messages naming a path (see errmsg.h).
 */
#include "config.h"

#include "errmsg.h"

#include <stdio.h>
#include <string.h>

void
errmsg_vset(char *err, size_t errlen, const char *path, long line, long col,
    const char *fmt, va_list ap)
{
	int n;
	size_t i;

	if (err == NULL || errlen == 0)
		return;
	if (line > 0 && col > 0)
		n = snprintf(err, errlen, "%s:%ld:%ld: ", path, line, col);
	else if (line > 0)
		n = snprintf(err, errlen, "%s:%ld: ", path, line);
	else
		n = snprintf(err, errlen, "%s: ", path);
	if (n < 0)
		err[0] = '\0';
	else if ((size_t)n < errlen)
		vsnprintf(err + n, errlen - (size_t)n, fmt, ap);
	for (i = 0; err[i] != '\0'; i++) {
		if ((unsigned char)err[i] < 0x20 || err[i] == 0x7f)
			err[i] = '?';
	}
}

void
errmsg_set(char *err, size_t errlen, const char *path, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	errmsg_vset(err, errlen, path, 0, 0, fmt, ap);
	va_end(ap);
}

char *
errmsg_clip(char *buf, size_t len, const char *s)
{
	if (strlen(s) <= ERRMSG_CLIP_MAX)
		snprintf(buf, len, "%s", s);
	else
		snprintf(buf, len, "%.*s...", ERRMSG_CLIP_MAX, s);
	return buf;
}
