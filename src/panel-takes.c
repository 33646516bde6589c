/* SPDX-License-Identifier: ISC */
/*
 * panel-takes.c - the takes list's own state and keys (see
 * panel-takes.h).
 */
#include <stdlib.h>
#include <string.h>

#include "panel-takes.h"
#include "app.h"

void
takes_panel_init(struct takes_panel *p, struct store *store)
{
	memset(p, 0, sizeof *p);
	p->store = store;
	p->page = 10;
}

void
takes_panel_free(struct takes_panel *p)
{
	free(p->entries);
	p->entries = NULL;
	p->n = 0;
}

void
takes_panel_scroll(struct takes_panel *p)
{
	size_t page = p->page > 0 ? (size_t)p->page : 1;

	if (p->sel >= p->n)
		p->sel = p->n > 0 ? p->n - 1 : 0;
	if (p->sel < p->top)
		p->top = p->sel;
	else if (p->sel >= p->top + page)
		p->top = p->sel - page + 1;
	if (p->top + page > p->n)
		p->top = p->n > page ? p->n - page : 0;
}

int
takes_panel_relist(struct takes_panel *p, double budget, char *err,
    size_t errlen)
{
	size_t left = 0;
	int rc;

	if (p->store == NULL)
		return 0;
	rc = store_relist(p->store, &p->entries, &p->n, budget, err, errlen);
	for (size_t i = 0; i < p->n; i++)
		left += p->entries[i].pending != 0;
	p->pending = left;
	takes_panel_scroll(p);
	return rc;
}

void
takes_panel_tick(struct takes_panel *p)
{
	if (p->pending > 0)
		p->pending = store_fill(p->store, p->entries, p->n,
		    TAKES_FILL_BUDGET);
}

const struct store_entry *
takes_panel_selected(const struct takes_panel *p)
{
	return p->sel < p->n ? &p->entries[p->sel] : NULL;
}

void
takes_panel_select(struct takes_panel *p, const char *name)
{
	for (size_t i = 0; i < p->n; i++)
		if (!p->entries[i].bundled &&
		    strcmp(p->entries[i].name, name) == 0) {
			p->sel = i;
			takes_panel_scroll(p);
			return;
		}
}

enum panel_result
takes_panel_key(struct takes_panel *p, int key)
{
	size_t page = p->page > 1 ? (size_t)p->page - 1 : 1, step;

	switch (key) {
	case KEY_APP_UP:
	case KEY_APP_PGUP:
		step = key == KEY_APP_UP ? 1 : page;
		p->sel = p->sel > step ? p->sel - step : 0;
		break;
	case KEY_APP_DOWN:
	case KEY_APP_PGDN:
		step = key == KEY_APP_DOWN ? 1 : page;
		if (p->n > 0)
			p->sel = p->sel + step < p->n ? p->sel + step :
			    p->n - 1;
		break;
	case KEY_APP_HOME:
		p->sel = 0;
		break;
	case KEY_APP_END:
		p->sel = p->n > 0 ? p->n - 1 : 0;
		break;
	default:
		return PANEL_IGNORED;
	}
	takes_panel_scroll(p);
	return PANEL_HANDLED;
}

enum panel_result
takes_move(struct app *a, int key)
{
	return takes_panel_key(&a->takes, key);
}
