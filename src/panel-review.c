/* SPDX-License-Identifier: ISC */
/*
 * panel-review.c - the recording under review and its keys (see
 * panel-review.h).
 */
#include <stdio.h>
#include <string.h>

#include "panel-review.h"
#include "app.h"
#include "take-train.h"

void
review_panel_init(struct review_panel *p)
{
	take_init(&p->take);
	review_panel_start(p, "");
}

void
review_panel_free(struct review_panel *p)
{
	take_free(&p->take);
}

void
review_panel_start(struct review_panel *p, const char *name)
{
	take_free(&p->take);
	snprintf(p->name, sizeof p->name, "%s", name);
	p->saved = 0;
}

enum review_outcome
review_panel_drop(struct review_panel *p, struct store *s, char *err,
    size_t errlen)
{
	if (p->saved)
		return REVIEW_KEPT;
	return store_delete(s, p->name, err, errlen) != 0 ? REVIEW_FAILED :
	    REVIEW_DELETED;
}

int
review_panel_save_as(struct review_panel *p, struct store *s,
    const char *name, char *err, size_t errlen)
{
	if (store_rename(s, p->name, name, err, errlen) != 0)
		return -1;
	/* The store took the name, so it fits. */
	snprintf(p->name, sizeof p->name, "%.*s", STORE_NAME_MAX - 1, name);
	snprintf(p->take.name, sizeof p->take.name, "%.*s", STORE_NAME_MAX - 1,
	    name);
	p->saved = 1;
	return 0;
}

/*
 * Enter: the recording becomes the active behaviour and PLAY comes on
 * top; a take tuned on the way is saved again with what it plays.
 */
enum panel_result
review_accept(struct app *a, int key)
{
	struct take t = a->review.take;
	int tunes = take_tunes_now(&t, a->sh.train_flags);

	(void)key;
	take_init(&a->review.take);
	if (app_activate(a, &t, a->review.name) != 0) {
		/* Kept for a save or a retry. */
		a->review.take = t;
		return PANEL_HANDLED;
	}
	app_play(a);
	/* The recorder saved it untuned: save it with what it plays. */
	if (tunes && a->sh.active.tuned) {
		char err[PATH_MAX + 256];

		if (store_save(a->sh.store, a->review.name, &a->sh.active, 1,
		    err, sizeof err) != 0) {
			app_say(a, "accepted %s, tuned, but %s", a->review.name,
			    err);
			return PANEL_HANDLED;
		}
	}
	if (strcmp(a->sh.active.name, a->review.name) == 0)
		app_say(a, "accepted %s%s: play against it (saved)",
		    a->sh.active.name, a->sh.active_tuned ? ", tuned" : "");
	else
		app_say(a, "accepted %s%s: play against it (saved as %s)",
		    a->sh.active.name, a->sh.active_tuned ? ", tuned" : "",
		    a->review.name);
	return PANEL_HANDLED;
}

/*
 * x or r in review: the recording goes, unless s saved it as the user's;
 * then back to RECORD, saying which.
 */
static void
discard_review(struct app *a, int retry)
{
	char name[STORE_NAME_MAX], err[PATH_MAX + 256];
	enum review_outcome done;
	int saved;

	snprintf(name, sizeof name, "%s", a->review.name);
	done = review_panel_drop(&a->review, a->sh.store, err, sizeof err);
	saved = done == REVIEW_KEPT;
	app_record(a);
	if (done == REVIEW_FAILED)
		app_say(a, "%s", err);
	else if (retry)
		app_say(a, "retry: Space to record again%s%s%s", saved ?
		    " (" : "", saved ? name : "", saved ? " is kept)" : "");
	else if (saved)
		app_say(a, "%s is kept: x in the takes list deletes it", name);
	else
		app_say(a, "discarded %s", name);
}

enum panel_result
review_save(struct app *a, int key)
{
	(void)key;
	prompt_panel_start(&a->prompt, PROMPT_SAVE, "");
	return PANEL_HANDLED;
}

enum panel_result
review_discard(struct app *a, int key)
{
	(void)key;
	discard_review(a, 0);
	return PANEL_HANDLED;
}

enum panel_result
review_retry(struct app *a, int key)
{
	(void)key;
	discard_review(a, 1);
	return PANEL_HANDLED;
}

enum panel_result
review_trim(struct app *a, int key)
{
	(void)key;
	app_trim_ask(a, a->review.name, NULL, 1);
	return PANEL_HANDLED;
}
