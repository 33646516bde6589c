/*
 * input-curses.c - the terminal's keys and mouse as an input backend.
 *
 * The mouse uses xterm's any-motion tracking (mode 1003), which passes
 * through SSH and tmux, so the main character can follow the pointer
 * without a button held.  The terminal itself is set up by ui.c.
 */
#include <curses.h>
#include <stdio.h>
#include <unistd.h>

#include "app.h"
#include "input.h"

#define ANY_MOTION_ON	"\033[?1003h"
#define ANY_MOTION_OFF	"\033[?1003l"

static int
curses_open(struct input *in, const char *options, char *err, size_t errlen)
{
	(void)options;
	(void)err;
	(void)errlen;
	in->priv = NULL;
	keypad(stdscr, TRUE);
	nodelay(stdscr, TRUE);
	mousemask(ALL_MOUSE_EVENTS | REPORT_MOUSE_POSITION, NULL);
	mouseinterval(0);
	/* ncurses asks only for button events; ask for motion too. */
	fputs(ANY_MOTION_ON, stdout);
	fflush(stdout);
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
	return ch >= 0x20 && ch < 0x7f ? ch : -1;
}

static int
curses_read(struct input *in, struct input_event *ev, int max)
{
	int n = 0, ch;
	MEVENT me;

	(void)in;
	while (n < max && (ch = getch()) != ERR) {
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
	fputs(ANY_MOTION_OFF, stdout);
	fflush(stdout);
	mousemask(0, NULL);
}

const struct input_ops input_curses_ops = {
	.name = "curses",
	.help = "the terminal's keys and mouse (xterm any-motion tracking)",
	.open = curses_open,
	.fd = curses_fd,
	.read = curses_read,
	.close = curses_close,
};
