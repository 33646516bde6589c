/* SPDX-License-Identifier: ISC */
/*
 * keys.c - the interface's keys, one table (see keys.h), and the texts
 * made from it.
 */
#include <stdio.h>
#include <string.h>

#include "app.h"
#include "keys.h"

#define K(m, k, act, label, help) { KEYS_##m, k, ACT_##act, label, help }
#define ALSO(m, k, act) { KEYS_##m, k, ACT_##act, NULL, NULL }

const struct key_binding keys_table[] = {
	K(ALWAYS, '?', HELP, "? F1", "help"),
	ALSO(ALWAYS, KEY_APP_F1, HELP),
	K(ALWAYS, 'X', QUIT, "X F10", "quit"),
	ALSO(ALWAYS, KEY_APP_F10, QUIT),
	K(ALWAYS, 0, NONE, "Ctrl-C", "quits too"),
	K(ALWAYS, 'T', TRAIL, "T", "trail"),

	K(MODES, 'p', PLAY, "p 1 Esc", "play"),
	ALSO(MODES, '1', PLAY),
	ALSO(MODES, KEY_APP_ESC, PLAY),
	K(MODES, 'r', RECORD, "r 2", "record"),
	ALSO(MODES, '2', RECORD),
	K(MODES, 'v', REPLAY, "v 3", "replay"),
	ALSO(MODES, '3', REPLAY),
	K(MODES, 't', TAKES, "t 4", "takes"),
	ALSO(MODES, '4', TAKES),

	K(DRIVE, KEY_APP_UP, WALK_N, "arrows/WASD", "move"),
	ALSO(DRIVE, KEY_APP_LEFT, WALK_W),
	ALSO(DRIVE, KEY_APP_DOWN, WALK_S),
	ALSO(DRIVE, KEY_APP_RIGHT, WALK_E),
	ALSO(DRIVE, 'w', WALK_N),
	ALSO(DRIVE, 'a', WALK_W),
	ALSO(DRIVE, 's', WALK_S),
	ALSO(DRIVE, 'd', WALK_E),
	K(DRIVE, 'q', TURN_LEFT, "Q/E", "turn"),
	ALSO(DRIVE, 'e', TURN_RIGHT),
	K(DRIVE, 0, NONE, "mouse", "walk to the pointer"),

	K(DRIVE_BOTH, 'w', WALK_N, "WASD+Q/E", "main"),
	ALSO(DRIVE_BOTH, 'a', WALK_W),
	ALSO(DRIVE_BOTH, 's', WALK_S),
	ALSO(DRIVE_BOTH, 'd', WALK_E),
	ALSO(DRIVE_BOTH, 'q', TURN_LEFT),
	ALSO(DRIVE_BOTH, 'e', TURN_RIGHT),
	K(DRIVE_BOTH, KEY_APP_UP, REACTOR_WALK_N, "arrows+,/.", "reactor"),
	ALSO(DRIVE_BOTH, KEY_APP_LEFT, REACTOR_WALK_W),
	ALSO(DRIVE_BOTH, KEY_APP_DOWN, REACTOR_WALK_S),
	ALSO(DRIVE_BOTH, KEY_APP_RIGHT, REACTOR_WALK_E),
	ALSO(DRIVE_BOTH, ',', REACTOR_TURN_LEFT),
	ALSO(DRIVE_BOTH, '.', REACTOR_TURN_RIGHT),

	K(PLAY, ' ', RESTART, "Space", "restart the reactor"),

	K(RECORD, ' ', REC_SPACE, "Space", "start/stop"),
	K(RECORD_READY, KEY_APP_TAB, REC_KIND, "Tab",
	    "sequential/simultaneous"),
	K(PATH_DONE, 'x', DISCARD_PATH, "x", "discard the path"),

	K(REVIEW, KEY_APP_ENTER, ACCEPT, "Enter", "accept and play"),
	K(REVIEW, 'r', RETRY, "r", "retry"),
	K(REVIEW, 's', SAVE_REVIEW, "s", "save as"),
	K(REVIEW, 'x', DISCARD, "x", "discard"),
	K(REVIEW, 'i', TRIM_REVIEW, "i", "trim pauses"),

	K(REPLAY, ' ', PAUSE, "Space", "pause"),
	K(REPLAY, ',', STEP_BACK, ",/.", "step"),
	ALSO(REPLAY, '.', STEP_ON),
	K(REPLAY, '+', FASTER, "+/-", "speed (= is +)"),
	ALSO(REPLAY, '=', FASTER),
	ALSO(REPLAY, '-', SLOWER),
	K(REPLAY, KEY_APP_LEFT, SECOND_BACK, "Left/Right", "1 s"),
	ALSO(REPLAY, KEY_APP_RIGHT, SECOND_ON),
	K(REPLAY, KEY_APP_HOME, TO_START, "Home/End", "either end"),
	ALSO(REPLAY, KEY_APP_END, TO_END),

	K(TAKES, KEY_APP_ENTER, USE, "Enter", "use"),
	K(TAKES, 'v', REPLAY_SELECTED, "v", "replay"),
	K(TAKES, 's', SAVE_ACTIVE, "s", "save active"),
	K(TAKES, 'n', RENAME, "n", "rename"),
	K(TAKES, 'x', DELETE, "x/Delete", "delete"),
	ALSO(TAKES, KEY_APP_DELETE, DELETE),
	K(TAKES, 'l', LOAD, "l", "load a file"),
	K(TAKES, 'i', TRIM_SELECTED, "i", "trim pauses"),
	/* Last, so the ? overlay still fits 80x24. */
	K(TAKES, KEY_APP_UP, SELECT_UP, "Up/Down/PgUp/PgDn/Home/End",
	    "move"),
	ALSO(TAKES, KEY_APP_DOWN, SELECT_DOWN),
	ALSO(TAKES, KEY_APP_PGUP, SELECT_PAGE_UP),
	ALSO(TAKES, KEY_APP_PGDN, SELECT_PAGE_DOWN),
	ALSO(TAKES, KEY_APP_HOME, SELECT_FIRST),
	ALSO(TAKES, KEY_APP_END, SELECT_LAST),

	K(PROMPT, KEY_APP_ENTER, PROMPT_DONE, "Enter", "done"),
	K(PROMPT, KEY_APP_ESC, PROMPT_CANCEL, "Esc", "cancel"),
	K(PROMPT, KEY_APP_TAB, PROMPT_EDIT, "Tab", "complete"),
	K(PROMPT, KEY_APP_UP, PROMPT_EDIT, "Up/Down", "history"),
	ALSO(PROMPT, KEY_APP_DOWN, PROMPT_EDIT),
	K(PROMPT, KEY_APP_LEFT, PROMPT_EDIT, "Left/Right/Home/End", "move"),
	ALSO(PROMPT, KEY_APP_RIGHT, PROMPT_EDIT),
	ALSO(PROMPT, KEY_APP_HOME, PROMPT_EDIT),
	ALSO(PROMPT, KEY_APP_END, PROMPT_EDIT),
	K(PROMPT, KEY_CTRL('a'), PROMPT_EDIT, "Ctrl-A/Ctrl-E", "either end"),
	ALSO(PROMPT, KEY_CTRL('e'), PROMPT_EDIT),
	K(PROMPT, KEY_APP_BACKSPACE, PROMPT_EDIT,
	    "Backspace/Delete/Ctrl-U/Ctrl-W/Ctrl-K", "erase"),
	ALSO(PROMPT, KEY_APP_DELETE, PROMPT_EDIT),
	ALSO(PROMPT, KEY_CTRL('u'), PROMPT_EDIT),
	ALSO(PROMPT, KEY_CTRL('w'), PROMPT_EDIT),
	ALSO(PROMPT, KEY_CTRL('k'), PROMPT_EDIT),

	K(CONFIRM, 'y', YES, "y", "yes"),
	K(CONFIRM, 'n', NO, "n/Esc", "no"),
	ALSO(CONFIRM, KEY_APP_ESC, NO),

	K(HELP, KEY_APP_UP, SCROLL_UP, "Up/Down", "scroll"),
	ALSO(HELP, KEY_APP_DOWN, SCROLL_DOWN),
	K(HELP, KEY_APP_PGUP, PAGE_UP, "PgUp/PgDn", "a page"),
	ALSO(HELP, KEY_APP_PGDN, PAGE_DOWN),
	K(HELP, 0, NONE, "any other key", "closes the help"),

	{ KEYS_NMODES, -1, ACT_NONE, NULL, NULL }
};

