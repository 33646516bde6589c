/* SPDX-License-Identifier: ISC */
/*
 * safe-output.h - open an output path the way its kind of file wants.
 *
 * A regular file, or a path that does not exist yet, is written to a
 * temporary file beside it and renamed over it on success, so a reader
 * sees the old file or the new one, never half of one.  A symbolic link
 * is followed to its final target: the target is replaced (keeping its
 * mode, less setuid, setgid and sticky, and its owner) and the link
 * stays.  Anything else (a terminal, a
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

struct stat;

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

/*
 * Path with its symbolic links followed, as safe_output_open() does:
 * the name a replaced file is written at.  malloc'd, or NULL with errno.
 */
char *safe_output_follow(const char *path);

/*
 * For a writer of its own (recorder.c): a temporary file beside target
 * (links followed) to be renamed over it, with what safe_output_open()
 * gives one: the mode and owner of old, the file it replaces, or a new
 * file's if old is NULL.  It is in the registry until
 * safe_output_temp_done().  The descriptor with its name in *tmp, or -1
 * with errno set.
 */
int safe_output_temp(const char *target, const struct stat *old,
    char **tmp);

/* The temporary file tmp was renamed (or is removed): out of the registry. */
void safe_output_temp_done(char *tmp, int remove);

/* fsync the directory holding path, which makes a new name durable. */
void safe_output_sync_dir(const char *path);

/* Remove every temporary file now open; async-signal-safe. */
void safe_output_remove_temps(void);

#endif
