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
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "errmsg.h"
#include "keys.h"
#include "ui.h"

enum { PAIR_MAIN = 1, PAIR_REACTOR, PAIR_TRAIL, PAIR_STATUS, PAIR_EXTRA };
#define EXTRA_COLOURS 4		/* pairs PAIR_EXTRA .. PAIR_EXTRA + 3 */

/*
 * Who is who without colour (puppetmaster(1), "The stage"): the main
 * character (you) is an arrow pointing where it looks: eight under
 * Unicode, > ^ < v in ASCII.  A reactor is its number in the legend, 1
 * the active behaviour's, with a mark in the next cell the way it looks
 * (a triangle, or - | / \ in ASCII).  Two in one cell are a '*', a
 * character lost to its tracker a '?'.
 */
static const char *const arrows_utf8[8] = {
	"\u2192", "\u2197", "\u2191", "\u2196",
	"\u2190", "\u2199", "\u2193", "\u2198"
};
static const char *const triangles_utf8[8] = {
	"\u25b6", "\u25e5", "\u25b2", "\u25e4",
	"\u25c0", "\u25e3", "\u25bc", "\u25e2"
};
static const char arrows_ascii[4] = { '>', '^', '<', 'v' };
static const char marks_ascii[8] = { '-', '/', '|', '\\', '-', '/', '|',
	'\\' };
/* The next cell each way, east first, counter-clockwise (rows grow down). */
static const int step_col[8] = { 1, 1, 0, -1, -1, -1, 0, 1 };
static const int step_row[8] = { 0, -1, -1, -1, 0, 1, 1, 1 };

#define SPOTS_MAX (PLAY_EXTRA_MAX + 2)

/* A character where it is drawn. */
struct spot {
	int col, row;
	double dir;
	int who;		/* 0 you, else the reactor's number */
	int lost;
	attr_t attr;
	short pair;
};

/*
 * The characters on the stage now, you first; how many.  PLAY's further
 * reactors are there when play is (PLAY on top); a reactor a tracker
 * lost shows as lost only where it is not the engine's, outside PLAY.
 */
static size_t
stage_spots(const struct ui *u, const struct shared *sh,
    const struct play_panel *play, struct spot *s)
{
	size_t n = 0;

	if (!session_hidden(&sh->ses, 0)) {
		s[n] = (struct spot){ .dir = sh->main.dir, .who = 0,
		    .lost = sh->ses.lost[0], .attr = A_BOLD,
		    .pair = PAIR_MAIN };
		ui_world_to_cell(&u->lay, sh, sh->main.x, sh->main.y,
		    &s[n].col, &s[n].row);
		n++;
	}
	if (sh->has_reactor && !(play == NULL &&
	    session_hidden(&sh->ses, 1))) {
		s[n] = (struct spot){ .dir = sh->reactor.dir, .who = 1,
		    .lost = sh->ses.lost[1] && play == NULL,
		    .attr = u->color ? A_BOLD : A_REVERSE,
		    .pair = PAIR_REACTOR };
		ui_world_to_cell(&u->lay, sh, sh->reactor.x, sh->reactor.y,
		    &s[n].col, &s[n].row);
		n++;
	}
	for (size_t i = 0; play != NULL && i < play->nextra; i++) {
		const struct pm_pose *p = &play->extra[i].pose;

		s[n] = (struct spot){ .dir = p->dir, .who = (int)i + 2,
		    .attr = u->color ? A_BOLD : A_UNDERLINE,
		    .pair = (short)(PAIR_EXTRA + i % EXTRA_COLOURS) };
		ui_world_to_cell(&u->lay, sh, p->x, p->y, &s[n].col,
		    &s[n].row);
		n++;
	}
	return n;
}

/* How many of the n spots are drawn in cell (col, row). */
static int
spots_at(const struct spot *s, size_t n, int col, int row)
{
	int k = 0;

	for (size_t i = 0; i < n; i++)
		k += s[i].col == col && s[i].row == row;
	return k;
}

