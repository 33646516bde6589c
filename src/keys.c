/* SPDX-License-Identifier: ISC */
/*
 * keys.c - the interface's keys, one table (see keys.h), the texts made
 * from it, and app_key(), which runs a key's command.  The commands are
 * the panels' and the app's; none of them calls back in here, so no
 * source file calls another in a circle (tests/no-cycles.sh).
 */
#include <stdio.h>
#include <string.h>

#include "app.h"
#include "keys.h"

#define K(m, k, cmd, label, help) { KEYS_##m, k, cmd, label, help }
#define ALSO(m, k, cmd) { KEYS_##m, k, cmd, NULL, NULL }

const struct key_binding keys_table[] = {
	K(ALWAYS, '?', app_help, "? F1", "help"),
	ALSO(ALWAYS, KEY_APP_F1, app_help),
	K(ALWAYS, 'X', app_quit, "X F10", "quit"),
	ALSO(ALWAYS, KEY_APP_F10, app_quit),
	K(ALWAYS, 0, NULL, "Ctrl-C", "quits too"),
	K(ALWAYS, 'T', app_trail, "T", "trail"),

	K(MODES, 'p', app_to_play, "p 1 Esc", "play"),
	ALSO(MODES, '1', app_to_play),
	ALSO(MODES, KEY_APP_ESC, app_to_play),
	K(MODES, 'r', app_to_record, "r 2", "record"),
	ALSO(MODES, '2', app_to_record),
	K(MODES, 'v', app_to_replay, "v 3", "replay"),
	ALSO(MODES, '3', app_to_replay),
	K(MODES, 't', app_to_takes, "t 4", "takes"),
	ALSO(MODES, '4', app_to_takes),

	K(DRIVE, KEY_APP_UP, drive_north, "arrows/WASD", "move"),
	ALSO(DRIVE, KEY_APP_LEFT, drive_west),
	ALSO(DRIVE, KEY_APP_DOWN, drive_south),
	ALSO(DRIVE, KEY_APP_RIGHT, drive_east),
	ALSO(DRIVE, 'w', drive_north),
	ALSO(DRIVE, 'a', drive_west),
	ALSO(DRIVE, 's', drive_south),
	ALSO(DRIVE, 'd', drive_east),
	K(DRIVE, 'q', drive_turn_left, "Q/E", "turn"),
	ALSO(DRIVE, 'e', drive_turn_right),
	K(DRIVE, 0, NULL, "mouse", "walk to the pointer"),

	K(DRIVE_BOTH, 'w', drive_north, "WASD+Q/E", "main"),
	ALSO(DRIVE_BOTH, 'a', drive_west),
	ALSO(DRIVE_BOTH, 's', drive_south),
	ALSO(DRIVE_BOTH, 'd', drive_east),
	ALSO(DRIVE_BOTH, 'q', drive_turn_left),
	ALSO(DRIVE_BOTH, 'e', drive_turn_right),
	K(DRIVE_BOTH, KEY_APP_UP, reactor_north, "arrows+,/.", "reactor"),
	ALSO(DRIVE_BOTH, KEY_APP_LEFT, reactor_west),
	ALSO(DRIVE_BOTH, KEY_APP_DOWN, reactor_south),
	ALSO(DRIVE_BOTH, KEY_APP_RIGHT, reactor_east),
	ALSO(DRIVE_BOTH, ',', reactor_turn_left),
	ALSO(DRIVE_BOTH, '.', reactor_turn_right),

	K(PLAY, ' ', play_restart, "Space", "restart the reactor"),

	K(RECORD, ' ', record_space, "Space", "start/stop"),
	K(RECORD_READY, KEY_APP_TAB, record_kind, "Tab",
	    "sequential/simultaneous"),
	/* "discard path", not "the path": the help's Record line holds it. */
	K(PATH_DONE, 'x', record_discard_path, "x", "discard path"),

	K(REVIEW, KEY_APP_ENTER, review_accept, "Enter", "accept and play"),
	K(REVIEW, 'r', review_retry, "r", "retry"),
	K(REVIEW, 's', review_save, "s", "save as"),
	K(REVIEW, 'x', review_discard, "x", "discard"),
	K(REVIEW, 'i', review_trim, "i", "trim pauses"),

	K(REPLAY, ' ', replay_pause, "Space", "pause"),
	K(REPLAY, ',', replay_step_back, ",/.", "step"),
	ALSO(REPLAY, '.', replay_step_on),
	K(REPLAY, '+', replay_faster, "+/-", "speed (= is +)"),
	ALSO(REPLAY, '=', replay_faster),
	ALSO(REPLAY, '-', replay_slower),
	K(REPLAY, KEY_APP_LEFT, replay_second_back, "Left/Right", "1 s"),
	ALSO(REPLAY, KEY_APP_RIGHT, replay_second_on),
	K(REPLAY, KEY_APP_HOME, replay_to_start, "Home/End", "either end"),
	ALSO(REPLAY, KEY_APP_END, replay_to_end),

	/* s saves the active behaviour, or renames the file it has. */
	K(TAKES_UNSAVED, 's', takes_save_active, "s", "save active"),
	K(TAKES_SAVED, 's', takes_save_active, "s", "rename active"),
	K(TAKES, KEY_APP_ENTER, takes_use, "Enter", "use"),
	K(TAKES, 'v', takes_replay, "v", "replay"),
	K(TAKES, 'n', takes_rename, "n", "rename"),
	K(TAKES, 'x', takes_delete, "x/Delete", "delete"),
	ALSO(TAKES, KEY_APP_DELETE, takes_delete),
	K(TAKES, 'l', takes_load, "l", "load a file"),
	K(TAKES, 'i', takes_trim, "i", "trim pauses"),
	/* Last, so the ? overlay still fits 80x24. */
	K(TAKES, KEY_APP_UP, takes_move, "Up/Down/PgUp/PgDn/Home/End",
	    "move"),
	ALSO(TAKES, KEY_APP_DOWN, takes_move),
	ALSO(TAKES, KEY_APP_PGUP, takes_move),
	ALSO(TAKES, KEY_APP_PGDN, takes_move),
	ALSO(TAKES, KEY_APP_HOME, takes_move),
	ALSO(TAKES, KEY_APP_END, takes_move),

	K(PROMPT, KEY_APP_ENTER, prompt_enter, "Enter", "done"),
	K(PROMPT, KEY_APP_ESC, prompt_escape, "Esc", "cancel"),
	K(PROMPT, KEY_APP_TAB, prompt_key, "Tab", "complete"),
	K(PROMPT, KEY_APP_UP, prompt_key, "Up/Down", "history"),
	ALSO(PROMPT, KEY_APP_DOWN, prompt_key),
	K(PROMPT, KEY_APP_LEFT, prompt_key, "Left/Right/Home/End", "move"),
	ALSO(PROMPT, KEY_APP_RIGHT, prompt_key),
	ALSO(PROMPT, KEY_APP_HOME, prompt_key),
	ALSO(PROMPT, KEY_APP_END, prompt_key),
	K(PROMPT, KEY_CTRL('a'), prompt_key, "Ctrl-A/Ctrl-E", "either end"),
	ALSO(PROMPT, KEY_CTRL('e'), prompt_key),
	K(PROMPT, KEY_APP_BACKSPACE, prompt_key,
	    "Backspace/Delete/Ctrl-U/Ctrl-W/Ctrl-K", "erase"),
	ALSO(PROMPT, KEY_APP_DELETE, prompt_key),
	ALSO(PROMPT, KEY_CTRL('u'), prompt_key),
	ALSO(PROMPT, KEY_CTRL('w'), prompt_key),
	ALSO(PROMPT, KEY_CTRL('k'), prompt_key),

	K(CONFIRM, 'y', prompt_yes, "y", "yes"),
	K(CONFIRM, 'n', prompt_no, "n/Esc", "no"),
	ALSO(CONFIRM, KEY_APP_ESC, prompt_no),

	K(HELP, KEY_APP_UP, help_scroll, "Up/Down", "scroll"),
	ALSO(HELP, KEY_APP_DOWN, help_scroll),
	K(HELP, KEY_APP_PGUP, help_scroll, "PgUp/PgDn", "a page"),
	ALSO(HELP, KEY_APP_PGDN, help_scroll),
	K(HELP, 0, NULL, "any other key", "closes the help"),

	{ KEYS_NMODES, -1, NULL, NULL, NULL }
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
	[KEYS_TAKES_UNSAVED] = { "Takes", "TAKES" },
	[KEYS_TAKES_SAVED] = { "Takes", "TAKES" },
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

/*
 * The first binding of the key in the modes that apply runs; a key none
 * binds is typed into a prompt, answers no to a question, or closes the
 * help.
 */
void
app_key(struct app *a, int key)
{
	enum key_mode m[APP_KEY_MODES];
	size_t n = app_key_modes(a, m);
	const struct key_binding *b = keys_find(m, n, key);

	if (b != NULL && b->cmd(a, key) == PANEL_HANDLED)
		return;
	if (prompt_panel_confirms(&a->prompt))
		(void)prompt_no(a, key);	/* anything but yes is no */
	else if (a->prompt.what != PROMPT_NONE)
		(void)prompt_panel_edit(&a->prompt, key);	/* typed */
	else if (a->help.on)
		a->help.on = 0;		/* any other key closes the help */
}
