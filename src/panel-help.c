/* SPDX-License-Identifier: ISC */
/*
 * panel-help.c - the ? overlay's state and scrolling (see panel-help.h).
 */
#include "panel-help.h"
#include "app.h"

void
help_panel_toggle(struct help_panel *h)
{
	h->on = !h->on;
	h->top = 0;
}

/* Scroll by lines, within what the front end can show. */
static void
scroll(struct help_panel *h, int by)
{
	h->top += by;
	if (h->top > h->max)
		h->top = h->max;
	if (h->top < 0)
		h->top = 0;
}

void
help_panel_fit(struct help_panel *h, int lines, int rows)
{
	h->page = rows > 1 ? rows - 1 : 1;
	h->max = lines > rows ? lines - rows : 0;
	scroll(h, 0);
}

enum panel_result
help_panel_key(struct help_panel *h, int key)
{
	switch (key) {
	case KEY_APP_UP:
		scroll(h, -1);
		break;
	case KEY_APP_DOWN:
		scroll(h, 1);
		break;
	case KEY_APP_PGUP:
		scroll(h, -h->page);
		break;
	case KEY_APP_PGDN:
		scroll(h, h->page);
		break;
	default:
		return PANEL_IGNORED;
	}
	return PANEL_HANDLED;
}

enum panel_result
help_scroll(struct app *a, int key)
{
	return help_panel_key(&a->help, key);
}
