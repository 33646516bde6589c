/* SPDX-License-Identifier: ISC */
/*
 * cmd-ui.c - puppetmaster [OPTIONS] [BEHAVIOR]: the terminal interface.
 */
#include "config.h"

#include <sys/stat.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "cmd.h"
#include "input.h"
#include "headless.h"
#include "output.h"
#include "ui.h"
#include "take-train.h"

static void
list_inputs(void)
{
	printf("Inputs built in (--input NAME[:OPTIONS]):\n");
	for (const struct input_ops *const *b = input_backends; *b != NULL;
	    b++) {
		printf("  %-8s ", (*b)->name);
		cmd_wrap(stdout, (*b)->help, 11, 11);
	}
}

/* A duration in seconds: a finite number above 0. */
static int
parse_seconds(const char *s, double *out)
{
	char *end;

	*out = strtod(s, &end);
	return end != s && *end == '\0' && *out > 0 && *out < 1e7 ? 0 : -1;
}

enum {
	UI_ASCII, UI_NO_COLOR, UI_TAKES_DIR, UI_REACTOR, UI_INPUT, UI_HOLD,
	UI_LIST_INPUTS, UI_HEADLESS, UI_DURATION, UI_RECORD, UI_PAPER,
	UI_FAST, UI_NO_TUNE, UI_VERBOSE, UI_OUTPUT, UI_LIST_OUTPUTS,
};

static const struct cmd_option ui_options[] = {
	[UI_ASCII] = { "ascii", 0, NULL,
	    "ASCII glyphs only (also under LANG=C, TERM=vt100)" },
	[UI_NO_COLOR] = { "no-color", 0, NULL,
	    "no colour (also when NO_COLOR is set)" },
	[UI_TAKES_DIR] = { "takes-dir", 0, "DIR",
	    "where takes are saved\n"
	    "(default $XDG_DATA_HOME/puppetmaster/takes)" },
	[UI_REACTOR] = { "reactor", 0, "BEHAVIOR",
	    "one more reactor in PLAY (up to 8)" },
	[UI_INPUT] = { "input", 0, "NAME[:OPTIONS]",
	    "let this input drive the characters too" },
	[UI_HOLD] = { "hold", 0, "SECONDS",
	    "show a character its tracker lost this long (2)" },
	[UI_LIST_INPUTS] = { "list-inputs", 0, NULL,
	    "list the inputs built in, with their options" },
	[UI_HEADLESS] = { "headless", 0, NULL,
	    "no terminal: the inputs drive, the engine answers" },
	[UI_DURATION] = { "duration", 0, "SECONDS",
	    "headless: stop after this long" },
	[UI_RECORD] = { "record", 0, "FILE",
	    "headless: write the session to FILE as it goes" },
	[UI_PAPER] = { "paper", 0, NULL,
	    "headless: train with the paper's own parameters" },
	[UI_FAST] = { "fast", 0, NULL,
	    "headless, script inputs only: run as fast as they go" },
	[UI_NO_TUNE] = { "no-tune", 0, NULL,
	    "play an untuned take on the defaults, untuned" },
	[UI_VERBOSE] = { "verbose", 0, NULL,
	    "the engine's figures on the status line (S:C, k)" },
	[UI_OUTPUT] = { "output", 0, "NAME[:OPTIONS]",
	    "send the characters' poses out there each tick" },
	[UI_LIST_OUTPUTS] = { "list-outputs", 0, NULL,
	    "list the outputs built in, with their options" },
	{ NULL, 0, NULL, NULL }
};

/* The top-level --help's tail: the commands, from their table. */
static void
ui_more_help(FILE *f)
{
	fputs("\nCommands:\n", f);
	cmd_args_list(f, cmd_table);
	fputs("Each command takes --help for its options.\n"
	    "\n"
	    "Exit status: 0 done, 1 bad input or failure, 2 usage error,\n"
	    "128+N ended by signal N.  See puppetmaster(1) and "
	    "puppetmaster-take(5).\n", f);
}

/*
 * An --input or --output spec (what names which) with an option given
 * empty, path= above all: said on one line naming it, before anything is
 * opened (the file "" would be tried, or a whole run trained first).
 */
static int
spec_empty(const char *what, const char *spec)
{
	char name[64], key[64], err[256];
	const char *options;

	if ((options = input_spec_split(spec, what, name, sizeof name, err,
	    sizeof err)) == NULL || !input_options_empty(options, key,
	    sizeof key))
		return 0;	/* a bad name is said where it is opened */
	cmd_error("--%s %s: %s= is empty", what, name, key);
	return 1;
}

/*
 * A word that is no file and looks like no path was meant as a command
 * (puppetmaster help): a usage error naming the commands.
 */
