/* SPDX-License-Identifier: ISC */
/*
 * recorder.h - a take written to disk as it is recorded.
 *
 * Rows are kept in memory and written, whole rows only, with write(2) at
 * least once a second, so a dropped connection, a signal or a crash loses
 * at most the last second and leaves a file that reads as a take.  A
 * write that fails (a full disk) cuts the file back to its last whole
 * row and stops the recording there, as a row that cannot be written
 * does: the file never has a row missing or cut.
 */
#ifndef RECORDER_H
#define RECORDER_H

#include <stddef.h>

#include "take.h"

struct recorder;

/* recorder_open() flags. */
#define RECORDER_REACTOR	1	/* rows carry the reactor, and lost */
#define RECORDER_NO_LOST	2	/* but no lost column (nobody can be) */
#define RECORDER_REPLACE	4	/* an existing file is replaced when
					   the first rows are written (else
					   path must not exist) */

/*
 * Start a recording at path (created, never through a symbolic link)
 * with meta's rate, stage and name,
 * and meta->nextra further reactors (columns reactor2_x ...; needs
 * RECORDER_REACTOR); flags as above (1 is RECORDER_REACTOR, so a
 * with_reactor of 0 or 1 is fine).  0 and *out set, or -1 with a message
 * in err.
 */
int recorder_open(struct recorder **out, const char *path,
    const struct take *meta, unsigned flags, char *err, size_t errlen);

/*
 * Add one row (reactor ignored unless the recording has it).  Writes the
 * pending rows when a second's worth has gathered.  0, or -1: the row
 * or a write failed, and the recording stopped (recorder_error() says
 * why, once for all: every later row is refused, ECANCELED), or an
 * argument is missing (EINVAL).
 */
int recorder_add(struct recorder *r, const struct pm_pose *main,
    const struct pm_pose *reactor);

/*
 * The same, marking the row with lost (TAKE_LOST_MAIN, TAKE_LOST_REACTOR:
 * a tracker had lost that character); recordings with the reactor carry
 * the take's lost column.
 */
int recorder_add_lost(struct recorder *r, const struct pm_pose *main,
    const struct pm_pose *reactor, unsigned lost);

/* The same with the further reactors' meta->nextra poses (or NULL if 0). */
int recorder_add_row(struct recorder *r, const struct pm_pose *main,
    const struct pm_pose *reactor, const struct pm_pose *extra,
    unsigned lost);

/* Write the pending rows now.  0 or -1 (stopped, as above). */
int recorder_flush(struct recorder *r);

/* Rows added so far. */
size_t recorder_rows(const struct recorder *r);

/* Rows on disk. */
size_t recorder_written(const struct recorder *r);

/* The path being written. */
const char *recorder_path(const struct recorder *r);

/* Why the recording stopped, or NULL. */
const char *recorder_error(const struct recorder *r);

/*
 * Finish: flush, fsync, close and free.  If t is non-NULL, *t receives
 * the whole recording, further reactors too (take_free() it).  0, or -1
 * with a message.
 */
int recorder_close(struct recorder *r, struct take *t, char *err,
    size_t errlen);

/*
 * Finish with the file as it was: a new file is deleted, a file it was to
 * replace is left untouched if no row was written (a discarded
 * recording); frees r.
 */
void recorder_discard(struct recorder *r);

#endif
