/*
 * cmd-live.c - puppetmaster --headless: the real-time loop with no
 * terminal.  Inputs drive the main character (and the reactor, if no
 * behaviour synthesises it) at 40 Hz until the duration passes, an input
 * ends or a signal comes; the session is then written as a take.
 *
 * With script: input and a behaviour, each tick takes one row of the
 * script and steps the engine once, so the session is exactly what
 * `puppetmaster synth` makes of the same path.
 */
#include "config.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "gap.h"
#include "live.h"
#include "loop.h"

struct live {
	struct live_options *opt;
	struct pm_cast *cast;
	struct pm_pose main, reactor;
	int have_main, have_reactor;
	int fresh;			/* a pose came since the last row */
	int lost[2];			/* by enum input_who */
	int ended;
	long commands;
	struct take rec;		/* the session so far */
	size_t cap;
	unsigned char *row_lost;	/* per row, kept if any is marked */
	int any_lost;
	struct gap gap;
	int failed;
};

static void
on_event(void *ctx, struct input *in, const struct input_event *ev)
{
	struct live *l = ctx;

	(void)in;
	switch (ev->type) {
	case INPUT_POSE:
		l->lost[ev->who] = 0;
		l->fresh = 1;
		if (ev->who == INPUT_MAIN) {
			l->main = ev->pose;
			l->have_main = 1;
		} else {
			l->reactor = ev->pose;
			l->have_reactor = 1;
		}
		break;
	case INPUT_LOST:
		/* Held where it was last seen. */
		l->lost[ev->who] = 1;
		break;
	case INPUT_END:
		l->ended = 1;
		break;
	case INPUT_COMMAND:
		l->commands++;
		break;
	case INPUT_KEY:
	case INPUT_POINTER:
	case INPUT_RESIZE:
		break;
	}
}

/* Append one row, growing the arrays geometrically. */
static void
append(void *ctx, const struct pm_pose *m, const struct pm_pose *r,
    unsigned lost)
{
	struct live *l = ctx;
	struct take *t = &l->rec;

	if (l->failed)
		return;
	if (t->n == l->cap) {
		size_t cap = l->cap ? 2 * l->cap : 1024;
		struct pm_pose *pm = realloc(t->main, cap * sizeof *pm), *pr;
		unsigned char *pl;

		if (pm == NULL) {
			l->failed = 1;
			return;
		}
		t->main = pm;
		if ((pr = realloc(t->reactor, cap * sizeof *pr)) == NULL ||
		    (t->reactor = pr, (pl = realloc(l->row_lost, cap)) == NULL)) {
			l->failed = 1;
			return;
		}
		l->row_lost = pl;
		l->cap = cap;
	}
	t->main[t->n] = *m;
	t->reactor[t->n] = r != NULL ? *r : *m;
	l->row_lost[t->n] = (unsigned char)lost;
	l->any_lost |= lost != 0;
	t->n++;
}

