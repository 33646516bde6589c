/* SPDX-License-Identifier: ISC */
/*
 * line-edit.h - the one-line editor of every prompt, after tmux's status
 * prompt: the cursor moves with Left/Right, Home/End and Ctrl-A/E;
 * Backspace and Delete erase a character, Ctrl-U the line before the
 * cursor, Ctrl-W the word before it, Ctrl-K the rest; a value given to
 * start with is selected, so typing replaces it and a motion keeps it;
 * Up/Down go through the history; Tab completes a path.
 *
 * Call order:
 *	line_edit_start(&e, initial, &history);
 *	line_edit_key(&e, key) for each key until the caller's Enter/Esc;
 *	line_edit_done(&e): the text enters the history.
 */
#ifndef LINE_EDIT_H
#define LINE_EDIT_H

#include <stddef.h>

#define LINE_EDIT_MAX 256	/* bytes of the text, with the NUL */
#define LINE_HISTORY_MAX 16	/* lines remembered */

/* Lines entered before, newest last. */
struct line_history {
	char line[LINE_HISTORY_MAX][LINE_EDIT_MAX];
	int n;
};

struct line_edit {
	char buf[LINE_EDIT_MAX];
	size_t len, cur;	/* bytes; the cursor is before buf[cur] */
	int selected;		/* the start value, replaced by typing */
	struct line_history *history;	/* NULL: none */
	int at;			/* history line shown; n: the new one */
	char draft[LINE_EDIT_MAX];	/* the new line while in history */
};

/* Begin editing initial (selected if not empty) with history h. */
void line_edit_start(struct line_edit *e, const char *initial,
    struct line_history *h);

/*
 * One key: a printable character (typed), or an editing key (app.h's
 * KEY_APP_* and the control characters above).  Tab completes a path
 * (line_edit_complete()).  Returns 1 if the key was the editor's, 0 if
 * not (the caller's: Enter, Esc).
 */
int line_edit_key(struct line_edit *e, int key);

/* The text entered, added to the history (not twice in a row). */
void line_edit_done(struct line_edit *e);

/*
 * Path text with a leading "~/" or "~" made $HOME's, into out.  Without
 * a HOME it is copied as it is.
 */
void line_edit_expand(const char *text, char *out, size_t len);

/*
 * Complete the path before the cursor (after ~ expansion) to the files
 * there: one match whole ('/' after a folder), several to what they
 * share.  Returns how many matched.
 */
int line_edit_complete(struct line_edit *e);

#endif
