/* SPDX-License-Identifier: ISC */
/*
 * ui-draw.c - drawing each part of the screen: status line, stage with
 * both characters, takes list, panel, help overlay.  Everything is drawn
 * into curses' virtual screen each frame; curses then sends the terminal
 * only the cells that changed, which keeps an SSH session's bandwidth to
 * the two moving glyphs and a few status digits.
 */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "keys.h"
#include "ui.h"

enum { PAIR_MAIN = 1, PAIR_REACTOR, PAIR_TRAIL, PAIR_STATUS, PAIR_EXTRA };
#define EXTRA_COLOURS 4		/* pairs PAIR_EXTRA .. PAIR_EXTRA + 3 */

/*
 * Eight look directions, east first, counter-clockwise.  The main
 * character (you) is an arrow, a reactor a solid triangle: told apart
 * without colour.  In ASCII a reactor is an R, which has no direction.
 */
static const char *const arrows_utf8[8] = {
	"\u2192", "\u2197", "\u2191", "\u2196",
	"\u2190", "\u2199", "\u2193", "\u2198"
};
static const char *const triangles_utf8[8] = {
	"\u25b6", "\u25e5", "\u25b2", "\u25e4",
	"\u25c0", "\u25e3", "\u25bc", "\u25e2"
};
static const char arrows_ascii[8] = { '>', '/', '^', '\\', '<', '/', 'v',
	'\\' };
#define REACTOR_ASCII 'R'

/* A character's glyph; a character lost to its tracker is a '?'. */
static void
put_glyph(const struct ui *u, int row, int col, double dir, attr_t attr,
    short pair, int lost, int reactor)
{
	int o = ui_octant(dir);

	attr_set(attr, u->color ? pair : 0, NULL);
	if (lost)
		mvaddch(row, col, '?');
	else if (u->unicode)
		mvaddstr(row, col, reactor ? triangles_utf8[o] : arrows_utf8[o]);
	else
		mvaddch(row, col, reactor ? REACTOR_ASCII :
		    (chtype)arrows_ascii[o]);
	attr_set(A_NORMAL, 0, NULL);
}

#define STATUS_EVERY 10	/* frames between refreshes of the figures */

static void
draw_status(struct ui *u, const struct app *a)
{
	char bal[64] = "", phase[64] = "", fps[16] = "--";
	const char *name = a->active.n > 0 ? a->active.name : "no behaviour";
	long ns = a->info.situation_count, nc = a->info.coherence_count;

	if (u->status[0] == '\0' || a->ticks - u->status_tick >= STATUS_EVERY ||
	    a->ticks < u->status_tick || u->status_mode != a->mode ||
	    a->mode == MODE_RECORD) {
		if (a->mode == MODE_PLAY && ns + nc > 0)
			snprintf(bal, sizeof bal, "  S:C %ld:%ld  k %.2f",
			    (100 * ns + (ns + nc) / 2) / (ns + nc),
			    (100 * nc + (ns + nc) / 2) / (ns + nc), a->info.k);
		if (a->mode == MODE_RECORD)
			snprintf(phase, sizeof phase, ": %s%s",
			    app_phase_text(a), session_recording(&a->ses) ? "  [REC]" : "");
		if (a->mode == MODE_PLAY && a->nextra > 0)
			snprintf(phase, sizeof phase, " +%zu", a->nextra);
		if (a->bad_inputs > 0) {
			size_t l = strlen(bal);

			snprintf(bal + l, sizeof bal - l, "  bad %ld",
			    a->bad_inputs);
		}
		if (session_output_drops(&a->ses) > 0) {
			size_t l = strlen(bal);

			snprintf(bal + l, sizeof bal - l, "  drops %ld",
			    session_output_drops(&a->ses));
		}
		/* Measured over a second: "--" until there is one, not 0. */
		if (u->fps > 0)
			snprintf(fps, sizeof fps, "%2.0f", u->fps);
		snprintf(u->status, sizeof u->status,
		    " %s  %s%s  %5.1fs  %s fps%s", name,
		    app_mode_name(a->mode), phase,
		    floor(a->t * 4) / 4, fps, bal);
		u->status_tick = a->ticks;
		u->status_mode = a->mode;
	}
	attr_set(A_REVERSE, u->color ? PAIR_STATUS : 0, NULL);
	mvhline(0, 0, ' ', COLS);
	mvaddnstr(0, 0, u->status, COLS);
	attr_set(A_NORMAL, 0, NULL);
}