/* A reactor's look mark, in the next cell if it is free and on stage. */
static void
put_mark(const struct ui *u, const struct spot *s, const struct spot *all,
    size_t n)
{
	const struct ui_layout *l = &u->lay;
	int o = ui_octant(s->dir), c = s->col + step_col[o],
	    r = s->row + step_row[o];

	if (s->lost || c < l->left || c >= l->left + l->cols || r < l->top ||
	    r >= l->top + l->rows || spots_at(all, n, c, r) > 0)
		return;
	attr_set(A_NORMAL, u->color ? s->pair : 0, NULL);
	if (u->unicode)
		mvaddstr(r, c, triangles_utf8[o]);
	else
		mvaddch(r, c, (chtype)marks_ascii[o]);
	attr_set(A_NORMAL, 0, NULL);
}

/* A character's glyph; returns whether it shares its cell. */
static int
put_spot(const struct ui *u, const struct spot *s, const struct spot *all,
    size_t n)
{
	const double pi = 3.14159265358979323846;
	int shared = spots_at(all, n, s->col, s->row) > 1;

	attr_set(shared ? A_BOLD : s->attr, u->color && !shared ? s->pair : 0,
	    NULL);
	if (shared)
		mvaddch(s->row, s->col, '*');
	else if (s->lost)
		mvaddch(s->row, s->col, '?');
	else if (s->who > 0)
		mvaddch(s->row, s->col, (chtype)(s->who < 10 ? '0' + s->who :
		    'a' + s->who - 10));
	else if (u->unicode)
		mvaddstr(s->row, s->col, arrows_utf8[ui_octant(s->dir)]);
	else
		mvaddch(s->row, s->col, (chtype)arrows_ascii[((int)floor(
		    pm_wrap(s->dir) / (pi / 2) + 0.5) % 4 + 4) % 4]);
	attr_set(A_NORMAL, 0, NULL);
	return shared;
}

#define STATUS_EVERY 10	/* frames between refreshes of the figures */

/*
 * What the status line says of the panel on top, taken from that
 * panel's state by ui_draw().
 */
struct header {
	enum app_mode mode;
	const char *name;	/* what plays, or is replayed; NULL: none */
	int tuned;		/* it plays tuned */
	const char *phase;	/* RECORD's phase, or NULL */
	const struct pm_step_info *info;	/* PLAY's last step, or NULL */
	int reactors;		/* in the legend; 0: no legend */
	const struct play_panel *play;	/* their names, or NULL: "reactor" */
	const char *active;	/* the active behaviour's name, reactor 1's */
};

/* A reactor's name in the legend: the behaviour it plays. */
static const char *
reactor_name(const struct header *h, int who)
{
	if (h->play == NULL)
		return "reactor";
	return play_panel_name(h->play, who, h->active);
}

/*
 * Which glyph is who, at the right of the status line in room columns:
 * "you >", each reactor's number and name (cut to fit), and "* shared"
 * while two share a cell.  The columns it took, 0 if none.
 */
static int
draw_legend(const struct ui *u, const struct header *h, int room, int shared)
{
	int n = h->reactors;
	int namew = 24, w;
	char item[64], legend[512];

	if (h->mode == MODE_TAKES)
		return 0;
	/* Names shorter until it fits, but never under 6 columns. */
	for (;;) {
		w = 5 + (shared ? 10 : 0);
		for (int i = 1; i <= n; i++) {
			int l = (int)strlen(reactor_name(h, i));

			w += 4 + (l < namew ? l : namew);
		}
		if (w <= room || namew <= 6)
			break;
		namew--;
	}
	if (w > room)
		return 0;
	snprintf(legend, sizeof legend, "you %s", u->unicode ? "\u2192" : ">");
	for (int i = 1; i <= n; i++) {
		const char *nm = reactor_name(h, i);
		int cut = (int)strlen(nm) > namew;

		snprintf(item, sizeof item, "  %c %.*s%s", i < 10 ? '0' + i :
		    'a' + i - 10, cut ? namew - 1 : namew, nm, cut ? "~" : "");
		strncat(legend, item, sizeof legend - strlen(legend) - 1);
	}
	if (shared)
		strncat(legend, "  * shared", sizeof legend -
		    strlen(legend) - 1);
	mvaddstr(0, COLS - w, legend);
	return w;
}

