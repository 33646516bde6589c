/* SPDX-License-Identifier: ISC */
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

#include <sys/types.h>

#include <limits.h>
#include <stddef.h>
#include <time.h>

#include "take.h"

#define STORE_NAME_MAX 64	/* bytes of a take's name, with the NUL */

struct store {
	char dir[PATH_MAX];
	/* The bundled behaviours' folder, listed after the user's takes and
	   read-only; "" for none (store_bundle()). */
	char bundled[PATH_MAX];
};

struct store_entry {
	char name[STORE_NAME_MAX];	/* file name without ".take" */
	char path[PATH_MAX];
	time_t mtime;
	size_t rows;			/* 0 if the file does not parse */
	double seconds;			/* its length at its own rate */
	int behaviour;			/* has reactor columns */
	int broken;			/* cannot be used as it is; see error */
	int badname;			/* the file name is no take name: it
					   can only be renamed or deleted */
	int pending;			/* not read yet (store_fill()) */
	int bundled;			/* one of the bundled behaviours:
					   read-only, path outside dir */
	char error[160];

	/* What shows the file changed since it was read. */
	off_t size;
	long mtime_ns;
	ino_t ino;
	dev_t dev;
};

/*
 * Find (and create, with parents) the takes directory: dir if non-NULL,
 * else $XDG_DATA_HOME/puppetmaster/takes, else .local/share/puppetmaster/
 * takes in the home directory ($HOME, or the password entry's without
 * it), which must exist: a home is never created.  0, or -1 with a
 * message in err.
 */
int store_open(struct store *s, const char *dir, char *err, size_t errlen);

/*
 * List the takes of folder dir too (the bundled behaviours), after the
 * user's and marked bundled; they are never renamed or deleted.  A dir
 * that is the takes directory itself is not listed twice.
 */
void store_bundle(struct store *s, const char *dir);

/* Whether entry e may be done (renamed, deleted) to: 0, or -1 with a
   message for a bundled one. */
int store_entry_writable(const struct store_entry *e, const char *done,
    char *err, size_t errlen);

/* Read the take of a listed entry, the bundled ones too.  0, or -1. */
int store_load_entry(const struct store *s, const struct store_entry *e,
    struct take *t, char *err, size_t errlen);

/* Whether name is a valid take name: 1..STORE_NAME_MAX-1 bytes of letters,
   digits, '-', '_' and '.', not starting with '.'. */
int store_name_ok(const char *name);

/*
 * List the takes, sorted by name.  *out is malloc'd (free() it); each is
 * parsed for rows and kind.  0, or -1 with a message in err.
 */
int store_list(const struct store *s, struct store_entry **out, size_t *n,
    char *err, size_t errlen);

/*
 * List the takes again, as store_list(), reusing what the earlier
 * listing *v (*n entries, or NULL and 0) read of every file whose size,
 * modification time and inode are unchanged: only new and changed files
 * are read, and only until budget seconds have passed; the rest are
 * listed pending.  *v is replaced (the old array freed); on failure it
 * is freed and NULL, *n 0, and -1 returned with a message in err.
 */
int store_relist(const struct store *s, struct store_entry **v, size_t *n,
    double budget, char *err, size_t errlen);

/*
 * Read pending entries of v (at least one, then while budget seconds
 * last); returns how many are still pending.
 */
size_t store_fill(const struct store *s, struct store_entry *v, size_t n,
    double budget);

/* Path of take name in the store into buf; returns buf. */
char *store_path(const struct store *s, const char *name, char *buf,
    size_t len);

/*
 * A take name free in the store into buf (STORE_NAME_MAX bytes): stem,
 * else stem-2, stem-3 ... (the stem cut to make room).  A name is taken
 * when anything, a dangling link too, is at its path, or, if also is not
 * NULL, at the path of the name with also appended (a recording's
 * "-path" pass).  0, or -1 with a message.
 */
int store_free_name(const struct store *s, const char *stem,
    const char *also, char *buf, char *err, size_t errlen);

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

/*
 * The same for a listed entry, by its file: so a file whose name is no
 * take name ("my take.take") can still be renamed to one, or deleted.
 */
int store_rename_entry(const struct store *s, const struct store_entry *e,
    const char *to, char *err, size_t errlen);
int store_delete_entry(const struct store *s, const struct store_entry *e,
    char *err, size_t errlen);

#endif
