/* SPDX-License-Identifier: ISC */
/*
 * session.h - one live session, shared by the interface (app.c) and the
 * headless mode (headless.c): the reactors the engine plays (a cast),
 * which characters a tracker has lost and for how long, and the
 * recording, written as it goes (recorder.h) with a tracker's dropouts
 * bridged or marked (gap.h).  The front ends keep their modes and
 * prompts on top of it; what a session does is the same in both.
 *
 * Call order:
 *	session_init(&s, rate, stage_w, stage_h);
 *	session_cast(&s, behaviours, n);	the reactors, if any
 *	session_record_open(&s, path, ...);	if recording
 *	session_outputs(&s, out, n);		the outputs, if any
 *	each tick: session_seen()/session_lost() as inputs say,
 *		session_tick(); session_step(&s, &main) for the reactors;
 *		session_show(&s, ...) to the outputs;
 *		session_record_row(&s, ...) if recording
 *	session_record_close(&s, ...);
 *	session_finish(&s);
 */
#ifndef SESSION_H
#define SESSION_H

#include <stddef.h>

#include "engine/puppetmaster.h"
#include "gap.h"
#include "output.h"
#include "recorder.h"
#include "take.h"

#define SESSION_REACTORS_MAX	(TAKE_EXTRA_MAX + 1)
#define SESSION_MSG_MAX		256
#define SESSION_SPACING		3.0	/* reactors keep this far apart */

struct session {
	double rate, stage_w, stage_h;
	long hold;			/* a lost character is shown this many
					   ticks, holding its last pose
					   (session_set_hold(); 2 s) */

	/* The reactors: the cast plays behaviours the caller owns. */
	struct pm_cast *cast;		/* NULL: none synthesised */
	size_t nreactors;
	struct pm_pose reactor[SESSION_REACTORS_MAX];	/* after a step */
	struct pm_step_info info[SESSION_REACTORS_MAX];

	int lost[2];			/* main, reactor: lost to a tracker */
	long lost_for[2];		/* ticks since */

	/* The recording. */
	struct recorder *rec;
	struct gap gap;
	size_t nextra;			/* further reactors it records */
	/* Their poses, held back as long as the gap holds its rows. */
	struct pm_pose held[GAP_ROWS + 1][TAKE_EXTRA_MAX];
	size_t held_first, held_n;
	size_t rows_max;		/* the take limit (TAKE_ROWS_MAX);
					   tests lower it */
	char message[SESSION_MSG_MAX];	/* why the recording stopped, or "" */
	int failure_said;		/* the recorder's error was returned */
	size_t written;			/* rows on disk when it was closed */

	/* The outputs, the caller's: fed by session_show(). */
	struct output *out;
	int nout;
};

/* An empty session on a stage: no reactors, nobody lost, no recording. */
void session_init(struct session *s, double rate, double stage_w,
    double stage_h);

/* Close any recording (what was written stays) and free the cast. */
void session_finish(struct session *s);

/*
 * The reactors are n behaviours (b[0] first; n may be 0 for none), each
 * starting afresh; they stay the caller's and must outlive the cast.
 * 0, or -1 with the reason in s->message (the session has none then).
 */
int session_cast(struct session *s, struct pm_behavior *const *b,
    size_t n);

/* Start every reactor afresh.  0, or -1 with s->message. */
int session_restart(struct session *s);

/*
 * One tick of the reactors answering main: s->reactor[0 .. nreactors)
 * and s->info receive where they went.  Nothing if there are none.
 */
void session_step(struct session *s, const struct pm_pose *main);

/* A tracker saw (who: 0 main, 1 reactor) again, or lost it. */
void session_seen(struct session *s, int who);
void session_lost(struct session *s, int who);

/* One tick passed: the lost are lost for longer. */
void session_tick(struct session *s);

/*
 * A lost character is shown for seconds (2 by default), counted in
 * ticks: seconds times the rate, rounded to the nearest tick.
 */
void session_set_hold(struct session *s, double seconds);

/* Whether who is lost and has been for the hold's ticks: not shown. */
int session_hidden(const struct session *s, int who);

/*
 * Feed the n outputs out (opened by output_open_spec(); they stay the
 * caller's, to close) from now on; n 0 for none.
 */
void session_outputs(struct session *s, struct output *out, int n);

/*
 * One tick to the outputs, after the reactors have stepped: main, the
 * reactor (NULL for none shown) and the nmore further reactors more,
 * each marked lost as the trackers say.  An output that cannot take it
 * now drops it (counted); the message of one that ended for good on
 * this tick ("NAME: why"), so it is said once, or NULL.
 */
const char *session_show(struct session *s, const struct pm_pose *main,
    const struct pm_pose *reactor, const struct pm_pose *more,
    size_t nmore);

/* Ticks and packets the outputs dropped, together. */
long session_output_drops(const struct session *s);

/*
 * Record to path from now on: rows with the reactor if flags has
 * RECORDER_REACTOR, and the cast's nextra further reactors after it
 * (recorder_open()'s flags).  name names the take.  0, or -1 with a
 * message in err.
 */
int session_record_open(struct session *s, const char *path,
    const char *name, unsigned flags, size_t nextra, char *err,
    size_t errlen);

/* Whether a recording is going on. */
int session_recording(const struct session *s);

/*
 * One recorded row: main, the reactor (NULL without) and the further
 * reactors as last stepped.  tracked says whose poses come from a
 * tracker (TAKE_LOST_MAIN, TAKE_LOST_REACTOR): of those, the lost ones'
 * dropouts are bridged or marked.  A recording that would pass the take
 * limit stops one row before it, keeping what it has, with the reason in
 * s->message.  The recorder's error, on the row it stopped at (a full
 * disk: recorder.h), and NULL on every other, so it is said once.
 */
const char *session_record_row(struct session *s, const struct pm_pose *main,
    const struct pm_pose *reactor, unsigned tracked);

/* Rows recorded so far, counting those a dropout holds back. */
size_t session_record_rows(const struct session *s);

/*
 * End the recording: rows held back go out marked, and the file is
 * closed (the recorder's *into, if not NULL, gets the whole take);
 * s->written is how many rows the file holds.  With discard_empty, a
 * recording of no rows is discarded instead (recorder_discard()) and 1
 * returned.  0, or -1 with a message in err.
 */
int session_record_close(struct session *s, struct take *into,
    int discard_empty, char *err, size_t errlen);

#endif
