/* SPDX-License-Identifier: ISC */
/*
 * panel-review.h - a finished recording under review as a panel of its
 * own: the take, its name in the store, and whether the user saved it.
 * What it keeps and what it deletes is decided here; its keys are the
 * app's (app.h), since accepting it makes it the active behaviour and
 * each of them puts another panel on top.
 */
#ifndef PANEL_REVIEW_H
#define PANEL_REVIEW_H

#include <stddef.h>

#include "store.h"
#include "take.h"

struct review_panel {
	struct take take;		/* the finished recording */
	char name[STORE_NAME_MAX];	/* its store name (rec-...) */
	int saved;			/* s named it: it is the user's now */
};

void review_panel_init(struct review_panel *p);
void review_panel_free(struct review_panel *p);

/* A new recording, not saved yet, to be written under name. */
void review_panel_start(struct review_panel *p, const char *name);

/* What x or r did with the recording in the store. */
enum review_outcome {
	REVIEW_DELETED,		/* it was the recorder's: it is gone */
	REVIEW_KEPT,		/* s saved it as the user's: it stays */
	REVIEW_FAILED,		/* it could not be deleted: see err */
};

/* x or r: the recording goes from the store unless s saved it. */
enum review_outcome review_panel_drop(struct review_panel *p,
    struct store *s, char *err, size_t errlen);

/* s: the recording renamed to name in the store, the user's from now.
   0, or -1 with a message in err. */
int review_panel_save_as(struct review_panel *p, struct store *s,
    const char *name, char *err, size_t errlen);

#endif
