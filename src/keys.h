/* SPDX-License-Identifier: ISC */
/*
 * keys.h - every key of the interface, once: which mode it works in,
 * the function it runs, and how the panel, the ? overlay and the manual
 * name it (tmux's key-bindings.c with its notes is the model).
 *
 * app.c asks keys_find() what a key means in the modes that apply and
 * runs its command; ui-draw.c draws the panel's hints and the overlay
 * from the same table; tests/test-manual.c checks it against
 * puppetmaster(1).
 */
#ifndef KEYS_H
#define KEYS_H

#include <stddef.h>

/* Keys beyond plain characters, as the front end reports them. */
enum app_keycode {
	KEY_APP_UP = 0x1000, KEY_APP_DOWN, KEY_APP_LEFT, KEY_APP_RIGHT,
	KEY_APP_ENTER, KEY_APP_ESC, KEY_APP_BACKSPACE, KEY_APP_TAB,
	KEY_APP_HOME, KEY_APP_END, KEY_APP_DELETE, KEY_APP_F1, KEY_APP_F10,
	KEY_APP_PGUP, KEY_APP_PGDN,
};

/* Control characters, as the terminal sends them. */
#define KEY_CTRL(c)	((c) & 0x1f)

/* Where a key works.  The app tries several in turn (keys_find). */
enum key_mode {
	KEYS_ALWAYS,		/* every mode, even while recording */
	KEYS_MODES,		/* every mode, but not while recording */
	KEYS_DRIVE,		/* driving one character (play, record) */
	KEYS_DRIVE_BOTH,	/* recording both characters at once */
	KEYS_PLAY,
	KEYS_RECORD,		/* ready to record, or recording */
	KEYS_RECORD_READY,	/* before the first pass starts */
	KEYS_PATH_DONE,		/* sequential: the path recorded, the
				   reactor's pass not started */
	KEYS_REVIEW,		/* a recording is done */
	KEYS_REPLAY,
	KEYS_TAKES_UNSAVED,	/* the takes list, the active behaviour
				   not a saved take of the user's */
	KEYS_TAKES_SAVED,	/* the takes list, the active behaviour
				   saved already */
	KEYS_TAKES,
	KEYS_PROMPT,		/* typing a name or a path */
	KEYS_CONFIRM,		/* answering yes or no */
	KEYS_HELP,		/* the ? overlay is open */
	KEYS_NMODES
};

/* What a panel's key handler did with a key (htop's HandlerResult). */
enum panel_result {
	PANEL_IGNORED,		/* not the panel's: the caller's */
	PANEL_HANDLED,		/* done; the panel is drawn anew */
};

/*
 * A key's command (tmux's key bindings: a binding names the function it
 * runs).  It is handed the app the panels live in and the key pressed,
 * does what the key is for and says whether it took the key.
 */
struct app;
typedef enum panel_result key_cmd(struct app *, int key);

/*
 * One key.  Rows that share a hint follow each other: the first has the
 * label and help, the rest NULL.  A row with key 0 is a note (the mouse,
 * Ctrl-C) that the help shows and no key triggers.
 */
struct key_binding {
	enum key_mode mode;
	int key;		/* a character or an enum app_keycode */
	key_cmd *cmd;		/* NULL for a note */
	const char *label;	/* the keys as the panel names them */
	const char *help;	/* what they do, a few words */
};

extern const struct key_binding keys_table[];	/* ends with key -1 */

/*
 * What key does in the first of the nmodes modes that binds it; an upper
 * case letter no mode binds means what its lower case does.  NULL if
 * none.
 */
const struct key_binding *keys_find(const enum key_mode *modes,
    size_t nmodes, int key);

/* A key's name as the manual writes it: "Space", "Up", "w", "F1". */
const char *keys_name(int key, char *buf, size_t len);

/* A mode's heading in the help ("Play"; modes of one heading follow
   each other and share its lines) and its paragraph in the
   manual's Modes and keys ("PLAY"; "" for the keys of every mode). */
const char *keys_mode_title(enum key_mode m);
const char *keys_mode_manual(enum key_mode m);

/*
 * Whether the terminal reports the mouse (the front end says once it
 * knows; on by default): without one, the help and the hints leave out
 * the mouse's note.
 */
void keys_mouse(int on);

#define KEYS_LINE_MAX 160

/*
 * The ? overlay's text for a width of cols: one heading a mode, its
 * hints wrapped beneath.  Fills up to max lines; returns how many there
 * are in all.
 */
size_t keys_help_text(char (*lines)[KEYS_LINE_MAX], size_t max, int cols);

/*
 * The hints of the modes, "label help" two spaces apart, into buf: as
 * many whole ones as fit in cols columns (0: all of them).
 */
void keys_hints(const enum key_mode *modes, size_t nmodes, char *buf,
    size_t len, int cols);

#endif
