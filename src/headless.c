/* SPDX-License-Identifier: ISC */
/*
 * headless.c - puppetmaster --headless: the session of session.h driven
 * by inputs with no terminal.  Inputs drive the main character (and the
 * reactor, if no behaviour synthesises it) at the behaviour's rate until
 * the duration passes, an input ends or a signal comes; --record writes
 * the session as it goes, and the outputs (--output) are fed each tick.
 *
 * With script: input and a behaviour, each tick takes one row of the
 * script and steps the engine once, so the session is exactly what
 * `puppetmaster synth` makes of the same path; with --fast the ticks
 * follow each other at once (a virtual clock), with the same rows.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "headless.h"
#include "loop.h"
#include "output.h"
#include "session.h"
#include "clock.h"

struct live {
	struct session ses;
	struct pm_pose main, reactor;
	int have_main, have_reactor;
	int fresh;			/* a pose came since the last row */
	int ended;
	int failed;			/* the recording failed: said, and the
					   run ends */
	long commands;
};

static void
on_event(void *ctx, struct input *in, const struct input_event *ev)
{
	struct live *l = ctx;

	(void)in;
	switch (ev->type) {
	case INPUT_POSE:
		session_seen(&l->ses, ev->who);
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
		session_lost(&l->ses, ev->who);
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

/* Open the inputs; how many, or -1 (said). */
static int
open_inputs(struct input *in, const struct headless_options *opt,
    const struct session *s)
{
	char err[512];
	int n = 0;

	for (int i = 0; i < opt->ninputs; i++) {
		if (strncmp(opt->inputs[i], "curses", 6) == 0) {
			cmd_error("--input curses needs the terminal interface, "
			    "not --headless");
			break;
		}
		if (input_open_spec(&in[n], opt->inputs[i], s->stage_w,
		    s->stage_h, s->rate, err, sizeof err) != 0) {
			cmd_error("%s", err);
			break;
		}
		n++;
	}
	if (n == opt->ninputs)
		return n;
	loop_close(in, n);
	return -1;
}

/* Open the outputs; how many, or -1 (said). */
static int
open_outputs(struct output *out, const struct headless_options *opt,
    const struct session *s)
{
	char err[512];

	for (int i = 0; i < opt->noutputs; i++)
		if (output_open_spec(&out[i], opt->outputs[i], s->stage_w,
		    s->stage_h, s->rate, err, sizeof err) != 0) {
			cmd_error("%s", err);
			outputs_close(out, i);
			return -1;
		}
	return opt->noutputs;
}

/* Whether every input is a script: a clock of its own, never lost. */
static int
all_scripts(const struct input *in, int n)
{
	for (int i = 0; i < n; i++)
		if (in[i].ops != &input_script_ops)
			return 0;
	return 1;
}

/* Train the behaviours and cast them; 0 or -1 (said). */
static int
cast_behaviours(struct session *s, struct pm_behavior **b,
    const struct take *beh, const char *const *path, size_t nbeh,
    unsigned train_flags)
{
	for (size_t i = 0; i < nbeh; i++) {
		enum pm_error e;

		if (fabs(beh[i].rate - s->rate) > 1e-9) {
			cmd_error("%s: rate %g Hz differs from the first "
			    "behaviour's %g Hz", path[i], beh[i].rate, s->rate);
			return -1;
		}
		if ((e = cmd_train(&beh[i], path[i], train_flags, &b[i])) !=
		    PM_OK) {
			cmd_error("%s: %s", path[i], pm_strerror(e));
			return -1;
		}
	}
	if (session_cast(s, b, nbeh) != 0) {
		cmd_error("%s", s->message);
		return -1;
	}
	return 0;
}

/*
 * One tick's row: the reactors answer, the outputs are fed, the row is
 * recorded.
 */
static void
tick(struct live *l)
{
	const char *err;

	session_tick(&l->ses);
	if (l->ses.nreactors > 0) {
		session_step(&l->ses, &l->main);
		l->reactor = l->ses.reactor[0];
		l->have_reactor = 1;
	}
	if (!l->have_reactor)
		l->reactor = l->main;	/* not seen yet: shown on main */
	/* An output that ends is said; the run goes on without it. */
	if ((err = session_show(&l->ses, &l->main, &l->reactor,
	    &l->ses.reactor[1], l->ses.nreactors > 1 ? l->ses.nreactors - 1 :
	    0)) != NULL)
		cmd_error("%s", err);
	if (!session_recording(&l->ses))
		return;
	/* A dropout is bridged or marked, as in the interface. */
	err = session_record_row(&l->ses, &l->main, &l->reactor,
	    TAKE_LOST_MAIN | (l->ses.nreactors == 0 ? TAKE_LOST_REACTOR : 0));
	if (err != NULL) {
		/* Once: nothing the run does now would be kept. */
		cmd_error("%s", err);
		l->failed = 1;
	} else if (!session_recording(&l->ses))
		cmd_error("%s", l->ses.message);
}

int
headless_run(struct headless_options *opt, const struct take *beh,
    const char *const *beh_path, size_t nbeh)
{
	struct input in[LOOP_INPUTS_MAX];
	struct output out[OUTPUTS_MAX];
	struct pm_behavior *b[SESSION_REACTORS_MAX] = { NULL };
	struct live l = { .have_main = 0 };
	char err[512];
	double period, next;
	long ticks = 0, bad = 0, late = 0, drops;
	size_t rows = 0;
	int nin, nout = 0, rc = 1, scripts, closed = 0, failed = 0;

	session_init(&l.ses, nbeh > 0 ? beh[0].rate : TAKE_RATE,
	    nbeh > 0 ? beh[0].stage_w : TAKE_STAGE_W,
	    nbeh > 0 ? beh[0].stage_h : TAKE_STAGE_H);
	period = 1.0 / l.ses.rate;
	if ((nin = open_inputs(in, opt, &l.ses)) < 0)
		return 1;
	scripts = all_scripts(in, nin);
	if (opt->fast && !scripts) {
		cmd_error("--fast needs every --input to be a script: a live "
		    "input only comes in real time");
		rc = EXIT_USAGE;
		goto out;
	}
	if (cast_behaviours(&l.ses, b, beh, beh_path, nbeh,
	    opt->train_flags) != 0)
		goto out;
	if ((nout = open_outputs(out, opt, &l.ses)) < 0) {
		nout = 0;
		goto out;
	}
	session_outputs(&l.ses, out, nout);
	/*
	 * A reactor no behaviour plays is lost until an input shows it, or
	 * the take would teach one standing on the main character, where it
	 * is drawn until then.
	 */
	if (l.ses.nreactors == 0)
		session_lost(&l.ses, INPUT_REACTOR);
	/* Scripts lose nobody: no lost column, as synth writes none. */
	if (opt->record != NULL && session_record_open(&l.ses, opt->record,
	    nbeh > 0 && beh[0].name[0] ? beh[0].name : "session",
	    RECORDER_REACTOR | RECORDER_REPLACE |
	    (scripts ? RECORDER_NO_LOST : 0), nbeh > 1 ? nbeh - 1 : 0, err,
	    sizeof err) != 0) {
		cmd_error("%s", err);
		goto out;
	}

	loop_catch_stop();
	next = clock_now();
	while (!loop_stop && !l.ended && !l.failed &&
	    (opt->duration <= 0 || (double)ticks * period < opt->duration)) {
		/* The virtual clock: no waiting when nothing is polled. */
		if (!opt->fast) {
			loop_pump(in, nin, next, &loop_stop, on_event, &l);
			/*
			 * A tick taken a whole period late (the machine was
			 * busy) can merge two poses sent a tick apart into
			 * one row: counted, so the summary can say so.
			 */
			if (clock_now() - next > period)
				late++;
		}
		loop_read_ticked(in, nin, on_event, &l);
		/* An input that ends with a pose still has it recorded. */
		if (loop_stop || (l.ended && !l.fresh))
			break;
		next = opt->fast ? next + period :
		    loop_next_tick(next, period, clock_now());
		ticks++;
		if (!l.have_main)
			continue;	/* nothing to record before the first pose */
		tick(&l);
		rows++;
		l.fresh = 0;
	}

	/* Closed first, so the summary counts the rows the file holds. */
	if (session_recording(&l.ses))
		closed = session_record_close(&l.ses, NULL, 1, err, sizeof err);
	if (opt->record != NULL)
		rows = l.ses.written;
	for (int i = 0; i < nin; i++) {
		bad += in[i].bad;
		/* The first bad input of each, said where it was. */
		if (in[i].bad_what[0] != '\0')
			cmd_error("%s: %s", in[i].ops->name, in[i].bad_what);
		/* An input that failed: the run did not end as asked. */
		if (in[i].failed[0] != '\0') {
			cmd_error("%s: %s", in[i].ops->name, in[i].failed);
			failed = 1;
		}
	}
	/* Why an output's sends first failed, with how many did. */
	for (int i = 0; i < nout; i++)
		if (out[i].drop_what[0] != '\0')
			cmd_error("%s: %s (the first of %ld drop%s)",
			    out[i].ops->name, out[i].drop_what, out[i].drops,
			    out[i].drops == 1 ? "" : "s");
	fprintf(stderr, "puppetmaster: %zu row%s (%.2f s), %ld bad input%s "
	    "ignored, %ld command%s", rows, rows == 1 ? "" : "s",
	    (double)rows * period,
	    bad, bad == 1 ? "" : "s", l.commands, l.commands == 1 ? "" : "s");
	/* What the outputs' readers did not take, when there are any. */
	drops = session_output_drops(&l.ses);
	if (nout > 0)
		fprintf(stderr, ", %ld output drop%s", drops,
		    drops == 1 ? "" : "s");
	if (late > 0)
		fprintf(stderr, ", %ld tick%s late", late, late == 1 ? "" : "s");
	fprintf(stderr, "%s\n", loop_stop ? ", stopped by a signal" : "");
	/* Without --record a run shows nothing: say what it did. */
	if (opt->record == NULL)
		fprintf(stderr, "puppetmaster: %zu reactor%s played; nothing "
		    "recorded (--record FILE keeps it)\n", l.ses.nreactors,
		    l.ses.nreactors == 1 ? "" : "s");
	else if (closed == 0)
		fprintf(stderr, "puppetmaster: %zu reactor%s played; recorded "
		    "in %s\n", l.ses.nreactors, l.ses.nreactors == 1 ? "" : "s",
		    opt->record);
	if (closed == 1)
		cmd_error("%s: not written: no rows (no main pose came)",
		    opt->record);
	else if (closed != 0 && !l.failed)
		cmd_error("%s", err);	/* a failure already said is not again */
	rc = closed != 0 || l.failed || failed ? 1 : 0;
out:
	loop_close(in, nin);
	session_outputs(&l.ses, NULL, 0);
	outputs_close(out, nout);
	session_finish(&l.ses);
	for (size_t i = 0; i < nbeh; i++)
		pm_behavior_free(b[i]);
	/* Stopped by a signal: what was recorded is written, and said. */
	return rc == 0 ? loop_exit_status(0) : rc;
}
