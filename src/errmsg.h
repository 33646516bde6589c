/* SPDX-License-Identifier: ISC */
/*
 * errmsg.h - one-line error messages into a caller's buffer: "PATH: ",
 * "PATH:LINE: " or "PATH:LINE:COL: " and the message, with control bytes
 * shown as '?' so the message stays one line whatever a path or a quoted
 * field holds.  Shared by the take reader and writer, the safe output
 * and the recorder.
 */
#ifndef ERRMSG_H
#define ERRMSG_H

#include <stdarg.h>
#include <stddef.h>

#ifdef __GNUC__
#define ERRMSG_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define ERRMSG_PRINTF(f, a)
/*
 * A value quoted in a message, cut to its first ERRMSG_CLIP_MAX bytes
 * and "..." when longer, so a long field or name never swamps the
 * message; buf needs ERRMSG_CLIP_MAX + 4 bytes.  Returns buf.
 */
#define ERRMSG_CLIP_MAX	32
char *errmsg_clip(char *buf, size_t len, const char *s);

#endif

/* line and col count only when above 0; err NULL or errlen 0 is a no-op. */
void errmsg_vset(char *err, size_t errlen, const char *path, long line,
    long col, const char *fmt, va_list ap) ERRMSG_PRINTF(6, 0);

/* "PATH: message". */
void errmsg_set(char *err, size_t errlen, const char *path,
    const char *fmt, ...) ERRMSG_PRINTF(4, 5);

/*
 * A value quoted in a message, cut to its first ERRMSG_CLIP_MAX bytes
 * and "..." when longer, so a long field or name never swamps the
 * message; buf needs ERRMSG_CLIP_MAX + 4 bytes.  Returns buf.
 */
#define ERRMSG_CLIP_MAX	32
char *errmsg_clip(char *buf, size_t len, const char *s);

/*
 * msg shortened to fit cols columns (a UTF-8 character a column) into
 * out, keeping its subject: what comes before the first ": " (a file and
 * line, a name) keeps its end, the rest keeps its start and end, and
 * "..." stands for what is left out of the middle of either.  One that
 * fits is copied as it is.  Every message the interface shows goes
 * through it.
 */
void errmsg_fit(char *out, size_t len, const char *msg, int cols);

/* Columns of the n bytes at s: a UTF-8 character is one. */
int errmsg_columns(const char *s, size_t n);

#endif