static const struct {
	const char *title, *manual;
} modes[KEYS_NMODES] = {
	[KEYS_ALWAYS] = { "Any time", "" },
	[KEYS_MODES] = { "Modes", "" },
	[KEYS_DRIVE] = { "Driving", "PLAY" },
	[KEYS_DRIVE_BOTH] = { "Both at once", "RECORD" },
	[KEYS_PLAY] = { "Play", "PLAY" },
	[KEYS_RECORD] = { "Record", "RECORD" },
	[KEYS_RECORD_READY] = { "Record", "RECORD" },
	[KEYS_PATH_DONE] = { "Record", "RECORD" },
	[KEYS_REVIEW] = { "Review", "RECORD" },
	[KEYS_REPLAY] = { "Replay", "REPLAY" },
	[KEYS_TAKES] = { "Takes", "TAKES" },
	[KEYS_PROMPT] = { "Prompts", "Prompts" },
	[KEYS_CONFIRM] = { "Prompts", "Prompts" },
	[KEYS_HELP] = { "This help", "Help" },
};

const char *
keys_mode_title(enum key_mode m)
{
	return modes[m].title;
}

const char *
keys_mode_manual(enum key_mode m)
{
	return modes[m].manual;
}

static int mouse = 1;

void
keys_mouse(int on)
{
	mouse = on;
}

