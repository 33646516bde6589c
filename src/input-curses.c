/* SPDX-License-Identifier: ISC */
/*
 * input-curses.c - the terminal's keys and mouse as an input backend.
 *
 * The mouse is ncurses' own: it is on only where terminfo says the
 * terminal has one (a kmous key, or an xterm), and ncurses reads the
 * reports in the encoding terminfo gives (SGR 1006 where kmous is \E[<,
 * so any column works).  ncurses asks only for button events; where it
 * has a mouse, xterm's any-motion tracking (mode 1003, which passes
 * through SSH and tmux) is added, so the main character can follow the
 * pointer without a button held; where terminfo says X10 only, SGR is
 * asked for too and read here.  The terminal itself is set up by ui.c.
 */
#include <curses.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "keys.h"
#include "input.h"

#define ANY_MOTION_ON	"\033[?1003h"
#define ANY_MOTION_OFF	"\033[?1003l"

#define SGR_ON		"\033[?1006h"
#define SEQUENCE_WAIT_MS 50	/* for the rest of an escape sequence */
#define SGR_OFF		"\033[?1006l"

/* What turns the mouse off again, for a fatal signal; "" if never on. */
static char mouse_off[128];
static int sgr_here;		/* SGR reports read by read_sequence() */

const char *
input_curses_mouse_off(void)
{
	return mouse_off;
}

/* The mouse, if terminfo says there is one: 1 on, 0 none. */
static int
mouse_on(void)
{
	const char *xm, *kmous;
	size_t n;

	mouse_off[0] = '\0';
	if (mousemask(ALL_MOUSE_EVENTS | REPORT_MOUSE_POSITION, NULL) == 0 ||
	    !has_mouse())
		return 0;
	mouseinterval(0);
	fputs(ANY_MOTION_ON, stdout);
	/*
	 * Where terminfo's mouse is X10 (kmous \E[M, as tmux's and screen's
	 * entries say), ncurses cannot read SGR; ask for it anyway and read
	 * it here (read_sequence()).  A terminal that does not take 1006
	 * goes on with X10, which ncurses reads.
	 */
	kmous = tigetstr("kmous");
	sgr_here = kmous != NULL && kmous != (char *)-1 &&
	    strcmp(kmous, "\033[M") == 0;
	if (sgr_here)
		fputs(SGR_ON, stdout);
	fflush(stdout);
	/* ncurses' own switch is terminfo's XM, or mode 1000 without one. */
	xm = tigetstr("XM");
	n = (size_t)snprintf(mouse_off, sizeof mouse_off, "%s%s",
	    ANY_MOTION_OFF, sgr_here ? SGR_OFF : "");
	if (n < sizeof mouse_off)
		snprintf(mouse_off + n, sizeof mouse_off - n, "%s",
		    xm != NULL && xm != (char *)-1 ? tiparm(xm, 0) :
		    "\033[?1000l");
	return 1;
}

static int
curses_open(struct input *in, const char *options, char *err, size_t errlen)
{
	(void)options;
	(void)err;
	(void)errlen;
	in->priv = NULL;
	keypad(stdscr, TRUE);
	nodelay(stdscr, TRUE);
	mouse_on();
	return 0;
}

static int
curses_fd(struct input *in)
{
	(void)in;
	return STDIN_FILENO;
}

/* A curses key as the app's key, or -1 to ignore it. */
static int
translate(int ch)
{
	switch (ch) {
	case KEY_UP: return KEY_APP_UP;
	case KEY_DOWN: return KEY_APP_DOWN;
	case KEY_LEFT: return KEY_APP_LEFT;
	case KEY_RIGHT: return KEY_APP_RIGHT;
	case KEY_ENTER: case '\n': case '\r': return KEY_APP_ENTER;
	case 27: return KEY_APP_ESC;
	case KEY_BACKSPACE: case 127: case 8: return KEY_APP_BACKSPACE;
	case '\t': return KEY_APP_TAB;
	case KEY_HOME: return KEY_APP_HOME;
	case KEY_END: return KEY_APP_END;
	case KEY_DC: return KEY_APP_DELETE;
	case KEY_F(1): return KEY_APP_F1;
	case KEY_F(10): return KEY_APP_F10;
	case KEY_PPAGE: return KEY_APP_PGUP;
	case KEY_NPAGE: return KEY_APP_PGDN;
	}
	/* Control characters too: the prompts' editing keys (Ctrl-A...). */
	return ch > 0 && ch < 0x7f ? ch : -1;
}

