/* SPDX-License-Identifier: ISC */
/*
 * panel-play.c - PLAY's further reactors (see panel-play.h).
 */
#include <stdio.h>
#include <string.h>

#include "panel-play.h"
#include "take-train.h"

void
play_panel_free(struct play_panel *p)
{
	for (size_t i = 0; i < p->nextra; i++)
		pm_behavior_free(p->extra[i].beh);
	p->nextra = 0;
}

int
play_panel_add(struct play_panel *p, const struct take *t, const char *name,
    unsigned train_flags, char *err, size_t errlen)
{
	struct play_extra *e;
	enum pm_error pe;

	if (p->nextra >= PLAY_EXTRA_MAX) {
		snprintf(err, errlen, "at most %d more reactors",
		    PLAY_EXTRA_MAX);
		return -1;
	}
	if (t->reactor == NULL) {
		snprintf(err, errlen, "'%s' has no reactor: not a behaviour",
		    name);
		return -1;
	}
	e = &p->extra[p->nextra];
	memset(e, 0, sizeof *e);
	pe = take_train(t, train_flags, &e->beh);
	if (pe != PM_OK) {
		snprintf(err, errlen, "'%s': %s", name, pm_strerror(pe));
		return -1;
	}
	snprintf(e->name, sizeof e->name, "%s", name);
	p->nextra++;
	return 0;
}

const char *
play_panel_name(const struct play_panel *p, int who, const char *active)
{
	return who == 1 ? active : p->extra[who - 2].name;
}
