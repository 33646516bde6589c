/* SPDX-License-Identifier: ISC */
/*
 * panel-review.c - the recording under review (see panel-review.h).
 */
#include <stdio.h>

#include "panel-review.h"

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