static int
not_a_command(const char *word)
{
	struct stat st;

	if (stat(word, &st) == 0 || strchr(word, '/') != NULL ||
	    strchr(word, '.') != NULL)
		return 0;
	fprintf(stderr, "puppetmaster: '%s': %s; the commands are: ", word,
	    cmd_find(word) != NULL ? "a command goes before any option" :
	    "no such command or file");
	cmd_list_names(stderr);
	fputs("\nTry 'puppetmaster --help'.\n", stderr);
	return 1;
}

/*
 * --headless: the behaviour at path (NULL: none, the inputs drive both
 * characters) and the nmore further ones, loaded and run.
 */
static int
load_and_run_headless(struct headless_options *live, const char *path,
    const char *const *more, size_t nmore, int hold_given)
{
	struct take t[APP_EXTRA_MAX + 1];
	const char *paths[APP_EXTRA_MAX + 1];
	size_t n = 0;
	int rc = 1;

	if (live->ninputs == 0)
		return cmd_usage_error(NULL, "--headless wants at least one "
		    "--input");
	/* Nothing is shown headless: a lost character is only marked. */
	if (hold_given)
		return cmd_usage_error(NULL, "--hold is how long the interface "
		    "shows a lost character: not with --headless");
	if (path == NULL && nmore > 0)
		return cmd_usage_error(NULL, "--reactor with --headless wants "
		    "a BEHAVIOR for the first reactor");
	if (path != NULL)
		paths[n++] = path;
	for (size_t i = 0; i < nmore; i++)
		paths[n++] = more[i];
	for (size_t i = 0; i < n; i++)
		if (cmd_load_behavior(paths[i], &t[i]) != 0) {
			n = i;
			goto done;
		}
	rc = headless_run(live, t, paths, n);
done:
	for (size_t i = 0; i < n; i++)
		take_free(&t[i]);
	return rc;
}

/*
 * The interface's outputs, opened and given to its session; 0, or -1
 * (said).  Standard output is the terminal's here.
 */
static int
open_outputs(struct app *a, const struct headless_options *live,
    struct output *out)
{
	char err[512];

	for (int i = 0; i < live->noutputs; i++) {
		const char *spec = live->outputs[i];

		if (output_spec_writes_stdout(spec)) {
			int len = (int)strcspn(spec, ":");

			cmd_error("--output %.*s: standard output is the "
			    "terminal's; give %.*s:path=FIFO, or use "
			    "--headless", len, spec, len, spec);
			outputs_close(out, i);
			return -1;
		}
		if (output_open_spec(&out[i], spec, a->sh.stage_w,
		    a->sh.stage_h, a->sh.rate, err, sizeof err) != 0) {
			cmd_error("%s", err);
			outputs_close(out, i);
			return -1;
		}
	}
	session_outputs(&a->sh.ses, out, live->noutputs);
	return 0;
}

