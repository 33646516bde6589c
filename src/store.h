/*
 * store.h - the takes directory: where saved takes live, by name.
 *
 * $XDG_DATA_HOME/puppetmaster/takes (default ~/.local/share/puppetmaster/
 * takes) holds one take file per take, NAME.take.  Recordings in progress
 * are written there too (recorder.h), as rec-YYYYMMDD-HHMMSS.take, so a
 * recording survives a dropped connection; they list like any other take.
 * Every write is atomic (take_write); nothing saved is half-overwritten.
 */
#ifndef STORE_H
#define STORE_H

#include <limits.h>
#include <stddef.h>
#include <time.h>

#include "take.h"

#define STORE_NAME_MAX 64	/* bytes of a take's name, with the NUL */

struct store {
	char dir[PATH_MAX];
};

struct store_entry {
	char name[STORE_NAME_MAX];	/* file name without ".take" */
	char path[PATH_MAX];
	time_t mtime;
	size_t rows;			/* 0 if the file does not parse */
	int behaviour;			/* has reactor columns */
	int broken;			/* does not parse; see error */
	char error[160];
};

/*
 * Find (and create, with parents) the takes directory: dir if non-NULL,
 * else from $XDG_DATA_HOME or $HOME.  0, or -1 with a message in err.
 */
int store_open(struct store *s, const char *dir, char *err, size_t errlen);

/* Whether name is a valid take name: 1..STORE_NAME_MAX-1 bytes of letters,
   digits, '-', '_' and '.', not starting with '.'. */
int store_name_ok(const char *name);

/*
 * List the takes, sorted by name.  *out is malloc'd (free() it); each is
 * parsed for rows and kind.  0, or -1 with a message in err.
 */
int store_list(const struct store *s, struct store_entry **out, size_t *n,
    char *err, size_t errlen);

/* Path of take name in the store into buf; returns buf. */
char *store_path(const struct store *s, const char *name, char *buf,
    size_t len);

/* Read take name.  0, or -1 with a message. */
int store_load(const struct store *s, const char *name, struct take *t,
    char *err, size_t errlen);

/*
 * Save t as name (its name metadata set to name), atomically; replaces an
 * existing take of that name only if replace is set.  0, or -1.
 */
int store_save(const struct store *s, const char *name, const struct take *t,
    int replace, char *err, size_t errlen);

/* Rename take from to to (file and name metadata); to must not exist. */
int store_rename(const struct store *s, const char *from, const char *to,
    char *err, size_t errlen);

/* Delete take name.  0, or -1 with a message. */
int store_delete(const struct store *s, const char *name, char *err,
    size_t errlen);

#endif
