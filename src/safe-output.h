/* SPDX-License-Identifier: ISC */
/*
 * safe-output.h - open an output path the way its kind of file wants.
 *
 * A regular file, or a path that does not exist yet, is written to a
 * temporary file beside it and renamed over it on success, so a reader
 * sees the old file or the new one, never half of one.  A symbolic link
 * is followed to its final target: the target is replaced (keeping its
 * mode and owner) and the link stays.  Anything else (a terminal, a
 * device, a FIFO, a pipe, /dev/stdout, a shell's >(...)) is opened as it
 * is and written in place: a device is never replaced by a file.  "-" is
 * the standard output.
 *
 * While a temporary file exists it is in a small registry; a signal that
 * would kill the program (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE,
 * SIGXFSZ...) removes it first.  A program with its own handler for one
 * of these calls safe_output_remove_temps() from it.
 */
#ifndef SAFE_OUTPUT_H
#define SAFE_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

/* safe_output_open() flags. */
#define SAFE_OUTPUT_NEW	1	/* the path must not exist: never replace */

struct safe_output {
	FILE *f;		/* write here */
	char *path;		/* the path as given, for messages */
	char *target;		/* symbolic links followed */
	char *tmp;		/* the temporary file, or NULL: in place */
	int flags;
};

/*
 * Open path for writing.  0, or -1 with "PATH: reason" in err (and
 * errno set: EEXIST for SAFE_OUTPUT_NEW and a path that exists).
 */
int safe_output_open(struct safe_output *o, const char *path, int flags,
    char *err, size_t errlen);

/*
 * Finish: flush, make durable and put the temporary file in place.
 * 0, or -1 with a message (the temporary file is then removed and the
 * old file, if any, is left as it was).  o is released either way.
 */
int safe_output_close(struct safe_output *o, char *err, size_t errlen);

/* Give up: remove the temporary file, release o. */
void safe_output_discard(struct safe_output *o);

/* fsync the directory holding path, which makes a new name durable. */
void safe_output_sync_dir(const char *path);

/* Remove every temporary file now open; async-signal-safe. */
void safe_output_remove_temps(void);

#endif