static void
draw_status(struct ui *u, const struct header *h, const struct shared *sh,
    int shared)
{
	char bal[64] = "", phase[64] = "", fps[16] = "--", name[160];
	int legend;
	long ns = h->info != NULL ? h->info->situation_count : 0,
	    nc = h->info != NULL ? h->info->coherence_count : 0;

	if (u->status[0] == '\0' ||
	    sh->ticks - u->status_tick >= STATUS_EVERY ||
	    sh->ticks < u->status_tick || u->status_mode != h->mode ||
	    h->phase != NULL) {
		/* The engine's balance for those who ask (--verbose): the
		   situation's share and the coherence's, summing to 100. */
		if (u->opt.verbose && ns + nc > 0) {
			long sp = (100 * ns + (ns + nc) / 2) / (ns + nc);

			snprintf(bal, sizeof bal, "  S:C %ld:%ld  k %.2f", sp,
			    100 - sp, h->info->k);
		}
		if (h->phase != NULL)
			snprintf(phase, sizeof phase, ": %s%s", h->phase,
			    session_recording(&sh->ses) ? "  [REC]" : "");
		if (sh->bad_inputs > 0) {
			size_t l = strlen(bal);

			snprintf(bal + l, sizeof bal - l, "  bad %ld",
			    sh->bad_inputs);
		}
		if (session_output_drops(&sh->ses) > 0) {
			size_t l = strlen(bal);

			snprintf(bal + l, sizeof bal - l, "  drops %ld",
			    session_output_drops(&sh->ses));
		}
		/* Measured over a second: "--" until there is one, not 0. */
		if (u->fps > 0)
			snprintf(fps, sizeof fps, "%2.0f", u->fps);
		snprintf(name, sizeof name, "%s%s", h->name != NULL ? h->name :
		    "no behaviour", h->tuned ? " (tuned)" : "");
		snprintf(u->status, sizeof u->status,
		    " %s  %s%s  %5.1fs  %s fps%s", name,
		    app_mode_name(h->mode), phase,
		    floor(sh->t * 4) / 4, fps, bal);
		snprintf(u->status_short, sizeof u->status_short, " %s  %s%s",
		    h->name != NULL ? h->name : "no behaviour",
		    app_mode_name(h->mode), phase);
		u->status_tick = sh->ticks;
		u->status_mode = h->mode;
	}
	attr_set(A_REVERSE, u->color ? PAIR_STATUS : 0, NULL);
	mvhline(0, 0, ' ', COLS);
	/* The legend before the clock where both do not fit. */
	legend = draw_legend(u, h, COLS - (int)strlen(u->status) - 2, shared);
	if (legend == 0) {
		legend = draw_legend(u, h, COLS - 1 -
		    (int)strlen(u->status_short), shared);
		mvaddnstr(0, 0, legend > 0 ? u->status_short : u->status,
		    COLS - legend);
	} else {
		mvaddnstr(0, 0, u->status, COLS - legend);
	}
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
draw_trail(const struct ui *u, const struct shared *sh)
{
	for (int i = sh->trail_len - 1; i > 0; i--) {
		int c, r;
		attr_t at = i > sh->trail_len / 2 ? A_DIM : A_NORMAL;

		attr_set(at, u->color ? PAIR_TRAIL : 0, NULL);
		ui_world_to_cell(&u->lay, sh, sh->trail_main[i].x,
		    sh->trail_main[i].y, &c, &r);
		mvaddch(r, c, '.');
		if (sh->has_reactor) {
			ui_world_to_cell(&u->lay, sh, sh->trail_reactor[i].x,
			    sh->trail_reactor[i].y, &c, &r);
			mvaddch(r, c, '.');
		}
	}
	attr_set(A_NORMAL, 0, NULL);
}

/* The stage and its characters (play: PLAY's, or NULL); whether two
   share a cell. */
static int
draw_stage(const struct ui *u, const struct shared *sh,
    const struct play_panel *play)
{
	struct spot sp[SPOTS_MAX];
	size_t n;
	int shared = 0;

	draw_border(u);
	if (sh->trail_on)
		draw_trail(u, sh);
	n = stage_spots(u, sh, play, sp);
	for (size_t i = 0; i < n; i++)
		if (sp[i].who > 0)
			put_mark(u, &sp[i], sp, n);
	/* Reactors first, so a shared cell's '*' is what stays. */
	for (size_t i = n; i-- > 0;)
		shared |= put_spot(u, &sp[i], sp, n);
	return shared;
}

/* The takes list's columns: a mark for the active take, kind, length.
   Drawn from the panel's state alone (panel-takes.h). */
#define TAKES_FIXED	(1 + 1 + 9 + 1 + 8 + 2)
#define TAKES_NAME	26	/* the name's width before the date's */

static void
draw_takes(const struct ui *u, const struct takes_panel *p,
    const char *active)
{
	const struct ui_layout *l = &u->lay;
	int rows = l->rows - 1, width = l->cols - 2, longest = 4, namew;
	int avail = width - TAKES_FIXED, more;
	size_t first = p->top;
	const char *datefmt = "%Y-%m-%d %H:%M";
	char line[512], when[32], pos[48], length[16];

	/*
	 * Room first for a name of TAKES_NAME and the date to the minute;
	 * what is left shows longer names whole, then the seconds.
	 */
	for (size_t i = 0; i < p->n; i++)
		if ((int)strlen(p->entries[i].name) > longest)
			longest = (int)strlen(p->entries[i].name);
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
	if (p->pending > 0)
		snprintf(pos, sizeof pos, " %zu/%zu, reading %zu ",
		    p->n ? p->sel + 1 : 0, p->n,
		    p->pending);
	else
		snprintf(pos, sizeof pos, " %zu/%zu ", p->n ?
		    p->sel + 1 : 0, p->n);
	if ((int)strlen(pos) < width)
		mvaddstr(l->top, l->left + 1 + width - (int)strlen(pos), pos);
	if (p->n == 0)
		mvaddnstr(l->top + 2, l->left + 1, "(no takes yet: press r to "
		    "record one)", width);
	/* The page may have shrunk since the app placed it. */
	if (p->sel >= first + (size_t)rows)
		first = p->sel - (size_t)rows + 1;
	if (p->sel < first)
		first = p->sel;
	for (int i = 0; i < rows && first + (size_t)i < p->n; i++) {
		const struct store_entry *e = &p->entries[first + (size_t)i];
		int cut = (int)strlen(e->name) > namew;
		struct tm tm;

		localtime_r(&e->mtime, &tm);
		strftime(when, sizeof when, datefmt, &tm);
		/* The bundled ones' dates are the install's: say what they are. */
		if (e->bundled)
			snprintf(when, sizeof when, "bundled");
		if (e->pending)
			snprintf(length, sizeof length, "...");
		else if (e->broken && e->rows == 0)
			snprintf(length, sizeof length, "-");
		else
			snprintf(length, sizeof length, "%.1fs", e->seconds);
		/* A cut name ends in '~', which no take name has. */
		snprintf(line, sizeof line, "%c%-*.*s%s %-9s %8s  %s",
		    strcmp(e->name, active) == 0 ? '*' : ' ',
		    cut ? namew - 1 : namew, cut ? namew - 1 : namew, e->name,
		    cut ? "~" : "", e->pending ? "..." : e->badname ?
		    "bad name" : e->broken ? "broken" : e->behaviour ?
		    "behaviour" : "input", length, when);
		if (first + (size_t)i == p->sel)
			attr_set(A_REVERSE, 0, NULL);
		mvhline(l->top + 1 + i, l->left, ' ', l->cols);
		mvaddnstr(l->top + 1 + i, l->left + 1, line, width);
		attr_set(A_NORMAL, 0, NULL);
	}
}

/* Whether a mode key's command is the panel on top. */
static int
is_current(enum app_mode mode, key_cmd *cmd)
{
	return (cmd == app_to_play && mode == MODE_PLAY) ||
	    (cmd == app_to_record && mode == MODE_RECORD) ||
	    (cmd == app_to_replay && mode == MODE_REPLAY) ||
	    (cmd == app_to_takes && mode == MODE_TAKES);
}

/* The panel's first line: the mode keys, then the keys of any time. */
static void
draw_mode_keys(enum app_mode mode, int row)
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
			attr_set(is_current(mode, b->cmd) ? A_REVERSE :
			    A_NORMAL, 0, NULL);
			mvaddnstr(row, col, item, COLS - col);
			attr_set(A_NORMAL, 0, NULL);
			col += (int)strlen(item) + 2;
		}
	}
}

