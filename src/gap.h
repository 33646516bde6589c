/* SPDX-License-Identifier: ISC */
/*
 * gap.h - a tracker's dropout while recording, so it is not learned as
 * the character standing still.  Rows go through gap_row(): while a
 * character is lost they are held back; if it is seen again within
 * GAP_ROWS rows, the held rows are bridged with a straight line from the
 * last pose seen to the new one; if not, they are passed on marked lost
 * (TAKE_LOST_MAIN, TAKE_LOST_REACTOR), as are the rows after, until it is
 * back.  A character lost before it was ever seen is marked from the
 * start: there is no pose to bridge from.  Shared by the interface's
 * recorder and the headless mode.
 */
#ifndef GAP_H
#define GAP_H

#include "engine/puppetmaster.h"

#define GAP_ROWS 20		/* a short dropout: up to 0.5 s at 40 Hz */

/* Where rows go once decided; reactor may be NULL (no reactor). */
typedef void gap_emit(void *ctx, const struct pm_pose *main,
    const struct pm_pose *reactor, unsigned lost);

struct gap {
	struct pm_pose main[GAP_ROWS], reactor[GAP_ROWS];
	unsigned char lost[GAP_ROWS];
	int n, gone_long;
	unsigned seen;			/* TAKE_LOST_* of those seen so far */
	int with_reactor;		/* as the rows came */
	struct pm_pose last_main, last_reactor;	/* last row passed on */
};

/* An empty gap state. */
void gap_init(struct gap *g);

/*
 * One row; lost says who is lost to the tracker now.  reactor may be NULL
 * for a recording without one.
 */
void gap_row(struct gap *g, const struct pm_pose *main,
    const struct pm_pose *reactor, unsigned lost, gap_emit *emit, void *ctx);

/* The recording ends: rows still held back are passed on marked. */
void gap_finish(struct gap *g, gap_emit *emit, void *ctx);

#endif