static void
draw_border(const struct ui *u)
{
	const struct ui_layout *l = &u->lay;
	int t = l->top - 1, b = l->top + l->rows, le = l->left - 1,
	    r = l->left + l->cols;

	if (u->unicode) {
		mvhline(t, le + 1, ACS_HLINE, l->cols);
		mvhline(b, le + 1, ACS_HLINE, l->cols);
		mvvline(t + 1, le, ACS_VLINE, l->rows);
		mvvline(t + 1, r, ACS_VLINE, l->rows);
		mvaddch(t, le, ACS_ULCORNER);
		mvaddch(t, r, ACS_URCORNER);
		mvaddch(b, le, ACS_LLCORNER);
		mvaddch(b, r, ACS_LRCORNER);
	} else {
		mvhline(t, le + 1, '-', l->cols);
		mvhline(b, le + 1, '-', l->cols);
		mvvline(t + 1, le, '|', l->rows);
		mvvline(t + 1, r, '|', l->rows);
		mvaddch(t, le, '+');
		mvaddch(t, r, '+');
		mvaddch(b, le, '+');
		mvaddch(b, r, '+');
	}
}

static void
draw_trail(const struct ui *u, const struct app *a)
{
	for (int i = a->trail_len - 1; i > 0; i--) {
		int c, r;
		attr_t at = i > a->trail_len / 2 ? A_DIM : A_NORMAL;

		attr_set(at, u->color ? PAIR_TRAIL : 0, NULL);
		ui_world_to_cell(&u->lay, a, a->trail_main[i].x,
		    a->trail_main[i].y, &c, &r);
		mvaddch(r, c, '.');
		if (a->has_reactor) {
			ui_world_to_cell(&u->lay, a, a->trail_reactor[i].x,
			    a->trail_reactor[i].y, &c, &r);
			mvaddch(r, c, '.');
		}
	}
	attr_set(A_NORMAL, 0, NULL);
}

static void
draw_stage(const struct ui *u, const struct app *a)
{
	int c, r;

	draw_border(u);
	if (a->trail_on)
		draw_trail(u, a);
	if (a->mode == MODE_PLAY) {
		for (size_t i = 0; i < a->nextra; i++) {
			const struct pm_pose *p = &a->extra[i].pose;

			ui_world_to_cell(&u->lay, a, p->x, p->y, &c, &r);
			put_glyph(u, r, c, p->dir, u->color ? A_BOLD :
			    A_UNDERLINE, (short)(PAIR_EXTRA + i % EXTRA_COLOURS),
			    0, 1);
		}
	}
	if (a->has_reactor && !(a->mode != MODE_PLAY && app_hidden(a, 1))) {
		ui_world_to_cell(&u->lay, a, a->reactor.x, a->reactor.y, &c, &r);
		put_glyph(u, r, c, a->reactor.dir,
		    u->color ? A_BOLD : A_REVERSE, PAIR_REACTOR,
		    a->ses.lost[1] && a->mode != MODE_PLAY, 1);
	}
	if (app_hidden(a, 0))
		return;
	ui_world_to_cell(&u->lay, a, a->main.x, a->main.y, &c, &r);
	put_glyph(u, r, c, a->main.dir, A_BOLD, PAIR_MAIN, a->ses.lost[0], 0);
}

/* The takes list's columns: a mark for the active take, kind, length. */
#define TAKES_FIXED	(1 + 1 + 9 + 1 + 8 + 2)
#define TAKES_NAME	26	/* the name's width before the date's */

