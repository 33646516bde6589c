/* SPDX-License-Identifier: ISC */
/*
 * panel-prompt.h - the prompt as a panel of its own: what it asks for,
 * its question, the line being edited (line-edit.h) and the histories
 * of names and of paths.  ui-draw.c draws it from this state alone;
 * the app does what the answer is for.
 *
 * Call order:
 *	prompt_panel_start(&p, what, initial) or prompt_panel_ask(...);
 *	prompt_panel_edit(&p, key) for each key of the line;
 *	prompt_panel_answer(&p, text, len) on Enter, or
 *	prompt_panel_cancel(&p) on Esc.
 */
#ifndef PANEL_PROMPT_H
#define PANEL_PROMPT_H

#include <stddef.h>

#include "keys.h"
#include "line-edit.h"

/* What a prompt's answer is for. */
enum prompt_for {
	PROMPT_NONE,
	PROMPT_SAVE,		/* save the take under review or the active one */
	PROMPT_RENAME,		/* rename the selected take */
	PROMPT_LOAD,		/* load a take file from a path */
	PROMPT_DELETE,		/* confirm deleting the selected take (y/n) */
	PROMPT_TRIM,		/* confirm writing the trimmed take (y/n) */
};

struct prompt_panel {
	enum prompt_for what;	/* PROMPT_NONE: no prompt is open */
	char ask[192];		/* a question naming its take, or "" */
	struct line_edit edit;
	struct line_history names, paths;
};

/* Open a prompt for what with initial selected (a name's history for a
   name, the paths' for a path). */
void prompt_panel_start(struct prompt_panel *p, enum prompt_for what,
    const char *initial);

/* Open a y/n prompt whose question names what it is about. */
void prompt_panel_ask(struct prompt_panel *p, enum prompt_for what,
    const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* Whether it takes y or n, anything else being no. */
int prompt_panel_confirms(const struct prompt_panel *p);

/* A key of the line: 1 if the editor took it. */
int prompt_panel_edit(struct prompt_panel *p, int key);

/*
 * Close it with the line as the answer, into text: a path's ~ made the
 * home's, a name typed as its file ("x.take") the name.  Returns what
 * the answer is for.
 */
enum prompt_for prompt_panel_answer(struct prompt_panel *p, char *text,
    size_t len);

/* Close it without an answer. */
void prompt_panel_cancel(struct prompt_panel *p);

/* A key of the line (keys.c binds it; Enter, Esc, y and n act on the
   answer, so they are the app's: app.h). */
key_cmd prompt_key;

#endif