/* The panel's second line: the keys of the n modes that apply. */
static void
draw_hints(const enum key_mode *m, size_t n, int row)
{
	enum key_mode own[APP_KEY_MODES];
	size_t k = 0;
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

/* The message from col on, shortened to the width keeping its subject. */
static void
draw_message(int row, int col, int room, const char *msg)
{
	char fit[APP_MSG_MAX + 8];

	errmsg_fit(fit, sizeof fit, msg, room);
	mvaddstr(row, col, fit);
}

/* How far Q/E turned the look from the walk (offset, radians), at the
   end of row; the columns it took. */
static int
draw_look(double offset, int row)
{
	double deg = offset * 180 / 3.14159265358979323846;
	char s[32];
	int w;

	if (lround(deg) == 0)
		return 0;
	w = snprintf(s, sizeof s, "  look %ld %s", labs(lround(deg)),
	    deg > 0 ? "left" : "right");
	if (w >= COLS / 2)
		return 0;
	mvaddstr(row, COLS - w, s);
	return w;
}

/*
 * The prompt's question and its line being edited, the cursor a
 * reversed cell; a value still selected (typing replaces it) is
 * underlined.  A line too long shows the part round the cursor.
 */
static void
draw_prompt(const struct prompt_panel *p, int row)
{
	const struct line_edit *e = &p->edit;
	const char *ask = p->ask[0] != '\0' ? p->ask : prompt_label(p->what);
	char fit[APP_MSG_MAX + 8];
	int room, col;
	size_t from = 0;

	/* A question leaves room for its answer, a name or a path more. */
	errmsg_fit(fit, sizeof fit, ask, COLS - (e->len > 0 ||
	    p->what == PROMPT_LOAD || p->what == PROMPT_SAVE ||
	    p->what == PROMPT_RENAME ? 24 : 2));
	attr_set(A_BOLD, 0, NULL);
	mvaddstr(row, 0, fit);
	attr_set(A_NORMAL, 0, NULL);
	getyx(stdscr, row, col);
	room = COLS - col - 1;
	if (room < 1)
		return;
	while (e->cur - from >= (size_t)room)
		from++;
	while (from < e->cur && ((unsigned char)e->buf[from] & 0xc0) == 0x80)
		from++;
	attr_set(e->selected ? A_UNDERLINE : A_NORMAL, 0, NULL);
	mvaddnstr(row, col, e->buf + from, (int)(e->cur - from));
	attr_set(A_REVERSE, 0, NULL);
	if (e->cur < e->len) {
		size_t n = 1;

		while (e->cur + n < e->len &&
		    ((unsigned char)e->buf[e->cur + n] & 0xc0) == 0x80)
			n++;
		addnstr(e->buf + e->cur, (int)n);
		attr_set(e->selected ? A_UNDERLINE : A_NORMAL, 0, NULL);
		getyx(stdscr, row, col);
		addnstr(e->buf + e->cur + n, COLS - col);
	} else {
		attr_set(A_NORMAL, 0, NULL);
		addch('_');
	}
	attr_set(A_NORMAL, 0, NULL);
}

/* Where the replay is and how fast, from row's start; its columns. */
static int
draw_replay(const struct replay_panel *p, int row)
{
	char line[128];

	snprintf(line, sizeof line, "%s %.2fs / %.2fs  x%.2g  ",
	    p->paused ? "paused" : "playing", p->pos / p->take.rate,
	    (double)(p->take.n - 1) / p->take.rate, p->speed);
	mvaddnstr(row, 0, line, COLS);
	return (int)strlen(line);
}

static void
draw_panel(const struct ui *u, const struct app *a)
{
	enum key_mode m[APP_KEY_MODES];
	size_t n = app_key_modes(a, m);
	int row = u->lay.panel_top, col;

	draw_mode_keys(a->mode, row);
	draw_hints(m, n, row + 1);
	mvhline(row + 2, 0, ' ', COLS);
	if (a->prompt.what != PROMPT_NONE) {
		draw_prompt(&a->prompt, row + 2);
	} else {
		col = a->mode == MODE_REPLAY ? draw_replay(&a->replay, row + 2) :
		    0;
		draw_message(row + 2, col, COLS - col -
		    draw_look(app_look_offset(a), row + 2), a->sh.message);
	}
}

/*
 * The help overlay: the key table's text between the status line and the
 * panel, scrolled to the panel's first line when the terminal cannot
 * hold it all.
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
ui_help_fit(struct help_panel *h, int cols, int lines)
{
	size_t n;
	struct help_box b = help_box(cols, lines, &n);

	help_panel_fit(h, (int)n, b.rows);
}

static void
draw_help(const struct help_panel *h)
{
	static char text[HELP_LINES_MAX][KEYS_LINE_MAX];
	size_t n;
	struct help_box b = help_box(COLS, LINES, &n);
	char bar[128];
	int first = h->top;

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
	else	/* the last line says what closes it */
		bar[0] = '\0';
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

/* What the status line says of the panel on top. */
static struct header
header(const struct app *a)
{
	const struct shared *sh = &a->sh;
	struct header h = { .mode = a->mode, .active = sh->active.name };

	switch (a->mode) {
	case MODE_PLAY:
		h.info = &a->play.info;
		h.play = &a->play;
		h.reactors = (sh->beh != NULL) + (int)a->play.nextra;
		break;
	case MODE_RECORD:
		h.phase = record_panel_phase_text(&a->rec);
		h.reactors = sh->has_reactor;
		/* Once recording, the recording is what the panel is about. */
		if (a->rec.phase != REC_READY && a->review.name[0] != '\0')
			h.name = a->review.name;
		break;
	case MODE_REPLAY:
		h.name = a->replay.take.name;
		h.reactors = sh->has_reactor;
		break;
	case MODE_TAKES:
		break;
	}
	if (h.name == NULL && sh->active.n > 0) {
		h.name = sh->active.name;
		h.tuned = sh->active_tuned;
	}
	return h;
}

/*
 * The front end's: the panel on top drawn from its own state and what
 * the panels share, then the status line, the keys and any overlay.
 */
void
ui_draw(struct ui *u, const struct app *a)
{
	erase();
	if (u->lay.too_small) {
		draw_too_small();
	} else {
		struct header h = header(a);
		int shared = 0;

		if (a->mode == MODE_TAKES)
			draw_takes(u, &a->takes, a->sh.active_from);
		else
			shared = draw_stage(u, &a->sh, a->mode == MODE_PLAY ?
			    &a->play : NULL);
		draw_status(u, &h, &a->sh, shared);
		draw_panel(u, a);
		if (a->help.on)
			draw_help(&a->help);
	}
	refresh();
}