static void
draw_takes(const struct ui *u, const struct app *a)
{
	const struct ui_layout *l = &u->lay;
	int rows = l->rows - 1, width = l->cols - 2, longest = 4, namew;
	int avail = width - TAKES_FIXED, more;
	size_t first = a->takes_top;
	const char *datefmt = "%Y-%m-%d %H:%M";
	char line[512], when[32], pos[48], length[16];

	/*
	 * Room first for a name of TAKES_NAME and the date to the minute;
	 * what is left shows longer names whole, then the seconds.
	 */
	for (size_t i = 0; i < a->nentries; i++)
		if ((int)strlen(a->entries[i].name) > longest)
			longest = (int)strlen(a->entries[i].name);
	namew = longest < TAKES_NAME ? longest : TAKES_NAME;
	if (namew + 16 > avail) {
		namew = avail - 16 > 8 ? avail - 16 : 8;
	} else {
		more = avail - 16 - namew;
		namew += longest - namew < more ? longest - namew : more;
		if (avail - 16 - namew >= 3)
			datefmt = "%Y-%m-%d %H:%M:%S";
	}

	draw_border(u);
	snprintf(line, sizeof line, " %-*s %-9s %8s  %s", namew, "take",
	    "kind", "length", "saved");
	attr_set(A_UNDERLINE, 0, NULL);
	mvaddnstr(l->top, l->left + 1, line, width);
	attr_set(A_NORMAL, 0, NULL);
	/* Where the selection is, and what is still being read. */
	if (a->takes_pending > 0)
		snprintf(pos, sizeof pos, " %zu/%zu, reading %zu ",
		    a->nentries ? a->sel + 1 : 0, a->nentries,
		    a->takes_pending);
	else
		snprintf(pos, sizeof pos, " %zu/%zu ", a->nentries ?
		    a->sel + 1 : 0, a->nentries);
	if ((int)strlen(pos) < width)
		mvaddstr(l->top, l->left + 1 + width - (int)strlen(pos), pos);
	if (a->nentries == 0)
		mvaddnstr(l->top + 2, l->left + 1, "(no takes yet: press r to "
		    "record one)", width);
	/* The page may have shrunk since the app placed it. */
	if (a->sel >= first + (size_t)rows)
		first = a->sel - (size_t)rows + 1;
	if (a->sel < first)
		first = a->sel;
	for (int i = 0; i < rows && first + (size_t)i < a->nentries; i++) {
		const struct store_entry *e = &a->entries[first + (size_t)i];
		int cut = (int)strlen(e->name) > namew;
		struct tm tm;

		localtime_r(&e->mtime, &tm);
		strftime(when, sizeof when, datefmt, &tm);
		if (e->pending)
			snprintf(length, sizeof length, "...");
		else if (e->broken && e->rows == 0)
			snprintf(length, sizeof length, "-");
		else
			snprintf(length, sizeof length, "%.1fs", e->seconds);
		/* A cut name ends in '~', which no take name has. */
		snprintf(line, sizeof line, "%c%-*.*s%s %-9s %8s  %s",
		    strcmp(e->name, a->active_from) == 0 ? '*' : ' ',
		    cut ? namew - 1 : namew, cut ? namew - 1 : namew, e->name,
		    cut ? "~" : "", e->pending ? "..." : e->badname ?
		    "bad name" : e->broken ? "broken" : e->behaviour ?
		    "behaviour" : "input", length, when);
		if (first + (size_t)i == a->sel)
			attr_set(A_REVERSE, 0, NULL);
		mvhline(l->top + 1 + i, l->left, ' ', l->cols);
		mvaddnstr(l->top + 1 + i, l->left + 1, line, width);
		attr_set(A_NORMAL, 0, NULL);
	}
}

/* Whether a mode key's action is the mode the app is in. */
static int
is_current(const struct app *a, enum key_action act)
{
	return (act == ACT_PLAY && a->mode == MODE_PLAY) ||
	    (act == ACT_RECORD && a->mode == MODE_RECORD) ||
	    (act == ACT_REPLAY && a->mode == MODE_REPLAY) ||
	    (act == ACT_TAKES && a->mode == MODE_TAKES);
}

/* The panel's first line: the mode keys, then the keys of any time; the
   column where they end. */