/* Whether b is shown in the hints and the help. */
static int
shown(const struct key_binding *b)
{
	return b->label != NULL && (mouse || b->key != 0 ||
	    strcmp(b->label, "mouse") != 0);
}

static const struct key_binding *
find_in(enum key_mode m, int key)
{
	for (const struct key_binding *b = keys_table; b->key != -1; b++)
		if (b->mode == m && b->key == key && key != 0)
			return b;
	return NULL;
}

const struct key_binding *
keys_find(const enum key_mode *m, size_t n, int key)
{
	const struct key_binding *b = NULL;

	for (size_t i = 0; i < n && b == NULL; i++)
		b = find_in(m[i], key);
	/* Caps Lock or Shift on W, A, S, D and the rest: a capital means
	   the same as its small letter unless it is bound itself. */
	if (b == NULL && key >= 'A' && key <= 'Z')
		for (size_t i = 0; i < n && b == NULL; i++)
			b = find_in(m[i], key - 'A' + 'a');
	return b;
}

const char *
keys_name(int key, char *buf, size_t len)
{
	static const struct {
		int key;
		const char *name;
	} names[] = {
		{ ' ', "Space" }, { KEY_APP_UP, "Up" }, { KEY_APP_DOWN, "Down" },
		{ KEY_APP_LEFT, "Left" }, { KEY_APP_RIGHT, "Right" },
		{ KEY_APP_ENTER, "Enter" }, { KEY_APP_ESC, "Esc" },
		{ KEY_APP_BACKSPACE, "Backspace" }, { KEY_APP_TAB, "Tab" },
		{ KEY_APP_HOME, "Home" }, { KEY_APP_END, "End" },
		{ KEY_APP_DELETE, "Delete" }, { KEY_APP_F1, "F1" },
		{ KEY_APP_F10, "F10" }, { KEY_APP_PGUP, "PgUp" },
		{ KEY_APP_PGDN, "PgDn" },
	};

	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
		if (names[i].key == key)
			return names[i].name;
	if (key > 0 && key < 0x20)
		snprintf(buf, len, "Ctrl-%c", key + '@');
	else
		snprintf(buf, len, "%c", key > 0x20 && key < 0x7f ? key : '?');
	return buf;
}

