/* SPDX-License-Identifier: ISC */
/*
 * panel-play.h - PLAY as a panel of its own: the reactors playing
 * besides the active behaviour's, and what the engine did on its last
 * step.  The app casts them in the session (the active behaviour's
 * first); ui-draw.c draws them and their legend from this state.
 */
#ifndef PANEL_PLAY_H
#define PANEL_PLAY_H

#include <stddef.h>

#include "engine/puppetmaster.h"
#include "take.h"

#define PLAY_EXTRA_MAX 8	/* reactors besides the active behaviour's */

/* A further reactor, with its own behaviour, answering the same main. */
struct play_extra {
	char name[TAKE_NAME_MAX];
	struct pm_behavior *beh;
	struct pm_pose pose;
};

struct play_panel {
	struct play_extra extra[PLAY_EXTRA_MAX];
	size_t nextra;
	struct pm_step_info info;	/* the active behaviour's last step */
};

void play_panel_free(struct play_panel *p);

/*
 * Add a reactor playing behaviour t under name, trained with
 * train_flags (take_train()'s; t is left as it is).  0, or -1 with a
 * message in err.
 */
int play_panel_add(struct play_panel *p, const struct take *t,
    const char *name, unsigned train_flags, char *err, size_t errlen);

/* Reactor who's name in the legend (1 the active behaviour's, called
   active; 2 on the further ones). */
const char *play_panel_name(const struct play_panel *p, int who,
    const char *active);

#endif