static int
draw_mode_keys(const struct app *a, int row)
{
	int col = 0;
	char item[64], name[8];

	mvhline(row, 0, ' ', COLS);
	for (int pass = 0; pass < 2; pass++) {
		for (const struct key_binding *b = keys_table; b->key != -1;
		    b++) {
			if (b->mode != (pass == 0 ? KEYS_MODES : KEYS_ALWAYS) ||
			    b->label == NULL || b->key == 0 || col >= COLS)
				continue;
			snprintf(item, sizeof item, "%s %s",
			    keys_name(b->key, name, sizeof name), b->help);
			attr_set(is_current(a, b->action) ? A_REVERSE :
			    A_NORMAL, 0, NULL);
			mvaddnstr(row, col, item, COLS - col);
			attr_set(A_NORMAL, 0, NULL);
			col += (int)strlen(item) + 2;
		}
	}
	return col;
}

/* The panel's second line: the keys of the mode and phase. */
static void
draw_hints(const struct app *a, int row)
{
	enum key_mode m[APP_KEY_MODES], own[APP_KEY_MODES];
	size_t n = app_key_modes(a, m), k = 0;
	char line[512];

	for (size_t i = 0; i < n; i++)
		if (m[i] != KEYS_MODES && m[i] != KEYS_ALWAYS)
			own[k++] = m[i];
	keys_hints(own, k, line, sizeof line, COLS);
	mvhline(row, 0, ' ', COLS);
	mvaddnstr(row, 0, line, COLS);
}

static const char *
prompt_label(enum prompt_for p)
{
	switch (p) {
	case PROMPT_SAVE: return "save as: ";
	case PROMPT_RENAME: return "rename to: ";
	case PROMPT_LOAD: return "load file: ";
	case PROMPT_DELETE: return "delete it? (y/n) ";
	case PROMPT_TRIM: return "trim it? (y/n) ";
	case PROMPT_NONE: break;
	}
	return "";
}

/*
 * The message from col on.  One too long loses its start, not its end:
 * "PATH: REASON" keeps the reason and the file's name.
 */
static void
draw_message(int row, int col, const char *msg)
{
	int room = COLS - col, len = (int)strlen(msg);
	const char *tail;

	if (room <= 3)
		return;
	if (len <= room) {
		mvaddstr(row, col, msg);
		return;
	}
	tail = msg + len - (room - 3);
	while (((unsigned char)*tail & 0xc0) == 0x80)
		tail++;			/* not inside a UTF-8 character */
	mvaddstr(row, col, "...");
	addstr(tail);
}

/* Which glyph is who, at the right end of the first line, after end. */
static void
draw_legend(const struct ui *u, int row, int end)
{
	char legend[64];
	int w;

	snprintf(legend, sizeof legend, "you %s  reactor %s",
	    u->unicode ? arrows_utf8[0] : ">", u->unicode ? triangles_utf8[0] :
	    "R");
	w = (int)strlen(legend) - (u->unicode ? 4 : 0);	/* 3-byte glyphs */
	if (COLS - w >= end)
		mvaddstr(row, COLS - w, legend);
}

static void
draw_panel(const struct ui *u, const struct app *a)
{
	int row = u->lay.panel_top, col;
	char line[512];

	draw_legend(u, row, draw_mode_keys(a, row));
	draw_hints(a, row + 1);
	mvhline(row + 2, 0, ' ', COLS);
	if (a->prompt != PROMPT_NONE) {
		snprintf(line, sizeof line, "%s%s_", a->prompt_ask[0] != '\0' ?
		    a->prompt_ask : prompt_label(a->prompt), a->prompt_buf);
		attr_set(A_BOLD, 0, NULL);
		mvaddnstr(row + 2, 0, line, COLS);
		attr_set(A_NORMAL, 0, NULL);
	} else {
		if (a->mode == MODE_REPLAY) {
			snprintf(line, sizeof line, "%s %.2fs / %.2fs  x%.2g  ",
			    a->replay_paused ? "paused" : "playing",
			    a->replay_pos / a->replay.rate,
			    (double)(a->replay.n - 1) / a->replay.rate,
			    a->replay_speed);
			mvaddnstr(row + 2, 0, line, COLS);
			col = (int)strlen(line);
		} else {
			col = 0;
		}
		draw_message(row + 2, col, a->message);
	}
}

