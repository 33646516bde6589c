/* SPDX-License-Identifier: ISC */
/*
 * ui.c - the curses front end: the terminal set up, then the real-time
 * loop of loop.c with drawing on each 40 Hz tick; signals only set flags.
 */
#include <curses.h>
#include <langinfo.h>
#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "input.h"
#include "keys.h"
#include "loop.h"
#include "ui.h"
#include "clock.h"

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

struct ui_ctx {
	struct ui *u;
	struct app *a;
};

static void
handle(void *ctx, struct input *in, const struct input_event *ev)
{
	struct ui *u = ((struct ui_ctx *)ctx)->u;
	struct app *a = ((struct ui_ctx *)ctx)->a;
	double x, y;

	switch (ev->type) {
	case INPUT_KEY:
		app_key(a, ev->key);
		break;
	case INPUT_POINTER:
		if (u->lay.too_small)
			break;
		ui_cell_to_world(&u->lay, &a->sh, ev->col, ev->row, &x, &y);
		app_pointer(a, x, y);
		break;
	case INPUT_RESIZE:
		ui_layout(&u->lay, &a->sh, COLS, LINES);
		a->takes.page = u->lay.rows - 1;	/* the list's rows */
		break;
	case INPUT_POSE:
		app_pose(a, ev->who == INPUT_REACTOR, &ev->pose);
		break;
	case INPUT_LOST:
		app_lost(a, ev->who == INPUT_REACTOR);
		break;
	case INPUT_COMMAND:
		app_command(a, (int)ev->command);
		break;
	case INPUT_END:
		app_input_ended(a, in->ops->name, in->failed);
		break;
	}
}

/* Show the app's message now: it is about to stall (app.h, busy). */
static void
draw_busy(struct app *a, void *ctx)
{
	ui_draw(ctx, a);
}

int
ui_run(struct app *a, const struct ui_options *opt, const char *const *specs,
    int nspecs)
{
	struct ui u = { .opt = *opt };
	struct ui_ctx ctx = { &u, a };
	struct input in[LOOP_INPUTS_MAX];
	SCREEN *scr;
	char err[512];
	double period = 1.0 / a->sh.rate, next, fps_t;
	int frames = 0, nin = 0;

	setlocale(LC_ALL, "");
	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
		fprintf(stderr, "puppetmaster: the interface needs a terminal; "
		    "for no terminal use --headless, 'demo' or 'synth'\n");
		return 1;
	}
	/* Other inputs first: their errors are easier read without curses. */
	for (int i = 0; i < nspecs; i++) {
		enum input_source src = input_spec_source(specs[i]);

		if (src == INPUT_TERMINAL)
			continue;	/* always there */
		/* Standard input is the terminal's here. */
		if (src == INPUT_STDIN) {
			fprintf(stderr, "puppetmaster: %.*s: standard input is "
			    "the terminal's: give a path or --headless\n",
			    (int)strcspn(specs[i], ":"), specs[i]);
			loop_close(in + 1, nin);
			return 1;
		}
		if (input_open_spec(&in[1 + nin], specs[i], a->sh.stage_w,
		    a->sh.stage_h, a->sh.rate, err, sizeof err) != 0) {
			fprintf(stderr, "puppetmaster: %s\n", err);
			loop_close(in + 1, nin);
			return 1;
		}
		nin++;
	}
	ui_restore_save_tty();
	if ((scr = newterm(NULL, stdout, stdin)) == NULL) {
		fprintf(stderr, "puppetmaster: cannot drive terminal type "
		    "'%s'\n", getenv("TERM") ? getenv("TERM") : "(unset)");
		loop_close(in + 1, nin);
		return 1;
	}
	/* Without cursor addressing everything lands on one line. */
	if (tigetstr("cup") == NULL || tigetstr("cup") == (char *)-1) {
		endwin();
		delscreen(scr);
		fprintf(stderr, "puppetmaster: terminal '%s' cannot move the "
		    "cursor (no cup); try --headless\n", getenv("TERM") ?
		    getenv("TERM") : "(unset)");
		loop_close(in + 1, nin);
		return 1;
	}
	loop_catch_stop();
	u.unicode = can_unicode(opt);
	cbreak();
	noecho();
	nonl();
	curs_set(0);
	set_escdelay(25);
	init_colors(&u);
	in[0] = (struct input){ .ops = &input_curses_ops,
	    .stage_w = a->sh.stage_w, .stage_h = a->sh.stage_h,
	    .rate = a->sh.rate };
	in[0].ops->open(&in[0], "", err, sizeof err);
	nin++;
	keys_mouse(input_curses_mouse_off()[0] != '\0');
	ui_restore_catch();	/* now that the mouse is on or not */
	ui_layout(&u.lay, &a->sh, COLS, LINES);
	a->takes.page = u.lay.rows - 1;

	a->busy = draw_busy;
	a->busy_ctx = &u;
	next = fps_t = clock_now();
	while (!a->quit && !loop_stop) {
		double t;
		long bad = 0;

		loop_pump(in, nin, next, &loop_stop, handle, &ctx);
		loop_read_ticked(in, nin, handle, &ctx);
		if (a->quit || loop_stop)
			break;
		for (int i = 0; i < nin; i++)
			bad += in[i].bad;
		a->sh.bad_inputs = bad;
		app_tick(a);
		t = clock_now();
		next = loop_next_tick(next, period, t);
		ui_help_fit(&a->help, COLS, LINES);
		ui_draw(&u, a);
		frames++;
		if (t - fps_t >= 1.0) {
			u.fps = frames / (t - fps_t);
			frames = 0;
			fps_t = t;
		}
	}

	a->busy = NULL;
	loop_close(in, nin);
	endwin();
	delscreen(scr);
	return loop_exit_status(0);
}