/*
 * After ESC and '[' or 'O': the rest of a sequence that is no key of the
 * terminal's, read whole so none of its bytes act as keys.  An SGR mouse
 * report (ESC [ < button ; column ; row M) is the pointer if this file
 * asked for them (1, *ev set); anything else (a mouse report where there
 * is no mouse, a key terminfo does not know) is dropped (0).
 */
static int
parse_sequence(int intro, struct input_event *ev)
{
	int ch = getch(), v[3] = { 0, 0, 0 }, nv = 0, sgr = ch == '<';

	if (intro == 'O' || ch == ERR)
		return 0;
	/* X10 mouse: ESC [ M and three bytes of any value. */
	if (ch == 'M') {
		for (int i = 0; i < 3 && getch() != ERR; i++)
			;
		return 0;
	}
	/* CSI: parameters and intermediates up to a final byte. */
	while (ch != ERR && !(ch >= 0x40 && ch <= 0x7e)) {
		if (ch >= '0' && ch <= '9' && nv < 3 && v[nv] < 100000)
			v[nv] = v[nv] * 10 + ch - '0';
		else if (ch == ';')
			nv++;
		ch = getch();
	}
	if (!sgr_here || !sgr || nv != 2 || (ch != 'M' && ch != 'm') ||
	    v[1] < 1 || v[2] < 1)
		return 0;
	*ev = (struct input_event){ .type = INPUT_POINTER, .col = v[1] - 1,
	    .row = v[2] - 1 };
	return 1;
}

/* The same, waiting a little for bytes a slow link has not sent yet. */
static int
read_sequence(int intro, struct input_event *ev)
{
	int got;

	timeout(SEQUENCE_WAIT_MS);
	got = parse_sequence(intro, ev);
	timeout(0);			/* back to nodelay */
	return got;
}

static int
curses_read(struct input *in, struct input_event *ev, int max)
{
	int n = 0, ch, next;
	MEVENT me;

	(void)in;
	while (n < max && (ch = getch()) != ERR) {
		/* A sequence arrives at once; Esc pressed alone comes alone. */
		if (ch == 27 && (next = getch()) != ERR) {
			if (next == '[' || next == 'O') {
				n += read_sequence(next, &ev[n]);
				continue;
			}
			ungetch(next);
		}
		if (ch == KEY_RESIZE) {
			ev[n++] = (struct input_event){ .type = INPUT_RESIZE };
		} else if (ch == KEY_MOUSE) {
			if (getmouse(&me) == OK)
				ev[n++] = (struct input_event){
				    .type = INPUT_POINTER, .col = me.x,
				    .row = me.y };
		} else if ((ch = translate(ch)) >= 0) {
			ev[n++] = (struct input_event){ .type = INPUT_KEY,
			    .key = ch };
		}
	}
	return n;
}

static void
curses_close(struct input *in)
{
	(void)in;
	if (mouse_off[0] != '\0') {
		fputs(ANY_MOTION_OFF, stdout);
		if (sgr_here)
			fputs(SGR_OFF, stdout);
		fflush(stdout);
		mousemask(0, NULL);
	}
}

const struct input_ops input_curses_ops = {
	.name = "curses",
	.help = "the terminal's keys and mouse (where terminfo has one)",
	.open = curses_open,
	.fd = curses_fd,
	.read = curses_read,
	.close = curses_close,
	.buffered = 1,
	.terminal = 1,
};
