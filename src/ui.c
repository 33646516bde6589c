/*
 * ui.c - the curses front end's main loop: one poll() over the inputs
 * with the 40 Hz tick as its deadline, and signals that only set a flag.
 */
#include <curses.h>
#include <errno.h>
#include <langinfo.h>
#include <locale.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "input.h"
#include "ui.h"

static volatile sig_atomic_t stop_signal;

static void
on_stop(int sig)
{
	stop_signal = sig;
}

/*
 * A crash: the recording is already on disk up to its last second; put
 * the terminal back (mouse off, main screen, cursor on) and die as the
 * signal would.  Only write(2) here: it is all that is safe.
 */
static void
on_fatal(int sig)
{
	static const char reset[] = "\033[?1003l\033[?1000l\033[?1049l"
	    "\033[?25h\033[0m\r\n";

	(void)!write(STDOUT_FILENO, reset, sizeof reset - 1);
	signal(sig, SIG_DFL);
	raise(sig);
}

static void
set_signals(void)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	sa.sa_handler = on_stop;
	sigaction(SIGHUP, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGINT, &sa, NULL);
	sa.sa_handler = on_fatal;
	sa.sa_flags = SA_RESETHAND;
	sigaction(SIGSEGV, &sa, NULL);
	sigaction(SIGBUS, &sa, NULL);
	sigaction(SIGFPE, &sa, NULL);
	sigaction(SIGABRT, &sa, NULL);
	signal(SIGPIPE, SIG_IGN);
}

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

/* Unicode arrows only where the locale and the terminal can show them. */
static int
can_unicode(const struct ui_options *opt)
{
	const char *term = getenv("TERM");

	if (opt->ascii)
		return 0;
	if (term != NULL && (strncmp(term, "vt", 2) == 0 ||
	    strcmp(term, "dumb") == 0))
		return 0;
	return strcmp(nl_langinfo(CODESET), "UTF-8") == 0;
}

static void
init_colors(struct ui *u)
{
	const char *nc = getenv("NO_COLOR");

	u->color = !u->opt.no_color && (nc == NULL || *nc == '\0') &&
	    has_colors();
	if (!u->color)
		return;
	start_color();
	use_default_colors();
	init_pair(1, COLOR_YELLOW, -1);		/* main */
	init_pair(2, COLOR_CYAN, -1);		/* reactor */
	init_pair(3, COLOR_BLUE, -1);		/* trail */
	init_pair(4, COLOR_BLACK, COLOR_WHITE);	/* status line */
	init_pair(5, COLOR_MAGENTA, -1);	/* further reactors */
	init_pair(6, COLOR_GREEN, -1);
	init_pair(7, COLOR_RED, -1);
	init_pair(8, COLOR_WHITE, -1);
}

static void
handle(struct ui *u, struct app *a, const struct input_event *ev)
{
	double x, y;

	switch (ev->type) {
	case INPUT_KEY:
		app_key(a, ev->key);
		break;
	case INPUT_POINTER:
		if (u->lay.too_small)
			break;
		ui_cell_to_world(&u->lay, a, ev->col, ev->row, &x, &y);
		app_pointer(a, x, y);
		break;
	case INPUT_RESIZE:
		ui_layout(&u->lay, a, COLS, LINES);
		break;
	case INPUT_END:
		a->quit = 1;
		break;
	}
}

int
ui_run(struct app *a, const struct ui_options *opt)
{
	struct ui u = { .opt = *opt };
	struct input in = { .ops = &input_curses_ops };
	struct input_event ev[64];
	SCREEN *scr;
	char err[256];
	double period = 1.0 / a->rate, next, fps_t;
	int frames = 0;

	setlocale(LC_ALL, "");
	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
		fprintf(stderr, "puppetmaster: the interface needs a terminal; "
		    "for no terminal use 'puppetmaster demo' or 'synth'\n");
		return 1;
	}
	if ((scr = newterm(NULL, stdout, stdin)) == NULL) {
		fprintf(stderr, "puppetmaster: cannot drive terminal type "
		    "'%s'\n", getenv("TERM") ? getenv("TERM") : "(unset)");
		return 1;
	}
	set_signals();
	u.unicode = can_unicode(opt);
	cbreak();
	noecho();
	nonl();
	curs_set(0);
	set_escdelay(25);
	init_colors(&u);
	if (in.ops->open(&in, "", err, sizeof err) != 0) {
		endwin();
		delscreen(scr);
		fprintf(stderr, "puppetmaster: %s: %s\n", in.ops->name, err);
		return 1;
	}
	ui_layout(&u.lay, a, COLS, LINES);

	next = fps_t = now();
	while (!a->quit && !stop_signal) {
		struct pollfd pfd = { .fd = in.ops->fd(&in), .events = POLLIN };
		double t = now();
		int wait = (int)((next - t) * 1000) + 1, n, ready;

		if (wait < 0)
			wait = 0;
		ready = poll(&pfd, 1, t >= next ? 0 : wait);
		/* A signal (SIGWINCH) too: curses reports it as a key. */
		if (ready > 0 || (ready < 0 && errno == EINTR)) {
			n = in.ops->read(&in, ev, 64);
			for (int i = 0; i < n; i++)
				handle(&u, a, &ev[i]);
		}
		if ((t = now()) < next)
			continue;
		app_tick(a);
		next += period;
		/* Far behind (suspended, slow terminal): do not catch up. */
		if (t - next > 0.5)
			next = t + period;
		ui_draw(&u, a);
		frames++;
		if (t - fps_t >= 1.0) {
			u.fps = frames / (t - fps_t);
			frames = 0;
			fps_t = t;
		}
	}

	if (in.ops->close != NULL)
		in.ops->close(&in);
	endwin();
	delscreen(scr);
	return stop_signal == SIGINT || stop_signal == 0 ? 0 : 128 +
	    stop_signal;
}
