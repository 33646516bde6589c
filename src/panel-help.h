/* SPDX-License-Identifier: ISC */
/*
 * panel-help.h - the ? overlay as a panel of its own: whether it is
 * open, where it is scrolled to, and its scrolling keys.  The front end
 * says how much of the text the terminal shows (help_panel_fit()), so
 * the keys scroll no further than the text goes; ui-draw.c draws the
 * key table's text from this state alone.
 */
#ifndef PANEL_HELP_H
#define PANEL_HELP_H

#include "keys.h"

struct help_panel {
	int on;			/* the overlay is shown */
	int top;		/* its first line shown */
	int max;		/* the last first line: lines less rows shown */
	int page;		/* the lines a page scrolls */
};

/* Open it at its first line, or close it. */
void help_panel_toggle(struct help_panel *h);

/* The text has lines lines, of which rows are shown. */
void help_panel_fit(struct help_panel *h, int lines, int rows);

/* A scrolling key (Up, Down, PgUp, PgDn): PANEL_HANDLED, else
   PANEL_IGNORED. */
enum panel_result help_panel_key(struct help_panel *h, int key);

/* The overlay's scrolling keys (keys.c binds them). */
key_cmd help_scroll;

#endif
