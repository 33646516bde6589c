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

#include "ui.h"

enum { PAIR_MAIN = 1, PAIR_REACTOR, PAIR_TRAIL, PAIR_STATUS, PAIR_EXTRA };
#define EXTRA_COLOURS 4		/* pairs PAIR_EXTRA .. PAIR_EXTRA + 3 */

/* Eight look directions, east first, counter-clockwise. */
static const char *const arrows_utf8[8] = {
	"\u2192", "\u2197", "\u2191", "\u2196",
	"\u2190", "\u2199", "\u2193", "\u2198"
};
static const char arrows_ascii[8] = { '>', '/', '^', '\\', '<', '/', 'v',
	'\\' };

/* A character's glyph; a character lost to its tracker is a '?'. */
static void
put_glyph(const struct ui *u, int row, int col, double dir, attr_t attr,
    short pair, int lost)
{
	int o = ui_octant(dir);

	attr_set(attr, u->color ? pair : 0, NULL);
	if (lost)
		mvaddch(row, col, '?');
	else if (u->unicode)
		mvaddstr(row, col, arrows_utf8[o]);
	else
		mvaddch(row, col, (chtype)arrows_ascii[o]);
	attr_set(A_NORMAL, 0, NULL);
}

#define STATUS_EVERY 10	/* frames between refreshes of the figures */

static void
draw_status(struct ui *u, const struct app *a)
{
	char bal[64] = "", phase[64] = "";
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
			    app_phase_text(a), a->rec != NULL ? "  [REC]" : "");
		if (a->mode == MODE_PLAY && a->nextra > 0)
			snprintf(phase, sizeof phase, " +%zu", a->nextra);
		if (a->bad_inputs > 0) {
			size_t l = strlen(bal);

			snprintf(bal + l, sizeof bal - l, "  bad %ld",
			    a->bad_inputs);
		}
		snprintf(u->status, sizeof u->status,
		    " %s  %s%s  %5.1fs  %2.0f fps%s", name,
		    app_mode_name(a->mode), phase,
		    floor(a->t * 4) / 4, u->fps, bal);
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
			    0);
		}
	}
	if (a->has_reactor && !(a->mode != MODE_PLAY && app_hidden(a, 1))) {
		ui_world_to_cell(&u->lay, a, a->reactor.x, a->reactor.y, &c, &r);
		put_glyph(u, r, c, a->reactor.dir,
		    u->color ? A_BOLD : A_REVERSE, PAIR_REACTOR,
		    a->lost[1] && a->mode != MODE_PLAY);
	}
	if (app_hidden(a, 0))
		return;
	ui_world_to_cell(&u->lay, a, a->main.x, a->main.y, &c, &r);
	put_glyph(u, r, c, a->main.dir, A_BOLD, PAIR_MAIN, a->lost[0]);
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

/* The panel's second line: the keys of the mode and phase. */
static const char *
panel_keys(const struct app *a)
{
	switch (a->mode) {
	case MODE_PLAY:
		return "arrows/WASD move  Q/E turn  mouse: follow pointer  "
		    "Space restart  T trail";
	case MODE_RECORD:
		switch (a->rec_phase) {
		case REC_READY:
			return a->rec_kind == REC_SEQUENTIAL ?
			    "Space start recording the main path  Tab "
			    "simultaneous  Esc back" :
			    "Space start  WASD+Q/E main  arrows+,/. reactor  "
			    "Tab sequential";
		case REC_MAIN:
			return "drive the main character  Space stop";
		case REC_READY_REACTOR:
			return "Space start performing the reactor  "
			    "arrows/WASD/mouse move it";
		case REC_REACTOR:
			return "perform the reactor: arrows/WASD Q/E mouse  "
			    "Space stop";
		case REC_BOTH:
			return "WASD+Q/E or mouse: main  arrows+,/.: reactor  "
			    "Space stop";
		case REC_REVIEW:
			return "Enter accept and play  r retry  s save as  "
			    "x discard  i trim pauses";
		}
		break;
	case MODE_REPLAY:
		return "Space pause  ,/. step  +/- speed  Left/Right 1s  "
		    "Home/End";
	case MODE_TAKES:
		return "Up/Down PgUp/PgDn Home/End  Enter use v replay "
		    "s save n rename x delete l load i trim";
	}
	return "";
}

