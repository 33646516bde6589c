/* SPDX-License-Identifier: ISC */
/*
 * take.h - take files: the CSV format of demonstrations, inputs and
 * outputs (man puppetmaster-take(5)).
 *
 * A take is a run of evenly spaced rows, each with the main character's
 * pose and, in a behaviour or an output, the reactor's.  take_read() finds
 * columns by name and ignores unknown ones, so an output (with trace
 * columns) reads back as a take.  take_write() replaces a file
 * atomically (a temporary file beside it, fsync, rename; on failure the
 * file is untouched) and writes a device, FIFO or pipe in place.
 */
#ifndef TAKE_H
#define TAKE_H

#include <stddef.h>
#include <stdio.h>

#include "engine/puppetmaster.h"
#include "safe-output.h"

#define TAKE_NAME_MAX	128		/* bytes of name, with the NUL */
#define TAKE_LINE_MAX	4096		/* longest line accepted */
#define TAKE_ROWS_MAX	(40L * 3600 * 24) /* a day at 40 Hz */
#define TAKE_RATE_MIN	1.0
#define TAKE_RATE_MAX	1000.0
#define TAKE_STAGE_MAX	1e6		/* world units: a stage's side, and
					   how far a position may be from 0 */
#define TAKE_EXTRA_MAX	31		/* reactors beyond the first */
#define TAKE_PARAMS_MAX	32		/* engine parameters a take carries */
#define TAKE_PARAM_NAME	32		/* bytes of a parameter's name */
#define TAKE_LOST_MAIN		1
#define TAKE_LOST_REACTOR	2

/*
 * What a take without "# rate:" or "# stage:" lines has, and what the
 * program plays when it has no take to say.
 */
#define TAKE_RATE	40.0		/* Hz */
#define TAKE_STAGE_W	100.0		/* world units */
#define TAKE_STAGE_H	60.0

struct take {
	double rate;			/* Hz, default TAKE_RATE */
	double stage_w, stage_h;	/* world units, TAKE_STAGE_W x _H */
	char name[TAKE_NAME_MAX];	/* "" if none */
	double t0;			/* time of the first row, seconds */
	size_t n;			/* rows */
	struct pm_pose *main;		/* n poses */
	struct pm_pose *reactor;	/* n poses, or NULL for an input */

	/*
	 * Optional column `lost`: per row, TAKE_LOST_MAIN and/or
	 * TAKE_LOST_REACTOR where a tracker had lost that character for
	 * longer than a short gap (rows not to be learned), else 0.  Read
	 * when the column is there, written when non-NULL.
	 */
	unsigned char *lost;

	/*
	 * Engine parameters chosen for this behaviour (`# param: NAME
	 * VALUE` lines, written by puppetmaster tune): take_train() sets
	 * them over the defaults.  tuned: whether a `# tuned:` line said how
	 * (the held-out score of the chosen set and of the defaults, and
	 * the trials it took).
	 */
	size_t nparam;
	struct take_param {
		char name[TAKE_PARAM_NAME];
		double value;
	} param[TAKE_PARAMS_MAX];
	int tuned;
	double tune_score, tune_base;
	long tune_trials;

	/* Optional trace columns, written by take_write() when non-NULL. */
	long *source;			/* training row used, -1 for none */
	enum pm_mode *mode;

	/*
	 * More reactors, written after the first as reactor2_x, reactor2_y,
	 * reactor2_dir, reactor3_x ... (an output of several reactors).
	 * take_read() leaves them out, like any column it does not know.
	 */
	size_t nextra;
	struct pm_pose *extra[TAKE_EXTRA_MAX];	/* n poses each, malloc'd */
};

/* An empty take with the default metadata. */
void take_init(struct take *t);

/*
 * Allocate room for n rows (main, and reactor if with_reactor) after
 * take_init(); returns 0, or -1 with errno set.
 */
int take_alloc(struct take *t, size_t n, int with_reactor);

/* Free what a take holds and make it empty again. */
void take_free(struct take *t);

/*
 * Read the take file at path ("-" is standard input), which must be a
 * regular file (a FIFO or a device is refused, without blocking).  On
 * success returns 0 and fills *t (take_free() it); err is "" or, if the
 * last line was cut short (no line end, too few fields) and left out, a
 * warning for the caller to show: "PATH:LINE: last row cut short; read
 * the N whole rows".  On failure returns -1, leaves *t empty and writes
 * one line, without newline, to err: "PATH:LINE: what" or
 * "PATH:LINE:COLUMN: what" where a line or column applies.
 */
int take_read(const char *path, struct take *t, char *err, size_t errlen);

/* Same, from an open stream; path only names it in messages. */
int take_read_stream(FILE *f, const char *path, struct take *t, char *err,
    size_t errlen);

/*
 * Write t to path ("-" is standard output): a file atomically, anything
 * else in place (see safe-output.h).  Returns 0, or -1 with a one-line
 * message in err.
 */
int take_write(const char *path, const struct take *t, char *err,
    size_t errlen);

/*
 * The same to an output already open (a command opens it before the
 * work, to fail early), which this closes or discards.
 */
int take_write_output(struct safe_output *o, const struct take *t,
    char *err, size_t errlen);

/*
 * Whether t would read back if written: 0, or -1 with why it would not
 * in why ("row 3: main_x is not a finite number").  take_write() refuses
 * such a take instead of leaving a broken file.
 */
int take_check(const struct take *t, char *why, size_t len);

/* Write t to an open stream; returns 0, or -1 if a write failed. */
int take_write_stream(FILE *f, const struct take *t);

/*
 * Format row i of a take with meta's t0 and rate, as take_write() writes
 * it but without trace columns or newline: "t,main_x,main_y,main_dir"
 * and, if reactor is non-NULL, the reactor's three, in the C locale.
 * Returns the length, or -1 with errno EINVAL (meta's rate or t0, or a
 * pose, is not one take_write() accepts) or ENOBUFS (len too small; a
 * row is always shorter than TAKE_LINE_MAX bytes).
 */
int take_format_row(char *buf, size_t len, const struct take *meta,
    size_t i, const struct pm_pose *main, const struct pm_pose *reactor);

/*
 * Format n more poses (a row's further reactors) as take_write() writes
 * them: ",x,y,dir" each, in the C locale.  The length, or -1 with errno
 * EINVAL (a pose is not finite, or beyond TAKE_STAGE_MAX) or ENOBUFS
 * (len too small).
 */
int take_format_poses(char *buf, size_t len, const struct pm_pose *p,
    size_t n);

/* Set t's own parameters (its # param: lines) in p, over what p holds. */
void take_apply_params(const struct take *t, struct pm_params *p);

/*
 * Set engine parameter name to value in t's parameters (replacing one of
 * that name).  0, or -1 if the engine has no such parameter, the value
 * is out of its range, or t holds TAKE_PARAMS_MAX already.
 */
int take_set_param(struct take *t, const char *name, double value);

/* The name of a mode as written in the trace column. */
const char *take_mode_name(enum pm_mode m);

#endif