/*
 * The help overlay: the key table's text between the status line and the
 * panel, scrolled to a->help_top when the terminal cannot hold it all.
 */
#define HELP_LINES_MAX 128

struct help_box {
	int top, left, width;	/* the box, bars included */
	int rows;		/* text lines shown */
	int text_width;
};

static struct help_box
help_box(int cols, int lines, size_t *n)
{
	struct help_box b;
	int room = lines - 3 - 1 - 2;	/* less panel, status line, bars */

	b.text_width = cols - 4 > 76 ? 76 : cols - 4;
	*n = keys_help_text(NULL, 0, b.text_width);
	b.rows = (int)*n < room ? (int)*n : room;
	b.width = b.text_width + 4;
	b.left = (cols - b.width) / 2;
	b.top = 1 + (room - b.rows) / 2;
	return b;
}

void
ui_help_fit(struct app *a, int cols, int lines)
{
	size_t n;
	struct help_box b = help_box(cols, lines, &n);

	a->help_page = b.rows > 1 ? b.rows - 1 : 1;
	a->help_max = (int)n > b.rows ? (int)n - b.rows : 0;
	if (a->help_top > a->help_max)
		a->help_top = a->help_max;
}

static void
draw_help(const struct app *a)
{
	static char text[HELP_LINES_MAX][KEYS_LINE_MAX];
	size_t n;
	struct help_box b = help_box(COLS, LINES, &n);
	char bar[128];
	int first = a->help_top;

	keys_help_text(text, HELP_LINES_MAX, b.text_width);
	if (first > (int)n - b.rows)
		first = (int)n - b.rows;
	if (first < 0)
		first = 0;
	for (int i = 0; i < b.rows; i++) {
		mvhline(b.top + 1 + i, b.left, ' ', b.width);
		if (first + i < (int)n && first + i < HELP_LINES_MAX)
			mvaddnstr(b.top + 1 + i, b.left + 2, text[first + i],
			    b.text_width);
	}
	attr_set(A_REVERSE, 0, NULL);
	mvhline(b.top, b.left, ' ', b.width);
	mvaddnstr(b.top, b.left + 1, " Puppet Master keys ", b.width - 2);
	mvhline(b.top + b.rows + 1, b.left, ' ', b.width);
	if ((int)n > b.rows)
		snprintf(bar, sizeof bar, " lines %d-%d of %zu: Up/Down "
		    "scroll ", first + 1, first + b.rows, n);
	else
		snprintf(bar, sizeof bar, " any other key closes ");
	mvaddnstr(b.top + b.rows + 1, b.left + 1, bar, b.width - 2);
	attr_set(A_NORMAL, 0, NULL);
}

/* Centre s on row y, cut at the width. */
static void
draw_centred(int y, const char *s)
{
	int len = (int)strlen(s);

	mvaddnstr(y, COLS > len ? (COLS - len) / 2 : 0, s, COLS);
}

/*
 * What it has and what it needs, on one line if it fits, else on two:
 * a terminal too narrow for the line must still show the size it needs.
 */
static void
draw_too_small(void)
{
	char sizes[64], line[128];

	snprintf(sizes, sizeof sizes, "%dx%d, need %dx%d", COLS, LINES,
	    UI_MIN_COLS, UI_MIN_ROWS);
	snprintf(line, sizeof line, "Terminal too small: %s", sizes);
	if ((int)strlen(line) <= COLS) {
		draw_centred(LINES / 2, line);
	} else if (LINES < 2) {
		draw_centred(0, sizes);
	} else {
		draw_centred(LINES / 2 - 1, "Terminal too small:");
		draw_centred(LINES / 2, sizes);
	}
}

void
ui_draw(struct ui *u, const struct app *a)
{
	erase();
	if (u->lay.too_small) {
		draw_too_small();
	} else {
		draw_status(u, a);
		if (a->mode == MODE_TAKES)
			draw_takes(u, a);
		else
			draw_stage(u, a);
		draw_panel(u, a);
		if (a->help)
			draw_help(a);
	}
	refresh();
}