static const char *
prompt_label(enum prompt_for p)
{
	switch (p) {
	case PROMPT_SAVE: return "save as: ";
	case PROMPT_RENAME: return "rename to: ";
	case PROMPT_LOAD: return "load file: ";
	case PROMPT_DELETE: return "delete it? (y/n) ";
	case PROMPT_NONE: break;
	}
	return "";
}

static void
draw_panel(const struct ui *u, const struct app *a)
{
	static const char *const modes[] = { "p play", "r record",
	    "v replay", "t takes" };
	int row = u->lay.panel_top, col = 0;
	char line[512];

	mvhline(row, 0, ' ', COLS);
	for (int m = 0; m < 4; m++) {
		attr_set(a->mode == (enum app_mode)m ? A_REVERSE : A_NORMAL, 0,
		    NULL);
		mvaddnstr(row, col, modes[m], COLS - col);
		attr_set(A_NORMAL, 0, NULL);
		col += (int)strlen(modes[m]) + 2;
	}
	if (col < COLS)
		mvaddnstr(row, col, "? help  X quit", COLS - col);
	mvhline(row + 1, 0, ' ', COLS);
	mvaddnstr(row + 1, 0, panel_keys(a), COLS);
	mvhline(row + 2, 0, ' ', COLS);
	if (a->prompt != PROMPT_NONE) {
		snprintf(line, sizeof line, "%s%s_", prompt_label(a->prompt),
		    a->prompt_buf);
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
		if (col < COLS)
			mvaddnstr(row + 2, col, a->message, COLS - col);
	}
}

static const char *const help_lines[] = {
	"Puppet Master keys",
	"",
	"p 1  play: drive the main character, the reactor answers",
	"r 2  record   v 3  replay   t 4  takes   ? F1  this help",
	"X F10 Ctrl-C  quit (a recording is kept)   T  trail on/off",
	"",
	"Moving    arrows or WASD move, Q/E turn the look; mouse: the",
	"          main character walks to the pointer",
	"Record    Space start/stop; Tab: sequential <-> simultaneous",
	"          sequential: record the path, then be the reactor",
	"          simultaneous: WASD+Q/E main, arrows+,/. reactor",
	"          after: Enter accept, r retry, s save as, x discard,",
	"          i trim pauses (both still for over 1 s)",
	"Replay    Space pause, , . step, + - speed, Left/Right 1 s,",
	"          Home End",
	"Takes     Up/Down PgUp/PgDn Home/End, Enter use, v replay,",
	"          s save active, n rename, x delete, l load a file,",
	"          i trim pauses",
	"",
	"any key closes this help",
};

static void
draw_help(void)
{
	int n = (int)(sizeof help_lines / sizeof help_lines[0]), w = 0;
	int top, left;

	for (int i = 0; i < n; i++)
		if ((int)strlen(help_lines[i]) > w)
			w = (int)strlen(help_lines[i]);
	w += 4;
	if (w > COLS)
		w = COLS;
	top = (LINES - n - 2) / 2;
	left = (COLS - w) / 2;
	if (top < 0)
		top = 0;
	for (int i = -1; i <= n; i++) {
		mvhline(top + 1 + i, left, ' ', w);
		if (i >= 0 && i < n)
			mvaddnstr(top + 1 + i, left + 2, help_lines[i], w - 4);
	}
	attr_set(A_REVERSE, 0, NULL);
	mvhline(top, left, ' ', w);
	mvhline(top + n + 1, left, ' ', w);
	attr_set(A_NORMAL, 0, NULL);
}

static void
draw_too_small(void)
{
	char line[128];

	snprintf(line, sizeof line, "Terminal too small: %dx%d, need %dx%d",
	    COLS, LINES, UI_MIN_COLS, UI_MIN_ROWS);
	mvaddnstr(LINES / 2, COLS > (int)strlen(line) ?
	    (COLS - (int)strlen(line)) / 2 : 0, line, COLS);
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
			draw_help();
	}
	refresh();
}
