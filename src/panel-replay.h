/* SPDX-License-Identifier: ISC */
/*
 * panel-replay.h - REPLAY as a panel of its own: the take played back,
 * where in it, how fast, and its keys.  ui-draw.c draws its line from
 * this state alone; the header names what it replays.
 *
 * Call order:
 *	replay_panel_init(&p);
 *	replay_panel_start(&p, &take, name) when a replay begins;
 *	replay_panel_tick(&p, &main, &reactor) each tick;
 *	replay_panel_free(&p);
 */
#ifndef PANEL_REPLAY_H
#define PANEL_REPLAY_H

#include "keys.h"
#include "take.h"

struct replay_panel {
	struct take take;	/* what is replayed, under its own name */
	double pos;		/* row, fractional */
	double speed;		/* 0.25 .. 4 */
	int paused;
};

void replay_panel_init(struct replay_panel *p);
void replay_panel_free(struct replay_panel *p);

/* Replay take t (moved in, t left empty) from its start: 0, or -1 if
   it has no rows. */
int replay_panel_start(struct replay_panel *p, struct take *t,
    const char *name);

/* One tick on; the poses it shows into main and reactor. */
void replay_panel_tick(struct replay_panel *p, struct pm_pose *main,
    struct pm_pose *reactor);

/* The keys of REPLAY (keys.c binds them). */
key_cmd replay_pause, replay_step_back, replay_step_on, replay_faster,
    replay_slower, replay_second_back, replay_second_on, replay_to_start,
    replay_to_end;

#endif