static int
cmd_ui(int argc, char **argv)
{
	struct headless_options live = { .ninputs = 0 };
	int headless = 0, hold_given = 0;
	double hold = 2;
	struct ui_options opt = { 0 };
	const char *dir = NULL, *path, *more[APP_EXTRA_MAX];
	size_t nmore = 0;
	char def[4096], bundled[4096], err[512];
	struct store store;
	struct take t;
	struct app a;
	struct output out[OUTPUTS_MAX];
	struct cmd_args p;
	int c, rc;

	live.train_flags = take_train_flags();
	cmd_args_start(&p, &cmd_ui_entry, argc, argv);
	while ((c = cmd_args_next(&p)) >= 0) {
		switch (c) {
		case UI_ASCII:
			opt.ascii = 1;
			break;
		case UI_NO_COLOR:
			opt.no_color = 1;
			break;
		case UI_VERBOSE:
			opt.verbose = 1;
			break;
		case UI_TAKES_DIR:
			dir = p.arg;
			break;
		case UI_INPUT:
			if (live.ninputs >= LOOP_INPUTS_MAX - 1)
				return cmd_usage_error(NULL, "at most %d "
				    "--input", LOOP_INPUTS_MAX - 1);
			if (spec_empty("input", p.arg))
				return 1;
			live.inputs[live.ninputs++] = p.arg;
			break;
		case UI_LIST_INPUTS:
			list_inputs();
			return 0;
		case UI_OUTPUT:
			if (live.noutputs >= OUTPUTS_MAX)
				return cmd_usage_error(NULL, "at most %d "
				    "--output", OUTPUTS_MAX);
			if (spec_empty("output", p.arg))
				return 1;
			live.outputs[live.noutputs++] = p.arg;
			break;
		case UI_LIST_OUTPUTS:
			outputs_list();
			return 0;
		case UI_HEADLESS:
			headless = 1;
			break;
		case UI_DURATION:
			if (parse_seconds(p.arg, &live.duration) != 0)
				return cmd_usage_error(NULL, "--duration "
				    "wants seconds above 0, not '%s'", p.arg);
			break;
		case UI_RECORD:
			if (p.arg[0] == '\0') {
				cmd_error("--record: the file name is empty");
				return 1;
			}
			live.record = p.arg;
			break;
		case UI_PAPER:
			live.train_flags |= TAKE_TRAIN_PAPER;
			break;
		case UI_FAST:
			live.fast = 1;
			break;
		case UI_NO_TUNE:
			live.train_flags &= ~(unsigned)TAKE_TRAIN_TUNE;
			break;
		case UI_HOLD:
			if (parse_seconds(p.arg, &hold) != 0)
				return cmd_usage_error(NULL, "--hold "
				    "wants seconds above 0, not '%s'", p.arg);
			hold_given = 1;
			break;
		case UI_REACTOR:
			if (nmore >= APP_EXTRA_MAX)
				return cmd_usage_error(NULL, "at most %d "
				    "--reactor", APP_EXTRA_MAX);
			more[nmore++] = p.arg;
			break;
		}
	}
	if (c == CMD_ARGS_EXIT)
		return p.status;
	if (p.nrest > 0 && not_a_command(p.rest[0]))
		return EXIT_USAGE;
	if (p.nrest > 1)
		return cmd_usage_error(NULL, "wants at most one "
		    "BEHAVIOR, got %d", p.nrest);
	path = p.nrest > 0 ? p.rest[0] :
	    datadir_path(DEFAULT_BEHAVIOR, def, sizeof def);

	/* What only the terminal shows or the takes list holds. */
	if (headless && (opt.ascii || opt.no_color || opt.verbose ||
	    dir != NULL))
		return cmd_usage_error(NULL, "--ascii, --no-color, --verbose "
		    "and --takes-dir are for the interface: not with "
		    "--headless");
	if (headless)
		return load_and_run_headless(&live, p.nrest > 0 ? path : NULL,
		    more, nmore, hold_given);
	if (live.duration > 0 || live.record != NULL ||
	    (live.train_flags & TAKE_TRAIN_PAPER) || live.fast)
		return cmd_usage_error(NULL, "--duration, --record, --fast "
		    "and --paper go with --headless");
#ifndef HAVE_INTERFACE
	/* configure --disable-interface: no curses in this build. */
	cmd_error("built without the terminal interface: use --headless "
	    "or a command (puppetmaster --help)");
	return 1;
#endif

	if (p.nrest == 0 && datadir_check(path) != 0)
		return 1;
	/* The behaviour first: what was named is said before the folder. */
	if (cmd_load_behavior(path, &t) != 0)
		return 1;
	if (store_open(&store, dir, err, sizeof err) != 0) {
		cmd_error("%s", err);
		take_free(&t);
		return 1;
	}
	/* The bundled behaviours are in the list too, read-only. */
	store_bundle(&store, datadir_path("", bundled, sizeof bundled));
	/* The screen is not up yet: say why it takes a moment. */
	if (take_tunes_now(&t, live.train_flags))
		fprintf(stderr, "puppetmaster: %s: tuning by its "
		    "demonstration...\n", path);
	if (app_init(&a, &store, &t, t.name[0] ? t.name : "behaviour",
	    live.train_flags) != 0) {
		cmd_error("%s: %s", path, a.sh.message);
		take_free(&t);
		app_finish(&a);
		return 1;
	}
	for (size_t i = 0; i < nmore; i++) {
		struct take m;

		if (cmd_load_behavior(more[i], &m) != 0) {
			app_finish(&a);
			return 1;
		}
		rc = app_add_reactor(&a, &m, m.name[0] ? m.name : more[i]);
		take_free(&m);
		if (rc != 0) {
			cmd_error("%s: %s", more[i], a.sh.message);
			app_finish(&a);
			return 1;
		}
	}
	session_set_hold(&a.sh.ses, hold);
	if (open_outputs(&a, &live, out) != 0) {
		app_finish(&a);
		return 1;
	}
	rc = ui_run(&a, &opt, live.inputs, live.ninputs);
	session_outputs(&a.sh.ses, NULL, 0);
	outputs_close(out, live.noutputs);
	app_finish(&a);
	return rc;
}

const struct cmd_entry cmd_ui_entry = {
	.name = NULL,
	.run = cmd_ui,
	.usage = "[BEHAVIOR]",
	.summary = "Design how a character reacts to another by showing it.\n"
	    "Without a command: the terminal interface on BEHAVIOR, or on the "
	    "bundled\ndefault (press ? in it for its keys); with --headless, "
	    "no terminal.",
	.options = ui_options,
	.more_help = ui_more_help,
};
