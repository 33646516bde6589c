/* SPDX-License-Identifier: ISC */
/*
 * panel-takes.c - the takes list's own state and keys (see
 * panel-takes.h).
 */
#include <limits.h>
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

/* The selected take, loaded into t; -1 (and a message) if none. */
static int
load_selected(struct app *a, struct take *t)
{
	const struct store_entry *e = takes_panel_selected(&a->takes);
	char err[PATH_MAX + 256];

	if (e == NULL)
		return -1;
	if (e->badname) {
		app_say(a, "%s: n renames it", e->error);
		return -1;
	}
	if (store_load_entry(a->sh.store, e, t, err, sizeof err) != 0) {
		app_say(a, "%s", err);
		return -1;
	}
	if (err[0] != '\0')	/* a last row cut short, left out */
		app_say(a, "%s", err);
	return 0;
}

/* Whether the selected take may be renamed or deleted; if not, why. */
static int
selected_writable(struct app *a, const char *done)
{
	const struct store_entry *e = takes_panel_selected(&a->takes);
	char err[PATH_MAX + 256];

	if (e == NULL)
		return 0;
	if (store_entry_writable(e, done, err, sizeof err) != 0) {
		app_say(a, "%s", err);
		return 0;
	}
	return 1;
}

/* Enter or v in the list: the selected take made active, or replayed. */
static enum panel_result
use_selected(struct app *a, int replay)
{
	const struct store_entry *e = takes_panel_selected(&a->takes);
	struct take t;

	if (load_selected(a, &t) != 0)
		return PANEL_HANDLED;
	if (replay)
		app_replay(a, &t, e->name);
	else if (app_activate(a, &t, e->name) == 0)
		app_play(a);
	take_free(&t);
	return PANEL_HANDLED;
}

enum panel_result
takes_use(struct app *a, int key)
{
	(void)key;
	return use_selected(a, 0);
}

enum panel_result
takes_replay(struct app *a, int key)
{
	(void)key;
	return use_selected(a, 1);
}

enum panel_result
takes_save_active(struct app *a, int key)
{
	(void)key;
	if (a->sh.active.n == 0)
		app_say(a, "no active behaviour to save");
	else
		prompt_panel_start(&a->prompt, PROMPT_SAVE, a->sh.active.name);
	return PANEL_HANDLED;
}

enum panel_result
takes_rename(struct app *a, int key)
{
	(void)key;
	if (selected_writable(a, "renamed"))
		prompt_panel_start(&a->prompt, PROMPT_RENAME,
		    takes_panel_selected(&a->takes)->name);
	return PANEL_HANDLED;
}

enum panel_result
takes_delete(struct app *a, int key)
{
	(void)key;
	if (selected_writable(a, "deleted"))
		prompt_panel_ask(&a->prompt, PROMPT_DELETE,
		    "delete %s? (y/n) ", takes_panel_selected(&a->takes)->name);
	return PANEL_HANDLED;
}

enum panel_result
takes_load(struct app *a, int key)
{
	(void)key;
	prompt_panel_start(&a->prompt, PROMPT_LOAD, "");
	return PANEL_HANDLED;
}

enum panel_result
takes_trim(struct app *a, int key)
{
	const struct store_entry *e = takes_panel_selected(&a->takes);

	(void)key;
	if (e == NULL)
		return PANEL_HANDLED;
	if (e->badname)
		app_say(a, "%s: n renames it", e->error);
	else
		app_trim_ask(a, e->name, e, 0);
	if (a->mode == MODE_TAKES)
		takes_panel_scroll(&a->takes);
	return PANEL_HANDLED;
}
