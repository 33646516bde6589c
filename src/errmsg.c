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
	/* An empty name (synth -o '') said as ": No such file" named nothing. */
	if (path[0] == '\0')
		path = "'' (an empty file name)";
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

int
errmsg_columns(const char *s, size_t n)
{
	int c = 0;

	for (size_t i = 0; i < n; i++)
		c += ((unsigned char)s[i] & 0xc0) != 0x80;
	return c;
}

/* Bytes of the first cols columns of the n at s. */
static size_t
head_bytes(const char *s, size_t n, int cols)
{
	size_t i = 0;

	for (; i < n; i++)
		if (((unsigned char)s[i] & 0xc0) != 0x80 && cols-- == 0)
			break;
	return i;
}

/* Append to out the n bytes at s shortened to cols columns: head
   columns of its start, "...", the rest from its end. */
static void
add_fitted(char *out, size_t len, const char *s, size_t n, int cols,
    int head)
{
	size_t l = strlen(out), h, t;

	if (errmsg_columns(s, n) <= cols) {
		snprintf(out + l, len - l, "%.*s", (int)n, s);
		return;
	}
	if (cols < 4) {
		h = head_bytes(s, n, cols);
		snprintf(out + l, len - l, "%.*s", (int)h, s);
		return;
	}
	h = head_bytes(s, n, head);
	t = n - head_bytes(s, n, errmsg_columns(s, n) - (cols - 3 - head));
	snprintf(out + l, len - l, "%.*s...%.*s", (int)h, s, (int)t,
	    s + n - t);
}

void
errmsg_fit(char *out, size_t len, const char *msg, int cols)
{
	const char *colon = strstr(msg, ": ");
	size_t n = strlen(msg), sn;
	int rest, subj, sc;

	if (len == 0)
		return;
	out[0] = '\0';
	if (cols <= 0)
		return;
	if (errmsg_columns(msg, n) <= cols || colon == NULL) {
		add_fitted(out, len, msg, n, cols, (cols - 3) / 2);
		return;
	}
	/*
	 * The reason gets what the subject leaves, and at least a third of
	 * the line; a long subject keeps its end (the file's name and line).
	 */
	sn = (size_t)(colon + 2 - msg);
	sc = errmsg_columns(msg, sn);
	rest = errmsg_columns(msg + sn, n - sn);
	if (rest > cols - sc)
		rest = cols - sc > cols / 3 ? cols - sc : rest < cols / 3 ?
		    rest : cols / 3;
	subj = cols - rest;
	add_fitted(out, len, msg, sn, subj, (subj - 3) / 3);
	add_fitted(out, len, msg + sn, n - sn, rest, (rest - 3) / 2);
}