/* How much add_hint() adds to buf: its format, counted. */
static size_t
hint_width(const char *buf, const struct key_binding *b)
{
	return (buf[0] ? 2 : 0) + strlen(b->label) + 1 + strlen(b->help);
}

/* Append "label help" to buf, two spaces after what is there. */
static void
add_hint(char *buf, size_t len, const struct key_binding *b)
{
	size_t l = strlen(buf);

	snprintf(buf + l, len - l, "%s%s %s", l > 0 ? "  " : "", b->label,
	    b->help);
}

void
keys_hints(const enum key_mode *m, size_t n, char *buf, size_t len, int cols)
{
	buf[0] = '\0';
	for (size_t i = 0; i < n; i++)
		for (const struct key_binding *b = keys_table; b->key != -1;
		    b++) {
			if (b->mode != m[i] || !shown(b))
				continue;
			/* Whole hints only: a label cut from its help reads
			   as a key that does nothing ("?" lists them all). */
			if (cols > 0 &&
			    strlen(buf) + hint_width(buf, b) > (size_t)cols)
				return;
			add_hint(buf, len, b);
		}
}

#define TITLE_WIDTH 14	/* the headings' column in the help */

/*
 * Where to break hint to fit width: before its last space, or after its
 * last '/', within width; at width if it has neither.
 */
static size_t
wrap_point(const char *hint, size_t width)
{
	for (size_t i = width; i > 0; i--) {
		if (hint[i] == ' ')
			return i;
		if (hint[i - 1] == '/')
			return i;
	}
	return width;
}

size_t
keys_help_text(char (*lines)[KEYS_LINE_MAX], size_t max, int cols)
{
	size_t n = 0;
	char line[KEYS_LINE_MAX], hint[KEYS_LINE_MAX];

	if (cols > KEYS_LINE_MAX - 1)
		cols = KEYS_LINE_MAX - 1;
	for (int m = 0; m < KEYS_NMODES; m++) {
		/* A mode under the heading before goes on with its line. */
		if (m > 0 && strcmp(modes[m].title, modes[m - 1].title) == 0)
			n--;
		else
			snprintf(line, sizeof line, "%-*s", TITLE_WIDTH,
			    modes[m].title);
		for (const struct key_binding *b = keys_table; b->key != -1;
		    b++) {
			if (b->mode != (enum key_mode)m || !shown(b))
				continue;
			hint[0] = '\0';
			add_hint(hint, sizeof hint, b);
			/* A hint that does not fit goes on a line of its own
			   beneath, unless the line holds none yet. */
			if ((int)strlen(line) > TITLE_WIDTH &&
			    strlen(line) + 2 + strlen(hint) > (size_t)cols) {
				if (n < max)
					memcpy(lines[n], line, sizeof line);
				n++;
				snprintf(line, sizeof line, "%-*s", TITLE_WIDTH,
				    "");
			}
			/* One too long for a line alone wraps at a space or
			   after a '/': no word is cut at the box's edge. */
			while ((int)strlen(line) == TITLE_WIDTH &&
			    TITLE_WIDTH + (int)strlen(hint) > cols) {
				size_t cut = wrap_point(hint,
				    (size_t)(cols - TITLE_WIDTH));

				snprintf(line + TITLE_WIDTH, sizeof line -
				    TITLE_WIDTH, "%.*s", (int)cut, hint);
				if (n < max)
					memcpy(lines[n], line, sizeof line);
				n++;
				memmove(hint, hint + cut + (hint[cut] == ' '),
				    strlen(hint + cut + (hint[cut] == ' ')) + 1);
				snprintf(line, sizeof line, "%-*s", TITLE_WIDTH,
				    "");
			}
			snprintf(line + strlen(line), sizeof line -
			    strlen(line), "%s%s", (int)strlen(line) >
			    TITLE_WIDTH ? "  " : "", hint);
		}
		if (n < max)
			memcpy(lines[n], line, sizeof line);
		n++;
	}
	return n;
}