int
live_run(struct live_options *opt, struct take *beh)
{
	struct input in[LOOP_INPUTS_MAX];
	struct pm_behavior *b = NULL;
	struct live l = { .opt = opt };
	struct safe_output out;
	char err[512];
	double period, next;
	long ticks = 0, bad = 0;
	int nin = 0, rc = 1, have_out = 0;

	take_init(&l.rec);
	gap_init(&l.gap);
	l.rec.rate = beh != NULL ? beh->rate : 40;
	l.rec.stage_w = beh != NULL ? beh->stage_w : 100;
	l.rec.stage_h = beh != NULL ? beh->stage_h : 60;
	if (beh != NULL)
		memcpy(l.rec.name, beh->name, sizeof l.rec.name);
	else
		snprintf(l.rec.name, sizeof l.rec.name, "session");
	period = 1.0 / l.rec.rate;
	/* Before the session, so a path that cannot be written says so now. */
	if (opt->record != NULL) {
		if (safe_output_open(&out, opt->record, 0, err,
		    sizeof err) != 0) {
			cmd_error("%s", err);
			goto out;
		}
		have_out = 1;
	}

	for (int i = 0; i < opt->ninputs; i++) {
		if (strncmp(opt->inputs[i], "curses", 6) == 0) {
			cmd_error("--input curses needs the terminal interface, "
			    "not --headless");
			goto out;
		}
		if (input_open_spec(&in[nin], opt->inputs[i], l.rec.stage_w,
		    l.rec.stage_h, l.rec.rate, err, sizeof err) != 0) {
			cmd_error("%s", err);
			goto out;
		}
		nin++;
	}
	if (beh != NULL) {
		enum pm_error e;

		e = take_train(beh, opt->train_flags, &b);
		if (e == PM_OK)
			e = pm_cast_new(&l.cast, 1, l.rec.stage_w,
			    l.rec.stage_h, DEFAULT_SPACING);
		if (e == PM_OK)
			e = pm_cast_add(l.cast, b, NULL);
		if (e != PM_OK) {
			cmd_error("%s", pm_strerror(e));
			goto out;
		}
	}

	loop_catch_stop();

	next = loop_now();
	while (!loop_stop && !l.ended &&
	    (opt->duration <= 0 || (double)ticks * period < opt->duration)) {
		loop_pump(in, nin, next, &loop_stop, on_event, &l);
		loop_read_ticked(in, nin, on_event, &l);
		/* An input that ends with a pose still has it recorded. */
		if (loop_stop || (l.ended && !l.fresh))
			break;
		next += period;
		if (loop_now() - next > 0.5)
			next = loop_now() + period;
		ticks++;
		if (!l.have_main)
			continue;	/* nothing to record before the first pose */
		if (l.cast != NULL) {
			pm_cast_step(l.cast, &l.main, &l.reactor, NULL);
			l.have_reactor = 1;
		}
		if (!l.have_reactor)
			l.reactor = l.main;	/* not seen yet: shown on main */
		/* A dropout is bridged or marked, as when recording. */
		gap_row(&l.gap, &l.main, &l.reactor,
		    (l.lost[INPUT_MAIN] ? TAKE_LOST_MAIN : 0) |
		    (l.cast == NULL && l.lost[INPUT_REACTOR] ?
		    TAKE_LOST_REACTOR : 0), append, &l);
		if (l.failed) {
			cmd_error("out of memory after %zu rows", l.rec.n);
			goto out;
		}
		l.fresh = 0;
	}
	gap_finish(&l.gap, append, &l);
	/* The lost column only where there is something to say. */
	if (l.any_lost) {
		l.rec.lost = l.row_lost;
		l.row_lost = NULL;
	}

	for (int i = 0; i < nin; i++)
		bad += in[i].bad;
	fprintf(stderr, "puppetmaster: %zu rows (%.2f s), %ld bad input%s "
	    "ignored, %ld command%s%s\n", l.rec.n, (double)l.rec.n * period,
	    bad, bad == 1 ? "" : "s", l.commands, l.commands == 1 ? "" : "s",
	    loop_stop ? ", stopped by a signal" : "");
	rc = 0;
	if (have_out) {
		if (l.rec.n == 0) {
			cmd_error("%s: not written: no rows (no main pose came)",
			    opt->record);
			rc = 1;
		} else {
			have_out = 0;
			if (take_write_output(&out, &l.rec, err,
			    sizeof err) != 0) {
				cmd_error("%s", err);
				rc = 1;
			}
		}
	}
out:
	if (have_out)
		safe_output_discard(&out);
	loop_close(in, nin);
	pm_cast_free(l.cast);
	pm_behavior_free(b);
	take_free(&l.rec);
	free(l.row_lost);
	/* Stopped by a signal: what was recorded is written, and said. */
	return rc == 0 ? loop_exit_status(0) : rc;
}
