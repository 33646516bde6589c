/* SPDX-License-Identifier: ISC */
/*
 * panel-takes.h - the takes list as a panel of its own (htop's Panel is
 * the model): its state, its keys, and the listing it keeps of the
 * store.  ui-draw.c draws the list from this state alone.
 *
 * Call order:
 *	takes_panel_init(&p, store);
 *	takes_panel_relist(&p, budget, ...) when the list opens or changes;
 *	takes_panel_tick(&p) each tick: files not read yet, a few at a time;
 *	takes_panel_key(&p, key) for a moving key of the list;
 *	takes_panel_free(&p);
 */
#ifndef PANEL_TAKES_H
#define PANEL_TAKES_H

#include <stddef.h>

#include "keys.h"
#include "store.h"

#define TAKES_LIST_BUDGET 0.04	/* s of reading when the list opens */
#define TAKES_FILL_BUDGET 0.005	/* s of reading per tick after that */

struct takes_panel {
	struct store *store;	/* NULL: nothing listed */
	/*
	 * The listing, also the cache of what was read of each file, so
	 * listing again reads only new and changed files.
	 */
	struct store_entry *entries;
	size_t n;
	size_t sel;		/* the selected row */
	size_t top;		/* the first row shown */
	int page;		/* rows shown: the front end sets it */
	size_t pending;		/* entries not read yet */
};

void takes_panel_init(struct takes_panel *p, struct store *store);
void takes_panel_free(struct takes_panel *p);

/* List again within budget seconds.  0, or -1 with a message in err. */
int takes_panel_relist(struct takes_panel *p, double budget, char *err,
    size_t errlen);

/* Read some of the files not read yet. */
void takes_panel_tick(struct takes_panel *p);

/* The selected entry, or NULL if the list is empty. */
const struct store_entry *takes_panel_selected(const struct takes_panel *p);

/* Select the user's take called name, if it is listed. */
void takes_panel_select(struct takes_panel *p, const char *name);

/* Keep the selection on the list and in view. */
void takes_panel_scroll(struct takes_panel *p);

/* A moving key of the list (Up, PgDn, Home...): PANEL_HANDLED, or
   PANEL_IGNORED for any other. */
enum panel_result takes_panel_key(struct takes_panel *p, int key);

/*
 * The list's moving keys (keys.c binds them).  Its other keys, which
 * use the selected take or open a prompt about it, are the app's
 * (app.h).
 */
key_cmd takes_move;

#endif
